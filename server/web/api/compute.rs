//! What the labs compute in one request: parameter schemas and the GAE calculator.

use super::ApiError;
use crate::error::FieldError;
use crate::runs::registry::{self, Environment};
use axum::Json;
use axum::extract::{Path, Query};
use labs::pg::gae::RolloutSegment;
use serde::Deserialize;
use serde_json::{Value, json};

#[derive(Debug, Deserialize)]
pub struct SchemaQuery {
    #[serde(default = "cartpole")]
    env: String,
}

fn cartpole() -> String {
    Environment::CartPole.name().to_string()
}

/// `GET /api/schema/{algo}?env=gridworld`: the parameters with their defaults on that
/// environment (CartPole when not given).
pub async fn schema(
    Path(algo): Path<String>,
    Query(query): Query<SchemaQuery>,
) -> Result<Json<Value>, ApiError> {
    let lab = registry::run_kind(&algo)?;
    let env = Environment::parse(&query.env)?;
    Ok(Json(
        json!({ "algo": lab.name, "env": env.name(), "params": lab.schema(env) }),
    ))
}

pub async fn gae(body: String) -> Result<Json<Value>, ApiError> {
    let result = RolloutSegment::calculate_json(&body)
        .map_err(|e| FieldError::new("body", Value::Null, "a rollout as in `policylab gae`", e))?;
    Ok(Json(
        serde_json::from_str(&result).expect("the calculator prints JSON"),
    ))
}
