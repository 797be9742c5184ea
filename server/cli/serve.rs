//! `policylab serve`: the labs on a local address.

use super::CliError;
use crate::web::ServerOptions;
use std::path::PathBuf;

pub const DEFAULT_HOST: &str = "127.0.0.1";
pub const DEFAULT_PORT: u16 = 8642;

#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    #[arg(long, default_value = DEFAULT_HOST)]
    pub host: String,
    #[arg(long, default_value_t = DEFAULT_PORT)]
    pub port: u16,
    /// Where runs, demonstrations and recordings are kept [default: the platform's data
    /// directory, $XDG_DATA_HOME/policylab or ~/.local/share/policylab; a ./data kept by an
    /// earlier version, when there is one]
    #[arg(long)]
    pub data_dir: Option<PathBuf>,
    /// Port of the Rerun gRPC proxy that live runs stream to (0: any free port).
    #[arg(long, default_value_t = 9876)]
    pub rerun_port: u16,
    /// Port of the Rerun web viewer (0: any free port).
    #[arg(long, default_value_t = 9090)]
    pub viewer_port: u16,
    /// Memory the Rerun proxy may keep for late viewers, in MiB.
    #[arg(long, default_value_t = 512)]
    pub rerun_memory_mb: u64,
    /// Host neither the Rerun proxy nor the web viewer (runs are still recorded to files).
    #[arg(long)]
    pub no_rerun: bool,
    /// Runs training at once, over all sessions (default: the number of cores); the rest wait
    /// their turn, and a paused run waits off the list.
    #[arg(long)]
    pub max_concurrent_runs: Option<usize>,
    /// Runs one session may have going, queued or paused at once (a comparison of four
    /// configurations over eight seeds is 32).
    #[arg(long, default_value_t = 32)]
    pub max_runs_per_session: usize,
    /// Seconds of training after which a run is stopped (its recording and metrics stay).
    #[arg(long, default_value_t = 7200)]
    pub max_run_seconds: u64,
    /// Seconds a run stays in memory once it is over (its recording stays listed).
    #[arg(long, default_value_t = 3600)]
    pub forget_runs_after_seconds: u64,
    /// API requests a second one session may send, in bursts of ten times as many.
    #[arg(long, default_value_t = 200.0)]
    pub max_requests_per_second: f64,
    /// The size a run's recording may reach, in KiB; past it, the run goes on unrecorded.
    #[arg(long, default_value_t = 512 * 1024)]
    pub max_recording_kb: u64,
    /// Largest request body, in KiB (a file of demonstrations is the largest thing sent).
    #[arg(long, default_value_t = 8192)]
    pub max_request_kb: usize,
    /// The homework: an assignment file (TOML, as labs/assignments/lecture.toml) whose tasks
    /// each lab page shows and the server checks [default: the lecture's own]
    #[arg(long, value_name = "FILE")]
    pub assignment: Option<PathBuf>,
}

/// Where the data of a server started without `--data-dir` lives: a `./data` that an earlier
/// version (whose default it was) filled, so that nobody's saved work seems lost, and otherwise
/// the platform's data directory.
fn default_data_dir() -> Result<PathBuf, CliError> {
    let platform = directories::BaseDirs::new()
        .map(|dirs| dirs.data_dir().join("policylab"))
        .ok_or("no home directory to keep data in: give one with --data-dir")?;
    let earlier = PathBuf::from("data");
    if earlier.join(crate::store::DATABASE).exists()
        && earlier.canonicalize().ok() != platform.canonicalize().ok()
    {
        eprintln!(
            "Found ./data from an earlier policylab, whose default it was: using it. The default is now {}; move it there, or keep passing --data-dir data.",
            platform.display()
        );
        return Ok(earlier);
    }
    Ok(platform)
}

pub fn run(args: ServeArgs) -> Result<(), CliError> {
    // NaN is refused too: it is not above 0.
    if args.max_requests_per_second.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err(format!(
            "--max-requests-per-second must be above 0, got {}",
            args.max_requests_per_second
        )
        .into());
    }
    let data_dir = match args.data_dir {
        Some(dir) => dir,
        None => default_data_dir()?,
    };
    crate::web::serve(ServerOptions {
        host: args.host,
        port: args.port,
        data_dir,
        rerun_port: args.rerun_port,
        viewer_port: args.viewer_port,
        rerun_memory_mb: args.rerun_memory_mb,
        no_rerun: args.no_rerun,
        max_concurrent_runs: args
            .max_concurrent_runs
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get())),
        max_runs_per_session: args.max_runs_per_session,
        max_run_seconds: args.max_run_seconds,
        max_request_kb: args.max_request_kb,
        forget_runs_after_seconds: args.forget_runs_after_seconds,
        max_requests_per_second: args.max_requests_per_second,
        max_recording_kb: args.max_recording_kb,
        assignment: args.assignment,
    })
    .map_err(CliError::Failed)
}
