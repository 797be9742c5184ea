//! Inverse RL: recovering the reward behind demonstrations (MaxEnt IRL).

pub mod apprenticeship;
pub mod job;
pub mod lab;
pub mod maxent;
