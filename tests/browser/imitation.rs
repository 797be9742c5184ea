//! Recording demonstrations, behavioral cloning, compounding errors and DAgger, the student's labels included.

use super::*;

/// On the recording page, the small map's shortest way by key presses (right, right, down four
/// times, right, right), kept: the first demonstration saved.
async fn record_the_shortest_way(client: &Client, server: &Server) {
    client
        .goto(&server.url("/lab/demonstrate?env=gridworld&map=small&seed=0"))
        .await
        .unwrap();
    wait_for(
        client,
        "return document.getElementById('episode').dataset.steps === '0';",
        "the episode's start",
    )
    .await;
    let body = client.find(Locator::Css("body")).await.unwrap();
    for key in ["d", "d", "s", "s", "s", "s", "d", "d"] {
        body.send_keys(key).await.unwrap();
    }
    wait_for(
        client,
        "return !document.getElementById('keep').disabled;",
        "the end of the episode",
    )
    .await;
    click(client, "keep").await;
    wait_for(
        client,
        "return document.querySelectorAll('#demonstrations tr[data-id]').length === 1;",
        "the saved demonstration in the list",
    )
    .await;
}

/// Ticks a saved demonstration in the page's list, once the list shows it.
async fn tick_demonstration(client: &Client, id: i64) {
    let tick = format!("[data-demonstration=\"{id}\"]");
    wait_for(
        client,
        &format!("return !!document.querySelector('{tick}');"),
        "the demonstration in the list",
    )
    .await;
    let checkbox = client.find(Locator::Css(&tick)).await.unwrap();
    checkbox.click().await.unwrap();
}

