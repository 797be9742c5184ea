//! MaxEnt IRL and GAIL as jobs on the run interface: one iteration (IRL) or one PPO update
//! (GAIL) per step, streamed, recorded and exported like a policy-gradient run.
//!
//! MaxEnt IRL: The maps (the recovered reward with the soft-optimal
//! policy, the learner's visits) are sent on the first step, every tenth and the last; the
//! first step's detail also holds the map's true reward and the demonstrations' visits, and the
//! last step's the whole summary.

use super::gail::{Gail, GailReport};
use super::lab::FeatureSet;
use super::lab::IrlSession;
use crate::env::cartpole::CartPole;
use crate::env::gridworld::{Features, GridLayout, Gridworld};
use crate::imitation::experts::{GridExpert, demonstrate_cartpole};
use crate::imitation::lab::checked;
use crate::imitation::trajectory::Trajectory;
use crate::job::{
    Animation, EnvAnimation, GridLayer, GridLayers, Job, JobError, Policy, ScalarSpec, StepReport,
    View, ViewKind, ViewSpec, Watchable, named_scalars,
};
use crate::params::{ParamError, ParamValues};
use crate::pg::job::NetworkPolicy;
use crate::{stream, stream_rng};
use std::sync::Arc;

const SCALARS: [ScalarSpec; 3] = [
    ScalarSpec {
        name: "log_likelihood",
        label: "log-likelihood of a demonstration",
        group: "log-likelihood",
    },
    ScalarSpec {
        name: "gradient_norm",
        label: "||mu_E - mu(pi)||",
        group: "feature gap",
    },
    ScalarSpec {
        name: "visitation_gap",
        label: "largest visit gap",
        group: "visit gap",
    },
];

/// The page's four maps, in its order: what is learned and, beside it, what it is learned
/// toward (drawn once, at the first iteration).
const VIEWS: [ViewSpec; 5] = [
    ViewSpec {
        name: "irl/reward",
        label: "recovered reward over the floor, and the soft-optimal policy",
        kind: ViewKind::Grid(&[GridLayer::Reward, GridLayer::Policy]),
    },
    ViewSpec {
        name: "irl/true_reward",
        label: "the map's own reward over the floor",
        kind: ViewKind::Grid(&[GridLayer::Reward]),
    },
    ViewSpec {
        name: "irl/expert_visitation",
        label: "the demonstrations' expected visits",
        kind: ViewKind::Grid(&[GridLayer::Visits]),
    },
    ViewSpec {
        name: "irl/visitation",
        label: "the learner's expected visits",
        kind: ViewKind::Grid(&[GridLayer::Visits]),
    },
    // Only when the reward is taken to a changed map, at the end.
    ViewSpec {
        name: "irl/transfer",
        label: "on the changed map: the recovered reward and the policy it gives",
        kind: ViewKind::Grid(&[GridLayer::Reward, GridLayer::Policy]),
    },
];

/// How often (in iterations) the maps are sent while the reward is learned.
const MAPS_EVERY: usize = 10;

pub struct IrlJob {
    session: IrlSession,
    params: ParamValues,
    /// A changed map the recovered reward is taken to when the iterations end.
    transfer: Option<GridLayout>,
}

impl IrlJob {
    pub fn new(
        layout: &GridLayout,
        features: FeatureSet,
        demonstrations: Option<Vec<Trajectory>>,
        params: ParamValues,
        seed: u64,
    ) -> Result<Self, String> {
        let session = IrlSession::new(layout, features, demonstrations, &params, seed)?;
        Ok(IrlJob {
            session,
            params,
            transfer: None,
        })
    }

    pub fn transferred_to(mut self, changed: Option<GridLayout>) -> Self {
        self.transfer = changed;
        self
    }

    fn maps(&mut self) -> Vec<(&'static str, View)> {
        let (reward, policy, visits) = self.session.picture();
        vec![
            (
                VIEWS[0].name,
                View::Grid(GridLayers {
                    reward: Some(reward.iter().copied().collect()),
                    policy: Some(policy),
                    ..GridLayers::default()
                }),
            ),
            (
                VIEWS[3].name,
                View::Grid(GridLayers {
                    visits: Some(visits.iter().copied().collect()),
                    ..GridLayers::default()
                }),
            ),
        ]
    }

