//! Demonstrations over HTTP: saved, listed, renamed, exported, imported, deleted, and kept
//! through a crash.

mod common;

use common::{Server, policylab_json_lines};
use serde_json::{Value, json};
use std::sync::{Arc, Mutex};

/// A walk on the 3x3 room from its start: `moves` right, then down to the bottom row.
fn room_walk(moves: usize) -> Value {
    let mut states = vec![0.0];
    let mut acts = Vec::new();
    for step in 0..moves {
        acts.push(if step % 2 == 0 { 1 } else { 3 });
        states.push(if step % 2 == 0 { 1.0 } else { 0.0 });
    }
    acts.extend([2, 2]);
    let last = *states.last().unwrap();
    states.extend([last + 3.0, last + 6.0]);
    let mut rews = vec![0.0; acts.len()];
    *rews.last_mut().unwrap() = 0.5;
    json!({"obs": states.iter().map(|s| [s]).collect::<Vec<_>>(), "acts": acts, "rews": rews, "terminal": false})
}

const ROOM: &str = "S..\n...\n..G\n";

/// The server's JSON API, from one client: each call returns the status and the JSON body.

#[tokio::test]
async fn demonstrations_are_saved_listed_renamed_exported_and_deleted() {
    let server = Server::start();
    let file = json!({"env": "gridworld", "map_text": ROOM, "trajectories": [
        {"name": "first try", "recorded_by": "ada", "obs": [[0.0], [1.0], [2.0], [5.0], [8.0]], "acts": [1, 1, 2, 2], "rews": [0.0, 0.0, 0.0, 1.0], "terminal": true},
        room_walk(2),
    ]});
    let (status, saved) = server.post("/api/demonstrations", file).await;
    assert_eq!(status, 200, "{saved}");
    let ids: Vec<i64> = saved["saved"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_i64().unwrap())
        .collect();
    assert_eq!(ids.len(), 2);
    let (_, listing) = server.get("/api/demonstrations").await;
    let first = listing["demonstrations"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["id"] == ids[0])
        .unwrap()
        .clone();
    assert_eq!(
        (first["name"].as_str(), first["recorded_by"].as_str()),
        (Some("first try"), Some("ada"))
    );
    assert_eq!(
        (
            first["steps"].as_i64(),
            first["episode_return"].as_f64(),
            first["env"].as_str()
        ),
        (Some(4), Some(1.0), Some("gridworld"))
    );
    let (status, _) = server
        .patch(
            &format!("/api/demonstrations/{}", ids[0]),
            json!({"name": "clean run"}),
        )
        .await;
    assert_eq!(status, 200);
    let (_, one) = server.get(&format!("/api/demonstrations/{}", ids[0])).await;
    assert_eq!(one["trajectories"][0]["name"], "clean run");
    assert_eq!(one["trajectories"][0]["acts"], json!([1, 1, 2, 2]));
    // An export is an import: the same file saves two more, identical.
    let path = format!("/api/demonstrations/export?ids={},{}", ids[0], ids[1]);
    let (status, exported) = server.get(&path).await;
    assert_eq!(status, 200, "{exported}");
    assert_eq!(exported["trajectories"][1]["obs"], room_walk(2)["obs"]);
    let (status, again) = server.post("/api/demonstrations", exported.clone()).await;
    assert_eq!(status, 200, "{again}");
    let copy = again["saved"][1].as_i64().unwrap();
    let (_, copied) = server.get(&format!("/api/demonstrations/{copy}")).await;
    assert_eq!(copied["trajectories"][0], exported["trajectories"][1]);
    let (status, _) = server
        .delete(&format!("/api/demonstrations/{}", ids[1]))
        .await;
    assert_eq!(status, 200);
    let (status, gone) = server.get(&format!("/api/demonstrations/{}", ids[1])).await;
    assert_eq!(status, 404, "{gone}");
}

