//! Rerun recordings: what a finished run's `.rrd` holds, decoded with the crate's own decoder;
//! that recording changes no metric; that a run without a reachable proxy still completes; and
//! that shutting the server down finishes every open recording.

mod common;

use common::{Server, policylab, policylab_json_lines};
use re_sdk::external::re_log_encoding::DecoderApp;
use re_sdk::external::re_log_types::StoreKind;
use re_sdk::log::{Chunk, LogMsg};
use serde_json::{Value, json};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::time::{Duration, Instant};

/// Rows per entity path, and every text logged (properties and text logs).
fn decode(path: &Path) -> (BTreeMap<String, usize>, String) {
    let file = std::io::BufReader::new(std::fs::File::open(path).expect("the recording exists"));
    let mut rows = BTreeMap::new();
    let mut text = String::new();
    for message in DecoderApp::decode_lazy(file) {
        if let LogMsg::ArrowMsg(_, arrow) = message.expect("the recording decodes to its end") {
            let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
            *rows.entry(chunk.entity_path().to_string()).or_default() += chunk.num_rows();
            text.push_str(&format!("{:?}", arrow.batch));
        }
    }
    (rows, text)
}

#[test]
fn a_headless_run_records_every_update_and_its_configuration() {
    let scratch = common::scratch("record");
    let path = scratch.path().join("run.rrd");
    let output = policylab(&[
        "train",
        "--steps",
        "4096",
        "--seed",
        "2",
        "--set",
        "clip_eps=0.25",
        "--record",
        path.to_str().unwrap(),
        "--json",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let updates = String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter(|l| l.contains("\"update\""))
        .count();
    assert_eq!(updates, 16);
    let (rows, text) = decode(&path);
    for entity in [
        "/train/return",
        "/train/kl",
        "/train/clip_fraction",
        "/train/explained_variance",
    ] {
        assert!(
            rows.contains_key(entity),
            "{entity} missing from {:?}",
            rows.keys().collect::<Vec<_>>()
        );
    }
    // One static row of series style, then one row per update.
    assert_eq!(rows["/train/return"], updates + 1, "{rows:?}");
    assert!(
        !rows
            .keys()
            .any(|k| k.starts_with("/env/grid") || k.starts_with("/value_iteration")),
        "a CartPole run records no gridworld views: {rows:?}"
    );
    assert!(
        text.contains("clip_eps") && text.contains("0.25"),
        "the configuration is in the recording"
    );
}

#[test]
fn an_unreachable_proxy_does_not_stop_a_run() {
    let scratch = common::scratch("noproxy");
    let path = scratch.path().join("run.rrd");
    let started = Instant::now();
    let output = policylab(&[
        "train",
        "--steps",
        "2048",
        "--record",
        path.to_str().unwrap(),
        "--rerun-url",
        "rerun+http://127.0.0.1:9/proxy",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(started.elapsed() < Duration::from_secs(60));
    assert_eq!(decode(&path).0["/train/return"], 8 + 1);
}

async fn wait_finished(server: &Server, id: &str) -> Value {
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let run: Value = server.get_json(&format!("/api/runs/{id}")).await;
        if run["state"] == "finished" {
            return run;
        }
        assert!(Instant::now() < deadline, "run {id} did not finish");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// Every metrics report a finished run published, read back through a new viewer.
async fn metrics(server: &Server, id: &str) -> Vec<Value> {
    let updates = wait_finished(server, id).await["updates"].as_u64().unwrap() as usize;
    let socket = server.socket(&format!("/api/runs/{id}/ws")).await;
    read_metrics(socket, updates).await
}

async fn read_metrics(mut socket: common::Socket, count: usize) -> Vec<Value> {
    use futures_util::StreamExt;
    let mut reports = Vec::new();
    while reports.len() < count {
        let message = tokio::time::timeout(Duration::from_secs(60), socket.next())
            .await
            .unwrap()
            .unwrap()
            .unwrap();
        let event: Value = serde_json::from_str(message.to_text().unwrap()).unwrap();
        if event["type"] == "metrics" {
            reports.push(event["report"].clone());
        }
    }
    reports
}

#[tokio::test]
async fn watching_a_run_and_recording_it_change_no_metric() {
    let server = Server::start_with(&["--no-rerun"]);
    let body =
        json!({"env": "cartpole", "algo": "ppo-clip", "seed": 7, "params": {"total_steps": 4096}});
    let watched = server.post_json("/api/runs", &body.clone()).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    // A viewer connected for the whole run, reading as it goes.
    let socket = server.socket(&format!("/api/runs/{watched}/ws")).await;
    let viewer = tokio::spawn(read_metrics(socket, 16));
    let unwatched = server.post_json("/api/runs", &body).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    let seen = viewer.await.unwrap();
    let (a, b) = (
        metrics(&server, &watched).await,
        metrics(&server, &unwatched).await,
    );
    assert_eq!(a.len(), 16);
    assert_eq!(seen, a, "the live viewer saw every metric");
    assert_eq!(a, b, "a viewer must not change what the run computes");
    // With --no-rerun the recording still goes to its file, complete once the run is over.
    let file = server
        .data
        .join("recordings")
        .join(format!("{watched}.rrd"));
    assert_eq!(decode(&file).0["/train/return"], 16 + 1);
    let listed: Value = server.get_json("/api/recordings").await;
    assert_eq!(listed["recordings"].as_array().unwrap().len(), 2);
    let download = server
        .client()
        .get(server.url(&format!("/recordings/{watched}.rrd")))
        .send()
        .await
        .unwrap();
    assert_eq!(
        download.bytes().await.unwrap().len() as u64,
        std::fs::metadata(&file).unwrap().len()
    );
}

/// Runs a bundle's command line (its `command.txt`) into a fresh directory: the metrics CSV it
/// writes.
fn rerun_csv(command: &str, name: &str) -> String {
    let scratch = common::scratch(name);
    let out = scratch.path().join("out");
    let mut args: Vec<&str> = command.split_whitespace().skip(1).collect();
    args.extend(["--out", out.to_str().unwrap()]);
    policylab_json_lines(&args);
    std::fs::read_to_string(out.join("metrics.csv")).unwrap()
}

#[test]
fn stopping_the_server_finishes_open_recordings() {
    let server = Server::start_with(&["--no-rerun"]);
    let runtime = tokio::runtime::Runtime::new().unwrap();
    let body = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 100000000}});
    let id = runtime.block_on(server.post_json("/api/runs", &body))["id"]
        .as_str()
        .unwrap()
        .to_string();
    std::thread::sleep(Duration::from_millis(1500));
    let data = server.terminate();
    let (rows, text) = decode(&data.path.join("recordings").join(format!("{id}.rrd")));
    assert!(rows["/train/return"] > 2, "{rows:?}");
    assert!(
        text.contains("run stopped"),
        "the recording ends with how the run ended"
    );
}

/// SIGTERM with runs going, paused, queued behind them and watched: the server ends every run,
/// finishes each recording and exits at once, not after its ten seconds of patience.
#[test]
fn stopping_the_server_ends_every_run_and_returns_when_that_is_done() {
    let server = Server::start_with(&["--no-rerun"]);
    let runtime = tokio::runtime::Runtime::new().unwrap();
    let body = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 100000000}});
    // More runs than the machine has cores: some wait in the queue.
    let cores = std::thread::available_parallelism().unwrap().get();
    let ids: Vec<String> = (0..cores + 2)
        .map(|_| runtime.block_on(server.create_run(&body)))
        .collect();
    std::thread::sleep(Duration::from_millis(500));
    let pause = json!({"action": "pause"});
    runtime.block_on(server.post_json(&format!("/api/runs/{}/control", ids[0]), &pause));
    let _viewer = runtime.block_on(server.socket(&format!("/api/runs/{}/ws", ids[1])));
    let asked = Instant::now();
    let data = server.terminate();
    let took = asked.elapsed();
    // Under the ten seconds the server would wait for a run that never ends.
    assert!(
        took < Duration::from_secs(8),
        "the server took {took:?} to stop"
    );
    for id in &ids {
        let (_, text) = decode(&data.path.join("recordings").join(format!("{id}.rrd")));
        assert!(
            text.contains("run stopped"),
            "{id}'s recording ends with its stop"
        );
    }
}