    /// The map's own reward over the floor and the demonstrations' expected visits.
    fn fixed_maps(&self) -> Vec<(&'static str, View)> {
        let (true_reward, expert_visits) = self.session.fixed_layers();
        vec![
            (
                VIEWS[1].name,
                View::Grid(GridLayers {
                    reward: Some(true_reward),
                    ..GridLayers::default()
                }),
            ),
            (
                VIEWS[2].name,
                View::Grid(GridLayers {
                    visits: Some(expert_visits),
                    ..GridLayers::default()
                }),
            ),
        ]
    }
}

impl Job for IrlJob {
    fn progress_name(&self) -> &'static str {
        "iterations"
    }

    fn scalars(&self) -> &[ScalarSpec] {
        &SCALARS
    }

    fn views(&self) -> &[ViewSpec] {
        if self.transfer.is_some() {
            &VIEWS
        } else {
            &VIEWS[..4]
        }
    }

    fn params(&self) -> &ParamValues {
        &self.params
    }

    fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        self.params.set_live(name, value)
    }

    fn step(&mut self) -> Result<StepReport, JobError> {
        let report = self.session.step();
        let ended = self.session.finished().then(|| {
            if self.session.converged() {
                format!("converged after {} iterations", report.iteration)
            } else {
                format!("stopped at {} iterations", report.iteration)
            }
        });
        let mut views = if ended.is_some() || report.iteration % MAPS_EVERY == 1 {
            self.maps()
        } else {
            Vec::new()
        };
        if report.iteration == 1 {
            views.extend(self.fixed_maps());
        }
        let mut detail = serde_json::json!(report);
        let mut logs = Vec::new();
        if ended.is_some() {
            detail["summary"] = self.session.summary();
            if let Some(changed) = &self.transfer {
                let (moved, on_the_changed_map) = self.session.transfer_with_map(changed);
                views.push((VIEWS[4].name, View::Grid(on_the_changed_map)));
                detail["summary"]["transfer"] = moved;
            }
            logs = end_lines(&detail["summary"]);
        }
        Ok(StepReport {
            progress: report.iteration as u64,
            scalars: vec![
                report.log_likelihood,
                Some(report.gradient_norm),
                Some(report.visitation_gap),
            ],
            detail,
            views,
            logs,
            ended,
        })
    }
}

/// What the page shows at the end beside its maps, as lines of the run's log: how well each
/// candidate reward explains the demonstrator, and the returns on the changed map.
fn end_lines(summary: &serde_json::Value) -> Vec<String> {
    let number = |v: &serde_json::Value| v.as_f64().map_or("n/a".into(), |x| format!("{x:.4}"));
    let candidates = summary["ambiguity"].as_array().into_iter().flatten();
    let mut lines: Vec<String> = candidates
        .map(|c| {
            format!(
                "which reward? {}: the demonstrator falls {} short of the best under it, log-likelihood {}",
                c["name"].as_str().unwrap_or_default(),
                number(&c["expert_shortfall"]),
                number(&c["log_likelihood"]),
            )
        })
        .collect();
    let moved = &summary["transfer"];
    if !moved.is_null() {
        lines.push(format!(
            "on the changed map: the recovered reward's policy returns {}, the behavioral clone {}, the expert {}",
            number(&moved["irl_return"]),
            number(&moved["clone_return"]),
            number(&moved["expert_return"]),
        ));
    }
    lines
}

const APPRENTICESHIP_SCALARS: [ScalarSpec; 4] = [
    ScalarSpec::new("margin", "t = ||mu_E - mu_bar||", "margin"),
    ScalarSpec::new("l1_gap", "||mu_bar - mu_E||_1 (the return bound)", "L1 gap"),
    ScalarSpec::new("mixture_return", "the mixture's true return", "return"),
    ScalarSpec::new("expert_return", "the demonstrations' return", "return"),
];

const APPRENTICESHIP_VIEWS: [ViewSpec; 1] = [ViewSpec {
    name: "apprenticeship/grid",
    label: "the iteration's reward w^T x and the optimal policy for it",
    kind: ViewKind::Grid(&[GridLayer::Reward, GridLayer::Policy]),
}];

/// Apprenticeship learning by projection as a run: one iteration per step, the iteration's
/// reward and policy on the map, and the whole summary on the last step.
pub struct ApprenticeshipJob {
    session: super::lab::ApprenticeshipSession,
    params: ParamValues,
}

