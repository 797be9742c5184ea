//! A run's worker: steps its job until the job ends, fails or is stopped, applying controls
//! between steps, and publishes every step to the hub and the recording. A run that stays
//! paused parks its job and gives its thread back to the pool; the next control puts it back
//! in the queue.

use super::{Control, Recording, Run, RunState, animator};
use crate::recording::RunDescription;
use crate::store::RunOutcome;
use labs::job::{Job, StepReport, named_scalars};
use serde_json::{Map, Value, json};
use std::sync::Arc;
use std::sync::mpsc::{Receiver, RecvTimeoutError, TryRecvError};
use std::time::{Duration, Instant};

fn publish_error(run: &Run, message: String) {
    run.hub
        .publish(json!({ "type": "error", "message": message }).to_string());
}

/// Opens the run's recording and lists it in the store; a run whose recording cannot open
/// still runs, and says why.
fn open_recording(run: &Run, recording: Option<&Recording>) {
    let Some(Recording { target, store }) = recording else {
        return;
    };
    let config = json!({ "request": run.config.request, "params": run.summary().params });
    let name = run.config.title();
    let description = RunDescription {
        id: &run.id,
        name: &name,
        config: &config,
        outline: &run.outline,
        grid: run.config.grid.as_ref(),
    };
    match target.start(&description) {
        Ok(recorder) => {
            let _ = run.recorder.set(recorder);
        }
        Err(error) => return publish_error(run, format!("not recording: {error}")),
    }
    if let Some(store) = store {
        let lab = format!("{} {}", run.config.request.env, run.config.lab.name);
        let config = config.to_string();
        let new = crate::store::NewRecording {
            id: &run.id,
            name: &name,
            lab: &lab,
            config: &config,
        };
        if let Err(error) = store.add_recording(&run.owner, &new) {
            publish_error(run, format!("the recording is not listed: {error}"));
        }
    }
}

/// Notes in the store how the run ended: its state, progress and last mean return, and its
/// folder as a bundle holds it, the evidence homework is checked on.
fn list_outcome(run: &Run, recording: Option<&Recording>, ending: (RunState, Option<String>)) {
    let state = ending.0;
    let Some(store) = recording.and_then(|r| r.store.as_ref()) else {
        return;
    };
    let last = run.summary().last.unwrap_or_default();
    let state = serde_json::to_value(state).expect("states serialise");
    let command = super::export::command_line(&run.config, &run.changes());
    let outcome = RunOutcome {
        state: state.as_str().unwrap_or_default(),
        steps: last["progress"].as_u64(),
        final_return: last["scalars"]["return"].as_f64(),
        command: Some(&command),
    };
    if let Err(error) = store.finish_recording(&run.id, &outcome) {
        publish_error(run, format!("the run's outcome is not listed: {error}"));
    }
    let folder = super::export::run_folder(run, Some(ending));
    if let Err(error) = store.save_run_result(&run.id, &run.owner, &folder) {
        publish_error(run, format!("the run's result is not kept: {error}"));
    }
}

/// What the worker does next, given the controls that arrived.
enum Next {
    Step,
    Wait,
    End(RunState, Option<String>),
}

/// The worker's own view of the controls: paused or not, single steps owed, the delay.
pub(super) struct Pacing {
    paused: bool,
    single_steps: u32,
    delay: Duration,
}

impl Pacing {
    fn waiting(&self) -> bool {
        self.paused && self.single_steps == 0
    }
}

/// Everything a run's worker carries from step to step: what a paused run parks.
pub(super) struct Execution {
    pub(super) job: Box<dyn Job>,
    pub(super) controls: Receiver<Control>,
    pub(super) pacing: Pacing,
    pub(super) started: Instant,
    pub(super) recording: Option<Recording>,
    /// A control taken while the run was about to park, handled first.
    pub(super) pending: Option<Control>,
    /// Time spent in the job's steps, which the server caps.
    pub(super) trained: Duration,
}

/// How long a paused run keeps its thread before it parks: a pause and a quick resume (or
/// single steps clicked one after another) do not go back through the queue.
const PARK_AFTER: Duration = Duration::from_millis(200);

/// Updates between two looks at the size of a run's recording.
const SIZE_CHECK_EVERY: usize = 20;

/// The start of a run: its recording opened, its animation started, then its steps.
pub(super) fn execute(
    run: &Arc<Run>,
    job: Box<dyn Job>,
    controls: Receiver<Control>,
    recording: Option<Recording>,
) {
    open_recording(run, recording.as_ref());
    run.set_state(RunState::Running, None);
    if let Some(animation) = job.animation() {
        animator::spawn(run.clone(), animation);
    }
    let pacing = Pacing {
        paused: false,
        single_steps: 0,
        delay: Duration::from_millis(run.config.request.train_delay_ms.unwrap_or(0)),
    };
    proceed(
        run,
        Execution {
            job,
            controls,
            pacing,
            started: Instant::now(),
            recording,
            pending: None,
            trained: Duration::ZERO,
        },
    );
}

