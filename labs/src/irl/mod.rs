//! Inverse RL: recovering the reward behind demonstrations (MaxEnt IRL, apprenticeship
//! learning), and imitating through a learned reward (GAIL).

pub mod apprenticeship;
pub mod gail;
pub mod job;
pub mod lab;
pub mod maxent;
