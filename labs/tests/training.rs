//! The trainers learn what the lecture says they learn, within fixed step budgets.

use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, Gridworld};
use labs::env::maps;
use labs::params::ParamValues;
use labs::pg::schema::Algorithm;
use labs::pg::trainer::{PolicyGradient, UpdateReport};
use labs::tabular::mdp::TabularMdp;
use labs::tabular::policy_evaluation::evaluate;
use labs::tabular::value_iteration::value_iteration;
use nalgebra::DMatrix;

fn params(algorithm: Algorithm, assignments: &[&str]) -> ParamValues {
    let mut params = algorithm.default_params();
    for a in assignments {
        params.assign(a).unwrap();
    }
    params
}

/// Trains until solved as `policylab bench` counts it, or the budget runs out; returns the
/// steps used. Solved: the last 20 episodes average 475, and so do 20 greedy episodes. The
/// window alone is not enough: a stochastic policy that lasts can have a greedy one that does
/// not (PPO-Clip's seed 0 at its window's first 475, 52,224 steps, evaluated at 213; PPO-KL's
/// seed 3 at 26,880 at 233).
fn steps_to_solve_cartpole(algorithm: Algorithm, seed: u64, budget: u64) -> Option<u64> {
    let params = params(algorithm, &[&format!("total_steps={budget}")]);
    let mut trainer = PolicyGradient::new(algorithm, params, CartPole::default(), seed);
    while trainer.env_steps() < budget {
        let report = trainer.step().unwrap();
        if report.episodes >= 20
            && report.mean_return.unwrap() >= 475.0
            && trainer.evaluate(&CartPole::default(), 20, 99).unwrap() >= 475.0
        {
            return Some(report.env_steps);
        }
    }
    None
}

/// `run` of every item, every other item on each of two threads (so that runs of one kind,
/// listed together, are shared out), in the items' order.
fn on_two_threads<I: Sync, O: Send>(items: &[I], run: impl Fn(&I) -> O + Sync) -> Vec<O> {
    let mut halves: Vec<std::vec::IntoIter<O>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..2)
            .map(|first| {
                let run = &run;
                scope.spawn(move || {
                    items
                        .iter()
                        .skip(first)
                        .step_by(2)
                        .map(run)
                        .collect::<Vec<O>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap().into_iter())
            .collect::<Vec<_>>()
    });
    (0..items.len())
        .map(|i| halves[i % 2].next().unwrap())
        .collect()
}

/// Each of seeds 0-7. Over seeds 0-99 at these defaults PPO-Clip and TRPO solved all 100 and
/// PPO-KL 99 (within 100k steps; `train --until-solved`).
fn solves_cartpole_within_100k_steps_on_8_seeds(algorithm: Algorithm) {
    let seeds: Vec<u64> = (0..8).collect();
    let steps = on_two_threads(&seeds, |&seed| {
        steps_to_solve_cartpole(algorithm, seed, 100_000)
    });
    let unsolved: Vec<u64> = (seeds.iter().zip(&steps))
        .filter(|(_, steps)| steps.is_none())
        .map(|(&seed, _)| seed)
        .collect();
    assert!(
        unsolved.is_empty(),
        "{} did not solve on seeds {unsolved:?}",
        algorithm.name()
    );
}

#[test]
fn ppo_clip_solves_cartpole_within_100k_steps() {
    solves_cartpole_within_100k_steps_on_8_seeds(Algorithm::PpoClip);
}

#[test]
fn ppo_kl_solves_cartpole_within_100k_steps() {
    solves_cartpole_within_100k_steps_on_8_seeds(Algorithm::PpoKl);
}

#[test]
fn trpo_solves_cartpole_within_100k_steps() {
    solves_cartpole_within_100k_steps_on_8_seeds(Algorithm::Trpo);
}

