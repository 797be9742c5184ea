//! The JSON API and the WebSocket of a run, against the real binary on a free port.

mod common;

use common::Server;
use futures_util::{SinkExt, StreamExt};
use reqwest::Method;
use serde_json::{Value, json};
use std::time::{Duration, Instant};
use tokio_tungstenite::tungstenite::Message;

/// The status and JSON body (null when there is none) of a request with a JSON body.
async fn request_json(server: &Server, method: Method, path: &str, body: Value) -> (u16, Value) {
    let request = server.client().request(method, server.url(path));
    status_and_json(request.json(&body).send().await.unwrap()).await
}

async fn status_and_json(response: reqwest::Response) -> (u16, Value) {
    let status = response.status().as_u16();
    (status, response.json().await.unwrap_or(Value::Null))
}

async fn post(server: &Server, path: &str, body: Value) -> (u16, Value) {
    request_json(server, Method::POST, path, body).await
}

async fn put(server: &Server, path: &str, body: Value) -> (u16, Value) {
    request_json(server, Method::PUT, path, body).await
}

/// A CartPole run that trains until it is stopped.
fn long_run() -> Value {
    json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 100_000_000}})
}

async fn get(server: &Server, path: &str) -> (u16, Value) {
    status_and_json(server.client().get(server.url(path)).send().await.unwrap()).await
}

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
        let (status, error) = post(&server, "/api/runs", body.clone()).await;
        assert_eq!(status, 400, "{body}");
        assert_eq!(error["field"], field, "{body}: {error}");
        assert!(
            error["allowed"].as_str().unwrap().contains(allowed),
            "{body}: {error}"
        );
    }
    assert_eq!(get(&server, "/api/runs/run-404").await.0, 404);
    assert_eq!(
        post(
            &server,
            "/api/runs/run-404/control",
            json!({"action": "pause"})
        )
        .await
        .0,
        404
    );
    let (status, schema) = get(&server, "/api/schema/ppo-kl").await;
    assert_eq!(status, 200);
    assert!(
        schema["params"]
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["name"] == "d_targ")
    );
}

async fn send(socket: &mut common::Socket, message: Value) {
    socket
        .send(Message::Text(message.to_string().into()))
        .await
        .unwrap();
}

async fn next_of_type(socket: &mut common::Socket, kind: &str) -> Value {
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        let remaining = deadline.saturating_duration_since(Instant::now());
        let message = tokio::time::timeout(remaining, socket.next())
            .await
            .expect("an event in time")
            .unwrap()
            .unwrap();
        if let Message::Text(text) = message {
            let event: Value = serde_json::from_str(&text).unwrap();
            if event["type"] == kind {
                return event;
            }
        }
    }
}

#[tokio::test]
async fn a_viewer_sees_metrics_frames_and_its_parameter_change() {
    let server = Server::start();
    let (status, run) = post(&server, "/api/runs", json!({"env": "cartpole", "algo": "ppo-clip", "seed": 2, "params": {"total_steps": 400000}})).await;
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

    let (_, summary) = get(&server, &format!("/api/runs/{id}")).await;
    assert_eq!(summary["params"]["clip_eps"], 0.33);
    assert_eq!(summary["changes"][0]["name"], "clip_eps");
    let (status, _) = post(
        &server,
        &format!("/api/runs/{id}/control"),
        json!({"action": "stop"}),
    )
    .await;
    assert_eq!(status, 200);
    assert_eq!(next_of_type(&mut socket, "state").await["state"], "stopped");
    let (status, _) = post(
        &server,
        &format!("/api/runs/{id}/control"),
        json!({"action": "pause"}),
    )
    .await;
    assert_eq!(status, 400, "a stopped run takes no more controls");
}

