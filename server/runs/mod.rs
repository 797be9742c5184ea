//! The run manager: a run is a lab job executing on the worker pool. It takes controls between
//! steps and fans its events out to viewers through one hub; metrics are kept in the hub's
//! history, so a viewer that falls behind catches up on every metric, and frames it missed are
//! gone.

mod animator;
pub mod budget;
pub mod catalogue;
pub mod exact_recording;
pub mod export;
pub mod headless;
pub mod hub;
pub mod pool;
pub mod registry;
pub mod student_dagger;
mod worker;

use crate::error::{FieldError, Refused};
use crate::recording::{OpenRecordings, Recorder, RecordingTarget};
use crate::store::Store;
use catalogue::{RunConfig, RunRequest};
use hub::Hub;
use labs::job::{JobOutline, Policy};
use pool::WorkerPool;
use serde::Serialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Sender, channel};
use std::sync::{Arc, Mutex, OnceLock, RwLock};
use std::time::{Duration, Instant};

/// Events a lagging viewer may miss before it resynchronises from the history.
const HUB_CAPACITY: usize = 1024;

/// The longest a run waits for its recording to be written out before its size is checked.
const RECORDING_WRITE_OUT: Duration = Duration::from_millis(250);

/// Live parameter changes one run may take: each is kept (for the viewers and the bundle's
/// command line), so they are bounded too.
pub const MAX_CHANGES: usize = 1000;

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

/// A control, applied by the run's worker between steps.
#[derive(Debug, Clone, PartialEq)]
pub enum Control {
    Pause,
    Resume,
    /// One step, then stay paused.
    Step,
    Stop,
    Set {
        name: String,
        value: f64,
    },
    /// Milliseconds to wait after every step: slow motion for a demonstration.
    TrainDelay(u64),
    /// Animation speed, 1 = real time.
    AnimationSpeed(f64),
}

pub struct Run {
    pub id: String,
    /// The session that started it: no other may see or touch it.
    pub owner: String,
    pub config: RunConfig,
    pub outline: JobOutline,
    pub created: std::time::SystemTime,
    state: Mutex<RunState>,
    message: Mutex<Option<String>>,
    hub: Arc<Hub>,
    /// Every parameter change so far.
    changes: RwLock<Vec<Value>>,
    /// The live values of the run's parameters.
    params: RwLock<BTreeMap<String, f64>>,
    controls: Mutex<Sender<Control>>,
    animation: Mutex<AnimationState>,
    /// The run's Rerun recording, opened by its worker.
    recorder: OnceLock<Recorder>,
    /// Set once the worker is done and the recording is complete.
    closed: AtomicBool,
    /// When that happened.
    closed_at: Mutex<Option<Instant>>,
    /// The job of a run that stayed paused, off the pool until a control comes.
    parked: Mutex<Option<worker::Execution>>,
    pool: WorkerPool,
    /// Its place in the pool's queue, the last time it was queued.
    ticket: Mutex<Option<u64>>,
    /// Training time after which it is stopped.
    training_cap: Duration,
    /// The size its recording may reach, in bytes; past it, nothing more is recorded.
    recording_cap: u64,
    recording_full: AtomicBool,
    /// The run itself, for putting a parked run back on the pool.
    me: std::sync::Weak<Run>,
}

#[derive(Clone)]
struct AnimationState {
    policy: Option<Arc<dyn Policy>>,
    speed: f64,
}

