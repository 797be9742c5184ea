//! The one place that says which labs, environments and maps exist: a run request as the web
//! or the command line sends it, checked against the lab's schema, and the job it builds.

use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, GridLayout, GridMap, Gridworld};
use labs::env::maps;
use labs::imitation::job::{BcJob, DaggerJob};
use labs::imitation::lab::{ImitationLab, Setting};
use labs::imitation::trajectory::Trajectory;
use labs::irl::gail;
use labs::irl::job::{ApprenticeshipJob, IrlJob, gail_on_cartpole, gail_on_gridworld};
use labs::irl::lab as irl;
use labs::irl::lab::FeatureSet;
use labs::job::Job;
use labs::params::{ParamError, ParamSpec, ParamValues};
use labs::pg::job::PolicyGradientJob;
use labs::pg::schema::Algorithm;
use labs::tabular::value_iteration::{self, ValueIterationJob};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use std::collections::BTreeMap;

/// The environments a run can use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Environment {
    CartPole,
    Gridworld,
}

impl Environment {
    pub const ALL: [Environment; 2] = [Environment::CartPole, Environment::Gridworld];

    pub fn name(self) -> &'static str {
        match self {
            Environment::CartPole => "cartpole",
            Environment::Gridworld => "gridworld",
        }
    }

    pub fn names() -> String {
        Self::ALL.map(Self::name).join(", ")
    }

    pub fn parse(name: &str) -> Result<Environment, String> {
        Self::ALL
            .into_iter()
            .find(|e| e.name() == name)
            .ok_or_else(|| format!("unknown environment '{name}' ({})", Self::names()))
    }
}

/// What a run executes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lab {
    PolicyGradient(Algorithm),
    /// Exact value iteration on a gridworld's model, one sweep per step.
    ValueIteration,
    /// Behavioral cloning of the scripted expert, one epoch per step.
    Bc,
    /// DAgger with the scripted expert, one round per step.
    Dagger,
    /// MaxEnt inverse RL on a gridworld, one iteration per step.
    Irl,
    /// GAIL: PPO on a discriminator's reward, one update per step.
    Gail,
    /// Apprenticeship learning by projection on a gridworld, one iteration per step.
    Apprenticeship,
}

impl Lab {
    pub const VALUE_ITERATION: &str = "value-iteration";

    pub fn all() -> Vec<Lab> {
        let mut labs: Vec<Lab> = Algorithm::ALL.map(Lab::PolicyGradient).to_vec();
        labs.extend([
            Lab::ValueIteration,
            Lab::Bc,
            Lab::Dagger,
            Lab::Irl,
            Lab::Gail,
            Lab::Apprenticeship,
        ]);
        labs
    }

