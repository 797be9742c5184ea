//! `policylab simulate`: one rollout of a given action sequence, printed step by step so that
//! a student can check the dynamics by hand.

use super::CliError;
use crate::runs::catalogue::find_map;
use crate::runs::registry::Environment;
use labs::env::Env;
use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, GridMap, Gridworld};
use serde::Serialize;

#[derive(Debug, clap::Args)]
pub struct SimulateArgs {
    /// `cartpole` or `gridworld`.
    #[arg(long)]
    pub env: String,
    /// CartPole only: the internal state `x,x_dot,theta,theta_dot` to start from (otherwise a
    /// seeded reset).
    #[arg(long, allow_hyphen_values = true)]
    pub state: Option<String>,
    /// Gridworld only: a shipped map name (small, cliff, maze, two_goals) or a map file.
    #[arg(long)]
    pub map: Option<String>,
    /// Gridworld only: the start cell `row,col` (otherwise drawn from the map's starts).
    #[arg(long)]
    pub start: Option<String>,
    /// Comma-separated actions (CartPole: 0 left, 1 right; gridworld: 0 up, 1 right, 2 down, 3 left).
    #[arg(long)]
    pub actions: String,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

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

fn parse_list<T: std::str::FromStr>(text: &str, what: &str) -> Result<Vec<T>, CliError> {
    text.split(',')
        .map(|item| {
            item.trim()
                .parse()
                .map_err(|_| format!("{what}: '{}' is not a valid number", item.trim()).into())
        })
        .collect()
}

pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let report = simulate(args)?;
    let text = if args.json {
        to_json(&report)
    } else {
        to_table(&report)
    };
    println!("{text}");
    Ok(())
}

fn simulate(args: &SimulateArgs) -> Result<Rollout, CliError> {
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
            let map = load_map(args.map.as_deref())?;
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
            "--env: unknown environment '{other}' ({})",
            Environment::names()
        )
        .into()),
    }
}

/// `--map`: a shipped map's name or a map file.
pub fn load_map(name_or_file: Option<&str>) -> Result<GridMap, CliError> {
    let name = name_or_file.ok_or("--map is required for the gridworld")?;
    let file =
        |path: &str| std::fs::read_to_string(path).map_err(|e| format!("a readable file: {e}"));
    find_map(name, &file).map_err(|e| format!("--map: {}", e.error).into())
}

fn rollout<E: Env>(
    env: &mut E,
    name: &str,
    actions: &[usize],
    rng: &mut labs::Rng,
    observe: impl Fn(&E) -> Vec<f64>,
) -> Result<Rollout, CliError> {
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

fn to_json(rollout: &Rollout) -> String {
    serde_json::to_string(rollout).expect("rollouts serialise")
}

fn to_table(rollout: &Rollout) -> String {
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
