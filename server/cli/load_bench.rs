//! `policylab bench --only load`: a classroom on loopback. 50 sessions each start a CartPole
//! PPO run over HTTP (all 50 train at once), 200 viewers watch them over the real WebSocket
//! (four a run, each with its run's session), and pages are loaded throughout, for
//! `--seconds`. The server runs on a runtime of its own, the students on another, the page
//! timer on a thread of its own. The figures:
//! errors, metrics that arrived out of order (dropped or repeated), how late metrics reach a
//! viewer, how long a page takes, and the process's peak memory.

use super::watch_bench::{now_ms, open_viewer};
use crate::random_id;
use crate::runs::RunManager;
use crate::runs::headless::quantile;
use crate::store::Store;
use crate::web::session::COOKIE;
use crate::web::{AppState, router};
use futures_util::StreamExt;
use serde_json::{Value, json};
use std::sync::Arc;
use std::time::{Duration, Instant};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio_tungstenite::tungstenite::Message;

const SESSIONS: usize = 50;
const VIEWERS_PER_RUN: usize = 4;

/// What one viewer saw.
#[derive(Default)]
struct Watched {
    metrics: u64,
    out_of_order: u64,
    /// Milliseconds from publication to arrival, of the metrics published after it connected.
    latencies: Vec<f64>,
}

/// Counts every metric of one run's socket until `deadline`, checking they come one after
/// another.
async fn watch(
    address: std::net::SocketAddr,
    run: String,
    session: String,
    deadline: Instant,
) -> Result<Watched, String> {
    let mut socket = open_viewer(address, &run, &session).await?;
    let connected_ms = now_ms();
    let mut watched = Watched::default();
    let mut last_index = 0;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        let message = match tokio::time::timeout(left, socket.next()).await {
            Err(_) => return Ok(watched),
            Ok(Some(Ok(message))) => message,
            Ok(other) => return Err(format!("the socket of {run} ended: {other:?}")),
        };
        // Animation frames are most of the traffic; only what may be a metric is read (the
        // hello holds the last metric too, so the type is checked once parsed).
        let Message::Text(text) = message else {
            continue;
        };
        if !text.contains("\"metrics\"") {
            continue;
        }
        let event: Value = serde_json::from_str(&text).map_err(|e| e.to_string())?;
        if event["type"] != "metrics" {
            continue;
        }
        let index = event["index"].as_u64().unwrap_or(0);
        watched.metrics += 1;
        watched.out_of_order += u64::from(index != last_index + 1);
        last_index = index;
        let sent = event["sent_at_ms"].as_u64().unwrap_or(0);
        if sent >= connected_ms {
            watched.latencies.push(now_ms().saturating_sub(sent) as f64);
        }
    }
}

/// One HTTP/1.1 request over a fresh connection (closed by the request's header): the whole
/// response.
async fn exchange(address: std::net::SocketAddr, request: &str) -> Result<Vec<u8>, String> {
    let mut stream = tokio::net::TcpStream::connect(address)
        .await
        .map_err(|e| e.to_string())?;
    stream
        .write_all(request.as_bytes())
        .await
        .map_err(|e| e.to_string())?;
    let mut response = Vec::new();
    stream
        .read_to_end(&mut response)
        .await
        .map_err(|e| e.to_string())?;
    Ok(response)
}

/// One page load over a fresh connection: milliseconds to the last byte, or why it failed.
async fn load_page(address: std::net::SocketAddr, session: &str) -> Result<f64, String> {
    let started = Instant::now();
    let request = format!(
        "GET /lab/ppo HTTP/1.1\r\nHost: {address}\r\nCookie: {COOKIE}={session}\r\nConnection: close\r\n\r\n"
    );
    let response = exchange(address, &request).await?;
    if !response.starts_with(b"HTTP/1.1 200") {
        return Err(String::from_utf8_lossy(&response[..response.len().min(80)]).into_owned());
    }
    Ok(started.elapsed().as_secs_f64() * 1000.0)
}

/// Kilobytes of the process's peak resident memory (Linux), if it can be read.
fn peak_memory_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn summary(mut values: Vec<f64>) -> Value {
    values.sort_by(f64::total_cmp);
    json!({
        "p50": quantile(&values, 0.5),
        "p99": quantile(&values, 0.99),
        "max": values.last(),
        "count": values.len(),
    })
}

/// `POST /api/runs` as `session` over a fresh connection: the new run's id.
async fn create_run(
    address: std::net::SocketAddr,
    session: &str,
    body: &str,
) -> Result<String, String> {
    let request = format!(
        "POST /api/runs HTTP/1.1\r\nHost: {address}\r\nCookie: {COOKIE}={session}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    );
    let response = exchange(address, &request).await?;
    let text = String::from_utf8_lossy(&response);
    let (head, json) = text.split_once("\r\n\r\n").unwrap_or((&text, ""));
    if !head.starts_with("HTTP/1.1 201") {
        return Err(format!("the run was refused: {head} {json}"));
    }
    let created: Value = serde_json::from_str(json).map_err(|e| e.to_string())?;
    created["id"]
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| format!("no id in {json}"))
}

