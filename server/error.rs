//! Errors shared by the layers, each the fault of what was asked: a request's field that is
//! wrong (the web answers 400 naming it, the command line names the flag), and the engine's
//! refusal of inputs it cannot work with. The layers' failures have types of their own
//! (`StoreError`, `RecordingError`, `BundleError`), which the web answers as 500.

use labs::params::{ParamError, ParamValues};
use serde::Serialize;
use serde_json::{Value, json};

/// What was wrong with a request: the field, the value and what is allowed.
#[derive(Debug, Clone, PartialEq, Serialize, thiserror::Error)]
#[error("{error}")]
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

/// The engine's refusal of what it was given: demonstrations that do not fit the map, a
/// computation its parameters make impossible. The asker's fault, not the server's.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct Refused(pub String);

impl From<String> for Refused {
    fn from(why: String) -> Self {
        Refused(why)
    }
}

impl From<&str> for Refused {
    fn from(why: &str) -> Self {
        Refused(why.to_string())
    }
}
