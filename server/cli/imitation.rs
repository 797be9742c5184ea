//! `policylab bc`, `policylab dagger` and `policylab compounding`: the imitation labs headless,
//! printed as JSON, learning from the scripted expert or from demonstrations exported by the
//! lab (`--demos FILE`). Each lab's options are built from its schema (`--list` prints it).

use super::schema_options;
use super::simulate::load_map;
use crate::runs::catalogue::Demonstrations;
use clap::Arg;
use labs::env::gridworld::{GridLayout, GridMap};
use labs::imitation::lab::{ImitationLab, Setting};
use labs::imitation::trajectory::Trajectory;

#[derive(Debug, clap::Args)]
pub struct ImitationArgs {
    /// --env, --map, --demos, --seed, --json, --list (the parameters) and one --NAME VALUE per
    /// parameter.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    pub options: Vec<String>,
}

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

/// `--demos FILE`: the file as it is (a run's bundle carries it again) and what it holds.
pub(super) fn read_demonstrations(path: &str) -> Result<Demonstrations, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("--demos {path}: {e}"))?;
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

/// The gridworld: `--map`, else the demonstrations' own map, else `small`.
fn map_of(option: Option<&String>, file: Option<&Demonstrations>) -> Result<GridMap, String> {
    match (option, file.and_then(|f| f.map_text.as_deref())) {
        (Some(name_or_file), _) => load_map(Some(name_or_file)),
        (None, Some(text)) => GridMap::parse(text).map_err(|e| format!("--demos: its map: {e}")),
        (None, None) => load_map(Some("small")),
    }
}

fn options() -> Vec<Arg> {
    vec![
        Arg::new("env")
            .long("env")
            .default_value("gridworld")
            .value_parser(["gridworld", "cartpole"]),
        Arg::new("map").long("map").help(
            "gridworld: a shipped map's name or a map file (default: the demonstrations' map, or small)",
        ),
        Arg::new("demos")
            .long("demos")
            .help("a demonstrations file exported by the lab (default: the scripted expert's)"),
    ]
}

pub fn run(lab: ImitationLab, args: &ImitationArgs) -> Result<(), String> {
    // The environment decides the schema, so it is read before the rest.
    let on_gridworld = !args.options.windows(2).any(|w| w == ["--env", "cartpole"])
        && !args.options.iter().any(|o| o == "--env=cartpole");
    let schema = lab.schema(on_gridworld);
    let command = schema_options::command(format!("policylab {}", lab.name()), options(), &schema);
    let Some((matches, params, seed)) = schema_options::parse(command, &args.options, schema)?
    else {
        return Ok(());
    };
    let file = matches
        .get_one::<String>("demos")
        .map(|path| read_demonstrations(path))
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
        ));
    }
    let layout;
    let setting = if on_gridworld {
        layout = GridLayout::new(map_of(matches.get_one::<String>("map"), file.as_ref())?);
        let demonstrations = file.map(|f| f.trajectories);
        Setting::Gridworld {
            layout: &layout,
            demonstrations,
        }
    } else {
        Setting::CartPole {
            demonstrations: file.map(|f| f.trajectories),
        }
    };
    println!("{}", lab.run(setting, &params, seed)?);
    Ok(())
}
