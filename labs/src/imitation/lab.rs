//! The imitation labs as computations: behavioral cloning, DAgger and the compounding-error
//! experiment, each with one parameter schema per environment that the command line, the
//! pages and validation share, and one JSON answer.

use super::bc::{
    Dataset, EpochReport, Fitting, GridClone, Imitator, MlpClone, grid_clone_schema, mlp_schema,
};
use super::compounding;
use super::dagger::{BetaSchedule, Dagger, RoundReport, evaluate};
use super::experts::{CartPoleController, GridExpert, demonstrate_cartpole};
use super::trajectory::{Demonstrated, Trajectory, validate};
use crate::Rng;
use crate::env::Env;
use crate::env::cartpole::CartPole;
use crate::env::gridworld::{Features, GridLayout, Gridworld};
use crate::job::CartPoleReplay;
use crate::params::{ParamSpec, ParamValues};
use serde_json::{Value, json};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImitationLab {
    Bc,
    Dagger,
    Compounding,
    /// The scripted expert's demonstrations, as a file the labs import.
    Demonstrate,
}

/// Where the lab runs, and the demonstrations it learns from (None: the scripted expert's).
pub enum Setting<'a> {
    Gridworld {
        layout: &'a GridLayout,
        demonstrations: Option<Vec<Trajectory>>,
    },
    CartPole {
        demonstrations: Option<Vec<Trajectory>>,
    },
}

impl ImitationLab {
    pub const ALL: [ImitationLab; 4] = [
        ImitationLab::Bc,
        ImitationLab::Dagger,
        ImitationLab::Compounding,
        ImitationLab::Demonstrate,
    ];

    pub fn name(self) -> &'static str {
        match self {
            ImitationLab::Bc => "bc",
            ImitationLab::Dagger => "dagger",
            ImitationLab::Compounding => "compounding",
            ImitationLab::Demonstrate => "demonstrate",
        }
    }

    /// The map the lab opens on, on its page and on the command line: one that shows its
    /// point.
    pub const fn default_map(self) -> &'static str {
        match self {
            ImitationLab::Compounding | ImitationLab::Bc | ImitationLab::Dagger => "road",
            // A student records demonstrations key by key: a short way to the goal.
            ImitationLab::Demonstrate => "small",
        }
    }

    /// The lab's parameters on a gridworld (`on_gridworld`) or on CartPole.
    pub fn schema(self, on_gridworld: bool) -> Vec<ParamSpec> {
        let demonstrations = ParamSpec::integer(
            "demonstrations",
            10.0,
            1.0,
            1000.0,
            "scripted expert episodes, when no demonstrations are given",
        );
        let evaluation = ParamSpec::integer(
            "evaluation_episodes",
            20.0,
            1.0,
            10_000.0,
            "episodes the clone plays to measure its return",
        );
        let learner = || {
            if on_gridworld {
                grid_clone_schema()
            } else {
                mlp_schema()
            }
        };
        let dagger = || {
            vec![
                ParamSpec::integer("rounds", 10.0, 1.0, 1000.0, "DAgger rounds"),
                // A gridworld round labels about one episode of the road (63 steps).
                ParamSpec::integer(
                    "labels_per_round",
                    if on_gridworld { 64.0 } else { 500.0 },
                    1.0,
                    100_000.0,
                    "states rolled out and labelled by the expert in each round",
                ),
                // On a gridworld Ross et al.'s own beta_i = [i = 1]: from round 2 the learner
                // drives alone, so it reaches the lanes it drifts into and is shown the way back.
                ParamSpec::float(
                    "beta",
                    if on_gridworld { 0.0 } else { 0.5 },
                    0.0,
                    1.0,
                    "the chance that the expert acts at a step, after round 1",
                ),
                ParamSpec::float(
                    "beta_decay",
                    0.0,
                    0.0,
                    1.0,
                    "when above 0: beta_i = beta_decay^(i-1) instead of a constant beta",
                ),
                ParamSpec::flag(
                    "linear_beta",
                    false,
                    "beta_i = 1 - (i-1)/rounds instead of a constant beta",
                ),
            ]
        };
        let specs = match self {
            ImitationLab::Bc => [vec![demonstrations, evaluation], learner()].concat(),
            ImitationLab::Dagger => [dagger(), vec![evaluation], learner()].concat(),
            ImitationLab::Compounding => compounding::schema(),
            ImitationLab::Demonstrate if on_gridworld => {
                let expert = grid_clone_schema()
                    .into_iter()
                    .filter(|s| ["expert_noise", "gamma"].contains(&s.name));
                std::iter::once(demonstrations).chain(expert).collect()
            }
            ImitationLab::Demonstrate => vec![demonstrations],
        };
        // The compounding experiment recomputes on any change; a DAgger run takes these for
        // its next rounds; nothing changes a behavioral-cloning fit under way.
        let live = |name: &str| match self {
            ImitationLab::Compounding | ImitationLab::Demonstrate => true,
            ImitationLab::Dagger => [
                "labels_per_round",
                "beta",
                "beta_decay",
                "linear_beta",
                "evaluation_episodes",
            ]
            .contains(&name),
            ImitationLab::Bc => false,
        };
        specs
            .into_iter()
            .map(|spec| if live(spec.name) { spec.live() } else { spec })
            .collect()
    }

    pub fn run(self, setting: Setting, params: &ParamValues, seed: u64) -> Result<Value, String> {
        let mut rng = crate::seeded_rng(seed);
        match (self, setting) {
            (ImitationLab::Compounding, Setting::Gridworld { layout, .. }) => {
                Ok(json!(compounding::compare(layout, params, &mut rng)?))
            }
            (ImitationLab::Compounding, Setting::CartPole { .. }) => Err(
                "the compounding-error experiment runs on a gridworld's exact model".to_string(),
            ),
            (ImitationLab::Bc, setting) => {
                all_epochs(BcSession::new(setting, params, &mut rng)?, &mut rng)
            }
            (ImitationLab::Dagger, setting) => {
                all_rounds(DaggerSession::new(setting, params, &mut rng)?, &mut rng)
            }
            (ImitationLab::Demonstrate, setting) => demonstrations_file(setting, params, &mut rng),
        }
    }
}

