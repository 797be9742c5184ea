//! The compounding-error experiment of Ross, Gordon and Bagnell (2011), exactly on a
//! gridworld's model.
//!
//! A clone that errs with probability epsilon on the expert's own states can, after one error,
//! find itself where no demonstration went and keep erring there: over T steps behavioral
//! cloning makes up to epsilon T^2 mistakes, while DAgger, trained on the states the learner
//! reaches, stays near epsilon T. Here the expected number of mistakes, the step-by-step
//! probability of acting unlike the expert summed along the clone's own state distribution,
//! comes from the model, not from samples. The clone that shows it is one that generalises
//! (`softmax_clone.rs`): off the expert's path it keeps doing what the path did.

use super::bc::{Dataset, GridClone, Imitator, grid_clone_schema};
use super::dagger::{BetaSchedule, Dagger};
use super::experts::GridExpert;
use crate::Rng;
use crate::env::gridworld::{Features, GridLayout, Gridworld};
use crate::params::{ParamSpec, ParamValues};
use crate::tabular::mdp::TabularMdp;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// At one horizon T: the expected mistakes and return over the first T steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HorizonPoint {
    pub horizon: usize,
    pub mistakes: f64,
    /// The expert's expected T-step return minus the clone's.
    pub cost_gap: f64,
    /// epsilon T and epsilon T^2, the lines the theory compares with.
    pub linear: f64,
    pub quadratic: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Compounding {
    /// The clone's per-step disagreement on the expert's state distribution over the longest
    /// horizon, per step the expert takes.
    pub epsilon: f64,
    /// The slope of log mistakes against log T, on the horizons from `fit_from` on: 1 is
    /// linear growth, 2 quadratic.
    pub exponent: f64,
    pub fit_from: usize,
    pub horizons: Vec<HorizonPoint>,
}

/// Per step t < T: the probability, along `policy`'s own state distribution, of acting unlike
/// the expert, and the expected reward. Terminal states take no action.
fn per_step(
    mdp: &TabularMdp,
    expert: &[usize],
    policy: &DMatrix<f64>,
    steps: usize,
) -> Vec<(f64, f64)> {
    let transition = mdp.policy_transition(policy);
    let reward = mdp.policy_reward(policy);
    let unlike: DVector<f64> = DVector::from_fn(mdp.n_states(), |s, _| {
        if mdp.terminal[s] {
            0.0
        } else {
            1.0 - policy[(s, expert[s])]
        }
    });
    let mut mass = mdp.start.clone();
    (0..steps)
        .map(|_| {
            let step = (mass.dot(&unlike), mass.dot(&reward));
            mass = transition.advance(&mass);
            step
        })
        .collect()
}

/// The expert as a policy table.
fn expert_table(mdp: &TabularMdp, expert: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(mdp.n_states(), mdp.n_actions(), |s, a| {
        f64::from(u8::from(expert[s] == a))
    })
}