#[tokio::test]
async fn demonstrate_lab_records_key_presses_and_keeps_the_episode() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    record_the_shortest_way(&client, server).await;
    let saved = server.get_json("/api/demonstrations").await;
    let entry = &saved["demonstrations"][0];
    let row = text_of(&client, Locator::Css("#demonstrations tr[data-id]")).await;
    for field in ["steps", "episode_return"] {
        let shown = entry[field].as_f64().unwrap().to_string();
        assert!(
            row.contains(&format!(" {shown} ")),
            "the list shows {row}, the server {entry}"
        );
    }
    let id = entry["id"].as_i64().unwrap();
    let one = server.get_json(&format!("/api/demonstrations/{id}")).await;
    assert_eq!(
        one["trajectories"][0]["acts"],
        json!([1, 1, 2, 2, 2, 2, 1, 1])
    );
    assert_eq!(one["trajectories"][0]["recorded_by"], "student");
    // Renamed on the page, renamed on the server; a name the server refuses is shown refused.
    eval(
        &client,
        "const i = document.querySelector('#demonstrations input.name'); i.value = 'shortest way'; i.dispatchEvent(new Event('change')); return true;",
    )
    .await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent === 'renamed to shortest way';",
        "the rename",
    )
    .await;
    let renamed = server.get_json(&format!("/api/demonstrations/{id}")).await;
    assert_eq!(renamed["trajectories"][0]["name"], "shortest way");
    eval(
        &client,
        "const i = document.querySelector('#demonstrations input.name'); i.value = 'a/b'; i.dispatchEvent(new Event('change')); return true;",
    )
    .await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent.startsWith('name: not a usable name');",
        "the refused name",
    )
    .await;
    // Shared with the class from its box: the server then lists it as shared.
    eval(
        &client,
        "const b = document.querySelector('#demonstrations input.shared'); b.click(); return true;",
    )
    .await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent === 'shared with the class';",
        "the share",
    )
    .await;
    let listed = server.get_json("/api/demonstrations").await;
    assert_eq!(listed["demonstrations"][0]["shared"], true, "{listed}");
    // Import: the scripted expert's file, chosen in the file picker, saved whole.
    let expert = std::process::Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args([
            "demonstrate",
            "--map",
            "small",
            "--demonstrations",
            "3",
            "--json",
        ])
        .output()
        .unwrap();
    let scratch = common::scratch("import");
    let file = scratch.path().join("demonstrations.json");
    std::fs::write(&file, &expert.stdout).unwrap();
    client
        .find(Locator::Id("import"))
        .await
        .unwrap()
        .send_keys(file.to_str().unwrap())
        .await
        .unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#demonstrations tr[data-id]').length === 4;",
        "the three imported demonstrations",
    )
    .await;
    assert_eq!(text_of(&client, Locator::Id("status")).await, "imported 3");
    // The same as an imitation-library npz, which does not say its map: the page's map is taken.
    let npz = file.with_extension("npz");
    let written = std::process::Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args([
            "demonstrate",
            "--map",
            "small",
            "--demonstrations",
            "2",
            "--out",
            npz.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        written.status.success(),
        "{}",
        String::from_utf8_lossy(&written.stderr)
    );
    client
        .find(Locator::Id("import"))
        .await
        .unwrap()
        .send_keys(npz.to_str().unwrap())
        .await
        .unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#demonstrations tr[data-id]').length === 6;",
        "the two demonstrations of the npz",
    )
    .await;
    assert_eq!(text_of(&client, Locator::Id("status")).await, "imported 2");
    let listed = server.get_json("/api/demonstrations").await;
    let on_small = listed["demonstrations"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["map_name"] == "small")
        .count();
    assert_eq!(on_small, 6, "{listed}");
    // Each row exports as npz: a zip (an npz) of that demonstration, downloaded by its link.
    let exported = client
        .execute_async(
            "const done = arguments[arguments.length - 1];
             const link = [...document.querySelectorAll('#demonstrations a')].find((a) => a.textContent === 'npz');
             fetch(link.href).then((r) => r.arrayBuffer()).then((b) => done([link.getAttribute('download'), [...new Uint8Array(b).slice(0, 2)]]));",
            vec![],
        )
        .await
        .unwrap();
    assert!(
        exported[0].as_str().unwrap().ends_with(".npz"),
        "{exported}"
    );
    assert_eq!(exported[1], json!([b'P', b'K']), "{exported}");
    // CartPole: one press of "right", and the last action repeats at the clock's pace until the
    // pole falls; the kept episode is the server's, step for step.
    client
        .goto(&server.url("/lab/demonstrate?env=cartpole&seed=3&speed=1"))
        .await
        .unwrap();
    wait_for(
        &client,
        "return document.getElementById('episode').dataset.steps === '0';",
        "CartPole's start",
    )
    .await;
    client
        .find(Locator::Css("body"))
        .await
        .unwrap()
        .send_keys("d")
        .await
        .unwrap();
    wait_for(
        &client,
        "return !document.getElementById('keep').disabled;",
        "the pole's fall",
    )
    .await;
    let steps: u64 = eval(
        &client,
        "return document.getElementById('episode').dataset.steps;",
    )
    .await
    .as_str()
    .unwrap()
    .parse()
    .unwrap();
    assert!(
        (5..100).contains(&steps),
        "pushing right all along, the pole fell after {steps} steps"
    );
    click(&client, "keep").await;
    wait_for(
        &client,
        "return document.querySelectorAll('#demonstrations tr[data-id]').length === 7;",
        "the kept CartPole episode beside the six of the gridworld",
    )
    .await;
    let listing = server.get_json("/api/demonstrations").await;
    let newest = listing["demonstrations"][0]["id"].as_i64().unwrap();
    let kept = server
        .get_json(&format!("/api/demonstrations/{newest}"))
        .await;
    let acts = kept["trajectories"][0]["acts"].as_array().unwrap();
    assert_eq!(acts.len() as u64, steps);
    assert!(acts.iter().all(|a| a == 1), "{acts:?}");
    finish(client, "demonstrate").await;
}

