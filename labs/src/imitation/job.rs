//! Behavioral cloning and DAgger as jobs on the run interface: one epoch or one round per step,
//! streamed, recorded and exported like a policy-gradient run.

use super::lab::{BcSession, DaggerSession, Setting, round_json};
use crate::Rng;
use crate::job::{
    GridLayer, GridLayers, Job, JobError, ScalarSpec, StepReport, View, ViewKind, ViewSpec,
};
use crate::params::{ParamError, ParamValues};

/// What a DAgger round reports, with the scripted expert or with a person as the expert.
pub const SCALARS: [ScalarSpec; 5] = [
    ScalarSpec {
        name: "learner_return",
        label: "DAgger learner's return",
        group: "return",
    },
    ScalarSpec {
        name: "bc_return",
        label: "BC on as many labels",
        group: "return",
    },
    ScalarSpec {
        name: "disagreement",
        label: "disagreement with the expert",
        group: "disagreement",
    },
    ScalarSpec {
        name: "dataset_size",
        label: "labels gathered",
        group: "labels",
    },
    ScalarSpec {
        name: "beta",
        label: "beta (the expert's share)",
        group: "beta",
    },
];

/// DAgger's map, also the map of a session with a person as the expert.
pub const GRID_VIEWS: [ViewSpec; 1] = [ViewSpec {
    name: "dagger/grid",
    label: "the learner's policy, labelled states highlighted",
    kind: ViewKind::Grid(&[GridLayer::Policy, GridLayer::Framed("labelled")]),
}];

pub struct DaggerJob {
    session: DaggerSession,
    params: ParamValues,
    rng: Rng,
    on_gridworld: bool,
}

impl DaggerJob {
    pub fn new(setting: Setting, params: ParamValues, seed: u64) -> Result<Self, String> {
        let on_gridworld = matches!(setting, Setting::Gridworld { .. });
        let mut rng = crate::seeded_rng(seed);
        let session = DaggerSession::new(setting, &params, &mut rng)?;
        Ok(DaggerJob {
            session,
            params,
            rng,
            on_gridworld,
        })
    }
}

impl Job for DaggerJob {
    fn progress_name(&self) -> &'static str {
        "rounds"
    }

    fn scalars(&self) -> &[ScalarSpec] {
        &SCALARS
    }

    fn views(&self) -> &[ViewSpec] {
        if self.on_gridworld { &GRID_VIEWS } else { &[] }
    }

    fn params(&self) -> &ParamValues {
        &self.params
    }

    fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        self.params.set_live(name, value)?;
        self.session.set_params(&self.params);
        Ok(())
    }

    fn step(&mut self) -> Result<StepReport, JobError> {
        let (report, bc_return) = self.session.round(&mut self.rng);
        let detail = round_json(report, bc_return);
        let scalars = SCALARS
            .iter()
            .map(|spec| detail[spec.name].as_f64())
            .collect();
        let views = self
            .session
            .grid_layers()
            .map(|layers| (GRID_VIEWS[0].name, View::Grid(layers)))
            .into_iter()
            .collect();
        let ended = self
            .session
            .finished()
            .then(|| format!("all {} rounds done", self.session.rounds()));
        Ok(StepReport {
            progress: report.round as u64,
            scalars,
            detail,
            views,
            logs: Vec::new(),
            ended,
        })
    }
}

const BC_SCALARS: [ScalarSpec; 6] = [
    ScalarSpec {
        name: "train_loss",
        label: "training loss",
        group: "loss",
    },
    ScalarSpec {
        name: "validation_loss",
        label: "held-out loss",
        group: "loss",
    },
    ScalarSpec {
        name: "train_accuracy",
        label: "training accuracy",
        group: "accuracy",
    },
    ScalarSpec {
        name: "validation_accuracy",
        label: "held-out accuracy",
        group: "accuracy",
    },
    ScalarSpec {
        name: "clone_return",
        label: "the clone's return (at the end)",
        group: "return",
    },
    ScalarSpec {
        name: "demonstrator_return",
        label: "the demonstrations' return",
        group: "return",
    },
];

