//! `policylab gae --json`: the GAE calculator. Reads one rollout in the shape of a case of the
//! Stable-Baselines3 reference file and prints advantages, returns and TD residuals.

use super::CliError;
use labs::pg::gae::RolloutSegment;
use std::io::Read;

#[derive(Debug, clap::Args)]
pub struct GaeArgs {
    /// Print JSON (the only output format; kept for symmetry with the other commands).
    #[arg(long)]
    pub json: bool,
}

pub fn run(mut input: impl Read) -> Result<(), CliError> {
    let mut text = String::new();
    input
        .read_to_string(&mut text)
        .map_err(|e| format!("reading stdin: {e}"))?;
    println!("{}", RolloutSegment::calculate_json(&text)?);
    Ok(())
}
