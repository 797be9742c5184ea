//! The command line: one file per subcommand, each owning its arguments. `serve` is the
//! default.

mod bench;
mod gae;
mod homework;
mod imitation;
mod irl;
mod load_bench;
mod schema_options;
mod serve;
mod simulate;
mod theory;
mod train;
mod watch_bench;

use crate::runs::registry::{self, LabCommand, LabSpec, Runner};
use clap::{Arg, ArgMatches, CommandFactory, FromArgMatches, Parser, Subcommand};

/// Why a command did not do its work: what it was given (an option, a value, a file's
/// contents), or the work itself (a file that cannot be written, a server that cannot start,
/// a measurement that failed). `main` ends the first with exit code 2, as a usage error, and
/// the second with 1.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error("{0}")]
    Usage(String),
    #[error("{0}")]
    Failed(String),
}

impl CliError {
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Failed(_) => 1,
        }
    }
}

/// A message about what was given.
impl From<String> for CliError {
    fn from(why: String) -> Self {
        CliError::Usage(why)
    }
}

impl From<&str> for CliError {
    fn from(why: &str) -> Self {
        CliError::Usage(why.to_string())
    }
}

impl From<crate::error::FieldError> for CliError {
    fn from(error: crate::error::FieldError) -> Self {
        CliError::Usage(error.error)
    }
}

impl From<crate::error::Refused> for CliError {
    fn from(refused: crate::error::Refused) -> Self {
        CliError::Usage(refused.0)
    }
}

impl From<crate::recording::RecordingError> for CliError {
    fn from(error: crate::recording::RecordingError) -> Self {
        CliError::Failed(error.to_string())
    }
}

/// The tools' subcommands; each lab's own are added from the registry (`command`).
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
    /// Run any kind of run headless (a policy-gradient agent, value iteration, or an imitation
    /// or inverse-RL lab's job), printing metrics per step.
    Train(train::TrainArgs),
    /// Compute GAE advantages, returns and TD residuals of one rollout read as JSON on stdin.
    Gae(gae::GaeArgs),
    /// Measure the engine's speed and print the figures.
    Bench(bench::BenchArgs),
    /// Homework: verify a student's submission by rerunning its runs, and grade it.
    #[command(subcommand)]
    Homework(homework::HomeworkCommand),
}

/// The whole command line: the tools, `theory LAB` for each theory lab, and `NAME` for each
/// other lab with a command. A lab's options are its schema's, so its `--help` is its own.
pub fn command() -> clap::Command {
    let with_command = || {
        registry::LABS
            .iter()
            .filter_map(|lab| lab.command.map(|command| (lab, command)))
    };
    let theory = clap::Command::new("theory")
        .about("An exact theory lab, as JSON")
        .subcommand_required(true)
        .subcommands(
            with_command()
                .filter_map(|(_, command)| theory_lab(command))
                .map(|(lab, about)| lab_subcommand(lab.name(), about)),
        );
    with_command()
        .filter(|(_, command)| theory_lab(*command).is_none())
        .fold(Cli::command().subcommand(theory), |cli, (lab, command)| {
            cli.subcommand(lab_subcommand(lab.name, command.about))
        })
}

fn theory_lab(command: LabCommand) -> Option<(labs::theory::TheoryLab, &'static str)> {
    match command.runner {
        Runner::Theory(lab) => Some((lab, command.about)),
        _ => None,
    }
}

/// A lab's subcommand: its options are read by its runner, against the lab's schema.
fn lab_subcommand(name: &'static str, about: &'static str) -> clap::Command {
    clap::Command::new(name)
        .about(about)
        .disable_help_flag(true)
        .arg(
            Arg::new("options")
                .num_args(0..)
                .trailing_var_arg(true)
                .allow_hyphen_values(true)
                .value_name("OPTIONS")
                .help("the lab's options: `--help` lists them with their defaults and ranges"),
        )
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

/// The options after a lab's subcommand.
fn options_of(matches: &ArgMatches) -> Vec<String> {
    matches
        .get_many::<String>("options")
        .map(|given| given.cloned().collect())
        .unwrap_or_default()
}

/// The lab whose subcommand was given, with its options.
fn lab_invoked(matches: &ArgMatches) -> Option<(&'static LabSpec, Runner, Vec<String>)> {
    let (name, matches) = match matches.subcommand()? {
        ("theory", theory) => theory.subcommand()?,
        given => given,
    };
    registry::LABS.iter().find_map(|lab| {
        let command = lab.command?;
        let own_name = match command.runner {
            Runner::Theory(theory) => theory.name(),
            _ => lab.name,
        };
        (own_name == name).then(|| (lab, command.runner, options_of(matches)))
    })
}

fn run_lab(runner: Runner, options: &[String]) -> Result<(), CliError> {
    match runner {
        Runner::Theory(lab) => theory::run(lab, options),
        Runner::Imitation(lab) => imitation::run(lab, options),
        Runner::Gail => imitation::run_gail(options),
        Runner::Irl => irl::run(options),
        Runner::Apprenticeship => irl::run_apprenticeship(options),
    }
}

pub fn run(matches: ArgMatches) -> Result<(), CliError> {
    if let Some((_, runner, options)) = lab_invoked(&matches) {
        end_quietly_when_the_reader_leaves();
        return run_lab(runner, &options);
    }
    let cli = Cli::from_arg_matches(&matches).map_err(|e| e.to_string())?;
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
        Command::Bench(args) => bench::run(&args),
        Command::Homework(command) => homework::run(&command),
    }
}