/// The least-squares slope of log y against log x.
fn log_log_slope(points: &[(f64, f64)]) -> f64 {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .map(|&(x, y)| (x.ln(), y.max(1e-300).ln()))
        .collect();
    let n = logs.len() as f64;
    let (mx, my) = (
        logs.iter().map(|p| p.0).sum::<f64>() / n,
        logs.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let covariance: f64 = logs.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let variance: f64 = logs.iter().map(|(x, _)| (x - mx).powi(2)).sum();
    covariance / variance
}

/// The shortest horizon the exponent is fitted from: T = 8, past the first steps where a clone
/// that starts on the expert's states has had no time to leave them, or T = 1 when fewer than
/// two horizons reach 8.
const FIT_FROM: usize = 8;

fn fit_from(horizons: &[usize]) -> usize {
    if horizons.iter().filter(|&&t| t >= FIT_FROM).count() >= 2 {
        FIT_FROM
    } else {
        1
    }
}

/// The experiment for one clone: epsilon on the expert's distribution, mistakes and cost gap
/// at each horizon, and the fitted exponent.
pub fn measure(
    mdp: &TabularMdp,
    expert: &[usize],
    clone: &DMatrix<f64>,
    horizons: &[usize],
) -> Compounding {
    let longest = horizons.iter().copied().max().unwrap_or(0);
    let by_expert = per_step(mdp, expert, &expert_table(mdp, expert), longest);
    let by_clone = per_step(mdp, expert, clone, longest);
    // The clone's disagreement, weighed by where the expert goes, per step the expert takes.
    let (on_expert, steps_taken) = disagreement_on_expert_states(mdp, expert, clone, longest);
    let epsilon = on_expert / steps_taken.max(f64::MIN_POSITIVE);
    let points: Vec<HorizonPoint> = horizons
        .iter()
        .map(|&t| {
            let mistakes: f64 = by_clone[..t].iter().map(|s| s.0).sum();
            let expert_return: f64 = by_expert[..t].iter().map(|s| s.1).sum();
            let clone_return: f64 = by_clone[..t].iter().map(|s| s.1).sum();
            HorizonPoint {
                horizon: t,
                mistakes,
                cost_gap: expert_return - clone_return,
                linear: epsilon * t as f64,
                quadratic: epsilon * (t * t) as f64,
            }
        })
        .collect();
    let fit_from = fit_from(horizons);
    let exponent = log_log_slope(
        &points
            .iter()
            .filter(|p| p.horizon >= fit_from)
            .map(|p| (p.horizon as f64, p.mistakes))
            .collect::<Vec<_>>(),
    );
    Compounding {
        epsilon,
        exponent,
        fit_from,
        horizons: points,
    }
}

/// Over the expert's first `steps` steps: sum_t E_{s_t ~ expert}[1 - clone(a*(s_t) | s_t)], and
/// the expected number of steps it takes (fewer than `steps` where episodes end).
fn disagreement_on_expert_states(
    mdp: &TabularMdp,
    expert: &[usize],
    clone: &DMatrix<f64>,
    steps: usize,
) -> (f64, f64) {
    let transition = mdp.policy_transition(&expert_table(mdp, expert));
    let mut mass = mdp.start.clone();
    let (mut total, mut taken) = (0.0, 0.0);
    for _ in 0..steps {
        for s in (0..mdp.n_states()).filter(|&s| !mdp.terminal[s]) {
            total += mass[s] * (1.0 - clone[(s, expert[s])]);
            taken += mass[s];
        }
        mass = transition.advance(&mass);
    }
    (total, taken)
}

/// The experiment's parameters, shared by the command line, the page and validation.
pub fn schema() -> Vec<ParamSpec> {
    let demonstrations = ParamSpec::integer(
        "demonstrations",
        30.0,
        1.0,
        1000.0,
        "expert episodes behavioral cloning learns from",
    );
    let dagger = [
        ParamSpec::float(
            "beta",
            0.1,
            0.0,
            1.0,
            "DAgger: the chance that the expert acts, after round 1",
        ),
        ParamSpec::integer(
            "labels_per_round",
            20.0,
            1.0,
            100_000.0,
            "DAgger: expert labels asked for in each round",
        ),
        ParamSpec::integer("max_horizon", 60.0, 2.0, 10_000.0, "the longest horizon T"),
    ];
    // A larger prior than cloning's own default: where the demonstrations are thin the clone
    // stays unsure, so its errors on the expert's states are not all zero.
    let learner = grid_clone_schema().into_iter().map(|spec| match spec.name {
        "prior" => ParamSpec {
            default: 0.1,
            ..spec
        },
        _ => spec,
    });
    std::iter::once(demonstrations)
        .chain(learner)
        .chain(dagger)
        .map(ParamSpec::live)
        .collect()
}

/// Horizons 1, 2, 4, ... up to `max_horizon`, and it.
pub fn horizons(max_horizon: usize) -> Vec<usize> {
    let mut horizons: Vec<usize> = std::iter::successors(Some(1usize), |t| Some(t * 2))
        .take_while(|&t| t < max_horizon)
        .collect();
    horizons.push(max_horizon);
    horizons
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Expert labels each method learned from.
    pub labels: usize,
    pub bc: Compounding,
    pub dagger: Compounding,
    /// Each clone's policy, a row per state.
    pub bc_policy: Vec<Vec<f64>>,
    pub dagger_policy: Vec<Vec<f64>>,
}

/// Behavioral cloning from `demonstrations` expert episodes, and DAgger given the same number
/// of expert labels, each measured by `measure`.
pub fn compare(
    layout: &GridLayout,
    params: &ParamValues,
    rng: &mut Rng,
) -> Result<Comparison, String> {
    let expert = GridExpert::new(layout, params.get("gamma"), params.get("expert_noise"))
        .map_err(|e| e.to_string())?;
    let mdp = layout.model();
    let answers: Vec<usize> = (0..layout.n_states()).map(|s| expert.label(s)).collect();
    let mut env = Gridworld::new(layout.map.clone(), Features::OneHot);
    let demos = expert.demonstrate(&mut env, params.usize("demonstrations"), rng);
    let data = Dataset::from_trajectories(&demos);
    let mut bc = GridClone::for_layout(layout, params);
    bc.fit(&data, rng);
    let budget = data.len();
    let mut dagger = Dagger::new(
        env,
        GridClone::for_layout(layout, params),
        BetaSchedule::Constant(params.get("beta")),
        layout.map.time_limit as usize,
    );
    dagger.evaluation_episodes = 0;
    dagger.labels_per_round = params.usize("labels_per_round");
    while dagger.data.len() < budget {
        dagger.round(&expert, rng);
    }
    dagger.data.obs.truncate(budget);
    dagger.data.acts.truncate(budget);
    dagger.learner.fit(&dagger.data, rng);
    let horizons = horizons(params.usize("max_horizon"));
    Ok(Comparison {
        labels: budget,
        bc: measure(&mdp, &answers, &bc.table(), &horizons),
        dagger: measure(&mdp, &answers, &dagger.learner.table(), &horizons),
        bc_policy: bc.rows(),
        dagger_policy: dagger.learner.rows(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::GridMap;

    /// A room with no terminal state, so that every one of T steps takes an action.
    fn room() -> (TabularMdp, Vec<usize>) {
        let layout = GridLayout::new(GridMap::parse("slip = 0.2\nS...\n....\n....\n").unwrap());
        let expert = GridExpert::new(&layout, 0.9, 0.0).unwrap();
        let answers = (0..layout.n_states()).map(|s| expert.label(s)).collect();
        (layout.model(), answers)
    }

    #[test]
    fn the_expert_makes_no_mistakes_and_the_uniform_policy_three_in_four() {
        let (mdp, expert) = room();
        let horizons = horizons(40);
        let itself = measure(&mdp, &expert, &expert_table(&mdp, &expert), &horizons);
        assert!(
            itself
                .horizons
                .iter()
                .all(|p| p.mistakes.abs() < 1e-12 && p.cost_gap.abs() < 1e-12)
        );
        let uniform = measure(&mdp, &expert, &mdp.uniform_policy(), &horizons);
        assert!((uniform.epsilon - 0.75).abs() < 1e-12, "{uniform:?}");
        for point in &uniform.horizons {
            assert!(
                (point.mistakes - 0.75 * point.horizon as f64).abs() < 1e-9,
                "{point:?}"
            );
        }
        assert!((uniform.exponent - 1.0).abs() < 1e-9);
    }

    /// The exponents of behavioral cloning and of DAgger on `seeds`, with DAgger's mistakes at
    /// the longest horizon below cloning's on every one.
    fn exponents(map: GridMap, params: &ParamValues, seeds: u64) -> Vec<(f64, f64)> {
        let layout = GridLayout::new(map);
        (0..seeds)
            .map(|seed| {
                let found = compare(&layout, params, &mut crate::seeded_rng(seed)).unwrap();
                let last = |c: &Compounding| c.horizons.last().unwrap().mistakes;
                assert!(
                    last(&found.dagger) < last(&found.bc),
                    "seed {seed}: DAgger {} mistakes, cloning {}",
                    last(&found.dagger),
                    last(&found.bc)
                );
                assert_eq!(found.bc.fit_from, 8);
                (found.bc.exponent, found.dagger.exponent)
            })
            .collect()
    }

    /// Ross et al.'s result at the page's defaults, on 20 seeds: behavioral cloning's mistakes
    /// grow as eps T^2 (an exponent near 2) and DAgger's, on as many expert labels, as eps T
    /// (near 1).
    #[test]
    fn at_the_defaults_bc_compounds_quadratically_and_dagger_stays_linear() {
        let params = ParamValues::defaults(schema());
        let map = crate::env::maps::named("road").unwrap();
        for (seed, (bc, dagger)) in exponents(map, &params, 20).into_iter().enumerate() {
            assert!(bc >= 1.6, "seed {seed}: cloning's exponent {bc}");
            assert!(dagger <= 1.25, "seed {seed}: DAgger's exponent {dagger}");
        }
    }

    /// On a map not built for it, an open room whose expert walks east along one row: only a
    /// step down leaves the path for good (above it the expert walks east too), so the linear
    /// term stays large, and still cloning compounds where the tabular clone, wandering back,
    /// does less.
    #[test]
    fn in_an_open_room_the_generalising_clone_compounds_and_dagger_does_not() {
        let mut text = String::from("time_limit = 90\n");
        for row in 0..7 {
            let lane = if row == 3 {
                format!("S{}G", ".".repeat(68))
            } else {
                ".".repeat(70)
            };
            text += &format!("{lane}\n");
        }
        let room = GridMap::parse(&text).unwrap();
        let mut params = ParamValues::defaults(schema());
        for (seed, (bc, dagger)) in exponents(room.clone(), &params, 20).into_iter().enumerate() {
            assert!(bc >= 1.5, "seed {seed}: cloning's exponent {bc}");
            assert!(dagger <= 1.25, "seed {seed}: DAgger's exponent {dagger}");
        }
        params.set("tabular_clone", 1.0).unwrap();
        let (tabular, _) = exponents(room, &params, 1)[0];
        assert!(tabular < 1.5, "the tabular clone's exponent {tabular}");
    }

    #[test]
    fn the_fitted_exponent_of_t_squared_is_two() {
        let points: Vec<(f64, f64)> = [1.0, 2.0, 4.0, 8.0]
            .iter()
            .map(|&t| (t, 0.3 * t * t))
            .collect();
        assert!((log_log_slope(&points) - 2.0).abs() < 1e-12);
    }
}
