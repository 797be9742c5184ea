//! Imitation learning: demonstrations, behavioral cloning, DAgger, and the compounding-error
//! experiment of Ross, Gordon and Bagnell (2011).

pub mod bc;
pub mod compounding;
pub mod dagger;
pub mod experts;
pub mod job;
pub mod lab;
pub mod softmax_clone;
pub mod student;
pub mod trajectory;
