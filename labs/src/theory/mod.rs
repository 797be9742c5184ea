//! The exact theory labs: what the lecture proves, computed on a gridworld's exact model.

pub mod clipped_objective;
pub mod importance_sampling;
pub mod surrogate;