#[tokio::test]
async fn pause_and_single_step_advance_exactly_one_update() {
    let server = Server::start();
    let (_, run) = post(&server, "/api/runs", json!({"env": "gridworld", "map": "small", "algo": "trpo", "params": {"total_steps": 10000000}})).await;
    let id = run["id"].as_str().unwrap().to_string();
    let control_path = format!("/api/runs/{id}/control");
    let control = |action: &'static str| post(&server, &control_path, json!({ "action": action }));
    assert_eq!(control("pause").await.0, 200);
    tokio::time::sleep(Duration::from_millis(400)).await;
    let paused_at = get(&server, &format!("/api/runs/{id}")).await.1["updates"]
        .as_u64()
        .unwrap();
    tokio::time::sleep(Duration::from_millis(400)).await;
    assert_eq!(
        get(&server, &format!("/api/runs/{id}")).await.1["updates"]
            .as_u64()
            .unwrap(),
        paused_at,
        "paused means no updates"
    );
    assert_eq!(control("step").await.0, 200);
    let deadline = Instant::now() + Duration::from_secs(10);
    while get(&server, &format!("/api/runs/{id}")).await.1["updates"]
        .as_u64()
        .unwrap()
        == paused_at
    {
        assert!(Instant::now() < deadline, "the single step never happened");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    tokio::time::sleep(Duration::from_millis(400)).await;
    assert_eq!(
        get(&server, &format!("/api/runs/{id}")).await.1["updates"]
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
    assert_eq!(get(&server, &format!("/api/runs/{id}")).await.0, 404);
}

#[tokio::test]
async fn the_gae_endpoint_is_the_same_calculator_as_the_command() {
    let server = Server::start();
    let rollout = json!({"rewards": [1.0, 1.0], "values": [0.0, 0.0], "terminated": [false, true], "truncated": [false, false],
        "final_value": [0.0, 0.0], "last_value": 5.0, "gamma": 0.5, "lambda": 1.0});
    let (status, estimate) = post(&server, "/api/gae", rollout).await;
    assert_eq!(status, 200);
    // Terminated at the second step: the last value is never used; A_0 = 1 + 0.5 * 1.
    assert_eq!(estimate["advantages"], json!([1.5, 1.0]));
    let (status, error) = post(&server, "/api/gae", json!({"rewards": [1.0]})).await;
    assert_eq!(status, 400);
    assert!(error["error"].as_str().unwrap().contains("not valid"));
}

#[tokio::test]
async fn saved_maps_and_presets_outlive_the_server_and_train() {
    let data = std::env::temp_dir().join(format!("policylab-saved-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    {
        let server = Server::start_in(&data);
        let (status, error) =
            put(&server, "/api/maps/hall", json!({"text": "S.#\n.Q.\n..G"})).await;
        assert_eq!(status, 400);
        assert!(
            error["error"]
                .as_str()
                .unwrap()
                .contains("line 2, column 2"),
            "{error}"
        );
        assert_eq!(
            put(&server, "/api/maps/small", json!({"text": "S.G"}))
                .await
                .0,
            400,
            "shipped maps stay"
        );
        assert_eq!(
            put(
                &server,
                "/api/maps/hall",
                json!({"text": "slip = 0.1\nS..\n.#.\n..G"})
            )
            .await
            .0,
            200
        );
        let (status, _) = post(
            &server,
            "/api/presets/ppo",
            json!({"name": "my wide clip", "query": "?clip_eps=0.7"}),
        )
        .await;
        assert_eq!(status, 200);
        assert_eq!(
            post(
                &server,
                "/api/presets/nowhere",
                json!({"name": "x", "query": ""})
            )
            .await
            .0,
            400
        );
    }
    let server = Server::start_in(&data);
    let (_, maps) = get(&server, "/api/maps").await;
    let hall = maps["maps"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "hall")
        .expect("the saved map is listed");
    assert_eq!(hall["rows"], json!(["S..", ".#.", "..G"]));
    let (_, presets) = get(&server, "/api/presets/ppo").await;
    let mine = presets["presets"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "my wide clip")
        .expect("the preset is listed");
    assert_eq!(mine["query"], "clip_eps=0.7");
    assert!(
        presets["presets"]
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["builtin"] == true)
    );
    let (status, run) = post(
        &server,
        "/api/runs",
        json!({"env": "gridworld", "map": "hall", "algo": "trpo", "params": {"total_steps": 2048}}),
    )
    .await;
    assert_eq!(status, 201, "{run}");
    // It trains on the saved map: its 8 open cells, to the end of its steps.
    let events = server.events_until_over(run["id"].as_str().unwrap()).await;
    assert_eq!(events.last().unwrap()["state"], "finished", "{events:?}");
    let values = events
        .iter()
        .rfind(|e| e["type"] == "view")
        .expect("the value map of the saved map")["view"]["values"]
        .as_array()
        .unwrap()
        .len();
    assert_eq!(values, 8, "a value per open cell of the saved map");
    assert_eq!(
        post(
            &server,
            "/api/runs",
            json!({"env": "gridworld", "map": "cellar", "algo": "trpo"})
        )
        .await
        .0,
        400
    );
}

#[tokio::test]
async fn a_bundle_reruns_from_its_command_line_with_the_same_metrics() {
    let server = Server::start();
    let body = json!({"env": "cartpole", "algo": "ppo-clip", "seed": 5, "params": {"total_steps": 6144, "clip_eps": 0.15}});
    let (_, run) = post(&server, "/api/runs", body).await;
    let id = run["id"].as_str().unwrap().to_string();
    // A live change at whatever update the run has reached: the bundle must record where.
    post(
        &server,
        &format!("/api/runs/{id}/control"),
        json!({"action": "set", "name": "clip_eps", "value": 0.3}),
    )
    .await;
    let deadline = Instant::now() + Duration::from_secs(30);
    while get(&server, &format!("/api/runs/{id}")).await.1["state"] != "finished" {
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

    let out = std::env::temp_dir().join(format!("policylab-rerun-{}", std::process::id()));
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

    let (status, error) = post(&server, "/api/bundle", json!({"runs": ["run-999"]})).await;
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
    let (status, run) = post(&server, "/api/runs", body).await;
    assert_eq!(status, 201, "{run}");
    let path = format!("/api/runs/{}", run["id"].as_str().unwrap());
    let deadline = Instant::now() + Duration::from_secs(30);
    let ended = loop {
        let (_, now) = get(&server, &path).await;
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

#[tokio::test]
async fn a_theory_lab_answers_over_http_as_on_the_command_line() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = json!({"map": "two_goals", "params": {"gamma": 0.8}});
    let (status, figures) = post(&server, "/api/theory/surrogate", body).await;
    assert_eq!(status, 200, "{figures}");
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args([
            "theory",
            "surrogate",
            "--map",
            "two_goals",
            "--gamma",
            "0.8",
            "--json",
        ])
        .output()
        .unwrap();
    let printed: Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(
        figures, printed,
        "the page's numbers are the command line's"
    );

    let (status, error) = post(
        &server,
        "/api/theory/is",
        json!({"params": {"horizon": 500}}),
    )
    .await;
    assert_eq!(status, 400);
    assert_eq!(
        (error["field"].as_str(), error["allowed"].as_str()),
        (Some("params.horizon"), Some("1 to 200"))
    );
    let (status, error) = post(&server, "/api/theory/magic", json!({})).await;
    assert_eq!((status, error["field"].as_str()), (400, Some("lab")));
    let (status, error) = post(&server, "/api/theory/surrogate", json!({"map": "atlantis"})).await;
    assert_eq!((status, error["field"].as_str()), (400, Some("map")));
    let (_, schema) = get(&server, "/api/theory/clip/schema").await;
    let names: Vec<&str> = schema["params"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["clip_eps", "updates"]);
}

/// A request to `path` from a page at `origin`, as a browser would send it.
async fn from_page(
    server: &Server,
    method: Method,
    path: &str,
    origin: &str,
    body: Value,
) -> (u16, Value) {
    let response = server
        .client()
        .request(method, server.url(path))
        .header("origin", origin)
        .json(&body)
        .send()
        .await
        .unwrap();
    status_and_json(response).await
}

#[tokio::test]
async fn only_this_servers_own_pages_may_change_it() {
    let server = Server::start_with(&["--no-rerun"]);
    let own = server.base.trim_end_matches('/').to_string();
    let elsewhere = "http://homework-helper.example";
    let run = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 2048}});
    let (status, error) =
        from_page(&server, Method::POST, "/api/runs", elsewhere, run.clone()).await;
    assert_eq!(status, 403, "{error}");
    assert!(
        error["error"].as_str().unwrap().contains(elsewhere),
        "{error}"
    );
    let (status, created) = from_page(&server, Method::POST, "/api/runs", &own, run).await;
    assert_eq!(status, 201, "{created}");
    let id = created["id"].as_str().unwrap();
    // Reading is open; stopping, deleting and watching over a socket are not, from elsewhere.
    let (status, _) = from_page(
        &server,
        Method::GET,
        &format!("/api/runs/{id}"),
        elsewhere,
        Value::Null,
    )
    .await;
    assert_eq!(status, 200);
    let stop = json!({"action": "stop"});
    let (status, _) = from_page(
        &server,
        Method::POST,
        &format!("/api/runs/{id}/control"),
        elsewhere,
        stop,
    )
    .await;
    assert_eq!(status, 403);
    let (status, _) = from_page(
        &server,
        Method::DELETE,
        &format!("/api/runs/{id}"),
        elsewhere,
        Value::Null,
    )
    .await;
    assert_eq!(status, 403);
    use tokio_tungstenite::tungstenite::client::IntoClientRequest;
    let url = server
        .url(&format!("/api/runs/{id}/ws"))
        .replacen("http://", "ws://", 1);
    let mut request = url.clone().into_client_request().unwrap();
    request
        .headers_mut()
        .insert("origin", elsewhere.parse().unwrap());
    let refused = tokio_tungstenite::connect_async(request).await;
    assert!(
        matches!(&refused, Err(tokio_tungstenite::tungstenite::Error::Http(r)) if r.status() == 403),
        "{refused:?}"
    );
    let mut request = url.into_client_request().unwrap();
    request.headers_mut().insert("origin", own.parse().unwrap());
    let cookie = common::session_cookie(&server.session);
    request
        .headers_mut()
        .insert("cookie", cookie.parse().unwrap());
    assert!(tokio_tungstenite::connect_async(request).await.is_ok());
    // The run is still there: nothing from elsewhere reached it.
    let (status, _) = get(&server, &format!("/api/runs/{id}")).await;
    assert_eq!(status, 200);
}

#[tokio::test]
async fn a_request_beyond_the_budget_is_refused_naming_the_parameters_and_the_limit() {
    let server = Server::start_with(&["--no-rerun"]);
    // 256 x 4096 samples through 1024-wide networks: terabytes of activations.
    let huge = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"num_envs": 256, "num_steps": 4096, "hidden_size": 1024}});
    let (status, error) = post(&server, "/api/runs", huge).await;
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
    let (status, created) = post(&server, "/api/runs", fine).await;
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
    let (status, error) = post(&server, "/api/runs", run).await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("map_text")),
        "{error}"
    );
    assert!(
        error["error"].as_str().unwrap().contains("1600 cells"),
        "{error}"
    );
    let (status, error) = post(&server, "/api/theory/surrogate", json!({"map_text": room})).await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("map_text")),
        "{error}"
    );
    let (status, error) = put(&server, "/api/maps/big-room", json!({"text": room})).await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("text")),
        "{error}"
    );
    let long = format!("S.G\n{}", "// padding\n".repeat(7000));
    let (status, error) = put(&server, "/api/maps/long", json!({"text": long})).await;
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

