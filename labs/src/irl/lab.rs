//! MaxEnt IRL as a lab: its parameters (one schema for the command line, the page and
//! validation), a session stepped one iteration at a time, what it shows (the recovered reward
//! and the true one on the map, expert and learner visits, the soft-optimal policy), and the
//! transfer of the recovered reward to a changed map, beside a cloned policy on the same map.

use super::apprenticeship::sharpened;
use super::maxent::{IterationReport, MaxEntIrl, SparseFeatures, StoppingRule};
use crate::env::gridworld::{Cell, Features, GridLayout};
use crate::imitation::bc::{Dataset, Imitator, TabularClone};
use crate::imitation::trajectory::{Trajectory, validate};
use crate::job::GridLayers;
use crate::params::{ParamSpec, ParamValues};
use crate::tabular::soft_value_iteration::{occupancy, soft_value_iteration};
use nalgebra::{DMatrix, DVector};
use rand::Rng as _;
use serde_json::{Value, json};
use std::sync::Arc;

pub fn schema() -> Vec<ParamSpec> {
    vec![
        ParamSpec::integer(
            "horizon",
            50.0,
            1.0,
            1000.0,
            "steps of the finite horizon H",
        ),
        ParamSpec::float(
            "gamma",
            1.0,
            0.5,
            1.0,
            "discount of the visits (1: the finite-horizon form)",
        ),
        ParamSpec::float(
            "learning_rate",
            0.3,
            0.001,
            10.0,
            "Adam's step size on the reward weights",
        ),
        ParamSpec::integer(
            "max_iterations",
            300.0,
            1.0,
            100_000.0,
            "iterations at most",
        ),
        ParamSpec::integer(
            "episodes",
            20.0,
            1.0,
            10_000.0,
            "episodes of the optimal policy, when no demonstrations are given",
        ),
        ParamSpec::float(
            "expert_noise",
            0.0,
            0.0,
            1.0,
            "chance that the optimal demonstrator acts at random",
        ),
    ]
}

/// The map and reward features a lab opens on, on its page and on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Opening {
    pub map: &'static str,
    pub features: &'static str,
}

pub const IRL_OPENING: Opening = Opening {
    map: "small",
    features: "onehot",
};

/// On `station` with row and column features the projection takes some thirty iterations
/// to close the margin, so there is a fall to watch; one-hot features on `small` match the
/// demonstrations at the second.
pub const APPRENTICESHIP_OPENING: Opening = Opening {
    map: "station",
    features: "coords",
};

/// Random rewards the feature-matching bound is shown on.
const BOUND_SAMPLES: usize = 200;

/// Apprenticeship learning's parameters.
pub fn apprenticeship_schema() -> Vec<ParamSpec> {
    let shared = schema()
        .into_iter()
        .filter(|s| ["horizon", "episodes", "expert_noise"].contains(&s.name));
    shared
        .chain([
            ParamSpec::float(
                "epsilon",
                1e-3,
                1e-9,
                100.0,
                "stop once t = ||mu_E - mu_bar||_2 is at most this",
            ),
            // On station with row and column features the margin falls from about 50 to a
            // tenth in 30 iterations, and creeps on after.
            ParamSpec::integer("max_iterations", 30.0, 1.0, 10_000.0, "iterations at most"),
        ])
        // One computation a request: every change recomputes it.
        .map(ParamSpec::live)
        .collect()
}

/// Apprenticeship learning by projection from the demonstrations (the optimal policy's when
/// none are given) to its end: t per iteration, the mixture, and its feature expectations and
/// true return beside the demonstrations'.
pub fn apprenticeship(
    layout: &GridLayout,
    features: FeatureSet,
    demonstrations: Option<Vec<Trajectory>>,
    params: &ParamValues,
    seed: u64,
) -> Result<Value, String> {
    let mut session = ApprenticeshipSession::new(layout, features, demonstrations, params, seed)?;
    while !session.finished() {
        session.step();
    }
    Ok(session.summary())
}

/// Apprenticeship learning one projection iteration at a time, with the true returns of the
/// policies it finds.
pub struct ApprenticeshipSession {
    layout: GridLayout,
    dynamics: Arc<dyn crate::tabular::soft_value_iteration::Dynamics>,
    start: DVector<f64>,
    truth: DVector<f64>,
    expert: DVector<f64>,
    expert_return: f64,
    method: super::apprenticeship::Projection,
    /// The true return of each policy found so far, the uniform start first.
    returns: Vec<f64>,
    demonstrations: usize,
    rng: crate::Rng,
}