impl ApprenticeshipJob {
    pub fn new(
        layout: &GridLayout,
        features: FeatureSet,
        demonstrations: Option<Vec<Trajectory>>,
        params: ParamValues,
        seed: u64,
    ) -> Result<Self, String> {
        let session = super::lab::ApprenticeshipSession::new(
            layout,
            features,
            demonstrations,
            &params,
            seed,
        )?;
        Ok(ApprenticeshipJob { session, params })
    }
}

impl Job for ApprenticeshipJob {
    fn progress_name(&self) -> &'static str {
        "iterations"
    }

    fn scalars(&self) -> &[ScalarSpec] {
        &APPRENTICESHIP_SCALARS
    }

    fn views(&self) -> &[ViewSpec] {
        &APPRENTICESHIP_VIEWS
    }

    fn params(&self) -> &ParamValues {
        &self.params
    }

    fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        self.params.set_live(name, value)
    }

    fn step(&mut self) -> Result<StepReport, JobError> {
        let report = self.session.step();
        let mut detail = serde_json::json!(report);
        let ended = self.session.finished().then(|| {
            detail["summary"] = self.session.summary();
            format!("stopped after {} iterations", report.iteration)
        });
        let (reward, policy) = self.session.picture();
        let layers = GridLayers {
            reward: Some(reward.iter().copied().collect()),
            policy: Some(policy),
            ..GridLayers::default()
        };
        Ok(StepReport {
            progress: report.iteration as u64,
            scalars: vec![
                Some(report.margin),
                Some(report.l1_gap),
                Some(report.mixture_return),
                Some(report.expert_return),
            ],
            detail,
            views: vec![(APPRENTICESHIP_VIEWS[0].name, View::Grid(layers))],
            logs: Vec::new(),
            ended,
        })
    }
}

/// What a GAIL update reports, besides the PPO update's own figures (which its detail keeps).
const GAIL_SCALARS: [ScalarSpec; 9] = [
    ScalarSpec::new("return", "the policy's true return", "return"),
    ScalarSpec::new("expert_return", "the demonstrations' return", "return"),
    ScalarSpec::new(
        "discriminator_accuracy",
        "discriminator accuracy (0.5 is chance)",
        "discriminator accuracy",
    ),
    ScalarSpec::new("expert_d", "mean D on the expert's pairs", "D(s, a)"),
    ScalarSpec::new("policy_d", "mean D on the policy's pairs", "D(s, a)"),
    ScalarSpec::new(
        "discriminator_loss",
        "discriminator cross-entropy",
        "discriminator loss",
    ),
    ScalarSpec::new(
        "discriminator_slope",
        "mean squared slope of the logit at the expert's pairs",
        "logit slope",
    ),
    ScalarSpec::new(
        "learned_reward",
        "mean learned reward a step",
        "learned reward",
    ),
    ScalarSpec::new("entropy", "policy entropy", "entropy"),
];

fn gail_scalars(report: &GailReport) -> Vec<Option<f64>> {
    let fit = report.discriminator;
    [
        report.update.mean_return,
        Some(report.expert_return),
        Some(fit.accuracy),
        Some(fit.expert_d),
        Some(fit.policy_d),
        Some(fit.loss),
        Some(fit.expert_slope),
        Some(report.learned_reward),
        Some(report.update.entropy),
    ]
    .map(|value| value.filter(|v| v.is_finite()))
    .to_vec()
}

/// What an environment shows of a GAIL run after each update.
pub trait GailViews: Watchable + crate::imitation::trajectory::Demonstrated + Sized {
    const MAPS: &'static [ViewSpec];
    fn maps(gail: &mut Gail<Self>) -> Vec<(&'static str, View)>;
}

impl GailViews for Gridworld {
    const MAPS: &'static [ViewSpec] = &[ViewSpec {
        name: "gail/grid",
        label: "the learned reward under the policy, and the policy",
        kind: ViewKind::Grid(&[GridLayer::Reward, GridLayer::Policy]),
    }];

    fn maps(gail: &mut Gail<Self>) -> Vec<(&'static str, View)> {
        let (reward, policy) = gail.reward_under_policy();
        let layers = GridLayers {
            reward: Some(reward),
            policy: Some(
                policy
                    .row_iter()
                    .map(|row| row.iter().copied().collect())
                    .collect(),
            ),
            ..GridLayers::default()
        };
        vec![(Self::MAPS[0].name, View::Grid(layers))]
    }
}

impl GailViews for CartPole {
    const MAPS: &'static [ViewSpec] = &[];