#[tokio::test]
async fn value_iteration_is_a_run_like_training_streamed_recorded_and_exported() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = json!({"env": "gridworld", "map": "maze", "algo": "value-iteration", "params": {"gamma": 0.9, "tolerance": 1e-8}});
    let id = server.create_run(&body).await;
    let events = server.events_until_over(&id).await;
    let hello = &events[0];
    let declared: Vec<&str> = hello["job"]["scalars"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        declared,
        ["bellman_residual", "start_value", "policy_changes"]
    );
    let metrics: Vec<&Value> = events.iter().filter(|e| e["type"] == "metrics").collect();
    let indices: Vec<u64> = metrics
        .iter()
        .map(|m| m["index"].as_u64().unwrap())
        .collect();
    assert_eq!(indices, (1..=metrics.len() as u64).collect::<Vec<_>>());
    let residuals: Vec<f64> = metrics
        .iter()
        .map(|m| m["scalars"]["bellman_residual"].as_f64().unwrap())
        .collect();
    assert!(*residuals.last().unwrap() < 1e-8);
    assert!(residuals.windows(2).all(|w| w[1] <= 0.9 * w[0] + 1e-15));
    // However late the viewer joined, it was shown the value map after the last sweep.
    let last_view = events
        .iter()
        .rfind(|e| e["type"] == "view" && e["name"] == "value_iteration/grid")
        .expect("the value map");
    assert_eq!(last_view["index"].as_u64(), Some(metrics.len() as u64));
    assert_eq!(last_view["view"]["kind"], "grid");

    // The value of the start after the last sweep is the optimum that training reports.
    let training = policylab_json_lines(&[
        "train",
        "--env",
        "gridworld",
        "--map",
        "maze",
        "--steps",
        "256",
        "--set",
        "gamma=0.9",
        "--json",
    ]);
    let optimal = training.last().unwrap()["summary"]["seeds"][0]["optimal_value"]
        .as_f64()
        .unwrap();
    let start_value = metrics.last().unwrap()["scalars"]["start_value"]
        .as_f64()
        .unwrap();
    assert!(
        (start_value - optimal).abs() < 1e-6,
        "{start_value} vs {optimal}"
    );

    // Recorded under the names the job declared, with no CartPole in it.
    let file = server.data.join("recordings").join(format!("{id}.rrd"));
    let deadline = Instant::now() + Duration::from_secs(30);
    let rows = loop {
        let (rows, text) = decode(&file);
        if text.contains("run finished") {
            break rows;
        }
        assert!(Instant::now() < deadline, "the recording was not finished");
        tokio::time::sleep(Duration::from_millis(50)).await;
    };
    assert_eq!(
        rows["/train/bellman_residual"],
        metrics.len() + 1,
        "{rows:?}"
    );
    assert_eq!(
        rows["/value_iteration/grid/value"],
        metrics.len(),
        "one value map per sweep"
    );
    assert!(!rows.keys().any(|k| k.contains("cartpole")), "{rows:?}");
    let listed: Value = server.get_json("/api/recordings").await;
    let entry = &listed["recordings"][0]["recording"];
    assert_eq!(entry["id"], json!(id));
    assert_eq!(entry["outcome"], "finished");
    assert_eq!(
        entry["steps"].as_u64(),
        Some(metrics.len() as u64),
        "sweeps, listed"
    );

    // The bundle's command line reruns it to the same CSV.
    let mut bundle = server.bundle(&[&id]).await;
    let command = bundle.text(&format!("{id}/command.txt"));
    let csv = bundle.text(&format!("{id}/metrics.csv"));
    assert!(csv.starts_with("update,sweeps,bellman_residual,start_value,policy_changes\n"));
    assert_eq!(csv.lines().count(), metrics.len() + 1);
    assert_eq!(rerun_csv(&command, "vi"), csv);
}

