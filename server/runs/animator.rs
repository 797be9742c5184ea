//! Plays a run's latest policy in its own environment at watchable speed, on its own thread,
//! so the animation never slows the job. A finished run's policy goes on playing while anyone
//! watches; a stopped or failed run's does not.

use super::{AnimationState, Run, RunState};
use labs::job::{Animation, View};
use serde_json::json;
use std::sync::Arc;
use std::time::Duration;

pub(super) fn spawn(run: Arc<Run>, animation: Box<dyn Animation>) {
    std::thread::spawn(move || {
        super::pool::yield_to_the_pages();
        animate(&run, animation)
    });
}

fn keeps_animating(run: &Run) -> bool {
    match run.state() {
        RunState::Stopped | RunState::Failed => false,
        RunState::Finished => run.hub.viewer_count() > 0,
        _ => true,
    }
}

/// The environment a frame's view shows, as the pages name it.
fn environment_of(view: &View) -> &'static str {
    match view {
        View::CartPole { .. } => "cartpole",
        _ => "gridworld",
    }
}

fn animate(run: &Run, mut animation: Box<dyn Animation>) {
    let mut rng = labs::stream_rng(run.config.request.seed, labs::stream::ANIMATION);
    let (mut episode, mut step, mut frames_logged) = (0u64, 0u64, 0u64);
    while keeps_animating(run) {
        let AnimationState { policy, speed } = run.animation.lock().unwrap().clone();
        std::thread::sleep(Duration::from_secs_f64(
            animation.seconds_per_step() / speed,
        ));
        let Some(policy) = policy else { continue };
        let Ok(frame) = animation.advance(policy.as_ref(), &mut rng) else {
            return;
        };
        step += 1;
        let mut event = json!(frame.view);
        event["type"] = json!("frame");
        event["view"] = json!(animation.view().name);
        event["env"] = json!(environment_of(&frame.view));
        event["episode"] = json!(episode);
        event["step"] = json!(step);
        event["action"] = json!(frame.action);
        run.hub.publish(event.to_string());
        if let Some(recorder) = run.recording().filter(|_| !run.state().is_over()) {
            frames_logged += 1;
            recorder.log_frame(
                frames_logged,
                run.updates() as u64,
                animation.view().name,
                &frame.view,
            );
        }
        if frame.episode_ended {
            episode += 1;
            step = 0;
        }
    }
}