/// A browser without a session is given one: a random id in an HttpOnly, SameSite=Lax cookie,
/// and a browser that has one keeps it.
#[tokio::test]
async fn a_new_browser_is_given_a_private_session_cookie() {
    let server = Server::start_with(&["--no-rerun"]);
    let response = reqwest::get(server.url("/")).await.unwrap();
    let cookie = response.headers()["set-cookie"]
        .to_str()
        .unwrap()
        .to_string();
    let value = cookie
        .strip_prefix("policylab_session=")
        .and_then(|rest| rest.split(';').next())
        .unwrap_or_else(|| panic!("{cookie}"));
    assert!(
        value.len() == 32 && value.chars().all(|c| c.is_ascii_hexdigit()),
        "{cookie}"
    );
    for attribute in ["HttpOnly", "SameSite=Lax", "Path=/"] {
        assert!(cookie.contains(attribute), "{cookie} lacks {attribute}");
    }
    let again = server.client().get(server.url("/")).send().await.unwrap();
    assert!(!again.headers().contains_key("set-cookie"));
}

/// A run is its session's: to another session it does not exist, over HTTP and over the
/// WebSocket, and its id, a random one, cannot be found by counting.
#[tokio::test]
async fn another_session_is_told_a_run_does_not_exist_and_cannot_touch_it() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = long_run();
    let (id, other) = (
        server.create_run(&body).await,
        server.create_run(&body).await,
    );
    for run in [&id, &other] {
        let random = run.strip_prefix("run-").unwrap();
        assert!(
            random.len() == 32 && random.chars().all(|c| c.is_ascii_hexdigit()),
            "{run}"
        );
    }
    let stranger = common::client_of(&policylab::random_id());
    let attempts = [
        (Method::GET, format!("/api/runs/{id}"), None),
        (
            Method::POST,
            format!("/api/runs/{id}/control"),
            Some(json!({"action": "stop"})),
        ),
        (Method::DELETE, format!("/api/runs/{id}"), None),
        (
            Method::POST,
            "/api/bundle".to_string(),
            Some(json!({"runs": [id]})),
        ),
    ];
    for (method, path, body) in attempts {
        let mut request = stranger.request(method.clone(), server.url(&path));
        if let Some(body) = body {
            request = request.json(&body);
        }
        let (status, answer) = status_and_json(request.send().await.unwrap()).await;
        assert_eq!(status, 404, "{method} {path}: {answer}");
        assert_eq!(answer["error"], format!("no run '{id}'"), "{method} {path}");
    }
    let listed = stranger.get(server.url("/api/runs")).send().await.unwrap();
    assert_eq!(listed.json::<Value>().await.unwrap()["runs"], json!([]));
    let stranger_session = policylab::random_id();
    let socket = server
        .socket_of(&stranger_session, &format!("/api/runs/{id}/ws"))
        .await;
    assert_eq!(socket.err(), Some(404), "the stranger's socket is refused");
    // Untouched: the owner still sees both runs going, and stops them.
    let (_, mine) = get(&server, "/api/runs").await;
    assert_eq!(mine["runs"].as_array().unwrap().len(), 2);
    let (_, run) = get(&server, &format!("/api/runs/{id}")).await;
    assert!(
        ["queued", "running"].contains(&run["state"].as_str().unwrap()),
        "{run}"
    );
    for run in [&id, &other] {
        let deleted = server
            .client()
            .delete(server.url(&format!("/api/runs/{run}")))
            .send()
            .await
            .unwrap();
        assert_eq!(deleted.status(), 204);
    }
}

