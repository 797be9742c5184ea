//! The run manager: every run trains on the worker pool, takes controls between updates, and
//! fans its events out to viewers through one hub. Metrics are kept in the run's history, so a
//! viewer that falls behind catches up on every metric; animation frames it missed are gone.

use crate::lab::{AnyTrainer, FieldError, RunConfig};
use crate::pool::WorkerPool;
use crate::recorder::{Recorder, RecordingTarget};
use labs::env::Env;
use labs::env::cartpole::{CartPole, TAU};
use labs::env::gridworld::{Features, Gridworld};
use labs::nn::categorical;
use labs::nn::mlp::{Mlp, Tape};
use serde::Serialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, channel};
use std::sync::{Arc, Mutex, RwLock};
use std::time::{Duration, Instant};
use tokio::sync::broadcast;

/// Events a lagging viewer may miss before it resynchronises from the history.
const HUB_CAPACITY: usize = 1024;
/// Gridworld animation steps per second at speed 1.
const GRID_STEPS_PER_SECOND: f64 = 4.0;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RunState {
    Queued,
    Running,
    Paused,
    Stopped,
    Finished,
    Failed,
}

impl RunState {
    pub fn is_over(self) -> bool {
        matches!(
            self,
            RunState::Stopped | RunState::Finished | RunState::Failed
        )
    }
}

/// A control, applied by the run's worker between updates.
#[derive(Debug, Clone, PartialEq)]
pub enum Control {
    Pause,
    Resume,
    /// One update, then stay paused.
    Step,
    Stop,
    Set {
        name: String,
        value: f64,
    },
    /// Milliseconds to wait after every update: slow motion for a demonstration.
    TrainDelay(u64),
    /// Animation speed, 1 = real time.
    AnimationSpeed(f64),
}

/// One event on a run's hub, serialised once for every viewer.
#[derive(Debug, Clone)]
pub struct HubEvent {
    /// Metrics are also in the history, so a lagging viewer can be sent them again.
    pub is_metrics: bool,
    pub text: Arc<str>,
}

pub struct Run {
    pub id: String,
    pub config: RunConfig,
    pub created: std::time::SystemTime,
    state: Mutex<RunState>,
    message: Mutex<Option<String>>,
    /// Every metrics event so far, serialised.
    history: RwLock<Vec<Arc<str>>>,
    /// Every parameter change so far.
    changes: RwLock<Vec<Value>>,
    /// The live values of the run's parameters.
    params: RwLock<BTreeMap<String, f64>>,
    hub: broadcast::Sender<HubEvent>,
    controls: Mutex<Sender<Control>>,
    animation: Mutex<AnimationState>,
    /// The run's Rerun recording, opened by its worker.
    recorder: std::sync::OnceLock<Recorder>,
    /// Set once the worker is done and the recording is complete.
    closed: std::sync::atomic::AtomicBool,
}

#[derive(Clone)]
struct AnimationState {
    policy: Option<Arc<Mlp<f32>>>,
    speed: f64,
}

#[derive(Debug, Serialize)]
pub struct RunSummary {
    pub id: String,
    pub state: RunState,
    pub message: Option<String>,
    pub config: crate::lab::RunRequest,
    pub params: BTreeMap<String, f64>,
    pub updates: usize,
    pub last: Option<Value>,
    pub changes: Vec<Value>,
}

impl Run {
    pub fn state(&self) -> RunState {
        *self.state.lock().unwrap()
    }

    fn set_state(&self, state: RunState, message: Option<String>) {
        *self.state.lock().unwrap() = state;
        *self.message.lock().unwrap() = message.clone();
        self.publish(json!({ "type": "state", "state": state, "message": message }).to_string());
    }

    fn publish(&self, event: String) {
        // No viewer is no error: the history keeps the metrics.
        let _ = self.hub.send(HubEvent {
            is_metrics: false,
            text: event.into(),
        });
    }

    /// The worker is done and the recording, if any, is complete.
    pub fn is_closed(&self) -> bool {
        self.closed.load(Ordering::Acquire)
    }

    pub fn subscribe(&self) -> broadcast::Receiver<HubEvent> {
        self.hub.subscribe()
    }

    pub fn metrics_since(&self, index: usize) -> Vec<Arc<str>> {
        self.history
            .read()
            .unwrap()
            .get(index..)
            .unwrap_or_default()
            .to_vec()
    }

    pub fn updates(&self) -> usize {
        self.history.read().unwrap().len()
    }

