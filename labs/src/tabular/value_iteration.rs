//! Value iteration: repeat V <- max_a [r(s, a) + gamma sum_s' P(s'|s, a) V(s')] (the Bellman
//! optimality operator, a gamma-contraction) until the largest change is below a tolerance.

use super::mdp::TabularMdp;
use super::policy_evaluation::{SolveError, check_gamma};
use crate::env::gridworld::{GRID_ACTIONS, GridLayout};
use crate::job::{
    GridLayer, GridLayers, Job, JobError, ScalarSpec, StepReport, View, ViewKind, ViewSpec,
};
use crate::params::{ParamError, ParamSpec, ParamValues};
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, PartialEq)]
pub struct OptimalSolution {
    pub values: DVector<f64>,
    pub q: DMatrix<f64>,
    /// A deterministic optimal policy (ties go to the first action).
    pub policy: DMatrix<f64>,
    pub iterations: usize,
}

pub fn value_iteration(
    mdp: &TabularMdp,
    gamma: f64,
    tolerance: f64,
    max_iterations: usize,
) -> Result<OptimalSolution, SolveError> {
    check_gamma(gamma)?;
    let mut values = DVector::zeros(mdp.n_states());
    for iteration in 1..=max_iterations {
        let (next, change) = bellman_sweep(mdp, &values, gamma);
        values = next;
        if change < tolerance {
            let q = mdp.q_from_values(&values, gamma);
            let policy = TabularMdp::greedy_policy(&q);
            return Ok(OptimalSolution {
                values,
                q,
                policy,
                iterations: iteration,
            });
        }
    }
    Err(SolveError::Singular)
}

/// One application of the Bellman optimality operator, and the largest change it made (the
/// Bellman residual).
pub fn bellman_sweep(mdp: &TabularMdp, values: &DVector<f64>, gamma: f64) -> (DVector<f64>, f64) {
    let q = mdp.q_from_values(values, gamma);
    let next = DVector::from_fn(mdp.n_states(), |s, _| q.row(s).max());
    let change = (&next - values).amax();
    (next, change)
}

/// Value iteration as a lab job, one sweep per step: the residual shrinks by gamma or better
/// each sweep, and the value map fills in outwards from the goals.
pub struct ValueIterationJob {
    /// The map's model: each (state, action)'s few successors.
    model: TabularMdp,
    params: ParamValues,
    values: DVector<f64>,
    greedy: DMatrix<f64>,
    sweeps: u64,
}

pub fn schema() -> Vec<ParamSpec> {
    vec![
        ParamSpec::float("gamma", 0.95, 0.0, 1.0, "discount factor gamma").live(),
        ParamSpec::float(
            "tolerance",
            1e-6,
            1e-12,
            1.0,
            "stop once no value changes by more than this in a sweep",
        ),
        ParamSpec::integer(
            "max_sweeps",
            1000.0,
            1.0,
            100_000.0,
            "give up (the values do not converge) after this many sweeps",
        ),
    ]
}

const SCALARS: [ScalarSpec; 3] = [
    ScalarSpec::new("bellman_residual", "Bellman residual", "convergence"),
    ScalarSpec::new("start_value", "value of the start", "value"),
    ScalarSpec::new(
        "policy_changes",
        "states whose greedy action changed",
        "policy",
    ),
];

const VIEWS: [ViewSpec; 1] = [ViewSpec {
    name: "value_iteration/grid",
    label: "values and greedy policy",
    kind: ViewKind::Grid(&[GridLayer::Values, GridLayer::Policy]),
}];

impl ValueIterationJob {
    pub fn new(layout: GridLayout, params: ParamValues) -> Self {
        let n = layout.n_states();
        ValueIterationJob {
            values: DVector::zeros(n),
            greedy: DMatrix::zeros(n, GRID_ACTIONS),
            model: layout.model(),
            params,
            sweeps: 0,
        }
    }
}