#[tokio::test]
async fn dagger_is_a_run_one_round_per_step_with_the_learner_on_the_map() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = json!({"env": "gridworld", "map": "small", "algo": "dagger", "params": {"rounds": 5, "labels_per_round": 12}, "seed": 4});
    let events = server.run_to_its_end(&body).await;
    let metrics: Vec<&Value> = events.iter().filter(|e| e["type"] == "metrics").collect();
    let sizes: Vec<f64> = metrics
        .iter()
        .map(|m| m["scalars"]["dataset_size"].as_f64().unwrap())
        .collect();
    assert_eq!(sizes, [12.0, 24.0, 36.0, 48.0, 60.0]);
    assert_eq!(
        metrics[0]["scalars"]["beta"], 1.0,
        "round 1 is behavioral cloning"
    );
    // The map shows the learner's policy with every labelled state highlighted.
    let view = events
        .iter()
        .rfind(|e| e["type"] == "view" && e["name"] == "dagger/grid")
        .expect("the learner on the map");
    let highlighted = view["view"]["highlighted"].as_array().unwrap();
    assert!(!highlighted.is_empty() && highlighted.len() <= 60);
    // The same run from the command line prints the same rounds.
    let lines = policylab_json_lines(&[
        "dagger",
        "--map",
        "small",
        "--rounds",
        "5",
        "--labels_per_round",
        "12",
        "--seed",
        "4",
        "--json",
    ]);
    let rounds = lines[0]["rounds"].as_array().unwrap();
    assert_eq!(rounds.len(), 5, "the command printed every round");
    assert_eq!(metrics.len(), rounds.len(), "a metric per round");
    for (metric, round) in metrics.iter().zip(rounds) {
        for name in ["learner_return", "bc_return", "disagreement"] {
            assert_eq!(metric["scalars"][name], round[name], "{name}");
        }
    }
}