/// Loads `/lab/ppo` every 100 ms until `deadline`, on a thread and runtime of its own, so
/// that what is timed is the server's answer and not the load generator's turn: the load
/// times, and how many loads failed.
fn time_pages(
    address: std::net::SocketAddr,
    session: String,
    deadline: Instant,
) -> std::thread::JoinHandle<Result<(Vec<f64>, u64), String>> {
    std::thread::spawn(move || {
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .map_err(|e| e.to_string())?;
        runtime.block_on(async {
            let (mut times, mut errors) = (Vec::new(), 0);
            while Instant::now() < deadline {
                match load_page(address, &session).await {
                    Ok(ms) => times.push(ms),
                    Err(_) => errors += 1,
                }
                tokio::time::sleep(Duration::from_millis(100)).await;
            }
            Ok((times, errors))
        })
    })
}

pub fn classroom(seconds: u64) -> Result<Value, String> {
    // The server has a runtime of its own, as `policylab serve` does; the students' 50
    // sessions and 200 viewers run on another, as other machines would.
    crate::runs::pool::a_heap_per_thread();
    let server = tokio::runtime::Runtime::new().map_err(|e| e.to_string())?;
    let students = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .on_thread_start(|| crate::runs::pool::set_niceness(10))
        .build()
        .map_err(|e| e.to_string())?;
    let data = std::env::temp_dir().join(format!("policylab-load-{}", std::process::id()));
    let store = Arc::new(Store::open(&data).map_err(|e| e.to_string())?);
    let recording = crate::runs::Recording {
        target: crate::recording::RecordingTarget {
            directory: crate::recording::recordings_dir(&data),
            proxy_url: None,
        },
        store: Some(store.clone()),
    };
    let state = AppState {
        runs: Arc::new(RunManager::new(SESSIONS, Some(recording))),
        store,
        rerun: None,
        rate: crate::web::rate::RateLimit::per_second(1e9),
        classroom: std::sync::Arc::new(crate::web::instructor::Classroom::without_instructor()),
        homework: Arc::new(crate::homework::Homework::lecture()),
    };
    let listener = server
        .block_on(tokio::net::TcpListener::bind("127.0.0.1:0"))
        .map_err(|e| e.to_string())?;
    let address = listener.local_addr().map_err(|e| e.to_string())?;
    server.spawn(axum::serve(listener, router(state.clone())).into_future());
    let body =
        json!({"env": "cartpole", "algo": "ppo-clip", "params": {"total_steps": 1e9}}).to_string();
    let sessions: Vec<String> = (0..SESSIONS).map(|_| random_id()).collect();
    let runs = students.block_on(async {
        let mut ids = Vec::new();
        for session in &sessions {
            ids.push(create_run(address, session, &body).await?);
        }
        Ok::<_, String>(ids)
    })?;
    let deadline = Instant::now() + Duration::from_secs(seconds);
    let pages = time_pages(address, sessions[0].clone(), deadline);
    let figures = students.block_on(async {
        let viewers: Vec<_> = (0..SESSIONS * VIEWERS_PER_RUN)
            .map(|i| {
                let (run, session) = (runs[i % SESSIONS].clone(), sessions[i % SESSIONS].clone());
                tokio::spawn(watch(address, run, session, deadline))
            })
            .collect();
        let (mut errors, mut metrics, mut out_of_order) = (0u64, 0u64, 0u64);
        let mut latencies = Vec::new();
        for viewer in viewers {
            match viewer.await {
                Ok(Ok(watched)) => {
                    metrics += watched.metrics;
                    out_of_order += watched.out_of_order;
                    latencies.extend(watched.latencies);
                }
                _ => errors += 1,
            }
        }
        let (page_times, page_errors) = pages
            .join()
            .map_err(|_| "the page timer panicked".to_string())??;
        Ok::<_, String>(json!({
            "viewer_errors": errors,
            "page_errors": page_errors,
            "metrics_received": metrics,
            "metrics_dropped_or_repeated": out_of_order,
            "metric_latency_ms": summary(latencies),
            "page_load_ms": summary(page_times),
        }))
    })?;
    let updates: usize = state.runs.list().iter().map(|run| run.updates()).sum();
    state.runs.shutdown(Duration::from_secs(10));
    let _ = std::fs::remove_dir_all(&data);
    let mut figures = figures;
    figures["sessions"] = json!(SESSIONS);
    figures["runs_training_at_once"] = json!(SESSIONS);
    figures["viewers"] = json!(SESSIONS * VIEWERS_PER_RUN);
    figures["seconds"] = json!(seconds);
    figures["updates_trained"] = json!(updates);
    figures["peak_memory_mib"] = json!(peak_memory_kib().map(|k| k / 1024));
    Ok(figures)
}
