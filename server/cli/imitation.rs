//! `policylab bc`, `policylab dagger`, `policylab compounding` and `policylab gail`: the
//! imitation labs headless,
//! printed as JSON, learning from the scripted expert or from demonstrations exported by the
//! lab (`--demos FILE`). Each lab's options are built from its schema (`--list` prints it).

use super::CliError;
use super::schema_options;
use super::simulate::load_map;
use crate::imitation_npz;
use crate::runs::catalogue::Demonstrations;
use crate::runs::registry::Environment;
use clap::Arg;
use labs::env::gridworld::{GridLayout, GridMap};
use labs::imitation::lab::{ImitationLab, Setting};
use labs::imitation::student::{self, StudentDagger};
use labs::imitation::trajectory::Trajectory;
use labs::irl::gail;
use labs::irl::job::{gail_on_cartpole, gail_on_gridworld};
use labs::irl::lab::on_the_map;
use labs::params::{ParamSpec, ParamValues};

/// A demonstrations file as the lab exports it (`GET /api/demonstrations/export`): `env`, the
/// gridworld's `map_text`, and `trajectories` in the imitation library's shape (`obs`, `acts`,
/// `rews`, `terminal`). A bare `{"trajectories": [...]}` is read too.
#[derive(serde::Deserialize)]
struct DemonstrationFile {
    #[serde(default)]
    env: Option<String>,
    #[serde(default)]
    map_text: Option<String>,
    trajectories: Vec<Trajectory>,
}

/// `--demos FILE`: the file as it is (a run's bundle carries it again) and what it holds. A
/// JSON file says where it was recorded; an npz in the imitation library's layout does not, so
/// its environment is the command's (`on_gridworld`) and a gridworld's map must be given
/// (`map_given`: the command's `--map`).
pub(super) fn read_demonstrations(
    path: &str,
    on_gridworld: bool,
    map_given: bool,
) -> Result<Demonstrations, CliError> {
    let bytes = std::fs::read(path).map_err(|e| format!("--demos {path}: {e}"))?;
    if bytes.starts_with(ZIP_MAGIC) {
        if on_gridworld && !map_given {
            return Err(format!("--demos {path}: an npz does not say which map it was recorded on: give it with --map").into());
        }
        return read_npz(path, &bytes, on_gridworld);
    }
    let text = String::from_utf8(bytes).map_err(|_| {
        format!("--demos {path}: neither a JSON demonstrations file (it is not text) nor an npz")
    })?;
    let file: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("--demos {path}: {e}"))?;
    let parsed: DemonstrationFile =
        serde_json::from_value(file.clone()).map_err(|e| format!("--demos {path}: {e}"))?;
    Ok(Demonstrations {
        env: parsed.env,
        map_text: parsed.map_text,
        file,
        trajectories: parsed.trajectories,
    })
}

/// How every zip file, and so every npz, begins.
const ZIP_MAGIC: &[u8] = b"PK\x03\x04";

fn read_npz(path: &str, bytes: &[u8], on_gridworld: bool) -> Result<Demonstrations, CliError> {
    let env = if on_gridworld {
        Environment::Gridworld
    } else {
        Environment::CartPole
    };
    let trajectories = imitation_npz::read(bytes, imitation_npz::Observations::of(env))
        .map_err(|e| format!("--demos {path}: {e}"))?;
    let env = env.name();
    Ok(Demonstrations {
        env: Some(env.to_string()),
        map_text: None,
        file: serde_json::json!({ "env": env, "trajectories": trajectories }),
        trajectories,
    })
}

/// The gridworld: `--map`, else the demonstrations' own map, else the lab's own, the one its
/// page opens on.
fn map_of(
    option: Option<&String>,
    file: Option<&Demonstrations>,
    default_map: &str,
) -> Result<GridMap, CliError> {
    match (option, file.and_then(|f| f.map_text.as_deref())) {
        (Some(name_or_file), _) => load_map(Some(name_or_file)),
        (None, Some(text)) => {
            Ok(GridMap::parse(text).map_err(|e| format!("--demos: its map: {e}"))?)
        }
        (None, None) => load_map(Some(default_map)),
    }
}

