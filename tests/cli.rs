//! The `policylab` binary from the outside: its commands, their JSON and their errors.

mod common;

use common::policylab;
use policylab::runs::registry::{self, Runner};
use serde_json::Value;
use std::io::Write;
use std::process::{Command, Output, Stdio};

fn policylab_with_stdin(args: &[&str], input: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

fn stdout_json(output: &Output) -> Value {
    assert!(
        output.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("stdout is JSON")
}

/// The JSON a command prints, after checking that it succeeded.
fn succeeded_json(args: &[&str]) -> Value {
    let output = policylab(args);
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    stdout_json(&output)
}

/// Each command fails with exit code 2 and a message that says what was wrong, never a panic.
fn assert_clear_errors(cases: &[(&[&str], &str)]) {
    for (args, message) in cases {
        let output = policylab(args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains(message),
            "{args:?} should say '{message}', said: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
}

/// Each lab's subcommand as the registry declares it: `theory LAB` or `NAME`.
fn lab_commands() -> Vec<Vec<&'static str>> {
    registry::LABS
        .iter()
        .filter_map(|lab| {
            let command = lab.command?;
            Some(match command.runner {
                Runner::Theory(theory) => vec!["theory", theory.name()],
                _ => vec![lab.name],
            })
        })
        .collect()
}

#[test]
fn help_lists_the_tools_and_every_labs_subcommand() {
    let output = policylab(&["--help"]);
    let text = String::from_utf8_lossy(&output.stdout);
    let theory = String::from_utf8_lossy(&policylab(&["theory", "--help"]).stdout).into_owned();
    let tools = ["serve", "simulate", "train", "gae", "theory", "bench"];
    assert!(lab_commands().len() >= 10, "{:?}", lab_commands());
    for command in lab_commands() {
        let (listing, name) = match command[..] {
            ["theory", name] => (&theory, name),
            [name] => (&text.to_string(), name),
            _ => unreachable!(),
        };
        assert!(
            listing
                .lines()
                .any(|l| l.trim_start().starts_with(&format!("{name} "))),
            "--help should list {command:?}:\n{listing}"
        );
    }
    for tool in tools {
        assert!(text.contains(tool), "--help should list {tool}:\n{text}");
    }
}

#[test]
fn simulate_reproduces_a_gymnasium_episode_record_for_record() {
    let reference: Value =
        serde_json::from_str(include_str!("../labs/testdata/cartpole_v1_gymnasium.json")).unwrap();
    // A case that ends by termination, so the command must stop exactly where Gymnasium did.
    let case = reference["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["policy"] == "random")
        .unwrap();
    let state: Vec<String> = case["initial_state"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.to_string())
        .collect();
    let mut actions: Vec<String> = case["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["action"].to_string())
        .collect();
    actions.extend(["1".to_string(), "0".to_string()]);
    let output = policylab(&[
        "simulate",
        "--env",
        "cartpole",
        "--state",
        &state.join(","),
        "--actions",
        &actions.join(","),
        "--json",
    ]);
    let rollout = stdout_json(&output);
    assert_eq!(rollout["steps"], case["steps"]);
    assert_eq!(rollout["ignored_actions"], 2);
}

#[test]
fn simulate_walks_a_gridworld_into_its_pit() {
    let output = policylab(&[
        "simulate",
        "--env",
        "gridworld",
        "--map",
        "small",
        "--actions",
        "1,1,1,1,2,2,2,2",
        "--json",
    ]);
    let rollout = stdout_json(&output);
    let steps = rollout["steps"].as_array().unwrap();
    assert_eq!(
        steps.len(),
        7,
        "the pit at row 3, column 4 ends the episode"
    );
    assert_eq!(steps[6]["obs"], serde_json::json!([3.0, 4.0]));
    assert_eq!(steps[6]["reward"], -1.0);
    assert_eq!(steps[6]["terminated"], true);
}

#[test]
fn bad_input_is_a_clear_error_not_a_panic() {
    let cases: [(&[&str], &str); 7] = [
        (
            &["serve", "--max-requests-per-second", "0"],
            "--max-requests-per-second must be above 0",
        ),
        (
            &[
                "simulate",
                "--env",
                "gridworld",
                "--map",
                "nowhere",
                "--actions",
                "1",
            ],
            "neither a shipped map",
        ),
        (
            &[
                "simulate",
                "--env",
                "cartpole",
                "--state",
                "0,nan,0,0",
                "--actions",
                "1",
            ],
            "x_dot is NaN",
        ),
        (
            &["simulate", "--env", "cartpole", "--actions", "1,7"],
            "action 7 is out of range",
        ),
        (
            &[
                "simulate",
                "--env",
                "cartpole",
                "--state",
                "0,0,0",
                "--actions",
                "1",
            ],
            "needs 4 components",
        ),
        (
            &["simulate", "--env", "mountaincar", "--actions", "1"],
            "unknown environment 'mountaincar'",
        ),
        (
            &[
                "simulate",
                "--env",
                "gridworld",
                "--map",
                "small",
                "--start",
                "1,1",
                "--actions",
                "1",
            ],
            "not row,col of a non-wall cell",
        ),
    ];
    assert_clear_errors(&cases);
}

#[test]
fn a_malformed_map_file_names_line_and_column() {
    let scratch = common::scratch("map");
    let path = scratch.path().join("bad.txt");
    std::fs::write(&path, "S..\n.Q.\n..G\n").unwrap();
    let output = policylab(&[
        "simulate",
        "--env",
        "gridworld",
        "--map",
        path.to_str().unwrap(),
        "--actions",
        "1",
    ]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("line 2, column 2") && stderr.contains("unknown cell 'Q'"),
        "{stderr}"
    );
}

#[test]
fn gamma_one_without_a_reachable_terminal_is_an_error_that_says_so() {
    let scratch = common::scratch("gamma1");
    // The goal is walled off and every step costs 1: undiscounted values are minus infinity.
    let path = scratch.path().join("walled.txt");
    std::fs::write(&path, "step_reward = -1\nS.#G\n").unwrap();
    let map = path.to_str().unwrap();
    let cases: [(&[&str], &str); 2] = [
        (
            &[
                "train",
                "--env",
                "gridworld",
                "--map",
                map,
                "--steps",
                "256",
                "--set",
                "gamma=1",
            ],
            "the exact value with gamma = 1 does not exist",
        ),
        (
            &[
                "train",
                "--env",
                "gridworld",
                "--map",
                map,
                "--algo",
                "value-iteration",
                "--set",
                "gamma=1",
                "--set",
                "max_sweeps=200",
            ],
            "did not converge in 200 sweeps",
        ),
    ];
    assert_clear_errors(&cases);
}

#[test]
fn bench_rejects_an_unknown_group_by_name_and_its_help_lists_the_groups() {
    let unknown = policylab(&["bench", "--only", "gpu"]);
    assert_eq!(unknown.status.code(), Some(2));
    let error = String::from_utf8_lossy(&unknown.stderr);
    assert!(
        error.contains("'gpu'") && error.contains("--only"),
        "{error}"
    );
    let groups = "possible values: ppo, watch, gae, env, nn, theory, imitation, irl, load";
    assert!(error.contains(groups), "{error}");
    let help = policylab(&["bench", "--help"]);
    assert!(String::from_utf8_lossy(&help.stdout).contains(groups));
}

#[test]
fn gae_reproduces_a_stable_baselines3_case_from_stdin() {
    let reference: Value =
        serde_json::from_str(include_str!("../labs/testdata/gae_sb3.json")).unwrap();
    // A case with terminations, truncations and a cut rollout at once.
    let case = reference["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["lambda"] == 0.95 && c["gamma"] == 0.99)
        .unwrap();
    let estimate = stdout_json(&policylab_with_stdin(&["gae", "--json"], &case.to_string()));
    for field in ["advantages", "returns"] {
        let (got, want) = (
            estimate[field].as_array().unwrap(),
            case[field].as_array().unwrap(),
        );
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g.as_f64().unwrap() - w.as_f64().unwrap()).abs() < 1e-4,
                "{field}"
            );
        }
    }
    // delta_t + V(s_t) - r_t is gamma times the bootstrap value, which is 0 after termination.
    let deltas = estimate["deltas"].as_array().unwrap();
    for (t, terminated) in case["terminated"].as_array().unwrap().iter().enumerate() {
        if terminated == true {
            let bootstrap = deltas[t].as_f64().unwrap() + case["values"][t].as_f64().unwrap()
                - case["rewards"][t].as_f64().unwrap();
            assert!(bootstrap.abs() < 1e-12);
        }
    }
}

#[test]
fn gae_names_what_is_wrong_with_a_rollout() {
    let base = serde_json::json!({
        "rewards": [1.0, 0.5], "values": [0.2, 0.1], "terminated": [false, true], "truncated": [false, false],
        "final_value": [0.0, 0.0], "last_value": 0.0, "gamma": 0.99, "lambda": 0.95
    });
    let with = |field: &str, value: Value| {
        let mut v = base.clone();
        v[field] = value;
        let output = policylab_with_stdin(&["gae", "--json"], &v.to_string());
        assert_eq!(output.status.code(), Some(2));
        String::from_utf8_lossy(&output.stderr).to_string()
    };
    assert!(with("lambda", serde_json::json!(1.2)).contains("lambda must be in [0, 1], got 1.2"));
    assert!(
        with("values", serde_json::json!([0.2]))
            .contains("values has 1 entries, but rewards has 2")
    );
    assert!(with("gamma", serde_json::json!("high")).contains("not valid"));
    assert!(
        stdout_json(&policylab_with_stdin(&["gae", "--json"], &base.to_string()))["advantages"]
            .is_array()
    );
}

fn train_lines(args: &[&str]) -> Vec<Value> {
    let output = policylab(args);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("each line is JSON"))
        .collect()
}

fn without_timings(mut line: Value) -> Value {
    line.as_object_mut().unwrap().remove("wall_seconds");
    line
}

#[test]
fn train_prints_a_line_per_update_and_repeats_itself_for_a_seed() {
    let args = [
        "train",
        "--env",
        "cartpole",
        "--algo",
        "ppo-clip",
        "--set",
        "clip_eps=0.1",
        "--set",
        "gae_lambda=0.9",
        "--seed",
        "3",
        "--steps",
        "2048",
        "--json",
    ];
    let lines = train_lines(&args);
    let (updates, summary) = lines.split_at(lines.len() - 1);
    assert_eq!(updates.len(), 8, "2048 steps of 8 envs x 32 steps");
    assert!(
        updates
            .iter()
            .all(|u| u["clip_eps"] == 0.1 && u["seed"] == 3)
    );
    assert_eq!(updates.last().unwrap()["env_steps"], 2048);
    let summary = &summary[0]["summary"];
    assert_eq!(summary["params"]["gae_lambda"], 0.9);
    assert_eq!(
        summary["seeds"][0]["steps_to_solve"],
        Value::Null,
        "2048 steps cannot solve CartPole"
    );
    let again = train_lines(&args);
    let strip = |lines: &[Value]| {
        lines[..8]
            .iter()
            .cloned()
            .map(without_timings)
            .collect::<Vec<_>>()
    };
    assert_eq!(strip(&lines), strip(&again));
}

#[test]
fn train_runs_a_seed_range_and_writes_csv() {
    let scratch = common::scratch("train");
    let dir = scratch.path().join("out");
    let lines = train_lines(&[
        "train",
        "--algo",
        "vpg",
        "--seeds",
        "0-2",
        "--steps",
        "512",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let summary = &lines.last().unwrap()["summary"];
    assert_eq!(summary["seeds"].as_array().unwrap().len(), 3);
    assert_eq!(summary["steps_to_solve"]["missing"], 3);
    for seed in 0..3 {
        let csv = std::fs::read_to_string(dir.join(format!("metrics_seed{seed}.csv"))).unwrap();
        let rows: Vec<&str> = csv.lines().collect();
        assert!(rows[0].starts_with("update,env_steps,"));
        assert_eq!(rows.len(), 3, "a header and two updates");
    }
}

#[test]
fn train_rejects_bad_parameters_by_name_and_range() {
    let cases: [(&[&str], &str); 4] = [
        (
            &["train", "--set", "clip_eps=3"],
            "clip_eps = 3 is out of range: allowed 0 to 1",
        ),
        (&["train", "--set", "clip=0.1"], "unknown parameter 'clip'"),
        (
            &["train", "--algo", "ppo"],
            "invalid value 'ppo' for '--algo",
        ),
        (&["train", "--seeds", "5-2"], "must go upwards"),
    ];
    for (args, message) in cases {
        let output = policylab(args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
    }
    let schema: Value =
        serde_json::from_slice(&policylab(&["train", "--algo", "ppo-kl", "--list"]).stdout)
            .unwrap();
    assert!(
        schema
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["name"] == "d_targ" && p["live"] == true)
    );
}

#[test]
fn theory_surrogate_prints_the_default_path_and_the_bound_holds_on_it() {
    for (map, gamma) in [("small", "0.9"), ("cliff", "0.95"), ("two_goals", "0.5")] {
        let output = policylab(&[
            "theory",
            "surrogate",
            "--map",
            map,
            "--gamma",
            gamma,
            "--json",
        ]);
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        let candidates = stdout_json(&output)["candidates"]
            .as_array()
            .unwrap()
            .clone();
        let alphas: Vec<f64> = candidates
            .iter()
            .map(|c| c["alpha"].as_f64().unwrap())
            .collect();
        assert_eq!(
            alphas,
            (0..=10).map(|i| f64::from(i) / 10.0).collect::<Vec<_>>()
        );
        let field = |c: &Value, name: &str| c[name].as_f64().unwrap();
        assert!(field(&candidates[0], "improvement").abs() < 1e-12);
        assert!(field(&candidates[0], "surrogate").abs() < 1e-12);
        // Policy improvement: the greedy policy of A^pi is at least as good as pi.
        assert!(
            field(&candidates[10], "improvement") > 0.0,
            "{map}: {:?}",
            candidates[10]
        );
        for c in &candidates {
            assert!(
                field(c, "improvement") >= field(c, "bound") - 1e-9,
                "{map}: {c}"
            );
            assert!(field(c, "mean_kl") >= 0.0);
        }
    }
}

#[test]
fn theory_is_shows_the_weights_variance_growing_with_the_horizon() {
    let report = succeeded_json(&[
        "theory",
        "is",
        "--map",
        "small",
        "--mix",
        "0.5",
        "--horizon",
        "12",
        "--samples",
        "4000",
        "--json",
    ]);
    assert!(report["mean_kl"].as_f64().unwrap() > 0.0);
    let horizons = report["horizons"].as_array().unwrap();
    assert_eq!(horizons.len(), 12);
    let exact: Vec<f64> = horizons
        .iter()
        .map(|h| h["exact_variance"].as_f64().unwrap())
        .collect();
    assert!(exact.windows(2).all(|w| w[1] >= w[0]), "{exact:?}");
    assert!(
        exact[11] > 10.0 * exact[0],
        "the product's variance explodes: {exact:?}"
    );
    let ess = |h: &Value| h["trajectory"]["effective_sample_size"].as_f64().unwrap();
    assert!(ess(&horizons[11]) < 0.5 * ess(&horizons[0]));
    // The single-step ratio does not compound.
    let single = horizons[11]["single_step"]["variance"].as_f64().unwrap();
    assert!(single < exact[0] * 2.0, "single-step variance {single}");
}

#[test]
fn theory_clip_marks_the_flat_regions_and_counts_real_ratios() {
    let report = succeeded_json(&[
        "theory",
        "clip",
        "--clip_eps",
        "0.25",
        "--updates",
        "3",
        "--json",
    ]);
    let flat_from = |side: &str| -> Vec<f64> {
        report["curves"][side]
            .as_array()
            .unwrap()
            .iter()
            .filter(|p| p["flat"] == true)
            .map(|p| p["ratio"].as_f64().unwrap())
            .collect()
    };
    // A > 0: flat only above 1 + eps; A < 0: flat only below 1 - eps.
    assert!(flat_from("positive").iter().all(|&r| r > 1.25) && !flat_from("positive").is_empty());
    assert!(flat_from("negative").iter().all(|&r| r < 0.75) && !flat_from("negative").is_empty());
    let histograms = report["ratios"].as_array().unwrap();
    assert_eq!(histograms.len(), 2, "after the first and the last update");
    for h in histograms {
        let counts: f64 = h["histogram"]["counts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_f64().unwrap())
            .sum();
        assert_eq!(counts, 256.0, "every sample of the 8 x 32 rollout");
    }
}

#[test]
fn theory_gae_bias_trades_bias_for_variance_along_lambda() {
    let run = |extra: &[&str]| {
        let mut args = vec![
            "theory",
            "gae-bias",
            "--map",
            "small",
            "--rollouts",
            "2000",
            "--json",
        ];
        args.extend(extra);
        let output = policylab(&args);
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        stdout_json(&output)
    };
    let at = |report: &Value, index: usize, field: &str| {
        report["lambdas"][index]["error"][field].as_f64().unwrap()
    };
    // Exact values: nothing is biased, and lambda = 1 (index 6) spreads more than lambda = 0.
    let exact = run(&["--value_bias", "0"]);
    assert_eq!(exact["lambdas"].as_array().unwrap().len(), 7);
    assert_eq!(exact["n_steps"].as_array().unwrap().len(), 6);
    for index in 0..7 {
        let (mean, se) = (
            at(&exact, index, "mean_error"),
            at(&exact, index, "standard_error"),
        );
        assert!(
            mean.abs() <= 4.0 * se + 1e-12,
            "lambda #{index}: {mean} +- {se}"
        );
    }
    assert!(at(&exact, 6, "variance") > at(&exact, 0, "variance"));
    // A noisy value estimate biases the one-step residual, and much less the long return.
    let noisy = run(&[
        "--value_bias",
        "0",
        "--value_noise",
        "0.5",
        "--horizon",
        "400",
    ]);
    assert!(
        at(&noisy, 0, "bias_squared") > 5.0 * at(&noisy, 6, "bias_squared"),
        "{noisy}"
    );
}

#[test]
fn theory_names_a_bad_gamma_or_map() {
    assert_clear_errors(&[
        (
            &["theory", "surrogate", "--map", "small", "--gamma", "1"],
            "--gamma: gamma = 1 is out of range: allowed 0 to 0.999",
        ),
        (
            &["theory", "surrogate", "--map", "atlantis"],
            "neither a shipped map",
        ),
        (
            &["theory", "is", "--map", "small", "--mix", "1.5"],
            "--mix: mix = 1.5 is out of range: allowed 0 to 1",
        ),
        (
            &["theory", "is", "--map", "small", "--horizon", "0"],
            "--horizon: horizon = 0 is out of range: allowed 1 to 200",
        ),
        (
            &["theory", "clip", "--clip_eps", "3"],
            "--clip-eps: clip_eps = 3 is out of range",
        ),
    ]);
}

/// `policylab bc` with a tabular clone of four expert episodes on small, and `extra`.
fn tabular_bc_on_small(extra: &[&str]) -> Value {
    let mut args = vec![
        "bc",
        "--map",
        "small",
        "--tabular_clone",
        "1",
        "--demonstrations",
        "4",
    ];
    args.extend(extra);
    args.push("--json");
    succeeded_json(&args)
}

#[test]
fn bc_clones_the_scripted_gridworld_expert_to_its_value() {
    let result = tabular_bc_on_small(&[]);
    // Four noiseless episodes of the 8-step shortest way, every step a label, in a table.
    assert_eq!(result["labels"], 32);
    let (clone, expert) = (
        result["clone_value"].as_f64().unwrap(),
        result["expert_value"].as_f64().unwrap(),
    );
    assert!(clone >= 0.99 * expert, "{result}");
    // With a strong prior the clone is unsure on the way too and worth less.
    let unsure = tabular_bc_on_small(&["--prior", "5"]);
    assert!(
        unsure["clone_value"].as_f64().unwrap() < 0.9 * expert,
        "{unsure}"
    );
}

#[test]
fn bc_reads_exported_demonstrations_and_names_a_bad_one() {
    let scratch = common::scratch("demos");
    let dir = scratch.path();
    let good = dir.join("good.json");
    // Right twice, then down twice, from the top-left corner of a 3x3 room to its goal.
    let trajectory = json_demo(&[0.0, 1.0, 2.0, 5.0, 8.0], &[1, 1, 2, 2]);
    std::fs::write(
        &good,
        serde_json::json!({"trajectories": [trajectory]}).to_string(),
    )
    .unwrap();
    let map = dir.join("room.txt");
    std::fs::write(&map, "S..\n...\n..G\n").unwrap();
    let (good, map) = (good.to_str().unwrap(), map.to_str().unwrap());
    let result = succeeded_json(&[
        "bc",
        "--map",
        map,
        "--tabular_clone",
        "1",
        "--demos",
        good,
        "--json",
    ]);
    assert_eq!(result["labels"], 4);
    let policy = &result["policy"];
    assert!(
        policy[0][1].as_f64().unwrap() > 0.9 && policy[2][2].as_f64().unwrap() > 0.9,
        "{policy}"
    );
    let bad = dir.join("bad.json");
    let wrong = json_demo(&[0.0, 1.0, 2.0], &[1, 7]);
    std::fs::write(
        &bad,
        serde_json::json!({"trajectories": [trajectory, wrong]}).to_string(),
    )
    .unwrap();
    assert_clear_errors(&[(
        &[
            "bc",
            "--map",
            map,
            "--demos",
            bad.to_str().unwrap(),
            "--json",
        ],
        "demonstration 1: acts[1]: 7 is out of range: actions are 0 to 3",
    )]);
}

fn json_demo(states: &[f64], actions: &[usize]) -> Value {
    let mut rewards = vec![0.0; actions.len()];
    *rewards.last_mut().unwrap() = 1.0;
    serde_json::json!({
        "obs": states.iter().map(|s| [s]).collect::<Vec<_>>(),
        "acts": actions,
        "rews": rewards,
        "terminal": true,
    })
}

#[test]
fn dagger_starts_as_bc_and_aggregates_every_rounds_labels() {
    let result = succeeded_json(&[
        "dagger",
        "--map",
        "small",
        "--rounds",
        "4",
        "--labels_per_round",
        "15",
        "--json",
    ]);
    let rounds = result["rounds"].as_array().unwrap();
    assert_eq!(rounds.len(), 4);
    assert_eq!(rounds[0]["beta"], 1.0);
    // Each return is a mean over the 20 evaluation episodes of small's episode returns, the
    // goal's 1, the pit's -1 or 0 for neither: a multiple of 1/20 between -1 and 1.
    let an_evaluated_return = |r: &Value| {
        let twentieths = r.as_f64().unwrap() * 20.0;
        (twentieths - twentieths.round()).abs() < 1e-9 && twentieths.abs() <= 20.0
    };
    for (i, round) in rounds.iter().enumerate() {
        assert_eq!(round["dataset_size"], 15 * (i + 1), "{round}");
        assert!(
            an_evaluated_return(&round["bc_return"])
                && an_evaluated_return(&round["learner_return"]),
            "{round}"
        );
    }
    assert_clear_errors(&[(
        &["dagger", "--map", "small", "--beta", "2"],
        "--beta: beta = 2 is out of range: allowed 0 to 1",
    )]);
}

#[test]
fn bc_on_cartpole_clones_the_controller() {
    let result = succeeded_json(&[
        "bc",
        "--env",
        "cartpole",
        "--demonstrations",
        "4",
        "--evaluation_episodes",
        "5",
        "--json",
    ]);
    assert_eq!(result["demonstrator_return"], 500.0);
    assert!(
        result["clone_return"].as_f64().unwrap() >= 400.0,
        "{result}"
    );
    let epochs = result["epochs"].as_array().unwrap();
    assert!(
        epochs.last().unwrap()["validation_accuracy"]
            .as_f64()
            .unwrap()
            > 0.9,
        "{epochs:?}"
    );
}

#[test]
fn irl_recovers_a_reward_whose_visits_match_the_optimal_demonstrations() {
    let run = succeeded_json(&[
        "irl",
        "--map",
        "small",
        "--expert",
        "optimal",
        "--episodes",
        "10",
        "--features",
        "onehot",
        "--horizon",
        "20",
        "--json",
    ]);
    assert_eq!(run["converged"], true, "{run}");
    // The small map's second row is ".#.#.": walls are null on every map.
    for name in [
        "reward_map",
        "true_reward_map",
        "expert_visitation",
        "learner_visitation",
    ] {
        let row = &run[name][1];
        assert!(
            row[1].is_null() && row[3].is_null() && row[0].is_number(),
            "{name}: {row}"
        );
    }
    let cells = |name: &str| -> Vec<f64> {
        run[name]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|row| row.as_array().unwrap().iter().filter_map(Value::as_f64))
            .collect()
    };
    let (expert, learner) = (cells("expert_visitation"), cells("learner_visitation"));
    // Every one of the 20 steps is spent somewhere (the goal absorbs what reaches it).
    assert!((expert.iter().sum::<f64>() - 20.0).abs() < 1e-9);
    assert!((learner.iter().sum::<f64>() - 20.0).abs() < 1e-6);
    let gap = expert
        .iter()
        .zip(&learner)
        .map(|(e, l)| (e - l).abs())
        .fold(0.0, f64::max);
    assert!(gap <= 0.02 + 1e-12, "stopped at a gap of {gap}");
    let last = run["history"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(run["iterations"], last["iteration"]);
    assert_eq!(
        run["weights"].as_array().unwrap().len(),
        20,
        "one weight per state"
    );
}

#[test]
fn irl_names_what_is_wrong() {
    let scratch = common::scratch("irl");
    let maze = scratch.path().join("maze.json");
    let file = succeeded_json(&["demonstrate", "--map", "maze", "--demonstrations", "1"]);
    std::fs::write(&maze, file.to_string()).unwrap();
    let startless = scratch.path().join("nostart.txt");
    std::fs::write(&startless, "...\n..G\n").unwrap();
    assert_clear_errors(&[
        (
            &["irl", "--map", "small", "--features", "pixels"],
            "--features: unknown feature set 'pixels'",
        ),
        (
            &[
                "irl",
                "--map",
                "small",
                "--features",
                "coords,celltype,coords",
            ],
            "--features: the feature set 'coords' is named twice",
        ),
        (
            &["irl", "--map", "small", "--horizon", "0"],
            "--horizon: horizon = 0 is out of range",
        ),
        (
            &["irl", "--map", "small", "--demos", maze.to_str().unwrap()],
            "demonstration 0: obs",
        ),
        (
            &["irl", "--map", startless.to_str().unwrap()],
            "no start cell",
        ),
        (
            &[
                "irl",
                "--expert",
                "optimal",
                "--demos",
                maze.to_str().unwrap(),
            ],
            "choose one",
        ),
    ]);
}

#[test]
fn apprenticeship_projects_towards_the_demonstrations_features_and_earns_within_the_bound() {
    let run = succeeded_json(&[
        "apprenticeship",
        "--map",
        "station",
        "--features",
        "coords",
        "--episodes",
        "20",
        "--horizon",
        "50",
        "--max_iterations",
        "40",
        "--json",
    ]);
    let margins: Vec<f64> = run["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["margin"].as_f64().unwrap())
        .collect();
    assert!(
        margins.windows(2).all(|w| w[1] <= w[0] + 1e-12),
        "{margins:?}"
    );
    assert!(
        margins.last().unwrap() < &(0.01 * margins[0]),
        "{margins:?}"
    );
    let mixture: f64 = run["mixture"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_f64().unwrap())
        .sum();
    assert!((mixture - 1.0).abs() < 1e-9);
    // The station's reward is 0.1 at most, so the return gap is at most 0.1 times the L1 gap.
    let gap = run["mixture_return"].as_f64().unwrap() - run["expert_return"].as_f64().unwrap();
    assert!(
        gap.abs() <= 0.1 * run["l1_gap"].as_f64().unwrap() + 1e-12,
        "{run}"
    );
    assert_clear_errors(&[(
        &["apprenticeship", "--map", "small", "--transfer-map", "maze"],
        "--transfer-map is irl's",
    )]);
}

/// A short GAIL run on the small map: a line per PPO update with the discriminator's figures,
/// the greedy policy's true return at the end, and the learned reward on the map's rows.
#[test]
fn gail_prints_every_update_and_the_learned_reward_on_the_map() {
    let summary = succeeded_json(&[
        "gail",
        "--map",
        "small",
        "--reward_form",
        "1",
        "--total_steps",
        "3072",
        "--seed",
        "2",
        "--json",
    ]);
    let updates = summary["updates"].as_array().unwrap();
    assert_eq!(updates.len(), 3, "8 environments x 128 steps a rollout");
    for (i, update) in updates.iter().enumerate() {
        assert_eq!(update["env_steps"], 1024 * (i as u64 + 1));
        // The form asked for, log D, is negative.
        assert!(update["learned_reward"].as_f64().unwrap() < 0.0, "{update}");
    }
    // The greedy policy on a map without slip plays the same episode every time: its mean is
    // one episode's return, the goal's 1, the pit's -1 or 0.
    let greedy = summary["evaluation"]["greedy_return"].as_f64().unwrap();
    assert!([-1.0, 0.0, 1.0].contains(&greedy), "{greedy}");
    let rows = summary["reward_map"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    // The small map's second row is ".#.#.": walls carry no reward.
    let second: Vec<bool> = rows[1]
        .as_array()
        .unwrap()
        .iter()
        .map(Value::is_null)
        .collect();
    assert_eq!(second, [false, true, false, true, false]);
}

#[test]
fn gail_names_what_is_wrong() {
    assert_clear_errors(&[
        (
            &["gail", "--reward_form", "3"],
            "reward_form = 3 is out of range",
        ),
        (
            &["gail", "--env", "cartpole", "--disc_hidden_layers", "1.5"],
            "disc_hidden_layers must be a whole number",
        ),
        (&["gail", "--map", "nowhere"], "nowhere"),
    ]);
}

/// Each lab command's `--help` is generated from its schema: every parameter that `--list`
/// prints is there under its kebab-case flag, with its meaning, default and range.
#[test]
fn every_lab_commands_help_lists_each_parameter_with_its_default_and_range() {
    for command in lab_commands() {
        let with = |flag: &'static str| [command.clone(), vec![flag]].concat();
        let listed: Value = serde_json::from_slice(&policylab(&with("--list")).stdout)
            .unwrap_or_else(|e| panic!("{command:?} --list: {e}"));
        let output = policylab(&with("--help"));
        assert!(output.status.success(), "{command:?} --help");
        let help = String::from_utf8(output.stdout).unwrap();
        for spec in listed.as_array().unwrap() {
            let name = spec["name"].as_str().unwrap();
            let flag = format!("--{} <VALUE>", name.replace('_', "-"));
            let line = help
                .lines()
                .find(|l| l.contains(&flag))
                .unwrap_or_else(|| panic!("{command:?} --help lacks {flag}:\n{help}"));
            let default: f64 = line
                .split("[default: ")
                .nth(1)
                .and_then(|rest| rest.split(',').next())
                .and_then(|d| d.parse().ok())
                .unwrap_or_else(|| panic!("{command:?}: no default in {line}"));
            assert_eq!(
                Some(default),
                spec["default"].as_f64(),
                "{command:?}: {line}"
            );
            assert!(line.contains(spec["help"].as_str().unwrap()), "{line}");
        }
    }
    let help = String::from_utf8(policylab(&["compounding", "--help"]).stdout).unwrap();
    let horizon = help.lines().find(|l| l.contains("--max-horizon")).unwrap();
    assert_eq!(
        horizon.split_whitespace().collect::<Vec<_>>().join(" "),
        "--max-horizon <VALUE> the longest horizon T [default: 60, 2 to 10000]"
    );
}

/// A parameter's flag is kebab-case, and the schema's snake_case name means the same.
#[test]
fn a_parameter_answers_to_its_kebab_case_flag_and_its_schema_name() {
    let run = |flag: &str| {
        let output = policylab(&["compounding", flag, "12", "--json"]);
        assert!(
            output.status.success(),
            "{flag}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        let figures: Value = serde_json::from_slice(&output.stdout).unwrap();
        figures["bc"]["horizons"]
            .as_array()
            .unwrap()
            .last()
            .unwrap()["horizon"]
            .clone()
    };
    assert_eq!(run("--max-horizon"), 12);
    assert_eq!(run("--max_horizon"), 12);
    let clip_eps_after = |name: &str| {
        let assignment = format!("{name}=0.3");
        let output = policylab(&["train", "--set", &assignment, "--steps", "1000", "--json"]);
        let text = String::from_utf8_lossy(&output.stdout);
        let summary: Value = serde_json::from_str(text.lines().last()?).ok()?;
        summary["summary"]["params"]["clip_eps"].as_f64()
    };
    assert_eq!(clip_eps_after("clip-eps"), Some(0.3));
    assert_eq!(clip_eps_after("clip_eps"), Some(0.3));
    assert_eq!(clip_eps_after("clip-epsilon"), None);
    assert_eq!(clip_eps_after("clip_range"), Some(0.3));
}

/// rl-zoo's PPO hyperparameters for CartPole-v1, written with Stable-Baselines3's names, set
/// the parameters they mean; one parameter under two names is refused, naming both.
#[test]
fn train_takes_stable_baselines3_names_and_refuses_a_parameter_given_twice() {
    let zoo = [
        "n_steps=32",
        "batch_size=256",
        "n_epochs=20",
        "gae_lambda=0.8",
        "learning_rate=0.001",
        "clip_range=0.2",
        "ent_coef=0.0",
        "vf_coef=0.5",
        "max_grad_norm=0.5",
    ];
    let mut args = vec!["train", "--steps", "1000", "--json"];
    for assignment in &zoo {
        args.extend(["--set", assignment]);
    }
    let output = policylab(&args);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let text = String::from_utf8_lossy(&output.stdout);
    let summary: Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
    let params = &summary["summary"]["params"];
    for (name, value) in [
        ("num_steps", 32.0),
        ("minibatch_size", 256.0),
        ("epochs", 20.0),
        ("clip_eps", 0.2),
    ] {
        assert_eq!(params[name].as_f64(), Some(value), "{name}: {params}");
    }
    let twice = policylab(&["train", "--set", "num_steps=64", "--set", "n_steps=32"]);
    let said = String::from_utf8_lossy(&twice.stderr);
    assert_eq!(twice.status.code(), Some(2), "{said}");
    assert!(
        said.contains("num_steps and n_steps name the same parameter"),
        "{said}"
    );
}

/// Piped into a reader that stops after a line, a command ends by the broken pipe's signal, as
/// Unix tools do, and says nothing of a panic.
#[test]
fn a_command_piped_into_head_ends_quietly() {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args(["train", "--json", "--steps", "1000000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    std::io::BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with('{'), "{first}");
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert!(!stderr.contains("panicked"), "{stderr}");
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(
        output.status.signal(),
        Some(libc::SIGPIPE),
        "{:?}",
        output.status
    );
}

/// A command given something wrong exits with 2, as usage errors do; one whose work fails on
/// this machine (the port it should listen on is taken) exits with 1. Both say why.
#[test]
fn a_bad_input_exits_with_2_and_a_failed_command_with_1() {
    let bad = policylab(&["train", "--set", "clip_eps=3"]);
    assert_eq!(bad.status.code(), Some(2));
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = taken.local_addr().unwrap().port().to_string();
    let scratch = common::scratch("taken");
    let data = scratch.path().join("data");
    let failed = policylab(&[
        "serve",
        "--port",
        &port,
        "--no-rerun",
        "--data-dir",
        data.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&failed.stderr);
    assert_eq!(failed.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(&format!("cannot listen on 127.0.0.1:{port}")),
        "{stderr}"
    );
}

/// `bench` names the processor its figures come from, as the kernel reports it (its name, family
/// and model), and the instruction set each kernel ran on, as the processor's flags decide it.
#[test]
fn bench_names_the_processor_and_each_kernels_instruction_set() {
    let output = policylab(&["bench", "--only", "gae", "--json"]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let figures: Value = serde_json::from_slice(&output.stdout).unwrap();
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap();
    let field = |name: &str| {
        cpuinfo
            .lines()
            .filter_map(|l| l.split_once(':'))
            .find(|(key, _)| key.trim() == name)
            .map(|(_, value)| value.trim().to_string())
            .unwrap()
    };
    let machine = &figures["machine"];
    assert_eq!(machine["cpu"], field("model name"));
    // A virtual machine may name every generation "AMD EPYC": the numbers tell them apart.
    assert_eq!(machine["cpu_family"].to_string(), field("cpu family"));
    assert_eq!(machine["cpu_model"].to_string(), field("model"));
    let flags = field("flags");
    let has = |flag: &str| flags.split_whitespace().any(|f| f == flag);
    let fma = has("avx2") && has("fma");
    let avx512 = has("avx512f") && has("avx512bw") && has("avx512dq");
    let kernels = &machine["kernels"];
    let elementwise = if avx512 && has("avx512vl") && fma {
        "avx512"
    } else if fma {
        "avx2"
    } else {
        "sse2"
    };
    assert_eq!(kernels["elementwise"], elementwise);
    let gemm = if has("fma") { "avx2" } else { "scalar" };
    let tiles = if avx512 && has("avx512vl") && fma {
        "avx512"
    } else if fma {
        "avx2"
    } else {
        gemm
    };
    assert_eq!(kernels["matrix_products"], tiles);
    // The output layers' own AVX2 kernels where there are AVX2 and FMA, gemm's elsewhere.
    let thin = if fma { "avx2" } else { gemm };
    assert_eq!(kernels["thin_products"], thin);
    let soft = if avx512 {
        "avx512"
    } else if fma {
        "avx2"
    } else {
        "sse41"
    };
    assert_eq!(kernels["soft_value_iteration"], soft);
}