/// The exact value, from the start distribution, of the trainer's current policy.
fn exact_value(trainer: &mut PolicyGradient<Gridworld>, grid: &Gridworld, gamma: f64) -> f64 {
    let mdp = grid.layout().model();
    mdp.start
        .dot(&evaluate(&mdp, &trainer.policy_table(), gamma).unwrap())
}

#[test]
fn every_trust_region_method_reaches_the_optimal_gridworld_value_within_2_percent() {
    let grid = Gridworld::new(maps::named("small").unwrap(), Features::OneHot);
    let gamma = 0.98;
    let mdp = grid.layout().model();
    let optimal = mdp
        .start
        .dot(&value_iteration(&mdp, gamma, 1e-12, 100_000).unwrap().values);
    for algorithm in [Algorithm::PpoClip, Algorithm::PpoKl, Algorithm::Trpo] {
        // A tabular softmax policy: a linear layer over one-hot states.
        let params = params(
            algorithm,
            &["hidden_layers=0", "learning_rate=0.05", "total_steps=50000"],
        );
        let mut trainer = PolicyGradient::new(algorithm, params, grid.clone(), 3);
        let start = exact_value(&mut trainer, &grid, gamma);
        while trainer.env_steps() < 50_000 {
            trainer.step().unwrap();
        }
        let learned = exact_value(&mut trainer, &grid, gamma);
        assert!(
            start < 0.5 * optimal,
            "the uniform start should be far from optimal"
        );
        assert!(
            learned >= 0.98 * optimal,
            "{}: {learned} vs optimal {optimal}",
            algorithm.name()
        );
    }
}

fn run(trainer: &mut PolicyGradient<CartPole>, updates: usize) -> Vec<UpdateReport> {
    (0..updates).map(|_| trainer.step().unwrap()).collect()
}

#[test]
fn clip_fraction_is_zero_on_the_first_minibatch_of_every_update() {
    // One epoch of one minibatch: the only gradient step sees the ratio at exactly 1.
    let first_only = params(Algorithm::PpoClip, &["epochs=1", "minibatch_size=256"]);
    let mut trainer = PolicyGradient::new(Algorithm::PpoClip, first_only, CartPole::default(), 0);
    assert!(
        run(&mut trainer, 15)
            .iter()
            .all(|r| r.clip_fraction == 0.0 && r.approx_kl.abs() < 1e-6)
    );
    // With more epochs, later minibatches do clip: the zero above is not a broken counter.
    let mut trainer = PolicyGradient::new(
        Algorithm::PpoClip,
        params(Algorithm::PpoClip, &[]),
        CartPole::default(),
        0,
    );
    assert!(run(&mut trainer, 15).iter().any(|r| r.clip_fraction > 0.0));
}

#[test]
fn a_live_epsilon_change_shows_at_the_next_update() {
    let mut trainer = PolicyGradient::new(
        Algorithm::PpoClip,
        params(Algorithm::PpoClip, &[]),
        CartPole::default(),
        0,
    );
    let before = run(&mut trainer, 3);
    assert!(before.iter().all(|r| r.clip_eps == Some(0.2)));
    trainer.set_param("clip_eps", 0.35).unwrap();
    assert_eq!(trainer.step().unwrap().clip_eps, Some(0.35));
    assert!(
        trainer
            .set_param("clip_eps", 2.0)
            .unwrap_err()
            .to_string()
            .contains("allowed 0 to 1")
    );
    assert!(
        trainer
            .set_param("num_envs", 4.0)
            .unwrap_err()
            .to_string()
            .contains("cannot change during")
    );
}

#[test]
fn adaptive_beta_follows_the_measured_kl() {
    let mut trainer = PolicyGradient::new(
        Algorithm::PpoKl,
        params(Algorithm::PpoKl, &[]),
        CartPole::default(),
        0,
    );
    let reports = run(&mut trainer, 12);
    for pair in reports.windows(2) {
        let (beta, kl, next) = (pair[0].beta.unwrap(), pair[0].kl, pair[1].beta.unwrap());
        let expected = if kl < 0.01 / 1.5 {
            beta / 2.0
        } else if kl > 0.015 {
            beta * 2.0
        } else {
            beta
        };
        assert_eq!(next, expected, "kl {kl}");
    }
    assert!(
        reports.windows(2).any(|p| p[0].beta != p[1].beta),
        "beta should move at some update"
    );
}

