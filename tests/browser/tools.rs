//! Comparing seeds, the map editor and the recordings page.

use super::*;

#[tokio::test]
async fn compare_lab_draws_the_quartiles_of_its_runs() {
    let (_turn, server, _driver, client) = session().await.parts();
    start_lab(&client, &server.url("/lab/compare?env=cartpole&algo=ppo-clip&seeds=3&total_steps=4096&configs=clip_eps%3D0.1|clip_eps%3D0.3")).await;
    wait_for(
        &client,
        "return document.getElementById('compare-lab').dataset.runs === '6';",
        "six runs",
    )
    .await;
    let listed: Value = server.get_json("/api/runs").await;
    let runs = listed["runs"].as_array().unwrap().clone();
    assert_eq!(runs.len(), 6);
    for run in &runs {
        wait_for_state(&server, run["id"].as_str().unwrap(), &["finished"]).await;
    }
    tokio::time::sleep(Duration::from_millis(1000)).await;
    // The page's configurations, in its order: each one's three runs.
    let runs_with = |clip_eps: f64| -> Vec<String> {
        runs.iter()
            .filter(|r| r["params"]["clip_eps"] == json!(clip_eps))
            .map(|r| r["id"].as_str().unwrap().to_string())
            .collect()
    };
    let groups = [runs_with(0.1), runs_with(0.3)];
    let (xs, _) = plotted(&client, "mean return", 1).await;
    for (group, group_ids) in groups.iter().enumerate() {
        assert_eq!(group_ids.len(), 3, "configuration {group}");
        let mut last_returns = Vec::new();
        for id in group_ids {
            let metrics = run_metrics(&server, id).await;
            last_returns.push(
                metrics.last().unwrap()["scalars"]["return"]
                    .as_f64()
                    .unwrap(),
            );
        }
        last_returns.sort_by(f64::total_cmp);
        let (_, median) = plotted(&client, "mean return", 1 + 3 * group).await;
        let (_, q1) = plotted(&client, "mean return", 2 + 3 * group).await;
        let (_, q3) = plotted(&client, "mean return", 3 + 3 * group).await;
        let at_end = xs.len() - 1;
        assert_eq!(
            median[at_end],
            Some(last_returns[1]),
            "configuration {group}: median"
        );
        let quartile = |low: f64, high: f64| Some(low + (high - low) * 0.5);
        assert_eq!(
            q1[at_end],
            quartile(last_returns[0], last_returns[1]),
            "configuration {group}: q1"
        );
        assert_eq!(
            q3[at_end],
            quartile(last_returns[1], last_returns[2]),
            "configuration {group}: q3"
        );
    }
    clean_screenshot(&client, "compare").await;
    // Leaving the page stops whatever it still runs.
    start_lab(&client, &server.url("/lab/compare?env=cartpole&algo=ppo-clip&seeds=1&total_steps=2000000&configs=clip_eps%3D0.1|clip_eps%3D0.3")).await;
    wait_for(
        &client,
        "return document.getElementById('compare-lab').dataset.runs === '2';",
        "two runs",
    )
    .await;
    client.goto(&server.url("/")).await.unwrap();
    let listed: Value = server.get_json("/api/runs").await;
    for run in listed["runs"].as_array().unwrap() {
        wait_for_state(
            &server,
            run["id"].as_str().unwrap(),
            &["finished", "stopped"],
        )
        .await;
    }
    client.close().await.unwrap();
}

#[tokio::test]
async fn editor_lab_paints_a_wall_into_the_map() {
    let (_turn, server, _driver, client) = session().await.parts();
    client
        .goto(&server.url("/lab/editor?grid=S...|....|...G"))
        .await
        .unwrap();
    press(&client, Locator::Css("[data-tool='#']")).await;
    let canvas = client.find(Locator::Id("editor-view")).await.unwrap();
    // The canvas is 4 cells wide; the second cell of the middle row sits at 3/8 across, 1/2 down.
    let (_, _, width, _) = canvas.rectangle().await.unwrap();
    let paint = MouseActions::new("mouse".into())
        .then(PointerAction::MoveToElement {
            element: canvas.clone(),
            duration: None,
            x: width * (1.5 / 4.0 - 0.5),
            y: 0.0,
        })
        .then(PointerAction::Down {
            button: MOUSE_BUTTON_LEFT,
        })
        .then(PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        });
    client.perform_actions(paint).await.unwrap();
    wait_for(
        &client,
        "return new URLSearchParams(location.search).get('grid') === 'S...|.#..|...G';",
        "the painted wall",
    )
    .await;
    let presets = client.find_all(Locator::Css("#preset-bar .preset")).await;
    assert!(
        presets.is_err() || presets.unwrap().is_empty(),
        "the editor has no preset bar"
    );
    finish(client, "editor-painted").await;
}

#[tokio::test]
async fn recordings_page_lists_what_the_server_recorded() {
    let (_turn, server, _driver, client) = session().await.parts();
    let body = json!({"env": "gridworld", "map": "small", "algo": "value-iteration"});
    let created = server.post_json("/api/runs", &body).await;
    let id = created["id"].as_str().unwrap().to_string();
    let run = wait_for_state(&server, &id, &["finished"]).await;
    tokio::time::sleep(Duration::from_millis(300)).await;
    client.goto(&server.url("/recordings")).await.unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#recordings tr[data-recording]').length === 1;",
        "the recordings list",
    )
    .await;
    let row = text_of(
        &client,
        Locator::Css(&format!("#recordings tr[data-recording='{id}']")),
    )
    .await;
    let sweeps = run["updates"].as_u64().unwrap();
    assert!(
        row.contains("gridworld (small) value-iteration seed 0"),
        "{row}"
    );
    assert!(
        row.contains(&format!(" {sweeps} ")),
        "the steps column shows {sweeps} sweeps: {row}"
    );
    // The page fits a 1400-pixel window: nothing scrolls sideways.
    let overflow = eval(
        &client,
        "return document.documentElement.scrollWidth <= window.innerWidth;",
    )
    .await;
    assert_eq!(overflow, true);
    clean_screenshot(&client, "recordings").await;

    // The Rerun web viewer this binary hosts: its page, its JavaScript and its wasm.
    let rerun: Value = server.get_json("/api/rerun").await;
    let viewer = rerun["viewer"]
        .as_str()
        .unwrap()
        .trim_end_matches('/')
        .to_string();
    let index = reqwest::get(&viewer).await.unwrap().text().await.unwrap();
    assert!(
        index.contains("re_viewer"),
        "the viewer page loads re_viewer: {index:.300}"
    );
    let script = reqwest::get(format!("{viewer}/re_viewer.js"))
        .await
        .unwrap();
    assert_eq!(script.status(), 200);
    let wasm = reqwest::get(format!("{viewer}/re_viewer_bg.wasm"))
        .await
        .unwrap()
        .bytes()
        .await
        .unwrap();
    assert_eq!(&wasm[..4], b"\0asm", "the viewer's wasm is served");
    client.close().await.unwrap();
}
