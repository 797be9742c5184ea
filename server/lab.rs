//! A lab configuration as the web sends it, checked against the engine's schemas, and the
//! trainer it builds.

use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, GridMap, Gridworld};
use labs::env::maps;
use labs::nn::mlp::Mlp;
use labs::params::{ParamError, ParamValues};
use labs::pg::schema::Algorithm;
use labs::pg::trainer::{PolicyGradient, TrainError, UpdateReport};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use std::collections::BTreeMap;

pub const ENVIRONMENTS: [&str; 2] = ["cartpole", "gridworld"];

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RunRequest {
    pub env: String,
    /// Gridworld: a shipped map's name.
    #[serde(default)]
    pub map: Option<String>,
    /// Gridworld: a map drawn in the editor, as text (takes precedence over `map`).
    #[serde(default)]
    pub map_text: Option<String>,
    pub algo: String,
    #[serde(default)]
    pub params: BTreeMap<String, f64>,
    #[serde(default)]
    pub seed: u64,
}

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

/// A validated configuration.
#[derive(Debug, Clone)]
pub struct RunConfig {
    pub request: RunRequest,
    pub algorithm: Algorithm,
    pub params: ParamValues,
    pub grid: Option<GridMap>,
}

impl RunConfig {
    /// The parameters that differ from the algorithm's defaults, as (name, value).
    pub fn changed_params(&self) -> Vec<(&'static str, f64)> {
        let defaults = self.algorithm.default_params();
        self.params
            .iter()
            .zip(defaults.iter())
            .filter(|(set, default)| set.1 != default.1)
            .map(|(set, _)| set)
            .collect()
    }

    /// The configuration in one line: seed, map and changed parameters.
    pub fn describe(&self) -> String {
        let mut parts = vec![format!("seed {}", self.request.seed)];
        if self.grid.is_some() {
            parts.push(format!(
                "map {}",
                self.request.map.as_deref().unwrap_or("drawn")
            ));
        }
        parts.extend(
            self.changed_params()
                .into_iter()
                .map(|(name, value)| format!("{name}={value}")),
        );
        parts.join(", ")
    }
}

impl RunRequest {
    /// Checks the request; `saved_map` finds a map users saved, by name.
    pub fn validate(
        &self,
        saved_map: &dyn Fn(&str) -> Option<String>,
    ) -> Result<RunConfig, FieldError> {
        let algorithm: Algorithm = self.algo.parse().map_err(|e: String| {
            let names = Algorithm::ALL.map(|a| a.name()).join(", ");
            FieldError::new("algo", json!(self.algo), names, e)
        })?;
        let grid = match self.env.as_str() {
            "cartpole" => None,
            "gridworld" => Some(self.grid_map(saved_map)?),
            other => {
                return Err(FieldError::new(
                    "env",
                    json!(other),
                    ENVIRONMENTS.join(", "),
                    format!("unknown environment '{other}'"),
                ));
            }
        };
        let mut params = algorithm.default_params();
        for (name, &value) in &self.params {
            params
                .set(name, value)
                .map_err(|e| FieldError::from_param(name, value, e, &params))?;
        }
        Ok(RunConfig {
            request: self.clone(),
            algorithm,
            params,
            grid,
        })
    }

    fn grid_map(&self, saved_map: &dyn Fn(&str) -> Option<String>) -> Result<GridMap, FieldError> {
        let parse = |field: &str, text: &str| {
            GridMap::parse(text).map_err(|e| {
                FieldError::new(field, json!(text), "a map of . # S G X", e.to_string())
            })
        };
        if let Some(text) = &self.map_text {
            return parse("map_text", text);
        }
        let name = self.map.as_deref().unwrap_or("small");
        if let Some(map) = maps::named(name) {
            return Ok(map);
        }
        let text = saved_map(name).ok_or_else(|| {
            let allowed = format!("{} or a saved map", maps::NAMES.join(", "));
            FieldError::new("map", json!(name), allowed, format!("unknown map '{name}'"))
        })?;
        parse("map", &text)
    }
}