#[tokio::test]
async fn compounding_lab_plots_the_exact_mistakes_of_both_clones() {
    let title = "expected mistakes in T steps";
    let (endpoint, path) = ("/api/imitation/compounding", "/lab/compounding?seed=2");
    // The page opens on the road; horizons 1, 2, 4, ..., 32 and 60.
    let body = json!({"map": "road", "seed": 2});
    let (session, engine) = theory_page(endpoint, path, (title, 7), body).await;
    let (server, client) = (&session.server, session.client.clone());
    let positive = |records: &Value, field: &str| -> Vec<Option<f64>> {
        column(records, &[field])
            .into_iter()
            .map(|v| v.filter(|&m| m > 0.0))
            .collect()
    };
    let (bc, dagger) = (&engine["bc"]["horizons"], &engine["dagger"]["horizons"]);
    assert_plotted(&client, title, 1, &positive(bc, "mistakes")).await;
    assert_plotted(&client, title, 2, &positive(dagger, "mistakes")).await;
    assert_plotted(&client, title, 4, &positive(bc, "quadratic")).await;
    let gap = "cost gap to the expert over T steps";
    assert_plotted(&client, gap, 2, &column(dagger, &["cost_gap"])).await;
    let ratio = "mistakes / (epsilon T): flat is linear growth";
    let over_linear = |records: &Value| -> Vec<Option<f64>> {
        let (mistakes, linear) = (column(records, &["mistakes"]), column(records, &["linear"]));
        mistakes
            .iter()
            .zip(&linear)
            .map(|(m, l)| Some(m.unwrap() / l.unwrap()))
            .collect()
    };
    assert_plotted(&client, ratio, 1, &over_linear(bc)).await;
    assert_plotted(&client, ratio, 2, &over_linear(dagger)).await;
    let equation = text_of(&client, Locator::Css("#theory-lab .equation .katex-html")).await;
    for exponent in [&engine["bc"]["exponent"], &engine["dagger"]["exponent"]] {
        let shown = three_digits(exponent.as_f64().unwrap());
        assert!(equation.contains(&shown), "{shown} not in {equation}");
    }
    // The headline at the defaults: cloning's mistakes compound, DAgger's do not.
    let (bc_exponent, dagger_exponent) = (
        engine["bc"]["exponent"].as_f64().unwrap(),
        engine["dagger"]["exponent"].as_f64().unwrap(),
    );
    assert!(bc_exponent >= 1.6 && dagger_exponent <= 1.25, "{engine}");
    let unspaced: String = equation.split_whitespace().collect();
    assert!(unspaced.contains("8≤T≤60"), "the fit window in {equation}");
    let maps = eval(
        &client,
        "return document.querySelectorAll('#theory-lab .map-view figure > canvas').length;",
    )
    .await;
    assert_eq!(maps, 2, "a map for each clone");
    // The longest horizon to its end: the page recomputes and draws the engine's numbers.
    client
        .goto(&server.url("/lab/compounding?map=station&seed=2"))
        .await
        .unwrap();
    wait_for_points(&client, title, 7).await;
    slide_to_the_end(&client, "max_horizon").await;
    // 1, 2, 4, ..., 8192 and 10,000.
    wait_for_points(&client, title, 15).await;
    let body = json!({"map": "station", "params": {"max_horizon": 10_000}, "seed": 2});
    let engine = compute_api(server, endpoint, body).await;
    assert_plotted(
        &client,
        title,
        1,
        &positive(&engine["bc"]["horizons"], "mistakes"),
    )
    .await;
    finish(client, "compounding").await;
}

#[tokio::test]
async fn bc_lab_clones_a_demonstration_recorded_by_key_presses() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    record_the_shortest_way(&client, server).await;
    let recorded = server.get_json("/api/demonstrations").await["demonstrations"][0].clone();
    let demonstration = recorded["id"].as_i64().unwrap();
    // A strong prior: off the demonstrated way the clone acts nearly at random.
    client
        .goto(&server.url("/lab/bc?env=gridworld&map=small&seed=1&tabular_clone=1&prior=1"))
        .await
        .unwrap();
    tick_demonstration(&client, demonstration).await;
    let id = run_the_imitation_page(&client).await;
    let run = server.get_json(&format!("/api/runs/{id}")).await;
    assert_eq!(run["config"]["demonstrations"], json!([demonstration]));
    let metrics = run_metrics(server, &id).await;
    let last = &metrics.last().unwrap()["report"];
    // It learned from the 8 recorded steps, whose return is the recording's.
    assert_eq!(last["labels"], 8);
    assert_eq!(last["demonstrator_return"], recorded["episode_return"]);
    for key in [
        "clone_return",
        "demonstrator_return",
        "disagreement",
        "labels",
        "clone_value",
        "expert_value",
    ] {
        assert_summary(&client, key, &last[key]).await;
    }
    let uncovered = last["uncovered"].as_array().unwrap().len();
    assert!(uncovered > 0, "a prior of 1 wanders off the way: {last}");
    assert_summary(&client, "uncovered", &json!(uncovered)).await;
    let framed = eval(
        &client,
        "return +document.getElementById('env-view').dataset.highlighted;",
    )
    .await;
    assert_eq!(
        framed,
        json!(uncovered),
        "every uncovered state framed on the map"
    );
    let rows = eval(
        &client,
        "return document.querySelectorAll('#details tr').length;",
    )
    .await;
    assert_eq!(
        rows,
        json!(uncovered + 1),
        "a row per uncovered state under a header"
    );
    let accuracy: Vec<Option<f64>> = metrics
        .iter()
        .map(|m| m["scalars"]["train_accuracy"].as_f64())
        .collect();
    assert_plotted(&client, "accuracy", 1, &accuracy).await;
    finish(client, "bc").await;
}