    /// What a viewer needs on connecting: the configuration, state, and parameter changes.
    pub fn hello(&self) -> String {
        json!({ "type": "hello", "run": self.summary() }).to_string()
    }

    pub fn summary(&self) -> RunSummary {
        let last = self
            .history
            .read()
            .unwrap()
            .last()
            .map(|e| serde_json::from_str(e).expect("events are JSON"));
        RunSummary {
            id: self.id.clone(),
            state: self.state(),
            message: self.message.lock().unwrap().clone(),
            config: self.config.request.clone(),
            params: self.params.read().unwrap().clone(),
            updates: self.updates(),
            last,
            changes: self.changes.read().unwrap().clone(),
        }
    }

    /// Checks a control against the run's schema and state, then hands it to the worker.
    pub fn control(&self, control: Control) -> Result<(), FieldError> {
        if let Control::Set { name, value } = &control {
            let mut check = self.config.params.clone();
            check
                .set_live(name, *value)
                .map_err(|e| FieldError::from_param(name, *value, e, &self.config.params))?;
        }
        if let Control::AnimationSpeed(speed) = control {
            if !(0.05..=20.0).contains(&speed) {
                return Err(FieldError::new(
                    "animation_speed",
                    json!(speed),
                    "0.05 to 20",
                    "animation speed out of range",
                ));
            }
            self.animation.lock().unwrap().speed = speed;
            return Ok(());
        }
        if let Control::TrainDelay(ms) = control
            && ms > 10_000
        {
            return Err(FieldError::new(
                "train_delay_ms",
                json!(ms),
                "0 to 10000",
                "training delay out of range",
            ));
        }
        if self.state().is_over() {
            return Err(FieldError::new(
                "action",
                json!(format!("{control:?}")),
                "none: the run is over",
                "the run has ended",
            ));
        }
        // The worker only hangs up when the run is over, which was checked above.
        let _ = self.controls.lock().unwrap().send(control);
        Ok(())
    }
}

pub struct RunManager {
    runs: RwLock<BTreeMap<String, Arc<Run>>>,
    pool: WorkerPool,
    next_id: AtomicU64,
    recording: Option<RecordingTarget>,
}

impl RunManager {
    /// A manager training on `workers` threads, recording every run to `recording` if given.
    pub fn new(workers: usize, recording: Option<RecordingTarget>) -> Self {
        RunManager {
            runs: RwLock::new(BTreeMap::new()),
            pool: WorkerPool::new(workers),
            next_id: AtomicU64::new(1),
            recording,
        }
    }

    pub fn recording(&self) -> Option<&RecordingTarget> {
        self.recording.as_ref()
    }

    /// Stops every run and waits (up to `patience`) until each has finished its recording.
    pub fn shutdown(&self, patience: Duration) {
        let runs = self.list();
        for run in &runs {
            let _ = run.controls.lock().unwrap().send(Control::Stop);
        }
        let deadline = Instant::now() + patience;
        while runs.iter().any(|r| !r.closed.load(Ordering::Acquire)) && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    pub fn create(&self, config: RunConfig) -> Arc<Run> {
        // Unique across restarts, since recordings outlive the process.
        let started = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let id = format!(
            "run-{started:x}-{}",
            self.next_id.fetch_add(1, Ordering::Relaxed)
        );
        let (controls, receiver) = channel();
        let params = config
            .params
            .iter()
            .map(|(n, v)| (n.to_string(), v))
            .collect();
        let run = Arc::new(Run {
            id: id.clone(),
            config,
            created: std::time::SystemTime::now(),
            state: Mutex::new(RunState::Queued),
            message: Mutex::new(None),
            history: RwLock::new(Vec::new()),
            changes: RwLock::new(Vec::new()),
            params: RwLock::new(params),
            hub: broadcast::channel(HUB_CAPACITY).0,
            controls: Mutex::new(controls),
            animation: Mutex::new(AnimationState {
                policy: None,
                speed: 1.0,
            }),
            recorder: std::sync::OnceLock::new(),
            closed: std::sync::atomic::AtomicBool::new(false),
        });
        self.runs.write().unwrap().insert(id, run.clone());
        let worker_run = run.clone();
        let recording = self.recording.clone();
        self.pool.submit(move || {
            let trained = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                train(&worker_run, &receiver, recording.as_ref())
            }));
            // A bug in a run ends that run, visibly, and nothing else.
            if trained.is_err() {
                worker_run.set_state(
                    RunState::Failed,
                    Some("internal error: the run stopped unexpectedly".into()),
                );
                worker_run.closed.store(true, Ordering::Release);
            }
        });
        run
    }

    pub fn get(&self, id: &str) -> Option<Arc<Run>> {
        self.runs.read().unwrap().get(id).cloned()
    }

    pub fn list(&self) -> Vec<Arc<Run>> {
        self.runs.read().unwrap().values().cloned().collect()
    }

    /// Stops the run (if it is going) and forgets it.
    pub fn delete(&self, id: &str) -> Option<Arc<Run>> {
        let run = self.runs.write().unwrap().remove(id)?;
        let _ = run.controls.lock().unwrap().send(Control::Stop);
        Some(run)
    }
}

