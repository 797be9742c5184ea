//! A run request as the web or the command line sends it, checked against its kind's schema
//! (the registry declares the kinds), and the job it builds.

use super::registry::{self, Environment, JobInputs, RunKind};
use crate::error::{FieldError, Refused};
use labs::env::gridworld::GridMap;
use labs::env::maps;
use labs::imitation::trajectory::Trajectory;
use labs::irl::lab::FeatureSet;
use labs::job::Job;
use labs::params::ParamValues;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use std::collections::BTreeMap;

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RunRequest {
    pub env: String,
    /// Gridworld: a shipped map's name (none: the lab's own, the one its page opens on).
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
    /// bc, irl and gail: the saved demonstrations (ids) to learn from, instead of the scripted
    /// expert's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub demonstrations: Option<Vec<i64>>,
    /// irl and apprenticeship: the state features the reward is linear in (onehot, coords, celltype, or several
    /// joined by commas; the lab's own when not given).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub features: Option<String>,
    /// irl: a changed map (shipped or saved, by name) to take the recovered reward to at the
    /// end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transfer_map: Option<String>,
    /// Milliseconds the run waits after every step from its first one (a page's "lecture
    /// pace"); a `train_delay_ms` control changes it later. None: full speed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub train_delay_ms: Option<u64>,
}

/// Demonstrations a behavioral-cloning run learns from: the file they export as (which a
/// bundle carries, for `policylab train --demos`) and its trajectories.
#[derive(Debug, Clone)]
pub struct Demonstrations {
    /// Where they were recorded, when the file says (a bare `{"trajectories": [...]}` does not).
    pub env: Option<String>,
    pub map_text: Option<String>,
    pub file: Value,
    pub trajectories: Vec<Trajectory>,
}

/// A validated configuration.
#[derive(Debug, Clone)]
pub struct RunConfig {
    pub request: RunRequest,
    pub lab: &'static RunKind,
    pub env: Environment,
    pub params: ParamValues,
    pub grid: Option<GridMap>,
    pub demonstrations: Option<Demonstrations>,
    /// irl: the reward's features.
    pub features: FeatureSet,
    /// irl: the changed map the recovered reward is taken to.
    pub transfer: Option<GridMap>,
}

impl RunConfig {
    /// Gives a behavioral-cloning run the demonstrations it learns from, once they are known to
    /// be of its environment and map.
    pub fn learn_from(&mut self, demonstrations: Demonstrations) -> Result<(), FieldError> {
        let refuse = |why: String| {
            FieldError::new(
                "demonstrations",
                json!(self.request.demonstrations),
                format!(
                    "demonstrations of the run's environment and map, for {}",
                    registry::learning_from_demonstrations()
                ),
                why,
            )
        };
        if !self.lab.learns_from_demonstrations {
            return Err(refuse(format!(
                "{} does not learn from saved demonstrations; {} do",
                self.lab.name,
                registry::learning_from_demonstrations()
            )));
        }
        if let Some(env) = demonstrations.env.as_deref()
            && env != self.env.name()
        {
            return Err(refuse(format!(
                "they were recorded on {env}, and the run is on {}",
                self.env.name()
            )));
        }
        if let Some(text) = &demonstrations.map_text {
            let recorded_on = GridMap::parse(text)
                .map_err(|e| refuse(format!("their map does not parse: {e}")))?;
            if Some(recorded_on) != self.grid {
                return Err(refuse(
                    "they were recorded on another map than the run's".to_string(),
                ));
            }
        }
        self.demonstrations = Some(demonstrations);
        Ok(())
    }

    /// The parameters that differ from the lab's defaults, as (name, value).
    pub fn changed_params(&self) -> Vec<(&'static str, f64)> {
        let defaults = self.lab.default_params(self.env);
        self.params
            .iter()
            .zip(defaults.iter())
            .filter(|(set, default)| set.1 != default.1)
            .map(|(set, _)| set)
            .collect()
    }

    /// The name a run goes by: environment, map, algorithm and seed.
    pub fn title(&self) -> String {
        let map = self
            .grid
            .as_ref()
            .map(|_| format!(" ({})", self.map_name().unwrap_or("drawn map")))
            .unwrap_or_default();
        format!(
            "{}{map} {} seed {}",
            self.request.env, self.lab.name, self.request.seed
        )
    }

    /// The shipped map's name, when the run's map is one.
    pub fn map_name(&self) -> Option<&str> {
        let map = self.grid.as_ref()?;
        self.request
            .map
            .as_deref()
            .filter(|name| maps::named(name).as_ref() == Some(map))
    }

