//! The imitation labs as computations: behavioral cloning, DAgger and the compounding-error
//! experiment, each with one parameter schema per environment that the command line, the
//! pages and validation share, and one JSON answer.

use super::bc::{Dataset, EpochReport, Imitator, MlpClone, TabularClone, mlp_schema};
use super::compounding;
use super::dagger::{BetaSchedule, Dagger, Expert, RoundReport, evaluate};
use super::experts::{GridExpert, cartpole_controller, demonstrate_cartpole};
use super::trajectory::{Demonstrated, Trajectory, validate};
use crate::Rng;
use crate::env::cartpole::CartPole;
use crate::env::gridworld::{Features, GridLayout, Gridworld};
use crate::params::{ParamSpec, ParamValues};
use serde_json::{Value, json};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImitationLab {
    Bc,
    Dagger,
    Compounding,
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
    pub const ALL: [ImitationLab; 3] = [
        ImitationLab::Bc,
        ImitationLab::Dagger,
        ImitationLab::Compounding,
    ];

    pub fn name(self) -> &'static str {
        match self {
            ImitationLab::Bc => "bc",
            ImitationLab::Dagger => "dagger",
            ImitationLab::Compounding => "compounding",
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
        let grid = || {
            vec![
                ParamSpec::float(
                    "expert_noise",
                    0.0,
                    0.0,
                    1.0,
                    "chance that the scripted expert acts at random",
                ),
                ParamSpec::float(
                    "prior",
                    0.01,
                    0.0,
                    10.0,
                    "pseudo-count of every action in the clone's table",
                ),
                ParamSpec::float("gamma", 0.98, 0.0, 0.999, "the expert's discount factor"),
            ]
        };
        let learner = || if on_gridworld { grid() } else { mlp_schema() };
        let dagger = || {
            vec![
                ParamSpec::integer("rounds", 10.0, 1.0, 1000.0, "DAgger rounds"),
                ParamSpec::integer(
                    "labels_per_round",
                    if on_gridworld { 20.0 } else { 500.0 },
                    1.0,
                    100_000.0,
                    "states rolled out and labelled by the expert in each round",
                ),
                ParamSpec::float(
                    "beta",
                    0.5,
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
        };
        specs.into_iter().map(ParamSpec::live).collect()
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
            (
                lab,
                Setting::Gridworld {
                    layout,
                    demonstrations,
                },
            ) => {
                let grid = GridLab::new(layout, params)?;
                match lab {
                    ImitationLab::Bc => grid.behavioral_cloning(demonstrations, params, &mut rng),
                    _ => grid.dagger(params, &mut rng),
                }
            }
            (lab, Setting::CartPole { demonstrations }) => match lab {
                ImitationLab::Bc => cartpole_cloning(demonstrations, params, &mut rng),
                _ => cartpole_dagger(params, &mut rng),
            },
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
fn checked<E: Demonstrated>(
    demonstrations: Vec<Trajectory>,
    env: &E,
) -> Result<Vec<Trajectory>, String> {
    for (i, demonstration) in demonstrations.iter().enumerate() {
        validate(demonstration, env).map_err(|e| format!("demonstration {i}: {e}"))?;
    }
    Ok(demonstrations)
}

fn mean_return(demonstrations: &[Trajectory]) -> f64 {
    demonstrations
        .iter()
        .map(Trajectory::episode_return)
        .sum::<f64>()
        / demonstrations.len().max(1) as f64
}

/// The scripted gridworld expert as DAgger's labeller and demonstrator.
struct GridLabeller<'a>(&'a GridExpert);

impl Expert<Gridworld> for GridLabeller<'_> {
    fn label(&self, env: &Gridworld) -> usize {
        self.0.label(env.state())
    }

    fn act(&self, env: &Gridworld, rng: &mut Rng) -> usize {
        self.0.act(env.state(), rng)
    }
}

struct CartPoleLabeller;

impl Expert<CartPole> for CartPoleLabeller {
    fn label(&self, env: &CartPole) -> usize {
        cartpole_controller(env.state())
    }
}

struct GridLab<'a> {
    layout: &'a GridLayout,
    env: Gridworld,
    expert: GridExpert,
}

impl<'a> GridLab<'a> {
    fn new(layout: &'a GridLayout, params: &ParamValues) -> Result<Self, String> {
        let expert = GridExpert::new(layout, params.get("gamma"), params.get("expert_noise"))
            .map_err(|e| e.to_string())?;
        let env = Gridworld::new(layout.map.clone(), Features::OneHot);
        Ok(GridLab {
            layout,
            env,
            expert,
        })
    }

    fn clone_of(
        &self,
        data: &Dataset,
        params: &ParamValues,
        rng: &mut Rng,
    ) -> (TabularClone, Vec<EpochReport>) {
        let mut clone = TabularClone::new(self.layout.n_states(), 4, params.get("prior"));
        let epochs = clone.fit(data, rng);
        (clone, epochs)
    }

    /// The exact value of a policy table from the start distribution, at the expert's gamma.
    fn exact_value(&self, policy: &nalgebra::DMatrix<f64>, gamma: f64) -> Result<f64, String> {
        let mdp = self.layout.model();
        let values = crate::tabular::policy_evaluation::evaluate(&mdp, policy, gamma)
            .map_err(|e| e.to_string())?;
        Ok(mdp.start.dot(&values))
    }

    fn behavioral_cloning(
        mut self,
        demonstrations: Option<Vec<Trajectory>>,
        params: &ParamValues,
        rng: &mut Rng,
    ) -> Result<Value, String> {
        let demonstrations = match demonstrations {
            Some(given) => checked(given, &self.env)?,
            None => self
                .expert
                .demonstrate(&mut self.env, params.usize("demonstrations"), rng),
        };
        let data = Dataset::from_trajectories(&demonstrations);
        let (mut clone, epochs) = self.clone_of(&data, params, rng);
        let limit = self.layout.map.time_limit as usize;
        let episodes = params.usize("evaluation_episodes");
        let (clone_return, disagreement) = evaluate(
            &mut self.env,
            &mut clone,
            &GridLabeller(&self.expert),
            episodes,
            limit,
            rng,
        );
        let gamma = params.get("gamma");
        let table = clone.table();
        let uncovered = self.uncovered_visits(&clone, &table);
        let expert_table = nalgebra::DMatrix::from_fn(self.layout.n_states(), 4, |s, a| {
            f64::from(u8::from(self.expert.label(s) == a))
        });
        Ok(json!({
            "labels": data.len(),
            "epochs": epochs,
            "demonstrator_return": mean_return(&demonstrations),
            "clone_return": clone_return,
            "disagreement": disagreement,
            "clone_value": self.exact_value(&table, gamma)?,
            "expert_value": self.exact_value(&expert_table, gamma)?,
            "uncovered": uncovered,
            "policy": table.row_iter().map(|r| r.iter().copied().collect::<Vec<_>>()).collect::<Vec<_>>(),
        }))
    }

    /// The states the clone reaches within the time limit (by the model) that no demonstration
    /// covered, with the clone's most likely action there: where it goes wrong.
    fn uncovered_visits(&self, clone: &TabularClone, table: &nalgebra::DMatrix<f64>) -> Vec<Value> {
        let mdp = self.layout.model();
        let transition = mdp.policy_transition(table);
        let (mut mass, mut reached) = (mdp.start.clone(), mdp.start.clone());
        for _ in 0..self.layout.map.time_limit {
            mass = transition.tr_mul(&mass);
            reached += &mass;
        }
        (0..self.layout.n_states())
            .filter(|&s| reached[s] > 1e-9 && !clone.covers(s) && !mdp.terminal[s])
            .map(|s| {
                let row = table.row(s);
                let action = (0..4).fold(0, |b, a| if row[a] > row[b] { a } else { b });
                json!({ "state": s, "action": action, "visits": reached[s] })
            })
            .collect()
    }

    fn dagger(self, params: &ParamValues, rng: &mut Rng) -> Result<Value, String> {
        let limit = self.layout.map.time_limit as usize;
        let learner = TabularClone::new(self.layout.n_states(), 4, params.get("prior"));
        let mut dagger = Dagger::new(self.env.clone(), learner, schedule(params), limit);
        dagger.labels_per_round = params.usize("labels_per_round");
        dagger.evaluation_episodes = params.usize("evaluation_episodes");
        let labeller = GridLabeller(&self.expert);
        let mut env = self.env.clone();
        let mut rounds = Vec::new();
        for _ in 0..params.usize("rounds") {
            let report = dagger.round(&labeller, rng);
            let bc_return = self.bc_on_the_same_labels(&mut env, report.dataset_size, params, rng);
            rounds.push(round_json(report, bc_return));
        }
        Ok(json!({ "rounds": rounds }))
    }

    /// Behavioral cloning on `labels` labels of the expert's own episodes: its mean return.
    fn bc_on_the_same_labels(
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
        evaluate(
            env,
            &mut clone,
            &GridLabeller(&self.expert),
            episodes,
            limit,
            rng,
        )
        .0
    }
}

fn round_json(report: RoundReport, bc_return: f64) -> Value {
    let mut value = json!(report);
    value["bc_return"] = json!(bc_return);
    value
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

fn cartpole_clone(
    data: &Dataset,
    params: &ParamValues,
    rng: &mut Rng,
) -> (MlpClone, Vec<EpochReport>) {
    let mut clone = MlpClone::new(4, 2, params.clone(), rng);
    let epochs = clone.fit(data, rng);
    (clone, epochs)
}

fn cartpole_cloning(
    demonstrations: Option<Vec<Trajectory>>,
    params: &ParamValues,
    rng: &mut Rng,
) -> Result<Value, String> {
    let demonstrations = match demonstrations {
        Some(given) => checked(given, &CartPole::default())?,
        None => demonstrate_cartpole(params.usize("demonstrations"), rng),
    };
    let data = Dataset::from_trajectories(&demonstrations);
    let (mut clone, epochs) = cartpole_clone(&data, params, rng);
    let episodes = params.usize("evaluation_episodes");
    let (clone_return, disagreement) = evaluate(
        &mut CartPole::default(),
        &mut clone,
        &CartPoleLabeller,
        episodes,
        500,
        rng,
    );
    Ok(json!({
        "labels": data.len(),
        "epochs": epochs,
        "demonstrator_return": mean_return(&demonstrations),
        "clone_return": clone_return,
        "disagreement": disagreement,
    }))
}

fn cartpole_dagger(params: &ParamValues, rng: &mut Rng) -> Result<Value, String> {
    let learner = MlpClone::new(4, 2, params.clone(), rng);
    let mut dagger = Dagger::new(CartPole::default(), learner, schedule(params), 500);
    dagger.labels_per_round = params.usize("labels_per_round");
    dagger.evaluation_episodes = params.usize("evaluation_episodes");
    let mut rounds = Vec::new();
    for _ in 0..params.usize("rounds") {
        let report = dagger.round(&CartPoleLabeller, rng);
        let data = expert_labels(report.dataset_size, rng, |rng| {
            demonstrate_cartpole(1, rng).pop().expect("one episode")
        });
        let (mut clone, _) = cartpole_clone(&data, params, rng);
        let episodes = params.usize("evaluation_episodes");
        let bc_return = evaluate(
            &mut CartPole::default(),
            &mut clone,
            &CartPoleLabeller,
            episodes,
            500,
            rng,
        )
        .0;
        rounds.push(round_json(report, bc_return));
    }
    Ok(json!({ "rounds": rounds }))
}