/// What one projection iteration reached.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ProjectionReport {
    pub iteration: usize,
    /// t = ||mu_E - mu_bar||_2 before the iteration's policy joined.
    pub margin: f64,
    /// ||mu_bar - mu_E||_1 after it: the bound on the return gap under any ||w||_inf <= 1.
    pub l1_gap: f64,
    /// The mixture's true return after it.
    pub mixture_return: f64,
    pub expert_return: f64,
}

impl ApprenticeshipSession {
    pub fn new(
        layout: &GridLayout,
        features: FeatureSet,
        demonstrations: Option<Vec<Trajectory>>,
        params: &ParamValues,
        seed: u64,
    ) -> Result<Self, String> {
        let mut rng = crate::seeded_rng(seed);
        let (demonstrations, _) = demonstrations_on(layout, demonstrations, params, &mut rng)?;
        let horizon = params.usize("horizon");
        let dynamics: Arc<dyn crate::tabular::soft_value_iteration::Dynamics> =
            Arc::new(layout.slip_dynamics());
        let matrix = features.matrix(layout);
        let start = layout.start_distribution();
        let visits =
            super::maxent::demonstrated_visits(&demonstrations, layout.n_states(), horizon, 1.0);
        let expert = matrix.tr_mul(&visits);
        let truth = layout.state_reward();
        let stop = (params.get("epsilon"), params.usize("max_iterations"));
        let method = super::apprenticeship::Projection::new(
            dynamics.clone(),
            matrix,
            start.clone(),
            expert.clone(),
            horizon,
            stop,
        );
        let mut session = ApprenticeshipSession {
            layout: layout.clone(),
            dynamics,
            start,
            expert_return: visits.dot(&truth),
            truth,
            expert,
            method,
            returns: Vec::new(),
            demonstrations: demonstrations.len(),
            rng,
        };
        session.measure_new_policies();
        Ok(session)
    }

    pub fn finished(&self) -> bool {
        self.method.finished()
    }

    fn measure_new_policies(&mut self) {
        let (policies, _) = self.method.policies();
        for policy in &policies[self.returns.len()..] {
            let visits =
                super::apprenticeship::expected_visits(&*self.dynamics, &self.start, policy);
            self.returns.push(visits.dot(&self.truth));
        }
    }

    /// The mixture's true return: each policy's, weighted by its chance of being picked.
    fn mixture_return(&self) -> f64 {
        let (_, mixture) = self.method.policies();
        mixture.iter().zip(&self.returns).map(|(l, r)| l * r).sum()
    }

    pub fn step(&mut self) -> ProjectionReport {
        let step = self.method.step().clone();
        self.measure_new_policies();
        ProjectionReport {
            iteration: step.iteration,
            margin: step.margin,
            l1_gap: self.method.l1_gap(),
            mixture_return: self.mixture_return(),
            expert_return: self.expert_return,
        }
    }

    /// The last iteration's reward w^T x and the newest policy (at t = 0), for the map.
    pub fn picture(&self) -> (DVector<f64>, Vec<Vec<f64>>) {
        let reward = self
            .method
            .last_reward()
            .unwrap_or_else(|| DVector::zeros(self.layout.n_states()));
        let (policies, _) = self.method.policies();
        let newest = &policies.last().expect("the uniform policy at least")[0];
        let arrows = newest
            .row_iter()
            .map(|r| r.iter().copied().collect())
            .collect();
        (reward, arrows)
    }

    /// Everything found: the steps, the mixture and its features, its true return beside the
    /// demonstrations', and the bound checked on random rewards.
    pub fn summary(&mut self) -> Value {
        let found = self.method.result();
        // The bound on random rewards: |w^T (mu_bar - mu_E)| <= ||mu_bar - mu_E||_1 when
        // ||w||_inf <= 1.
        let difference = DVector::from_vec(found.mixture_features.clone()) - &self.expert;
        let rng = &mut self.rng;
        let bound_check: Vec<f64> = (0..BOUND_SAMPLES)
            .map(|_| {
                let w = DVector::from_fn(difference.len(), |_, _| rng.random_range(-1.0..=1.0));
                w.dot(&difference).abs()
            })
            .collect();
        let mut answer = json!(found);
        answer["bound_check"] = json!(bound_check);
        answer["expert_features"] = json!(self.expert.as_slice());
        answer["expert_return"] = json!(self.expert_return);
        answer["mixture_return"] = json!(self.mixture_return());
        answer["demonstrations"] = json!(self.demonstrations);
        answer
    }
}