    /// The job this configuration runs.
    pub fn job(&self) -> Result<Box<dyn Job>, Refused> {
        self.lab.job(&JobInputs {
            kind: self.lab,
            params: &self.params,
            seed: self.request.seed,
            grid: self.grid.as_ref(),
            demonstrations: self
                .demonstrations
                .as_ref()
                .map(|d| d.trajectories.as_slice()),
            features: &self.features,
            transfer: self.transfer.as_ref(),
        })
    }
}

impl RunRequest {
    /// Checks the request; `saved_map` finds a map users saved, by name.
    pub fn validate(
        &self,
        saved_map: &dyn Fn(&str) -> Result<String, String>,
    ) -> Result<RunConfig, FieldError> {
        let lab = registry::run_kind(&self.algo)?;
        let env = Environment::parse(&self.env)?;
        if !lab.runs_on(env) {
            return Err(FieldError::new(
                "env",
                json!(self.env),
                "gridworld",
                format!("{} needs a gridworld's exact model", lab.name),
            ));
        }
        let grid = match env {
            Environment::CartPole => None,
            Environment::Gridworld => Some(self.grid_map(lab, saved_map)?),
        };
        let features = FeatureSet::parse(
            self.features
                .as_deref()
                .or(lab.default_features)
                .unwrap_or(labs::irl::lab::IRL_OPENING.features),
        )
        .map_err(|e| FieldError::new("features", json!(self.features), FeatureSet::NAMES, e))?;
        let params = with_params(lab.schema(env), &self.params)?;
        super::budget::check_run(lab, &params)?;
        if let Some(ms) = self.train_delay_ms {
            train_delay("train_delay_ms", ms as f64)?;
        }
        Ok(RunConfig {
            request: self.clone(),
            lab,
            env,
            params,
            grid,
            demonstrations: None,
            features,
            transfer: self
                .transfer_map
                .as_deref()
                .map(|name| {
                    find_map(name, saved_map).map_err(|e| FieldError {
                        field: "transfer_map".into(),
                        ..e
                    })
                })
                .transpose()?,
        })
    }

    fn grid_map(
        &self,
        lab: &RunKind,
        saved_map: &dyn Fn(&str) -> Result<String, String>,
    ) -> Result<GridMap, FieldError> {
        if let Some(text) = &self.map_text {
            return parse_map("map_text", text);
        }
        find_map(self.map.as_deref().unwrap_or(lab.default_map), saved_map)
    }
}

/// A schema's defaults with the `given` parameters set, or the first one that is wrong.
pub fn with_params(
    schema: Vec<labs::params::ParamSpec>,
    given: &BTreeMap<String, f64>,
) -> Result<ParamValues, FieldError> {
    let mut params = ParamValues::defaults(schema);
    params
        .set_all(given.iter().map(|(name, &value)| (name.as_str(), value)))
        .map_err(|(name, value, e)| FieldError::from_param(&name, value, e, &params))?;
    Ok(params)
}

/// The longest wait after a step a run may be asked for, in milliseconds.
pub const MAX_TRAIN_DELAY_MS: u64 = 10_000;

/// A training delay asked for in milliseconds, within the server's range.
pub fn train_delay(field: &str, ms: f64) -> Result<u64, FieldError> {
    if !(0.0..=MAX_TRAIN_DELAY_MS as f64).contains(&ms) {
        return Err(FieldError::new(
            field,
            json!(ms),
            format!("0 to {MAX_TRAIN_DELAY_MS}"),
            "training delay out of range",
        ));
    }
    Ok(ms as u64)
}

/// A map a user sent (or saved), parsed and within the server's budget.
pub fn parse_map(field: &str, text: &str) -> Result<GridMap, FieldError> {
    super::budget::check_map_text(field, text)?;
    let map = GridMap::parse(text)
        .map_err(|e| FieldError::new(field, json!(text), "a map of . # S G X", e.to_string()))?;
    super::budget::check_map(field, &map)?;
    Ok(map)
}

/// A shipped map by name, or else the text `saved_map` finds under that name (a saved map on
/// the server, a map file on the command line), or what it is not (`a saved map`).
pub fn find_map(
    name: &str,
    saved_map: &dyn Fn(&str) -> Result<String, String>,
) -> Result<GridMap, FieldError> {
    if let Some(map) = maps::named(name) {
        return Ok(map);
    }
    let text = saved_map(name).map_err(|why| {
        let shipped = maps::NAMES.join(", ");
        FieldError::new(
            "map",
            json!(name),
            format!("{shipped} or a saved map"),
            format!("'{name}' is neither a shipped map ({shipped}) nor {why}"),
        )
    })?;
    parse_map("map", &text).map_err(|e| FieldError {
        error: format!("{name}: {}", e.error),
        ..e
    })
}
