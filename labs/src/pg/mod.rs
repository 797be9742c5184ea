//! Policy-gradient methods: advantage estimation and the trainers of the lecture.

pub mod critic;
pub mod gae;
pub mod job;
pub mod learner;
pub mod losses;
pub mod minibatch;
pub mod ppo;
pub mod rollout;
#[cfg(test)]
mod sb3_reference;
pub mod schema;
pub mod trainer;
pub mod trpo;
pub mod update;
pub mod vpg;