/// The state features a reward is linear in: one set, or several side by side (the user picks
/// them), each in the order given. The reward's weights are the sets' weights one after another.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FeatureSet(Vec<Features>);

impl FeatureSet {
    pub const NAMES: &str = "onehot, coords, celltype, or several joined by commas";

    pub fn one(features: Features) -> Self {
        FeatureSet(vec![features])
    }

    /// `onehot`, `coords`, `celltype`, or several of them joined by commas (`coords,celltype`).
    pub fn parse(names: &str) -> Result<Self, String> {
        let mut sets = Vec::new();
        for name in names.split(',').map(str::trim) {
            let features = match name {
                "onehot" | "one_hot" => Features::OneHot,
                "coords" | "coordinates" => Features::Coordinates,
                "celltype" | "cell_type" => Features::CellType,
                other => {
                    return Err(format!(
                        "unknown feature set '{other}' (onehot, coords, celltype)"
                    ));
                }
            };
            if sets.contains(&features) {
                return Err(format!("the feature set '{name}' is named twice"));
            }
            sets.push(features);
        }
        Ok(FeatureSet(sets))
    }

    /// One row per state: each set's columns, one set after another.
    pub fn matrix(&self, layout: &GridLayout) -> DMatrix<f64> {
        if let [only] = self.0[..] {
            return layout.feature_matrix(only);
        }
        let blocks: Vec<DMatrix<f64>> = self.0.iter().map(|&f| layout.feature_matrix(f)).collect();
        let columns: Vec<_> = blocks.iter().flat_map(|b| b.column_iter()).collect();
        DMatrix::from_columns(&columns)
    }

    /// The same rows as `matrix`, kept as their nonzero entries: MaxEnt IRL reads only those,
    /// and a one-hot matrix of a 32 x 32 map would be 8 MB of zeros.
    pub fn sparse(&self, layout: &GridLayout) -> SparseFeatures {
        let rows = (0..layout.n_states())
            .map(|s| {
                let mut offset = 0;
                let mut row = Vec::new();
                for &f in &self.0 {
                    row.extend(layout.active_features(s, f).map(|j| (offset + j, 1.0)));
                    offset += layout.feature_dim(f);
                }
                row
            })
            .collect();
        let dim = self.0.iter().map(|&f| layout.feature_dim(f)).sum();
        SparseFeatures::new(dim, rows)
    }

    /// Each set with its slice of the weights, on `layout`.
    fn blocks<'w>(
        &self,
        layout: &GridLayout,
        w: &'w DVector<f64>,
    ) -> impl Iterator<Item = (Features, &'w [f64])> {
        let mut offset = 0;
        self.0.iter().map(move |&f| {
            let dim = layout.feature_dim(f);
            offset += dim;
            (f, &w.as_slice()[offset - dim..offset])
        })
    }
}

/// A policy's table, a row of action probabilities per state.
fn rows_of(policy: &DMatrix<f64>) -> Vec<Vec<f64>> {
    policy
        .row_iter()
        .map(|r| r.iter().copied().collect())
        .collect()
}

/// A reward per state less its mean over the plain floor (the start included): the footing the
/// recovered reward and the map's own are shown on. MaxEnt's reward is paid at every step, and
/// in its absorbing model a terminal state goes on paying it, so only differences between
/// states mean anything and a constant is free; the map's own reward is paid once, on
/// entering. Measured from the floor, 0 is "like any floor cell" on both maps.
pub fn over_the_floor(layout: &GridLayout, reward: &DVector<f64>) -> DVector<f64> {
    let floor: Vec<f64> = (0..layout.n_states())
        .filter(|&s| matches!(layout.cell_of(s), Cell::Floor | Cell::Start))
        .map(|s| reward[s])
        .collect();
    let level = if floor.is_empty() {
        0.0
    } else {
        floor.iter().sum::<f64>() / floor.len() as f64
    };
    reward.add_scalar(-level)
}

