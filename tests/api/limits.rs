//! The server's limits: budgets, sizes, caps, time and rate, each refusal naming its limit.

use super::*;

#[tokio::test]
async fn a_request_beyond_the_budget_is_refused_naming_the_parameters_and_the_limit() {
    let server = Server::start_with(&["--no-rerun"]);
    // 256 x 4096 samples through 1024-wide networks: terabytes of activations.
    let huge = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"num_envs": 256, "num_steps": 4096, "hidden_size": 1024}});
    let (status, error) = server.post("/api/runs", huge).await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("params")),
        "{error}"
    );
    let message = error["error"].as_str().unwrap();
    assert!(
        message.contains("num_envs x num_steps x hidden_size") && message.contains("134217728"),
        "{message}"
    );
    // Each factor alone in range, and the product under the limit, is fine.
    let fine = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"num_envs": 64, "num_steps": 512, "hidden_size": 256, "total_steps": 1}});
    let (status, created) = server.post("/api/runs", fine).await;
    assert_eq!(status, 201, "{created}");
    // A 40 x 40 room: 1600 states, over the 1024 the exact models allow, wherever a map goes.
    let room = format!(
        "S{}\n{}",
        ".".repeat(39),
        (1..40)
            .map(|_| ".".repeat(40))
            .collect::<Vec<_>>()
            .join("\n")
    );
    let run = json!({"env": "gridworld", "map_text": room, "algo": "trpo"});
    let (status, error) = server.post("/api/runs", run).await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("map_text")),
        "{error}"
    );
    assert!(
        error["error"].as_str().unwrap().contains("1600 cells"),
        "{error}"
    );
    let (status, error) = server
        .post("/api/theory/surrogate", json!({"map_text": room}))
        .await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("map_text")),
        "{error}"
    );
    let (status, error) = server
        .put("/api/maps/big-room", json!({"text": room}))
        .await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("text")),
        "{error}"
    );
    let long = format!("S.G\n{}", "// padding\n".repeat(7000));
    let (status, error) = server.put("/api/maps/long", json!({"text": long})).await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("text")),
        "{error}"
    );
    assert!(
        error["error"].as_str().unwrap().contains("65536"),
        "{error}"
    );
}

#[tokio::test]
async fn a_socket_message_over_the_limit_closes_that_socket_only() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = long_run();
    let id = server.create_run(&body).await;
    let mut flooding = server.socket(&format!("/api/runs/{id}/ws")).await;
    let huge =
        json!({"action": "set", "name": "clip_eps", "value": 0.1, "padding": "x".repeat(100_000)});
    let _ = flooding.send(Message::Text(huge.to_string().into())).await;
    let closed = tokio::time::timeout(Duration::from_secs(10), async {
        loop {
            match flooding.next().await {
                None | Some(Err(_)) | Some(Ok(Message::Close(_))) => return true,
                Some(Ok(_)) => continue,
            }
        }
    })
    .await;
    assert_eq!(closed, Ok(true), "a 100 kB message closes the socket");
    // The run and the server go on: another viewer steers it as usual.
    let mut viewer = server.socket(&format!("/api/runs/{id}/ws")).await;
    send(&mut viewer, json!({"action": "stop"})).await;
    let state = next_of_type(&mut viewer, "state").await;
    let deadline = Instant::now() + Duration::from_secs(20);
    let mut latest = state;
    while latest["state"] != "stopped" {
        assert!(Instant::now() < deadline, "{latest}");
        latest = next_of_type(&mut viewer, "state").await;
    }
}

/// One session may have so many runs going; the next is refused with the limit's name, while
/// another session still starts its own, and a stopped run makes room.
#[tokio::test]
async fn a_session_at_its_cap_is_refused_a_run_and_told_which_limit() {
    let server = Server::start_with(&["--no-rerun", "--max-runs-per-session", "2"]);
    let long = long_run();
    let first = server.create_run(&long).await;
    server.create_run(&long).await;
    let (status, refused) = server.post("/api/runs", long.clone()).await;
    assert_eq!(status, 429, "{refused}");
    assert!(
        refused["error"]
            .as_str()
            .unwrap()
            .contains("--max-runs-per-session"),
        "{refused}"
    );
    let other = common::client_of(&policylab::random_id());
    let theirs = other
        .post(server.url("/api/runs"))
        .json(&long)
        .send()
        .await
        .unwrap();
    assert_eq!(theirs.status(), 201, "another session has its own cap");
    server.stop_run(&first).await;
    wait_until(&server, &first, "stopped", |r| r["state"] == "stopped").await;
    let (status, _) = server.post("/api/runs", long).await;
    assert_eq!(status, 201, "a stopped run makes room");
}

/// A run that has trained for the server's limit is stopped, and says so.
#[tokio::test]
async fn a_run_over_the_training_time_limit_is_stopped_saying_which_limit() {
    let server = Server::start_with(&["--no-rerun", "--max-run-seconds", "1"]);
    let long = long_run();
    let id = server.create_run(&long).await;
    let run = wait_until(&server, &id, "stopped", |r| r["state"] == "stopped").await;
    assert!(run["updates"].as_u64().unwrap() > 0, "{run}");
    let message = run["message"].as_str().unwrap_or_default();
    assert!(
        message.contains("1 s of training") && message.contains("--max-run-seconds"),
        "{run}"
    );
}

