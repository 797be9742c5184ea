//! policylab's engine: the environments, exact tabular solvers, small neural networks and
//! learning algorithms of the lecture on trust regions, PPO, GAE and imitation learning.
//!
//! Nothing here knows about HTTP, WebSockets, Rerun or storage: trainers are state machines
//! driven from outside, so the web lab, the command line and the tests share one engine.

pub mod env;
pub mod imitation;
pub mod irl;
pub mod job;
pub mod kernels;
pub mod nn;
pub mod params;
pub mod pg;
pub mod tabular;
pub mod theory;

/// The one random generator of the engine: seeded, portable and reproducible across platforms.
pub type Rng = rand_chacha::ChaCha8Rng;

/// A generator seeded from a user-visible seed.
pub fn seeded_rng(seed: u64) -> Rng {
    rand::SeedableRng::seed_from_u64(seed)
}

/// The independent random streams of one seed. ChaCha's stream number keeps them apart, so no
/// two parts of a run draw the same numbers (seed 0's first environment no longer repeats the
/// trainer's draws, nor seed 77 the animation of seed 0).
pub mod stream {
    /// Network initialisation, action sampling and minibatch shuffles.
    pub const TRAINER: u64 = 0;
    /// The greedy evaluation of a trained policy.
    pub const EVALUATION: u64 = 1;
    /// The animation a lab page plays.
    pub const ANIMATION: u64 = 2;
    /// GAIL's discriminator: its initialisation and minibatches.
    pub const DISCRIMINATOR: u64 = 3;
    /// The scripted expert's demonstrations that GAIL imitates.
    pub const EXPERT: u64 = 4;
    /// Environment i of a vectorized stepper draws from stream FIRST_ENVIRONMENT + i.
    pub const FIRST_ENVIRONMENT: u64 = 1 << 32;
}

/// The generator of one named stream of `seed`.
pub fn stream_rng(seed: u64, stream: u64) -> Rng {
    let mut rng = seeded_rng(seed);
    rng.set_stream(stream);
    rng
}
