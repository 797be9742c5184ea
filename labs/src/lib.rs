//! policylab's engine: the environments, exact tabular solvers, small neural networks and
//! learning algorithms of the lecture on trust regions, PPO, GAE and imitation learning.
//!
//! Nothing here knows about HTTP, WebSockets, Rerun or storage: trainers are state machines
//! driven from outside, so the web lab, the command line and the tests share one engine.

pub mod env;
pub mod job;
pub mod nn;
pub mod params;
pub mod pg;
pub mod tabular;

/// The one random generator of the engine: seeded, portable and reproducible across platforms.
pub type Rng = rand_chacha::ChaCha8Rng;

/// A generator seeded from a user-visible seed.
pub fn seeded_rng(seed: u64) -> Rng {
    rand::SeedableRng::seed_from_u64(seed)
}