    fn maps(_: &mut Gail<Self>) -> Vec<(&'static str, View)> {
        Vec::new()
    }
}

pub struct GailJob<E: GailViews> {
    gail: Gail<E>,
    prototype: E,
    seed: u64,
}

/// GAIL on a gridworld, from the given demonstrations or else the optimal policy's.
pub fn gail_on_gridworld(
    layout: &GridLayout,
    demonstrations: Option<Vec<Trajectory>>,
    params: ParamValues,
    seed: u64,
) -> Result<GailJob<Gridworld>, String> {
    let mut env = Gridworld::new(layout.map.clone(), Features::OneHot);
    let demonstrations = match demonstrations {
        Some(given) => checked(given, &env)?,
        None => {
            let expert = GridExpert::new(layout, params.get("gamma"), params.get("expert_noise"))
                .map_err(|e| e.to_string())?;
            let mut rng = stream_rng(seed, stream::EXPERT);
            expert.demonstrate(&mut env, params.usize("expert_episodes"), &mut rng)
        }
    };
    GailJob::new(env, &demonstrations, params, seed)
}

/// GAIL on CartPole, from the given demonstrations or else the scripted controller's.
pub fn gail_on_cartpole(
    demonstrations: Option<Vec<Trajectory>>,
    params: ParamValues,
    seed: u64,
) -> Result<GailJob<CartPole>, String> {
    let env = CartPole::default();
    let demonstrations = match demonstrations {
        Some(given) => checked(given, &env)?,
        None => {
            let mut rng = stream_rng(seed, stream::EXPERT);
            demonstrate_cartpole(params.usize("expert_episodes"), &mut rng)
        }
    };
    GailJob::new(env, &demonstrations, params, seed)
}

impl<E: GailViews> GailJob<E> {
    fn new(
        prototype: E,
        demonstrations: &[Trajectory],
        params: ParamValues,
        seed: u64,
    ) -> Result<Self, String> {
        Ok(GailJob {
            gail: Gail::new(prototype.clone(), demonstrations, params, seed)?,
            prototype,
            seed,
        })
    }
}

impl<E: GailViews> GailJob<E> {
    /// Every update to the end, as `policylab gail` prints it: each update's scalars by name,
    /// the last update's evaluation, and on a gridworld the last learned reward of each state
    /// (under the final policy) and the policy.
    pub fn run_to_end(mut self) -> Result<serde_json::Value, String> {
        let mut updates = Vec::new();
        loop {
            let step = self.step().map_err(|e| e.0)?;
            let mut row = serde_json::json!({ "env_steps": step.progress });
            for (name, value) in named_scalars(&GAIL_SCALARS, &step.scalars) {
                row[name] = value.into();
            }
            updates.push(row);
            if step.ended.is_some() {
                let mut summary = serde_json::json!({
                    "updates": updates,
                    "evaluation": step.detail["evaluation"],
                });
                if let Some((_, View::Grid(layers))) = step.views.first() {
                    summary["learned_reward"] = serde_json::json!(layers.reward);
                    summary["policy"] = serde_json::json!(layers.policy);
                }
                return Ok(summary);
            }
        }
    }
}

