//! The labs in a real browser, one test per lab: headless Chromium driven over WebDriver
//! (chromedriver), against the real binary. Each compares what the page shows with the
//! server's own data. Screenshots are saved under `target/screenshots/`. The tests take turns,
//! so that a 2-core machine runs one browser at a time.

#[path = "../common/mod.rs"]
mod common;

use common::Server;
use fantoccini::actions::{InputSource, MOUSE_BUTTON_LEFT, MouseActions, PointerAction};
use fantoccini::{Client, ClientBuilder, Locator};
use policylab::runs::registry;
use serde_json::{Value, json};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

mod accessibility;
mod gae;
mod home;
mod homework;
mod imitation;
mod instructor;
mod inverse_rl;
mod ppo;
mod theory;
mod tools;

/// chromedriver and the browser it runs, both ended when dropped (also when a test fails before
/// closing its session, which would leave Chromium running), and then the folder of the
/// browser's profile, downloads and temporary files removed.
struct Driver {
    process: Child,
    folder: tempfile::TempDir,
}

impl Driver {
    fn profile(&self) -> std::path::PathBuf {
        self.folder.path().join("profile")
    }

    /// Where the browser saves downloads.
    fn downloads(&self) -> std::path::PathBuf {
        self.folder.path().join("downloads")
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.process.kill();
        let _ = self.process.wait();
        let browser = self.profile().display().to_string();
        let _ = Command::new("pkill").args(["-f", &browser]).status();
        // Chromium writes its profile until it exits: the folder goes after it.
        let deadline = Instant::now() + Duration::from_secs(10);
        while Instant::now() < deadline
            && Command::new("pgrep")
                .args(["-f", &browser])
                .stdout(Stdio::null())
                .status()
                .is_ok_and(|s| s.success())
        {
            std::thread::sleep(Duration::from_millis(50));
        }
    }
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

impl Session {
    /// Its turn, server, driver and browser, for a test that uses them apart.
    fn parts(self) -> (tokio::sync::MutexGuard<'static, ()>, Server, Driver, Client) {
        (self._turn, self.server, self._driver, self.client)
    }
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

/// chromedriver on a port it binds itself (`--port=0`), read from what it prints, with
/// `temporary` as its and its browsers' temporary directory. A start that ends before it names
/// its port (seen once in a busy suite) is tried again.
fn chromedriver_on_a_free_port(temporary: &std::path::Path) -> (Child, u16) {
    (0..3)
        .find_map(|_| start_chromedriver(temporary))
        .expect("chromedriver says the port it listens on")
}

fn start_chromedriver(temporary: &std::path::Path) -> Option<(Child, u16)> {
    use std::io::BufRead;
    let mut process = Command::new("chromedriver")
        .arg("--port=0")
        .env("TMPDIR", temporary)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut said = std::io::BufReader::new(process.stdout.take().unwrap()).lines();
    let port = said.by_ref().find_map(|line| {
        let line = line.ok()?;
        let rest = line.split("started successfully on port ").nth(1)?;
        rest.trim_end_matches('.').parse().ok()
    });
    let Some(port) = port else {
        let _ = process.kill();
        let _ = process.wait();
        return None;
    };
    // Keep reading, so chromedriver never writes into a closed pipe.
    std::thread::spawn(move || said.for_each(drop));
    Some((process, port))
}

/// Chromium without a GPU, drawing pages as a screen would.
async fn browser() -> (Driver, Client) {
    browser_with(&["--disable-gpu"]).await
}

/// Chromium drawing WebGL in software (SwiftShader), for the Rerun web viewer.
async fn webgl_browser() -> (Driver, Client) {
    browser_with(&[
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--ignore-gpu-blocklist",
    ])
    .await
}

async fn browser_with(drawing: &[&str]) -> (Driver, Client) {
    require("chromium");
    require("chromedriver");
    let folder = common::scratch("chromium");
    let (process, port) = chromedriver_on_a_free_port(folder.path());
    let driver = Driver { process, folder };
    let profile_dir = format!("--user-data-dir={}", driver.profile().display());
    let args: Vec<&str> = [
        "--headless",
        "--no-sandbox",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-dev-shm-usage",
        "--window-size=1400,1100",
        &profile_dir,
    ]
    .into_iter()
    .chain(drawing.iter().copied())
    .collect();
    let capabilities = json!({
        "goog:chromeOptions": {
            "binary": "/usr/bin/chromium",
            "prefs": { "download.default_directory": driver.downloads().display().to_string(), "download.prompt_for_download": false },
            "args": args,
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

/// Waits until the page has loaded and asked for nothing new for `quiet`: its scripts have
/// drawn it.
async fn settled(client: &Client, quiet: Duration) {
    let count = "return document.readyState === 'complete' ? performance.getEntriesByType('resource').length : -1;";
    let mut seen = eval(client, count).await;
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        tokio::time::sleep(quiet).await;
        let now = eval(client, count).await;
        if now == seen && now != json!(-1) {
            return;
        }
        assert!(Instant::now() < deadline, "the page never settled");
        seen = now;
    }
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
    press(client, Locator::Id("start")).await;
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
    press(client, Locator::Id(id)).await;
}

/// Clicks what `locator` finds.
async fn press(client: &Client, locator: Locator<'_>) {
    client.find(locator).await.unwrap().click().await.unwrap();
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

/// A number with three significant digits, as the pages' equations write it.
fn three_digits(value: f64) -> String {
    let digits = 2 - value.abs().log10().floor() as i32;
    let rounded = format!("{:.*}", digits.max(0) as usize, value);
    rounded
        .trim_end_matches('0')
        .trim_end_matches('.')
        .replace('-', "\u{2212}")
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
