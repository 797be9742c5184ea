//! `policylab bench --only watch`: what watching and recording cost. The same CartPole PPO run trains once
//! with nobody watching and once with a viewer on a real WebSocket of the real server; the
//! figures are both speeds, their ratio, how late metrics arrive and how many frames a second
//! the viewer gets.

use crate::runs::catalogue::RunRequest;
use crate::runs::headless::quantile;
use crate::runs::{RunManager, RunState};
use crate::store::Store;
use crate::web::{AppState, router};
use futures_util::StreamExt;
use serde_json::{Value, json};
use std::sync::Arc;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};
use tokio_tungstenite::tungstenite::Message;
use tokio_tungstenite::tungstenite::client::IntoClientRequest;

const STEPS: f64 = 100_000.0;

fn request() -> RunRequest {
    RunRequest {
        env: "cartpole".into(),
        map: None,
        map_text: None,
        algo: "ppo-clip".into(),
        params: [("total_steps".to_string(), STEPS)].into(),
        seed: 0,
        demonstrations: None,
        features: None,
        transfer_map: None,
        train_delay_ms: None,
    }
}

pub(super) type Socket =
    tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

/// A viewer's WebSocket on the run `id`, in the run's session.
pub(super) async fn open_viewer(
    address: std::net::SocketAddr,
    id: &str,
    session: &str,
) -> Result<Socket, String> {
    let mut request = format!("ws://{address}/api/runs/{id}/ws")
        .into_client_request()
        .map_err(|e| e.to_string())?;
    let cookie = format!("{}={session}", crate::web::session::COOKIE);
    request
        .headers_mut()
        .insert("cookie", cookie.parse().map_err(|e| format!("{e}"))?);
    let (socket, _) = tokio_tungstenite::connect_async(request)
        .await
        .map_err(|e| e.to_string())?;
    Ok(socket)
}

pub(super) fn now_ms() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as u64)
}

/// Env steps per second of a finished run, from its last metrics.
fn steps_per_second(runs: &RunManager, id: &str) -> f64 {
    let last = runs
        .get(id)
        .and_then(|run| run.summary().last)
        .unwrap_or(Value::Null);
    last["progress"].as_f64().unwrap_or(0.0)
        / last["wall_seconds"].as_f64().unwrap_or(f64::INFINITY)
}

pub fn watched_run() -> Result<Value, String> {
    let runtime = tokio::runtime::Runtime::new().map_err(|e| e.to_string())?;
    let data = std::env::temp_dir().join(format!("policylab-bench-{}", std::process::id()));
    let state = AppState {
        runs: Arc::new(RunManager::new(2, None)),
        store: Arc::new(Store::open(&data).map_err(|e| e.to_string())?),
        rerun: None,
        rate: crate::web::rate::RateLimit::per_second(1e9),
        classroom: std::sync::Arc::new(crate::web::instructor::Classroom::without_instructor()),
        homework: Arc::new(crate::homework::Homework::lecture()),
    };
    let config = request()
        .validate(&|_| Err("a saved map".into()))
        .map_err(|e| e.error)?;

    let session = crate::random_id();
    let alone = state
        .runs
        .create(config.clone(), &session)
        .map_err(|e| e.0)?;
    wait_until_over(&alone);
    let unwatched = steps_per_second(&state.runs, &alone.id);

    let (latencies, frames, seconds, watched_id) = runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
            .await
            .map_err(|e| e.to_string())?;
        let address = listener.local_addr().map_err(|e| e.to_string())?;
        tokio::spawn(axum::serve(listener, router(state.clone())).into_future());
        let run = state.runs.create(config, &session).map_err(|e| e.0)?;
        let mut socket = open_viewer(address, &run.id, &session).await?;
        let started = Instant::now();
        let (mut latencies, mut frames) = (Vec::new(), 0u64);
        while let Some(Ok(Message::Text(text))) = socket.next().await {
            let event: Value = serde_json::from_str(&text).map_err(|e| e.to_string())?;
            match event["type"].as_str() {
                Some("metrics") => latencies
                    .push(now_ms().saturating_sub(event["sent_at_ms"].as_u64().unwrap_or(0))),
                Some("frame") => frames += 1,
                Some("state") if event["state"] == json!(RunState::Finished) => break,
                _ => {}
            }
        }
        Ok::<_, String>((
            latencies,
            frames,
            started.elapsed().as_secs_f64(),
            run.id.clone(),
        ))
    })?;
    let watched = steps_per_second(&state.runs, &watched_id);
    let mut sorted: Vec<f64> = latencies.iter().map(|&ms| ms as f64).collect();
    sorted.sort_by(f64::total_cmp);
    let percentile = |q: f64| quantile(&sorted, q);
    let _ = std::fs::remove_dir_all(&data);
    Ok(json!({
        "run": "CartPole PPO-Clip, rl-zoo configuration, 100k steps",
        "unwatched_steps_per_second": unwatched.round(),
        "watched_steps_per_second": watched.round(),
        "watched_over_unwatched": (watched / unwatched * 1000.0).round() / 1000.0,
        "metric_latency_ms": { "median": percentile(0.5), "p95": percentile(0.95), "max": sorted.last(), "count": sorted.len() },
        "frames_per_second": (frames as f64 / seconds * 10.0).round() / 10.0,
    }))
}

fn wait_until_over(run: &crate::runs::Run) {
    while !run.state().is_over() {
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// The same run with and without its Rerun recording (file only, as with `--no-rerun`): both
/// speeds, the cost as a fraction of training time, and the size of the recording.
pub fn recorded_run() -> Result<Value, String> {
    let directory =
        std::env::temp_dir().join(format!("policylab-bench-recordings-{}", std::process::id()));
    let target = crate::recording::RecordingTarget {
        directory: directory.clone(),
        proxy_url: None,
    };
    let config = request()
        .validate(&|_| Err("a saved map".into()))
        .map_err(|e| e.error)?;
    let speed = |target: Option<crate::recording::RecordingTarget>| {
        let recording = target.map(|target| crate::runs::Recording {
            target,
            store: None,
        });
        let runs = RunManager::new(1, recording);
        let run = runs.create(config.clone(), "bench").map_err(|e| e.0)?;
        wait_until_over(&run);
        while runs.recording().is_some() && !run.is_closed() {
            std::thread::sleep(Duration::from_millis(5));
        }
        Ok::<_, String>((steps_per_second(&runs, &run.id), run.id.clone()))
    };
    let (plain, _) = speed(None)?;
    let (recorded, id) = speed(Some(target.clone()))?;
    let bytes = std::fs::metadata(target.path_of(&id))
        .map_err(|e| e.to_string())?
        .len();
    let _ = std::fs::remove_dir_all(&directory);
    Ok(json!({
        "run": "CartPole PPO-Clip, rl-zoo configuration, 100k steps, animation frames included",
        "steps_per_second": plain.round(),
        "recorded_steps_per_second": recorded.round(),
        "recording_cost_fraction": ((plain / recorded - 1.0) * 1000.0).round() / 1000.0,
        "recording_megabytes": (bytes as f64 / 1e5).round() / 10.0,
    }))
}
