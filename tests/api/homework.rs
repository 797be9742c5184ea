//! Homework over HTTP: tasks completed by a session's own runs and answers, checked by the
//! server; the instructor's sheet and CSV; a submission verified by rerunning its runs, and
//! refused, naming the run, once a metric in it is edited.

use super::*;

const ASSIGNMENT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/homework.toml");

fn start() -> Server {
    Server::start_with(&["--no-rerun", "--assignment", ASSIGNMENT])
}

/// Each task's status by id, as `/api/homework` gives it to `client`.
async fn statuses(server: &Server, client: &reqwest::Client) -> Vec<(String, String)> {
    let homework = common::json_of(client.get(server.url("/api/homework"))).await;
    homework["tasks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| {
            (
                t["id"].as_str().unwrap().into(),
                t["status"].as_str().unwrap().into(),
            )
        })
        .collect()
}

fn status_of<'a>(statuses: &'a [(String, String)], task: &str) -> &'a str {
    &statuses.iter().find(|(id, _)| id == task).unwrap().1
}

async fn task(server: &Server, client: &reqwest::Client, id: &str) -> Value {
    let homework = common::json_of(client.get(server.url("/api/homework"))).await;
    homework["tasks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["id"] == id)
        .unwrap()
        .clone()
}

/// The exact variance the IS lab computes for the task's setting, as the lab's page reads it.
async fn exact_variance(server: &Server) -> f64 {
    let body = json!({"map": "small", "params": {"mix": 0.3, "horizon": 20}});
    let figures = server.post_json("/api/theory/is", &body).await;
    figures["horizons"][19]["exact_variance"].as_f64().unwrap()
}

fn instructor(server: &Server, path: &str) -> reqwest::RequestBuilder {
    reqwest::Client::new()
        .get(server.url(path))
        .header("x-instructor-token", &server.instructor_token)
}

#[tokio::test]
async fn a_task_is_done_by_the_sessions_own_evidence_and_by_no_request_that_claims_it() {
    let server = start();
    server.go_by("Ada").await;
    let (_, bob) = common::named_session(&server, "Bob").await;
    let ada = server.client();
    assert!(
        statuses(&server, &ada)
            .await
            .iter()
            .all(|(_, s)| s == "todo")
    );

    // Requests that claim a task are refused, and change nothing.
    let claim = json!({"status": "done", "tasks": [{"id": "short-ppo", "status": "done"}]});
    for method in [Method::POST, Method::PUT, Method::PATCH] {
        let response = ada
            .request(method.clone(), server.url("/api/homework"))
            .json(&claim)
            .send()
            .await
            .unwrap();
        assert_eq!(response.status(), 405, "{method} /api/homework");
    }
    let refused = refused_answer(&server, "short-ppo", json!(1)).await;
    assert!(refused.contains("takes no answer"), "{refused}");
    let (status, _) = server
        .post("/api/homework/short-ppo", json!({"status": "done"}))
        .await;
    assert!(status == 404 || status == 405, "{status}");

    // A run stopped before its end does not count where the task wants it run to its end.
    let short =
        json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 8192}, "seed": 2});
    let stopped = server.create_run(&short).await;
    server.stop_run(&stopped).await;
    server.events_until_over(&stopped).await;
    assert_eq!(
        status_of(&statuses(&server, &ada).await, "short-ppo"),
        "todo"
    );
    // Nor does one started outside the task's range of steps.
    let long = json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 10240}});
    server.run_to_its_end(&long).await;
    assert_eq!(
        status_of(&statuses(&server, &ada).await, "short-ppo"),
        "todo"
    );

    // Run to its end, it does; the task links the run and its recording.
    let finished = server.create_run(&short).await;
    server.events_until_over(&finished).await;
    let done = task(&server, &ada, "short-ppo").await;
    assert_eq!(done["status"], "done", "{done}");
    assert_eq!(done["evidence"][0]["id"], finished.as_str());
    let recording = done["evidence"][0]["href"].as_str().unwrap();
    let opened = reqwest::get(server.url(recording)).await.unwrap();
    assert_eq!(opened.status(), 200, "the recording opens from its link");

    let vi = json!({"env": "gridworld", "map": "small", "algo": "value-iteration"});
    server.run_to_its_end(&vi).await;
    let mine = statuses(&server, &ada).await;
    assert_eq!(status_of(&mine, "value-iteration-converges"), "done");
    // Another session's tasks are its own.
    let theirs = statuses(&server, &bob).await;
    assert!(theirs.iter().all(|(_, s)| s == "todo"), "{theirs:?}");
}

