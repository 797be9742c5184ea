//! A lab job: anything a lab executes step by step (a policy-gradient trainer, value
//! iteration, behavioral cloning, DAgger, MaxEnt IRL, apprenticeship learning, GAIL). A job declares once which scalars and views it reports; each
//! `step()` does one unit of work and returns their values. Whoever drives the job (the run
//! manager, the command line, a test) reads the declarations, so a new lab needs no list of
//! metric names anywhere else.

use crate::Rng;
use crate::env::{Env, EnvError};
use crate::nn::categorical;
use crate::params::{ParamError, ParamValues};
use serde::Serialize;
use std::sync::Arc;

/// One scalar a job reports: its stable name (the recording's `train/<name>`, the CSV column),
/// what a chart calls it, and the chart it shares with related scalars.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScalarSpec {
    pub name: &'static str,
    pub label: &'static str,
    pub group: &'static str,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ViewKind {
    /// A gridworld, and the layers drawn on it.
    Grid(&'static [GridLayer]),
    /// CartPole's state, drawn as a cart and a pole.
    CartPole,
    /// Whole CartPole episodes of a clone, each marked where it left the demonstrated states.
    CartPoleReplays,
}

/// One layer of a gridworld view, drawn on the page and in the recording alike.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GridLayer {
    /// V(s), a heatmap.
    Values,
    /// How often each state is visited (counted or expected), a heatmap.
    Visits,
    /// A reward, which has a sign: a heatmap diverging about zero.
    Reward,
    /// pi(a | s), an arrow per action.
    Policy,
    /// States framed, named by what they are (`labelled`, `undemonstrated`).
    Framed(&'static str),
    /// The animated agent.
    Agent,
}

impl GridLayer {
    /// The heatmap layers: those a colour scale is drawn for.
    pub fn is_heatmap(self) -> bool {
        matches!(
            self,
            GridLayer::Values | GridLayer::Visits | GridLayer::Reward
        )
    }
}

/// One view a job shows, named by its entity path (for example `env/grid`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ViewSpec {
    pub name: &'static str,
    pub label: &'static str,
    pub kind: ViewKind,
}

impl ViewSpec {
    /// The gridworld layers the view declares (none for CartPole).
    pub fn grid_layers(&self) -> &'static [GridLayer] {
        match self.kind {
            ViewKind::Grid(layers) => layers,
            ViewKind::CartPole | ViewKind::CartPoleReplays => &[],
        }
    }
}

/// Gridworld layers, each indexed by the layout's state numbers (walls have none).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct GridLayers {
    pub values: Option<Vec<f64>>,
    pub visits: Option<Vec<f64>>,
    pub reward: Option<Vec<f64>>,
    /// Action probabilities per state, in the order up, right, down, left.
    pub policy: Option<Vec<Vec<f64>>>,
    pub highlighted: Vec<usize>,
    /// The rows of the map the layers are on, when it is not the run's own (a changed map the
    /// result is taken to); its states number its non-wall cells row by row.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rows: Option<Vec<String>>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum View {
    Grid(GridLayers),
    CartPole {
        state: [f64; 4],
    },
    CartPoleReplays {
        replays: Vec<CartPoleReplay>,
    },
    /// Where the animated agent stands on a gridworld: a state of the layout.
    Agent {
        state: usize,
    },
}

/// One episode of a CartPole clone: its observations, and the first step outside the states
/// its demonstrations cover (None: it stayed inside).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct CartPoleReplay {
    pub states: Vec<Vec<f32>>,
    pub leaves_at: Option<usize>,
}

/// What one step of a job produced.
#[derive(Debug, Clone)]
pub struct StepReport {
    /// The step's position on the job's progress axis (environment steps, sweeps, iterations).
    pub progress: u64,
    /// One value per declared scalar, in declaration order; None where it does not apply.
    pub scalars: Vec<Option<f64>>,
    /// Everything else the step measured, for the lab page and the JSON output.
    pub detail: serde_json::Value,
    /// The declared views this step updated.
    pub views: Vec<(&'static str, View)>,
    pub logs: Vec<String>,
    /// Set on the job's last step: why it ended.
    pub ended: Option<String>,
}

/// Why a step failed; the job cannot go on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct JobError(pub String);

/// A policy that can act, detached from the job that learns it (for animation).
pub trait Policy: Send + Sync {
    /// Log-probabilities of every action for one observation.
    fn log_probs(&self, obs: &[f32], out: &mut [f32]);
}

/// One animation step: what the environment looks like after the action.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub view: View,
    pub action: usize,
    /// The episode ended with this step; the next frame starts a new one.
    pub episode_ended: bool,
}