impl<E: GailViews> Job for GailJob<E> {
    fn progress_name(&self) -> &'static str {
        "env_steps"
    }

    fn scalars(&self) -> &[ScalarSpec] {
        &GAIL_SCALARS
    }

    fn views(&self) -> &[ViewSpec] {
        E::MAPS
    }

    fn params(&self) -> &ParamValues {
        self.gail.params()
    }

    fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        self.gail.set_param(name, value)
    }

    /// One GAIL update; the last also measures the greedy policy's true return.
    fn step(&mut self) -> Result<StepReport, JobError> {
        let report = self.gail.step().map_err(|e| JobError(e.to_string()))?;
        let total_steps = self.gail.params().get("total_steps");
        let ended = (report.update.env_steps as f64 >= total_steps)
            .then(|| format!("trained for {} environment steps", report.update.env_steps));
        let mut detail = serde_json::json!(report);
        if ended.is_some() {
            let greedy = self.gail.evaluate(self.seed).map_err(JobError)?;
            detail["evaluation"] = serde_json::json!({
                "greedy_return": greedy,
                "expert_return": report.expert_return,
            });
        }
        Ok(StepReport {
            progress: report.update.env_steps,
            scalars: gail_scalars(&report),
            detail,
            views: E::maps(&mut self.gail),
            logs: Vec::new(),
            ended,
        })
    }

    fn animation(&self) -> Option<Box<dyn Animation>> {
        Some(Box::new(EnvAnimation::new(self.prototype.clone())))
    }

    fn policy(&mut self) -> Option<Arc<dyn Policy>> {
        let network = self.gail.trainer().learner().policy.clone();
        Some(Arc::new(NetworkPolicy(network)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::maps;

    #[test]
    fn a_gail_run_reports_every_scalar_its_reward_map_and_at_the_end_the_greedy_return() {
        let layout = GridLayout::new(maps::named("small").unwrap());
        let mut params = ParamValues::defaults(super::super::gail::schema(true));
        params.set("total_steps", 2048.0).unwrap();
        let mut job = gail_on_gridworld(&layout, None, params, 4).unwrap();
        let first = job.step().unwrap();
        assert_eq!(first.scalars.len(), job.scalars().len());
        assert!(first.scalars[1..].iter().all(Option::is_some), "{first:?}");
        let View::Grid(layers) = &first.views[0].1 else {
            panic!("{:?}", first.views[0]);
        };
        assert_eq!(layers.reward.as_ref().unwrap().len(), layout.n_states());
        assert!(first.ended.is_none() && first.detail.get("evaluation").is_none());
        let last = job.step().unwrap();
        assert!(last.ended.is_some(), "2 x 1024 steps end the run");
        // A greedy policy on a map without slip plays one episode again and again: its mean
        // return is one episode's, the goal's 1, the pit's -1 or 0 for neither.
        let greedy = last.detail["evaluation"]["greedy_return"].as_f64().unwrap();
        assert!([-1.0, 0.0, 1.0].contains(&greedy), "{greedy}");
    }

    /// What a recording lays out: the reward map the job declares, and the gridworld its policy
    /// is animated in, which it does not.
    #[test]
    fn a_gail_runs_outline_has_its_reward_map_and_the_view_it_is_animated_in() {
        let layout = GridLayout::new(maps::named("small").unwrap());
        let params = ParamValues::defaults(super::super::gail::schema(true));
        let job = gail_on_gridworld(&layout, None, params, 4).unwrap();
        let outline = crate::job::JobOutline::of(&job);
        let views: Vec<(&str, &[GridLayer])> = outline
            .views
            .iter()
            .map(|v| (v.name, v.grid_layers()))
            .collect();
        assert_eq!(
            views,
            [
                ("gail/grid", &[GridLayer::Reward, GridLayer::Policy][..]),
                ("env/grid", &[GridLayer::Agent][..]),
            ]
        );
    }

    /// The run's iterations are the projection's: its margins step by step, and at the end
    /// the same mixture as the whole computation.
    #[test]
    fn an_apprenticeship_run_iterates_the_projection_to_the_same_mixture() {
        let layout = GridLayout::new(maps::named("station").unwrap());
        let mut params = ParamValues::defaults(super::super::lab::apprenticeship_schema());
        params.set("max_iterations", 12.0).unwrap();
        params.set("horizon", 30.0).unwrap();
        let features = || FeatureSet::parse("coords").unwrap();
        let whole =
            super::super::lab::apprenticeship(&layout, features(), None, &params, 3).unwrap();
        let mut job = ApprenticeshipJob::new(&layout, features(), None, params, 3).unwrap();
        let mut margins = Vec::new();
        let last = loop {
            let step = job.step().unwrap();
            margins.push(step.scalars[0].unwrap());
            if step.ended.is_some() {
                break step;
            }
        };
        let expected: Vec<f64> = whole["steps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["margin"].as_f64().unwrap())
            .collect();
        assert_eq!(margins, expected);
        assert_eq!(last.detail["summary"]["mixture"], whole["mixture"]);
        let returned = last.scalars[2].unwrap();
        assert!((returned - whole["mixture_return"].as_f64().unwrap()).abs() < 1e-12);
    }

    #[test]
    fn demonstrations_of_another_environment_are_refused_by_number() {
        let cartpole = demonstrate_cartpole(1, &mut crate::seeded_rng(0));
        let layout = GridLayout::new(maps::named("small").unwrap());
        let params = ParamValues::defaults(super::super::gail::schema(true));
        let error = gail_on_gridworld(&layout, Some(cartpole), params, 0)
            .err()
            .expect("a CartPole episode is no gridworld demonstration");
        assert!(error.starts_with("demonstration 0"), "{error}");
    }
}
