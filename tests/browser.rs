//! The labs in a real browser, one test per lab: headless Chromium driven over WebDriver
//! (chromedriver), against the real binary. Each compares what the page shows with the
//! server's own data. Screenshots are saved under `target/screenshots/`. The tests take turns,
//! so that a 2-core machine runs one browser at a time.

mod common;

use common::Server;
use fantoccini::actions::{InputSource, MOUSE_BUTTON_LEFT, MouseActions, PointerAction};
use fantoccini::{Client, ClientBuilder, Locator};
use policylab::runs::registry;
use serde_json::{Value, json};
use std::net::TcpListener;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// chromedriver and the browser profile it runs, both ended when dropped (also when a test
/// fails before closing its session, which would leave Chromium running).
struct Driver {
    process: Child,
    profile: std::path::PathBuf,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.process.kill();
        let _ = self.process.wait();
        let _ = Command::new("pkill")
            .args(["-f", &self.profile.display().to_string()])
            .status();
    }
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

fn require(program: &str) {
    let found = Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        found,
        "{program} is missing: run scripts/test.sh, which installs Debian's chromium and chromium-driver"
    );
}

/// Held for the length of a test: one browser at a time. (tokio's mutex has no poisoning, so a
/// failed test hands the turn on.)
async fn one_at_a_time() -> tokio::sync::MutexGuard<'static, ()> {
    static TURN: tokio::sync::Mutex<()> = tokio::sync::Mutex::const_new(());
    TURN.lock().await
}

/// A lab session: this test's turn, a fresh server, and a browser on it.
struct Session {
    _turn: tokio::sync::MutexGuard<'static, ()>,
    server: Server,
    _driver: Driver,
    client: Client,
}

/// A server and a browser, the test's requests in the browser's session: what the page shows
/// and what the test asks the server are the same session's.
async fn session() -> Session {
    let turn = one_at_a_time().await;
    let mut server = Server::start();
    let (driver, client) = browser().await;
    // The first page gives the browser its session; the test's own requests take it up.
    client.goto(&server.url("/")).await.unwrap();
    let cookie = client
        .get_named_cookie(policylab::web::session::COOKIE)
        .await
        .expect("the server gave the browser a session");
    server.session = cookie.value().to_string();
    Session {
        _turn: turn,
        server,
        _driver: driver,
        client,
    }
}

/// Where the browser of `profile` saves downloads.
fn downloads(profile: &std::path::Path) -> std::path::PathBuf {
    profile.with_extension("downloads")
}

async fn browser() -> (Driver, Client) {
    require("chromium");
    require("chromedriver");
    let port = free_port();
    let profile =
        std::env::temp_dir().join(format!("policylab-chromium-{}-{port}", std::process::id()));
    let driver = Driver {
        process: Command::new("chromedriver")
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap(),
        profile: profile.clone(),
    };
    let capabilities = json!({
        "goog:chromeOptions": {
            "binary": "/usr/bin/chromium",
            "prefs": { "download.default_directory": downloads(&profile).display().to_string(), "download.prompt_for_download": false },
            "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                "--disable-dev-shm-usage", "--window-size=1400,1100", format!("--user-data-dir={}", profile.display())],
        }
    });
    let capabilities = capabilities.as_object().unwrap().clone();
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        let connector = hyper_util::client::legacy::connect::HttpConnector::new();
        match ClientBuilder::new(connector)
            .capabilities(capabilities.clone())
            .connect(&format!("http://127.0.0.1:{port}"))
            .await
        {
            Ok(client) => return (driver, client),
            Err(error) if Instant::now() > deadline => {
                panic!("chromedriver did not start a session: {error}")
            }
            Err(_) => tokio::time::sleep(Duration::from_millis(200)).await,
        }
    }
}

async fn screenshot(client: &Client, name: &str) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/screenshots");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join(format!("{name}.png")),
        client.screenshot().await.unwrap(),
    )
    .unwrap();
}

async fn eval(client: &Client, script: &str) -> Value {
    client.execute(script, vec![]).await.unwrap()
}

/// The visible text of the first element `locator` finds.
async fn text_of(client: &Client, locator: Locator<'_>) -> String {
    client.find(locator).await.unwrap().text().await.unwrap()
}

async fn page_errors(client: &Client) -> Vec<Value> {
    eval(
        client,
        "return window.policylabErrors || ['the error reporter did not load'];",
    )
    .await
    .as_array()
    .unwrap()
    .clone()
}