#[tokio::test]
async fn behavioral_cloning_is_a_run_one_epoch_per_step_as_the_command_line_computes_it() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = json!({"env": "cartpole", "algo": "bc", "params": {"demonstrations": 2, "epochs": 12, "evaluation_episodes": 3}, "seed": 2});
    let events = server.run_to_its_end(&body).await;
    let metrics: Vec<&Value> = events.iter().filter(|e| e["type"] == "metrics").collect();
    let lines = policylab_json_lines(&[
        "bc",
        "--env",
        "cartpole",
        "--demonstrations",
        "2",
        "--epochs",
        "12",
        "--evaluation_episodes",
        "3",
        "--seed",
        "2",
        "--json",
    ]);
    let epochs = lines[0]["epochs"].as_array().unwrap();
    assert_eq!(metrics.len(), epochs.len());
    for (metric, epoch) in metrics.iter().zip(epochs) {
        assert_eq!(metric["scalars"]["train_loss"], epoch["train_loss"]);
        assert_eq!(
            metric["scalars"]["validation_accuracy"],
            epoch["validation_accuracy"]
        );
    }
    // The clone is measured once, when the fit ends.
    assert!(
        metrics[..metrics.len() - 1]
            .iter()
            .all(|m| m["scalars"]["clone_return"].is_null())
    );
    assert_eq!(
        metrics.last().unwrap()["scalars"]["clone_return"],
        lines[0]["clone_return"]
    );
}

#[tokio::test]
async fn a_gridworld_clone_shows_where_no_demonstration_went() {
    let server = Server::start_with(&["--no-rerun"]);
    // One demonstration, a slippery map and a strong prior: the clone wanders off the way.
    let map = "slip = 0.2\nS....\n.....\n....G\n";
    let body = json!({"env": "gridworld", "map_text": map, "algo": "bc", "params": {"demonstrations": 1, "prior": 1}, "seed": 1});
    let events = server.run_to_its_end(&body).await;
    let view = events
        .iter()
        .rfind(|e| e["type"] == "view" && e["name"] == "bc/grid")
        .expect("the clone on the map");
    let highlighted: Vec<u64> = view["view"]["highlighted"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_u64().unwrap())
        .collect();
    let scratch = common::scratch("bc-map");
    let map_file = scratch.path().join("map.txt");
    std::fs::write(&map_file, map).unwrap();
    let lines = policylab_json_lines(&[
        "bc",
        "--map",
        map_file.to_str().unwrap(),
        "--demonstrations",
        "1",
        "--prior",
        "1",
        "--seed",
        "1",
        "--json",
    ]);
    let uncovered: Vec<u64> = lines[0]["uncovered"]
        .as_array()
        .unwrap()
        .iter()
        .map(|u| u["state"].as_u64().unwrap())
        .collect();
    assert!(!uncovered.is_empty(), "{}", lines[0]);
    assert_eq!(highlighted, uncovered);
}

#[tokio::test]
async fn irl_is_a_run_one_iteration_per_step_as_the_command_line_computes_it() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = json!({"env": "gridworld", "map": "small", "algo": "irl", "features": "coords", "transfer_map": "two_goals", "params": {"horizon": 20, "episodes": 10}, "seed": 3});
    let events = server.run_to_its_end(&body).await;
    let metrics: Vec<&Value> = events.iter().filter(|e| e["type"] == "metrics").collect();
    let printed = policylab_json_lines(&[
        "irl",
        "--map",
        "small",
        "--features",
        "coords",
        "--horizon",
        "20",
        "--episodes",
        "10",
        "--seed",
        "3",
        "--transfer-map",
        "two_goals",
        "--json",
    ])
    .remove(0);
    assert_eq!(
        metrics.len() as u64,
        printed["iterations"].as_u64().unwrap()
    );
    let summary = &metrics.last().unwrap()["report"]["summary"];
    for field in [
        "weights",
        "reward_map",
        "expert_visitation",
        "learner_visitation",
        "transfer",
    ] {
        assert_eq!(summary[field], printed[field], "{field}");
    }
    assert!(
        summary["transfer"]["expert_return"].is_number(),
        "{summary}"
    );
    let history = printed["history"].as_array().unwrap();
    assert_eq!(
        history.len(),
        metrics.len(),
        "an iteration printed per metric"
    );
    for (metric, line) in metrics.iter().zip(history) {
        assert_eq!(metric["scalars"]["gradient_norm"], line["gradient_norm"]);
    }
    let reward = events
        .iter()
        .rfind(|e| e["type"] == "view" && e["name"] == "irl/reward")
        .expect("the recovered reward on the map");
    assert_eq!(reward["view"]["reward"].as_array().unwrap().len(), 20);
    // The bundle's command line reruns it to the same CSV.
    let id = events[0]["run"]["id"].as_str().unwrap().to_string();
    let mut bundle = server.bundle(&[&id]).await;
    let command = bundle.text(&format!("{id}/command.txt"));
    assert!(
        command.contains("--algo irl")
            && command.contains("--features coords")
            && command.contains("--transfer-map two_goals"),
        "{command}"
    );
    assert_eq!(
        rerun_csv(&command, "irl"),
        bundle.text(&format!("{id}/metrics.csv"))
    );
}

