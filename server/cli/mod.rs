//! The command line: one file per subcommand, each owning its arguments. `serve` is the
//! default.

mod bench;
mod gae;
mod serve;
mod simulate;
mod theory;
mod train;
mod watch_bench;

use clap::{Parser, Subcommand};

#[derive(Debug, Parser)]
#[command(
    name = "policylab",
    version,
    about = "Interactive labs for trust regions, PPO, GAE and imitation learning"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Serve the labs on a local address (the default command).
    Serve(serve::ServeArgs),
    /// Roll out a fixed action sequence and print every step.
    Simulate(simulate::SimulateArgs),
    /// Run a lab headless (a policy-gradient agent, or value iteration), printing metrics per step.
    Train(train::TrainArgs),
    /// Compute GAE advantages, returns and TD residuals of one rollout read as JSON on stdin.
    Gae(gae::GaeArgs),
    /// An exact theory lab (is, surrogate, gae-bias, clip), as JSON.
    Theory(theory::TheoryArgs),
    /// Measure the engine's speed and print the figures.
    Bench(bench::BenchArgs),
}

pub fn run(cli: Cli) -> Result<(), String> {
    // No command is `serve` with its defaults, which clap alone defines.
    let command = cli
        .command
        .or_else(|| Cli::parse_from(["policylab", "serve"]).command);
    match command.expect("serve parses") {
        Command::Serve(args) => serve::run(args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Train(args) => train::run(&args),
        Command::Gae(_) => gae::run(std::io::stdin().lock()),
        Command::Theory(args) => theory::run(&args),
        Command::Bench(args) => bench::run(&args),
    }
}