#[tokio::test]
async fn an_answer_is_checked_against_the_labs_own_computation_with_the_tasks_tolerance() {
    let server = start();
    let exact = exact_variance(&server).await;
    let (status, wrong) = server
        .post(
            "/api/homework/weight-variance/answer",
            json!({"value": exact * 1.05}),
        )
        .await;
    assert_eq!(status, 200, "{wrong}");
    assert_eq!(wrong["status"], "wrong");
    let checked = wrong["checked"].as_str().unwrap();
    assert!(
        checked.contains("the exact variance of w at T = 20")
            && checked.contains("within 2%")
            && checked.contains("mix = 0.3"),
        "{checked}"
    );
    let (_, right) = server
        .post(
            "/api/homework/weight-variance/answer",
            json!({"value": exact * 1.01}),
        )
        .await;
    assert_eq!(right["status"], "done", "{right}");
    let refused = refused_answer(&server, "weight-variance", json!("a lot")).await;
    assert!(refused.contains("value: invalid type"), "{refused}");
    let refused = refused_answer(&server, "no-such-task", json!(1)).await;
    assert!(refused.contains("no task 'no-such-task'"), "{refused}");
}

/// Why the server refuses, with a 400, the answer `value` to `task`.
async fn refused_answer(server: &Server, task: &str, value: Value) -> String {
    let path = format!("/api/homework/{task}/answer");
    let (status, refused) = server.post(&path, json!({ "value": value })).await;
    assert_eq!(status, 400, "{refused}");
    refused["error"].as_str().unwrap().to_string()
}

/// The cells of the instructor's sheet for `student`: task id to (status, points earned).
fn row_of(sheet: &Value, name: &str) -> Vec<(String, String, u64)> {
    let student = sheet["students"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == name)
        .unwrap_or_else(|| panic!("no row {name} in {sheet}"));
    student["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (
                c["id"].as_str().unwrap().to_string(),
                c["status"].as_str().unwrap().to_string(),
                c["earned"].as_u64().unwrap(),
            )
        })
        .collect()
}

/// `policylab homework check FILE --json` against the test assignment: the process and its report.
fn check_submission(file: &std::path::Path) -> (std::process::Output, Value) {
    let args = [
        "homework",
        "check",
        file.to_str().unwrap(),
        "--assignment",
        ASSIGNMENT,
        "--json",
    ];
    let checked = common::policylab(&args);
    let report = serde_json::from_slice(&checked.stdout).unwrap();
    (checked, report)
}

async fn gradebook_csv(server: &Server) -> String {
    instructor(server, "/api/instructor/gradebook.csv")
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap()
}

#[tokio::test]
async fn the_grade_sheet_and_its_csv_agree_with_each_sessions_tasks_and_a_submission_verifies() {
    let server = start();
    server.go_by("Ada").await;
    let (_, bob) = common::named_session(&server, "Bob").await;
    let short =
        json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 4096}, "seed": 5});
    let run = server.create_run(&short).await;
    server.events_until_over(&run).await;
    let exact = exact_variance(&server).await;
    let (_, _) = server
        .post(
            "/api/homework/weight-variance/answer",
            json!({"value": exact}),
        )
        .await;
    let (_, _) = common::status_and_json(
        bob.post(server.url("/api/homework/weight-variance/answer"))
            .json(&json!({"value": 0.0}))
            .send()
            .await
            .unwrap(),
    )
    .await;

    // Students see none of it.
    assert_eq!(
        server
            .client()
            .get(server.url("/api/instructor/gradebook.csv"))
            .send()
            .await
            .unwrap()
            .status(),
        404
    );
    let sheet: Value = instructor(&server, "/api/instructor/gradebook")
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    for (name, client) in [("Ada", server.client()), ("Bob", bob.clone())] {
        let cells = row_of(&sheet, name);
        let seen = statuses(&server, &client).await;
        let from_sheet: Vec<(String, String)> = cells
            .iter()
            .map(|(id, s, _)| (id.clone(), s.clone()))
            .collect();
        assert_eq!(from_sheet, seen, "{name}'s row is what {name} sees");
    }
    assert_eq!(
        row_of(&sheet, "Ada")
            .iter()
            .map(|c| c.2)
            .collect::<Vec<_>>(),
        [0, 2, 5]
    );
    assert_eq!(row_of(&sheet, "Bob")[2].1, "wrong");
    let csv = gradebook_csv(&server).await;
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "student,value-iteration-converges,short-ppo,weight-variance,total"
    );
    assert!(lines.contains(&"Ada,0,2,5,7"), "{csv}");
    assert!(lines.contains(&"Bob,0,0,0,0"), "{csv}");

    // Ada's submission verifies on the command line, and again when the instructor imports it.
    let zip = server
        .client()
        .get(server.url("/api/homework/submission"))
        .send()
        .await
        .unwrap()
        .bytes()
        .await
        .unwrap()
        .to_vec();
    let file = server.data.join("ada-submission.zip");
    std::fs::write(&file, &zip).unwrap();
    let (checked, report) = check_submission(&file);
    assert!(
        checked.status.success(),
        "{}",
        String::from_utf8_lossy(&checked.stderr)
    );
    assert_eq!(report["verified"], true, "{report}");
    assert_eq!(report["points"], 7);
    assert_eq!(report["runs"][0]["id"], run.as_str());

    let imported: Value = reqwest::Client::new()
        .post(server.url("/api/instructor/submissions"))
        .header("x-instructor-token", &server.instructor_token)
        .header("content-type", "application/zip")
        .body(zip.clone())
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(imported["verified"], true, "{imported}");
    let csv = gradebook_csv(&server).await;
    assert!(
        csv.contains("\"Ada (submission, verified)\",0,2,5,7"),
        "{csv}"
    );

    // One metric edited by hand: refused, naming the run.
    let edited = edit_one_metric(&zip, &run);
    let file = server.data.join("ada-edited.zip");
    std::fs::write(&file, &edited).unwrap();
    let (checked, report) = check_submission(&file);
    assert!(!checked.status.success(), "an edited submission is refused");
    assert_eq!(report["verified"], false);
    let refusal = report["refused"][0].as_str().unwrap();
    assert!(refusal.contains(&format!("run {run}")), "{refusal}");
    assert!(String::from_utf8_lossy(&checked.stderr).contains(&run));
    assert_eq!(
        report["points"], 5,
        "the edited run earns nothing; the answer still does"
    );
}

