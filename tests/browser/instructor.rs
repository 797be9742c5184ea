//! The instructor's page and the class following a shown run.

use super::*;

/// Starts `body` as a run of a session called `name`; that session and the run's id.
async fn run_of_a_student(server: &Server, name: &str, body: Value) -> (String, String) {
    let (student, client) = common::named_session(server, name).await;
    let created = common::json_of(client.post(server.url("/api/runs")).json(&body)).await;
    (student, created["id"].as_str().unwrap().to_string())
}

/// The scripted expert's demonstrations of `map`, as the command line exports them.
fn policylab_demonstrations(map: &str) -> Value {
    let output = Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args([
            "demonstrate",
            "--map",
            map,
            "--demonstrations",
            "1",
            "--json",
        ])
        .output()
        .unwrap();
    serde_json::from_slice(&output.stdout).unwrap()
}

/// The class's runs as the instructor's API lists them, once `finished` of them are over.
async fn class_once_finished(server: &Server, finished: usize) -> Value {
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let class = common::json_of(
            server
                .client()
                .get(server.url("/api/instructor/runs"))
                .header("x-instructor-token", &server.instructor_token),
        )
        .await;
        let runs = class["runs"].as_array().unwrap();
        if runs.iter().filter(|r| r["state"] == "finished").count() == finished {
            return class;
        }
        assert!(
            Instant::now() < deadline,
            "the class's runs never finished: {class}"
        );
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
}

/// The instructor's page, once it lists `runs` runs of the class.
async fn instructor_page_listing(client: &Client, server: &Server, runs: usize) {
    client
        .goto(&server.url(&format!("/instructor?token={}", server.instructor_token)))
        .await
        .unwrap();
    wait_for(
        client,
        &format!("return document.querySelectorAll('#class-runs tr[data-run]').length === {runs}"),
        "the class's runs",
    )
    .await;
}

/// The instructor's page lists the class's runs under the students' names, and its chart
/// opens on the parameter the class varied, plotting each run's epsilon against its last mean
/// return, the server's own numbers.
#[tokio::test]
async fn instructor_page_charts_the_class_by_what_it_varied_with_the_servers_numbers() {
    let (_turn, server, _driver, client) = session().await.parts();
    for (name, epsilon) in [("Ada", 0.05), ("Grace", 0.2), ("Alan", 0.4)] {
        let body = json!({"env": "gridworld", "map": "small", "algo": "ppo-clip", "params": {"clip_eps": epsilon, "total_steps": 4096}});
        run_of_a_student(&server, name, body).await;
    }
    let long = json!({"env": "cartpole", "algo": "vpg", "params": {"total_steps": 100_000_000}});
    run_of_a_student(&server, "Barbara", long).await;
    let class = class_once_finished(&server, 3).await;
    instructor_page_listing(&client, &server, 4).await;
    let rows = text_of(&client, Locator::Id("class-runs")).await;
    for name in ["Ada", "Grace", "Alan", "Barbara"] {
        assert!(rows.contains(name), "{rows}");
    }
    // The chart opens on what the class varied, not on the first name in the list.
    eval(&client, "const s = document.getElementById('aggregate-algo'); s.value = 'ppo-clip'; s.dispatchEvent(new Event('change')); return true;").await;
    let title = "last mean return against clip_eps (ppo-clip)";
    let picked = eval(
        &client,
        "return document.getElementById('aggregate-param').value;",
    )
    .await;
    assert_eq!(picked, "clip_eps");
    wait_for_points(&client, title, 3).await;
    let mut expected: Vec<(f64, f64)> = class["runs"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["algo"] == "ppo-clip")
        .map(|r| {
            (
                r["params"]["clip_eps"].as_f64().unwrap(),
                r["mean_return"].as_f64().unwrap(),
            )
        })
        .collect();
    expected.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (xs, ys) = plotted(&client, title, 1).await;
    assert_eq!(xs, expected.iter().map(|p| p.0).collect::<Vec<_>>());
    assert_eq!(ys, expected.iter().map(|p| Some(p.1)).collect::<Vec<_>>());

    finish(client, "instructor").await;
}

