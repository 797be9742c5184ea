//! The instructor: every session's runs, a run shown to the class, and each student's work.

use super::*;

async fn bytes_of(client: &reqwest::Client, url: String) -> Vec<u8> {
    let response = client.get(url).send().await.unwrap();
    assert_eq!(response.status(), 200);
    response.bytes().await.unwrap().to_vec()
}

/// The instructor's link (printed at start) opens the class's runs, every session's with the
/// name it goes by, and ends any of them; without the token none of it is there.
#[tokio::test]
async fn the_instructor_sees_every_sessions_runs_and_ends_any_and_nobody_else_can() {
    let server = Server::start_with(&["--no-rerun"]);
    server.go_by("Ada").await;
    let mine = server.create_run(&long_run()).await;
    let other = common::client_of(&policylab::random_id());
    let theirs: Value = common::json_of(
        other
            .post(server.url("/api/runs"))
            .json(&json!({"env": "gridworld", "map": "small", "algo": "value-iteration"})),
    )
    .await;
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
    let (status, _) = server
        .post(&format!("/api/instructor/runs/{mine}/stop"), json!({}))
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
    let class: Value = common::json_of(
        instructor
            .get(server.url("/api/instructor/runs"))
            .header("cookie", &cookie),
    )
    .await;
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
    server.go_by("Ada").await;
    let shown = server.create_run(&long_run()).await;
    let show = |run: Value| {
        server
            .client()
            .post(server.url("/api/instructor/show"))
            .header("x-instructor-token", &server.instructor_token)
            .json(&json!({ "run": run }))
            .send()
    };
    let (status, _) = server
        .post("/api/instructor/show", json!({"run": shown}))
        .await;
    assert_eq!(status, 404, "a student cannot show a run");
    let refused = common::status_and_json(show(json!("run-nope")).await.unwrap()).await;
    assert_eq!((refused.0, refused.1["field"].as_str()), (400, Some("run")));
    let (_, nothing) = server.get("/api/shown").await;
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
    let (_, run) = server.get(&format!("/api/runs/{shown}")).await;
    assert_ne!(run["state"], "stopped");
    // The student still cannot reach the run as their own.
    let theirs = common::client_of(&student)
        .get(server.url(&format!("/api/runs/{shown}")))
        .send()
        .await
        .unwrap();
    assert_eq!(theirs.status(), 404);

    assert_eq!(show(Value::Null).await.unwrap().status(), 200);
    let (_, nothing) = server.get("/api/shown").await;
    assert_eq!(nothing["run"], Value::Null);
}

/// A student downloads all their work as one zip: a run still in memory and one that has left
/// it (its command kept from when it ended), both recordings byte for byte, every
/// demonstration as its export, the saved map and the preset; nothing of another session's.
/// The instructor's "who has what" counts the same.
#[tokio::test]
async fn a_student_downloads_all_their_work_and_the_instructor_sees_who_has_what() {
    let server = Server::start_with(&["--no-rerun", "--forget-runs-after-seconds", "1"]);
    let client = server.client();
    server.go_by("Ada").await;
    let room = "S..\n.#.\n..G\n";
    let (status, _) = server.put("/api/maps/room", json!({"text": room})).await;
    assert_eq!(status, 200);
    let (status, _) = server
        .post(
            "/api/presets/ppo",
            json!({"name": "wide", "query": "?clip_eps=0.7"}),
        )
        .await;
    assert_eq!(status, 200);
    let file =
        common::policylab_json_lines(&["demonstrate", "--map", "small", "--demonstrations", "2"])
            .remove(0);
    let (status, saved) = server.post("/api/demonstrations", file).await;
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
    let (status, _) = server.get(&format!("/api/runs/{ended}")).await;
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
    let (_, maps) = server.get("/api/maps").await;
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
    let (_, listed_presets) = server.get("/api/presets/ppo").await;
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

    let (_, listed) = server.get("/api/recordings").await;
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
