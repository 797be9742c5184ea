//! What the labs compute in one request: the GAE calculator and the exact theory labs, the same as on the command line.

use super::*;

#[tokio::test]
async fn the_gae_endpoint_is_the_same_calculator_as_the_command() {
    let server = Server::start();
    let rollout = json!({"rewards": [1.0, 1.0], "values": [0.0, 0.0], "terminated": [false, true], "truncated": [false, false],
        "final_value": [0.0, 0.0], "last_value": 5.0, "gamma": 0.5, "lambda": 1.0});
    let (status, estimate) = server.post("/api/gae", rollout).await;
    assert_eq!(status, 200);
    // Terminated at the second step: the last value is never used; A_0 = 1 + 0.5 * 1.
    assert_eq!(estimate["advantages"], json!([1.5, 1.0]));
    let (status, error) = server.post("/api/gae", json!({"rewards": [1.0]})).await;
    assert_eq!(status, 400);
    assert!(error["error"].as_str().unwrap().contains("not valid"));
}

#[tokio::test]
async fn a_theory_lab_answers_over_http_as_on_the_command_line() {
    let server = Server::start_with(&["--no-rerun"]);
    let body = json!({"map": "two_goals", "params": {"gamma": 0.8}});
    let (status, figures) = server.post("/api/theory/surrogate", body).await;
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

    let (status, error) = server
        .post("/api/theory/is", json!({"params": {"horizon": 500}}))
        .await;
    assert_eq!(status, 400);
    assert_eq!(
        (error["field"].as_str(), error["allowed"].as_str()),
        (Some("params.horizon"), Some("1 to 200"))
    );
    let (status, error) = server.post("/api/theory/magic", json!({})).await;
    assert_eq!((status, error["field"].as_str()), (400, Some("lab")));
    let (status, error) = server
        .post("/api/theory/surrogate", json!({"map": "atlantis"}))
        .await;
    assert_eq!((status, error["field"].as_str()), (400, Some("map")));
    let (_, schema) = server.get("/api/theory/clip/schema").await;
    let names: Vec<&str> = schema["params"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["clip_eps", "updates"]);
}
