//! The policy-gradient lab: a run drawn from the server's metrics, steered from the page, at lecture pace.

use super::*;

/// The latest view `name` of run `id`, as a new viewer of the run receives it.
async fn latest_view(server: &Server, id: &str, name: &str) -> Value {
    use futures_util::StreamExt;
    let mut socket = server.socket(&format!("/api/runs/{id}/ws")).await;
    loop {
        let message = tokio::time::timeout(Duration::from_secs(10), socket.next())
            .await
            .expect("the view among the run's opening events")
            .unwrap()
            .unwrap();
        let event: Value = serde_json::from_str(message.to_text().unwrap()).unwrap();
        if event["type"] == "view" && event["name"] == name {
            return event["view"].clone();
        }
    }
}

/// The colour of each state's cell on the grid canvas `#id` (sampled in the cell's corner, clear
/// of arrows, letters and the agent) against viridis at the server's value, scaled from the
/// least value to the greatest with 0 included; the states that differ.
async fn cells_unlike_their_values(
    client: &Client,
    id: &str,
    rows: &[&str],
    values: &[f64],
) -> Vec<Value> {
    let script = format!(
        "const {{ viridis }} = await import('/static/js/colormap.js');
         const rows = {rows}; const values = {values};
         const canvas = document.getElementById('{id}');
         const ctx = canvas.getContext('2d');
         const size = Math.min(canvas.width / rows[0].length, canvas.height / rows.length);
         const [lo, hi] = [Math.min(...values, 0), Math.max(...values, 0)];
         const cells = [];
         rows.forEach((row, r) => [...row].forEach((c, col) => {{ if (c !== '#') cells.push([r, col]); }}));
         return cells.flatMap(([r, col], s) => {{
           const [x, y] = [Math.floor(col * size + 0.85 * size), Math.floor(r * size + 0.85 * size)];
           const shown = [...ctx.getImageData(x, y, 1, 1).data.slice(0, 3)];
           const expected = viridis(hi > lo ? (values[s] - lo) / (hi - lo) : 0.5).match(/\\d+/g).map(Number);
           return shown.every((v, i) => Math.abs(v - expected[i]) <= 2) ? [] : [{{ s, shown, expected }}];
         }});",
        rows = json!(rows),
        values = json!(values),
    );
    let found = client
        .execute_async(
            &format!("const done = arguments[arguments.length - 1]; (async () => {{ {script} }})().then(done);"),
            vec![],
        )
        .await
        .unwrap();
    found.as_array().unwrap().clone()
}

/// Moves the epsilon slider to 0.4, once the page says the run took it.
async fn move_epsilon_to_0_4(client: &Client) {
    eval(client, "const s = document.querySelector('[data-param=clip_eps] input'); s.value = 400; s.dispatchEvent(new Event('change'));").await;
    let acknowledged =
        "return document.getElementById('status').textContent.startsWith('clip_eps set to 0.4');";
    wait_for(client, acknowledged, "the acknowledged change").await;
}

/// The PPO page at its defaults, once its sliders are drawn.
async fn open_at_its_defaults(server: &Server, client: &Client) {
    client.goto(&server.url("/lab/ppo")).await.unwrap();
    let drawn = "return !!document.querySelector('[data-param=learning_rate] input');";
    wait_for(client, drawn, "the sliders").await;
}

/// A CartPole run on the PPO page that goes on for long, once it has drawn three points; its id.
async fn long_ppo_run(server: &Server, client: &Client) -> String {
    start_lab(
        client,
        &server.url("/lab/ppo?env=cartpole&algo=ppo-clip&seed=4&total_steps=2000000"),
    )
    .await;
    wait_for(
        client,
        "return +(document.querySelector('[data-chart=\"mean return\"]').dataset.points || 0) >= 3;",
        "three points on the return chart",
    )
    .await;
    let id = eval(
        client,
        "return document.getElementById('ppo-lab').dataset.run;",
    )
    .await;
    id.as_str().unwrap().to_string()
}

/// The median time between consecutive updates' metrics being sent, in ms.
fn median_gap(metrics: &[Value]) -> f64 {
    let sent: Vec<f64> = metrics
        .iter()
        .map(|m| m["sent_at_ms"].as_f64().unwrap())
        .collect();
    let mut gaps: Vec<f64> = sent.windows(2).map(|w| w[1] - w[0]).collect();
    gaps.sort_by(f64::total_cmp);
    gaps[gaps.len() / 2]
}