/// The options of `policylab NAME` beside its parameters.
fn options(name: &str) -> Vec<Arg> {
    let mut options = vec![
        Arg::new("env")
            .long("env")
            .default_value("gridworld")
            .value_parser(["gridworld", "cartpole"]),
        Arg::new("map").long("map").help(
            "gridworld: a shipped map's name or a map file (default: the demonstrations' map, or the lab page's)",
        ),
        Arg::new("demos")
            .long("demos")
            .help("demonstrations exported by the lab, as JSON or as an imitation-library npz (whose map is --map's) (default: the scripted expert's)"),
        Arg::new("student").long("student").help(
            "dagger: replay a session with you as the expert, as the lab exports it (its own parameters apply)",
        ),
    ];
    if name == ImitationLab::Demonstrate.name() {
        options.push(Arg::new("out").long("out").value_name("FILE").help(
            "write the demonstrations to FILE, as an imitation-library npz when it ends in .npz, else as JSON (default: JSON on stdout)",
        ));
    }
    options
}

/// A DAgger session with a person as the expert, as `GET /api/dagger/{id}/export` writes it.
#[derive(serde::Deserialize)]
struct StudentSession {
    env: String,
    #[serde(default)]
    map_text: Option<String>,
    params: std::collections::BTreeMap<String, f64>,
    seed: u64,
    demonstrations: Vec<Trajectory>,
    rounds: Vec<LabelledRound>,
}

#[derive(serde::Deserialize)]
struct LabelledRound {
    labels: Vec<StudentLabel>,
}

#[derive(serde::Deserialize)]
struct StudentLabel {
    obs: Vec<f32>,
    action: usize,
}

/// `policylab dagger --student FILE`: the session's rounds again, from its labels.
fn replay_student_session(path: &str) -> Result<(), CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("--student {path}: {e}"))?;
    let session: StudentSession =
        serde_json::from_str(&text).map_err(|e| format!("--student {path}: {e}"))?;
    let on_gridworld = session.env == "gridworld";
    let mut params = labs::params::ParamValues::defaults(student::schema(on_gridworld));
    for (name, &value) in &session.params {
        params
            .set(name, value)
            .map_err(|e| format!("--student {path}: params.{name}: {e}"))?;
    }
    if on_gridworld && session.map_text.is_none() {
        return Err(format!("--student {path}: a gridworld session needs map_text").into());
    }
    let map_text = session.map_text.as_deref().filter(|_| on_gridworld);
    let dagger = StudentDagger::on(map_text, session.demonstrations, &params, session.seed)
        .map_err(|e| format!("--student {path}: {e}"))?;
    let labelled: Vec<Vec<(Vec<f32>, usize)>> = session
        .rounds
        .into_iter()
        .map(|r| r.labels.into_iter().map(|l| (l.obs, l.action)).collect())
        .collect();
    let rounds = dagger
        .replay(&labelled)
        .map_err(|e| format!("--student {path}: {e}"))?;
    println!("{}", serde_json::json!({ "rounds": rounds }));
    Ok(())
}

/// The file after `--student`, when the options name one.
fn student_file(options: &[String]) -> Option<&str> {
    let at = options.iter().position(|o| o == "--student")?;
    options.get(at + 1).map(String::as_str)
}

pub fn run(lab: ImitationLab, options: &[String]) -> Result<(), CliError> {
    if let Some(path) = student_file(options) {
        if lab != ImitationLab::Dagger {
            return Err(
                "--student replays a DAgger session: policylab dagger --student FILE".into(),
            );
        }
        let others: Vec<&str> = options
            .iter()
            .map(String::as_str)
            .filter(|&o| !["--student", path, "--json"].contains(&o))
            .collect();
        if !others.is_empty() {
            return Err(format!(
                "--student replays the session with its own parameters; leave out {}",
                others.join(" ")
            )
            .into());
        }
        return replay_student_session(path);
    }
    let Some(inputs) = parse_inputs(lab.name(), lab.default_map(), |g| lab.schema(g), options)?
    else {
        return Ok(());
    };
    let setting = match &inputs.layout {
        Some(layout) => Setting::Gridworld {
            layout,
            demonstrations: inputs.demonstrations,
        },
        None => Setting::CartPole {
            demonstrations: inputs.demonstrations,
        },
    };
    let result = lab.run(setting, &inputs.params, inputs.seed)?;
    match inputs.out {
        Some(path) => write_demonstrations(&path, &result),
        None => {
            println!("{result}");
            Ok(())
        }
    }
}

