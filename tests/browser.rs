//! The labs in a real browser: headless Chromium driven over WebDriver (chromedriver), against
//! the real binary. Screenshots of each page are saved under `target/screenshots/`.

mod common;

use common::Server;
use fantoccini::actions::{InputSource, MOUSE_BUTTON_LEFT, MouseActions, PointerAction};
use fantoccini::{Client, ClientBuilder, Locator};
use serde_json::{Value, json};
use std::net::TcpListener;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

struct Driver(Child);

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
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

async fn browser() -> (Driver, Client) {
    require("chromium");
    require("chromedriver");
    let port = free_port();
    let driver = Driver(
        Command::new("chromedriver")
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap(),
    );
    let profile =
        std::env::temp_dir().join(format!("policylab-chromium-{}-{port}", std::process::id()));
    let capabilities = json!({
        "goog:chromeOptions": {
            "binary": "/usr/bin/chromium",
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

#[tokio::test]
async fn the_labs_work_in_a_real_browser() {
    let server = Server::start();
    let (_driver, client) = browser().await;

    for (path, name) in [
        ("/", "home"),
        ("/lab/gae", "gae"),
        ("/lab/ppo", "ppo"),
        ("/lab/compare", "compare"),
    ] {
        client.goto(&server.url(path)).await.unwrap();
        tokio::time::sleep(Duration::from_millis(500)).await;
        assert_eq!(
            page_errors(&client).await,
            Vec::<Value>::new(),
            "{path} has script errors"
        );
        screenshot(&client, name).await;
    }

    // The GAE calculator: with lambda = 1 the first advantage is the discounted return.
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
    let first_row = text_of(&client, Locator::Css("#gae-table tr[data-step='0']")).await;
    assert!(
        first_row.ends_with("1.750"),
        "A_0 for lambda = 1 should be 1 + 0.5 + 0.25: {first_row}"
    );

    // A CartPole PPO run: the return chart and the animation update.
    start_lab(
        &client,
        &server.url("/lab/ppo?env=cartpole&algo=ppo-clip&seed=4&total_steps=2000000"),
    )
    .await;
    wait_for(
        &client,
        "return +document.getElementById('ppo-lab').dataset.updates >= 3;",
        "three updates",
    )
    .await;
    wait_for(&client, "return +(document.querySelector('[data-chart=\"mean return\"]').dataset.points || 0) >= 3;", "return chart points").await;
    wait_for(
        &client,
        "return +(document.getElementById('env-view').dataset.frames || 0) >= 20;",
        "animation frames",
    )
    .await;

    // Move epsilon mid-run: the server acknowledges it and the charts mark the moment.
    eval(&client, "const s = document.querySelector('[data-param=clip_eps] input'); s.value = 400; s.dispatchEvent(new Event('change'));").await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent.startsWith('clip_eps set to 0.4');",
        "the acknowledged change",
    )
    .await;
    wait_for(
        &client,
        "return document.querySelector('[data-chart=\"clip fraction\"]').dataset.marks === '1';",
        "a mark on the chart",
    )
    .await;
    screenshot(&client, "ppo-running").await;
    assert_eq!(page_errors(&client).await, Vec::<Value>::new());

    // "Open in Rerun" carries the proxy's address and the run's recording id.
    let run_id = eval(
        &client,
        "return document.getElementById('ppo-lab').dataset.run;",
    )
    .await;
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
    assert!(
        href.contains(&format!("recording_id={}", run_id.as_str().unwrap())),
        "{href}"
    );

    // The copied address reproduces the configuration.
    let copied = client.current_url().await.unwrap();
    assert!(copied.as_str().contains("clip_eps=0.4"), "{copied}");
    client.goto(copied.as_str()).await.unwrap();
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

    // PPO-KL: the beta chart follows the adaptive coefficient, and the objective names d_targ.
    start_lab(
        &client,
        &server.url("/lab/ppo?env=cartpole&algo=ppo-kl&seed=1"),
    )
    .await;
    wait_for(
        &client,
        "return +(document.querySelector('[data-chart=\"beta\"]').dataset.points || 0) >= 3;",
        "beta points",
    )
    .await;
    let objective = text_of(&client, Locator::Id("objective")).await;
    assert!(
        objective.contains("targ"),
        "the KL objective shows its target: {objective}"
    );
    screenshot(&client, "ppo-kl-running").await;
    assert_eq!(page_errors(&client).await, Vec::<Value>::new());

    // A gridworld run shows the value heatmap and the agent.
    start_lab(
        &client,
        &server
            .url("/lab/ppo?env=gridworld&map=small&algo=trpo&hidden_layers=0&learning_rate=0.05"),
    )
    .await;
    wait_for(
        &client,
        "return +document.getElementById('ppo-lab').dataset.updates >= 5;",
        "gridworld updates",
    )
    .await;
    wait_for(
        &client,
        "return +(document.getElementById('env-view').dataset.frames || 0) >= 3;",
        "the agent moving",
    )
    .await;
    screenshot(&client, "gridworld-running").await;
    assert_eq!(page_errors(&client).await, Vec::<Value>::new());

    // A comparison: two configurations, two seeds each, aggregated into median and band.
    start_lab(&client, &server.url("/lab/compare?env=cartpole&algo=ppo-clip&seeds=2&total_steps=8192&configs=clip_eps%3D0.1|clip_eps%3D0.3")).await;
    wait_for(
        &client,
        "return document.getElementById('compare-lab').dataset.runs === '4';",
        "four runs",
    )
    .await;
    wait_for(&client, "return +(document.querySelector('[data-chart=\"mean return\"]').dataset.points || 0) >= 10;", "aggregated points").await;
    tokio::time::sleep(Duration::from_millis(1500)).await;
    screenshot(&client, "compare-running").await;
    assert_eq!(page_errors(&client).await, Vec::<Value>::new());

    // Paint a wall in the editor: the cell changes in the map, and the address keeps it.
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
    let click = MouseActions::new("mouse".into())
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
    client.perform_actions(click).await.unwrap();
    wait_for(
        &client,
        "return new URLSearchParams(location.search).get('grid') === 'S...|.#..|...G';",
        "the painted wall",
    )
    .await;
    screenshot(&client, "editor-painted").await;
    let presets = client.find_all(Locator::Css("#preset-bar .preset")).await;
    assert!(
        presets.is_err() || presets.unwrap().is_empty(),
        "the editor has no preset bar"
    );
    client.goto(&server.url("/lab/ppo")).await.unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#preset-bar .preset.builtin').length >= 3;",
        "the preset bar",
    )
    .await;
    assert_eq!(page_errors(&client).await, Vec::<Value>::new());

    // The Rerun web viewer this binary hosts: its page, its JavaScript and its wasm.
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
    client.goto(href).await.unwrap();
    tokio::time::sleep(Duration::from_secs(5)).await;
    screenshot(&client, "rerun-viewer").await;
    client.goto(&server.url("/recordings")).await.unwrap();
    wait_for(
        &client,
        "return document.querySelectorAll('#recordings tr[data-recording]').length >= 1;",
        "the recordings list",
    )
    .await;
    screenshot(&client, "recordings").await;
    assert_eq!(page_errors(&client).await, Vec::<Value>::new());
    client.close().await.unwrap();
}
