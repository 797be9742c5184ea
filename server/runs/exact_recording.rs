//! An exact lab's answer as a Rerun recording ("record this" on its page): its curves as series
//! over the lab's own axis (the horizon T, the iteration, alpha in tenths), one step per point,
//! and its maps at those steps too (pi_alpha for each alpha), so that the recorder and its
//! layout take an answer as they take a run. The answer is the JSON the page and the command
//! line get; the curves are the page's charts.

use super::registry::{ExactLab, Page};
use crate::error::Refused;
use crate::recording::{RecordingError, RecordingTarget, RunDescription};
use crate::store::{NewRecording, RunOutcome, Store, StoreError};
use labs::env::gridworld::GridMap;
use labs::job::{
    GridLayer, GridLayers, JobOutline, ScalarSpec, StepReport, View, ViewKind, ViewSpec,
};
use labs::theory::TheoryLab;
use serde_json::Value;

/// A curve of the answer: the series it is recorded as, and where a point holds its value (a
/// JSON pointer into the point).
struct Curve {
    scalar: ScalarSpec,
    at: &'static str,
}

const fn curve(
    name: &'static str,
    label: &'static str,
    group: &'static str,
    at: &'static str,
) -> Curve {
    Curve {
        scalar: ScalarSpec::new(name, label, group),
        at,
    }
}

const IMPORTANCE_CURVES: [Curve; 9] = [
    curve(
        "trajectory_log_variance",
        "trajectory",
        "log variance of the weight",
        "/trajectory/log_variance",
    ),
    curve(
        "single_step_log_variance",
        "single step",
        "log variance of the weight",
        "/single_step/log_variance",
    ),
    curve(
        "trajectory_ess",
        "trajectory",
        "effective sample size",
        "/trajectory/effective_sample_size",
    ),
    curve(
        "single_step_ess",
        "single step",
        "effective sample size",
        "/single_step/effective_sample_size",
    ),
    curve(
        "trajectory_top_share",
        "trajectory",
        "share of the weight in the top 1%",
        "/trajectory/top_percent_share",
    ),
    curve(
        "single_step_top_share",
        "single step",
        "share of the weight in the top 1%",
        "/single_step/top_percent_share",
    ),
    curve(
        "exact_return",
        "exact",
        "T-step return of pi'",
        "/exact_return",
    ),
    curve(
        "trajectory_estimate",
        "trajectory IS",
        "T-step return of pi'",
        "/trajectory_estimate/mean",
    ),
    curve(
        "per_decision_estimate",
        "per-decision IS",
        "T-step return of pi'",
        "/per_decision_estimate/mean",
    ),
];

const SURROGATE_CURVES: [Curve; 4] = [
    curve(
        "improvement",
        "J(pi_alpha) - J(pi)",
        "improvement, surrogate and bound",
        "/improvement",
    ),
    curve(
        "surrogate",
        "L_pi(pi_alpha)",
        "improvement, surrogate and bound",
        "/surrogate",
    ),
    curve(
        "bound",
        "bound L - C sqrt(KL)",
        "improvement, surrogate and bound",
        "/bound",
    ),
    curve("mean_kl", "mean KL(pi_alpha || pi)", "mean KL", "/mean_kl"),
];

const COMPOUNDING_CURVES: [Curve; 6] = [
    curve(
        "bc_mistakes",
        "behavioral cloning",
        "expected mistakes in T steps",
        "/bc/mistakes",
    ),
    curve(
        "dagger_mistakes",
        "DAgger",
        "expected mistakes in T steps",
        "/dagger/mistakes",
    ),
    curve(
        "linear",
        "epsilon T",
        "expected mistakes in T steps",
        "/bc/linear",
    ),
    curve(
        "quadratic",
        "epsilon T^2",
        "expected mistakes in T steps",
        "/bc/quadratic",
    ),
    curve(
        "bc_cost_gap",
        "behavioral cloning",
        "cost gap to the expert over T steps",
        "/bc/cost_gap",
    ),
    curve(
        "dagger_cost_gap",
        "DAgger",
        "cost gap to the expert over T steps",
        "/dagger/cost_gap",
    ),
];

const APPRENTICESHIP_CURVES: [Curve; 1] = [curve(
    "margin",
    "t = ||mu_E - mu_bar||",
    "margin",
    "/margin",
)];

