//! `policylab simulate`: one rollout of a given action sequence, printed step by step so that
//! a student can check the dynamics by hand.

use crate::cli::SimulateArgs;
use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, GridMap, Gridworld};
use labs::env::{Env, maps};
use serde::Serialize;

#[derive(Debug, Serialize)]
pub struct StepRecord {
    pub action: usize,
    /// CartPole: the float32 observation; gridworld: the agent's (row, column).
    pub obs: Vec<f64>,
    pub reward: f64,
    pub terminated: bool,
    pub truncated: bool,
}

#[derive(Debug, Serialize)]
pub struct Rollout {
    pub env: String,
    pub initial_obs: Vec<f64>,
    pub steps: Vec<StepRecord>,
    /// Actions after the episode ended, which were not applied.
    pub ignored_actions: usize,
}

fn parse_list<T: std::str::FromStr>(text: &str, what: &str) -> Result<Vec<T>, String> {
    text.split(',')
        .map(|item| {
            item.trim()
                .parse()
                .map_err(|_| format!("{what}: '{}' is not a valid number", item.trim()))
        })
        .collect()
}

pub fn load_map(name_or_file: &str) -> Result<GridMap, String> {
    if let Some(map) = maps::named(name_or_file) {
        return Ok(map);
    }
    let text = std::fs::read_to_string(name_or_file).map_err(|e| {
        format!(
            "--map: '{name_or_file}' is neither a shipped map ({}) nor a readable file: {e}",
            maps::NAMES.join(", ")
        )
    })?;
    GridMap::parse(&text).map_err(|e| format!("--map {name_or_file}: {e}"))
}

pub fn simulate(args: &SimulateArgs) -> Result<Rollout, String> {
    let actions: Vec<usize> = parse_list(&args.actions, "--actions")?;
    let mut rng = labs::seeded_rng(args.seed);
    match args.env.as_str() {
        "cartpole" => {
            let mut env = CartPole::default();
            match &args.state {
                Some(state) => {
                    let state: Vec<f64> = parse_list(state, "--state")?;
                    env = CartPole::from_state(&state).map_err(|e| format!("--state: {e}"))?;
                }
                None => env.reset(&mut rng),
            }
            rollout(&mut env, "cartpole", &actions, &mut rng, |e| {
                e.obs().iter().map(|&v| f64::from(v)).collect()
            })
        }
        "gridworld" => {
            let map = load_map(
                args.map
                    .as_deref()
                    .ok_or("--map is required for the gridworld")?,
            )?;
            let mut env = Gridworld::new(map, Features::OneHot);
            env.reset(&mut rng);
            if let Some(start) = &args.start {
                let cell: Vec<usize> = parse_list(start, "--start")?;
                let state = match cell[..] {
                    [row, col] => env.layout().state_at(row, col),
                    _ => None,
                }
                .ok_or_else(|| format!("--start: '{start}' is not row,col of a non-wall cell"))?;
                env.set_state(state);
            }
            rollout(&mut env, "gridworld", &actions, &mut rng, |e| {
                let (row, col) = e.layout().positions[e.state()];
                vec![row as f64, col as f64]
            })
        }
        other => Err(format!(
            "--env: unknown environment '{other}' (cartpole, gridworld)"
        )),
    }
}

fn rollout<E: Env>(
    env: &mut E,
    name: &str,
    actions: &[usize],
    rng: &mut labs::Rng,
    observe: impl Fn(&E) -> Vec<f64>,
) -> Result<Rollout, String> {
    let initial_obs = observe(env);
    let mut steps = Vec::new();
    for (index, &action) in actions.iter().enumerate() {
        let outcome = env
            .step(action, rng)
            .map_err(|e| format!("--actions, item {}: {e}", index + 1))?;
        steps.push(StepRecord {
            action,
            obs: observe(env),
            reward: outcome.reward,
            terminated: outcome.terminated,
            truncated: outcome.truncated,
        });
        if outcome.episode_ended() {
            break;
        }
    }
    let ignored_actions = actions.len() - steps.len();
    Ok(Rollout {
        env: name.into(),
        initial_obs,
        steps,
        ignored_actions,
    })
}

pub fn to_json(rollout: &Rollout) -> String {
    serde_json::to_string(rollout).expect("rollouts serialise")
}

pub fn to_table(rollout: &Rollout) -> String {
    let mut out = format!(
        "{} from {:?}\n step action reward end   obs\n",
        rollout.env, rollout.initial_obs
    );
    for (t, s) in rollout.steps.iter().enumerate() {
        let end = if s.terminated {
            "term"
        } else if s.truncated {
            "trunc"
        } else {
            ""
        };
        out.push_str(&format!(
            "{:5} {:6} {:6} {:5} {:?}\n",
            t + 1,
            s.action,
            s.reward,
            end,
            s.obs
        ));
    }
    if rollout.ignored_actions > 0 {
        out.push_str(&format!(
            "the episode ended; {} further actions were not applied\n",
            rollout.ignored_actions
        ));
    }
    out
}
