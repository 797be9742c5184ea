//! The command line: one file per subcommand, each owning its arguments. `serve` is the
//! default.

mod bench;
mod gae;
mod imitation;
mod irl;
mod load_bench;
mod schema_options;
mod serve;
mod simulate;
mod theory;
mod train;
mod watch_bench;

use clap::{Parser, Subcommand};
use labs::imitation::lab::ImitationLab;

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
    /// Behavioral cloning from the scripted expert or from demonstrations, as JSON.
    Bc(imitation::ImitationArgs),
    /// DAgger with the scripted expert, round by round, beside BC on as many labels, as JSON.
    Dagger(imitation::ImitationArgs),
    /// The compounding-error experiment on a gridworld: BC and DAgger against T, as JSON.
    Compounding(imitation::ImitationArgs),
    /// The scripted expert's demonstrations, as a file that --demos and the lab import.
    Demonstrate(imitation::ImitationArgs),
    /// MaxEnt IRL on a gridworld: the recovered reward, the visits, and its transfer, as JSON.
    Irl(irl::IrlArgs),
    /// Apprenticeship learning by projection (Abbeel and Ng): the mixture matching the
    /// demonstrations' features, as JSON.
    Apprenticeship(irl::IrlArgs),
    /// GAIL (Ho and Ermon): PPO on a discriminator's reward, imitating the scripted expert or
    /// demonstrations, as JSON.
    Gail(imitation::ImitationArgs),
    /// Measure the engine's speed and print the figures.
    Bench(bench::BenchArgs),
}

/// A command whose output is piped into a reader that stops early (`policylab train --json |
/// head`) ends as Unix tools do, by SIGPIPE, instead of panicking on the failed write: Rust
/// ignores the signal at start. The server keeps ignoring it, since a viewer that leaves must
/// not end it.
fn end_quietly_when_the_reader_leaves() {
    // SAFETY: restoring a signal's default disposition before any thread is started.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

pub fn run(cli: Cli) -> Result<(), String> {
    // No command is `serve` with its defaults, which clap alone defines.
    let command = cli
        .command
        .or_else(|| Cli::parse_from(["policylab", "serve"]).command);
    let command = command.expect("serve parses");
    if !matches!(command, Command::Serve(_)) {
        end_quietly_when_the_reader_leaves();
    }
    match command {
        Command::Serve(args) => serve::run(args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Train(args) => train::run(&args),
        Command::Gae(_) => gae::run(std::io::stdin().lock()),
        Command::Theory(args) => theory::run(&args),
        Command::Bc(args) => imitation::run(ImitationLab::Bc, &args),
        Command::Dagger(args) => imitation::run(ImitationLab::Dagger, &args),
        Command::Compounding(args) => imitation::run(ImitationLab::Compounding, &args),
        Command::Demonstrate(args) => imitation::run(ImitationLab::Demonstrate, &args),
        Command::Irl(args) => irl::run(&args),
        Command::Apprenticeship(args) => irl::run_apprenticeship(&args),
        Command::Gail(args) => imitation::run_gail(&args),
        Command::Bench(args) => bench::run(&args),
    }
}
