//! Errors shared by the layers: what was wrong with a request, named by its field, so that the
//! web answers it as 400 with the field and the command line names the flag.

use labs::params::{ParamError, ParamValues};
use serde::Serialize;
use serde_json::{Value, json};

/// What was wrong with a request: the field, the value and what is allowed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldError {
    pub field: String,
    pub value: Value,
    pub allowed: String,
    pub error: String,
}

impl FieldError {
    pub fn new(
        field: impl Into<String>,
        value: Value,
        allowed: impl Into<String>,
        error: impl Into<String>,
    ) -> Self {
        FieldError {
            field: field.into(),
            value,
            allowed: allowed.into(),
            error: error.into(),
        }
    }

    pub fn from_param(field: &str, value: f64, error: ParamError, params: &ParamValues) -> Self {
        let allowed = match params.spec(field) {
            Ok(spec) => format!("{} to {}", spec.min, spec.max),
            Err(_) => params
                .schema()
                .iter()
                .map(|s| s.name)
                .collect::<Vec<_>>()
                .join(", "),
        };
        FieldError::new(
            format!("params.{field}"),
            json!(value),
            allowed,
            error.to_string(),
        )
    }
}