#[derive(Debug, Serialize)]
pub struct RunSummary {
    pub id: String,
    pub state: RunState,
    pub message: Option<String>,
    pub config: RunRequest,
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
        *self.message.lock().unwrap() = message;
        self.hub.publish(self.state_event());
    }

    /// The run's state as the event viewers are sent when it changes.
    pub fn state_event(&self) -> String {
        let message = self.message.lock().unwrap().clone();
        json!({ "type": "state", "state": self.state(), "message": message }).to_string()
    }

    /// The worker is done and the recording, if any, is complete.
    pub fn is_closed(&self) -> bool {
        self.closed.load(Ordering::Acquire)
    }

    /// The recording, while it is under the server's size limit.
    pub fn recording(&self) -> Option<&Recorder> {
        self.recorder
            .get()
            .filter(|_| !self.recording_full.load(Ordering::Relaxed))
    }

    /// Stops recording once the file at `path` is over the limit, saying so in the recording
    /// and to the viewers; the run goes on. What was logged is written out first: rerun's
    /// batcher and file sink write behind the run, and on a busy processor the file lagged
    /// hundreds of KiB behind what was queued, all of it written past the limit.
    pub(super) fn check_recording_size(&self, path: &std::path::Path) {
        if self.recording_full.load(Ordering::Relaxed) {
            return;
        }
        if let Some(recorder) = self.recorder.get() {
            recorder.write_out(RECORDING_WRITE_OUT);
        }
        let size = std::fs::metadata(path).map_or(0, |m| m.len());
        if size <= self.recording_cap {
            return;
        }
        let why = format!(
            "the recording stopped at {} KiB, the server's limit (--max-recording-kb); the run goes on",
            size / 1024
        );
        if let Some(recorder) = self.recorder.get() {
            recorder.log_text(self.updates() as u64, &why);
        }
        self.recording_full.store(true, Ordering::Relaxed);
        self.hub
            .publish(json!({ "type": "error", "message": why }).to_string());
    }

    fn close(&self) {
        *self.closed_at.lock().unwrap() = Some(Instant::now());
        self.closed.store(true, Ordering::Release);
    }

    /// Over and closed for longer than `period`.
    fn closed_longer_than(&self, period: Duration) -> bool {
        self.closed_at
            .lock()
            .unwrap()
            .is_some_and(|at| at.elapsed() > period)
    }

    pub fn hub(&self) -> &Arc<Hub> {
        &self.hub
    }

    pub fn updates(&self) -> usize {
        self.hub.metric_count()
    }

    /// What a viewer needs on connecting: the configuration, state, parameter changes and
    /// what the job reports.
    pub fn hello(&self) -> String {
        json!({ "type": "hello", "run": self.summary(), "job": self.outline }).to_string()
    }

    pub fn summary(&self) -> RunSummary {
        let last = self
            .hub
            .last_metric()
            .map(|e| serde_json::from_str(&e).expect("events are JSON"));
        RunSummary {
            id: self.id.clone(),
            state: self.state(),
            message: self.message.lock().unwrap().clone(),
            config: self.config.request.clone(),
            params: self.params.read().unwrap().clone(),
            updates: self.updates(),
            last,
            changes: self.changes(),
        }
    }

    pub fn changes(&self) -> Vec<Value> {
        self.changes.read().unwrap().clone()
    }

    /// Checks a control against the run's schema and state, then hands it to the worker.
    pub fn control(&self, mut control: Control) -> Result<(), FieldError> {
        if let Control::Set { name, value } = &mut control {
            if self.changes.read().unwrap().len() >= MAX_CHANGES {
                return Err(FieldError::new(
                    "name",
                    json!(name),
                    format!("at most {MAX_CHANGES} live changes a run"),
                    format!(
                        "this run has had {MAX_CHANGES} live changes; start a new run to change more"
                    ),
                ));
            }
            let mut check = self.config.params.clone();
            check
                .set_live(name, *value)
                .map_err(|e| FieldError::from_param(name, *value, e, &self.config.params))?;
            // The job, the change log and the recording know a parameter by its own name.
            *name = check.spec(name).expect("just set").name.to_string();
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
        if let Control::TrainDelay(ms) = control {
            catalogue::train_delay("train_delay_ms", ms as f64)?;
        }
        if self.state().is_over() {
            return Err(FieldError::new(
                "action",
                json!(format!("{control:?}")),
                "none: the run is over",
                "the run has ended",
            ));
        }
        self.send(control);
        Ok(())
    }

    /// Hands a control to the worker, putting the run back on the pool if it was parked.
    fn send(&self, control: Control) {
        // The worker only hangs up when the run is over; nothing is left to tell it then.
        let _ = self.controls.lock().unwrap().send(control);
        let parked = self.parked.lock().unwrap().take();
        if let (Some(execution), Some(run)) = (parked, self.me.upgrade()) {
            run.on_pool(move |run| worker::proceed(run, execution));
        }
    }

    /// Parks a paused run's job, giving its thread back, unless a control came in meanwhile:
    /// then it is handed back, with that control, to go on at once. Both happen under the
    /// parking lock that `send` takes after sending, so no control is left unanswered.
    fn park(&self, mut execution: worker::Execution) -> Option<worker::Execution> {
        let mut parked = self.parked.lock().unwrap();
        match execution.controls.try_recv() {
            Ok(control) => {
                execution.pending = Some(control);
                Some(execution)
            }
            Err(_) => {
                *parked = Some(execution);
                None
            }
        }
    }

    /// Runs `work` for this run on the pool: a bug in it ends this run, visibly, and nothing
    /// else.
    fn on_pool(self: &Arc<Self>, work: impl FnOnce(&Arc<Run>) + Send + 'static) {
        let run = self.clone();
        let mut ticket = self.ticket.lock().unwrap();
        *ticket = Some(self.pool.submit(&self.owner, move || {
            let ran = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(&run)));
            if ran.is_err() {
                run.set_state(
                    RunState::Failed,
                    Some("internal error: the run stopped unexpectedly".into()),
                );
                run.close();
            }
        }));
    }
}