/// An environment played at watchable speed by the job's latest policy.
pub trait Animation: Send {
    fn seconds_per_step(&self) -> f64;
    /// The view the frames belong to (for example `env/cartpole`).
    fn view(&self) -> ViewSpec;
    fn advance(&mut self, policy: &dyn Policy, rng: &mut Rng) -> Result<Frame, EnvError>;
}

/// An environment that can be watched: how long a step lasts on screen and what it shows.
pub trait Watchable: Env {
    const SECONDS_PER_STEP: f64;
    const VIEW: ViewSpec;
    fn frame(&self) -> View;
}

/// Any watchable environment, played by sampling the policy.
pub struct EnvAnimation<E> {
    env: E,
    obs: Vec<f32>,
    log_probs: Vec<f32>,
    started: bool,
}

impl<E: Watchable> EnvAnimation<E> {
    pub fn new(env: E) -> Self {
        let (obs, log_probs) = (vec![0.0; env.obs_dim()], vec![0.0; env.n_actions()]);
        EnvAnimation {
            env,
            obs,
            log_probs,
            started: false,
        }
    }
}

impl<E: Watchable> Animation for EnvAnimation<E> {
    fn seconds_per_step(&self) -> f64 {
        E::SECONDS_PER_STEP
    }

    fn view(&self) -> ViewSpec {
        E::VIEW
    }

    fn advance(&mut self, policy: &dyn Policy, rng: &mut Rng) -> Result<Frame, EnvError> {
        if !self.started {
            self.env.reset(rng);
            self.started = true;
        }
        self.env.write_obs(&mut self.obs);
        policy.log_probs(&self.obs, &mut self.log_probs);
        let action = categorical::sample(&self.log_probs, rng);
        let outcome = self.env.step(action, rng)?;
        let view = self.env.frame();
        if outcome.episode_ended() {
            self.env.reset(rng);
        }
        Ok(Frame {
            view,
            action,
            episode_ended: outcome.episode_ended(),
        })
    }
}

/// What a run's job declared it reports: the names every viewer, file and recording use.
#[derive(Debug, Clone, Serialize)]
pub struct JobOutline {
    pub progress: &'static str,
    pub scalars: Vec<ScalarSpec>,
    pub views: Vec<ViewSpec>,
}

impl JobOutline {
    /// What `job` declares, and the view its animation plays in when it declares none by that
    /// name.
    pub fn of(job: &dyn Job) -> JobOutline {
        let mut views = job.views().to_vec();
        if let Some(animation) = job.animation().map(|a| a.view())
            && !views.iter().any(|v| v.name == animation.name)
        {
            views.push(animation);
        }
        JobOutline {
            progress: job.progress_name(),
            scalars: job.scalars().to_vec(),
            views,
        }
    }
}

pub trait Job: Send {
    /// Name of the progress axis (the `step` timeline and the CSV's second column).
    fn progress_name(&self) -> &'static str;
    fn scalars(&self) -> &[ScalarSpec];
    fn views(&self) -> &[ViewSpec];
    fn params(&self) -> &ParamValues;
    /// Changes a live parameter; it applies from the next step.
    fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError>;
    fn step(&mut self) -> Result<StepReport, JobError>;
    /// The environment the job's policy can be watched in, if it has one.
    fn animation(&self) -> Option<Box<dyn Animation>> {
        None
    }
    /// A snapshot of the current policy for the animation.
    fn policy(&mut self) -> Option<Arc<dyn Policy>> {
        None
    }
}

impl ScalarSpec {
    pub const fn new(name: &'static str, label: &'static str, group: &'static str) -> Self {
        ScalarSpec { name, label, group }
    }
}

/// The declared scalars that are finite, by name.
pub fn named_scalars<'a>(
    specs: &'a [ScalarSpec],
    values: &'a [Option<f64>],
) -> impl Iterator<Item = (&'static str, f64)> + 'a {
    specs
        .iter()
        .zip(values)
        .filter_map(|(spec, value)| value.filter(|v| v.is_finite()).map(|v| (spec.name, v)))
}