#[test]
fn trpo_steps_stay_inside_the_trust_region() {
    let mut trainer = PolicyGradient::new(
        Algorithm::Trpo,
        params(Algorithm::Trpo, &[]),
        CartPole::default(),
        2,
    );
    let reports = run(&mut trainer, 10);
    for r in &reports {
        assert!(r.kl <= 0.01 + 1e-6, "KL {} exceeds max_kl", r.kl);
        assert_eq!(r.line_search_accepted.unwrap(), r.step_size.unwrap() > 0.0);
    }
    assert!(
        reports
            .iter()
            .filter(|r| r.line_search_accepted == Some(true))
            .count()
            >= 5
    );
}

#[test]
fn same_seed_same_run() {
    let reports = |seed| {
        let mut trainer = PolicyGradient::new(
            Algorithm::PpoClip,
            params(Algorithm::PpoClip, &[]),
            CartPole::default(),
            seed,
        );
        run(&mut trainer, 8)
    };
    assert_eq!(reports(4), reports(4));
    assert_ne!(reports(4), reports(5));
}

#[test]
fn episode_statistics_count_what_the_environment_did() {
    let mut trainer = PolicyGradient::new(
        Algorithm::Vpg,
        params(Algorithm::Vpg, &[]),
        CartPole::default(),
        1,
    );
    let reports = run(&mut trainer, 10);
    let finished: Vec<_> = reports.iter().flat_map(|r| r.finished.clone()).collect();
    assert_eq!(reports.last().unwrap().episodes as usize, finished.len());
    assert!(
        finished
            .iter()
            .all(|e| e.episode_return == f64::from(e.length)),
        "CartPole pays 1 per step"
    );
    assert_eq!(reports.last().unwrap().env_steps, 10 * 256);
}

#[test]
fn a_diverged_network_ends_the_run_with_an_error_not_a_panic() {
    for algorithm in Algorithm::ALL {
        let mut trainer =
            PolicyGradient::new(algorithm, params(algorithm, &[]), CartPole::default(), 0);
        trainer.step().unwrap();
        trainer.learner().value.params[0] = f32::NAN;
        let error = trainer.step().unwrap_err();
        assert!(
            error.to_string().contains("training diverged at update 2"),
            "{}: {error}",
            algorithm.name()
        );
    }
}

/// What a run with 20 gradient steps of lr 1e-3 on every batch did within 60k steps.
#[derive(Debug)]
struct ReuseRun {
    peak: f64,
    last: f64,
    mean_kl: f64,
    /// The mean return rose above 100, then fell below a fifth of its peak.
    collapsed: bool,
}

/// Trains for 60k steps, or with `until_collapse` only until the return collapses.
fn reuse_run(algorithm: Algorithm, extra: &str, seed: u64, until_collapse: bool) -> ReuseRun {
    let settings = ["anneal_lr=0", "total_steps=60000", extra];
    let mut trainer = PolicyGradient::new(
        algorithm,
        params(algorithm, &settings),
        CartPole::default(),
        seed,
    );
    let mut run = ReuseRun {
        peak: 0.0,
        last: 0.0,
        mean_kl: 0.0,
        collapsed: false,
    };
    let mut updates = 0;
    while trainer.env_steps() < 60_000 && !(until_collapse && run.collapsed) {
        let report = trainer.step().unwrap();
        run.last = report.mean_return.unwrap_or(0.0);
        run.peak = run.peak.max(run.last);
        run.collapsed |= run.peak > 100.0 && run.last < 0.2 * run.peak;
        run.mean_kl += report.kl;
        updates += 1;
    }
    run.mean_kl /= f64::from(updates);
    run
}

