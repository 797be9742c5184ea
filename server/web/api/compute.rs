//! What the labs compute in one request: parameter schemas and the GAE calculator.

use super::ApiError;
use crate::runs::catalogue::FieldError;
use crate::runs::catalogue::Lab;
use axum::Json;
use axum::extract::Path;
use labs::pg::gae::RolloutSegment;
use serde_json::{Value, json};

pub async fn schema(Path(algo): Path<String>) -> Result<Json<Value>, ApiError> {
    let lab =
        Lab::parse(&algo).map_err(|e| FieldError::new("algo", json!(algo), Lab::names(), e))?;
    Ok(Json(json!({ "algo": lab.name(), "params": lab.schema() })))
}

pub async fn gae(body: String) -> Result<Json<Value>, ApiError> {
    let result = RolloutSegment::calculate_json(&body)
        .map_err(|e| FieldError::new("body", Value::Null, "a rollout as in `policylab gae`", e))?;
    Ok(Json(
        serde_json::from_str(&result).expect("the calculator prints JSON"),
    ))
}
