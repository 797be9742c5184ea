//! The command line: `serve` (the default), `simulate` and `bench`.

use clap::{Parser, Subcommand};
use std::path::PathBuf;

pub const DEFAULT_HOST: &str = "127.0.0.1";
pub const DEFAULT_PORT: u16 = 8642;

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
    Serve(ServeArgs),
    /// Roll out a fixed action sequence and print every step.
    Simulate(SimulateArgs),
    /// Train a policy-gradient agent headless, printing metrics per update.
    Train(TrainArgs),
    /// Compute GAE advantages, returns and TD residuals of one rollout read as JSON on stdin.
    Gae(GaeArgs),
    /// Measure the engine's speed and print the figures.
    Bench(BenchArgs),
}

#[derive(Debug, clap::Args)]
pub struct TrainArgs {
    /// `cartpole` or `gridworld`.
    #[arg(long, default_value = "cartpole")]
    pub env: String,
    /// Gridworld only: a shipped map name or a map file.
    #[arg(long)]
    pub map: Option<String>,
    /// vpg, ppo-clip, ppo-kl or trpo.
    #[arg(long, default_value = "ppo-clip")]
    pub algo: String,
    /// A parameter as name=value (repeatable); `policylab train --algo A --list` shows them.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Change a live parameter after UPDATE updates, as `UPDATE:NAME=VALUE` (repeatable): the
    /// changes a lab page made, replayed.
    #[arg(long = "at", value_name = "UPDATE:NAME=VALUE")]
    pub at: Vec<String>,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// A range of seeds, as 0-7, trained on parallel threads and summarised.
    #[arg(long)]
    pub seeds: Option<String>,
    /// Environment steps to train for.
    #[arg(long, default_value_t = 100_000)]
    pub steps: u64,
    /// One JSON line per update and a JSON summary, no progress bar.
    #[arg(long)]
    pub json: bool,
    /// Write each seed's metrics as CSV into this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Record the run to this .rrd file (one seed only).
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// With --record: also stream to a Rerun viewer or proxy at this address.
    #[arg(long, value_name = "rerun+http://HOST:PORT/proxy")]
    pub rerun_url: Option<String>,
    /// Print the algorithm's parameters (name, default, range, meaning) and exit.
    #[arg(long)]
    pub list: bool,
}

#[derive(Debug, clap::Args)]
pub struct GaeArgs {
    /// Print JSON (the only output format; kept for symmetry with the other commands).
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    #[arg(long, default_value = DEFAULT_HOST)]
    pub host: String,
    #[arg(long, default_value_t = DEFAULT_PORT)]
    pub port: u16,
    /// Where runs, demonstrations and recordings are kept.
    #[arg(long, default_value = "data")]
    pub data_dir: PathBuf,
    /// Port of the Rerun gRPC proxy that live runs stream to.
    #[arg(long, default_value_t = 9876)]
    pub rerun_port: u16,
    /// Port of the Rerun web viewer.
    #[arg(long, default_value_t = 9090)]
    pub viewer_port: u16,
    /// Memory the Rerun proxy may keep for late viewers, in MiB.
    #[arg(long, default_value_t = 512)]
    pub rerun_memory_mb: u64,
    /// Host neither the Rerun proxy nor the web viewer (runs are still recorded to files).
    #[arg(long)]
    pub no_rerun: bool,
}

#[derive(Debug, clap::Args)]
pub struct SimulateArgs {
    /// `cartpole` or `gridworld`.
    #[arg(long)]
    pub env: String,
    /// CartPole only: the internal state `x,x_dot,theta,theta_dot` to start from (otherwise a
    /// seeded reset).
    #[arg(long, allow_hyphen_values = true)]
    pub state: Option<String>,
    /// Gridworld only: a shipped map name (small, cliff, maze, two_goals) or a map file.
    #[arg(long)]
    pub map: Option<String>,
    /// Gridworld only: the start cell `row,col` (otherwise drawn from the map's starts).
    #[arg(long)]
    pub start: Option<String>,
    /// Comma-separated actions (CartPole: 0 left, 1 right; gridworld: 0 up, 1 right, 2 down, 3 left).
    #[arg(long)]
    pub actions: String,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Run only one group of benchmarks (`nn`).
    #[arg(long)]
    pub only: Option<String>,
    /// Print JSON figures instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(cli: Cli) -> Result<(), String> {
    // No command is `serve` with its defaults, which clap alone defines.
    let command = cli
        .command
        .or_else(|| Cli::parse_from(["policylab", "serve"]).command);
    match command.expect("serve parses") {
        Command::Serve(args) => crate::web::serve(args),
        Command::Simulate(args) => {
            let report = crate::simulate::simulate(&args)?;
            println!(
                "{}",
                if args.json {
                    crate::simulate::to_json(&report)
                } else {
                    crate::simulate::to_table(&report)
                }
            );
            Ok(())
        }
        Command::Train(args) if args.list => crate::train::list_params(&args),
        Command::Train(args) => crate::train::run(&args),
        Command::Gae(_) => crate::gae::run(std::io::stdin().lock()),
        Command::Bench(args) => crate::bench::run(&args),
    }
}