/// The submission with the first update's value loss of run `id` changed in its metrics.
fn edit_one_metric(zip: &[u8], id: &str) -> Vec<u8> {
    use std::io::{Read, Write};
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(zip.to_vec())).unwrap();
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let target = format!("runs/{id}/metrics.csv");
    for index in 0..archive.len() {
        let mut entry = archive.by_index(index).unwrap();
        let name = entry.name().unwrap().to_string();
        let mut text = String::new();
        entry.read_to_string(&mut text).unwrap();
        if name == target {
            let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
            let header: Vec<&str> = lines[0].split(',').collect();
            let column = header.iter().position(|c| *c == "value_loss").unwrap();
            let mut cells: Vec<String> = lines[1].split(',').map(str::to_string).collect();
            let value: f64 = cells[column].parse().unwrap();
            cells[column] = (value * 0.9).to_string();
            lines[1] = cells.join(",");
            text = lines.join("\n") + "\n";
        }
        out.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        out.write_all(text.as_bytes()).unwrap();
    }
    out.finish().unwrap().into_inner()
}

/// Labels every state DAgger asks about until `rounds` rounds after the first are labelled.
async fn label_dagger_rounds(server: &Server, demonstrations: &Value, rounds: u64) {
    let params = json!({"rounds": rounds + 1, "labels_per_round": 4});
    let body = json!({"demonstrations": demonstrations, "params": params});
    let mut shown = server.post_json("/api/dagger", &body).await;
    let id = shown["id"].as_i64().unwrap();
    while !shown["pending"].is_null() {
        let pending = &shown["pending"];
        let label =
            json!({"round": pending["round"], "position": pending["position"], "action": 1});
        shown = server
            .post_json(&format!("/api/dagger/{id}/labels"), &label)
            .await;
    }
}

/// The lecture's own assignment can be done in full at the labs' defaults: every task that is
/// not a number read off a page is marked done by the server's check of runs, demonstrations
/// and labels made as its question says (PPO, TRPO, GAIL and IRL at their defaults, the clip
/// range narrowed to 0.0005 on seeds 0 to 2, three demonstrations cloned, three DAgger rounds).
#[tokio::test]
async fn every_task_of_the_lectures_assignment_can_be_done_as_its_question_says() {
    let server = Server::start_with(&["--no-rerun"]);
    for seed in 0..3 {
        let defaults = json!({"env": "cartpole", "algo": "ppo-clip", "seed": seed});
        server.run_to_its_end(&defaults).await;
        let narrow = json!({"env": "cartpole", "algo": "ppo-clip", "seed": seed, "params": {"clip_eps": 0.0005}});
        server.run_to_its_end(&narrow).await;
    }
    for run in [
        json!({"env": "cartpole", "algo": "trpo"}),
        json!({"env": "gridworld", "map": "maze", "algo": "gail"}),
        json!({"env": "gridworld", "map": "small", "algo": "irl"}),
    ] {
        server.run_to_its_end(&run).await;
    }
    let file = common::scripted_demonstrations("small", 3);
    let saved = server.post_json("/api/demonstrations", &file).await;
    let clone = json!({"env": "gridworld", "map": "small", "algo": "bc",
        "demonstrations": saved["saved"], "params": {"tabular_clone": 1}});
    server.run_to_its_end(&clone).await;
    label_dagger_rounds(&server, &saved["saved"], 3).await;

    let homework = common::json_of(server.client().get(server.url("/api/homework"))).await;
    let tasks = homework["tasks"].as_array().unwrap();
    let undone: Vec<String> = tasks
        .iter()
        .filter(|t| t["answer"] == false && t["status"] != "done")
        .map(|t| format!("{}: {}", t["id"], t["checked"]))
        .collect();
    assert!(undone.is_empty(), "{undone:#?}");
    assert_eq!(tasks.iter().filter(|t| t["answer"] == false).count(), 8);
}