const fn policy_map(name: &'static str, label: &'static str) -> ViewSpec {
    ViewSpec {
        name,
        label,
        kind: ViewKind::Grid(&[GridLayer::Policy]),
    }
}

const IMPORTANCE_MAP: ViewSpec =
    policy_map("is/grid", "pi', the policy the weights correct toward");
const SURROGATE_MAP: ViewSpec = ViewSpec {
    name: "surrogate/grid",
    label: "V^pi, and pi_alpha at the step's alpha",
    kind: ViewKind::Grid(&[GridLayer::Values, GridLayer::Policy]),
};
const COMPOUNDING_MAPS: [ViewSpec; 2] = [
    policy_map("compounding/bc", "behavioral cloning's policy"),
    policy_map("compounding/dagger", "DAgger's policy"),
];

/// What a recording of an answer holds: its layout's declarations and its steps.
pub struct Figures {
    pub outline: JobOutline,
    pub steps: Vec<StepReport>,
}

/// Whether `lab`'s answers are recorded: not the clipped objective's and GAE's bias's, whose
/// axes are a ratio and lambda, not steps.
pub fn is_recorded(lab: ExactLab) -> bool {
    !matches!(lab, ExactLab::Theory(TheoryLab::Clip | TheoryLab::GaeBias))
}