#[tokio::test]
async fn bc_lab_plays_a_cartpole_clone_marked_where_it_leaves_the_demonstrated_states() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    let page = "/lab/bc?env=cartpole&demonstrations=1&epochs=15&evaluation_episodes=2&seed=3";
    client.goto(&server.url(page)).await.unwrap();
    let id = run_the_imitation_page(&client).await;
    let metrics = run_metrics(server, &id).await;
    let last = &metrics.last().unwrap()["report"];
    let replays = last["replays"].as_array().unwrap();
    for (e, replay) in replays.iter().enumerate() {
        let steps = replay["states"].as_array().unwrap().len() - 1;
        let first_outside = replay["leaves_at"]
            .as_u64()
            .map_or("never".to_string(), |t| (t + 1).to_string());
        let key = format!("replay_{}", e + 1);
        let shown = text_of(
            &client,
            Locator::Css(&format!("#summary [data-key=\"{key}\"]")),
        )
        .await;
        assert_eq!(shown, format!("{steps} ({first_outside})"), "{replay}");
    }
    for key in ["clone_return", "demonstrator_return", "labels"] {
        assert_summary(&client, key, &last[key]).await;
    }
    // The episodes play on the canvas, frame after frame.
    wait_for_the_canvas_to_move(&client, "env-view").await;
    finish(client, "bc-cartpole").await;
}

#[tokio::test]
async fn dagger_lab_shows_each_round_beside_cloning_on_as_many_labels() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    client
        .goto(&server.url("/lab/dagger?env=gridworld&map=station&seed=2&rounds=4&beta=0.1&tabular_clone=1&labels_per_round=20"))
        .await
        .unwrap();
    let id = run_the_imitation_page(&client).await;
    let metrics = run_metrics(server, &id).await;
    assert_eq!(metrics.len(), 4);
    let column = |name: &str| -> Vec<Option<f64>> {
        metrics
            .iter()
            .map(|m| m["scalars"][name].as_f64())
            .collect()
    };
    assert_plotted(&client, "return", 1, &column("learner_return")).await;
    assert_plotted(&client, "return", 2, &column("bc_return")).await;
    assert_plotted(&client, "labels", 1, &column("dataset_size")).await;
    let table = eval(&client, "return [...document.querySelectorAll('#details tr')].slice(1).map((r) => [...r.cells].map((c) => +c.textContent));").await;
    let rows = table.as_array().unwrap();
    assert_eq!(rows.len(), metrics.len(), "a table row per round: {table}");
    for (row, metric) in rows.iter().zip(&metrics) {
        let report = &metric["report"];
        assert_eq!(row[0], report["round"]);
        assert_eq!(row[3], report["dataset_size"]);
        let shown = row[4].as_f64().unwrap();
        let learner = report["learner_return"].as_f64().unwrap();
        assert!(
            (shown - learner).abs() <= 5e-4 * learner.abs().max(1e-9),
            "{row} {report}"
        );
    }
    let last = &metrics.last().unwrap()["report"];
    for key in ["learner_return", "bc_return", "dataset_size"] {
        assert_summary(&client, key, &last[key]).await;
    }
    let framed = eval(
        &client,
        "return +document.getElementById('env-view').dataset.highlighted;",
    )
    .await;
    let framed = framed.as_u64().unwrap();
    assert!(
        framed > 0 && framed <= last["dataset_size"].as_u64().unwrap(),
        "{framed} labelled states framed"
    );
    finish(client, "dagger").await;
}