/// `demonstrate --out FILE`: the demonstrations as an npz (`FILE.npz`) or as JSON, and a line
/// saying what was written.
fn write_demonstrations(path: &str, file: &serde_json::Value) -> Result<(), CliError> {
    let bytes = if path.ends_with(".npz") {
        let trajectories: Vec<Trajectory> = serde_json::from_value(file["trajectories"].clone())
            .expect("the lab's own demonstrations are trajectories");
        let env = Environment::parse(file["env"].as_str().unwrap_or_default())
            .expect("the lab names its environment");
        imitation_npz::write(&trajectories, imitation_npz::Observations::of(env))
            .map_err(|e| format!("--out {path}: {e}"))?
    } else {
        file.to_string().into_bytes()
    };
    std::fs::write(path, bytes).map_err(|e| format!("--out {path}: {e}"))?;
    let count = file["trajectories"].as_array().map_or(0, Vec::len);
    println!(
        "{}",
        serde_json::json!({ "out": path, "trajectories": count })
    );
    Ok(())
}

/// What a lab's options ask for: its parameters and seed, the gridworld (None on CartPole) and
/// the demonstrations of `--demos`.
struct Inputs {
    params: ParamValues,
    seed: u64,
    layout: Option<GridLayout>,
    demonstrations: Option<Vec<Trajectory>>,
    out: Option<String>,
}

/// The options of `policylab NAME`, whose schema on a gridworld or on CartPole `schema_on`
/// gives; None when they asked for help or the parameter list (printed).
fn parse_inputs(
    name: &str,
    default_map: &str,
    schema_on: impl Fn(bool) -> Vec<ParamSpec>,
    given: &[String],
) -> Result<Option<Inputs>, CliError> {
    // The environment decides the schema, so it is read before the rest.
    let on_gridworld = !given.windows(2).any(|w| w == ["--env", "cartpole"])
        && !given.iter().any(|o| o == "--env=cartpole");
    let schema = schema_on(on_gridworld);
    let command = schema_options::command(format!("policylab {name}"), options(name), &schema);
    let Some((matches, params, seed)) = schema_options::parse(command, given, schema)? else {
        return Ok(None);
    };
    let file = matches
        .get_one::<String>("demos")
        .map(|path| read_demonstrations(path, on_gridworld, matches.contains_id("map")))
        .transpose()?;
    let env = if on_gridworld {
        "gridworld"
    } else {
        "cartpole"
    };
    if let Some(recorded) = file
        .as_ref()
        .and_then(|f| f.env.as_deref())
        .filter(|&e| e != env)
    {
        return Err(format!(
            "--demos: the demonstrations were recorded on {recorded}, not {env} (--env)"
        )
        .into());
    }
    let layout = on_gridworld
        .then(|| map_of(matches.get_one::<String>("map"), file.as_ref(), default_map))
        .transpose()?
        .map(GridLayout::new);
    Ok(Some(Inputs {
        params,
        seed,
        layout,
        demonstrations: file.map(|f| f.trajectories),
        out: matches.get_one::<String>("out").cloned(),
    }))
}

/// `policylab gail`: a whole GAIL run, from the scripted expert or from `--demos`.
pub fn run_gail(options: &[String]) -> Result<(), CliError> {
    if student_file(options).is_some() {
        return Err("--student replays a DAgger session: policylab dagger --student FILE".into());
    }
    let Some(inputs) = parse_inputs("gail", "small", gail::schema, options)? else {
        return Ok(());
    };
    let Inputs {
        params,
        seed,
        layout,
        demonstrations,
        ..
    } = inputs;
    let with_file = |e: String| format!("--demos: {e}");
    let summary = match &layout {
        Some(layout) => {
            let job = gail_on_gridworld(layout, demonstrations, params, seed).map_err(with_file)?;
            let mut summary = job.run_to_end()?;
            let reward: Vec<f64> = serde_json::from_value(summary["learned_reward"].clone())
                .map_err(|e| e.to_string())?;
            summary["reward_map"] = serde_json::json!(on_the_map(layout, &reward.into()));
            summary
        }
        None => gail_on_cartpole(demonstrations, params, seed)
            .map_err(with_file)?
            .run_to_end()?,
    };
    println!("{summary}");
    Ok(())
}