#[test]
fn unclipped_data_reuse_collapses_where_the_clip_holds() {
    // The same 20 steps on every batch; only PPO's clip keeps them near pi_old. The clip bounds
    // no KL, so PPO too can fall now and then (on one seed of 32 with this arithmetic, where
    // unclipped reuse fell on 9 of 16), and which seeds fall moves with the last bit of the
    // arithmetic (another processor, another set). So the claim is over 16 seeds: unclipped
    // reuse collapses on at least a quarter of them, the clip holds on all but at most two,
    // and on every seed the clip keeps the per-update KL below a tenth of the unclipped one.
    const SEEDS: u64 = 16;
    let runs: Vec<(u64, ReuseRun, ReuseRun)> = std::thread::scope(|scope| {
        let runs: Vec<_> = (0..SEEDS)
            .map(|seed| {
                scope.spawn(move || {
                    (
                        seed,
                        reuse_run(Algorithm::Vpg, "policy_epochs=20", seed, true),
                        reuse_run(Algorithm::PpoClip, "epochs=20", seed, false),
                    )
                })
            })
            .collect();
        runs.into_iter().map(|run| run.join().unwrap()).collect()
    });
    let collapsed = |pick: fn(&(u64, ReuseRun, ReuseRun)) -> &ReuseRun| {
        runs.iter().filter(|run| pick(run).collapsed).count()
    };
    let (vpg_collapsed, ppo_collapsed) = (collapsed(|r| &r.1), collapsed(|r| &r.2));
    assert!(
        vpg_collapsed >= 4,
        "VPG with 20 unclipped steps per batch collapsed on {vpg_collapsed} of {SEEDS} seeds: {runs:?}"
    );
    assert!(
        ppo_collapsed <= 2,
        "PPO-Clip collapsed on {ppo_collapsed} of {SEEDS} seeds: {runs:?}"
    );
    for (seed, vpg, ppo) in &runs {
        assert!(
            vpg.mean_kl > 10.0 * ppo.mean_kl,
            "seed {seed}, per-update KL: VPG {vpg:?}, PPO-Clip {ppo:?}"
        );
    }
}

/// How far a policy's value has come from the uniform policy's towards the optimum (1 = optimal).
/// A ratio to the optimum alone means nothing on the cliff, where every value is negative.
fn share_of_the_optimal_gain(mdp: &TabularMdp, policy: &DMatrix<f64>, gamma: f64) -> f64 {
    let value = |policy: &DMatrix<f64>| mdp.start.dot(&evaluate(mdp, policy, gamma).unwrap());
    let optimal = mdp
        .start
        .dot(&value_iteration(mdp, gamma, 1e-12, 100_000).unwrap().values);
    let uniform = value(&DMatrix::from_element(
        mdp.n_states(),
        mdp.n_actions(),
        1.0 / mdp.n_actions() as f64,
    ));
    (value(policy) - uniform) / (optimal - uniform)
}