#[tokio::test]
async fn a_bad_import_names_the_field_and_saves_nothing() {
    let server = Server::start();
    let (_, before) = server.get("/api/demonstrations").await;
    let cases = [
        (
            json!({"env": "gridworld", "map_text": ROOM, "trajectories": [room_walk(2), {"obs": [[0.0], [1.0]], "acts": [1, 2], "rews": [0.0, 0.0], "terminal": false}]}),
            "trajectories[1].obs",
        ),
        (
            json!({"env": "gridworld", "map_text": ROOM, "trajectories": [room_walk(0), {"obs": [[0.0], [9.0]], "acts": [1], "rews": [0.0], "terminal": false}]}),
            "trajectories[1].obs[1]",
        ),
        (
            json!({"env": "cartpole", "trajectories": [{"obs": [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]], "acts": [1], "rews": [1.0], "terminal": false}]}),
            "trajectories[0].obs[0]",
        ),
        (
            json!({"env": "cartpole", "trajectories": [{"obs": [[0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]], "acts": [2], "rews": [1.0], "terminal": false}]}),
            "trajectories[0].acts[0]",
        ),
        (
            json!({"env": "gridworld", "map": "atlantis", "trajectories": [room_walk(0)]}),
            "map",
        ),
        (
            json!({"env": "mars", "trajectories": [room_walk(0)]}),
            "env",
        ),
    ];
    for (file, field) in cases {
        let (status, error) = server.post("/api/demonstrations", file).await;
        assert_eq!(
            (status, error["field"].as_str()),
            (400, Some(field)),
            "{error}"
        );
        assert!(!error["error"].as_str().unwrap().is_empty());
    }
    let (_, after) = server.get("/api/demonstrations").await;
    assert_eq!(before, after, "a rejected import saves nothing");
}

#[tokio::test]
async fn every_acknowledged_demonstration_survives_kill_9() {
    let scratch = common::scratch("demos-kill");
    let data = scratch.path().join("data");
    let server = Server::start_in(&data);
    let base = server.url("/api/demonstrations");
    let acknowledged: Arc<Mutex<Vec<(i64, Value)>>> = Arc::default();
    let sender = {
        let acknowledged = Arc::clone(&acknowledged);
        let client = server.client();
        tokio::spawn(async move {
            for moves in 0.. {
                let walk = room_walk(moves % 40);
                let file =
                    json!({"env": "gridworld", "map_text": ROOM, "trajectories": [walk.clone()]});
                let Ok(response) = client.post(&base).json(&file).send().await else {
                    break;
                };
                let Ok(body) = response.json::<Value>().await else {
                    break;
                };
                acknowledged
                    .lock()
                    .unwrap()
                    .push((body["saved"][0].as_i64().unwrap(), walk));
            }
        })
    };
    while acknowledged.lock().unwrap().len() < 40 {
        tokio::time::sleep(std::time::Duration::from_millis(5)).await;
    }
    drop(server); // SIGKILL, with saves still arriving
    sender.await.unwrap();
    let acknowledged = acknowledged.lock().unwrap().clone();
    let server = Server::start_in(&data);
    for (id, walk) in &acknowledged {
        let (status, saved) = server.get(&format!("/api/demonstrations/{id}")).await;
        assert_eq!(
            status, 200,
            "demonstration {id} was acknowledged, then lost"
        );
        let trajectory = &saved["trajectories"][0];
        for field in ["obs", "acts", "rews", "terminal"] {
            assert_eq!(
                trajectory[field], walk[field],
                "demonstration {id}, {field}"
            );
        }
    }
    assert!(acknowledged.len() >= 40);
}

#[tokio::test]
async fn an_exported_file_trains_a_clone_on_the_command_line_on_its_own_map() {
    let server = Server::start();
    let file =
        json!({"env": "gridworld", "map_text": ROOM, "trajectories": [room_walk(0), room_walk(2)]});
    let (_, saved) = server.post("/api/demonstrations", file).await;
    let ids = format!("{},{}", saved["saved"][0], saved["saved"][1]);
    let (_, exported) = server
        .get(&format!("/api/demonstrations/export?ids={ids}"))
        .await;
    let scratch = common::scratch("export");
    let path = scratch.path().join("demonstrations.json");
    std::fs::write(&path, exported.to_string()).unwrap();
    let result =
        policylab_json_lines(&["bc", "--demos", path.to_str().unwrap(), "--json"]).remove(0);
    // 2 + 4 steps; the 3x3 room's nine states, not the default map's.
    assert_eq!(result["labels"], 6);
    assert_eq!(result["policy"].as_array().unwrap().len(), 9);
    let wrong = std::process::Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args([
            "bc",
            "--env",
            "cartpole",
            "--demos",
            path.to_str().unwrap(),
            "--json",
        ])
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&wrong.stderr);
    assert!(
        said.contains("recorded on gridworld, not cartpole"),
        "{said}"
    );
}

