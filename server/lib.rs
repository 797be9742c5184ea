//! The policylab application, one folder per layer: the command line and the web on top of
//! the runs, which use the recording and the store, all on the `labs` engine.

pub mod cli;
pub mod error;
pub mod homework;
pub mod imitation_npz;
pub mod recording;
pub mod runs;
pub mod store;
pub mod web;

/// 32 lowercase hex digits from the operating system's generator: 128 bits, for ids and keys
/// nobody can guess (sessions, runs, recordings' keys, the instructor's token).
pub fn random_id() -> String {
    use rand::Rng as _;
    format!("{:032x}", rand::rng().random::<u128>())
}