    pub fn name(self) -> &'static str {
        match self {
            Lab::PolicyGradient(algorithm) => algorithm.name(),
            Lab::ValueIteration => Self::VALUE_ITERATION,
            Lab::Bc => ImitationLab::Bc.name(),
            Lab::Dagger => ImitationLab::Dagger.name(),
            Lab::Irl => "irl",
            Lab::Gail => "gail",
            Lab::Apprenticeship => "apprenticeship",
        }
    }

    pub fn names() -> String {
        Self::all()
            .into_iter()
            .map(Lab::name)
            .collect::<Vec<_>>()
            .join(", ")
    }

    pub fn parse(name: &str) -> Result<Lab, String> {
        Self::all()
            .into_iter()
            .find(|lab| lab.name() == name)
            .ok_or_else(|| format!("unknown algorithm '{name}' ({})", Self::names()))
    }

    /// The lab's parameters with their defaults on `env`.
    pub fn schema(self, env: Environment) -> Vec<ParamSpec> {
        match (self, env) {
            (Lab::PolicyGradient(algorithm), Environment::CartPole) => algorithm.schema(),
            (Lab::PolicyGradient(algorithm), Environment::Gridworld) => {
                algorithm.gridworld_schema()
            }
            (Lab::ValueIteration, _) => value_iteration::schema(),
            (Lab::Bc, env) => ImitationLab::Bc.schema(env == Environment::Gridworld),
            (Lab::Dagger, env) => ImitationLab::Dagger.schema(env == Environment::Gridworld),
            (Lab::Irl, _) => irl::schema(),
            (Lab::Gail, env) => gail::schema(env == Environment::Gridworld),
            // The page recomputes on every change; a run takes its parameters once.
            (Lab::Apprenticeship, _) => irl::apprenticeship_schema()
                .into_iter()
                .map(|spec| ParamSpec {
                    live: false,
                    ..spec
                })
                .collect(),
        }
    }

    pub fn default_params(self, env: Environment) -> ParamValues {
        ParamValues::defaults(self.schema(env))
    }

    /// The gridworld map its page and command opens on.
    pub fn default_map(self) -> &'static str {
        match self {
            Lab::Bc => ImitationLab::Bc.default_map(),
            Lab::Dagger => ImitationLab::Dagger.default_map(),
            Lab::Apprenticeship => irl::APPRENTICESHIP_OPENING.map,
            _ => "small",
        }
    }

    /// The reward features an inverse-RL run learns with when none are asked for.
    pub fn default_features(self) -> &'static str {
        match self {
            Lab::Apprenticeship => irl::APPRENTICESHIP_OPENING.features,
            _ => irl::IRL_OPENING.features,
        }
    }

    /// Whether the lab runs on this environment.
    pub fn runs_on(self, env: Environment) -> bool {
        matches!(
            self,
            Lab::PolicyGradient(_) | Lab::Bc | Lab::Dagger | Lab::Gail
        ) || env == Environment::Gridworld
    }
}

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
    pub lab: Lab,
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
                "demonstrations of the run's environment and map, for bc, irl, apprenticeship and gail",
                why,
            )
        };
        if !matches!(
            self.lab,
            Lab::Bc | Lab::Irl | Lab::Gail | Lab::Apprenticeship
        ) {
            return Err(refuse(format!(
                "{} does not learn from saved demonstrations; bc, irl, apprenticeship and gail do",
                self.lab.name()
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
            self.request.env,
            self.lab.name(),
            self.request.seed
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
    pub fn job(&self) -> Result<Box<dyn Job>, String> {
        let (params, seed) = (self.params.clone(), self.request.seed);
        Ok(match (self.lab, &self.grid) {
            (Lab::PolicyGradient(algorithm), None) => Box::new(PolicyGradientJob::new(
                algorithm,
                params,
                CartPole::default(),
                seed,
            )),
            (Lab::PolicyGradient(algorithm), Some(map)) => Box::new(PolicyGradientJob::new(
                algorithm,
                params,
                Gridworld::new(map.clone(), Features::OneHot),
                seed,
            )),
            (Lab::ValueIteration, map) => {
                let map = map.clone().expect("validation requires a gridworld");
                Box::new(ValueIterationJob::new(GridLayout::new(map).model(), params))
            }
            (Lab::Irl, map) => {
                let layout = GridLayout::new(map.clone().expect("validation requires a gridworld"));
                let demonstrations = self.demonstrations.as_ref().map(|d| d.trajectories.clone());
                let changed = self.transfer.clone().map(GridLayout::new);
                let job =
                    IrlJob::new(&layout, self.features.clone(), demonstrations, params, seed)?;
                Box::new(job.transferred_to(changed))
            }
            (Lab::Apprenticeship, map) => {
                let layout = GridLayout::new(map.clone().expect("validation requires a gridworld"));
                let demonstrations = self.demonstrations.as_ref().map(|d| d.trajectories.clone());
                let features = self.features.clone();
                Box::new(ApprenticeshipJob::new(
                    &layout,
                    features,
                    demonstrations,
                    params,
                    seed,
                )?)
            }
            (Lab::Gail, map) => {
                let demonstrations = self.demonstrations.as_ref().map(|d| d.trajectories.clone());
                match map {
                    Some(map) => {
                        let layout = GridLayout::new(map.clone());
                        Box::new(gail_on_gridworld(&layout, demonstrations, params, seed)?)
                    }
                    None => Box::new(gail_on_cartpole(demonstrations, params, seed)?),
                }
            }
            (lab @ (Lab::Bc | Lab::Dagger), map) => {
                let layout = map.clone().map(GridLayout::new);
                let demonstrations = self.demonstrations.as_ref().map(|d| d.trajectories.clone());
                let setting = match &layout {
                    Some(layout) => Setting::Gridworld {
                        layout,
                        demonstrations,
                    },
                    None => Setting::CartPole { demonstrations },
                };
                if lab == Lab::Bc {
                    Box::new(BcJob::new(setting, params, seed)?)
                } else {
                    Box::new(DaggerJob::new(setting, params, seed)?)
                }
            }
        })
    }
}

impl RunRequest {
    /// Checks the request; `saved_map` finds a map users saved, by name.
    pub fn validate(
        &self,
        saved_map: &dyn Fn(&str) -> Result<String, String>,
    ) -> Result<RunConfig, FieldError> {
        let lab = Lab::parse(&self.algo)
            .map_err(|e| FieldError::new("algo", json!(self.algo), Lab::names(), e))?;
        let env = Environment::parse(&self.env)
            .map_err(|e| FieldError::new("env", json!(self.env), Environment::names(), e))?;
        if !lab.runs_on(env) {
            return Err(FieldError::new(
                "env",
                json!(self.env),
                "gridworld",
                format!("{} needs a gridworld's exact model", lab.name()),
            ));
        }
        let grid = match env {
            Environment::CartPole => None,
            Environment::Gridworld => Some(self.grid_map(lab, saved_map)?),
        };
        let features = FeatureSet::parse(
            self.features.as_deref().unwrap_or(lab.default_features()),
        )
        .map_err(|e| FieldError::new("features", json!(self.features), FeatureSet::NAMES, e))?;
        let mut params = lab.default_params(env);
        for (name, &value) in &self.params {
            params
                .set(name, value)
                .map_err(|e| FieldError::from_param(name, value, e, &params))?;
        }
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
        lab: Lab,
        saved_map: &dyn Fn(&str) -> Result<String, String>,
    ) -> Result<GridMap, FieldError> {
        if let Some(text) = &self.map_text {
            return parse_map("map_text", text);
        }
        find_map(self.map.as_deref().unwrap_or(lab.default_map()), saved_map)
    }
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