/// The names of the labs whose answers are recorded, for an error that lists them.
pub fn recorded_names() -> String {
    super::registry::LABS
        .iter()
        .filter_map(|spec| match spec.page {
            Page::Exact(lab) | Page::Gae(lab) if is_recorded(lab) => Some(lab.name()),
            _ => None,
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The figures of `lab`'s answer; None for a lab that is not recorded.
pub fn figures(lab: ExactLab, answer: &Value) -> Option<Result<Figures, Refused>> {
    let policy = |key: &str| policy_rows(&answer[key]);
    Some(match lab {
        ExactLab::Theory(TheoryLab::ImportanceSampling) => along(
            axis("horizon", "/horizon"),
            &answer["horizons"],
            &IMPORTANCE_CURVES,
            vec![(
                IMPORTANCE_MAP,
                vec![policy("target_policy").map(only_policy)],
            )],
        ),
        ExactLab::Theory(TheoryLab::Surrogate) => {
            let values = serde_json::from_value::<Vec<f64>>(answer["values"].clone()).ok();
            let each: Vec<Option<GridLayers>> = answer["policies"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|p| {
                    Some(GridLayers {
                        values: values.clone(),
                        ..only_policy(policy_rows(p)?)
                    })
                })
                .collect();
            let tenths = Axis {
                steps_per_unit: 10.0,
                ..axis("alpha in tenths", "/alpha")
            };
            along(
                tenths,
                &answer["candidates"],
                &SURROGATE_CURVES,
                vec![(SURROGATE_MAP, each)],
            )
        }
        ExactLab::Compounding => {
            let maps = [
                ("bc_policy", COMPOUNDING_MAPS[0]),
                ("dagger_policy", COMPOUNDING_MAPS[1]),
            ]
            .map(|(key, view)| (view, vec![policy(key).map(only_policy)]));
            let horizons = zip_points(&answer["bc"]["horizons"], &answer["dagger"]["horizons"]);
            along(
                axis("horizon", "/bc/horizon"),
                &horizons,
                &COMPOUNDING_CURVES,
                maps.to_vec(),
            )
        }
        ExactLab::Apprenticeship => along(
            axis("iteration", "/iteration"),
            &answer["steps"],
            &APPRENTICESHIP_CURVES,
            Vec::new(),
        ),
        ExactLab::Theory(TheoryLab::Clip | TheoryLab::GaeBias) => return None,
    })
}

/// Where a point holds its place on the lab's axis, and the axis's name and unit: a step's
/// progress is a whole number (alpha is counted in tenths).
struct Axis {
    name: &'static str,
    at: &'static str,
    steps_per_unit: f64,
}

const fn axis(name: &'static str, at: &'static str) -> Axis {
    Axis {
        name,
        at,
        steps_per_unit: 1.0,
    }
}

/// The answer's points as steps: each curve's value at each point, and each map at the step its
/// list gives one for.
fn along(
    axis: Axis,
    points: &Value,
    curves: &[Curve],
    maps: Vec<(ViewSpec, Vec<Option<GridLayers>>)>,
) -> Result<Figures, Refused> {
    let points = points
        .as_array()
        .filter(|p| !p.is_empty())
        .ok_or_else(|| Refused(format!("the answer has no points along its {}", axis.name)))?;
    let steps = points
        .iter()
        .enumerate()
        .map(|(i, point)| {
            let x = point
                .pointer(axis.at)
                .and_then(Value::as_f64)
                .unwrap_or(i as f64);
            let progress = (x * axis.steps_per_unit).round();
            let views = maps
                .iter()
                .filter_map(|(view, layers)| Some((view.name, View::Grid(layers.get(i)?.clone()?))))
                .collect();
            StepReport {
                progress: progress.max(0.0) as u64,
                scalars: curves
                    .iter()
                    .map(|c| point.pointer(c.at).and_then(Value::as_f64))
                    .collect(),
                detail: point.clone(),
                views,
                logs: Vec::new(),
                ended: None,
            }
        })
        .collect();
    Ok(Figures {
        outline: JobOutline {
            progress: axis.name,
            scalars: curves.iter().map(|c| c.scalar).collect(),
            views: maps.iter().map(|(view, _)| *view).collect(),
        },
        steps,
    })
}

/// Behavioral cloning's and DAgger's points at the same horizons as one point `{bc, dagger}`.
fn zip_points(bc: &Value, dagger: &Value) -> Value {
    let (bc, dagger) = (bc.as_array(), dagger.as_array());
    let pairs = bc.into_iter().flatten().zip(dagger.into_iter().flatten());
    Value::Array(
        pairs
            .map(|(b, d)| serde_json::json!({ "bc": b, "dagger": d }))
            .collect(),
    )
}

fn policy_rows(rows: &Value) -> Option<Vec<Vec<f64>>> {
    serde_json::from_value(rows.clone()).ok()
}

fn only_policy(policy: Vec<Vec<f64>>) -> GridLayers {
    GridLayers {
        policy: Some(policy),
        ..GridLayers::default()
    }
}

/// Why an answer was not recorded: the lab records nothing, or the server's side failed.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    #[error("{0}")]
    NotRecorded(String),
    #[error(transparent)]
    Recording(#[from] RecordingError),
    #[error(transparent)]
    Store(#[from] StoreError),
}

/// What was asked of the lab, and of whom.
pub struct Asked<'a> {
    pub owner: &'a str,
    pub lab: ExactLab,
    /// The map it was computed on, for the labs on one.
    pub grid: Option<&'a GridMap>,
    /// The request as it was made: the recording's configuration.
    pub config: &'a Value,
    pub seed: u64,
}

/// `answer` recorded whole (`exact-LAB-ID`, one step per point) and listed with the runs'
/// recordings, finished; its id.
pub fn record(
    store: &Store,
    target: &RecordingTarget,
    asked: &Asked,
    answer: &Value,
) -> Result<String, RecordError> {
    let name = asked.lab.name();
    let Figures { outline, mut steps } = figures(asked.lab, answer)
        .ok_or_else(|| {
            RecordError::NotRecorded(format!("the {name} lab's answers are not recorded"))
        })?
        .map_err(|refused| RecordError::NotRecorded(refused.0))?;
    let id = format!("exact-{name}-{}", crate::random_id());
    let page = super::registry::LABS
        .iter()
        .find(|spec| matches!(spec.page, Page::Exact(exact) if exact == asked.lab))
        .map_or(name, |spec| spec.title);
    let on = asked.config["map"]
        .as_str()
        .map(|map| format!(" on {map}"))
        .unwrap_or_default();
    let title = format!("{page}{on}, seed {}", asked.seed);
    let points = format!("{} points along the {}", steps.len(), outline.progress);
    if let Some(last) = steps.last_mut() {
        last.logs.push(format!(
            "recorded from the page: {points}, for {}",
            asked.config
        ));
    }
    let description = RunDescription {
        id: &id,
        name: &title,
        config: asked.config,
        outline: &outline,
        grid: asked.grid,
    };
    target.record_all(&description, &steps)?;
    let config = asked.config.to_string();
    let new = NewRecording {
        id: &id,
        name: &title,
        lab: name,
        config: &config,
    };
    store.add_recording(asked.owner, &new)?;
    let outcome = RunOutcome {
        state: "finished",
        steps: Some(steps.len() as u64),
        final_return: None,
        command: None,
    };
    store.finish_recording(&id, &outcome)?;
    Ok(id)
}