#[tokio::test]
async fn the_scripted_experts_file_imports_and_clones() {
    let args = [
        "demonstrate",
        "--map",
        "small",
        "--demonstrations",
        "3",
        "--seed",
        "1",
        "--json",
    ];
    let file = policylab_json_lines(&args).remove(0);
    let server = Server::start();
    let (status, saved) = server.post("/api/demonstrations", file.clone()).await;
    assert_eq!(status, 200, "{saved}");
    let (_, listing) = server.get("/api/demonstrations").await;
    let steps: Vec<i64> = listing["demonstrations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["steps"].as_i64().unwrap())
        .collect();
    // The noiseless expert walks the small map's 8-step shortest way every time.
    assert_eq!(steps, [8, 8, 8]);
    assert_eq!(
        listing["demonstrations"][0]["recorded_by"],
        "scripted expert"
    );
}

/// The next text message of a socket, as JSON.
async fn receive(socket: &mut common::Socket) -> Value {
    use futures_util::StreamExt;
    loop {
        if let Some(Ok(tokio_tungstenite::tungstenite::Message::Text(text))) = socket.next().await {
            return serde_json::from_str(&text).unwrap();
        }
    }
}

#[tokio::test]
async fn a_demonstration_played_key_by_key_over_the_websocket_saves_as_recorded() {
    use futures_util::SinkExt;
    use tokio_tungstenite::tungstenite::Message;
    let server = Server::start();
    let mut socket = server
        .socket("/api/play/ws?env=gridworld&map=small&seed=0")
        .await;
    let first = receive(&mut socket).await;
    assert_eq!(
        (first["steps"].as_u64(), first["view"]["kind"].as_str()),
        (Some(0), Some("agent"))
    );
    let mut exchange = async |message: Value| -> Value {
        socket
            .send(Message::Text(message.to_string().into()))
            .await
            .unwrap();
        receive(&mut socket).await
    };
    let refused = exchange(json!({"type": "step", "action": 7})).await;
    assert!(
        refused["error"].as_str().unwrap().contains("out of range"),
        "{refused}"
    );
    let garbled = exchange(json!({"type": "jump"})).await;
    assert!(
        garbled["error"]
            .as_str()
            .unwrap()
            .contains("\"type\": \"step\""),
        "{garbled}"
    );
    // The small map's shortest way, one key press at a time.
    let mut last = Value::Null;
    for action in [1, 1, 2, 2, 2, 2, 1, 1] {
        last = exchange(json!({"type": "step", "action": action})).await;
    }
    assert_eq!(
        (last["ended"].as_bool(), last["episode_return"].as_f64()),
        (Some(true), Some(1.0)),
        "{last}"
    );
    let trajectory = last["trajectory"].clone();
    assert_eq!(trajectory["acts"], json!([1, 1, 2, 2, 2, 2, 1, 1]));
    let after = exchange(json!({"type": "step", "action": 1})).await;
    assert!(
        after["error"].as_str().unwrap().contains("ended"),
        "{after}"
    );
    let fresh = exchange(json!({"type": "reset"})).await;
    assert_eq!(fresh["steps"], 0);
    let file = json!({"env": "gridworld", "map": "small", "trajectories": [trajectory]});
    let (status, saved) = server.post("/api/demonstrations", file).await;
    assert_eq!(
        status, 200,
        "the page's recording is a valid demonstration: {saved}"
    );
}

#[tokio::test]
async fn a_clone_learns_from_saved_demonstrations_and_its_bundle_reruns_it() {
    let server = Server::start_with(&["--no-rerun"]);
    let file = policylab_json_lines(&[
        "demonstrate",
        "--map",
        "small",
        "--demonstrations",
        "3",
        "--expert_noise",
        "0.3",
        "--seed",
        "5",
    ])
    .remove(0);
    let (status, saved) = server.post("/api/demonstrations", file.clone()).await;
    assert_eq!(status, 200, "{saved}");
    let ids = saved["saved"].clone();
    let body = json!({"env": "gridworld", "map": "small", "algo": "bc", "demonstrations": ids, "params": {"evaluation_episodes": 5}, "seed": 3});
    let events = server.run_to_its_end(&body).await;
    let id = events[0]["run"]["id"].as_str().unwrap().to_string();
    let last = &events.iter().rfind(|e| e["type"] == "metrics").unwrap()["report"];
    // The clone learned from exactly those episodes: their labels and their mean return.
    let trajectories = file["trajectories"].as_array().unwrap();
    let returns: Vec<f64> = trajectories
        .iter()
        .map(|t| {
            t["rews"]
                .as_array()
                .unwrap()
                .iter()
                .map(|r| r.as_f64().unwrap())
                .sum()
        })
        .collect();
    let mean = returns.iter().sum::<f64>() / returns.len() as f64;
    assert!(
        (last["demonstrator_return"].as_f64().unwrap() - mean).abs() < 1e-12,
        "{last}"
    );
    let labels: usize = trajectories
        .iter()
        .map(|t| t["acts"].as_array().unwrap().len())
        .sum();
    assert_eq!(last["labels"], labels);

    // The bundle carries the demonstrations, and its command line reruns the same clone.
    let mut bundle = server.bundle(&[&id]).await;
    let command = bundle.text(&format!("{id}/command.txt"));
    assert!(command.contains("--demos demonstrations.json"), "{command}");
    let scratch = common::scratch("bundle-demos");
    let carried = scratch.path().join("demonstrations.json");
    std::fs::write(&carried, bundle.text(&format!("{id}/demonstrations.json"))).unwrap();
    let args: Vec<String> = command
        .split_whitespace()
        .skip(1)
        .map(|word| match word {
            "demonstrations.json" => carried.display().to_string(),
            other => other.to_string(),
        })
        .collect();
    let lines = policylab_json_lines(&args);
    let rerun = &lines[lines.len() - 2]["report"];
    assert_eq!(rerun["clone_return"], last["clone_return"], "{command}");
    assert_eq!(rerun["demonstrator_return"], last["demonstrator_return"]);

    // Demonstrations only where they fit: bc, the map they were recorded on, ids that exist.
    for (change, field) in [
        (json!({"map": "maze"}), "demonstrations"),
        (json!({"algo": "dagger"}), "demonstrations"),
        (json!({"demonstrations": []}), "demonstrations"),
    ] {
        let mut refused = body.clone();
        for (key, value) in change.as_object().unwrap() {
            refused[key] = value.clone();
        }
        let (status, error) = server.post("/api/runs", refused).await;
        assert_eq!(
            (status, error["field"].as_str()),
            (400, Some(field)),
            "{change}: {error}"
        );
    }
    let mut missing = body.clone();
    missing["demonstrations"] = json!([987_654]);
    let (status, error) = server.post("/api/runs", missing).await;
    assert_eq!(status, 404, "{error}");
}

/// Labels one state of a DAgger session: the status and the session as the reply shows it.
async fn label(server: &Server, id: i64, round: u64, position: u64, action: u64) -> (u16, Value) {
    let body = json!({"round": round, "position": position, "action": action});
    server.post(&format!("/api/dagger/{id}/labels"), body).await
}

#[tokio::test]
async fn a_students_dagger_labels_survive_kill_9_and_the_round_resumes_where_it_stopped() {
    let scratch = common::scratch("dagger-kill");
    let data = scratch.path().join("data");
    let server = Server::start_in(&data);
    let file = policylab_json_lines(&["demonstrate", "--map", "station", "--demonstrations", "1"])
        .remove(0);
    let demonstrated = file["trajectories"][0]["acts"].as_array().unwrap().len();
    let (_, saved) = server.post("/api/demonstrations", file).await;
    let body = json!({"demonstrations": saved["saved"], "params": {"rounds": 3, "labels_per_round": 5}, "seed": 4});
    let (status, session) = server.post("/api/dagger", body).await;
    assert_eq!(status, 200, "{session}");
    let id = session["id"].as_i64().unwrap();
    // Round 1 is the demonstration itself; round 2 asks about 5 of the learner's own states.
    assert_eq!(session["rounds"][0]["dataset_size"], demonstrated);
    assert_eq!(session["pending"]["round"], 2);
    assert_eq!(session["pending"]["asked"], 5);
    let mut shown = session;
    for position in 0..3 {
        let (status, next) = label(&server, id, 2, position, position % 4).await;
        assert_eq!(status, 200, "{next}");
        shown = next;
    }
    let waiting = shown["pending"].clone();
    assert_eq!(
        (&waiting["position"], &waiting["labelled"]),
        (&json!(3), &json!(3))
    );

    drop(server); // SIGKILL
    let server = Server::start_in(&data);
    let (_, resumed) = server.get(&format!("/api/dagger/{id}")).await;
    assert_eq!(
        resumed["pending"], waiting,
        "the same state, with 3 labels kept"
    );
    for position in 3..5 {
        label(&server, id, 2, position, 1).await;
    }
    let (_, after) = server.get(&format!("/api/dagger/{id}")).await;
    let round = &after["rounds"][1];
    assert_eq!((&round["round"], &round["labels"]), (&json!(2), &json!(5)));
    assert_eq!(round["dataset_size"], demonstrated + 5);
    assert_eq!(
        (&after["pending"]["round"], &after["pending"]["position"]),
        (&json!(3), &json!(0))
    );

    // Refused, naming the field: a finished round, a state never asked, an action that is not
    // one; a state labelled twice is a conflict.
    for (bad, field) in [
        ((2, 0, 1), "round"),
        ((3, 9, 1), "position"),
        ((3, 0, 4), "action"),
    ] {
        let (status, error) = label(&server, id, bad.0, bad.1, bad.2).await;
        assert_eq!(
            (status, error["field"].as_str()),
            (400, Some(field)),
            "{error}"
        );
    }
    label(&server, id, 3, 0, 2).await;
    let (status, error) = label(&server, id, 3, 0, 2).await;
    assert_eq!(status, 409, "{error}");
    for position in 1..5 {
        label(&server, id, 3, position, 0).await;
    }
    let (_, done) = server.get(&format!("/api/dagger/{id}")).await;
    assert_eq!(done["rounds"].as_array().unwrap().len(), 3);
    assert!(done["pending"].is_null(), "{done}");
    let (status, _) = label(&server, id, 3, 0, 0).await;
    assert_eq!(status, 409);
    // The finished session is a Rerun recording, listed with the runs'.
    let (_, recordings) = server.get("/api/recordings").await;
    let recorded = recordings["recordings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["recording"]["id"] == format!("dagger-session-{id}"))
        .unwrap_or_else(|| panic!("{recordings}"));
    assert_eq!(recorded["recording"]["steps"], 3, "{recorded}");
    assert_eq!(
        recorded["recording"]["final_return"],
        done["rounds"][2]["learner_return"]
    );
    assert!(recorded["bytes"].as_u64().unwrap() > 0);
    // The exported session replays on the command line to the same rounds.
    let (_, exported) = server.get(&format!("/api/dagger/{id}/export")).await;
    let file = data.join("session.json");
    std::fs::write(&file, exported.to_string()).unwrap();
    let replayed = policylab_json_lines(&["dagger", "--student", file.to_str().unwrap(), "--json"]);
    assert_eq!(replayed[0]["rounds"], done["rounds"]);
    let (status, error) = server
        .post("/api/dagger", json!({"demonstrations": []}))
        .await;
    assert_eq!(
        (status, error["field"].as_str()),
        (400, Some("demonstrations"))
    );
    let (status, _) = server.get("/api/dagger/987654").await;
    assert_eq!(status, 404);
}

/// A session of its own that saves the scripted expert's demonstrations of `map`; the session
/// and the ids it got.
async fn a_student_saves(
    server: &Server,
    name: &str,
    map: &str,
    seed: u64,
) -> (String, Value, Value) {
    let (student, client) = common::named_session(server, name).await;
    let file = policylab_json_lines(&[
        "demonstrate",
        "--map",
        map,
        "--demonstrations",
        "2",
        "--expert_noise",
        "0.3",
        "--seed",
        &seed.to_string(),
    ])
    .remove(0);
    let saved = common::json_of(client.post(server.url("/api/demonstrations")).json(&file)).await;
    (student, saved["saved"].clone(), file)
}

async fn share(server: &Server, session: &str, id: &Value) -> u16 {
    common::client_of(session)
        .patch(server.url(&format!("/api/demonstrations/{id}")))
        .json(&json!({ "shared": true }))
        .send()
        .await
        .unwrap()
        .status()
        .as_u16()
}

/// Students share demonstrations with the class; the instructor sees those, and only those,
/// under the students' names, and trains one clone on two students' episodes together, shown
/// to the class: it learns from exactly the pooled labels.
#[tokio::test]
async fn the_class_as_the_expert_pools_shared_demonstrations_into_one_shown_run() {
    let server = Server::start_with(&["--no-rerun"]);
    let (ada, ada_ids, ada_file) = a_student_saves(&server, "Ada", "small", 1).await;
    let (alan, alan_ids, alan_file) = a_student_saves(&server, "Alan", "small", 2).await;
    let (grace, grace_ids, _) = a_student_saves(&server, "Grace", "maze", 3).await;
    let (_, private_ids, _) = a_student_saves(&server, "Barbara", "small", 4).await;
    for (session, ids) in [(&ada, &ada_ids), (&alan, &alan_ids), (&grace, &grace_ids)] {
        for id in ids.as_array().unwrap() {
            assert_eq!(share(&server, session, id).await, 200);
        }
    }
    assert_eq!(
        share(&server, &ada, &private_ids[0]).await,
        404,
        "only its owner shares it"
    );

    let instructor = common::client_of(&policylab::random_id());
    let as_instructor = |request: reqwest::RequestBuilder| {
        request.header("x-instructor-token", &server.instructor_token)
    };
    let listed = common::json_of(as_instructor(
        instructor.get(server.url("/api/instructor/demonstrations")),
    ))
    .await;
    let rows = listed["demonstrations"].as_array().unwrap();
    let students: Vec<&str> = rows
        .iter()
        .map(|d| d["student"].as_str().unwrap())
        .collect();
    assert_eq!(students, ["Ada", "Ada", "Alan", "Alan", "Grace", "Grace"]);
    let nobody = server
        .client()
        .get(server.url("/api/instructor/demonstrations"))
        .send()
        .await
        .unwrap();
    assert_eq!(nobody.status(), 404);

    let class_run = |body: Value| {
        as_instructor(instructor.post(server.url("/api/instructor/class-run")))
            .json(&body)
            .send()
    };
    let pooled: Vec<Value> = [&ada_ids, &alan_ids]
        .iter()
        .flat_map(|ids| ids.as_array().unwrap().clone())
        .collect();
    for (body, status, field) in [
        (
            json!({"algo": "gail", "demonstrations": pooled}),
            400,
            Some("algo"),
        ),
        (
            json!({"algo": "bc", "demonstrations": [ada_ids[0], grace_ids[0]]}),
            400,
            Some("demonstrations"),
        ),
        (
            json!({"algo": "bc", "demonstrations": [private_ids[0]]}),
            404,
            None,
        ),
    ] {
        let response = class_run(body.clone()).await.unwrap();
        let code = response.status().as_u16();
        let error: Value = response.json().await.unwrap();
        assert_eq!(
            (code, error["field"].as_str()),
            (status, field),
            "{body}: {error}"
        );
    }
    let created = class_run(json!({"algo": "bc", "demonstrations": pooled}))
        .await
        .unwrap();
    assert_eq!(created.status(), 201);
    let id = created.json::<Value>().await.unwrap()["id"].clone();
    let shown = common::json_of(server.client().get(server.url("/api/shown"))).await;
    assert_eq!(shown["run"]["id"], id);

    // Any student follows it to its end; its last report counts the pooled labels.
    let mut socket = server.socket_of(&grace, "/api/shown/ws").await.unwrap();
    let mut last = Value::Null;
    loop {
        let event = receive(&mut socket).await;
        match event["type"].as_str() {
            Some("metrics") => last = event["report"].clone(),
            Some("state")
                if ["finished", "failed", "stopped"]
                    .contains(&event["state"].as_str().unwrap()) =>
            {
                assert_eq!(event["state"], "finished", "{event}");
                break;
            }
            _ => {}
        }
    }
    let labels: usize = [&ada_file, &alan_file]
        .iter()
        .flat_map(|file| file["trajectories"].as_array().unwrap())
        .map(|t| t["acts"].as_array().unwrap().len())
        .sum();
    assert_eq!(last["labels"], labels, "{last}");
}
