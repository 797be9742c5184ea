//! `policylab gae --json`: the GAE calculator. Reads one rollout in the shape of a case of the
//! Stable-Baselines3 reference file and prints advantages, returns and TD residuals.

use labs::pg::gae::RolloutSegment;
use std::io::Read;

pub fn run(mut input: impl Read) -> Result<(), String> {
    let mut text = String::new();
    input
        .read_to_string(&mut text)
        .map_err(|e| format!("reading stdin: {e}"))?;
    println!("{}", calculate(&text)?);
    Ok(())
}

/// The calculator on a JSON text: the command's and the web lab's shared entry point.
pub fn calculate(text: &str) -> Result<String, String> {
    let segment: RolloutSegment =
        serde_json::from_str(text).map_err(|e| format!("the rollout JSON is not valid: {e}"))?;
    segment.validate().map_err(|e| e.to_string())?;
    Ok(serde_json::to_string(&segment.gae()).expect("estimates serialise"))
}