impl Job for ValueIterationJob {
    fn progress_name(&self) -> &'static str {
        "sweeps"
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
        let gamma = self.params.get("gamma");
        let (values, residual) = bellman_sweep(&self.model, &self.values, gamma);
        self.values = values;
        self.sweeps += 1;
        let q = self.model.q_from_values(&self.values, gamma);
        let greedy = TabularMdp::greedy_policy(&q);
        let changes = (0..greedy.nrows())
            .filter(|&s| greedy.row(s) != self.greedy.row(s))
            .count();
        self.greedy = greedy;
        let converged = residual < self.params.get("tolerance");
        if !converged && self.sweeps >= self.params.get("max_sweeps") as u64 {
            return Err(JobError(format!(
                "value iteration did not converge in {} sweeps (residual {residual:e}): with gamma = {gamma} some state never reaches a terminal state and keeps collecting reward",
                self.sweeps
            )));
        }
        let layers = GridLayers {
            values: Some(self.values.iter().copied().collect()),
            policy: Some(
                self.greedy
                    .row_iter()
                    .map(|r| r.iter().copied().collect())
                    .collect(),
            ),
            ..GridLayers::default()
        };
        let start_value = self.model.start.dot(&self.values);
        Ok(StepReport {
            progress: self.sweeps,
            scalars: vec![Some(residual), Some(start_value), Some(changes as f64)],
            detail: serde_json::json!({ "sweep": self.sweeps, "bellman_residual": residual, "start_value": start_value }),
            views: vec![(VIEWS[0].name, View::Grid(layers))],
            logs: Vec::new(),
            ended: converged.then(|| format!("converged after {} sweeps", self.sweeps)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::GridMap;

    #[test]
    fn cliff_optimum_walks_along_the_edge() {
        let layout = GridLayout::new(crate::env::maps::named("cliff").unwrap());
        let solution = value_iteration(&layout.model(), 1.0, 1e-10, 10_000).unwrap();
        let start = layout.state_at(3, 0).unwrap();
        // Up once, eleven steps right, down once: 13 steps at -1 each.
        assert!(
            (solution.values[start] + 13.0).abs() < 1e-9,
            "{}",
            solution.values[start]
        );
    }

    #[test]
    fn gamma_decides_between_the_near_small_goal_and_the_far_large_one() {
        let layout = GridLayout::new(crate::env::maps::named("two_goals").unwrap());
        let mdp = layout.model();
        let start = layout.state_at(2, 4).unwrap();
        let action_at = |gamma| {
            let solution = value_iteration(&mdp, gamma, 1e-12, 10_000).unwrap();
            (0..4)
                .find(|&a| solution.policy[(start, a)] == 1.0)
                .unwrap()
        };
        assert_eq!(action_at(0.5), 3, "impatient: left to the near goal");
        assert_ne!(action_at(0.95), 3, "patient: towards the far goal");
    }

    #[test]
    fn the_job_sweeps_to_the_solvers_values_and_reports_its_residual() {
        let mdp = GridLayout::new(crate::env::maps::named("maze").unwrap()).model();
        let solution = value_iteration(&mdp, 0.9, 1e-9, 10_000).unwrap();
        let mut params = ParamValues::defaults(schema());
        params.set("tolerance", 1e-9).unwrap();
        params.set("gamma", 0.9).unwrap();
        let mut job = ValueIterationJob::new(
            GridLayout::new(crate::env::maps::named("maze").unwrap()),
            params,
        );
        let mut residuals = Vec::new();
        let last = loop {
            let step = job.step().unwrap();
            residuals.push(step.scalars[0].unwrap());
            if step.ended.is_some() {
                break step;
            }
        };
        assert_eq!(residuals.len(), solution.iterations);
        let View::Grid(layers) = &last.views[0].1 else {
            panic!("value iteration shows a grid")
        };
        let values = layers.values.as_ref().unwrap();
        let gap = values
            .iter()
            .zip(solution.values.iter())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(gap < 1e-12, "job and solver differ by {gap}");
        // A gamma-contraction: no sweep's residual exceeds gamma times the one before.
        for pair in residuals.windows(2) {
            assert!(pair[1] <= 0.9 * pair[0] + 1e-15, "{pair:?}");
        }
    }

    #[test]
    fn the_job_fails_with_a_reason_when_values_never_converge() {
        let map = GridMap::parse("step_reward = -1\nS.#G").unwrap();
        let mut params = ParamValues::defaults(schema());
        params.set("gamma", 1.0).unwrap();
        params.set("max_sweeps", 50.0).unwrap();
        let mut job = ValueIterationJob::new(GridLayout::new(map), params);
        let error = (0..50).find_map(|_| job.step().err()).expect("an error");
        assert!(error.0.contains("did not converge in 50 sweeps"), "{error}");
    }

    #[test]
    fn reports_failure_to_converge_instead_of_looping() {
        let mdp = GridLayout::new(GridMap::parse("slip = 0.5\nS....G").unwrap()).model();
        assert!(value_iteration(&mdp, 0.999_999, 1e-15, 3).is_err());
    }
}
