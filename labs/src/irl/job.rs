//! MaxEnt IRL as a job on the run interface: one iteration per step, streamed, recorded and
//! exported like a policy-gradient run. The maps (the recovered reward with the soft-optimal
//! policy, the learner's visits) are sent on the first step, every tenth and the last; the
//! first step's detail also holds the map's true reward and the demonstrations' visits, and the
//! last step's the whole summary.

use super::lab::IrlSession;
use crate::env::gridworld::{Features, GridLayout};
use crate::imitation::trajectory::Trajectory;
use crate::job::{GridLayers, Job, JobError, ScalarSpec, StepReport, View, ViewKind, ViewSpec};
use crate::params::{ParamError, ParamValues};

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

const VIEWS: [ViewSpec; 2] = [
    ViewSpec {
        name: "irl/reward",
        label: "the recovered reward and its soft-optimal policy",
        kind: ViewKind::Grid,
    },
    ViewSpec {
        name: "irl/visitation",
        label: "the learner's expected visits",
        kind: ViewKind::Grid,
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
        features: Features,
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

    fn maps(&self) -> Vec<(&'static str, View)> {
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
                VIEWS[1].name,
                View::Grid(GridLayers {
                    visits: Some(visits.iter().copied().collect()),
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
        &VIEWS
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
        let mut detail = serde_json::json!(report);
        if report.iteration == 1 {
            detail["fixed"] = self.session.fixed_layers();
        }
        if ended.is_some() {
            detail["summary"] = self.session.summary();
            if let Some(changed) = &self.transfer {
                detail["summary"]["transfer"] = self.session.transfer(changed);
            }
        }
        let views = if ended.is_some() || report.iteration % MAPS_EVERY == 1 {
            self.maps()
        } else {
            Vec::new()
        };
        Ok(StepReport {
            progress: report.iteration as u64,
            scalars: vec![
                report.log_likelihood,
                Some(report.gradient_norm),
                Some(report.visitation_gap),
            ],
            detail,
            views,
            logs: Vec::new(),
            ended,
        })
    }
}