/// The run's worker: updates until the budget is spent or a stop arrives.
/// The name a recording goes by in the viewer: environment, algorithm and seed.
pub fn recording_name(run: &Run) -> String {
    let request = &run.config.request;
    let map = run
        .config
        .grid
        .as_ref()
        .map(|_| format!(" ({})", request.map.as_deref().unwrap_or("drawn map")))
        .unwrap_or_default();
    format!(
        "{}{map} {} seed {}",
        request.env,
        run.config.algorithm.name(),
        request.seed
    )
}

/// Opens the run's recording; a run whose recording cannot open still trains, and says why.
fn open_recording(run: &Run, target: Option<&RecordingTarget>) {
    let Some(target) = target else { return };
    let config =
        json!({ "run": run.id, "request": run.config.request, "params": run.summary().params });
    match target.start(&run.id, &recording_name(run), &config) {
        Ok(recorder) => {
            let _ = run.recorder.set(recorder);
        }
        Err(error) => run.publish(
            json!({ "type": "error", "message": format!("not recording: {error}") }).to_string(),
        ),
    }
}

fn train(run: &Arc<Run>, controls: &Receiver<Control>, recording: Option<&RecordingTarget>) {
    open_recording(run, recording);
    let mut trainer = AnyTrainer::new(&run.config);
    let total_steps = run.config.params.get("total_steps") as u64;
    let started = Instant::now();
    let mut paused = false;
    let mut delay = Duration::ZERO;
    let mut single_steps = 0;
    run.set_state(RunState::Running, None);
    spawn_animator(run.clone());
    let outcome = loop {
        let control = if paused && single_steps == 0 {
            controls
                .recv_timeout(Duration::from_millis(200))
                .map_err(|e| e == RecvTimeoutError::Disconnected)
        } else {
            controls
                .try_recv()
                .map_err(|e| e == std::sync::mpsc::TryRecvError::Disconnected)
        };
        match control {
            Ok(Control::Stop) | Err(true) => break (RunState::Stopped, None),
            Ok(Control::Pause) => {
                paused = true;
                run.set_state(RunState::Paused, None);
                continue;
            }
            Ok(Control::Resume) => {
                paused = false;
                run.set_state(RunState::Running, None);
                continue;
            }
            Ok(Control::Step) => {
                // A single update pauses the run after it.
                if !paused {
                    paused = true;
                    run.set_state(RunState::Paused, None);
                }
                single_steps += 1;
                continue;
            }
            Ok(Control::Set { name, value }) => {
                apply_change(run, &mut trainer, &name, value);
                continue;
            }
            Ok(Control::TrainDelay(ms)) => {
                delay = Duration::from_millis(ms);
                continue;
            }
            Ok(Control::AnimationSpeed(_)) => continue,
            Err(false) if paused && single_steps == 0 => continue,
            Err(false) => {}
        }
        if paused {
            single_steps -= 1;
        }
        match trainer.step() {
            Ok(report) => {
                publish_update(run, &mut trainer, &report, started.elapsed().as_secs_f64());
                if report.env_steps >= total_steps {
                    break (RunState::Finished, None);
                }
            }
            Err(error) => break (RunState::Failed, Some(error.to_string())),
        }
        if !delay.is_zero() {
            std::thread::sleep(delay);
        }
    };
    if let Some(recorder) = run.recorder.get() {
        let ending = match &outcome.1 {
            Some(message) => format!("run {:?}: {message}", outcome.0),
            None => format!("run {:?}", outcome.0),
        };
        recorder.log_text(run.updates() as u64, &ending.to_lowercase());
        recorder.clone().finish();
    }
    run.set_state(outcome.0, outcome.1);
    run.closed.store(true, Ordering::Release);
}