impl std::str::FromStr for ImitationLab {
    type Err = String;
    fn from_str(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|lab| lab.name() == name)
            .ok_or_else(|| {
                format!(
                    "unknown imitation lab '{name}' ({})",
                    Self::ALL.map(Self::name).join(", ")
                )
            })
    }
}

/// N episodes of the scripted expert in the file format of an export: `env`, the gridworld's
/// `map_text`, `trajectories`.
fn demonstrations_file(
    setting: Setting,
    params: &ParamValues,
    rng: &mut Rng,
) -> Result<Value, String> {
    let episodes = params.usize("demonstrations");
    let (env, map_text, trajectories) = match setting {
        Setting::Gridworld { layout, .. } => {
            let mut lab = GridLab::new(layout, params)?;
            let trajectories = lab.expert.demonstrate(&mut lab.env, episodes, rng);
            ("gridworld", Some(layout.map.to_text()), trajectories)
        }
        Setting::CartPole { .. } => ("cartpole", None, demonstrate_cartpole(episodes, rng)),
    };
    let named: Vec<Value> = trajectories
        .iter()
        .enumerate()
        .map(|(i, trajectory)| {
            let mut value = json!(trajectory);
            value["name"] = json!(format!("expert {}", i + 1));
            value["recorded_by"] = json!("scripted expert");
            value
        })
        .collect();
    let mut file = json!({ "env": env, "trajectories": named });
    if let Some(text) = map_text {
        file["map_text"] = json!(text);
    }
    Ok(file)
}

fn all_epochs(mut session: BcSession, rng: &mut Rng) -> Result<Value, String> {
    while !session.finished() {
        session.epoch(rng);
    }
    session.summary(rng)
}

fn all_rounds(mut session: DaggerSession, rng: &mut Rng) -> Result<Value, String> {
    let mut rounds = Vec::new();
    while !session.finished() {
        let (report, bc_return) = session.round(rng);
        rounds.push(round_json(report, bc_return));
    }
    Ok(json!({ "rounds": rounds }))
}

