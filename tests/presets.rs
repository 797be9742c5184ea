//! Every shipped preset shows what its name says (a seed gives a different run on another
//! processor, so each claim is a median or a count with a margin): the clip ranges' medians
//! over 32 seeds, since six seeds' median of a 100-seed population that needs 2.1 times the
//! defaults' steps falls under 1.4 times in about one draw in twelve.

mod common;

use common::Server;
use serde_json::Value;

const SEEDS: &str = "0-5";
const MEDIAN_SEEDS: &str = "0-31";

/// The `policylab train` arguments of a preset's query (its seed left out: the tests choose).
fn preset_args(query: &str) -> Vec<String> {
    let mut args: Vec<String> = vec!["train".into(), "--json".into()];
    for pair in query.split('&') {
        let (name, value) = pair.split_once('=').unwrap();
        match name {
            "env" | "algo" | "map" => args.extend([format!("--{name}"), value.into()]),
            "seed" => {}
            _ => args.extend(["--set".into(), format!("{name}={value}")]),
        }
    }
    args
}

/// Every JSON line `policylab train` printed for a preset with `extra` arguments.
fn train_lines(query: &str, extra: &[&str]) -> Vec<Value> {
    let mut args = preset_args(query);
    args.extend(extra.iter().map(|s| s.to_string()));
    common::policylab_json_lines(&args)
}

/// The summary of a preset's run over `seeds`.
fn train_preset(query: &str, seeds: &str, extra: &[&str]) -> Value {
    let mut all = vec!["--seeds", seeds];
    all.extend(extra);
    train_lines(query, &all).last().unwrap()["summary"].clone()
}

fn median_steps(summary: &Value) -> f64 {
    // Unsolved seeds count as the budget, so a preset that fails more is slower, not faster.
    let mut steps: Vec<f64> = summary["seeds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["steps_to_solve"].as_f64().unwrap_or(100_000.0))
        .collect();
    steps.sort_by(f64::total_cmp);
    let middle = steps.len() / 2;
    if steps.len().is_multiple_of(2) {
        (steps[middle - 1] + steps[middle]) / 2.0
    } else {
        steps[middle]
    }
}

#[tokio::test]
async fn each_ppo_preset_shows_what_its_name_says() {
    let server = Server::start_with(&["--no-rerun"]);
    let listed: Value = server.get_json("/api/presets/ppo").await;
    let presets: Vec<(String, String)> = listed["presets"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["builtin"] == true)
        .map(|p| {
            (
                p["name"].as_str().unwrap().into(),
                p["query"].as_str().unwrap().into(),
            )
        })
        .collect();
    let query = |name: &str| {
        presets
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("no preset '{name}'"))
            .1
            .clone()
    };
    let budget = ["--steps", "100000", "--until-solved"];

    let defaults = train_preset(&query("PPO-Clip, rl-zoo defaults"), MEDIAN_SEEDS, &budget);
    assert_eq!(
        defaults["steps_to_solve"]["missing"], 0,
        "the defaults solve every seed: {defaults}"
    );
    let baseline = median_steps(&defaults);

    let wide = median_steps(&train_preset(
        &query("clip range too wide"),
        MEDIAN_SEEDS,
        &budget,
    ));
    assert!(
        wide >= 1.4 * baseline,
        "too wide: median {wide} steps against the defaults' {baseline}"
    );

    let narrow = median_steps(&train_preset(
        &query("clip range too narrow"),
        MEDIAN_SEEDS,
        &budget,
    ));
    assert!(
        narrow >= 1.8 * baseline,
        "too narrow: median {narrow} steps against the defaults' {baseline}"
    );

    // Adaptive: beta leaves its starting value in most updates of every seed, following the
    // measured KL.
    let lines = train_lines(
        &query("adaptive KL penalty"),
        &["--seeds", "0-2", "--steps", "20000"],
    );
    for seed in 0..3u64 {
        let betas: Vec<f64> = lines
            .iter()
            .filter(|l| l["seed"].as_u64() == Some(seed))
            .filter_map(|l| l["beta"].as_f64())
            .collect();
        assert!(!betas.is_empty(), "seed {seed} reported no beta");
        let moved = betas.iter().filter(|&&b| b != 1.0).count();
        assert!(
            moved > betas.len() / 2,
            "seed {seed}: beta stayed at 1 in most updates: {betas:?}"
        );
    }

    // TRPO with a tabular policy learns the cliff walk: every seed reaches the goal on a path
    // within a fifth of the optimal cost.
    let cliff = train_preset(&query("TRPO on the cliff, tabular"), SEEDS, &[]);
    for seed in cliff["seeds"].as_array().unwrap() {
        let (value, optimal) = (
            seed["exact_value"].as_f64().unwrap(),
            seed["optimal_value"].as_f64().unwrap(),
        );
        assert!(
            value >= 1.2 * optimal,
            "seed {}: {value} against the optimum {optimal}",
            seed["seed"]
        );
    }
}

/// The GAIL preset teaches the reward's sign: paid log D, which only punishes, the policy ends
/// its episodes in the cliff instead of walking along it as the demonstrations do.
#[tokio::test]
async fn the_gail_preset_that_only_punishes_ends_in_the_cliff() {
    let server = Server::start_with(&["--no-rerun"]);
    let listed: Value = server.get_json("/api/presets/gail").await;
    let query = listed["presets"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "a reward that only punishes: ending pays")
        .expect("the preset is listed")["query"]
        .as_str()
        .unwrap()
        .to_string();
    let falls = (0..3)
        .filter(|seed| {
            let mut args: Vec<String> = vec!["gail".into(), "--json".into()];
            for pair in query.split('&').filter(|p| !p.starts_with("env=")) {
                let (name, value) = pair.split_once('=').unwrap();
                args.extend([format!("--{name}"), value.into()]);
            }
            args.extend(["--seed".into(), seed.to_string()]);
            let summary = common::policylab_json_lines(&args).remove(0);
            summary["evaluation"]["greedy_return"].as_f64().unwrap() <= -100.0
        })
        .count();
    assert!(falls >= 2, "{falls} of 3 seeds ended in the cliff");
}