#[tokio::test]
async fn apprenticeship_is_a_run_one_projection_per_step_as_the_command_line_computes_it() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = json!({"env": "gridworld", "map": "station", "algo": "apprenticeship", "features": "coords,celltype", "params": {"horizon": 30, "max_iterations": 15}, "seed": 1});
    let events = server.run_to_its_end(&body).await;
    let metrics: Vec<&Value> = events.iter().filter(|e| e["type"] == "metrics").collect();
    let printed = policylab_json_lines(&[
        "apprenticeship",
        "--map",
        "station",
        "--features",
        "coords,celltype",
        "--horizon",
        "30",
        "--max_iterations",
        "15",
        "--seed",
        "1",
        "--json",
    ])
    .remove(0);
    let steps = printed["steps"].as_array().unwrap();
    assert_eq!(metrics.len(), steps.len());
    for (metric, step) in metrics.iter().zip(steps) {
        assert_eq!(metric["scalars"]["margin"], step["margin"]);
    }
    let summary = &metrics.last().unwrap()["report"]["summary"];
    for field in ["mixture", "mixture_features", "l1_gap", "mixture_return"] {
        assert_eq!(summary[field], printed[field], "{field}");
    }
    let map = events
        .iter()
        .rfind(|e| e["type"] == "view" && e["name"] == "apprenticeship/grid")
        .expect("the iteration's reward and policy on the map");
    assert_eq!(
        map["view"]["policy"].as_array().unwrap().len(),
        9 * 11,
        "every cell of station"
    );
    // The bundle's command line reruns it to the same CSV.
    let id = events[0]["run"]["id"].as_str().unwrap().to_string();
    let mut bundle = server.bundle(&[&id]).await;
    let command = bundle.text(&format!("{id}/command.txt"));
    assert!(
        command.contains("--algo apprenticeship") && command.contains("--features coords,celltype"),
        "{command}"
    );
    assert_eq!(
        rerun_csv(&command, "apprenticeship"),
        bundle.text(&format!("{id}/metrics.csv"))
    );
}

#[tokio::test]
async fn a_run_live_when_the_server_was_killed_is_marked_interrupted_at_the_next_start() {
    let scratch = common::scratch("interrupted");
    let data = scratch.path().join("data");
    let server = Server::start_in(&data);
    let body =
        json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 100_000_000}});
    let id = server.create_run(&body).await;
    let deadline = Instant::now() + Duration::from_secs(30);
    while server.get_json(&format!("/api/runs/{id}")).await["updates"].as_u64() < Some(2) {
        assert!(Instant::now() < deadline, "the run never trained");
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    // Kill it once part of the recording has reached the disk (the flush takes its time on a
    // busy machine, its thread at the training threads' low priority).
    let path = data.join("recordings").join(format!("{id}.rrd"));
    while decoded_messages(&path) == 0 {
        assert!(Instant::now() < deadline, "the recording never flushed");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    drop(server); // SIGKILL, mid-run
    let server = Server::start_in(&data);
    let listed = server.get_json("/api/recordings").await;
    let entry = listed["recordings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["recording"]["id"] == id)
        .unwrap_or_else(|| panic!("{listed}"));
    assert_eq!(entry["recording"]["outcome"], "interrupted", "{entry}");
    assert!(entry["recording"]["ended_at"].is_string(), "{entry}");
    assert!(
        entry["bytes"].as_u64().unwrap() > 0,
        "what was flushed is kept: {entry}"
    );
    // What was flushed before the kill decodes, up to where the file was cut.
    assert!(
        decoded_messages(&path) > 0,
        "nothing of {} decodes",
        path.display()
    );
}

/// How many data messages of a recording decode, up to where the file ends or is cut.
fn decoded_messages(path: &Path) -> usize {
    let Ok(file) = std::fs::File::open(path) else {
        return 0;
    };
    DecoderApp::decode_lazy(std::io::BufReader::new(file))
        .map_while(Result::ok)
        .filter(|m| matches!(m, LogMsg::ArrowMsg(..)))
        .count()
}

/// A run whose recording reaches the server's size limit goes on unrecorded, and its viewers
/// are told: the file stays near the limit while the run trains on.
#[tokio::test]
async fn a_recording_over_the_size_limit_stops_and_the_run_goes_on() {
    use futures_util::StreamExt;
    let server = Server::start_with(&["--no-rerun", "--max-recording-kb", "64"]);
    let body = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 100000000}});
    let id = server.create_run(&body).await;
    let mut socket = server.socket(&format!("/api/runs/{id}/ws")).await;
    let told = loop {
        let message = tokio::time::timeout(Duration::from_secs(60), socket.next())
            .await
            .expect("the limit is reached within a minute")
            .unwrap()
            .unwrap();
        let event: Value = serde_json::from_str(message.to_text().unwrap()).unwrap();
        if event["type"] == "error" {
            break event["message"].as_str().unwrap().to_string();
        }
    };
    assert!(
        told.contains("--max-recording-kb") && told.contains("goes on"),
        "{told}"
    );
    // About 640 KiB of recording for 500 updates of 256 steps, were it not capped.
    let deadline = Instant::now() + Duration::from_secs(60);
    while server.get_json(&format!("/api/runs/{id}")).await["updates"].as_u64() < Some(500) {
        assert!(Instant::now() < deadline, "the run stopped training");
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    let stop = json!({"action": "stop"});
    server
        .post_json(&format!("/api/runs/{id}/control"), &stop)
        .await;
    let data = server.terminate();
    let size = std::fs::metadata(data.path.join("recordings").join(format!("{id}.rrd")))
        .unwrap()
        .len();
    assert!(
        size < 4 * 64 * 1024,
        "the recording kept growing: {size} bytes"
    );
}