/// What one session saved (a map, a preset, demonstrations, a DAgger session, a recording) is
/// not another's: its lists leave them out, and asking for any of them by id or name is a 404
/// (over HTTP, and for the play socket of a saved map). A recording's key, which the owner's
/// list gives, opens its file without the cookie, as the Rerun viewer needs.
#[tokio::test]
async fn another_session_cannot_see_or_touch_what_a_session_saved() {
    let server = Server::start_with(&["--no-rerun"]);
    let (status, _) = put(&server, "/api/maps/mine", json!({"text": "S..\n..G\n"})).await;
    assert_eq!(status, 200);
    let (status, _) = post(
        &server,
        "/api/presets/ppo",
        json!({"name": "mine", "query": "clip_eps=0.3"}),
    )
    .await;
    assert_eq!(status, 200);
    let file = common::policylab_json_lines(&[
        "demonstrate",
        "--map",
        "small",
        "--demonstrations",
        "2",
        "--json",
    ])
    .remove(0);
    let (status, saved) = post(&server, "/api/demonstrations", file).await;
    assert_eq!(status, 200, "{saved}");
    let demo = saved["saved"][0].as_i64().unwrap();
    let (status, dagger) = post(&server, "/api/dagger", json!({"demonstrations": [demo]})).await;
    assert_eq!(status, 200, "{dagger}");
    let session = dagger["id"].as_i64().unwrap();
    let events = server
        .run_to_its_end(&json!({"env": "gridworld", "map": "mine", "algo": "value-iteration"}))
        .await;
    let run = events[0]["run"]["id"].as_str().unwrap().to_string();
    let (_, listed) = get(&server, "/api/recordings").await;
    let recording = listed["recordings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["recording"]["id"] == json!(run))
        .expect("the run's recording is listed to its session")["recording"]
        .clone();
    let key = recording["key"].as_str().unwrap();

    let stranger = common::client_of(&policylab::random_id());
    let ask = |method: Method, path: String, body: Option<Value>| {
        let mut request = stranger.request(method, server.url(&path));
        if let Some(body) = body {
            request = request.json(&body);
        }
        async move { status_and_json(request.send().await.unwrap()).await }
    };
    let refused = [
        (Method::GET, format!("/api/demonstrations/{demo}"), None),
        (
            Method::GET,
            format!("/api/demonstrations/export?ids={demo}"),
            None,
        ),
        (
            Method::PATCH,
            format!("/api/demonstrations/{demo}"),
            Some(json!({"name": "taken"})),
        ),
        (Method::DELETE, format!("/api/demonstrations/{demo}"), None),
        (
            Method::POST,
            "/api/runs".into(),
            Some(
                json!({"env": "gridworld", "map": "small", "algo": "bc", "demonstrations": [demo]}),
            ),
        ),
        (
            Method::POST,
            "/api/dagger".into(),
            Some(json!({"demonstrations": [demo]})),
        ),
        (Method::GET, format!("/api/dagger/{session}"), None),
        (Method::GET, format!("/api/dagger/{session}/export"), None),
        (
            Method::POST,
            format!("/api/dagger/{session}/labels"),
            Some(json!({"round": 2, "position": 0, "action": 0})),
        ),
        (Method::GET, format!("/recordings/{run}.rrd"), None),
        (Method::DELETE, format!("/api/recordings/{run}"), None),
    ];
    for (method, path, body) in refused {
        let (status, answer) = ask(method.clone(), path.clone(), body).await;
        assert_eq!(status, 404, "{method} {path}: {answer}");
    }
    // A saved map's name means nothing to another session.
    let (status, answer) = ask(
        Method::POST,
        "/api/runs".into(),
        Some(json!({"env": "gridworld", "map": "mine", "algo": "value-iteration"})),
    )
    .await;
    assert_eq!(
        (status, answer["field"].as_str()),
        (400, Some("map")),
        "{answer}"
    );
    let play = server
        .socket_of(
            &policylab::random_id(),
            "/api/play/ws?env=gridworld&map=mine",
        )
        .await;
    assert_eq!(play.err(), Some(400), "another's saved map is not played");
    for (path, list) in [
        ("/api/demonstrations", "demonstrations"),
        ("/api/dagger", "sessions"),
        ("/api/recordings", "recordings"),
    ] {
        let (_, answer) = ask(Method::GET, path.into(), None).await;
        assert_eq!(answer[list], json!([]), "{path}");
    }
    let (_, maps) = ask(Method::GET, "/api/maps".into(), None).await;
    assert!(
        maps["maps"]
            .as_array()
            .unwrap()
            .iter()
            .all(|m| m["name"] != "mine"),
        "{maps}"
    );
    let (_, presets) = ask(Method::GET, "/api/presets/ppo".into(), None).await;
    assert!(
        presets["presets"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p["name"] != "mine"),
        "{presets}"
    );
    // The key opens the file, as the viewer fetches it; a wrong one does not.
    let (status, _) = ask(
        Method::GET,
        format!("/recordings/{run}.rrd?key={}", "0".repeat(32)),
        None,
    )
    .await;
    assert_eq!(status, 404);
    let opened = stranger
        .get(server.url(&format!("/recordings/{run}.rrd?key={key}")))
        .send()
        .await
        .unwrap();
    assert_eq!(opened.status(), 200);
    // The owner still has everything.
    let (status, _) = get(&server, &format!("/api/demonstrations/{demo}")).await;
    assert_eq!(status, 200);
    let (status, _) = get(&server, &format!("/api/dagger/{session}")).await;
    assert_eq!(status, 200);
    let (_, maps) = get(&server, "/api/maps").await;
    assert!(
        maps["maps"]
            .as_array()
            .unwrap()
            .iter()
            .any(|m| m["name"] == "mine")
    );
}

/// Polls the run until `ready` holds of its summary (30 s at most).
async fn wait_until(
    server: &Server,
    id: &str,
    what: &str,
    ready: impl Fn(&Value) -> bool,
) -> Value {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let (_, run) = get(server, &format!("/api/runs/{id}")).await;
        if ready(&run) {
            return run;
        }
        assert!(Instant::now() < deadline, "{id} never became {what}: {run}");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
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
    let (_, second) = post(
        &server,
        "/api/runs",
        json!({"env": "gridworld", "map": "small", "algo": "value-iteration"}),
    )
    .await;
    let (_, third) = post(
        &server,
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
    let (_, third) = get(
        &server,
        &format!("/api/runs/{}", third["id"].as_str().unwrap()),
    )
    .await;
    assert_eq!(
        third["queue_position"], 2,
        "behind the other session's: {third}"
    );
    let (status, _) = post(
        &server,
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
    let (_, still) = get(&server, &format!("/api/runs/{first}")).await;
    assert_eq!(
        still["updates"], paused["updates"],
        "a parked run does not train"
    );
    let (status, _) = post(
        &server,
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
    let (status, _) = post(
        &server,
        &format!("/api/runs/{first}/control"),
        json!({"action": "stop"}),
    )
    .await;
    assert_eq!(status, 200);
}

/// One session may have so many runs going; the next is refused with the limit's name, while
/// another session still starts its own, and a stopped run makes room.
#[tokio::test]
async fn a_session_at_its_cap_is_refused_a_run_and_told_which_limit() {
    let server = Server::start_with(&["--no-rerun", "--max-runs-per-session", "2"]);
    let long = long_run();
    let first = server.create_run(&long).await;
    server.create_run(&long).await;
    let (status, refused) = post(&server, "/api/runs", long.clone()).await;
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
    let (status, _) = post(
        &server,
        &format!("/api/runs/{first}/control"),
        json!({"action": "stop"}),
    )
    .await;
    assert_eq!(status, 200);
    wait_until(&server, &first, "stopped", |r| r["state"] == "stopped").await;
    let (status, _) = post(&server, "/api/runs", long).await;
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
    let (status, refused) = post(
        &server,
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
    let (status, created) = post(
        &server,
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
    let (status, _) = get(&server, &format!("/api/runs/{id}")).await;
    assert_eq!(status, 200, "just over, it is still there");
    tokio::time::sleep(Duration::from_millis(1500)).await;
    // Runs are forgotten when another starts.
    server.create_run(&quick).await;
    let (status, _) = get(&server, &format!("/api/runs/{id}")).await;
    assert_eq!(status, 404);
    let (_, listed) = get(&server, "/api/recordings").await;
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
        let (status, answer) = post(&server, &path, change.clone()).await;
        assert_eq!(status, 200, "{answer}");
    }
    wait_until(&server, &id, "changed 1000 times", |r| {
        r["changes"].as_array().unwrap().len() == limit
    })
    .await;
    let (status, refused) = post(&server, &path, change).await;
    assert_eq!(status, 400, "{refused}");
    assert!(
        refused["error"]
            .as_str()
            .unwrap()
            .contains("1000 live changes"),
        "{refused}"
    );
    let (status, _) = post(&server, &path, json!({"action": "stop"})).await;
    assert_eq!(status, 200);
}

/// A session may name itself; the name is its own, and a bad one is refused by field.
#[tokio::test]
async fn a_session_names_itself_and_keeps_the_name_to_itself() {
    let server = Server::start_with(&["--no-rerun"]);
    let (_, unnamed) = get(&server, "/api/session").await;
    assert_eq!(unnamed["display_name"], Value::Null);
    let (status, _) = put(&server, "/api/session", json!({"display_name": "Ada L."})).await;
    assert_eq!(status, 200);
    let (_, named) = get(&server, "/api/session").await;
    assert_eq!(named["display_name"], "Ada L.");
    let (status, refused) = put(&server, "/api/session", json!({"display_name": "<script>"})).await;
    assert_eq!(
        (status, refused["field"].as_str()),
        (400, Some("display_name")),
        "{refused}"
    );
    let stranger = common::client_of(&policylab::random_id());
    let theirs: Value = stranger
        .get(server.url("/api/session"))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(theirs["display_name"], Value::Null);
}

/// A session that sends more than its ration is told to slow down, naming the setting; other
/// sessions, and pages, are served as always.
#[tokio::test]
async fn a_session_over_its_request_rate_is_told_to_slow_down() {
    let server = Server::start_with(&["--no-rerun", "--max-requests-per-second", "2"]);
    // A burst of ten times the rate is served.
    for _ in 0..20 {
        let (status, _) = get(&server, "/api/runs").await;
        assert_eq!(status, 200);
    }
    let (status, refused) = get(&server, "/api/runs").await;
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
    let (status, _) = get(&server, "/api/runs").await;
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

/// The instructor's link (printed at start) opens the class's runs, every session's with the
/// name it goes by, and ends any of them; without the token none of it is there.
#[tokio::test]
async fn the_instructor_sees_every_sessions_runs_and_ends_any_and_nobody_else_can() {
    let server = Server::start_with(&["--no-rerun"]);
    let (status, _) = put(&server, "/api/session", json!({"display_name": "Ada"})).await;
    assert_eq!(status, 200);
    let mine = server.create_run(&long_run()).await;
    let other = common::client_of(&policylab::random_id());
    let theirs: Value = other
        .post(server.url("/api/runs"))
        .json(&json!({"env": "gridworld", "map": "small", "algo": "value-iteration"}))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    // A student, even with a wrong token, finds nothing there.
    for (path, token) in [
        ("/api/instructor/runs", None),
        ("/api/instructor/runs", Some("0".repeat(32))),
    ] {
        let mut request = server.client().get(server.url(path));
        if let Some(token) = token {
            request = request.header("x-instructor-token", token);
        }
        assert_eq!(request.send().await.unwrap().status(), 404);
    }
    let (status, _) = post(
        &server,
        &format!("/api/instructor/runs/{mine}/stop"),
        json!({}),
    )
    .await;
    assert_eq!(status, 404);
    let wrong = reqwest::get(server.url("/instructor?token=nope"))
        .await
        .unwrap();
    assert_eq!(wrong.status(), 404);
    // The link gives the instructor's cookie; with it the class's runs are listed.
    let entered =
        reqwest::get(server.url(&format!("/instructor?token={}", server.instructor_token)))
            .await
            .unwrap();
    assert_eq!(entered.status(), 200);
    let cookie = entered.headers()["set-cookie"]
        .to_str()
        .unwrap()
        .split(';')
        .next()
        .unwrap()
        .to_string();
    assert!(
        entered.headers()["set-cookie"]
            .to_str()
            .unwrap()
            .contains("HttpOnly")
    );
    let instructor = reqwest::Client::new();
    let class: Value = instructor
        .get(server.url("/api/instructor/runs"))
        .header("cookie", &cookie)
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    let runs = class["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2, "{class}");
    assert_eq!(
        (runs[0]["id"].as_str(), runs[0]["student"].as_str()),
        (Some(mine.as_str()), Some("Ada"))
    );
    assert_eq!(runs[1]["id"], theirs["id"]);
    assert_eq!(runs[1]["student"], Value::Null, "that session has no name");
    assert_eq!(runs[0]["params"]["total_steps"], 100_000_000.0);
    let stopped = instructor
        .post(server.url(&format!("/api/instructor/runs/{mine}/stop")))
        .header("x-instructor-token", &server.instructor_token)
        .send()
        .await
        .unwrap();
    assert_eq!(stopped.status(), 200);
    wait_until(&server, &mine, "stopped", |r| r["state"] == "stopped").await;
}

/// The instructor shows one student's run to the class: every other session learns which run
/// it is and follows its metrics over a socket, but a follower's controls are refused and the
/// run trains on. Only the instructor can choose what is shown.
#[tokio::test]
async fn the_instructor_shows_a_run_that_every_session_follows_and_none_steers() {
    let server = Server::start_with(&["--no-rerun"]);
    let (status, _) = put(&server, "/api/session", json!({"display_name": "Ada"})).await;
    assert_eq!(status, 200);
    let shown = server.create_run(&long_run()).await;
    let show = |run: Value| {
        server
            .client()
            .post(server.url("/api/instructor/show"))
            .header("x-instructor-token", &server.instructor_token)
            .json(&json!({ "run": run }))
            .send()
    };
    let (status, _) = post(&server, "/api/instructor/show", json!({"run": shown})).await;
    assert_eq!(status, 404, "a student cannot show a run");
    let refused = status_and_json(show(json!("run-nope")).await.unwrap()).await;
    assert_eq!((refused.0, refused.1["field"].as_str()), (400, Some("run")));
    let (_, nothing) = get(&server, "/api/shown").await;
    assert_eq!(nothing["run"], Value::Null);
    let student = policylab::random_id();
    assert_eq!(
        server.socket_of(&student, "/api/shown/ws").await.err(),
        Some(404)
    );

    assert_eq!(show(json!(shown)).await.unwrap().status(), 200);
    let told = common::json_of(common::client_of(&student).get(server.url("/api/shown"))).await;
    assert_eq!(told["run"]["id"], json!(shown));
    assert_eq!(told["run"]["student"], "Ada");
    assert_eq!(told["run"]["algo"], "ppo-clip");
    let mut follower = server.socket_of(&student, "/api/shown/ws").await.unwrap();
    assert_eq!(
        next_of_type(&mut follower, "hello").await["run"]["id"],
        json!(shown)
    );
    let metric = next_of_type(&mut follower, "metrics").await;
    assert!(metric["scalars"]["return"].is_number(), "{metric}");
    send(&mut follower, json!({"action": "stop"})).await;
    let error = next_of_type(&mut follower, "error").await;
    assert!(
        error["message"].as_str().unwrap().contains("not steer it"),
        "{error}"
    );
    let (_, run) = get(&server, &format!("/api/runs/{shown}")).await;
    assert_ne!(run["state"], "stopped");
    // The student still cannot reach the run as their own.
    let theirs = common::client_of(&student)
        .get(server.url(&format!("/api/runs/{shown}")))
        .send()
        .await
        .unwrap();
    assert_eq!(theirs.status(), 404);

    assert_eq!(show(Value::Null).await.unwrap().status(), 200);
    let (_, nothing) = get(&server, "/api/shown").await;
    assert_eq!(nothing["run"], Value::Null);
}

async fn bytes_of(client: &reqwest::Client, url: String) -> Vec<u8> {
    let response = client.get(url).send().await.unwrap();
    assert_eq!(response.status(), 200);
    response.bytes().await.unwrap().to_vec()
}

/// A student downloads all their work as one zip: a run still in memory and one that has left
/// it (its command kept from when it ended), both recordings byte for byte, every
/// demonstration as its export, the saved map and the preset; nothing of another session's.
/// The instructor's "who has what" counts the same.
#[tokio::test]
async fn a_student_downloads_all_their_work_and_the_instructor_sees_who_has_what() {
    let server = Server::start_with(&["--no-rerun", "--forget-runs-after-seconds", "1"]);
    let client = server.client();
    let (status, _) = put(&server, "/api/session", json!({"display_name": "Ada"})).await;
    assert_eq!(status, 200);
    let room = "S..\n.#.\n..G\n";
    let (status, _) = put(&server, "/api/maps/room", json!({"text": room})).await;
    assert_eq!(status, 200);
    let (status, _) = post(
        &server,
        "/api/presets/ppo",
        json!({"name": "wide", "query": "?clip_eps=0.7"}),
    )
    .await;
    assert_eq!(status, 200);
    let file =
        common::policylab_json_lines(&["demonstrate", "--map", "small", "--demonstrations", "2"])
            .remove(0);
    let (status, saved) = post(&server, "/api/demonstrations", file).await;
    assert_eq!(status, 200, "{saved}");
    let other = common::client_of(&policylab::random_id());
    let secret = other
        .put(server.url("/api/maps/secret"))
        .json(&json!({"text": "S.G\n"}))
        .send()
        .await
        .unwrap();
    assert_eq!(secret.status(), 200);

    let ended = server
        .create_run(&json!({"env": "gridworld", "map": "small", "algo": "value-iteration"}))
        .await;
    wait_until(&server, &ended, "finished", |r| r["state"] == "finished").await;
    let command_then = server
        .bundle(&[&ended])
        .await
        .text(&format!("{ended}/command.txt"));
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let live = server.create_run(&long_run()).await;
    let (status, _) = get(&server, &format!("/api/runs/{ended}")).await;
    assert_eq!(status, 404, "the ended run has left memory");
    wait_until(&server, &live, "training", |r| {
        r["updates"].as_u64() >= Some(2)
    })
    .await;

    let mut bundle =
        common::Bundle::new(bytes_of(&client, server.url("/api/session/bundle")).await);
    assert_eq!(
        bundle.text(&format!("runs/{ended}/command.txt")),
        command_then
    );
    let entry: Value =
        serde_json::from_str(&bundle.text(&format!("runs/{ended}/entry.json"))).unwrap();
    assert_eq!(entry["outcome"], "finished");
    assert!(bundle.has(&format!("runs/{live}/metrics.csv")));
    assert!(
        bundle
            .text(&format!("runs/{live}/command.txt"))
            .starts_with("policylab train --env cartpole")
    );
    let recorded = bytes_of(&client, server.url(&format!("/recordings/{ended}.rrd"))).await;
    assert_eq!(
        bundle.bytes(&format!("runs/{ended}/recording.rrd")),
        recorded
    );
    assert!(bundle.has(&format!("runs/{live}/recording.rrd")));
    for id in saved["saved"].as_array().unwrap() {
        let exported: Value = server.get_json(&format!("/api/demonstrations/{id}")).await;
        let carried: Value =
            serde_json::from_str(&bundle.text(&format!("demonstrations/{id}.json"))).unwrap();
        assert_eq!(carried, exported);
    }
    let (_, maps) = get(&server, "/api/maps").await;
    let saved_room = maps["maps"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "room")
        .unwrap();
    assert_eq!(
        bundle.text("maps/room.txt"),
        saved_room["text"].as_str().unwrap()
    );
    assert!(!bundle.has("maps/secret.txt"), "another session's map");
    let presets: Value = serde_json::from_str(&bundle.text("presets.json")).unwrap();
    let (_, listed_presets) = get(&server, "/api/presets/ppo").await;
    let wide = listed_presets["presets"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "wide")
        .unwrap();
    assert_eq!(
        presets,
        json!([{"lab": "ppo", "name": "wide", "query": wide["query"]}])
    );

    let (_, listed) = get(&server, "/api/recordings").await;
    let recording_bytes: u64 = listed["recordings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["bytes"].as_u64().unwrap())
        .sum();
    let whose = |token: Option<&str>| {
        let mut request = client.get(server.url("/api/instructor/sessions"));
        if let Some(token) = token {
            request = request.header("x-instructor-token", token);
        }
        request.send()
    };
    assert_eq!(whose(None).await.unwrap().status(), 404);
    let holdings: Value = whose(Some(&server.instructor_token))
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    let sessions = holdings["sessions"].as_array().unwrap();
    assert_eq!(sessions.len(), 2, "{holdings}");
    let ada = sessions
        .iter()
        .find(|s| s["display_name"] == "Ada")
        .unwrap();
    assert_eq!(
        [
            &ada["recordings"],
            &ada["demonstrations"],
            &ada["maps"],
            &ada["presets"],
            &ada["runs_in_memory"]
        ],
        [&json!(2), &json!(2), &json!(1), &json!(1), &json!(1)],
        "{ada}"
    );
    // The live run's recording grows; the sum was read before, so it is at most the later one.
    assert!(
        ada["recording_bytes"].as_u64().unwrap() >= recording_bytes,
        "{ada}"
    );
    let nameless = sessions
        .iter()
        .find(|s| s["display_name"].is_null())
        .unwrap();
    assert_eq!(
        (&nameless["maps"], &nameless["recordings"]),
        (&json!(1), &json!(0))
    );
    assert!(ada.get("recording_ids").is_none() && !holdings.to_string().contains(&server.session));
}