const BC_GRID_VIEWS: [ViewSpec; 1] = [ViewSpec {
    name: "bc/grid",
    label: "the clone's policy, undemonstrated states it reaches highlighted",
    kind: ViewKind::Grid(&[GridLayer::Policy, GridLayer::Framed("undemonstrated")]),
}];

const BC_CARTPOLE_VIEWS: [ViewSpec; 1] = [ViewSpec {
    name: "bc/replays",
    label: "the clone's episodes, marked where they leave the demonstrated states",
    kind: ViewKind::CartPoleReplays,
}];

pub struct BcJob {
    session: BcSession,
    params: ParamValues,
    rng: Rng,
    on_gridworld: bool,
    scalars: Vec<ScalarSpec>,
}

impl BcJob {
    pub fn new(setting: Setting, params: ParamValues, seed: u64) -> Result<Self, String> {
        let on_gridworld = matches!(setting, Setting::Gridworld { .. });
        let mut rng = crate::seeded_rng(seed);
        let session = BcSession::new(setting, &params, &mut rng)?;
        // A gridworld clone is fitted in one pass on every pair, and a network holding nothing
        // out has nothing to score: neither reports a held-out loss.
        let holds_out = !on_gridworld && params.get("validation_fraction") > 0.0;
        let scalars = BC_SCALARS
            .into_iter()
            .filter(|s| holds_out || !s.name.starts_with("validation_"))
            .collect();
        Ok(BcJob {
            session,
            params,
            rng,
            on_gridworld,
            scalars,
        })
    }
}

impl Job for BcJob {
    fn progress_name(&self) -> &'static str {
        "epochs"
    }

    fn scalars(&self) -> &[ScalarSpec] {
        &self.scalars
    }

    fn views(&self) -> &[ViewSpec] {
        if self.on_gridworld {
            &BC_GRID_VIEWS
        } else {
            &BC_CARTPOLE_VIEWS
        }
    }

    fn params(&self) -> &ParamValues {
        &self.params
    }

    fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        self.params.set_live(name, value)
    }

    fn step(&mut self) -> Result<StepReport, JobError> {
        let epoch = self.session.epoch(&mut self.rng);
        let mut detail = serde_json::json!(epoch);
        let mut views = Vec::new();
        let ended = self
            .session
            .finished()
            .then(|| format!("stopped after {} epochs", epoch.epoch));
        if ended.is_some() {
            let summary = self.session.summary(&mut self.rng).map_err(JobError)?;
            // The measures of the finished clone; the values and uncovered states on a
            // gridworld only, the demonstrated region and the clone's replays on CartPole only.
            for name in [
                "clone_return",
                "demonstrator_return",
                "disagreement",
                "labels",
                "clone_value",
                "expert_value",
                "uncovered",
                "region",
                "replays",
            ] {
                if let Some(value) = summary.get(name) {
                    detail[name] = value.clone();
                }
            }
            views.push(if self.on_gridworld {
                (
                    BC_GRID_VIEWS[0].name,
                    View::Grid(clone_on_the_map(&summary)),
                )
            } else {
                (BC_CARTPOLE_VIEWS[0].name, replays_of(&summary))
            });
        }
        let scalars = self
            .scalars
            .iter()
            .map(|spec| detail[spec.name].as_f64())
            .collect();
        Ok(StepReport {
            progress: epoch.epoch as u64,
            scalars,
            detail,
            views,
            logs: Vec::new(),
            ended,
        })
    }
}

/// The CartPole clone's episodes, from the summary that replayed them.
fn replays_of(summary: &serde_json::Value) -> View {
    let replays = serde_json::from_value(summary["replays"].clone()).unwrap_or_default();
    View::CartPoleReplays { replays }
}

/// The gridworld clone's policy, with the undemonstrated states it reaches highlighted, from
/// the summary that has measured both.
fn clone_on_the_map(summary: &serde_json::Value) -> GridLayers {
    let policy = serde_json::from_value(summary["policy"].clone()).ok();
    let highlighted = summary["uncovered"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|u| u["state"].as_u64().map(|s| s as usize))
        .collect();
    GridLayers {
        policy,
        highlighted,
        ..GridLayers::default()
    }
}