pub struct RunManager {
    runs: RwLock<BTreeMap<String, Arc<Run>>>,
    pool: WorkerPool,
    recording: Option<Recording>,
    /// Recordings that outlive a request: the student DAgger sessions'.
    open_recordings: OpenRecordings,
    /// Runs one session may have going, queued or paused at once.
    session_cap: usize,
    /// Training time after which a run is stopped.
    training_cap: Duration,
    /// How long a run stays in memory once it is over.
    kept_after_end: Duration,
    /// The size a run's recording may reach, in bytes.
    recording_cap: u64,
}

/// Where runs are recorded: the files, and the store that lists them.
#[derive(Clone)]
pub struct Recording {
    pub target: RecordingTarget,
    pub store: Option<Arc<Store>>,
}

impl RunManager {
    /// A manager running jobs on `workers` threads, recording every run to `recording` if given.
    pub fn new(workers: usize, recording: Option<Recording>) -> Self {
        RunManager {
            runs: RwLock::new(BTreeMap::new()),
            pool: WorkerPool::new(workers),
            recording,
            open_recordings: OpenRecordings::default(),
            session_cap: usize::MAX,
            training_cap: Duration::MAX,
            kept_after_end: Duration::MAX,
            recording_cap: u64::MAX,
        }
    }

    pub fn with_recording_cap(mut self, bytes: u64) -> Self {
        self.recording_cap = bytes;
        self
    }

    /// Runs over for longer than `period` leave memory (their recordings stay listed).
    pub fn forgetting_after(mut self, period: Duration) -> Self {
        self.kept_after_end = period;
        self
    }

    fn forget_ended(&self) {
        let period = self.kept_after_end;
        self.runs
            .write()
            .unwrap()
            .retain(|_, run| !run.closed_longer_than(period));
    }

    pub fn with_training_cap(mut self, cap: Duration) -> Self {
        self.training_cap = cap;
        self
    }

    pub fn with_session_cap(mut self, runs: usize) -> Self {
        self.session_cap = runs;
        self
    }

    /// Why `owner` may not start another run now, if it may not: the runs it has going.
    pub fn refuse_another(&self, owner: &str) -> Option<String> {
        let live = self
            .list_owned(owner)
            .iter()
            .filter(|run| !run.state().is_over())
            .count();
        (live >= self.session_cap).then(|| {
            format!(
                "this browser already has {live} runs going, queued or paused, the most one may have (the server's --max-runs-per-session); stop one and start again"
            )
        })
    }