#[tokio::test]
async fn dagger_lab_asks_the_student_to_label_the_learners_states_and_resumes_after_a_reload() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    record_the_shortest_way(&client, server).await;
    let demonstration = server.get_json("/api/demonstrations").await["demonstrations"][0]["id"]
        .as_i64()
        .unwrap();
    let page = "/lab/dagger?env=gridworld&map=small&expert=you&rounds=2&labels_per_round=3&seed=5";
    client.goto(&server.url(page)).await.unwrap();
    tick_demonstration(&client, demonstration).await;
    click(&client, "start").await;
    let pending = "return document.getElementById('imitation-lab').dataset.pending || null;";
    wait_for(
        &client,
        "return !!document.getElementById('imitation-lab').dataset.pending;",
        "the first state to label",
    )
    .await;
    let id = eval(
        &client,
        "return document.getElementById('imitation-lab').dataset.session;",
    )
    .await;
    let id = id.as_str().unwrap().to_string();
    let asked = |shown: &Value| {
        json!(format!(
            "{}:{}",
            shown["pending"]["round"], shown["pending"]["position"]
        ))
    };
    // What the page asks about is what the server asks about, and each key press is saved.
    for answered in 0..2 {
        let shown = server.get_json(&format!("/api/dagger/{id}")).await;
        assert_eq!(eval(&client, pending).await, asked(&shown));
        assert_eq!(shown["pending"]["labelled"], answered);
        answer(&client, "d", &asked(&shown)).await;
    }
    let prompt = text_of(&client, Locator::Id("prompt")).await;
    assert!(prompt.contains("state 3 of 3"), "{prompt}");
    // A reload (or a closed tab) resumes at the same state.
    let address = eval(&client, "return location.pathname + location.search;").await;
    client
        .goto(&server.url(address.as_str().unwrap()))
        .await
        .unwrap();
    let shown = server.get_json(&format!("/api/dagger/{id}")).await;
    assert_eq!(
        shown["pending"]["labelled"], 2,
        "both answers kept: {shown}"
    );
    wait_for(
        &client,
        &format!(
            "return document.getElementById('imitation-lab').dataset.pending === {};",
            asked(&shown)
        ),
        "the resumed state",
    )
    .await;
    answer(&client, "s", &asked(&shown)).await;
    let done = server.get_json(&format!("/api/dagger/{id}")).await;
    assert!(done["pending"].is_null(), "{done}");
    let round = &done["rounds"][1];
    assert_eq!((&round["round"], &round["labels"]), (&json!(2), &json!(3)));
    assert_eq!(round["dataset_size"], 8 + 3);
    for key in [
        "learner_return",
        "bc_return",
        "demonstrator_return",
        "dataset_size",
    ] {
        assert_summary(&client, key, &round[key]).await;
    }
    let rows = eval(
        &client,
        "return document.querySelectorAll('#details tr').length;",
    )
    .await;
    assert_eq!(rows, 3, "a header and both rounds");
    finish(client, "dagger-student").await;
}

#[tokio::test]
async fn bc_page_opens_on_a_clone_that_drifts_off_the_road() {
    let session = session().await;
    let last = imitation_page_at_its_defaults(&session, "/lab/bc").await;
    let client = &session.client;
    assert_summary(client, "clone_return", &last["clone_return"]).await;
    assert_summary(client, "demonstrator_return", &last["demonstrator_return"]).await;
    assert!(
        last["clone_return"].as_f64() < last["demonstrator_return"].as_f64(),
        "the clone earns less than the demonstrator at the defaults: {last}"
    );
    let uncovered = last["uncovered"].as_array().unwrap().len();
    assert!(
        uncovered > 0,
        "it reaches lanes nobody demonstrated: {last}"
    );
    assert_summary(client, "uncovered", &json!(uncovered)).await;
    finish(session.client.clone(), "bc-defaults").await;
}

#[tokio::test]
async fn dagger_page_opens_on_a_learner_that_recovers_where_cloning_drifts() {
    let session = session().await;
    let last = imitation_page_at_its_defaults(&session, "/lab/dagger").await;
    let (dagger, bc) = (
        last["learner_return"].as_f64().unwrap(),
        last["bc_return"].as_f64().unwrap(),
    );
    assert!(
        dagger > bc,
        "DAgger {dagger} against cloning {bc} on as many labels"
    );
    let (_, plotted_dagger) = plotted(&session.client, "return", 1).await;
    assert_eq!(plotted_dagger.last().copied().flatten(), Some(dagger));
    finish(session.client.clone(), "dagger-defaults").await;
}