/// Steps the run until it ends, or parks it while it stays paused.
pub(super) fn proceed(run: &Arc<Run>, mut execution: Execution) {
    let outcome = loop {
        match next_control(run, &mut execution) {
            Next::Wait if execution.pacing.waiting() => match run.park(execution) {
                Some(called) => {
                    execution = called;
                    continue;
                }
                None => return,
            },
            Next::Wait => continue,
            Next::End(state, message) => break (state, message),
            Next::Step => {}
        }
        if execution.pacing.paused {
            execution.pacing.single_steps -= 1;
        }
        let (job, started) = (&mut execution.job, execution.started);
        let stepping = Instant::now();
        let stepped = job.step();
        execution.trained += stepping.elapsed();
        match stepped {
            Ok(step) => {
                publish_step(run, job.as_mut(), &step, started.elapsed().as_secs_f64());
                if let Some(recording) = &execution.recording
                    && run.updates().is_multiple_of(SIZE_CHECK_EVERY)
                {
                    run.check_recording_size(&recording.target.path_of(&run.id));
                }
                if let Some(reason) = step.ended {
                    break (RunState::Finished, Some(reason));
                }
            }
            Err(error) => break (RunState::Failed, Some(error.to_string())),
        }
        if execution.trained > run.training_cap {
            let limit = run.training_cap.as_secs();
            let why = format!(
                "stopped after {limit} s of training, the server's limit (--max-run-seconds)"
            );
            break (RunState::Stopped, Some(why));
        }
        if !execution.pacing.delay.is_zero() {
            std::thread::sleep(execution.pacing.delay);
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
    list_outcome(run, execution.recording.as_ref(), outcome.clone());
    run.set_state(outcome.0, outcome.1);
    run.close();
}

/// Takes the next control, waiting a while for one when paused, and applies it.
fn next_control(run: &Run, execution: &mut Execution) -> Next {
    let Execution {
        job,
        controls,
        pacing,
        pending,
        ..
    } = execution;
    let job = job.as_mut();
    let control = if let Some(control) = pending.take() {
        Ok(control)
    } else if pacing.waiting() {
        controls
            .recv_timeout(PARK_AFTER)
            .map_err(|e| e == RecvTimeoutError::Disconnected)
    } else {
        controls
            .try_recv()
            .map_err(|e| e == TryRecvError::Disconnected)
    };
    match control {
        Ok(Control::Stop) | Err(true) => return Next::End(RunState::Stopped, None),
        Ok(Control::Pause) => {
            pacing.paused = true;
            run.set_state(RunState::Paused, None);
        }
        Ok(Control::Resume) => {
            pacing.paused = false;
            run.set_state(RunState::Running, None);
        }
        Ok(Control::Step) => {
            // A single step pauses the run after it.
            if !pacing.paused {
                pacing.paused = true;
                run.set_state(RunState::Paused, None);
            }
            pacing.single_steps += 1;
        }
        Ok(Control::Set { name, value }) => apply_change(run, job, &name, value),
        Ok(Control::TrainDelay(ms)) => pacing.delay = Duration::from_millis(ms),
        Ok(Control::AnimationSpeed(_)) => {}
        Err(false) if pacing.waiting() => {}
        Err(false) => return Next::Step,
    }
    Next::Wait
}

fn apply_change(run: &Run, job: &mut dyn Job, name: &str, value: f64) {
    match job.set_param(name, value) {
        Ok(()) => {
            run.params.write().unwrap().insert(name.to_string(), value);
            let change =
                json!({ "type": "param", "name": name, "value": value, "update": run.updates() });
            run.changes.write().unwrap().push(change.clone());
            run.hub.publish(change.to_string());
            if let Some(recorder) = run.recording() {
                recorder.log_text(
                    run.updates() as u64,
                    &format!("{name} = {value} from update {}", run.updates() + 1),
                );
            }
        }
        Err(error) => publish_error(run, error.to_string()),
    }
}

/// The metrics event of a step: its index (from 1), progress, declared scalars by name and
/// the job's own detail.
fn metrics_event(run: &Run, index: usize, step: &StepReport, seconds: f64) -> String {
    let scalars: Map<String, Value> = named_scalars(&run.outline.scalars, &step.scalars)
        .map(|(name, value)| (name.to_string(), json!(value)))
        .collect();
    // The send time lets a viewer (and the benchmark) see how fresh a metric is.
    let sent_at_ms = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as u64);
    json!({
        "type": "metrics", "index": index, "progress": step.progress, "scalars": scalars,
        "report": step.detail, "wall_seconds": seconds, "sent_at_ms": sent_at_ms,
    })
    .to_string()
}

fn publish_step(run: &Run, job: &mut dyn Job, step: &StepReport, seconds: f64) {
    let index = run.updates() + 1;
    run.hub
        .publish_metric(metrics_event(run, index, step, seconds));
    for (name, view) in &step.views {
        let event = json!({ "type": "view", "name": name, "index": index, "view": view });
        run.hub.publish_view(name, event.to_string());
    }
    for text in &step.logs {
        run.hub
            .publish(json!({ "type": "log", "index": index, "text": text }).to_string());
    }
    if let Some(recorder) = run.recording() {
        recorder.log_step(index as u64, step, &run.outline.scalars);
        for text in &step.logs {
            recorder.log_text(index as u64, text);
        }
    }
    if let Some(policy) = job.policy() {
        run.animation.lock().unwrap().policy = Some(policy);
    }
}