#[test]
fn the_gridworld_defaults_come_within_5_percent_of_the_optimum_on_every_shipped_map() {
    // Each trust-region method with the schema's gridworld defaults and nothing else, on two
    // seeds. On the cliff PPO may keep a row or two away from the edge, as on-policy SARSA
    // does in Sutton & Barto's Example 6.6: that path is 96% of the way to the optimum. The
    // road is the compounding experiment's map, where imitation is the point: its only reward
    // is 63 steps from the start, which no random walk of 100k steps finds.
    let runs: Vec<(&str, Algorithm, u64)> = maps::NAMES
        .into_iter()
        .filter(|&map| map != "road")
        .flat_map(|map| {
            [Algorithm::PpoClip, Algorithm::PpoKl, Algorithm::Trpo]
                .into_iter()
                .flat_map(move |algorithm| [(map, algorithm, 0), (map, algorithm, 1)])
        })
        .collect();
    let shares: Vec<f64> = std::thread::scope(|scope| {
        let handles: Vec<_> = runs
            .iter()
            .map(|&(map, algorithm, seed)| {
                scope.spawn(move || {
                    let grid = Gridworld::new(maps::named(map).unwrap(), Features::OneHot);
                    let params = ParamValues::defaults(algorithm.gridworld_schema());
                    let (gamma, budget) = (params.get("gamma"), params.get("total_steps") as u64);
                    let mut trainer = PolicyGradient::new(algorithm, params, grid.clone(), seed);
                    while trainer.env_steps() < budget {
                        trainer.step().unwrap();
                    }
                    let mdp = grid.layout().model();
                    share_of_the_optimal_gain(&mdp, &trainer.policy_table(), gamma)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (&(map, algorithm, seed), share) in runs.iter().zip(shares) {
        assert!(
            share >= 0.95,
            "{map}, {} seed {seed}: {share:.3} of the way from the uniform policy to the optimum",
            algorithm.name()
        );
    }
}

/// GAIL run as its page runs it, at the defaults (the scripted expert's demonstrations, or
/// `reward_form`): the greedy policy's true return and the demonstrations'.
fn gail_returns(map: Option<&str>, reward_form: Option<f64>, seed: u64) -> (f64, f64) {
    use labs::env::gridworld::GridLayout;
    use labs::irl::gail;
    use labs::irl::job::{gail_on_cartpole, gail_on_gridworld};
    use labs::job::Job;
    let mut params = ParamValues::defaults(gail::schema(map.is_some()));
    if let Some(form) = reward_form {
        params.set("reward_form", form).unwrap();
    }
    let mut job: Box<dyn Job> = match map {
        Some(name) => {
            let layout = GridLayout::new(maps::named(name).unwrap());
            Box::new(gail_on_gridworld(&layout, None, params, seed).unwrap())
        }
        None => Box::new(gail_on_cartpole(None, params, seed).unwrap()),
    };
    loop {
        let step = job.step().unwrap();
        if step.ended.is_some() {
            let evaluation = &step.detail["evaluation"];
            return (
                evaluation["greedy_return"].as_f64().unwrap(),
                evaluation["expert_return"].as_f64().unwrap(),
            );
        }
    }
}

/// Every seed: on CartPole twelve of them, since its network discriminator once let about one
/// seed in fourteen fall from the expert's return late in a run (7 of seeds 0-95 before the
/// gradient penalty, 1 of seeds 0-287 with it); each map's table of logits never did (24 of 24
/// seeds on each).
#[test]
fn gail_imitates_within_10_percent_of_the_expert_on_every_map_and_cartpole() {
    let runs: Vec<(Option<&str>, u64)> = maps::NAMES
        .into_iter()
        .flat_map(|map| (0..3).map(move |seed| (Some(map), seed)))
        .chain((0..12).map(|seed| (None, seed)))
        .collect();
    let results = on_two_threads(&runs, |&(map, seed)| gail_returns(map, None, seed));
    for (&(map, seed), (greedy, expert)) in runs.iter().zip(results) {
        assert!(
            (greedy - expert).abs() <= 0.1 * expert.abs(),
            "{} seed {seed}: greedy {greedy}, demonstrations {expert}",
            map.unwrap_or("cartpole")
        );
    }
}

/// The preset that teaches the reward's sign: paid log D, which is never positive, GAIL's
/// policy learns that ending the episode pays and walks off the cliff.
#[test]
fn gail_paid_only_punishment_ends_the_episode_in_the_cliff() {
    let falls = (0..3)
        .filter(|&seed| gail_returns(Some("cliff"), Some(1.0), seed).0 <= -100.0)
        .count();
    assert!(falls >= 2, "{falls} of 3 seeds fell");
}