/// A trainer on either environment.
pub enum AnyTrainer {
    CartPole(PolicyGradient<CartPole>),
    Gridworld(PolicyGradient<Gridworld>),
}

impl AnyTrainer {
    pub fn new(config: &RunConfig) -> AnyTrainer {
        let (algorithm, params, seed) =
            (config.algorithm, config.params.clone(), config.request.seed);
        match &config.grid {
            None => AnyTrainer::CartPole(PolicyGradient::new(
                algorithm,
                params,
                CartPole::default(),
                seed,
            )),
            Some(map) => AnyTrainer::Gridworld(PolicyGradient::new(
                algorithm,
                params,
                Gridworld::new(map.clone(), Features::OneHot),
                seed,
            )),
        }
    }

    pub fn step(&mut self) -> Result<UpdateReport, TrainError> {
        match self {
            AnyTrainer::CartPole(t) => t.step(),
            AnyTrainer::Gridworld(t) => t.step(),
        }
    }

    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        match self {
            AnyTrainer::CartPole(t) => t.set_param(name, value),
            AnyTrainer::Gridworld(t) => t.set_param(name, value),
        }
    }

    pub fn params(&self) -> &ParamValues {
        match self {
            AnyTrainer::CartPole(t) => t.params(),
            AnyTrainer::Gridworld(t) => t.params(),
        }
    }

    /// A copy of the current policy network, for the animation.
    pub fn policy(&mut self) -> Mlp<f32> {
        match self {
            AnyTrainer::CartPole(t) => t.learner().policy.clone(),
            AnyTrainer::Gridworld(t) => t.learner().policy.clone(),
        }
    }

    /// Gridworld: the value of every state, the policy's action probabilities and how often
    /// the last rollout visited each state.
    pub fn grid_snapshot(&mut self) -> Option<GridSnapshot> {
        let AnyTrainer::Gridworld(trainer) = self else {
            return None;
        };
        Some(GridSnapshot {
            policy: trainer.policy_table(),
            values: trainer.state_values(),
            visits: trainer.rollout_visits(),
        })
    }
}

/// A gridworld trainer's view of its states after an update.
pub struct GridSnapshot {
    pub policy: nalgebra::DMatrix<f64>,
    pub values: Vec<f32>,
    pub visits: Vec<u32>,
}

/// Row and column change of each action, for drawing the policy.
const ARROW_DIRECTIONS: [(f32, f32); 4] = [(0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)];

impl GridSnapshot {
    /// The event the lab page draws.
    pub fn event(&self) -> Value {
        let rows: Vec<Vec<f64>> = self
            .policy
            .row_iter()
            .map(|r| r.iter().copied().collect())
            .collect();
        json!({ "type": "grid", "values": self.values, "policy": rows, "visits": self.visits })
    }

    /// The same as pictures on the map's grid, for the recording.
    pub fn picture(&self, map: &GridMap) -> crate::recorder::GridPicture {
        let layout = labs::env::gridworld::GridLayout::new(map.clone());
        let mut values = vec![f32::NAN; map.height * map.width];
        let mut visits = values.clone();
        let mut arrows = Vec::new();
        for (s, &(r, c)) in layout.positions.iter().enumerate() {
            values[r * map.width + c] = self.values[s];
            visits[r * map.width + c] = self.visits[s] as f32;
            let (dx, dy) = (0..4).fold((0.0, 0.0), |(x, y), a| {
                let p = self.policy[(s, a)] as f32;
                (
                    x + p * ARROW_DIRECTIONS[a].0 * 0.45,
                    y + p * ARROW_DIRECTIONS[a].1 * 0.45,
                )
            });
            arrows.push((c as f32 + 0.5, r as f32 + 0.5, dx, dy));
        }
        crate::recorder::GridPicture {
            rows: map.height,
            cols: map.width,
            values,
            visits,
            arrows,
        }
    }
}
