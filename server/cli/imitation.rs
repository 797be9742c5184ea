//! `policylab bc`, `policylab dagger` and `policylab compounding`: the imitation labs headless,
//! printed as JSON, learning from the scripted expert or from demonstrations exported by the
//! lab (`--demos FILE`). Each lab's options are built from its schema (`--list` prints it).

use super::schema_options;
use super::simulate::load_map;
use clap::Arg;
use labs::env::gridworld::GridLayout;
use labs::imitation::lab::{ImitationLab, Setting};
use labs::imitation::trajectory::Trajectory;

#[derive(Debug, clap::Args)]
pub struct ImitationArgs {
    /// --env, --map, --demos, --seed, --json, --list (the parameters) and one --NAME VALUE per
    /// parameter.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    pub options: Vec<String>,
}

/// A demonstrations file: a JSON object with `trajectories`, each in the imitation library's
/// shape (`obs`, `acts`, `rews`, `terminal`), as the lab exports them.
fn read_demonstrations(path: &str) -> Result<Vec<Trajectory>, String> {
    #[derive(serde::Deserialize)]
    struct File {
        trajectories: Vec<Trajectory>,
    }
    let text = std::fs::read_to_string(path).map_err(|e| format!("--demos {path}: {e}"))?;
    let file: File = serde_json::from_str(&text).map_err(|e| format!("--demos {path}: {e}"))?;
    Ok(file.trajectories)
}

fn options() -> Vec<Arg> {
    vec![
        Arg::new("env")
            .long("env")
            .default_value("gridworld")
            .value_parser(["gridworld", "cartpole"]),
        Arg::new("map")
            .long("map")
            .default_value("small")
            .help("gridworld: a shipped map's name or a map file"),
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
    let demonstrations = matches
        .get_one::<String>("demos")
        .map(|path| read_demonstrations(path))
        .transpose()?;
    let layout;
    let setting = if on_gridworld {
        layout = GridLayout::new(load_map(
            matches.get_one::<String>("map").map(String::as_str),
        )?);
        Setting::Gridworld {
            layout: &layout,
            demonstrations,
        }
    } else {
        Setting::CartPole { demonstrations }
    };
    println!("{}", lab.run(setting, &params, seed)?);
    Ok(())
}