/// The run the instructor shows the class is announced on a student's lab page, and the
/// follow page draws every one of its returns, as its owner sees them.
#[tokio::test]
async fn a_run_the_instructor_shows_is_announced_and_the_follow_page_draws_it() {
    let (_turn, mut server, _driver, client) = session().await.parts();
    let long = json!({"env": "cartpole", "algo": "vpg", "params": {"total_steps": 100_000_000}});
    let (owner, shown) = run_of_a_student(&server, "Barbara", long).await;
    instructor_page_listing(&client, &server, 1).await;
    press(
        &client,
        Locator::Css(&format!("tr[data-run=\"{shown}\"] button")),
    )
    .await;
    wait_for(
        &client,
        "return document.getElementById('showing').textContent.includes('Barbara')",
        "the shown run named",
    )
    .await;

    client.goto(&server.url("/lab/ppo")).await.unwrap();
    wait_for(&client, "const b = document.getElementById('shown-banner'); return !b.hidden && b.textContent.includes(\"vpg on cartpole, Barbara's run\");", "the banner on a student's page").await;
    press(&client, Locator::LinkText("follow it live")).await;
    wait_for(&client, "const c = document.querySelector('[data-chart=\"mean return\"]'); return !!c && +c.dataset.points >= 2;", "the shown run's returns").await;
    // Ended, the run's returns stop growing: the page must then hold every one of them.
    let stopped = server
        .client()
        .post(server.url(&format!("/api/instructor/runs/{shown}/stop")))
        .header("x-instructor-token", &server.instructor_token)
        .send()
        .await
        .unwrap();
    assert_eq!(stopped.status(), 200);
    // The run's metrics as its owner sees them.
    let browsers = std::mem::replace(&mut server.session, owner);
    wait_for_state(&server, &shown, &["stopped"]).await;
    let metrics = run_metrics(&server, &shown).await;
    server.session = browsers;
    wait_for_points(&client, "mean return", metrics.len()).await;
    let returns: Vec<Option<f64>> = metrics
        .iter()
        .map(|m| m["scalars"]["return"].as_f64())
        .collect();
    assert_plotted(&client, "mean return", 1, &returns).await;
    assert!(
        text_of(&client, Locator::Id("status"))
            .await
            .contains("stopped")
    );

    finish(client, "follow").await;
}

/// The class as the expert: two students' shared episodes, ticked on the instructor's page,
/// become one clone shown to the class; and the table of who has what is the server's.
#[tokio::test]
async fn the_class_as_the_expert_becomes_one_shown_clone_and_who_has_what_is_the_servers() {
    let (_turn, server, _driver, client) = session().await.parts();
    client
        .goto(&server.url(&format!("/instructor?token={}", server.instructor_token)))
        .await
        .unwrap();
    // The class as the expert: two students' shared episodes, ticked on the instructor's page,
    // become one clone shown to the class.
    let expert = policylab_demonstrations("small");
    let mut shared = Vec::new();
    for name in ["Ada", "Alan"] {
        let (_, client) = common::named_session(&server, name).await;
        let saved =
            common::json_of(client.post(server.url("/api/demonstrations")).json(&expert)).await;
        let id = saved["saved"][0].clone();
        let patched = client
            .patch(server.url(&format!("/api/demonstrations/{id}")))
            .json(&json!({"shared": true, "name": name}))
            .send()
            .await
            .unwrap();
        assert_eq!(patched.status(), 200);
        shared.push(id);
    }
    client.goto(&server.url("/instructor")).await.unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#shared-demonstrations input').length === 2",
        "the two shared demonstrations",
    )
    .await;
    eval(&client, "document.querySelectorAll('#shared-demonstrations input').forEach((b) => b.click()); return true;").await;
    click(&client, "class-bc").await;
    wait_for(&client, "return document.getElementById('status').textContent === \"the class's bc run is shown to the class\"", "the class's run").await;
    let shown = common::json_of(server.client().get(server.url("/api/shown"))).await;
    assert_eq!(shown["run"]["algo"], "bc");
    let run = server
        .get_json(&format!(
            "/api/runs/{}",
            shown["run"]["id"].as_str().unwrap()
        ))
        .await;
    assert_eq!(
        run["config"]["demonstrations"],
        json!(shared),
        "the instructor's own run, on the ticked ones"
    );
    // Who has what: the table's counts are the server's, once the class's run is over (its
    // recording is listed as it starts, so the page and the server are read after it).
    let id = shown["run"]["id"].as_str().unwrap();
    wait_for_state(&server, id, &["finished"]).await;
    client.refresh().await.unwrap();
    let holdings = common::json_of(
        server
            .client()
            .get(server.url("/api/instructor/sessions"))
            .header("x-instructor-token", &server.instructor_token),
    )
    .await;
    let sessions = holdings["sessions"].as_array().unwrap();
    wait_for(
        &client,
        &format!(
            "return document.querySelectorAll('#holdings tr').length === {};",
            sessions.len() + 1
        ),
        "a row for every session",
    )
    .await;
    let shown_rows = eval(&client, "return [...document.querySelectorAll('#holdings tr')].slice(1).map((r) => [...r.cells].map((c) => c.textContent));").await;
    for (row, held) in shown_rows.as_array().unwrap().iter().zip(sessions) {
        let name = held["display_name"].as_str().unwrap_or("(no name)");
        let expected: Vec<String> = [
            "recordings",
            "demonstrations",
            "shared_demonstrations",
            "maps",
            "presets",
        ]
        .iter()
        .map(|key| held[key].to_string())
        .collect();
        let cells: Vec<&str> = row
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_str().unwrap())
            .collect();
        assert_eq!(cells[0], name);
        assert_eq!(
            [cells[2], cells[4], cells[5], cells[6], cells[7]],
            expected.iter().map(String::as_str).collect::<Vec<_>>()[..],
            "{name}"
        );
    }
    finish(client, "instructor_class_run").await;
}