/// A body over the server's size limit is refused before it is read, naming the limit; one
/// under it is served as always.
#[tokio::test]
async fn a_request_body_over_the_size_limit_is_refused_naming_the_limit() {
    let server = Server::start_with(&["--no-rerun", "--max-request-kb", "1"]);
    let padding = "x".repeat(2048);
    let (status, refused) = server
        .post(
            "/api/demonstrations",
            json!({"env": "cartpole", "padding": padding}),
        )
        .await;
    assert_eq!(status, 413, "{refused}");
    let message = refused["error"].as_str().unwrap();
    assert!(
        message.contains("1 KiB") && message.contains("--max-request-kb"),
        "{message}"
    );
    let (status, created) = server
        .post(
            "/api/runs",
            json!({"env": "gridworld", "map": "small", "algo": "value-iteration"}),
        )
        .await;
    assert_eq!(status, 201, "{created}");
}

/// A run over for longer than the server keeps runs leaves memory: asked for, it is gone, and
/// its recording is still listed.
#[tokio::test]
async fn a_run_over_for_a_while_leaves_memory_and_its_recording_stays_listed() {
    let server = Server::start_with(&["--no-rerun", "--forget-runs-after-seconds", "1"]);
    let quick = json!({"env": "gridworld", "map": "small", "algo": "value-iteration"});
    let events = server.run_to_its_end(&quick).await;
    let id = events[0]["run"]["id"].as_str().unwrap().to_string();
    let (status, _) = server.get(&format!("/api/runs/{id}")).await;
    assert_eq!(status, 200, "just over, it is still there");
    tokio::time::sleep(Duration::from_millis(1500)).await;
    // Runs are forgotten when another starts.
    server.create_run(&quick).await;
    let (status, _) = server.get(&format!("/api/runs/{id}")).await;
    assert_eq!(status, 404);
    let (_, listed) = server.get("/api/recordings").await;
    let recordings = listed["recordings"].as_array().unwrap();
    assert!(
        recordings
            .iter()
            .any(|r| r["recording"]["id"] == json!(id) && r["recording"]["outcome"] == "finished"),
        "{listed}"
    );
}

/// A run takes so many live changes, then refuses more, saying so.
#[tokio::test]
async fn a_run_refuses_live_changes_past_its_limit() {
    let server = Server::start_with(&["--no-rerun"]);
    let long = long_run();
    let id = server.create_run(&long).await;
    let path = format!("/api/runs/{id}/control");
    let change = json!({"action": "set", "name": "clip_eps", "value": 0.25});
    let limit = 1000;
    for _ in 0..limit {
        let (status, answer) = server.post(&path, change.clone()).await;
        assert_eq!(status, 200, "{answer}");
    }
    wait_until(&server, &id, "changed 1000 times", |r| {
        r["changes"].as_array().unwrap().len() == limit
    })
    .await;
    let (status, refused) = server.post(&path, change).await;
    assert_eq!(status, 400, "{refused}");
    assert!(
        refused["error"]
            .as_str()
            .unwrap()
            .contains("1000 live changes"),
        "{refused}"
    );
    let (status, _) = server.post(&path, json!({"action": "stop"})).await;
    assert_eq!(status, 200);
}

/// A session that sends more than its ration is told to slow down, naming the setting; other
/// sessions, and pages, are served as always.
#[tokio::test]
async fn a_session_over_its_request_rate_is_told_to_slow_down() {
    let server = Server::start_with(&["--no-rerun", "--max-requests-per-second", "2"]);
    // A burst of ten times the rate is served.
    for _ in 0..20 {
        let (status, _) = server.get("/api/runs").await;
        assert_eq!(status, 200);
    }
    let (status, refused) = server.get("/api/runs").await;
    assert_eq!(status, 429, "{refused}");
    assert!(
        refused["error"]
            .as_str()
            .unwrap()
            .contains("--max-requests-per-second"),
        "{refused}"
    );
    let page = server
        .client()
        .get(server.url("/lab/ppo"))
        .send()
        .await
        .unwrap();
    assert_eq!(page.status(), 200, "pages are not rationed");
    let other = common::client_of(&policylab::random_id());
    let theirs = other.get(server.url("/api/runs")).send().await.unwrap();
    assert_eq!(theirs.status(), 200, "another session has its own ration");
    tokio::time::sleep(Duration::from_millis(600)).await;
    let (status, _) = server.get("/api/runs").await;
    assert_eq!(status, 200, "the ration refills");
    // Without a cookie every request would start a fresh session: such requests share the
    // ration of their address instead.
    let statuses: Vec<u16> = futures_util::future::join_all((0..25).map(|_| async {
        reqwest::get(server.url("/api/runs"))
            .await
            .unwrap()
            .status()
            .as_u16()
    }))
    .await;
    assert!(statuses.contains(&429), "{statuses:?}");
}
