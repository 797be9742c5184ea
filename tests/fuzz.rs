//! Every JSON input, mutated at random (seeded): no request makes the server fail (no 5xx, no
//! panic), and every refusal is a 4xx whose JSON body says what was wrong, naming the field
//! when it is a 400. Paths that try to leave the data directory find nothing.

mod common;

use common::Server;
use futures_util::{SinkExt, StreamExt};
use policylab::runs::registry::{self, Page};
use rand::seq::IndexedRandom;
use rand::{Rng, SeedableRng};
use reqwest::Method;
use serde_json::{Value, json};
use tokio_tungstenite::tungstenite::Message;

type Rng64 = rand::rngs::StdRng;

/// Values that break assumptions: wrong types, extremes, emptiness, length.
fn odd_value(rng: &mut Rng64) -> Value {
    let choices = [
        Value::Null,
        json!(true),
        json!(-1),
        json!(0),
        json!(1e308),
        json!(-1e308),
        json!(u64::MAX),
        json!(0.5),
        json!(""),
        json!("x".repeat(5000)),
        json!("NaN"),
        json!("../../etc/passwd"),
        json!([]),
        json!([1, "a", null]),
        json!({}),
        json!({"nested": {"deeper": [1, 2, 3]}}),
        json!("ü\u{0}\u{202e}"),
    ];
    choices.choose(rng).unwrap().clone()
}

/// Every path to a value inside `value`, as keys and indices.
fn paths(value: &Value, prefix: Vec<Value>, out: &mut Vec<Vec<Value>>) {
    match value {
        Value::Object(map) => {
            for (key, inner) in map {
                let mut path = prefix.clone();
                path.push(json!(key));
                out.push(path.clone());
                paths(inner, path, out);
            }
        }
        Value::Array(items) => {
            for (i, inner) in items.iter().enumerate() {
                let mut path = prefix.clone();
                path.push(json!(i));
                out.push(path.clone());
                paths(inner, path, out);
            }
        }
        _ => {}
    }
}

fn at<'a>(value: &'a mut Value, path: &[Value]) -> &'a mut Value {
    path.iter().fold(value, |v, step| match step {
        Value::String(key) => &mut v[key.as_str()],
        index => &mut v[index.as_u64().unwrap() as usize],
    })
}

/// One random change to a valid body: a value replaced, a key dropped, an unknown key added,
/// or the whole body replaced.
fn mutate(valid: &Value, rng: &mut Rng64) -> Value {
    let mut body = valid.clone();
    let mut all = Vec::new();
    paths(&body, Vec::new(), &mut all);
    match rng.random_range(0..5) {
        0 | 1 if !all.is_empty() => *at(&mut body, all.choose(rng).unwrap()) = odd_value(rng),
        2 if !all.is_empty() => {
            let path = all.choose(rng).unwrap();
            let (last, parent) = path.split_last().unwrap();
            if let (Some(map), Value::String(key)) = (at(&mut body, parent).as_object_mut(), last) {
                map.remove(key);
            }
        }
        3 => {
            if let Some(map) = body.as_object_mut() {
                map.insert("unexpected".into(), odd_value(rng));
            }
        }
        _ => body = odd_value(rng),
    }
    body
}

/// What a refusal must say: a 4xx with a JSON error, the field named on a 400.
fn check_answer(what: &str, status: u16, body: &str) {
    assert!(status < 500, "{what}: {status} {body}");
    if status >= 400 {
        let answer: Value = serde_json::from_str(body)
            .unwrap_or_else(|_| panic!("{what}: {status} is not JSON: {body}"));
        let error = answer["error"].as_str().unwrap_or_default();
        assert!(!error.is_empty(), "{what}: {status} says nothing: {body}");
        if status == 400 {
            assert!(
                answer["field"].is_string(),
                "{what}: 400 names no field: {body}"
            );
        }
    }
}

