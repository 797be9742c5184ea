//! The policy-gradient trainer as a lab job: one update per step, the update's scalars, the
//! gridworld's value map, visits and policy after each update, and the policy to animate.

use super::schema::Algorithm;
use super::trainer::{PolicyGradient, UpdateReport, scalars_of};
use crate::env::cartpole::CartPole;
use crate::env::gridworld::Gridworld;
use crate::job::{
    Animation, EnvAnimation, GridLayer, GridLayers, Job, JobError, Policy, ScalarSpec, StepReport,
    View, ViewKind, ViewSpec, Watchable,
};
use crate::nn::categorical;
use crate::nn::mlp::{Mlp, Tape};
use crate::params::{ParamError, ParamValues};
use std::sync::Arc;

/// What an environment shows of a policy-gradient run: its view (the animation's, by the same
/// name), and what each update adds to it.
pub trait TrainingViews: Watchable + Sized {
    const TRAINING_VIEW: ViewSpec;
    fn update_views(trainer: &mut PolicyGradient<Self>) -> Vec<(&'static str, View)>;
}

impl TrainingViews for CartPole {
    const TRAINING_VIEW: ViewSpec = CartPole::VIEW;

    fn update_views(_: &mut PolicyGradient<Self>) -> Vec<(&'static str, View)> {
        Vec::new()
    }
}

impl TrainingViews for Gridworld {
    const TRAINING_VIEW: ViewSpec = ViewSpec {
        name: Gridworld::VIEW.name,
        label: "values, visits and the policy, with the agent",
        kind: ViewKind::Grid(&[
            GridLayer::Values,
            GridLayer::Visits,
            GridLayer::Policy,
            GridLayer::Agent,
        ]),
    };

    fn update_views(trainer: &mut PolicyGradient<Self>) -> Vec<(&'static str, View)> {
        let policy = trainer.policy_table();
        let layers = GridLayers {
            values: Some(trainer.state_values().iter().map(|&v| v.into()).collect()),
            visits: Some(trainer.rollout_visits().iter().map(|&n| n.into()).collect()),
            policy: Some(
                policy
                    .row_iter()
                    .map(|r| r.iter().copied().collect())
                    .collect(),
            ),
            ..GridLayers::default()
        };
        vec![(Self::TRAINING_VIEW.name, View::Grid(layers))]
    }
}

pub struct PolicyGradientJob<E: TrainingViews> {
    trainer: PolicyGradient<E>,
    prototype: E,
    scalars: Vec<ScalarSpec>,
    views: [ViewSpec; 1],
}

impl<E: TrainingViews> PolicyGradientJob<E> {
    pub fn new(algorithm: Algorithm, params: ParamValues, prototype: E, seed: u64) -> Self {
        PolicyGradientJob {
            trainer: PolicyGradient::new(algorithm, params, prototype.clone(), seed),
            prototype,
            scalars: scalars_of(algorithm),
            views: [E::TRAINING_VIEW],
        }
    }
}

/// A report of `algorithm`'s as the job's step: progress in environment steps, the run ends at
/// `total_steps`.
pub fn step_report(algorithm: Algorithm, report: &UpdateReport, total_steps: f64) -> StepReport {
    StepReport {
        progress: report.env_steps,
        scalars: report.scalars_for(algorithm),
        detail: serde_json::to_value(report).expect("reports serialise"),
        views: Vec::new(),
        logs: Vec::new(),
        ended: (report.env_steps as f64 >= total_steps)
            .then(|| format!("trained for {} environment steps", report.env_steps)),
    }
}

impl<E: TrainingViews> Job for PolicyGradientJob<E> {
    fn progress_name(&self) -> &'static str {
        "env_steps"
    }

    fn scalars(&self) -> &[ScalarSpec] {
        &self.scalars
    }

    fn views(&self) -> &[ViewSpec] {
        &self.views
    }

    fn params(&self) -> &ParamValues {
        self.trainer.params()
    }

    fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        self.trainer.set_param(name, value)
    }

    fn step(&mut self) -> Result<StepReport, JobError> {
        let report = self.trainer.step().map_err(|e| JobError(e.to_string()))?;
        let total_steps = self.trainer.params().get("total_steps");
        let mut step = step_report(self.trainer.algorithm(), &report, total_steps);
        step.views = E::update_views(&mut self.trainer);
        Ok(step)
    }

    fn animation(&self) -> Option<Box<dyn Animation>> {
        Some(Box::new(EnvAnimation::new(self.prototype.clone())))
    }

    fn policy(&mut self) -> Option<Arc<dyn Policy>> {
        Some(Arc::new(NetworkPolicy(
            self.trainer.learner().policy.clone(),
        )))
    }
}

/// A copy of the policy network, acting on its own.
pub(crate) struct NetworkPolicy(pub(crate) Mlp<f32>);

impl Policy for NetworkPolicy {
    fn log_probs(&self, obs: &[f32], out: &mut [f32]) {
        let mut tape = Tape::default();
        self.0.forward(obs, 1, &mut tape);
        categorical::log_softmax(tape.output(), out.len(), out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gridworld_job_reports_every_declared_scalar_and_its_maps() {
        let map = crate::env::maps::named("small").unwrap();
        let mut params = Algorithm::PpoClip.default_params();
        params.set("total_steps", 512.0).unwrap();
        let prototype = Gridworld::new(map, crate::env::gridworld::Features::OneHot);
        let states = prototype.layout().n_states();
        let mut job = PolicyGradientJob::new(Algorithm::PpoClip, params, prototype, 3);
        let step = job.step().unwrap();
        assert_eq!(step.scalars.len(), job.scalars().len());
        assert_eq!(step.progress, 256, "8 environments x 32 steps");
        let View::Grid(layers) = &step.views[0].1 else {
            panic!("a gridworld update shows the grid, not {:?}", step.views[0]);
        };
        assert_eq!(layers.values.as_ref().unwrap().len(), states);
        let visits: f64 = layers.visits.as_ref().unwrap().iter().sum();
        assert_eq!(
            visits, 256.0,
            "every sample of the rollout is in some state"
        );
        assert!(step.ended.is_none());
        assert!(job.step().unwrap().ended.is_some(), "512 steps end the run");
    }
}
