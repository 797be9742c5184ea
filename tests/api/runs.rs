//! Runs over HTTP and their socket: a bad request names its field, viewers see every metric, controls apply between steps, a bundle reruns.

use super::*;

#[tokio::test]
async fn bad_run_requests_name_the_field_the_value_and_what_is_allowed() {
    let server = Server::start();
    let cases = [
        (
            json!({"env": "cartpole", "algo": "ppo-clip", "params": {"clip_eps": 3}}),
            "params.clip_eps",
            "0 to 1",
        ),
        (
            json!({"env": "cartpole", "algo": "ppo-clip", "params": {"clip": 0.1}}),
            "params.clip",
            "clip_eps",
        ),
        (
            json!({"env": "mujoco", "algo": "ppo-clip"}),
            "env",
            "cartpole, gridworld",
        ),
        (
            json!({"env": "cartpole", "algo": "sac"}),
            "algo",
            "vpg, ppo-clip, ppo-kl, trpo",
        ),
        (
            json!({"env": "gridworld", "algo": "trpo", "map": "moon"}),
            "map",
            "small, cliff, maze, two_goals",
        ),
        (
            json!({"env": "gridworld", "algo": "trpo", "map_text": "S.?"}),
            "map_text",
            "a map",
        ),
        (json!({"env": "cartpole"}), "body", "JSON"),
    ];
    for (body, field, allowed) in cases {
        let (status, error) = server.post("/api/runs", body.clone()).await;
        assert_eq!(status, 400, "{body}");
        assert_eq!(error["field"], field, "{body}: {error}");
        assert!(
            error["allowed"].as_str().unwrap().contains(allowed),
            "{body}: {error}"
        );
    }
    assert_eq!(server.get("/api/runs/run-404").await.0, 404);
    assert_eq!(
        server
            .post("/api/runs/run-404/control", json!({"action": "pause"}))
            .await
            .0,
        404
    );
    let (status, schema) = server.get("/api/schema/ppo-kl").await;
    assert_eq!(status, 200);
    assert!(
        schema["params"]
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["name"] == "d_targ")
    );
}

#[tokio::test]
async fn a_viewer_sees_metrics_frames_and_its_parameter_change() {
    let server = Server::start();
    let (status, run) = server.post("/api/runs", json!({"env": "cartpole", "algo": "ppo-clip", "seed": 2, "params": {"total_steps": 400000}})).await;
    assert_eq!(status, 201, "{run}");
    let id = run["id"].as_str().unwrap().to_string();
    let mut socket = server.socket(&format!("/api/runs/{id}/ws")).await;
    assert_eq!(
        next_of_type(&mut socket, "hello").await["run"]["id"],
        id.as_str()
    );
    let first = next_of_type(&mut socket, "metrics").await;
    assert!(first["report"]["env_steps"].as_u64().unwrap() > 0);
    let frame = next_of_type(&mut socket, "frame").await;
    assert_eq!(frame["state"].as_array().unwrap().len(), 4);

    // A malformed message gets an error and the connection stays up.
    socket
        .send(Message::Text("{not json".into()))
        .await
        .unwrap();
    assert!(
        next_of_type(&mut socket, "error").await["message"]
            .as_str()
            .unwrap()
            .contains("not a control message")
    );
    send(
        &mut socket,
        json!({"action": "set", "name": "clip_eps", "value": 7}),
    )
    .await;
    assert!(
        next_of_type(&mut socket, "error").await["allowed"]
            .as_str()
            .unwrap()
            .contains("0 to 1")
    );

    send(
        &mut socket,
        json!({"action": "set", "name": "clip_eps", "value": 0.33}),
    )
    .await;
    assert_eq!(next_of_type(&mut socket, "ack").await["action"], "set");
    let change = next_of_type(&mut socket, "param").await;
    assert_eq!(
        (change["name"].as_str(), change["value"].as_f64()),
        (Some("clip_eps"), Some(0.33))
    );
    let after = next_of_type(&mut socket, "metrics").await;
    assert_eq!(
        after["report"]["clip_eps"], 0.33,
        "the next update uses the new clip range"
    );

    let (_, summary) = server.get(&format!("/api/runs/{id}")).await;
    assert_eq!(summary["params"]["clip_eps"], 0.33);
    assert_eq!(summary["changes"][0]["name"], "clip_eps");
    server.stop_run(&id).await;
    assert_eq!(next_of_type(&mut socket, "state").await["state"], "stopped");
    let (status, _) = server
        .post(
            &format!("/api/runs/{id}/control"),
            json!({"action": "pause"}),
        )
        .await;
    assert_eq!(status, 400, "a stopped run takes no more controls");
}