async fn send(server: &Server, method: Method, path: &str, body: Option<String>) -> (u16, String) {
    // With the instructor's token, so that the instructor's inputs are reached too; the other
    // endpoints do not look at it.
    let mut request = server
        .client()
        .request(method, server.url(path))
        .header("x-instructor-token", &server.instructor_token);
    if let Some(body) = body {
        request = request
            .header("content-type", "application/json")
            .body(body);
    }
    let response = request.send().await.unwrap();
    (response.status().as_u16(), response.text().await.unwrap())
}

/// A quick valid request of each exact lab the registry declares: a new one fails here until
/// it has one.
fn quick_request(lab: &str) -> Value {
    match lab {
        "is" => json!({"map": "small", "params": {"horizon": 5}, "seed": 0}),
        "surrogate" => json!({"map": "small", "params": {}, "seed": 0}),
        "clip" => json!({"params": {"updates": 1}, "seed": 0}),
        "gae-bias" => json!({"map": "small", "params": {"horizon": 5, "rollouts": 20}, "seed": 0}),
        "compounding" => json!({"map": "station", "params": {"max_horizon": 20}, "seed": 0}),
        "apprenticeship" => {
            json!({"map": "small", "features": "coords", "params": {"horizon": 10, "max_iterations": 3}, "seed": 0})
        }
        other => panic!("the fuzz test needs a quick request of the exact lab '{other}'"),
    }
}

