//! A demonstration by hand, over a WebSocket: the page sends actions (a key press on a
//! gridworld; the keys held, at the page's pace, on CartPole), the server steps the environment
//! and answers with what to draw. When the episode ends the answer carries the recorded
//! trajectory, which the page keeps (`POST /api/demonstrations`) or discards; `reset` starts
//! the next episode.

use crate::runs::catalogue::find_map;
use crate::runs::registry::Environment;
use crate::web::AppState;
use crate::web::api::ApiError;
use axum::Extension;
use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::extract::{Query, State};
use axum::response::Response;
use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, GridMap, Gridworld};
use labs::env::{EnvError, StepOutcome};
use labs::imitation::trajectory::{Demonstration, Trajectory};
use labs::job::{View, Watchable};
use serde::Deserialize;
use serde_json::{Value, json};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlayQuery {
    env: String,
    #[serde(default)]
    map: Option<String>,
    #[serde(default)]
    seed: u64,
}

/// An episode under way, in either environment.
enum Playing {
    Grid(Demonstration<Gridworld>),
    CartPole(Demonstration<CartPole>),
}

impl Playing {
    fn start(map: &Option<GridMap>, rng: &mut labs::Rng) -> Playing {
        match map {
            Some(map) => Playing::Grid(Demonstration::start(
                Gridworld::new(map.clone(), Features::OneHot),
                rng,
            )),
            None => Playing::CartPole(Demonstration::start(CartPole::default(), rng)),
        }
    }

    fn act(&mut self, action: usize, rng: &mut labs::Rng) -> Result<StepOutcome, EnvError> {
        match self {
            Playing::Grid(d) => d.act(action, rng),
            Playing::CartPole(d) => d.act(action, rng),
        }
    }

    fn view(&self) -> View {
        match self {
            Playing::Grid(d) => d.env().frame(),
            Playing::CartPole(d) => d.env().frame(),
        }
    }

    fn trajectory(&self) -> &Trajectory {
        match self {
            Playing::Grid(d) => d.trajectory(),
            Playing::CartPole(d) => d.trajectory(),
        }
    }

    fn ended(&self) -> bool {
        match self {
            Playing::Grid(d) => d.ended(),
            Playing::CartPole(d) => d.ended(),
        }
    }

    /// What the page draws now; the whole trajectory once the episode is over.
    fn state(&self) -> Value {
        let trajectory = self.trajectory();
        let mut state = json!({
            "type": "state",
            "view": self.view(),
            "steps": trajectory.len(),
            "episode_return": trajectory.episode_return(),
            "ended": self.ended(),
        });
        if self.ended() {
            state["trajectory"] = json!(trajectory);
        }
        state
    }
}

#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
enum PlayMessage {
    Step { action: usize },
    Reset,
}

pub async fn play_socket(
    ws: WebSocketUpgrade,
    State(state): State<AppState>,
    Extension(session): Extension<super::session::Session>,
    Query(query): Query<PlayQuery>,
) -> Result<Response, ApiError> {
    let env = Environment::parse(&query.env)?;
    let map = match env {
        Environment::CartPole => None,
        Environment::Gridworld => {
            let name = query.map.as_deref().unwrap_or("small");
            Some(find_map(name, &|name: &str| {
                super::api::maps::saved_map(&state.store, &session, name)
            })?)
        }
    };
    let seed = query.seed;
    Ok(super::ws::limited(ws).on_upgrade(move |socket| serve_player(socket, map, seed)))
}

async fn serve_player(mut socket: WebSocket, map: Option<GridMap>, seed: u64) {
    let mut rng = labs::seeded_rng(seed);
    let mut playing = Playing::start(&map, &mut rng);
    let mut reply = playing.state();
    loop {
        if socket
            .send(Message::Text(reply.to_string().into()))
            .await
            .is_err()
        {
            return;
        }
        let text = match socket.recv().await {
            Some(Ok(Message::Text(text))) => text,
            Some(Ok(Message::Close(_))) | None | Some(Err(_)) => return,
            Some(Ok(_)) => continue,
        };
        reply = match serde_json::from_str::<PlayMessage>(text.as_str()) {
            Ok(PlayMessage::Step { action }) => match playing.act(action, &mut rng) {
                Ok(_) => playing.state(),
                Err(error) => json!({ "type": "error", "error": error.to_string() }),
            },
            Ok(PlayMessage::Reset) => {
                playing = Playing::start(&map, &mut rng);
                playing.state()
            }
            Err(error) => json!({
                "type": "error",
                "error": format!("{error}: send {{\"type\": \"step\", \"action\": N}} or {{\"type\": \"reset\"}}"),
            }),
        };
    }
}