fn schedule(params: &ParamValues) -> BetaSchedule {
    if params.flag("linear_beta") {
        BetaSchedule::Linear {
            rounds: params.usize("rounds"),
        }
    } else if params.get("beta_decay") > 0.0 {
        BetaSchedule::Exponential(params.get("beta_decay"))
    } else {
        BetaSchedule::Constant(params.get("beta"))
    }
}

/// Every given demonstration checked against the environment; the first bad one named.
pub(crate) fn checked<E: Demonstrated>(
    demonstrations: Vec<Trajectory>,
    env: &E,
) -> Result<Vec<Trajectory>, String> {
    for (i, demonstration) in demonstrations.iter().enumerate() {
        validate(demonstration, env).map_err(|e| format!("demonstration {i}: {e}"))?;
    }
    Ok(demonstrations)
}

pub(super) fn mean_return(demonstrations: &[Trajectory]) -> f64 {
    demonstrations
        .iter()
        .map(Trajectory::episode_return)
        .sum::<f64>()
        / demonstrations.len().max(1) as f64
}

/// Expected visits an episode from which a state counts as reached by a clone: a softmax clone
/// puts some mass everywhere, and the map frames where it drifts, not where it might.
const DRIFT_VISITS: f64 = 0.01;

pub(super) struct GridLab {
    pub(super) layout: GridLayout,
    /// The map's exact model, built once for every measure of a clone.
    mdp: crate::tabular::mdp::TabularMdp,
    pub(super) env: Gridworld,
    pub(super) expert: GridExpert,
}

impl GridLab {
    pub(super) fn new(layout: &GridLayout, params: &ParamValues) -> Result<Self, String> {
        let expert = GridExpert::new(layout, params.get("gamma"), params.get("expert_noise"))
            .map_err(|e| e.to_string())?;
        let env = Gridworld::new(layout.map.clone(), Features::OneHot);
        Ok(GridLab {
            layout: layout.clone(),
            mdp: layout.model(),
            env,
            expert,
        })
    }

    fn clone_of(
        &self,
        data: &Dataset,
        params: &ParamValues,
        rng: &mut Rng,
    ) -> (GridClone, Vec<EpochReport>) {
        let mut clone = GridClone::for_layout(&self.layout, params);
        let epochs = clone.fit(data, rng);
        (clone, epochs)
    }

    /// The exact value of a policy table from the start distribution, at the expert's gamma.
    fn exact_value(&self, policy: &nalgebra::DMatrix<f64>, gamma: f64) -> Result<f64, String> {
        let values = crate::tabular::policy_evaluation::evaluate(&self.mdp, policy, gamma)
            .map_err(|e| e.to_string())?;
        Ok(self.mdp.start.dot(&values))
    }

    /// The states the clone reaches within the time limit (by the model, `DRIFT_VISITS` times an
    /// episode or more) that no demonstration in `data` covered, with how often it is expected
    /// there: where it goes wrong, acting at random (a table) or as it did somewhere else (a
    /// softmax).
    fn uncovered_visits(&self, data: &Dataset, table: &nalgebra::DMatrix<f64>) -> Vec<Value> {
        let mut covered = vec![false; self.layout.n_states()];
        for obs in &data.obs {
            covered[obs[0] as usize] = true;
        }
        let mdp = &self.mdp;
        let transition = mdp.policy_transition(table);
        let (mut mass, mut reached) = (mdp.start.clone(), mdp.start.clone());
        for _ in 0..self.layout.map.time_limit {
            mass = transition.advance(&mass);
            reached += &mass;
        }
        (0..self.layout.n_states())
            .filter(|&s| reached[s] >= DRIFT_VISITS && !covered[s] && !mdp.terminal[s])
            .map(|s| json!({ "state": s, "visits": reached[s] }))
            .collect()
    }

    /// Behavioral cloning on `labels` labels of the expert's own episodes: its mean return.
    pub(super) fn bc_on_the_same_labels(
        &self,
        env: &mut Gridworld,
        labels: usize,
        params: &ParamValues,
        rng: &mut Rng,
    ) -> f64 {
        let data = expert_labels(labels, rng, |rng| {
            self.expert
                .demonstrate(env, 1, rng)
                .pop()
                .expect("one episode")
        });
        let (mut clone, _) = self.clone_of(&data, params, rng);
        let limit = self.layout.map.time_limit as usize;
        let episodes = params.usize("evaluation_episodes");
        evaluate(env, &mut clone, &self.expert, episodes, limit, rng).0
    }
}