/// The page at `url` started with its defaults: 8 s later its run still trains at lecture pace,
/// with at most a quarter of its steps done; switched to "full speed", the updates after the
/// one under way when the switch arrived come without the pace's wait.
async fn assert_lecture_pace_then_full_speed(session: &Session, url: &str, root: &str) {
    let (server, client) = (&session.server, &session.client);
    start_lab(client, &server.url(url)).await;
    let has_run = format!("return !!document.getElementById('{root}').dataset.run;");
    wait_for(client, &has_run, "the run's creation").await;
    let id = eval(
        client,
        &format!("return document.getElementById('{root}').dataset.run;"),
    )
    .await;
    let id = id.as_str().unwrap().to_string();
    tokio::time::sleep(Duration::from_secs(8)).await;
    let run = server.get_json(&format!("/api/runs/{id}")).await;
    assert_eq!(
        run["state"], "running",
        "{url}: still training after 8 s: {run}"
    );
    let total = run["params"]["total_steps"].as_f64().unwrap();
    let done = run["last"]["progress"].as_f64().unwrap();
    assert!(
        done <= total / 4.0,
        "{url}: {done} of {total} steps after 8 s at lecture pace"
    );

    let pace = eval(
        client,
        "return +document.getElementById('train-delay').value;",
    )
    .await
    .as_f64()
    .unwrap();
    let updates = || async {
        server.get_json(&format!("/api/runs/{id}")).await["updates"]
            .as_u64()
            .unwrap() as usize
    };
    let paced_updates = updates().await;
    assert!(
        paced_updates >= 12,
        "{url}: {paced_updates} updates in 8 s at lecture pace"
    );
    eval(client, "const s = document.getElementById('train-delay'); s.value = '0'; s.dispatchEvent(new Event('change')); return true;").await;
    // The control reaches the run within one paced update, and applies after it.
    tokio::time::sleep(Duration::from_millis(400)).await;
    let switched = updates().await;
    let wanted = switched + 12;
    let deadline = Instant::now() + Duration::from_secs(30);
    while updates().await < wanted {
        assert!(
            Instant::now() < deadline,
            "{url}: no full speed after the switch"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    // A paced update is its computing and then the pace's wait, so on a busy machine both
    // phases are slower alike; most of the wait must be gone after the switch.
    let metrics = run_metrics(server, &id).await;
    let (paced, full) = (
        median_gap(&metrics[paced_updates - 11..paced_updates]),
        median_gap(&metrics[switched..wanted]),
    );
    assert!(
        paced - full > pace * 2.0 / 3.0,
        "{url}: updates {paced} ms apart in the median at lecture pace (a wait of {pace} ms), {full} ms after the switch"
    );
    server
        .post_json(
            &format!("/api/runs/{id}/control"),
            &json!({"action": "stop"}),
        )
        .await;
}

#[tokio::test]
async fn ppo_lab_reset_repeats_the_seed_and_draws_the_servers_returns() {
    let (_turn, server, _driver, client) = session().await.parts();
    long_ppo_run(&server, &client).await;
    wait_for_the_canvas_to_move(&client, "env-view").await;
    // Reset starts the same seed again: the first ten returns repeat, and the old run stops.
    wait_for(
        &client,
        "return +(document.querySelector('[data-chart=\"mean return\"]').dataset.points || 0) >= 10;",
        "ten points",
    )
    .await;
    let first_id = eval(
        &client,
        "return document.getElementById('ppo-lab').dataset.run;",
    )
    .await;
    let (_, first_run) = plotted(&client, "mean return", 1).await;
    click(&client, "reset").await;
    wait_for_state(&server, first_id.as_str().unwrap(), &["stopped"]).await;
    wait_for(
        &client,
        "return +(document.querySelector('[data-chart=\"mean return\"]').dataset.points || 0) >= 10;",
        "ten points after the reset",
    )
    .await;
    let (_, again) = plotted(&client, "mean return", 1).await;
    assert_eq!(
        first_run[..10],
        again[..10],
        "the same seed, the same returns"
    );
    let id = eval(
        &client,
        "return document.getElementById('ppo-lab').dataset.run;",
    )
    .await;
    let id = id.as_str().unwrap().to_string();
    let served: Vec<Option<f64>> = run_metrics(&server, &id)
        .await
        .iter()
        .take(10)
        .map(|m| m["scalars"]["return"].as_f64())
        .collect();
    assert_eq!(
        again[..10],
        served[..],
        "the page draws the server's returns"
    );

    finish(client, "ppo-reset").await;
}

#[tokio::test]
async fn ppo_lab_paused_ends_on_the_last_metric_and_a_single_update_adds_one() {
    let (_turn, server, _driver, client) = session().await.parts();
    let id = long_ppo_run(&server, &client).await;
    // Paused, the chart's last point is the run's last metric.
    click(&client, "pause").await;
    wait_for_state(&server, &id, &["paused"]).await;
    tokio::time::sleep(Duration::from_millis(500)).await;
    let last = server.get_json(&format!("/api/runs/{id}")).await["last"].clone();
    let (xs, returns) = plotted(&client, "mean return", 1).await;
    assert_eq!(
        xs.last().copied(),
        last["progress"].as_f64(),
        "the last point's env steps"
    );
    assert_eq!(
        *returns.last().unwrap(),
        last["scalars"]["return"].as_f64(),
        "the last point's return"
    );

    // One single update adds exactly one point, the server's next metric.
    click(&client, "step").await;
    let updates = last["index"].as_u64().unwrap();
    let deadline = Instant::now() + Duration::from_secs(20);
    while server.get_json(&format!("/api/runs/{id}")).await["updates"].as_u64() != Some(updates + 1)
    {
        assert!(
            Instant::now() < deadline,
            "the single update did not happen"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    tokio::time::sleep(Duration::from_millis(500)).await;
    assert_eq!(
        plotted(&client, "mean return", 1).await.0.len(),
        xs.len() + 1
    );
    tokio::time::sleep(Duration::from_millis(500)).await;
    assert_eq!(
        server.get_json(&format!("/api/runs/{id}")).await["updates"].as_u64(),
        Some(updates + 1),
        "and then it stays paused"
    );

    finish(client, "ppo-paused").await;
}

#[tokio::test]
async fn ppo_lab_applies_a_moved_epsilon_and_marks_the_charts() {
    let (_turn, server, _driver, client) = session().await.parts();
    let id = long_ppo_run(&server, &client).await;
    // Move epsilon: the server applies it and the charts mark the moment.
    click(&client, "pause").await;
    move_epsilon_to_0_4(&client).await;
    let run = server.get_json(&format!("/api/runs/{id}")).await;
    assert_eq!(run["params"]["clip_eps"], 0.4);
    assert_eq!(run["changes"].as_array().unwrap().len(), 1);
    wait_for(
        &client,
        "return document.querySelector('[data-chart=\"clip fraction\"]').dataset.marks === '1';",
        "a mark on the chart",
    )
    .await;
    // The mark is drawn black down the chart (at the next frame), and no series is drawn in
    // black or near it: a colour-blind reader cannot take the mark for a series.
    wait_for(
        &client,
        &format!("{MARK_PIXELS} return drawn.marked > 0.3;"),
        "a black mark down the chart",
    )
    .await;
    let drawn = eval(&client, &format!("{MARK_PIXELS} return drawn;")).await;
    assert!(
        drawn["darkest_series"].as_f64().unwrap() >= 100.0,
        "a series is drawn near black: {drawn}"
    );
    clean_screenshot(&client, "ppo-running").await;

    finish(client, "ppo-epsilon").await;
}

/// The share of black pixels in the most marked column of the clip-fraction chart's plot, and
/// the brightest channel of its darkest series colour, as `drawn`.
const MARK_PIXELS: &str = "const box = document.querySelector('[data-chart=\"clip fraction\"]');
         const u = box.plot;
         const ctx = u.ctx;
         const column = (px) => { const d = ctx.getImageData(px, u.bbox.top, 1, u.bbox.height).data; let black = 0; for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 200 && d[i] < 40 && d[i + 1] < 40 && d[i + 2] < 40) black++; return black / (d.length / 4); };
         const marked = Math.max(...Array.from({ length: u.bbox.width }, (_, i) => column(u.bbox.left + i)));
         const strokes = u.series.slice(1).map((s) => s.stroke()).map((c) => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16)));
         const drawn = { marked, darkest_series: Math.min(...strokes.map((rgb) => Math.max(...rgb))) };";

#[tokio::test]
async fn ppo_lab_links_rerun_to_the_proxy_and_the_runs_recording() {
    let (_turn, server, _driver, client) = session().await.parts();
    let id = long_ppo_run(&server, &client).await;
    // "Open in Rerun" carries the proxy's address and the run's recording id.
    let href = eval(
        &client,
        "return document.getElementById('open-rerun').href;",
    )
    .await;
    let rerun: Value = server.get_json("/api/rerun").await;
    let proxy = rerun["proxy"].as_str().unwrap();
    let encoded_proxy = proxy
        .replace(':', "%3A")
        .replace('/', "%2F")
        .replace('+', "%2B");
    let href = href.as_str().unwrap();
    assert!(
        href.starts_with(rerun["viewer"].as_str().unwrap()),
        "{href}"
    );
    assert!(
        href.contains(&format!("url={encoded_proxy}")),
        "{href} should carry {proxy}"
    );
    assert!(href.contains(&format!("recording_id={id}")), "{href}");

    finish(client, "ppo-rerun-link").await;
}

#[tokio::test]
async fn ppo_lab_address_reproduces_the_configuration_and_leaving_stops_the_run() {
    let (_turn, server, _driver, client) = session().await.parts();
    let id = long_ppo_run(&server, &client).await;
    move_epsilon_to_0_4(&client).await;
    let copied = client.current_url().await.unwrap();
    assert!(copied.as_str().contains("clip_eps=0.4"), "{copied}");

    // The copied address reproduces the configuration; leaving the page stops its run.
    client.goto(copied.as_str()).await.unwrap();
    wait_for_state(&server, &id, &["stopped"]).await;
    let clip = eval(
        &client,
        "return document.querySelector('[data-param=clip_eps] .value').textContent;",
    )
    .await;
    assert_eq!(clip, "0.4");
    assert_eq!(
        eval(&client, "return document.getElementById('seed').value;").await,
        "4"
    );

    finish(client, "ppo-address").await;
}

#[tokio::test]
async fn ppo_lab_preset_sets_the_sliders_it_names() {
    let (_turn, server, _driver, client) = session().await.parts();
    // A preset sets the sliders it names.
    open_at_its_defaults(&server, &client).await;
    let shipped = "return document.querySelectorAll('#preset-bar .preset.builtin').length >= 3;";
    wait_for(&client, shipped, "the preset bar").await;
    press(&client, Locator::LinkText("clip range too wide")).await;
    wait_for(
        &client,
        "return document.querySelector('[data-param=clip_eps] .value')?.textContent === '1';",
        "the preset's epsilon",
    )
    .await;
    let anneal = eval(
        &client,
        "return document.querySelector('[data-param=anneal_lr] input').checked;",
    )
    .await;
    assert_eq!(
        anneal, false,
        "the preset turns learning-rate annealing off"
    );

    finish(client, "ppo-preset").await;
}

#[tokio::test]
async fn ppo_lab_slider_over_decades_starts_at_a_small_step() {
    let (_turn, server, _driver, client) = session().await.parts();
    open_at_its_defaults(&server, &client).await;
    // A slider spanning decades: its first notch above 0 is a small number, not a tenth of the range.
    let notch = eval(&client, "const s = document.querySelector('[data-param=learning_rate] input'); s.value = 1; s.dispatchEvent(new Event('input')); return document.querySelector('[data-param=learning_rate] .value').textContent;").await;
    assert_eq!(notch, "1.00e-4");

    finish(client, "ppo-log-slider").await;
}

#[tokio::test]
async fn ppo_lab_bundle_reruns_from_its_command_line_to_the_same_metrics() {
    let (_turn, server, driver, client) = session().await.parts();
    // The bundle the page downloads reruns, from its command line, to the same metrics.
    client
        .goto(
            &server
                .url("/lab/ppo?env=cartpole&algo=ppo-clip&seed=3&total_steps=4096&clip_eps=0.25"),
        )
        .await
        .unwrap();
    eval(
        &client,
        "document.getElementById('train-delay').value = '0';",
    )
    .await;
    click(&client, "start").await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent.startsWith('finished');",
        "the short run to finish",
    )
    .await;
    let short = eval(
        &client,
        "return document.getElementById('ppo-lab').dataset.run;",
    )
    .await;
    let short = short.as_str().unwrap().to_string();
    click(&client, "export").await;
    let folder = driver.downloads();
    let deadline = Instant::now() + Duration::from_secs(20);
    let zip = loop {
        let done = std::fs::read_dir(&folder)
            .into_iter()
            .flatten()
            .flatten()
            .map(|entry| entry.path())
            .find(|path| path.extension().is_some_and(|e| e == "zip"));
        if let Some(path) = done {
            break path;
        }
        assert!(
            Instant::now() < deadline,
            "no bundle was downloaded into {}",
            folder.display()
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    };
    let mut bundle = common::Bundle::new(std::fs::read(&zip).unwrap());
    let command = bundle.text(&format!("{short}/command.txt"));
    let metrics = bundle.text(&format!("{short}/metrics.csv"));
    assert!(bundle.has("charts.png"), "the page adds its charts");
    assert!(
        command.contains("--seed 3") && command.contains("--set clip_eps=0.25"),
        "{command}"
    );
    let scratch = common::scratch("browser-rerun");
    let out = scratch.path().join("out");
    let mut args: Vec<&str> = command.split_whitespace().skip(1).collect();
    args.extend(["--out", out.to_str().unwrap()]);
    let rerun = Command::new(env!("CARGO_BIN_EXE_policylab"))
        .args(&args)
        .output()
        .unwrap();
    assert!(
        rerun.status.success(),
        "{}",
        String::from_utf8_lossy(&rerun.stderr)
    );
    assert_eq!(
        std::fs::read_to_string(out.join("metrics_seed3.csv")).unwrap(),
        metrics
    );

    finish(client, "ppo-bundle").await;
}

#[tokio::test]
async fn ppo_lab_gridworld_run_draws_the_servers_value_map() {
    let (_turn, server, _driver, client) = session().await.parts();
    // A gridworld run shows the value map the server computed, cell by cell, and the agent.
    client
        .goto(&server.url(
            "/lab/ppo?env=gridworld&map=small&algo=trpo&hidden_layers=0&learning_rate=0.05&total_steps=2048",
        ))
        .await
        .unwrap();
    eval(
        &client,
        "document.getElementById('train-delay').value = '0'; return true;",
    )
    .await;
    click(&client, "start").await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent.startsWith('finished');",
        "the gridworld run to finish",
    )
    .await;
    let id = eval(
        &client,
        "return document.getElementById('ppo-lab').dataset.run;",
    )
    .await;
    let view = latest_view(&server, id.as_str().unwrap(), "env/grid").await;
    let values = numbers(&view["values"]);
    let small = ["S....", ".#.#.", ".#...", "...#X", ".#..G"];
    let unlike = cells_unlike_their_values(&client, "env-view", &small, &values).await;
    assert!(
        unlike.is_empty(),
        "cells not coloured as their values: {unlike:?}"
    );
    wait_for_the_canvas_to_move(&client, "env-view").await;
    finish(client, "gridworld-running").await;
}

