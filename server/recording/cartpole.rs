//! CartPole in Rerun, in metres: the cart as a box, the pole as a line, upright as on the page
//! (a 2D view's y axis points down, so heights are negative). A clone's replays are
//! played on their own `replay` timeline, the cart turning vermillion from the step it leaves
//! the states its demonstrations cover, and that moment written to the log.

use labs::job::CartPoleReplay;
use re_sdk::RecordingStream;
use re_sdk_types::archetypes::{Boxes2D, LineStrips2D, TextLog};
use re_sdk_types::components::{Color, TextLogLevel};

const INSIDE: [u8; 3] = [0x00, 0x72, 0xb2];
const OUTSIDE: [u8; 3] = [0xd5, 0x5e, 0x00];
const POLE_LENGTH: f64 = 1.0;
const CART_TOP: f64 = 0.15;

/// The cart and pole of `state` (x, x', theta, theta'), in `colour`.
pub fn log_state(
    stream: &RecordingStream,
    view: &str,
    state: [f64; 4],
    colour: [u8; 3],
) -> re_sdk::RecordingStreamResult<()> {
    let [x, _, theta, _] = state;
    let [r, g, b] = colour;
    let colour = Color::from_rgb(r, g, b);
    let cart =
        Boxes2D::from_centers_and_sizes([(x as f32, 0.0)], [(0.5, 0.3)]).with_colors([colour]);
    let tip = (
        (x + POLE_LENGTH * theta.sin()) as f32,
        -(CART_TOP + POLE_LENGTH * theta.cos()) as f32,
    );
    let pole = LineStrips2D::new([[(x as f32, -CART_TOP as f32), tip]]).with_colors([colour]);
    stream.log(format!("{view}/cart"), &cart)?;
    stream.log(format!("{view}/pole"), &pole)
}

/// A state as the page and the training animation draw it.
pub fn log_frame(
    stream: &RecordingStream,
    view: &str,
    state: [f64; 4],
) -> re_sdk::RecordingStreamResult<()> {
    log_state(stream, view, state, INSIDE)
}

/// Every replay one after another on the `replay` timeline.
pub fn log_replays(
    stream: &RecordingStream,
    view: &str,
    replays: &[CartPoleReplay],
) -> re_sdk::RecordingStreamResult<()> {
    let mut frame = 0i64;
    for (episode, replay) in replays.iter().enumerate() {
        for (t, obs) in replay.states.iter().enumerate() {
            stream.set_time_sequence("replay", frame);
            frame += 1;
            let state: [f64; 4] =
                std::array::from_fn(|i| obs.get(i).copied().map_or(0.0, f64::from));
            let outside = replay.leaves_at.is_some_and(|leaves| t >= leaves);
            log_state(stream, view, state, if outside { OUTSIDE } else { INSIDE })?;
            if replay.leaves_at == Some(t) {
                let text = format!(
                    "replay {}: the clone leaves the demonstrated states at step {}",
                    episode + 1,
                    t + 1
                );
                stream.log(
                    format!("log/{view}"),
                    &TextLog::new(text).with_level(TextLogLevel::WARN),
                )?;
            }
        }
    }
    stream.disable_timeline("replay");
    Ok(())
}