/// The first `labels` (state, action) pairs of as many expert episodes as that takes.
fn expert_labels(
    labels: usize,
    rng: &mut Rng,
    mut episode: impl FnMut(&mut Rng) -> Trajectory,
) -> Dataset {
    let mut data = Dataset::default();
    while data.len() < labels {
        for (obs, action) in episode(rng).pairs().take(labels - data.len()) {
            data.push(obs.to_vec(), action);
        }
    }
    data
}

/// Behavioral cloning on `labels` labels of the CartPole controller's episodes: its mean
/// return.
pub(super) fn cartpole_bc_on_the_same_labels(
    labels: usize,
    params: &ParamValues,
    rng: &mut Rng,
) -> f64 {
    let data = expert_labels(labels, rng, |rng| {
        demonstrate_cartpole(1, rng).pop().expect("one episode")
    });
    let (mut clone, _) = cartpole_clone(&data, params, rng);
    let episodes = params.usize("evaluation_episodes");
    let mut env = CartPole::default();
    evaluate(
        &mut env,
        &mut clone,
        &CartPoleController,
        episodes,
        500,
        rng,
    )
    .0
}

fn cartpole_clone(
    data: &Dataset,
    params: &ParamValues,
    rng: &mut Rng,
) -> (MlpClone, Vec<EpochReport>) {
    let mut clone = MlpClone::new(4, 2, params.clone(), rng);
    let epochs = clone.fit(data, rng);
    (clone, epochs)
}

/// Behavioral cloning one epoch at a time: what `policylab bc` runs to its end and the run
/// interface steps. A gridworld's table is fitted in one step.
pub struct BcSession {
    kind: BcKind,
    data: Dataset,
    demonstrator_return: f64,
    epochs: Vec<EpochReport>,
    params: ParamValues,
}

enum BcKind {
    Grid {
        lab: Box<GridLab>,
        clone: GridClone,
        fitted: bool,
    },
    CartPole {
        clone: Box<MlpClone>,
        fitting: Fitting,
    },
}

impl BcSession {
    pub fn new(setting: Setting, params: &ParamValues, rng: &mut Rng) -> Result<Self, String> {
        let (kind, demonstrations) = match setting {
            Setting::Gridworld {
                layout,
                demonstrations,
            } => {
                let mut lab = GridLab::new(layout, params)?;
                let demonstrations = match demonstrations {
                    Some(given) => checked(given, &lab.env)?,
                    None => {
                        let episodes = params.usize("demonstrations");
                        lab.expert.demonstrate(&mut lab.env, episodes, rng)
                    }
                };
                let clone = GridClone::for_layout(layout, params);
                let kind = BcKind::Grid {
                    lab: Box::new(lab),
                    clone,
                    fitted: false,
                };
                (kind, demonstrations)
            }
            Setting::CartPole { demonstrations } => {
                let demonstrations = match demonstrations {
                    Some(given) => checked(given, &CartPole::default())?,
                    None => demonstrate_cartpole(params.usize("demonstrations"), rng),
                };
                let clone = MlpClone::new(4, 2, params.clone(), rng);
                let samples = demonstrations.iter().map(Trajectory::len).sum();
                let fitting = clone.begin(samples, rng);
                let kind = BcKind::CartPole {
                    clone: Box::new(clone),
                    fitting,
                };
                (kind, demonstrations)
            }
        };
        Ok(BcSession {
            kind,
            data: Dataset::from_trajectories(&demonstrations),
            demonstrator_return: mean_return(&demonstrations),
            epochs: Vec::new(),
            params: params.clone(),
        })
    }

    pub fn finished(&self) -> bool {
        match &self.kind {
            BcKind::Grid { fitted, .. } => *fitted,
            BcKind::CartPole { fitting, .. } => fitting.stopped,
        }
    }