/// A recording as the viewer reads it: the archetypes each entity's data was logged with (in
/// the recording's store), and the views of its default layout (in the blueprint's store).
struct Decoded {
    archetypes: BTreeMap<String, BTreeSet<String>>,
    views: Vec<LayoutView>,
}

#[derive(Debug, Default, Clone)]
struct LayoutView {
    class: String,
    name: String,
    origin: String,
    contents: Vec<String>,
}

fn strings(chunk: &Chunk, component: &'static str) -> Vec<String> {
    chunk
        .iter_slices::<String>(component.into())
        .flatten()
        .map(|s| s.to_string())
        .collect()
}

fn decode_layout(path: &Path) -> Decoded {
    let file = std::io::BufReader::new(std::fs::File::open(path).expect("the recording exists"));
    let mut archetypes: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut views: BTreeMap<String, LayoutView> = BTreeMap::new();
    for message in DecoderApp::decode_lazy(file) {
        let LogMsg::ArrowMsg(store, arrow) = message.expect("the recording decodes to its end")
        else {
            continue;
        };
        let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
        let entity = chunk.entity_path().to_string();
        if store.kind() == StoreKind::Recording {
            let names = chunk
                .component_descriptors()
                .filter_map(|d| d.archetype.map(|a| a.short_name().to_string()));
            archetypes.entry(entity).or_default().extend(names);
            continue;
        }
        let Some(id) = entity.strip_prefix("/view/") else {
            continue;
        };
        let (id, contents) = match id.strip_suffix("/ViewContents") {
            Some(id) => (id, true),
            None => (id, false),
        };
        let view = views.entry(id.to_string()).or_default();
        if contents {
            view.contents.extend(strings(&chunk, "ViewContents:query"));
        } else {
            view.class
                .extend(strings(&chunk, "ViewBlueprint:class_identifier"));
            view.name
                .extend(strings(&chunk, "ViewBlueprint:display_name"));
            view.origin
                .extend(strings(&chunk, "ViewBlueprint:space_origin"));
        }
    }
    Decoded {
        archetypes,
        views: views.into_values().collect(),
    }
}

/// Whether a view's query expression (`/a/b`, `+ /a/**`, `$origin/**`) takes `entity`.
fn takes(expression: &str, origin: &str, entity: &str) -> bool {
    let path = expression
        .trim_start_matches("+ ")
        .replace("$origin", origin);
    match path.strip_suffix("/**") {
        Some(root) => entity == root || entity.starts_with(&format!("{root}/")) || root.is_empty(),
        None => entity == path,
    }
}

/// The archetypes each kind of view draws.
fn drawn_by(class: &str) -> &'static [&'static str] {
    match class {
        "2D" => &["Image", "Points2D", "Arrows2D", "Boxes2D", "LineStrips2D"],
        "TimeSeries" => &["Scalars"],
        "TextLog" => &["TextLog"],
        other => panic!("a view of a kind no lab lays out: {other}"),
    }
}

/// Parameters that make each run kind quick on `env`; a new kind fails here until it has its
/// own.
fn quick_params(kind: &str, env: &str) -> Value {
    match (kind, env) {
        ("vpg" | "ppo-clip" | "ppo-kl" | "trpo", _) => json!({"total_steps": 2048}),
        ("value-iteration", _) | ("bc", "gridworld") => json!({}),
        ("bc", _) => json!({"epochs": 3}),
        ("dagger", _) => json!({"rounds": 2}),
        ("irl" | "apprenticeship", _) => json!({"max_iterations": 3}),
        ("gail", _) => json!({"total_steps": 2048}),
        (other, _) => panic!("no quick parameters for the run kind {other}"),
    }
}