fn apply_change(run: &Run, trainer: &mut AnyTrainer, name: &str, value: f64) {
    match trainer.set_param(name, value) {
        Ok(()) => {
            run.params.write().unwrap().insert(name.to_string(), value);
            let change =
                json!({ "type": "param", "name": name, "value": value, "update": run.updates() });
            run.changes.write().unwrap().push(change.clone());
            run.publish(change.to_string());
            if let Some(recorder) = run.recorder.get() {
                recorder.log_text(
                    run.updates() as u64,
                    &format!("{name} = {value} from update {}", run.updates() + 1),
                );
            }
        }
        Err(error) => {
            run.publish(json!({ "type": "error", "message": error.to_string() }).to_string())
        }
    }
}

fn publish_update(
    run: &Run,
    trainer: &mut AnyTrainer,
    report: &labs::pg::trainer::UpdateReport,
    seconds: f64,
) {
    // The send time lets a viewer (and the benchmark) see how fresh a metric is.
    let sent_at_ms = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as u64);
    let event = json!({ "type": "metrics", "report": report, "wall_seconds": seconds, "sent_at_ms": sent_at_ms });
    let event: Arc<str> = event.to_string().into();
    run.history.write().unwrap().push(event.clone());
    let _ = run.hub.send(HubEvent {
        is_metrics: true,
        text: event,
    });
    let grid = trainer.grid_snapshot();
    if let Some(grid) = &grid {
        run.publish(grid.event().to_string());
    }
    if let Some(recorder) = run.recorder.get() {
        recorder.log_update(report);
        if let (Some(grid), Some(map)) = (&grid, &run.config.grid) {
            recorder.log_grid(report.update, &grid.picture(map));
        }
    }
    run.animation.lock().unwrap().policy = Some(Arc::new(trainer.policy()));
}

/// Plays the latest policy in its own environment at watchable speed, on its own thread, so
/// the animation never slows training. A finished run's policy goes on playing while anyone
/// watches; a stopped or failed run's does not.
fn spawn_animator(run: Arc<Run>) {
    std::thread::spawn(move || {
        let mut rng = labs::seeded_rng(run.config.request.seed.wrapping_add(77));
        match run.config.grid.clone() {
            None => animate(
                &run,
                CartPole::default(),
                TAU,
                &mut rng,
                |env| json!({ "env": "cartpole", "state": env.state() }),
                |recorder, frame, env| recorder.log_cartpole_frame(frame, env.state()),
            ),
            Some(map) => {
                let grid = Gridworld::new(map, Features::OneHot);
                animate(
                    &run,
                    grid,
                    1.0 / GRID_STEPS_PER_SECOND,
                    &mut rng,
                    |env| json!({ "env": "gridworld", "state": env.state() }),
                    // The gridworld's recording is its per-update pictures.
                    |_, _, _| {},
                )
            }
        }
    });
}

fn keeps_animating(run: &Run) -> bool {
    match run.state() {
        RunState::Stopped | RunState::Failed => false,
        RunState::Finished => run.hub.receiver_count() > 0,
        _ => true,
    }
}

fn animate<E: Env>(
    run: &Run,
    mut env: E,
    seconds_per_step: f64,
    rng: &mut labs::Rng,
    describe: impl Fn(&E) -> Value,
    record: impl Fn(&Recorder, u64, &E),
) {
    let (mut obs, mut logits) = (vec![0.0; env.obs_dim()], vec![0.0; env.n_actions()]);
    let mut tape = Tape::default();
    let (mut episode, mut step, mut frames_logged) = (0u64, 0u64, 0u64);
    env.reset(rng);
    while keeps_animating(run) {
        let AnimationState { policy, speed } = run.animation.lock().unwrap().clone();
        std::thread::sleep(Duration::from_secs_f64(seconds_per_step / speed));
        let Some(policy) = policy else { continue };
        env.write_obs(&mut obs);
        policy.forward(&obs, 1, &mut tape);
        categorical::log_softmax(tape.output(), env.n_actions(), &mut logits);
        let action = categorical::sample(&logits, rng);
        let Ok(outcome) = env.step(action, rng) else {
            return;
        };
        step += 1;
        let mut frame = describe(&env);
        frame["type"] = json!("frame");
        frame["episode"] = json!(episode);
        frame["step"] = json!(step);
        frame["action"] = json!(action);
        run.publish(frame.to_string());
        if let Some(recorder) = run.recorder.get().filter(|_| !run.state().is_over()) {
            frames_logged += 1;
            record(recorder, frames_logged, &env);
        }
        if outcome.episode_ended() {
            episode += 1;
            step = 0;
            env.reset(rng);
        }
    }
}