/// A vector over states as the map's rows, null on walls.
pub fn on_the_map(layout: &GridLayout, values: &DVector<f64>) -> Vec<Vec<Option<f64>>> {
    (0..layout.map.height)
        .map(|r| {
            (0..layout.map.width)
                .map(|c| layout.state_at(r, c).map(|s| values[s]))
                .collect()
        })
        .collect()
}

/// The gridworld demonstrations recorded on `layout`, checked; the optimal policy's when none
/// are given.
/// The demonstrations, and the policy that produced them when it is known (the optimal
/// demonstrator's, noise included, for the exact visits the samples estimate).
fn demonstrations_on(
    layout: &GridLayout,
    given: Option<Vec<Trajectory>>,
    params: &ParamValues,
    rng: &mut crate::Rng,
) -> Result<(Vec<Trajectory>, Option<DMatrix<f64>>), String> {
    let mut env = crate::env::gridworld::Gridworld::new(layout.map.clone(), Features::OneHot);
    match given {
        Some(demonstrations) => {
            for (i, d) in demonstrations.iter().enumerate() {
                validate(d, &env).map_err(|e| format!("demonstration {i}: {e}"))?;
            }
            Ok((demonstrations, None))
        }
        None => {
            let noise = params.get("expert_noise");
            let expert = crate::imitation::experts::GridExpert::new(layout, 0.98, noise)
                .map_err(|e| e.to_string())?;
            let policy = DMatrix::from_fn(layout.n_states(), 4, |s, a| {
                noise / 4.0
                    + if expert.label(s) == a {
                        1.0 - noise
                    } else {
                        0.0
                    }
            });
            let episodes = expert.demonstrate(&mut env, params.usize("episodes"), rng);
            Ok((episodes, Some(policy)))
        }
    }
}

pub struct IrlSession {
    layout: GridLayout,
    features: FeatureSet,
    irl: MaxEntIrl,
    rule: StoppingRule,
    demonstrations: Vec<Trajectory>,
    /// The demonstrator's exact visits, when its policy is known: what the sampled
    /// demonstrations estimate.
    exact_expert: Option<DVector<f64>>,
    last: Option<IterationReport>,
}

impl IrlSession {
    pub fn new(
        layout: &GridLayout,
        features: FeatureSet,
        demonstrations: Option<Vec<Trajectory>>,
        params: &ParamValues,
        seed: u64,
    ) -> Result<Self, String> {
        let mut rng = crate::seeded_rng(seed);
        let (demonstrations, demonstrator) =
            demonstrations_on(layout, demonstrations, params, &mut rng)?;
        let horizon = params.usize("horizon");
        let irl = MaxEntIrl::from_demonstrations(
            Arc::new(layout.slip_dynamics()),
            features.sparse(layout),
            layout.start_distribution(),
            &demonstrations,
            horizon,
            params.get("gamma"),
        )?
        .with_learning_rate(params.get("learning_rate"));
        let rule = StoppingRule {
            max_iterations: params.usize("max_iterations"),
            ..StoppingRule::for_horizon(horizon)
        };
        let exact_expert = demonstrator.map(|policy| irl.visits_under_stationary(&policy));
        Ok(IrlSession {
            layout: layout.clone(),
            features,
            irl,
            rule,
            demonstrations,
            exact_expert,
            last: None,
        })
    }

    pub fn step(&mut self) -> IterationReport {
        let report = self.irl.step();
        self.last = Some(report);
        report
    }

    pub fn converged(&self) -> bool {
        self.last.is_some_and(|r| {
            r.gradient_norm <= self.rule.gradient_norm
                || r.visitation_gap <= self.rule.visitation_gap
        })
    }

    pub fn finished(&self) -> bool {
        self.converged() || self.irl.iteration >= self.rule.max_iterations
    }

    /// The recovered reward over the floor, a row per state of the soft-optimal policy at
    /// t = 0, and the learner's visits.
    pub fn picture(&mut self) -> (DVector<f64>, Vec<Vec<f64>>, DVector<f64>) {
        let visits = self.irl.solve();
        let policy = rows_of(&self.irl.soft().policy[0]);
        (
            over_the_floor(&self.layout, &self.irl.reward()),
            policy,
            visits,
        )
    }

    /// What stays the same while the reward is learned, a value per state: the map's own reward
    /// over the floor and the demonstrations' visits.
    pub fn fixed_layers(&self) -> (Vec<f64>, Vec<f64>) {
        let true_reward = over_the_floor(&self.layout, &self.layout.state_reward());
        let expert = self.irl.expert_visitation();
        (
            true_reward.iter().copied().collect(),
            expert.iter().copied().collect(),
        )
    }