/// A recording's default layout: every panel holds data of a kind it draws at the last step,
/// every entity a panel names (a series, a map's layer) was logged with such data, and every
/// map image is in a panel.
fn assert_every_panel_drawn(
    run: &str,
    archetypes: &BTreeMap<String, BTreeSet<String>>,
    views: &[LayoutView],
) {
    assert!(!views.is_empty(), "{run}: no layout");
    for view in views {
        let drawn = drawn_by(&view.class);
        let draws = |entity: &str| {
            archetypes
                .get(entity)
                .is_some_and(|kinds| kinds.iter().any(|k| drawn.contains(&k.as_str())))
        };
        let taken: Vec<&String> = archetypes
            .keys()
            .filter(|e| view.contents.iter().any(|q| takes(q, &view.origin, e)))
            .collect();
        assert!(
            taken.iter().any(|e| draws(e)),
            "{run}: the panel {:?} ({}) draws nothing: it takes {taken:?}",
            view.name,
            view.class
        );
        // Every series a chart names, every layer a map panel names, holds what it draws.
        for named in view.contents.iter().filter(|q| !q.contains("**")) {
            let entity = named.trim_start_matches("+ ");
            assert!(
                draws(entity),
                "{run}: the panel {:?} names {entity}, which holds nothing it draws: {:?}",
                view.name,
                archetypes.get(entity)
            );
        }
    }
    for image in archetypes.keys().filter(|e| e.ends_with("/image")) {
        assert!(
            views
                .iter()
                .any(|v| v.class == "2D" && v.contents.iter().any(|q| takes(q, &v.origin, image))),
            "{run}: {image} is in no panel"
        );
    }
}

/// For each kind of run the registry declares, on each environment it runs on, every panel of
/// its recording's default layout is drawn (`assert_every_panel_drawn`).
#[tokio::test]
async fn every_panel_of_every_runs_recording_is_drawn() {
    let server = Server::start_with(&["--no-rerun"]);
    let mut runs = Vec::new();
    for kind in policylab::runs::registry::run_kinds() {
        let envs: &[&str] = if kind.on_cartpole {
            &["gridworld", "cartpole"]
        } else {
            &["gridworld"]
        };
        for env in envs {
            let body = json!({"env": env, "algo": kind.name, "params": quick_params(kind.name, env), "seed": 1});
            let id = server.create_run(&body).await;
            server.events_until_over(&id).await;
            runs.push((format!("{} on {env}", kind.name), id));
        }
    }
    // Inverse RL's reward taken to a changed map, drawn on that map.
    let body = json!({"env": "gridworld", "map": "small", "algo": "irl", "transfer_map": "two_goals", "params": {"max_iterations": 3}});
    let id = server.create_run(&body).await;
    server.events_until_over(&id).await;
    runs.push(("irl taken to two_goals".to_string(), id));
    let data = server.terminate();
    let recordings = data.path.join("recordings");
    for (run, id) in runs {
        let Decoded { archetypes, views } = decode_layout(&recordings.join(format!("{id}.rrd")));
        assert_every_panel_drawn(&run, &archetypes, &views);
        if run.ends_with("two_goals") {
            assert!(
                archetypes.contains_key("/irl/transfer/reward/image"),
                "{run}: {archetypes:?}"
            );
        }
        if run.ends_with("cartpole") {
            assert!(
                !archetypes.keys().any(|e| e.ends_with("/map")),
                "{run}: a map on CartPole"
            );
        }
    }
}

