//! The policylab application, one folder per layer: the command line and the web on top of
//! the runs, which use the recording and the store, all on the `labs` engine.

pub mod cli;
pub mod recording;
pub mod runs;
pub mod store;
pub mod web;
