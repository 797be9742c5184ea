//! What one request may ask of the server, checked as a whole before anything starts: a map's
//! size (the exact models hold |S|^2 entries per action), a policy-gradient run's network
//! work (samples per rollout times the network's width and depth), and a WebSocket message's
//! size. Each rejection names the
//! parameters and the limit, so no single request can exhaust the memory of a shared server.

use super::registry::RunKind;
use crate::error::FieldError;
use labs::env::gridworld::GridMap;
use labs::params::ParamValues;
use serde_json::json;

/// Non-wall cells of a map the labs compute on: a 32 x 32 open room.
pub const MAX_MAP_STATES: usize = 1024;
/// Characters of a map's text.
pub const MAX_MAP_TEXT: usize = 65_536;
/// num_envs x num_steps x hidden_size x (hidden_layers + 1): activations of one rollout's
/// forward and backward passes, about 2 GiB of f32 at the limit.
pub const MAX_NETWORK_WORK: f64 = 134_217_728.0;

/// Bytes of one message a page sends over a WebSocket: a control or a key press is a few dozen.
pub const MAX_SOCKET_MESSAGE: usize = 16_384;

/// A map's text before it is parsed.
pub fn check_map_text(field: &str, text: &str) -> Result<(), FieldError> {
    if text.len() > MAX_MAP_TEXT {
        let error = format!(
            "the map text is {} characters, over the limit of {MAX_MAP_TEXT}",
            text.len()
        );
        return Err(FieldError::new(
            field,
            json!(text.len()),
            format!("at most {MAX_MAP_TEXT} characters"),
            error,
        ));
    }
    Ok(())
}

/// A parsed map's number of states.
pub fn check_map(field: &str, map: &GridMap) -> Result<(), FieldError> {
    let states = map
        .rows()
        .iter()
        .flat_map(|r| r.chars())
        .filter(|&c| c != '#')
        .count();
    if states > MAX_MAP_STATES {
        let error = format!(
            "the map has {states} cells that are not walls, over the limit of {MAX_MAP_STATES} (the exact model holds |S|^2 entries per action)"
        );
        return Err(FieldError::new(
            field,
            json!(states),
            format!("at most {MAX_MAP_STATES} states"),
            error,
        ));
    }
    Ok(())
}

/// A run's parameters taken together.
pub fn check_run(kind: &RunKind, params: &ParamValues) -> Result<(), FieldError> {
    if !kind.trains_a_network {
        return Ok(());
    }
    let factors = ["num_envs", "num_steps", "hidden_size"];
    let work = factors.iter().map(|&n| params.get(n)).product::<f64>()
        * (params.get("hidden_layers") + 1.0);
    if work > MAX_NETWORK_WORK {
        let error = format!(
            "num_envs x num_steps x hidden_size x (hidden_layers + 1) = {work:.0}, over the limit of {MAX_NETWORK_WORK:.0}: lower num_envs, num_steps, hidden_size or hidden_layers"
        );
        return Err(FieldError::new(
            "params",
            json!(work),
            format!("at most {MAX_NETWORK_WORK:.0}"),
            error,
        ));
    }
    Ok(())
}