#[tokio::test]
async fn mutated_json_inputs_are_refused_by_field_and_never_break_the_server() {
    let server = Server::start_with(&["--no-rerun", "--max-runs-per-session", "1000"]);
    let mut rng = Rng64::seed_from_u64(14);
    let demos = common::policylab_json_lines(&[
        "demonstrate",
        "--map",
        "small",
        "--demonstrations",
        "1",
        "--json",
    ])
    .remove(0);
    let (_, saved) = send(
        &server,
        Method::POST,
        "/api/demonstrations",
        Some(demos.to_string()),
    )
    .await;
    let demo: i64 = serde_json::from_str::<Value>(&saved).unwrap()["saved"][0]
        .as_i64()
        .unwrap();
    let (shared, _) = send(
        &server,
        Method::PATCH,
        &format!("/api/demonstrations/{demo}"),
        Some(json!({"shared": true}).to_string()),
    )
    .await;
    assert_eq!(shared, 200);
    let run = server
        .create_run(
            &json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 100_000_000}}),
        )
        .await;
    let (_, dagger) = send(
        &server,
        Method::POST,
        "/api/dagger",
        Some(json!({"demonstrations": [demo]}).to_string()),
    )
    .await;
    let session = serde_json::from_str::<Value>(&dagger).unwrap()["id"]
        .as_i64()
        .unwrap();
    let gae = json!({"rewards": [1.0, 0.0, 1.0], "values": [0.1, 0.2, 0.3], "terminated": [false, false, true],
        "truncated": [false, false, false], "final_value": [0.0, 0.0, 0.0], "last_value": 0.0, "gamma": 0.9, "lambda": 0.95});
    let exact_labs = registry::LABS.iter().filter_map(|lab| match lab.page {
        Page::Exact(exact) | Page::Gae(exact) => Some(exact),
        _ => None,
    });
    let mut inputs: Vec<(Method, String, Value)> = exact_labs
        .map(|exact| (Method::POST, exact.endpoint(), quick_request(exact.name())))
        .collect();
    inputs.extend([
        (
            Method::POST,
            "/api/runs".into(),
            json!({"env": "gridworld", "map": "small", "algo": "value-iteration", "params": {"gamma": 0.9}, "seed": 1}),
        ),
        (
            Method::POST,
            "/api/runs".into(),
            json!({"env": "cartpole", "algo": "bc", "params": {"epochs": 2}, "demonstrations": [demo]}),
        ),
        (
            Method::POST,
            format!("/api/runs/{run}/control"),
            json!({"action": "set", "name": "clip_eps", "value": 0.3}),
        ),
        (Method::POST, "/api/gae".into(), gae),
        (Method::POST, "/api/demonstrations".into(), demos.clone()),
        (
            Method::PATCH,
            format!("/api/demonstrations/{demo}"),
            json!({"name": "renamed", "shared": true}),
        ),
        (
            Method::POST,
            "/api/instructor/show".into(),
            json!({ "run": run }),
        ),
        (
            Method::POST,
            "/api/instructor/class-run".into(),
            json!({"algo": "bc", "demonstrations": [demo]}),
        ),
        (
            Method::POST,
            "/api/dagger".into(),
            json!({"demonstrations": [demo], "params": {"rounds": 2}}),
        ),
        (
            Method::POST,
            format!("/api/dagger/{session}/labels"),
            json!({"round": 2, "position": 0, "action": 1}),
        ),
        (Method::POST, "/api/bundle".into(), json!({"runs": [run]})),
        (
            Method::PUT,
            "/api/maps/fuzzed".into(),
            json!({"text": "S..\n..G\n"}),
        ),
        (
            Method::PUT,
            "/api/session".into(),
            json!({"display_name": "fuzzed"}),
        ),
        (
            Method::POST,
            "/api/presets/ppo".into(),
            json!({"name": "fuzzed", "query": "clip_eps=0.3"}),
        ),
    ]);
    for (method, path, valid) in &inputs {
        for case in 0..40 {
            let body = mutate(valid, &mut rng).to_string();
            let (status, answer) = send(&server, method.clone(), path, Some(body.clone())).await;
            check_answer(
                &format!("{method} {path} case {case} with {body:.300}"),
                status,
                &answer,
            );
        }
        for raw in ["", "{", "[1,2", "\"text\"", "{\"a\":}", "\u{0}"] {
            let (status, answer) = send(&server, method.clone(), path, Some(raw.to_string())).await;
            check_answer(&format!("{method} {path} with {raw:?}"), status, &answer);
        }
    }
    // Paths: ids of the wrong type, names that walk the file system.
    for path in [
        "/api/runs/..%2F..%2Fetc",
        "/api/demonstrations/abc",
        "/api/demonstrations/-1",
        "/api/dagger/1e9",
        "/api/dagger/abc/export",
        "/recordings/..%2F..%2Fpolicylab.sqlite",
        "/recordings/%2Fetc%2Fpasswd.rrd",
        "/api/presets/..",
        "/static/..%2F..%2FCargo.toml",
    ] {
        let (status, answer) = send(&server, Method::GET, path, None).await;
        assert!((400..500).contains(&status), "{path}: {status} {answer}");
        assert!(
            !answer.contains("[package]") && !answer.contains("SQLite"),
            "{path} leaked a file"
        );
        if path.starts_with("/api/") {
            check_answer(path, status, &answer);
        }
    }
    // A viewer's socket: whatever arrives, it answers with an error and stays up.
    let mut socket = server.socket(&format!("/api/runs/{run}/ws")).await;
    for _ in 0..60 {
        let text = mutate(
            &json!({"action": "set", "name": "clip_eps", "value": 0.2}),
            &mut rng,
        )
        .to_string();
        socket
            .send(Message::Text(text.clone().into()))
            .await
            .unwrap();
        loop {
            let message = socket.next().await.expect("the socket stays up").unwrap();
            let event: Value = serde_json::from_str(message.to_text().unwrap()).unwrap();
            if ["ack", "error"].contains(&event["type"].as_str().unwrap_or_default()) {
                break;
            }
        }
    }
    socket
        .send(Message::Binary(vec![0xff, 0x00].into()))
        .await
        .unwrap();
    socket
        .send(Message::Text(json!({"action": "stop"}).to_string().into()))
        .await
        .unwrap();
    let (status, answer) = send(&server, Method::GET, &format!("/api/runs/{run}"), None).await;
    assert_eq!(status, 200, "{answer}");
}
