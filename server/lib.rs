//! The policylab application: the command line, the web server and the benchmarks, all on the
//! `labs` engine.

pub mod api;
pub mod bench;
pub mod bundle;
pub mod cli;
pub mod gae;
pub mod lab;
pub mod pool;
pub mod presets;
pub mod recorder;
pub mod runs;
pub mod simulate;
pub mod store;
pub mod train;
pub mod watch_bench;
pub mod web;
pub mod ws;