/// Waits until `script` returns true.
async fn wait_for(client: &Client, script: &str, what: &str) {
    let deadline = Instant::now() + Duration::from_secs(30);
    while eval(client, script).await != Value::Bool(true) {
        assert!(
            Instant::now() < deadline,
            "timed out waiting for {what}; page errors: {:?}",
            page_errors(client).await
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// Opens a lab at `url` and presses its start button.
async fn start_lab(client: &Client, url: &str) {
    client.goto(url).await.unwrap();
    client
        .find(Locator::Id("start"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
}

/// The end of a lab's test: no script errors, a screenshot, the session closed.
async fn finish(client: Client, name: &str) {
    clean_screenshot(&client, name).await;
    client.close().await.unwrap();
}

/// Checks that the page has no script errors and takes its screenshot.
async fn clean_screenshot(client: &Client, name: &str) {
    assert_eq!(
        page_errors(client).await,
        Vec::<Value>::new(),
        "{name} has script errors"
    );
    screenshot(client, name).await;
}

/// The x values and one series of the chart titled `title`, as uPlot draws them.
async fn plotted(client: &Client, title: &str, series: usize) -> (Vec<f64>, Vec<Option<f64>>) {
    let script = format!(
        "const p = document.querySelector('[data-chart=\"{title}\"]').plot; return [p.data[0], p.data[{series}]];"
    );
    let data = eval(client, &script).await;
    let xs = data[0]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let ys = data[1]
        .as_array()
        .unwrap()
        .iter()
        .map(Value::as_f64)
        .collect();
    (xs, ys)
}

async fn click(client: &Client, id: &str) {
    client
        .find(Locator::Id(id))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
}

/// Every metrics event of a run, read from a new WebSocket viewer.
async fn run_metrics(server: &Server, id: &str) -> Vec<Value> {
    use futures_util::StreamExt;
    let updates = server.get_json(&format!("/api/runs/{id}")).await["updates"]
        .as_u64()
        .unwrap() as usize;
    let mut socket = server.socket(&format!("/api/runs/{id}/ws")).await;
    let mut metrics = Vec::new();
    while metrics.len() < updates {
        let message = socket.next().await.unwrap().unwrap();
        let event: Value = serde_json::from_str(message.to_text().unwrap()).unwrap();
        if event["type"] == "metrics" {
            metrics.push(event);
        }
    }
    metrics
}

async fn wait_for_state(server: &Server, id: &str, states: &[&str]) -> Value {
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let run = server.get_json(&format!("/api/runs/{id}")).await;
        if states.contains(&run["state"].as_str().unwrap()) {
            return run;
        }
        assert!(
            Instant::now() < deadline,
            "run {id} never reached {states:?}: {run}"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// Waits until the canvas `#id` shows something new: two snapshots of its pixels, taken as the
/// animation plays, differ.
async fn wait_for_the_canvas_to_move(client: &Client, id: &str) {
    let snapshot = format!("return document.getElementById('{id}').toDataURL();");
    let first = eval(client, &snapshot).await;
    let deadline = Instant::now() + Duration::from_secs(30);
    while eval(client, &snapshot).await == first {
        assert!(Instant::now() < deadline, "#{id} never changed");
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// A JSON array of numbers.
fn numbers(array: &Value) -> Vec<f64> {
    array
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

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

/// The home page lists every lab of the registry, grouped in the lecture's order, and every
/// page's navigation reaches every lab in one click.
#[tokio::test]
async fn home_page_and_every_pages_navigation_link_every_lab_in_the_lectures_order() {
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
    let every_lab: Vec<&str> = registry::LABS.iter().map(|lab| lab.path).collect();
    client.goto(&server.url("/")).await.unwrap();
    let listed = eval(
        &client,
        "return [...document.querySelectorAll('.lab-list a')].map((a) => a.getAttribute('href'));",
    )
    .await;
    assert_eq!(listed, json!(every_lab));
    let groups = eval(
        &client,
        "return [...document.querySelectorAll('main h2')].map((h) => h.textContent);",
    )
    .await;
    let lecture: Vec<&str> = registry::Group::ALL.iter().map(|g| g.title()).collect();
    assert_eq!(groups, json!(lecture));
    for path in &every_lab {
        let page = reqwest::get(server.url(path)).await.unwrap();
        assert_eq!(page.status(), 200, "{path}");
        let html = page.text().await.unwrap();
        let nav = html
            .split("<nav")
            .nth(1)
            .and_then(|n| n.split("</nav>").next());
        let nav = nav.unwrap_or_else(|| panic!("{path} has no navigation"));
        for other in &every_lab {
            assert!(
                nav.contains(&format!("href=\"{other}\"")),
                "{path}'s navigation lacks {other}"
            );
        }
    }
    finish(client, "home").await;
}

#[tokio::test]
async fn gae_lab_shows_the_engines_advantages() {
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
    client
        .goto(&server.url(
            "/lab/gae?gamma=0.5&rewards=1,1,1&values=0,0,0&ends=.,.,T&final=0,0,0&last_value=0",
        ))
        .await
        .unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#gae-table tr').length === 4;",
        "the GAE table",
    )
    .await;
    // With lambda = 1 the first advantage is the discounted return, 1 + 0.5 + 0.25.
    let first_row = text_of(&client, Locator::Css("#gae-table tr[data-step='0']")).await;
    assert!(first_row.ends_with("1.750"), "{first_row}");
    // Every row's lambda = 1 column is the engine's answer for the same rollout.
    let rollout = json!({"rewards": [1.0, 1.0, 1.0], "values": [0.0, 0.0, 0.0], "terminated": [false, false, true],
        "truncated": [false, false, false], "final_value": [0.0, 0.0, 0.0], "last_value": 0.0, "gamma": 0.5, "lambda": 1.0});
    let engine: Value = server
        .client()
        .post(server.url("/api/gae"))
        .json(&rollout)
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    for (t, advantage) in engine["advantages"].as_array().unwrap().iter().enumerate() {
        let row = text_of(
            &client,
            Locator::Css(&format!("#gae-table tr[data-step='{t}']")),
        )
        .await;
        let shown = format!("{:.3}", advantage.as_f64().unwrap());
        assert!(
            row.ends_with(&shown),
            "step {t}: the page shows {row}, the engine {shown}"
        );
    }
    finish(client, "gae").await;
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

#[tokio::test]
async fn ppo_lab_reset_repeats_the_seed_and_draws_the_servers_returns() {
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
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
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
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
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
    let id = long_ppo_run(&server, &client).await;
    // Move epsilon: the server applies it and the charts mark the moment.
    click(&client, "pause").await;
    eval(&client, "const s = document.querySelector('[data-param=clip_eps] input'); s.value = 400; s.dispatchEvent(new Event('change'));").await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent.startsWith('clip_eps set to 0.4');",
        "the acknowledged change",
    )
    .await;
    let run = server.get_json(&format!("/api/runs/{id}")).await;
    assert_eq!(run["params"]["clip_eps"], 0.4);
    assert_eq!(run["changes"].as_array().unwrap().len(), 1);
    wait_for(
        &client,
        "return document.querySelector('[data-chart=\"clip fraction\"]').dataset.marks === '1';",
        "a mark on the chart",
    )
    .await;
    clean_screenshot(&client, "ppo-running").await;

    finish(client, "ppo-epsilon").await;
}

#[tokio::test]
async fn ppo_lab_links_rerun_to_the_proxy_and_the_runs_recording() {
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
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
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
    let id = long_ppo_run(&server, &client).await;
    eval(&client, "const s = document.querySelector('[data-param=clip_eps] input'); s.value = 400; s.dispatchEvent(new Event('change'));").await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent.startsWith('clip_eps set to 0.4');",
        "the acknowledged change",
    )
    .await;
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
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
    client.goto(&server.url("/lab/ppo")).await.unwrap();
    // A preset sets the sliders it names.
    wait_for(
        &client,
        "return document.querySelectorAll('#preset-bar .preset.builtin').length >= 3;",
        "the preset bar",
    )
    .await;
    client
        .find(Locator::LinkText("clip range too wide"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_for(
        &client,
        "return document.querySelector('[data-param=clip_eps] .value')?.textContent === '0.8';",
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
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
    client.goto(&server.url("/lab/ppo")).await.unwrap();
    wait_for(
        &client,
        "return !!document.querySelector('[data-param=learning_rate] input');",
        "the learning-rate slider",
    )
    .await;
    // A slider spanning decades: its first notch above 0 is a small number, not a tenth of the range.
    let notch = eval(&client, "const s = document.querySelector('[data-param=learning_rate] input'); s.value = 1; s.dispatchEvent(new Event('input')); return document.querySelector('[data-param=learning_rate] .value').textContent;").await;
    assert_eq!(notch, "1.00e-4");

    finish(client, "ppo-log-slider").await;
}

#[tokio::test]
async fn ppo_lab_bundle_reruns_from_its_command_line_to_the_same_metrics() {
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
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
    let folder = downloads(&_driver.profile);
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
    let out = std::env::temp_dir().join(format!("policylab-browser-rerun-{}", std::process::id()));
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
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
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
async fn compare_lab_draws_the_quartiles_of_its_runs() {
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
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
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
    client
        .goto(&server.url("/lab/editor?grid=S...|....|...G"))
        .await
        .unwrap();
    client
        .find(Locator::Css("[data-tool='#']"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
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
    let Session {
        _turn,
        server,
        _driver,
        client,
    } = session().await;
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

/// The server's own answer to an exact lab's request at `endpoint`.
async fn compute_api(server: &Server, endpoint: &str, body: Value) -> Value {
    let response = server
        .client()
        .post(server.url(endpoint))
        .json(&body)
        .send()
        .await
        .unwrap();
    assert_eq!(response.status(), 200, "{endpoint}: {body}");
    response.json().await.unwrap()
}

/// Waits until the chart titled `title` holds `points` points.
async fn wait_for_points(client: &Client, title: &str, points: usize) {
    wait_for(
        client,
        &format!("const c = document.querySelector('[data-chart=\"{title}\"]'); return !!c && c.dataset.points === '{points}';"),
        &format!("{points} points on '{title}'"),
    )
    .await;
}

/// Asserts that one plotted series is the server's numbers, point by point.
async fn assert_plotted(client: &Client, title: &str, series: usize, expected: &[Option<f64>]) {
    let (_, ys) = plotted(client, title, series).await;
    assert_eq!(ys.len(), expected.len(), "{title}, series {series}");
    for (i, (shown, engine)) in ys.iter().zip(expected).enumerate() {
        match (shown, engine) {
            (Some(a), Some(b)) => assert!(
                (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                "{title}[{i}]: page {a}, engine {b}"
            ),
            (a, b) => assert_eq!(a, b, "{title}[{i}]"),
        }
    }
}

/// Moves the slider of `param` to its far right end, as a person dragging it would.
async fn slide_to_the_end(client: &Client, param: &str) {
    eval(
        client,
        &format!("const i = document.querySelector('[data-param=\"{param}\"] input'); i.value = i.max; i.dispatchEvent(new Event('input')); i.dispatchEvent(new Event('change')); return true;"),
    )
    .await;
}

fn column(records: &Value, path: &[&str]) -> Vec<Option<f64>> {
    records
        .as_array()
        .unwrap()
        .iter()
        .map(|r| path.iter().fold(r, |v, key| &v[*key]).as_f64())
        .collect()
}

/// An exact lab's page at `path`, once its chart (title, points) is drawn, and the server's
/// own answer at `endpoint` to the request the page's address describes (`body`). The session
/// lives as long as the caller keeps it: its turn and its browser.
async fn theory_page(
    endpoint: &str,
    path: &str,
    chart: (&str, usize),
    body: Value,
) -> (Session, Value) {
    let session = session().await;
    session
        .client
        .goto(&session.server.url(path))
        .await
        .unwrap();
    wait_for_points(&session.client, chart.0, chart.1).await;
    let engine = compute_api(&session.server, endpoint, body).await;
    (session, engine)
}

#[tokio::test]
async fn importance_sampling_lab_plots_the_engines_weights() {
    let title = "log variance of the weight";
    let body = json!({"map": "small", "params": {"mix": 0.5, "gamma": 0.9, "horizon": 8, "samples": 500}, "seed": 3});
    let path = "/lab/theory/is?map=small&mix=0.5&horizon=8&samples=500&seed=3";
    let (session, engine) = theory_page("/api/theory/is", path, (title, 8), body).await;
    let (server, client) = (&session.server, session.client.clone());
    let horizons = &engine["horizons"];
    assert_plotted(
        &client,
        title,
        1,
        &column(horizons, &["trajectory", "log_variance"]),
    )
    .await;
    let exact: Vec<Option<f64>> = column(horizons, &["exact_variance"])
        .into_iter()
        .map(|v| v.map(f64::ln))
        .collect();
    assert_plotted(&client, title, 2, &exact).await;
    assert_plotted(
        &client,
        "effective sample size",
        1,
        &column(horizons, &["trajectory", "effective_sample_size"]),
    )
    .await;
    assert_plotted(
        &client,
        "standard error of the estimates",
        2,
        &column(horizons, &["per_decision_estimate", "standard_error"]),
    )
    .await;
    // The lecture's claim, as the page draws it: the exact variance grows with every step.
    assert!(exact.windows(2).all(|w| w[1] > w[0]), "{exact:?}");
    // The longest horizon to its end (200): the page recomputes, and draws the engine's numbers.
    slide_to_the_end(&client, "horizon").await;
    wait_for_points(&client, title, 200).await;
    let engine = compute_api(
        server,
        "/api/theory/is",
        json!({"map": "small", "params": {"mix": 0.5, "horizon": 200, "samples": 500}, "seed": 3}),
    )
    .await;
    assert_plotted(
        &client,
        "mean of the weight",
        1,
        &column(&engine["horizons"], &["trajectory", "mean"]),
    )
    .await;
    let query = eval(&client, "return location.search;").await;
    assert!(query.as_str().unwrap().contains("horizon=200"), "{query}");
    finish(client, "theory-is").await;
}

#[tokio::test]
async fn surrogate_lab_draws_the_exact_path_the_bound_and_the_trainers_steps() {
    let title = "improvement, surrogate and bound";
    let body = json!({"map": "small", "params": {"gamma": 0.9, "ppo_updates": 3, "trpo_updates": 2}, "seed": 0});
    let path = "/lab/theory/surrogate?map=small&gamma=0.9&ppo_updates=3&trpo_updates=2";
    let (session, engine) = theory_page("/api/theory/surrogate", path, (title, 22), body).await;
    let client = session.client.clone();
    for (series, field) in [(1, "improvement"), (2, "surrogate"), (3, "bound")] {
        assert_plotted(&client, title, series, &column(&engine["curve"], &[field])).await;
    }
    let ppo = column(&engine["trainer_steps"]["ppo-clip"], &["improvement"]);
    let mut trpo = column(&engine["trainer_steps"]["trpo"], &["bound"]);
    trpo.push(None);
    assert_plotted(&client, "trainer updates", 1, &ppo).await;
    assert_plotted(&client, "trainer updates", 4, &trpo).await;
    // The equation shows the candidate on the map, alpha = 0.1, with the engine's numbers.
    let equation = text_of(&client, Locator::Css("#theory-lab .equation .katex-html")).await;
    let candidate = &engine["candidates"][1];
    assert_eq!(candidate["alpha"], 0.1);
    for field in ["improvement", "surrogate", "bound"] {
        let shown = three_digits(candidate[field].as_f64().unwrap());
        assert!(
            equation.contains(&shown),
            "{field} {shown} not in {equation}"
        );
    }
    finish(client, "theory-surrogate").await;
}

/// A number with four significant digits, as JavaScript's `+x.toPrecision(4)` writes it.
fn four_digits(value: f64) -> String {
    let digits = 3 - value.abs().log10().floor() as i32;
    let rounded = format!("{:.*}", digits.max(0) as usize, value);
    if rounded.contains('.') {
        rounded
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    } else {
        rounded
    }
}

/// A number with three significant digits, as the pages' equations write it.
fn three_digits(value: f64) -> String {
    let digits = 2 - value.abs().log10().floor() as i32;
    let rounded = format!("{:.*}", digits.max(0) as usize, value);
    rounded
        .trim_end_matches('0')
        .trim_end_matches('.')
        .replace('-', "\u{2212}")
}

#[tokio::test]
async fn clip_lab_shows_the_flat_regions_and_the_ratios_of_real_updates() {
    let first = "ratios after the first update";
    let body = json!({"params": {"clip_eps": 0.1, "updates": 2}, "seed": 1});
    let path = "/lab/theory/clip?clip_eps=0.1&updates=2&seed=1";
    let (session, engine) = theory_page("/api/theory/clip", path, (first, 40), body).await;
    let client = session.client.clone();
    let positive = "A > 0: objective against the ratio";
    assert_plotted(
        &client,
        positive,
        1,
        &column(&engine["curves"]["positive"], &["clipped"]),
    )
    .await;
    assert_plotted(
        &client,
        "A < 0: objective against the ratio",
        1,
        &column(&engine["curves"]["negative"], &["clipped"]),
    )
    .await;
    for (title, entry) in [(first, 0), ("ratios after the last update", 1)] {
        let counts: Vec<Option<f64>> = engine["ratios"][entry]["histogram"]["counts"]
            .as_array()
            .unwrap()
            .iter()
            .map(Value::as_f64)
            .collect();
        assert_plotted(&client, title, 1, &counts).await;
        let heading = text_of(
            &client,
            Locator::Css(&format!("[data-chart=\"{title}\"] h3")),
        )
        .await;
        let inside = engine["ratios"][entry]["histogram"]["inside_band"]
            .as_f64()
            .unwrap();
        assert!(
            heading.contains(&format!(
                "{}% inside",
                three_digits(100.0 * inside).replace("\u{2212}", "-")
            )),
            "{heading}"
        );
    }
    finish(client, "theory-clip").await;
}

#[tokio::test]
async fn gae_bias_lab_plots_the_engines_errors_beside_the_calculator() {
    let title = "GAE(lambda): error against the exact advantage";
    let body = json!({"map": "small", "params": {"value_bias": 0.5, "rollouts": 200, "horizon": 20}, "seed": 2});
    let path =
        "/lab/gae?bias_map=small&bias_value_bias=0.5&bias_rollouts=200&bias_horizon=20&bias_seed=2";
    let (session, engine) = theory_page("/api/theory/gae-bias", path, (title, 7), body).await;
    let client = session.client.clone();
    for (series, field) in [(1, "bias_squared"), (2, "variance"), (3, "mse")] {
        assert_plotted(
            &client,
            title,
            series,
            &column(&engine["lambdas"], &["error", field]),
        )
        .await;
    }
    assert_plotted(
        &client,
        "k-step estimates: error against the exact advantage",
        3,
        &column(&engine["n_steps"], &["error", "mse"]),
    )
    .await;
    // The calculator above it still answers.
    wait_for(
        &client,
        "return document.querySelectorAll('#gae-table tr').length > 1;",
        "the GAE table",
    )
    .await;
    finish(client, "theory-gae-bias").await;
}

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
    let file = std::env::temp_dir().join(format!("policylab-import-{}.json", std::process::id()));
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
        "return document.querySelectorAll('#demonstrations tr[data-id]').length === 5;",
        "the kept CartPole episode beside the four of the gridworld",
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

/// Starts the imitation page's run at full speed and waits until it has finished; its id.
async fn run_the_imitation_page(client: &Client) -> String {
    eval(client, "const s = document.getElementById('train-delay'); s.value = '0'; s.dispatchEvent(new Event('change')); return true;").await;
    click(client, "start").await;
    wait_for(
        client,
        "return !!document.getElementById('imitation-lab').dataset.finished;",
        "the run's end",
    )
    .await;
    let id = eval(
        client,
        "return document.getElementById('imitation-lab').dataset.finished;",
    )
    .await;
    id.as_str().unwrap().to_string()
}

/// The number the page's summary shows under `key`, against the server's, to the page's four
/// significant digits.
async fn assert_summary(client: &Client, key: &str, server_value: &Value) {
    let shown = text_of(
        client,
        Locator::Css(&format!("#summary [data-key=\"{key}\"]")),
    )
    .await;
    let expected = server_value
        .as_f64()
        .unwrap_or_else(|| panic!("{key}: {server_value}"));
    let shown: f64 = shown
        .parse()
        .unwrap_or_else(|_| panic!("{key} shows '{shown}'"));
    assert!(
        (shown - expected).abs() <= 5e-4 * expected.abs().max(1e-9),
        "{key}: page {shown}, server {expected}"
    );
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

/// Presses `key` on the page and waits until the state asked about is no longer `asked`.
async fn answer(client: &Client, key: &str, asked: &Value) {
    let body = client.find(Locator::Css("body")).await.unwrap();
    body.send_keys(key).await.unwrap();
    wait_for(
        client,
        &format!("return document.getElementById('imitation-lab').dataset.pending !== {asked};"),
        "the next state to label",
    )
    .await;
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
async fn irl_lab_draws_the_recovered_reward_and_both_visits_with_the_servers_numbers() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    let page = "/lab/irl?map=small&features=coords,celltype&horizon=20&episodes=10&seed=2&transfer=two_goals";
    client.goto(&server.url(page)).await.unwrap();
    let id = run_the_imitation_page(&client).await;
    let run = server.get_json(&format!("/api/runs/{id}")).await;
    assert_eq!(run["config"]["features"], "coords,celltype");
    let metrics = run_metrics(server, &id).await;
    let column = |name: &str| -> Vec<Option<f64>> {
        metrics
            .iter()
            .map(|m| m["scalars"][name].as_f64())
            .collect()
    };
    assert_plotted(&client, "feature gap", 1, &column("gradient_norm")).await;
    assert_plotted(&client, "visit gap", 1, &column("visitation_gap")).await;
    let last = &metrics.last().unwrap()["report"];
    for key in ["visitation_gap", "gradient_norm", "log_likelihood"] {
        assert_summary(&client, key, &last[key]).await;
    }
    assert_summary(&client, "iterations", &last["summary"]["iterations"]).await;
    assert_summary(
        &client,
        "gap_to_exact_expert",
        &last["summary"]["gap_to_exact_expert"],
    )
    .await;
    let moved = &last["summary"]["transfer"];
    for key in ["irl_return", "clone_return", "expert_return"] {
        assert_summary(&client, key, &moved[key]).await;
    }
    // The recovered reward, the true one, both visits, and the changed map.
    let canvases = eval(
        &client,
        "return document.querySelectorAll('#irl-maps figure > canvas').length;",
    )
    .await;
    assert_eq!(canvases, 5, "the four maps and the changed one");
    // The recovered reward's legend spans the server's rewards, symmetric about a white 0.
    let extent = last["summary"]["reward_map"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|row| row.as_array().unwrap().iter().filter_map(Value::as_f64))
        .fold(0.0f64, |m, r| m.max(r.abs()));
    let legend = eval(
        &client,
        "const legend = document.querySelector('#irl-maps figure .legend');
         const bar = legend.querySelector('canvas');
         const middle = [...bar.getContext('2d').getImageData(bar.width / 2, 5, 1, 1).data.slice(0, 3)];
         return { ticks: [...legend.querySelectorAll('.ticks span')].map((t) => +t.textContent), middle };",
    )
    .await;
    let ticks = numbers(&legend["ticks"]);
    let close = |a: f64, b: f64| (a - b).abs() <= 5e-3 * b.abs().max(1e-9);
    assert!(
        close(ticks[0], -extent) && ticks[2] == 0.0 && close(ticks[4], extent),
        "legend {ticks:?} for rewards within {extent}"
    );
    let white = legend["middle"]
        .as_array()
        .unwrap()
        .iter()
        .all(|c| c.as_u64().unwrap() >= 240);
    assert!(white, "the legend's 0 is white: {legend}");
    // The ambiguity: each candidate reward's caption carries the server's likelihood.
    let captions = eval(
        &client,
        "return [...document.querySelectorAll('#irl-ambiguity figcaption')].map((c) => c.textContent);",
    )
    .await;
    let candidates = last["summary"]["ambiguity"].as_array().unwrap();
    assert_eq!(captions.as_array().unwrap().len(), candidates.len());
    for (caption, candidate) in captions.as_array().unwrap().iter().zip(candidates) {
        let likelihood = candidate["log_likelihood"].as_f64().unwrap();
        let shown = format!("log-likelihood {}", four_digits(likelihood));
        assert!(
            caption.as_str().unwrap().contains(&shown),
            "{caption} lacks {shown}"
        );
    }
    eval(
        &client,
        "document.getElementById('irl-maps').scrollIntoView(); return true;",
    )
    .await;
    finish(client, "irl").await;
}

#[tokio::test]
async fn gail_lab_charts_the_discriminator_and_ends_with_the_servers_returns() {
    let session = session().await;
    let (server, client) = (&session.server, session.client.clone());
    client
        .goto(&server.url("/lab/gail?map=small&total_steps=3072&seed=3"))
        .await
        .unwrap();
    let id = run_the_imitation_page(&client).await;
    let metrics = run_metrics(server, &id).await;
    assert_eq!(metrics.len(), 3);
    let column = |name: &str| -> Vec<Option<f64>> {
        metrics
            .iter()
            .map(|m| m["scalars"][name].as_f64())
            .collect()
    };
    assert_plotted(
        &client,
        "discriminator accuracy",
        1,
        &column("discriminator_accuracy"),
    )
    .await;
    assert_plotted(&client, "D(s, a)", 2, &column("policy_d")).await;
    assert_plotted(&client, "learned reward", 1, &column("learned_reward")).await;
    let last = &metrics.last().unwrap()["report"];
    let evaluation = &last["evaluation"];
    assert_summary(&client, "greedy_return", &evaluation["greedy_return"]).await;
    assert_summary(&client, "expert_return", &evaluation["expert_return"]).await;
    assert_summary(&client, "accuracy", &last["discriminator"]["accuracy"]).await;
    assert_summary(&client, "learned_reward", &last["learned_reward"]).await;
    let canvases = eval(
        &client,
        "return document.querySelectorAll('#gail-maps figure > canvas').length;",
    )
    .await;
    assert_eq!(canvases, 1, "the learned reward under the policy");
    finish(client, "gail").await;
}

#[tokio::test]
async fn apprenticeship_lab_plots_the_margin_the_mixture_and_the_bound_from_the_server() {
    let title = "margin t = ||mu_E - mu_bar||";
    let endpoint = "/api/irl/apprenticeship";
    let path =
        "/lab/apprenticeship?map=station&features=coords&horizon=50&episodes=20&max_iterations=30";
    let body = json!({"map": "station", "features": "coords", "params": {"horizon": 50, "episodes": 20, "max_iterations": 30}, "seed": 0});
    let (session, engine) = theory_page(endpoint, path, (title, 30), body).await;
    let client = session.client.clone();
    let margins: Vec<Option<f64>> = column(&engine["steps"], &["margin"]);
    assert_plotted(&client, title, 1, &margins).await;
    let mixture: Vec<Option<f64>> = engine["mixture"]
        .as_array()
        .unwrap()
        .iter()
        .map(Value::as_f64)
        .collect();
    assert_plotted(&client, "the mixture: chance of each policy", 1, &mixture).await;
    // The random rewards' gaps, sorted, and the L1 bound beside them: the server's numbers.
    let mut gaps: Vec<Option<f64>> = column(&engine["bound_check"], &[]);
    gaps.sort_by(|a, b| a.unwrap().total_cmp(&b.unwrap()));
    assert_plotted(&client, "return gap on random rewards", 1, &gaps).await;
    let l1 = engine["l1_gap"].as_f64();
    assert_plotted(
        &client,
        "return gap on random rewards",
        2,
        &vec![l1; gaps.len()],
    )
    .await;
    let equation = text_of(&client, Locator::Css("#theory-lab .equation .katex-html")).await;
    let shown = three_digits(engine["mixture_return"].as_f64().unwrap());
    assert!(equation.contains(&shown), "{shown} not in {equation}");
    finish(client, "apprenticeship").await;
}

/// Starts `body` as a run of a session called `name`; that session and the run's id.
async fn run_of_a_student(server: &Server, name: &str, body: Value) -> (String, String) {
    let (student, client) = common::named_session(server, name).await;
    let created = common::json_of(client.post(server.url("/api/runs")).json(&body)).await;
    (student, created["id"].as_str().unwrap().to_string())
}

/// The instructor's page lists the class's runs under the students' names and plots each
/// run's epsilon against its last mean return, the server's own numbers; the run it shows the
/// class is announced on a student's lab page, and the follow page draws that run's returns.
#[tokio::test]
async fn instructor_page_charts_the_class_and_shows_a_run_the_follow_page_draws() {
    let Session {
        _turn,
        mut server,
        _driver,
        client,
    } = session().await;
    let mut finished = Vec::new();
    for (name, epsilon) in [("Ada", 0.05), ("Grace", 0.2), ("Alan", 0.4)] {
        let body = json!({"env": "gridworld", "map": "small", "algo": "ppo-clip", "params": {"clip_eps": epsilon, "total_steps": 4096}});
        let (student, id) = run_of_a_student(&server, name, body).await;
        finished.push((student, id));
    }
    let long = json!({"env": "cartpole", "algo": "vpg", "params": {"total_steps": 100_000_000}});
    let (owner, shown) = run_of_a_student(&server, "Barbara", long).await;
    let instructor = |path: &str| {
        server
            .client()
            .get(server.url(path))
            .header("x-instructor-token", &server.instructor_token)
            .send()
    };
    let deadline = Instant::now() + Duration::from_secs(60);
    let class = loop {
        let class: Value = instructor("/api/instructor/runs")
            .await
            .unwrap()
            .json()
            .await
            .unwrap();
        let runs = class["runs"].as_array().unwrap();
        let over = runs.iter().filter(|r| r["state"] == "finished").count();
        if over == 3 {
            break class;
        }
        assert!(
            Instant::now() < deadline,
            "the class's runs never finished: {class}"
        );
        tokio::time::sleep(Duration::from_millis(200)).await;
    };

    client
        .goto(&server.url(&format!("/instructor?token={}", server.instructor_token)))
        .await
        .unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#class-runs tr[data-run]').length === 4",
        "the class's four runs",
    )
    .await;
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

    client
        .find(Locator::Css(&format!("tr[data-run=\"{shown}\"] button")))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_for(
        &client,
        "return document.getElementById('showing').textContent.includes('Barbara')",
        "the shown run named",
    )
    .await;
    clean_screenshot(&client, "instructor").await;

    client.goto(&server.url("/lab/ppo")).await.unwrap();
    wait_for(&client, "const b = document.getElementById('shown-banner'); return !b.hidden && b.textContent.includes(\"vpg on cartpole, Barbara's run\");", "the banner on a student's page").await;
    client
        .find(Locator::LinkText("follow it live"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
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
    clean_screenshot(&client, "follow").await;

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
    // Who has what: the table's counts are the server's.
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

    eval(client, "const s = document.getElementById('train-delay'); s.value = '0'; s.dispatchEvent(new Event('change')); return true;").await;
    // The control reaches the run within one paced update (150 ms), and applies after it.
    tokio::time::sleep(Duration::from_millis(400)).await;
    let switched = server.get_json(&format!("/api/runs/{id}")).await["updates"]
        .as_u64()
        .unwrap() as usize;
    let wanted = switched + 12;
    let deadline = Instant::now() + Duration::from_secs(30);
    while server.get_json(&format!("/api/runs/{id}")).await["updates"]
        .as_u64()
        .unwrap()
        < wanted as u64
    {
        assert!(
            Instant::now() < deadline,
            "{url}: no full speed after the switch"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let sent: Vec<f64> = run_metrics(server, &id).await[switched..wanted]
        .iter()
        .map(|m| m["sent_at_ms"].as_f64().unwrap())
        .collect();
    let mut gaps: Vec<f64> = sent.windows(2).map(|w| w[1] - w[0]).collect();
    gaps.sort_by(f64::total_cmp);
    assert!(
        gaps[gaps.len() / 2] < 75.0,
        "{url}: updates after the switch {gaps:?} ms apart, the pace's wait is 150 ms"
    );
    server
        .post_json(
            &format!("/api/runs/{id}/control"),
            &json!({"action": "stop"}),
        )
        .await;
}

#[tokio::test]
async fn lab_pages_train_at_lecture_pace_from_the_first_update_until_switched_to_full_speed() {
    let session = session().await;
    assert_lecture_pace_then_full_speed(&session, "/lab/ppo?env=cartpole", "ppo-lab").await;
    assert_lecture_pace_then_full_speed(&session, "/lab/gail?env=cartpole", "imitation-lab").await;
    finish(session.client.clone(), "lecture_pace").await;
}

/// The imitation page at `path`, run to its end at full speed from its defaults: the last
/// metric's report, read from the server.
async fn imitation_page_at_its_defaults(session: &Session, path: &str) -> Value {
    session
        .client
        .goto(&session.server.url(path))
        .await
        .unwrap();
    let id = run_the_imitation_page(&session.client).await;
    let metrics = run_metrics(&session.server, &id).await;
    metrics.last().unwrap()["report"].clone()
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

#[tokio::test]
async fn gail_page_opens_on_a_policy_that_earns_the_experts_return() {
    let session = session().await;
    let last = imitation_page_at_its_defaults(&session, "/lab/gail").await;
    let evaluation = &last["evaluation"];
    let (greedy, expert) = (
        evaluation["greedy_return"].as_f64().unwrap(),
        evaluation["expert_return"].as_f64().unwrap(),
    );
    assert!(
        (greedy - expert).abs() <= 0.1 * expert.abs(),
        "greedy {greedy} against the demonstrations' {expert}"
    );
    assert_summary(
        &session.client,
        "greedy_return",
        &evaluation["greedy_return"],
    )
    .await;
    finish(session.client.clone(), "gail-defaults").await;
}

#[tokio::test]
async fn apprenticeship_page_opens_on_a_margin_that_falls_for_many_iterations() {
    let title = "margin t = ||mu_E - mu_bar||";
    let session = session().await;
    let engine = compute_api(
        &session.server,
        "/api/irl/apprenticeship",
        json!({"map": "station", "features": "coords", "seed": 0}),
    )
    .await;
    let steps = engine["steps"].as_array().unwrap().len();
    assert!(steps >= 5, "{steps} iterations at the defaults");
    session
        .client
        .goto(&session.server.url("/lab/apprenticeship"))
        .await
        .unwrap();
    wait_for_points(&session.client, title, steps).await;
    let margins = column(&engine["steps"], &["margin"]);
    assert_plotted(&session.client, title, 1, &margins).await;
    finish(session.client.clone(), "apprenticeship-defaults").await;
}

/// An exact lab's page opened on its defaults (seed 0, its own map), once `title` shows the
/// `points` of the server's answer at those defaults, which `body` asks for.
async fn exact_page_at_its_defaults(
    session: &Session,
    path: &str,
    endpoint: &str,
    body: Value,
    title: &str,
    points: impl Fn(&Value) -> usize,
) -> Value {
    let engine = compute_api(&session.server, endpoint, body).await;
    session
        .client
        .goto(&session.server.url(path))
        .await
        .unwrap();
    wait_for_points(&session.client, title, points(&engine)).await;
    engine
}

/// The importance-sampling, surrogate and clip pages at their defaults, each showing its claim.
#[tokio::test]
async fn theory_pages_open_on_their_point() {
    let session = session().await;
    let client = session.client.clone();

    // Importance sampling: the trajectory weight's exact variance grows with every step.
    let title = "log variance of the weight";
    let body = json!({"map": "small", "seed": 0});
    let horizons = |e: &Value| e["horizons"].as_array().unwrap().len();
    let engine = exact_page_at_its_defaults(
        &session,
        "/lab/theory/is",
        "/api/theory/is",
        body,
        title,
        horizons,
    )
    .await;
    let exact: Vec<Option<f64>> = column(&engine["horizons"], &["exact_variance"])
        .into_iter()
        .map(|v| v.map(f64::ln))
        .collect();
    assert_plotted(&client, title, 2, &exact).await;
    assert!(exact.windows(2).all(|w| w[1] > w[0]), "{exact:?}");

    // The surrogate: the bound guarantees improvement somewhere near pi, lies under the true
    // improvement everywhere, and under the loss toward the worst actions too.
    let title = "improvement, surrogate and bound";
    let body = json!({"map": "small", "seed": 0});
    let curve = |e: &Value| e["curve"].as_array().unwrap().len();
    let engine = exact_page_at_its_defaults(
        &session,
        "/lab/theory/surrogate",
        "/api/theory/surrogate",
        body,
        title,
        curve,
    )
    .await;
    let (improvement, bound) = (
        column(&engine["curve"], &["improvement"]),
        column(&engine["curve"], &["bound"]),
    );
    assert!(
        bound.iter().any(|b| b.unwrap() > 0.0),
        "a guaranteed region: {bound:?}"
    );
    assert!(
        improvement
            .iter()
            .zip(&bound)
            .all(|(i, b)| i.unwrap() >= b.unwrap() - 1e-9)
    );
    let worse = "toward the worst actions: improvement and bound";
    let (down, down_bound) = (
        column(&engine["worse_curve"], &["improvement"]),
        column(&engine["worse_curve"], &["bound"]),
    );
    assert_plotted(&client, worse, 1, &down).await;
    assert_plotted(&client, worse, 3, &down_bound).await;
    assert!(down.iter().all(|i| i.unwrap() < 0.0), "{down:?}");
    assert!(
        down.iter()
            .zip(&down_bound)
            .all(|(i, b)| i.unwrap() >= b.unwrap() - 1e-9)
    );

    // The clipped objective: a real PPO-Clip update leaves most ratios inside the clip band,
    // where the objective still pays for moving them.
    let title = "ratios after the first update";
    let bins = |e: &Value| {
        e["ratios"][0]["histogram"]["counts"]
            .as_array()
            .unwrap()
            .len()
    };
    let engine = exact_page_at_its_defaults(
        &session,
        "/lab/theory/clip",
        "/api/theory/clip",
        json!({"seed": 0}),
        title,
        bins,
    )
    .await;
    let inside = engine["ratios"][0]["histogram"]["inside_band"]
        .as_f64()
        .unwrap();
    assert!(inside > 0.5, "{inside} of the ratios inside the band");
    let counts = column(&engine["ratios"][0]["histogram"]["counts"], &[]);
    assert_plotted(&client, title, 1, &counts).await;
    finish(client, "theory-defaults").await;
}

#[tokio::test]
async fn irl_page_opens_on_a_reward_whose_visits_match_the_demonstrations() {
    let session = session().await;
    let last = imitation_page_at_its_defaults(&session, "/lab/irl").await;
    assert_eq!(last["summary"]["converged"], true, "{last}");
    let shown = text_of(
        &session.client,
        Locator::Css("#summary [data-key=\"converged\"]"),
    )
    .await;
    assert_eq!(shown, "yes");
    // The goal, which every demonstration ends in, is recovered as the best cell of the map.
    let rewards = last["summary"]["reward_map"].as_array().unwrap();
    let cell = |r: usize, c: usize| rewards[r][c].as_f64().unwrap();
    let best = rewards
        .iter()
        .flat_map(|row| row.as_array().unwrap().iter().filter_map(Value::as_f64))
        .fold(f64::MIN, f64::max);
    assert_eq!(
        cell(4, 4),
        best,
        "small's goal at row 4, column 4: {rewards:?}"
    );
    finish(session.client.clone(), "irl-defaults").await;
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

/// The bytes the page in `client` moved over the network once it settled (no new request for a
/// second): its document and everything it fetched, by the performance timeline's transfer
/// sizes, which count headers and compressed bodies and are 0 for what came from the cache.
async fn bytes_on_the_wire(client: &Client) -> f64 {
    let count = "return document.readyState === 'complete' ? performance.getEntriesByType('resource').length : -1;";
    let mut seen = eval(client, count).await;
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        tokio::time::sleep(Duration::from_secs(1)).await;
        let now = eval(client, count).await;
        if now == seen && now != json!(-1) {
            break;
        }
        assert!(Instant::now() < deadline, "the page never settled");
        seen = now;
    }
    eval(
        client,
        "return [...performance.getEntriesByType('navigation'), ...performance.getEntriesByType('resource')].reduce((sum, e) => sum + e.transferSize, 0);",
    )
    .await
    .as_f64()
    .unwrap()
}

/// Each page the home page links to, in a browser with an empty cache, then reloaded: a
/// classroom of 200 on one Wi-Fi loads each page once and reloads it often.
#[tokio::test]
async fn every_lab_page_loads_in_300_kb_and_reloads_in_30() {
    let _turn = one_at_a_time().await;
    let server = Server::start();
    let home = reqwest::get(server.url("/"))
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    let pages: Vec<&str> = home
        .split("href=\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .filter(|href| href.starts_with("/lab/"))
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    assert_eq!(
        pages.len(),
        registry::LABS
            .iter()
            .filter(|lab| lab.path.starts_with("/lab/"))
            .count(),
        "{pages:?}"
    );
    let mut weights = Vec::new();
    for page in pages {
        let (_driver, client) = browser().await;
        client.goto(&server.url(page)).await.unwrap();
        let first = bytes_on_the_wire(&client).await;
        eval(&client, "location.reload(); return true;").await;
        tokio::time::sleep(Duration::from_millis(300)).await;
        let reload = bytes_on_the_wire(&client).await;
        client.close().await.unwrap();
        weights.push((page, first, reload));
    }
    for &(page, first, reload) in &weights {
        eprintln!("{page}: {first} bytes on the first load, {reload} on a reload");
        assert!(
            first <= 300_000.0 && reload <= 30_000.0,
            "{page}: {first} bytes on the first load, {reload} on a reload; all: {weights:?}"
        );
    }
}

/// The GAE page's bias-and-variance section at its defaults (a value off by half a unit): as
/// lambda grows from 0 to 1 the squared bias falls and the variance grows, step by step.
#[tokio::test]
async fn gae_page_opens_on_lambda_trading_bias_for_variance() {
    let session = session().await;
    let title = "GAE(lambda): error against the exact advantage";
    let body = json!({"map": "small", "seed": 0});
    let lambdas = |e: &Value| e["lambdas"].as_array().unwrap().len();
    let engine = exact_page_at_its_defaults(
        &session,
        "/lab/gae",
        "/api/theory/gae-bias",
        body,
        title,
        lambdas,
    )
    .await;
    let bias = column(&engine["lambdas"], &["error", "bias_squared"]);
    let variance = column(&engine["lambdas"], &["error", "variance"]);
    assert_plotted(&session.client, title, 1, &bias).await;
    assert_plotted(&session.client, title, 2, &variance).await;
    assert!(
        bias.windows(2).all(|w| w[1] < w[0]),
        "squared bias {bias:?}"
    );
    assert!(
        variance.windows(2).all(|w| w[1] > w[0]),
        "variance {variance:?}"
    );
    finish(session.client.clone(), "gae-defaults").await;
}
