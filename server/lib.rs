//! The policylab application: the command line, the web server and the benchmarks, all on the
//! `labs` engine.

pub mod bench;
pub mod cli;
pub mod gae;
pub mod simulate;
pub mod train;
pub mod web;
