//! The `policylab` binary from the outside: its commands, their JSON and their errors.

use serde_json::Value;
use std::process::{Command, Output};

fn policylab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout_json(output: &Output) -> Value {
    assert!(
        output.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("stdout is JSON")
}

#[test]
fn help_lists_the_subcommands() {
    let output = policylab(&["--help"]);
    let text = String::from_utf8_lossy(&output.stdout);
    for command in ["serve", "simulate", "bench"] {
        assert!(
            text.contains(command),
            "--help should list {command}:\n{text}"
        );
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
    let cases: [(&[&str], &str); 6] = [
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

#[test]
fn a_malformed_map_file_names_line_and_column() {
    let dir = std::env::temp_dir().join(format!("policylab-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.txt");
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
fn bench_rejects_an_unknown_group_by_name() {
    let unknown = policylab(&["bench", "--only", "gpu"]);
    assert_eq!(unknown.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("unknown benchmark group 'gpu'"));
}