/// Rows of `entity` in the recording as far as it is written, waiting (up to 20 s) for `rows`.
async fn rows_reach(path: &Path, entity: &str, rows: usize) -> BTreeMap<String, usize> {
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        let written = std::fs::File::open(path).map(|file| {
            let mut counted = BTreeMap::new();
            for message in
                DecoderApp::decode_lazy(std::io::BufReader::new(file)).map_while(Result::ok)
            {
                if let LogMsg::ArrowMsg(_, arrow) = message {
                    let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
                    *counted.entry(chunk.entity_path().to_string()).or_default() +=
                        chunk.num_rows();
                }
            }
            counted
        });
        if let Ok(counted) = written
            && counted.get(entity) >= Some(&rows)
        {
            return counted;
        }
        assert!(
            Instant::now() < deadline,
            "{entity} never reached {rows} rows in {}",
            path.display()
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// A student's DAgger session is recorded round by round while it goes on, the learner and the
/// labelled states on the map with each round, and listed as live until its last round.
#[tokio::test]
async fn a_students_dagger_session_streams_a_step_per_round_as_it_ends() {
    let server = Server::start_with(&["--no-rerun"]);
    let file = policylab_json_lines(&["demonstrate", "--map", "station", "--demonstrations", "1"])
        .remove(0);
    let (_, saved) = server.post("/api/demonstrations", file).await;
    let body = json!({"demonstrations": saved["saved"], "params": {"rounds": 3, "labels_per_round": 4}, "seed": 2});
    let (status, session) = server.post("/api/dagger", body).await;
    assert_eq!(status, 200, "{session}");
    let id = session["id"].as_i64().unwrap();
    let path = server
        .data
        .join("recordings")
        .join(format!("dagger-session-{id}.rrd"));
    let listed = |recordings: Value| {
        recordings["recordings"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["recording"]["id"] == format!("dagger-session-{id}"))
            .cloned()
    };
    let live = listed(server.get_json("/api/recordings").await).expect("listed from round 1");
    assert!(live["recording"]["outcome"].is_null(), "{live}");
    // One static row of series style, then a row per finished round.
    let rows = rows_reach(&path, "/train/learner_return", 2).await;
    for entity in [
        "/dagger/grid/policy",
        "/dagger/grid/labelled",
        "/dagger/grid/map",
    ] {
        assert!(rows.contains_key(entity), "{entity}: {rows:?}");
    }
    for round in 2..=3u64 {
        for position in 0..4u64 {
            let body = json!({"round": round, "position": position, "action": position % 4});
            let (status, answer) = server.post(&format!("/api/dagger/{id}/labels"), body).await;
            assert_eq!(status, 200, "{answer}");
        }
        rows_reach(&path, "/train/learner_return", round as usize + 1).await;
        rows_reach(&path, "/dagger/grid/labelled", round as usize).await;
    }
    let done = listed(server.get_json("/api/recordings").await).unwrap();
    assert_eq!(done["recording"]["outcome"], "finished", "{done}");
    assert_eq!(done["recording"]["steps"], 3, "{done}");
}

/// The values a series was logged with, in the order they were logged.
fn series(path: &Path, entity: &str) -> Vec<f64> {
    let file = std::io::BufReader::new(std::fs::File::open(path).expect("the recording exists"));
    let mut values = Vec::new();
    for message in DecoderApp::decode_lazy(file) {
        if let LogMsg::ArrowMsg(_, arrow) = message.expect("the recording decodes to its end") {
            let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
            if chunk.entity_path().to_string() == entity {
                values.extend(chunk.iter_slices::<f64>("Scalars:scalars".into()).flatten());
            }
        }
    }
    values
}

/// "record this" on an exact lab's page: each lab whose answers are recorded has every panel
/// of its recording drawn, the surrogate's series are its answer's numbers along alpha (in
/// tenths) with pi_alpha on the map at each, and a lab that is not recorded is refused by name.
#[tokio::test]
async fn an_exact_labs_answer_is_recorded_with_its_curves_as_series_and_its_maps() {
    use policylab::runs::exact_recording::is_recorded;
    use policylab::runs::registry::{LABS, Page};
    let server = Server::start_with(&["--no-rerun"]);
    let mut recorded = Vec::new();
    for lab in LABS.iter().filter_map(|spec| match spec.page {
        Page::Exact(lab) | Page::Gae(lab) => Some(lab),
        _ => None,
    }) {
        let path = format!("/api/recordings/exact/{}", lab.name());
        let (status, answer) = server.post(&path, json!({"seed": 1})).await;
        if !is_recorded(lab) {
            assert_eq!(
                (status, answer["field"].as_str()),
                (400, Some("lab")),
                "{answer}"
            );
            continue;
        }
        assert_eq!(status, 200, "{}: {answer}", lab.name());
        let id = answer["recording"]["id"].as_str().unwrap().to_string();
        recorded.push((lab.name(), id));
    }
    let names: Vec<&str> = recorded.iter().map(|(name, _)| *name).collect();
    assert_eq!(names, ["is", "surrogate", "compounding", "apprenticeship"]);
    let (_, surrogate) = server
        .post("/api/theory/surrogate", json!({"seed": 1}))
        .await;
    let data = server.terminate();
    let recordings = data.path.join("recordings");
    for (lab, id) in &recorded {
        let Decoded { archetypes, views } = decode_layout(&recordings.join(format!("{id}.rrd")));
        assert_every_panel_drawn(lab, &archetypes, &views);
    }
    let path = recordings.join(format!("{}.rrd", recorded[1].1));
    let candidates = surrogate["candidates"].as_array().unwrap();
    for name in ["improvement", "surrogate", "bound", "mean_kl"] {
        let answered: Vec<f64> = candidates
            .iter()
            .map(|c| c[name].as_f64().unwrap())
            .collect();
        assert_eq!(series(&path, &format!("/train/{name}")), answered, "{name}");
    }
    let rows = decode(&path).0;
    assert_eq!(
        rows["/surrogate/grid/policy"],
        candidates.len(),
        "pi_alpha at every alpha"
    );
}