    /// What `policylab irl` prints and the page draws at the end.
    pub fn summary(&mut self) -> Value {
        let (reward, policy, visits) = self.picture();
        let recovered_likelihood = self.irl.log_likelihood(self.irl.soft());
        let exact = self.exact_expert.as_ref();
        let mut summary = json!({
            "exact_expert_visitation": exact.map(|d| on_the_map(&self.layout, d)),
            "gap_to_exact_expert": exact.map(|d| (d - &visits).amax()),
            "weights": self.irl.weights.as_slice(),
            "reward_map": on_the_map(&self.layout, &reward),
            "true_reward_map": on_the_map(
                &self.layout,
                &over_the_floor(&self.layout, &self.layout.state_reward()),
            ),
            "expert_visitation": on_the_map(&self.layout, self.irl.expert_visitation()),
            "learner_visitation": on_the_map(&self.layout, &visits),
            "policy": policy,
            "iterations": self.irl.iteration,
            "converged": self.converged(),
            "demonstrations": self.demonstrations.len(),
        });
        summary["ambiguity"] = self.ambiguity(recovered_likelihood).into();
        summary
    }

    /// The ambiguity of the problem: rewards under which the optimal demonstrator is optimal
    /// (w = 0, under which every policy is; the map's own; ten times it), beside the one MaxEnt
    /// recovered. For each: its map, how far the demonstrator's policy falls short of the best
    /// return under it (0: optimal), and how likely it makes the demonstrations, which is what
    /// MaxEnt maximises (the recovered reward's, `recovered_likelihood`, is already known).
    fn ambiguity(&mut self, recovered_likelihood: Option<f64>) -> Vec<Value> {
        let truth = self.layout.state_reward();
        let recovered = self.irl.reward();
        let expert = self.optimal_visits(&truth);
        let sharp_truth = sharpened(&truth);
        let return_of = |visits: &[DVector<f64>], reward: &DVector<f64>| -> f64 {
            visits.iter().map(|d| d.dot(reward)).sum()
        };
        let candidates = [
            ("zero", DVector::zeros(self.layout.n_states())),
            ("the map's own", truth.clone()),
            ("ten times the map's own", &truth * 10.0),
            ("recovered by MaxEnt", recovered.clone()),
        ];
        let mut rows = Vec::new();
        for (name, reward) in candidates {
            // The demonstrator is the optimal policy under the map's own reward and under any
            // reward that sharpens to the same (ten times it, when the scaling is exact), and
            // under the zero reward every policy returns 0.
            let same_policy = sharpened(&reward) == sharp_truth;
            let expert_shortfall = if same_policy || reward.iter().all(|&r| r == 0.0) {
                0.0
            } else {
                let best = self.optimal_visits(&reward);
                return_of(&best, &reward) - return_of(&expert, &reward)
            };
            let log_likelihood = if reward == recovered {
                recovered_likelihood
            } else {
                self.irl.log_likelihood_under(&reward)
            };
            rows.push(json!({
                "name": name,
                "reward_map": on_the_map(&self.layout, &over_the_floor(&self.layout, &reward)),
                "expert_shortfall": expert_shortfall,
                "log_likelihood": log_likelihood,
            }));
        }
        rows
    }

    /// Per-step visits of the optimal policy under `reward`.
    fn optimal_visits(&mut self, reward: &DVector<f64>) -> Vec<DVector<f64>> {
        let start = self.layout.start_distribution();
        self.irl.solve_where_read(&sharpened(reward), 1.0);
        let policy = &self.irl.soft().policy;
        let (per_step, _) = occupancy(self.irl.dynamics(), policy, &start, 1.0);
        per_step.into_iter().take(self.irl.horizon()).collect()
    }