    pub fn epoch(&mut self, rng: &mut Rng) -> EpochReport {
        let report = match &mut self.kind {
            BcKind::Grid { clone, fitted, .. } => {
                *fitted = true;
                clone
                    .fit(&self.data, rng)
                    .pop()
                    .expect("one pass over the counts")
            }
            BcKind::CartPole { clone, fitting } => clone.next_epoch(fitting, &self.data, rng),
        };
        self.epochs.push(report);
        report
    }

    /// The clone measured: its return and disagreement with the expert over its own episodes;
    /// on a gridworld also its exact value beside the expert's, its policy, and the states it
    /// reaches that no demonstration covered.
    pub fn summary(&mut self, rng: &mut Rng) -> Result<Value, String> {
        let episodes = self.params.usize("evaluation_episodes");
        let mut summary = json!({
            "labels": self.data.len(),
            "epochs": self.epochs,
            "demonstrator_return": self.demonstrator_return,
        });
        let (clone_return, disagreement) = match &mut self.kind {
            BcKind::Grid { lab, clone, .. } => {
                let limit = lab.layout.map.time_limit as usize;
                let mut env = lab.env.clone();
                let labeller = &lab.expert;
                let measured = evaluate(&mut env, clone, labeller, episodes, limit, rng);
                let gamma = self.params.get("gamma");
                let table = clone.table();
                let expert_table = nalgebra::DMatrix::from_fn(lab.layout.n_states(), 4, |s, a| {
                    f64::from(u8::from(lab.expert.label(s) == a))
                });
                summary["clone_value"] = json!(lab.exact_value(&table, gamma)?);
                summary["expert_value"] = json!(lab.exact_value(&expert_table, gamma)?);
                summary["uncovered"] = json!(lab.uncovered_visits(&self.data, &table));
                summary["policy"] = json!(clone.rows());
                measured
            }
            BcKind::CartPole { clone, .. } => {
                let region = DemonstratedRegion::of(&self.data);
                let replays: Vec<CartPoleReplay> = (0..REPLAYS)
                    .map(|_| region.replay(clone.as_mut(), rng))
                    .collect();
                summary["region"] = json!(region);
                summary["replays"] = json!(replays);
                let mut env = CartPole::default();
                evaluate(
                    &mut env,
                    clone.as_mut(),
                    &CartPoleController,
                    episodes,
                    500,
                    rng,
                )
            }
        };
        summary["clone_return"] = json!(clone_return);
        summary["disagreement"] = json!(disagreement);
        Ok(summary)
    }
}

/// The CartPole episodes of the clone a page animates.
const REPLAYS: usize = 3;

/// Each component of a CartPole start state is drawn from [-START_RANGE, START_RANGE].
const START_RANGE: f32 = 0.05;

/// The box the demonstrated CartPole states span, component by component, widened to hold
/// every start state (Gymnasium draws each component from [-0.05, 0.05], where every
/// demonstration began too): outside it the clone is somewhere no demonstration showed it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DemonstratedRegion {
    pub low: [f32; 4],
    pub high: [f32; 4],
}

impl DemonstratedRegion {
    pub fn of(data: &Dataset) -> Self {
        let mut region = DemonstratedRegion {
            low: [-START_RANGE; 4],
            high: [START_RANGE; 4],
        };
        for obs in &data.obs {
            for (i, &v) in obs.iter().enumerate().take(4) {
                region.low[i] = region.low[i].min(v);
                region.high[i] = region.high[i].max(v);
            }
        }
        region
    }

    pub fn contains(&self, obs: &[f32]) -> bool {
        obs.iter()
            .zip(self.low.iter().zip(&self.high))
            .all(|(v, (low, high))| (low..=high).contains(&v))
    }

    /// One episode of the clone: its observations, and the first step outside the region (or
    /// null).
    fn replay(&self, clone: &mut dyn Imitator, rng: &mut Rng) -> CartPoleReplay {
        let mut env = CartPole::default();
        env.reset(rng);
        let mut states = vec![env.obs()];
        while states.len() <= 500 {
            let action = clone.act(states.last().expect("the start"), rng);
            let outcome = env.step(action, rng).expect("actions in range");
            states.push(env.obs());
            if outcome.episode_ended() {
                break;
            }
        }
        let leaves_at = states.iter().position(|obs| !self.contains(obs));
        CartPoleReplay { states, leaves_at }
    }
}