#[tokio::test]
async fn lab_pages_train_at_lecture_pace_from_the_first_update_until_switched_to_full_speed() {
    let session = session().await;
    assert_lecture_pace_then_full_speed(&session, "/lab/ppo?env=cartpole", "ppo-lab").await;
    assert_lecture_pace_then_full_speed(&session, "/lab/gail?env=cartpole", "imitation-lab").await;
    finish(session.client.clone(), "lecture_pace").await;
}

#[tokio::test]
async fn ppo_page_opens_on_a_run_that_learns_to_balance() {
    let session = session().await;
    let last = {
        session
            .client
            .goto(&session.server.url("/lab/ppo"))
            .await
            .unwrap();
        eval(
            &session.client,
            "document.getElementById('train-delay').value = '0'; return true;",
        )
        .await;
        click(&session.client, "start").await;
        wait_for(
            &session.client,
            "return document.getElementById('status').textContent.startsWith('finished');",
            "the default run to finish",
        )
        .await;
        let id = eval(
            &session.client,
            "return document.getElementById('ppo-lab').dataset.run;",
        )
        .await;
        run_metrics(&session.server, id.as_str().unwrap()).await
    };
    let returns: Vec<f64> = last
        .iter()
        .filter_map(|m| m["scalars"]["return"].as_f64())
        .collect();
    let (first, end) = (returns[0], *returns.last().unwrap());
    assert!(
        end >= 4.0 * first,
        "mean return {first} at the start, {end} at the end"
    );
    let (_, plotted_returns) = plotted(&session.client, "mean return", 1).await;
    assert_eq!(plotted_returns.last().copied().flatten(), Some(end));
    finish(session.client.clone(), "ppo-defaults").await;
}