    /// The recovered reward on `changed` (walls or starts moved, or a map of another size):
    /// one-hot weights follow their cell, coordinate weights their row and column, cell-type
    /// weights the cell's type; a cell, row or column the old map did not have earns 0. Several
    /// sets add their parts.
    fn reward_on(&self, changed: &GridLayout) -> DVector<f64> {
        let (height, width) = (self.layout.map.height, self.layout.map.width);
        let blocks: Vec<_> = self
            .features
            .blocks(&self.layout, &self.irl.weights)
            .collect();
        DVector::from_fn(changed.n_states(), |s, _| {
            let (r, c) = changed.positions[s];
            let part = |&(features, w): &(Features, &[f64])| match features {
                Features::OneHot => self.layout.state_at(r, c).map_or(0.0, |old| w[old]),
                Features::Coordinates => {
                    (if r < height { w[r] } else { 0.0 })
                        + (if c < width { w[height + c] } else { 0.0 })
                }
                Features::CellType => {
                    let mut x = vec![0.0f32; 4];
                    changed.write_features(s, Features::CellType, &mut x);
                    x.iter().zip(w).map(|(&x, w)| f64::from(x) * w).sum()
                }
            };
            blocks.iter().map(part).sum()
        })
    }

    /// The lecture's argument on a changed map: the optimal policy for the recovered reward,
    /// the expert (optimal for the true reward there) and the behavioral clone of the same
    /// demonstrations (its table followed cell by cell), each's true expected return over the
    /// horizon, exactly.
    pub fn transfer(&self, changed: &GridLayout) -> Value {
        self.transfer_with_map(changed).0
    }

    /// `transfer`'s figures, and the recovered reward over the floor of `changed` with the
    /// policy it gives there, as layers on that map.
    pub fn transfer_with_map(&self, changed: &GridLayout) -> (Value, GridLayers) {
        let horizon = self.irl.horizon();
        let dynamics = changed.slip_dynamics();
        let start = changed.start_distribution();
        let truth = changed.state_reward();
        let true_return = |policy: &[DMatrix<f64>]| -> f64 {
            let (per_step, _) = occupancy(&dynamics, policy, &start, 1.0);
            per_step[..horizon].iter().map(|d| d.dot(&truth)).sum()
        };
        // The optimal policy for a reward, as the soft one at a large inverse temperature.
        let optimal_for = |reward: &DVector<f64>| {
            soft_value_iteration(&dynamics, &(reward * 1e3), horizon, 1.0).policy
        };
        let reward = self.reward_on(changed);
        let irl_policy = optimal_for(&reward);
        let expert_policy = optimal_for(&truth);
        let clone = self.clone_on(changed);
        let clone_policy = vec![clone.clone(); horizon];
        let floor_reward = over_the_floor(changed, &reward);
        let figures = json!({
            "reward_map": on_the_map(changed, &floor_reward),
            "irl_return": true_return(&irl_policy),
            "expert_return": true_return(&expert_policy),
            "clone_return": true_return(&clone_policy),
            "irl_policy": rows_of(&irl_policy[0]),
            "clone_policy": rows_of(&clone_policy[0]),
        });
        let layers = GridLayers {
            reward: Some(floor_reward.iter().copied().collect()),
            policy: Some(rows_of(&irl_policy[0])),
            rows: Some(changed.map.rows()),
            ..GridLayers::default()
        };
        (figures, layers)
    }