/// DAgger one round at a time, with behavioral cloning on as many expert labels beside each
/// round: what `policylab dagger` loops over and the run interface steps.
pub struct DaggerSession {
    rounds: usize,
    done: usize,
    kind: DaggerKind,
    params: ParamValues,
}

enum DaggerKind {
    Grid {
        lab: Box<GridLab>,
        dagger: Box<Dagger<Gridworld, GridClone>>,
        bc_env: Gridworld,
    },
    CartPole {
        dagger: Box<Dagger<CartPole, MlpClone>>,
    },
}

impl DaggerSession {
    pub fn new(setting: Setting, params: &ParamValues, rng: &mut Rng) -> Result<Self, String> {
        let kind = match setting {
            Setting::Gridworld { layout, .. } => {
                let lab = GridLab::new(layout, params)?;
                let learner = GridClone::for_layout(layout, params);
                let limit = layout.map.time_limit as usize;
                let dagger = Dagger::new(lab.env.clone(), learner, schedule(params), limit);
                DaggerKind::Grid {
                    bc_env: lab.env.clone(),
                    lab: Box::new(lab),
                    dagger: Box::new(dagger),
                }
            }
            Setting::CartPole { .. } => {
                let learner = MlpClone::new(4, 2, params.clone(), rng);
                let dagger = Dagger::new(CartPole::default(), learner, schedule(params), 500);
                DaggerKind::CartPole {
                    dagger: Box::new(dagger),
                }
            }
        };
        let mut session = DaggerSession {
            rounds: params.usize("rounds"),
            done: 0,
            kind,
            params: params.clone(),
        };
        session.set_params(params);
        Ok(session)
    }

    /// Takes the live parameters (the beta schedule, the labels per round) for later rounds.
    pub fn set_params(&mut self, params: &ParamValues) {
        let (schedule, labels, episodes) = (
            schedule(params),
            params.usize("labels_per_round"),
            params.usize("evaluation_episodes"),
        );
        let apply =
            |schedule_of: &mut BetaSchedule, labels_of: &mut usize, episodes_of: &mut usize| {
                (*schedule_of, *labels_of, *episodes_of) = (schedule, labels, episodes);
            };
        match &mut self.kind {
            DaggerKind::Grid { dagger, .. } => apply(
                &mut dagger.schedule,
                &mut dagger.labels_per_round,
                &mut dagger.evaluation_episodes,
            ),
            DaggerKind::CartPole { dagger } => apply(
                &mut dagger.schedule,
                &mut dagger.labels_per_round,
                &mut dagger.evaluation_episodes,
            ),
        }
        self.params = params.clone();
    }

    pub fn rounds(&self) -> usize {
        self.rounds
    }

    pub fn finished(&self) -> bool {
        self.done >= self.rounds
    }

    /// One round, and the return of BC trained on as many labels of the expert's own episodes.
    pub fn round(&mut self, rng: &mut Rng) -> (RoundReport, f64) {
        self.done += 1;
        let params = &self.params;
        match &mut self.kind {
            DaggerKind::Grid {
                lab,
                dagger,
                bc_env,
            } => {
                let report = dagger.round(&lab.expert, rng);
                let bc = lab.bc_on_the_same_labels(bc_env, report.dataset_size, params, rng);
                (report, bc)
            }
            DaggerKind::CartPole { dagger } => {
                let report = dagger.round(&CartPoleController, rng);
                let bc = cartpole_bc_on_the_same_labels(report.dataset_size, params, rng);
                (report, bc)
            }
        }
    }

    /// On a gridworld: the learner's policy, and the states labelled so far highlighted.
    pub fn grid_layers(&self) -> Option<crate::job::GridLayers> {
        let DaggerKind::Grid { dagger, .. } = &self.kind else {
            return None;
        };
        Some(crate::job::GridLayers {
            policy: Some(dagger.learner.rows()),
            highlighted: dagger.data.labelled_states(),
            ..crate::job::GridLayers::default()
        })
    }
}