    /// How many runs start before a queued one, as the turns stand (None when it is not
    /// queued).
    pub fn queue_position(&self, run: &Run) -> Option<usize> {
        if run.state() != RunState::Queued {
            return None;
        }
        let ticket = (*run.ticket.lock().unwrap())?;
        self.pool.ahead_of(ticket)
    }

    pub fn recording(&self) -> Option<&RecordingTarget> {
        self.recording.as_ref().map(|r| &r.target)
    }

    /// Where a student's DAgger session is recorded as its rounds end.
    pub fn session_recording(&self) -> Option<student_dagger::SessionRecording<'_>> {
        let open = &self.open_recordings;
        self.recording()
            .map(|target| student_dagger::SessionRecording { target, open })
    }

    /// Stops every run and waits (up to `patience`) until each has finished its recording; the
    /// open DAgger sessions' recordings are finished too.
    pub fn shutdown(&self, patience: Duration) {
        self.open_recordings.finish_all();
        let runs = self.list();
        for run in &runs {
            run.send(Control::Stop);
        }
        let deadline = Instant::now() + patience;
        while runs.iter().any(|r| !r.is_closed()) && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    /// Starts a run of `config` for the session `owner`; an error when its job cannot be
    /// built.
    pub fn create(&self, config: RunConfig, owner: &str) -> Result<Arc<Run>, Refused> {
        // Random, so no one finds another's run (or its recording, named after it) by counting,
        // and unique across restarts, since recordings outlive the process.
        let id = format!("run-{}", crate::random_id());
        let (controls, receiver) = channel();
        self.forget_ended();
        let job = config.job()?;
        let params = config
            .params
            .iter()
            .map(|(n, v)| (n.to_string(), v))
            .collect();
        let run = Arc::new_cyclic(|me| Run {
            me: me.clone(),
            parked: Mutex::new(None),
            pool: self.pool.clone(),
            ticket: Mutex::new(None),
            training_cap: self.training_cap,
            recording_cap: self.recording_cap,
            recording_full: AtomicBool::new(false),
            id: id.clone(),
            owner: owner.to_string(),
            outline: JobOutline::of(job.as_ref()),
            config,
            created: std::time::SystemTime::now(),
            state: Mutex::new(RunState::Queued),
            message: Mutex::new(None),
            hub: Hub::new(HUB_CAPACITY),
            changes: RwLock::new(Vec::new()),
            params: RwLock::new(params),
            controls: Mutex::new(controls),
            animation: Mutex::new(AnimationState {
                policy: None,
                speed: 1.0,
            }),
            recorder: OnceLock::new(),
            closed: AtomicBool::new(false),
            closed_at: Mutex::new(None),
        });
        self.runs.write().unwrap().insert(id, run.clone());
        let recording = self.recording.clone();
        run.on_pool(move |run| worker::execute(run, job, receiver, recording));
        Ok(run)
    }

    pub fn get(&self, id: &str) -> Option<Arc<Run>> {
        self.runs.read().unwrap().get(id).cloned()
    }

    /// The run, if it is `owner`'s: another session's is as good as absent.
    pub fn get_owned(&self, id: &str, owner: &str) -> Option<Arc<Run>> {
        self.get(id).filter(|run| run.owner == owner)
    }

    pub fn list(&self) -> Vec<Arc<Run>> {
        self.runs.read().unwrap().values().cloned().collect()
    }

    /// `owner`'s runs, oldest first.
    pub fn list_owned(&self, owner: &str) -> Vec<Arc<Run>> {
        let runs = self.runs.read().unwrap();
        let mut owned: Vec<Arc<Run>> = runs
            .values()
            .filter(|r| r.owner == owner)
            .cloned()
            .collect();
        owned.sort_by_key(|run| run.created);
        owned
    }

    /// Stops `owner`'s run (if it is going) and forgets it.
    pub fn delete(&self, id: &str, owner: &str) -> Option<Arc<Run>> {
        let mut runs = self.runs.write().unwrap();
        runs.get(id).filter(|run| run.owner == owner)?;
        let run = runs.remove(id)?;
        run.send(Control::Stop);
        Some(run)
    }
}