    /// Behavioral cloning of the demonstrations, its table carried to `changed` cell by cell
    /// (a cell it never saw: at random).
    fn clone_on(&self, changed: &GridLayout) -> DMatrix<f64> {
        let mut clone = TabularClone::new(self.layout.n_states(), 4, 0.01);
        clone.fit(
            &Dataset::from_trajectories(&self.demonstrations),
            &mut crate::seeded_rng(0),
        );
        let table = clone.table();
        DMatrix::from_fn(changed.n_states(), 4, |s, a| {
            let (r, c) = changed.positions[s];
            self.layout
                .state_at(r, c)
                .map_or(0.25, |old| table[(old, a)])
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::GridMap;

    fn layout(text: &str) -> GridLayout {
        GridLayout::new(GridMap::parse(text).unwrap())
    }

    /// The lecture's argument: the map's start moves to the far side of a wall the
    /// demonstrations never had to go round. The clone's table knows only the old way; the
    /// recovered reward (coordinates, so it is defined on every cell) still says where the goal
    /// is, and its policy earns far more than the clone's.
    #[test]
    fn a_recovered_reward_transfers_to_a_changed_map_where_the_clone_does_not() {
        let old = layout("step_reward = -0.05\nS.......\n........\n........\n.......G\n");
        let changed = layout("step_reward = -0.05\n........\n.######.\n.......S\n.......G\n");
        let mut params = ParamValues::defaults(schema());
        params.set("horizon", 30.0).unwrap();
        let mut session = IrlSession::new(
            &old,
            FeatureSet::one(Features::Coordinates),
            None,
            &params,
            0,
        )
        .unwrap();
        while !session.finished() {
            session.step();
        }
        let moved = session.transfer(&changed);
        let (irl, clone, expert) = (
            moved["irl_return"].as_f64().unwrap(),
            moved["clone_return"].as_f64().unwrap(),
            moved["expert_return"].as_f64().unwrap(),
        );
        assert!(irl > clone + 0.5 * (expert - clone), "{moved}");
        assert!(irl <= expert + 1e-9, "{moved}");
    }

    /// Coordinates give every row and column a weight, cell types every kind of cell: side by
    /// side they explain the demonstrations better than either alone, and the recovered reward
    /// has both sets' weights.
    #[test]
    fn two_feature_sets_side_by_side_explain_the_demonstrations_better_than_each() {
        let small = GridLayout::new(crate::env::maps::named("small").unwrap());
        let mut params = ParamValues::defaults(schema());
        params.set("max_iterations", 200.0).unwrap();
        let fitted = |names: &str| {
            let features = FeatureSet::parse(names).unwrap();
            let mut session = IrlSession::new(&small, features, None, &params, 0).unwrap();
            while !session.finished() {
                session.step();
            }
            let report = session.step();
            (report.log_likelihood.unwrap(), session.irl.weights.len())
        };
        let (coords, celltype, both) = (
            fitted("coords"),
            fitted("celltype"),
            fitted("coords,celltype"),
        );
        assert_eq!(both.1, coords.1 + celltype.1);
        assert!(
            both.0 > coords.0.max(celltype.0),
            "log-likelihoods: coords {}, celltype {}, both {}",
            coords.0,
            celltype.0,
            both.0
        );
    }

    #[test]
    fn a_feature_set_named_wrong_or_twice_is_refused_by_name() {
        let unknown = FeatureSet::parse("coords,colour").unwrap_err();
        assert!(unknown.contains("'colour'"), "{unknown}");
        let twice = FeatureSet::parse("coords,coordinates").unwrap_err();
        assert!(twice.contains("named twice"), "{twice}");
    }

    /// Over the floor, the map's own reward is 0 on every floor cell and what entering pays
    /// elsewhere, the step's cost taken out; the recovered reward averages 0 on the floor.
    #[test]
    fn both_rewards_are_shown_over_the_floor() {
        let map = layout("step_reward = -0.1\nS..X\n...G\n");
        let truth = over_the_floor(&map, &map.state_reward());
        for s in 0..map.n_states() {
            let expected = match map.cell_of(s) {
                Cell::Goal => 1.0,
                Cell::Pit => -1.0,
                _ => 0.0,
            };
            assert!(
                (truth[s] - expected).abs() < 1e-12,
                "state {s}: {}",
                truth[s]
            );
        }
        let mut params = ParamValues::defaults(schema());
        params.set("horizon", 10.0).unwrap();
        let mut session =
            IrlSession::new(&map, FeatureSet::one(Features::OneHot), None, &params, 0).unwrap();
        session.step();
        let (recovered, _, _) = session.picture();
        let floor: Vec<f64> = (0..map.n_states())
            .filter(|&s| matches!(map.cell_of(s), Cell::Floor | Cell::Start))
            .map(|s| recovered[s])
            .collect();
        assert!(floor.iter().sum::<f64>().abs() < 1e-9, "{floor:?}");
        assert!(
            floor.iter().any(|r| r.abs() > 1e-6),
            "a reward that varies: {floor:?}"
        );
    }

    /// Every feature set carries its reward to a map of another size.
    #[test]
    fn a_recovered_reward_is_defined_on_a_map_of_another_size() {
        let old = layout("S..\n...\n..G\n");
        let wider = layout("S....\n.....\n....G\n.....\n");
        let mut params = ParamValues::defaults(schema());
        params.set("horizon", 10.0).unwrap();
        params.set("max_iterations", 5.0).unwrap();
        for names in ["onehot", "coords", "celltype", "coords,celltype"] {
            let features = FeatureSet::parse(names).unwrap();
            let mut session = IrlSession::new(&old, features, None, &params, 0).unwrap();
            session.step();
            let moved = session.transfer(&wider);
            let cells = moved["reward_map"].as_array().unwrap();
            assert_eq!((cells.len(), cells[0].as_array().unwrap().len()), (4, 5));
            assert!(moved["irl_return"].is_number(), "{names}: {moved}");
        }
    }

    /// The optimal demonstrator is optimal under w = 0, the map's reward and ten times it, and
    /// MaxEnt's reward explains the demonstrations better than any of them.
    #[test]
    fn several_rewards_make_the_expert_optimal_and_maxent_picks_the_likeliest() {
        let small = layout("step_reward = -0.05\nS...\n.#..\n...G\n");
        let mut params = ParamValues::defaults(schema());
        params.set("horizon", 15.0).unwrap();
        let mut session =
            IrlSession::new(&small, FeatureSet::one(Features::OneHot), None, &params, 0).unwrap();
        while !session.finished() {
            session.step();
        }
        let summary = session.summary();
        let candidates = summary["ambiguity"].as_array().unwrap();
        let likelihood = |i: usize| candidates[i]["log_likelihood"].as_f64().unwrap();
        for candidate in &candidates[..3] {
            let shortfall = candidate["expert_shortfall"].as_f64().unwrap();
            assert!(shortfall.abs() < 1e-6, "{candidate}");
        }
        assert!(
            (0..3).all(|i| likelihood(3) > likelihood(i)),
            "{candidates:?}"
        );
        // Under w = 0 the soft policy is uniform: log 1/4 a step.
        let steps: usize = session.demonstrations.iter().map(|d| d.len().min(15)).sum();
        let uniform = steps as f64 / session.demonstrations.len() as f64 * 0.25f64.ln();
        assert!((likelihood(0) - uniform).abs() < 1e-9);
    }

    /// The page draws the picture every few iterations and the summary at the end, and both
    /// solve into the arrays the iterations reuse: looking must not change what is learned.
    #[test]
    fn drawing_the_picture_between_iterations_leaves_the_learning_as_it_was() {
        let map = layout("slip = 0.2\nS.......\n.##..#..\n......#.\n.#......\n...X...G\n");
        let mut params = ParamValues::defaults(schema());
        params.set("horizon", 14.0).unwrap();
        let session =
            || IrlSession::new(&map, FeatureSet::one(Features::OneHot), None, &params, 3).unwrap();
        let (mut watched, mut unwatched) = (session(), session());
        for _ in 0..25 {
            let (seen, unseen) = (watched.step(), unwatched.step());
            assert_eq!(seen, unseen);
            watched.picture();
            watched.summary();
        }
        let bits = |s: &IrlSession| {
            s.irl
                .weights
                .iter()
                .map(|w| w.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&watched), bits(&unwatched));
        assert!(unwatched.irl.weights.amax() > 0.1, "the reward was learned");
    }

    /// The page's account of sampling: the fewer the demonstrations, the farther the learner's
    /// visits from the demonstrator's exact ones.
    #[test]
    fn fewer_demonstrations_leave_the_learner_farther_from_the_exact_expert() {
        let slippery = layout("slip = 0.2\nS....\n.....\n.....\n....G\n");
        let gap_with = |episodes: f64| {
            let mut params = ParamValues::defaults(schema());
            params.set("horizon", 20.0).unwrap();
            params.set("episodes", episodes).unwrap();
            let mut session = IrlSession::new(
                &slippery,
                FeatureSet::one(Features::OneHot),
                None,
                &params,
                1,
            )
            .unwrap();
            while !session.finished() {
                session.step();
            }
            session.summary()["gap_to_exact_expert"].as_f64().unwrap()
        };
        let (few, many) = (gap_with(2.0), gap_with(400.0));
        assert!(many < 0.5 * few, "2 episodes: {few}, 400: {many}");
    }

    #[test]
    fn a_demonstration_from_another_map_is_named() {
        let small = layout("S..\n...\n..G\n");
        let stray = Trajectory {
            obs: vec![vec![0.0], vec![40.0]],
            acts: vec![1],
            rews: vec![0.0],
            terminal: false,
        };
        let params = ParamValues::defaults(schema());
        let error = IrlSession::new(
            &small,
            FeatureSet::one(Features::OneHot),
            Some(vec![stray]),
            &params,
            0,
        )
        .err()
        .unwrap();
        assert!(error.starts_with("demonstration 0: obs"), "{error}");
    }
}