/// A round's report as JSON, with BC's return beside it.
pub fn round_json(report: RoundReport, bc_return: f64) -> Value {
    let mut value = json!(report);
    value["bc_return"] = json!(bc_return);
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    fn on_the_default_map(lab: ImitationLab, seed: u64) -> Value {
        let layout = GridLayout::new(crate::env::maps::named(lab.default_map()).unwrap());
        let setting = Setting::Gridworld {
            layout: &layout,
            demonstrations: None,
        };
        let params = ParamValues::defaults(lab.schema(true));
        lab.run(setting, &params, seed).unwrap()
    }

    /// The drift the behavioral-cloning page opens on: the clone earns less than the
    /// demonstrator, and reaches states no demonstration covered.
    #[test]
    fn at_the_defaults_the_clone_drifts_where_nobody_demonstrated() {
        for seed in 0..5 {
            let summary = on_the_default_map(ImitationLab::Bc, seed);
            let (clone, demonstrator) = (
                summary["clone_return"].as_f64().unwrap(),
                summary["demonstrator_return"].as_f64().unwrap(),
            );
            assert!(
                clone < demonstrator,
                "seed {seed}: {clone} against {demonstrator}"
            );
            assert!(!summary["uncovered"].as_array().unwrap().is_empty());
        }
    }

    /// DAgger's point at the page's defaults: on seeds 0-4 its last round earns more than
    /// behavioral cloning on as many labels, by 0.1 on average, and cloning never wins by more
    /// than 0.1.
    #[test]
    fn at_the_defaults_dagger_recovers_where_cloning_drifts() {
        let margins: Vec<f64> = (0..5)
            .map(|seed| {
                let rounds = on_the_default_map(ImitationLab::Dagger, seed);
                let last = rounds["rounds"].as_array().unwrap().last().unwrap().clone();
                last["learner_return"].as_f64().unwrap() - last["bc_return"].as_f64().unwrap()
            })
            .collect();
        let mean = margins.iter().sum::<f64>() / margins.len() as f64;
        assert!(mean >= 0.1, "DAgger minus cloning: {margins:?}");
        assert!(margins.iter().all(|&m| m >= -0.1), "{margins:?}");
    }

    /// A clone of one short demonstration: its replays are marked at the first state outside
    /// the box the demonstration spans, and every state before it is inside.
    #[test]
    fn a_cartpole_clones_replays_are_marked_where_they_leave_the_demonstrated_box() {
        let mut rng = crate::seeded_rng(6);
        let mut demonstration = demonstrate_cartpole(1, &mut rng).remove(0);
        demonstration.obs.truncate(41);
        demonstration.acts.truncate(40);
        demonstration.rews.truncate(40);
        demonstration.terminal = false;
        let mut params = ParamValues::defaults(ImitationLab::Bc.schema(false));
        params.set("epochs", 20.0).unwrap();
        params.set("evaluation_episodes", 1.0).unwrap();
        let setting = Setting::CartPole {
            demonstrations: Some(vec![demonstration.clone()]),
        };
        let summary = all_epochs(
            BcSession::new(setting, &params, &mut rng).unwrap(),
            &mut rng,
        )
        .unwrap();
        let region: DemonstratedRegion = DemonstratedRegion {
            low: serde_json::from_value(summary["region"]["low"].clone()).unwrap(),
            high: serde_json::from_value(summary["region"]["high"].clone()).unwrap(),
        };
        assert!(demonstration.obs.iter().all(|obs| region.contains(obs)));
        let replays = summary["replays"].as_array().unwrap();
        assert_eq!(replays.len(), REPLAYS);
        let mut marked = 0;
        for replay in replays {
            let states: Vec<Vec<f32>> = serde_json::from_value(replay["states"].clone()).unwrap();
            let leaves = replay["leaves_at"].as_u64().map(|t| t as usize);
            let inside = leaves.unwrap_or(states.len());
            assert!(states[..inside].iter().all(|obs| region.contains(obs)));
            if let Some(t) = leaves {
                assert!(!region.contains(&states[t]));
                marked += 1;
            }
        }
        assert!(
            marked > 0,
            "40 demonstrated steps do not cover a whole episode"
        );
    }
}