#[tokio::test]
async fn pause_and_single_step_advance_exactly_one_update() {
    let server = Server::start();
    let (_, run) = server.post("/api/runs", json!({"env": "gridworld", "map": "small", "algo": "trpo", "params": {"total_steps": 10000000}})).await;
    let id = run["id"].as_str().unwrap().to_string();
    let control_path = format!("/api/runs/{id}/control");
    let control = |action: &'static str| server.post(&control_path, json!({ "action": action }));
    assert_eq!(control("pause").await.0, 200);
    tokio::time::sleep(Duration::from_millis(400)).await;
    let paused_at = server.get(&format!("/api/runs/{id}")).await.1["updates"]
        .as_u64()
        .unwrap();
    tokio::time::sleep(Duration::from_millis(400)).await;
    assert_eq!(
        server.get(&format!("/api/runs/{id}")).await.1["updates"]
            .as_u64()
            .unwrap(),
        paused_at,
        "paused means no updates"
    );
    assert_eq!(control("step").await.0, 200);
    let deadline = Instant::now() + Duration::from_secs(10);
    while server.get(&format!("/api/runs/{id}")).await.1["updates"]
        .as_u64()
        .unwrap()
        == paused_at
    {
        assert!(Instant::now() < deadline, "the single step never happened");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    tokio::time::sleep(Duration::from_millis(400)).await;
    assert_eq!(
        server.get(&format!("/api/runs/{id}")).await.1["updates"]
            .as_u64()
            .unwrap(),
        paused_at + 1
    );
    let deleted = server
        .client()
        .delete(server.url(&format!("/api/runs/{id}")))
        .send()
        .await
        .unwrap();
    assert_eq!(deleted.status().as_u16(), 204);
    assert_eq!(server.get(&format!("/api/runs/{id}")).await.0, 404);
}

#[tokio::test]
async fn a_bundle_reruns_from_its_command_line_with_the_same_metrics() {
    let server = Server::start();
    let body = json!({"env": "cartpole", "algo": "ppo-clip", "seed": 5, "params": {"total_steps": 6144, "clip_eps": 0.15}});
    let (_, run) = server.post("/api/runs", body).await;
    let id = run["id"].as_str().unwrap().to_string();
    // A live change at whatever update the run has reached: the bundle must record where.
    server
        .post(
            &format!("/api/runs/{id}/control"),
            json!({"action": "set", "name": "clip_eps", "value": 0.3}),
        )
        .await;
    let deadline = Instant::now() + Duration::from_secs(30);
    while server.get(&format!("/api/runs/{id}")).await.1["state"] != "finished" {
        assert!(Instant::now() < deadline, "the run did not finish");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let response = server
        .client()
        .post(server.url("/api/bundle"))
        .json(&json!({"runs": [id], "charts_png": "data:image/png;base64,iVBORw0KGgo="}))
        .send()
        .await
        .unwrap();
    assert_eq!(response.status().as_u16(), 200);
    let mut bundle = common::Bundle::new(response.bytes().await.unwrap().to_vec());
    let command = bundle.text(&format!("{id}/command.txt"));
    let metrics = bundle.text(&format!("{id}/metrics.csv"));
    assert!(
        command.contains("--set clip_eps=0.15") && command.contains(":clip_eps=0.3"),
        "{command}"
    );
    assert_eq!(metrics.lines().count(), 1 + 24, "a header and 24 updates");
    assert!(bundle.has("charts.png") && bundle.has("README.txt"));

    let scratch = common::scratch("rerun");
    let out = scratch.path().join("out");
    let mut args: Vec<String> = command
        .split_whitespace()
        .skip(1)
        .map(String::from)
        .collect();
    args.extend(["--out".into(), out.to_str().unwrap().into()]);
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args(&args)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let rerun = std::fs::read_to_string(out.join("metrics_seed5.csv")).unwrap();
    assert_eq!(
        rerun, metrics,
        "the command line reproduces the lab's run exactly"
    );

    let (status, error) = server
        .post("/api/bundle", json!({"runs": ["run-999"]}))
        .await;
    assert_eq!(
        (status, error["error"].as_str()),
        (404, Some("no run 'run-999'"))
    );
}

#[tokio::test]
async fn values_that_cannot_converge_fail_the_run_with_the_reason() {
    let server = Server::start_with(&["--no-rerun"]);
    let map = "step_reward = -1\nS.#G\n";
    let body = json!({"env": "gridworld", "map_text": map, "algo": "value-iteration", "params": {"gamma": 1, "max_sweeps": 100}});
    let (status, run) = server.post("/api/runs", body).await;
    assert_eq!(status, 201, "{run}");
    let path = format!("/api/runs/{}", run["id"].as_str().unwrap());
    let deadline = Instant::now() + Duration::from_secs(30);
    let ended = loop {
        let (_, now) = server.get(&path).await;
        if now["state"] != "running" && now["state"] != "queued" {
            break now;
        }
        assert!(Instant::now() < deadline, "the run did not end");
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    assert_eq!(ended["state"], "failed");
    let message = ended["message"].as_str().unwrap();
    assert!(
        message.contains("did not converge in 100 sweeps"),
        "{message}"
    );
    assert_eq!(
        ended["updates"], 99,
        "the sweeps before the failing one were published"
    );
}

/// With one worker: a queued run says how many start before it, turns going round the
/// sessions; a paused run gives the worker back, so the runs queued behind it train and
/// finish; resumed, the paused run goes on from where it stopped.
#[tokio::test]
async fn a_paused_run_gives_its_worker_to_the_next_in_the_queue() {
    let server = Server::start_with(&["--no-rerun", "--max-concurrent-runs", "1"]);
    let long = long_run();
    let first = server.create_run(&long).await;
    wait_until(&server, &first, "running", |r| r["state"] == "running").await;
    let (_, second) = server
        .post(
            "/api/runs",
            json!({"env": "gridworld", "map": "small", "algo": "value-iteration"}),
        )
        .await;
    let (_, third) = server
        .post(
            "/api/runs",
            json!({"env": "gridworld", "map": "small", "algo": "value-iteration"}),
        )
        .await;
    assert_eq!(
        (second["state"].as_str(), second["queue_position"].as_u64()),
        (Some("queued"), Some(0)),
        "{second}"
    );
    assert_eq!(third["queue_position"], 1, "{third}");
    // Another session's run does not wait behind all of this one's: turns go round.
    let other = common::client_of(&policylab::random_id());
    let theirs = other
        .post(server.url("/api/runs"))
        .json(&json!({"env": "gridworld", "map": "small", "algo": "value-iteration"}))
        .send()
        .await
        .unwrap();
    let theirs: Value = theirs.json().await.unwrap();
    assert_eq!(theirs["queue_position"], 1, "{theirs}");
    let (_, third) = server
        .get(&format!("/api/runs/{}", third["id"].as_str().unwrap()))
        .await;
    assert_eq!(
        third["queue_position"], 2,
        "behind the other session's: {third}"
    );
    let (status, _) = server
        .post(
            &format!("/api/runs/{first}/control"),
            json!({"action": "pause"}),
        )
        .await;
    assert_eq!(status, 200);
    let paused = wait_until(&server, &first, "paused", |r| r["state"] == "paused").await;
    for queued in [&second, &third] {
        let id = queued["id"].as_str().unwrap();
        wait_until(&server, id, "finished", |r| r["state"] == "finished").await;
    }
    let (_, still) = server.get(&format!("/api/runs/{first}")).await;
    assert_eq!(
        still["updates"], paused["updates"],
        "a parked run does not train"
    );
    let (status, _) = server
        .post(
            &format!("/api/runs/{first}/control"),
            json!({"action": "resume"}),
        )
        .await;
    assert_eq!(status, 200);
    let at_pause = paused["updates"].as_u64().unwrap();
    wait_until(&server, &first, "training again", |r| {
        r["state"] == "running" && r["updates"].as_u64().unwrap() > at_pause
    })
    .await;
    server.stop_run(&first).await;
}

/// Stable-Baselines3's names for the PPO parameters start a run as the parameters they mean, a
/// live change under one is logged under the parameter's own name, and a parameter given under
/// two of its names is refused, naming both.
#[tokio::test]
async fn a_run_takes_stable_baselines3_parameter_names() {
    let server = Server::start();
    let sb3 = json!({"n_steps": 64, "batch_size": 128, "n_epochs": 4, "clip_range": 0.1, "ent_coef": 0.01, "total_steps": 4000000});
    let (status, run) = server
        .post(
            "/api/runs",
            json!({"env": "cartpole", "algo": "ppo-clip", "params": sb3}),
        )
        .await;
    assert_eq!(status, 201, "{run}");
    let id = run["id"].as_str().unwrap().to_string();
    let (_, summary) = server.get(&format!("/api/runs/{id}")).await;
    let params = &summary["params"];
    assert_eq!(
        [
            &params["num_steps"],
            &params["minibatch_size"],
            &params["epochs"],
            &params["clip_eps"],
            &params["ent_coef"]
        ],
        [
            &json!(64.0),
            &json!(128.0),
            &json!(4.0),
            &json!(0.1),
            &json!(0.01)
        ],
        "{params}"
    );
    assert!(params.get("n_steps").is_none(), "{params}");
    let (status, reply) = server
        .post(
            &format!("/api/runs/{id}/control"),
            json!({"action": "set", "name": "clip_range", "value": 0.3}),
        )
        .await;
    assert!((200..300).contains(&status), "{reply}");
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(30);
    let changes = loop {
        let (_, summary) = server.get(&format!("/api/runs/{id}")).await;
        if !summary["changes"].as_array().unwrap().is_empty() {
            break summary["changes"].clone();
        }
        assert!(
            std::time::Instant::now() < deadline,
            "the change never applied: {summary}"
        );
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    };
    assert_eq!(changes[0]["name"], "clip_eps", "{changes}");
    server.stop_run(&id).await;

    let twice =
        json!({"env": "cartpole", "algo": "ppo-clip", "params": {"n_steps": 64, "num_steps": 32}});
    let (status, error) = server.post("/api/runs", twice).await;
    assert_eq!(status, 400, "{error}");
    let said = error["error"].as_str().unwrap();
    assert!(
        said.contains("n_steps") && said.contains("num_steps"),
        "{error}"
    );
}
