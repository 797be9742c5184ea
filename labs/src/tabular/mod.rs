//! Exact solvers for small MDPs, written with nalgebra: what sampled algorithms are checked
//! against, and what the exact theory labs show.

pub mod banded_solve;
pub mod mdp;
pub mod policy_evaluation;
pub mod policy_iteration;
pub mod soft_value_iteration;
pub mod value_iteration;
pub mod vector_math;
