//! `policylab theory LAB`: the exact theory labs, one computation each, printed as JSON. Each
//! lab's options are built from its parameter schema, so names, ranges and defaults are the
//! page's and the API's (`policylab theory LAB --list` prints them).

use super::simulate::load_map;
use clap::{Arg, ArgAction, Command};
use labs::env::gridworld::GridLayout;
use labs::params::ParamValues;
use labs::theory::TheoryLab;

#[derive(Debug, clap::Args)]
pub struct TheoryArgs {
    /// is, surrogate, gae-bias or clip.
    pub lab: String,
    /// The lab's options: --map, --seed, --json, --list (its parameters) and one --NAME VALUE
    /// per parameter.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    pub options: Vec<String>,
}

/// The options of one lab: the common ones, then `--NAME VALUE` for each parameter.
fn options_of(lab: TheoryLab) -> Command {
    let mut command = Command::new(lab.name())
        .bin_name(format!("policylab theory {}", lab.name()))
        .no_binary_name(true)
        .arg(
            Arg::new("map")
                .long("map")
                .help("a shipped map's name or a map file"),
        )
        .arg(
            Arg::new("seed")
                .long("seed")
                .value_parser(clap::value_parser!(u64))
                .default_value("0"),
        )
        .arg(
            Arg::new("json")
                .long("json")
                .action(ArgAction::SetTrue)
                .help("print JSON (the only format)"),
        )
        .arg(
            Arg::new("list")
                .long("list")
                .action(ArgAction::SetTrue)
                .help("print the lab's parameters and exit"),
        );
    for spec in lab.schema() {
        command = command.arg(
            Arg::new(spec.name)
                .long(spec.name)
                .value_name("VALUE")
                .help(spec.help),
        );
    }
    command
}

pub fn run(args: &TheoryArgs) -> Result<(), String> {
    let lab = TheoryLab::parse(&args.lab)?;
    let matches = match options_of(lab).try_get_matches_from(&args.options) {
        Ok(matches) => matches,
        Err(help) if help.kind() == clap::error::ErrorKind::DisplayHelp => {
            print!("{help}");
            return Ok(());
        }
        Err(error) => {
            return Err(error
                .to_string()
                .trim_start_matches("error: ")
                .trim()
                .to_string());
        }
    };
    let mut params = ParamValues::defaults(lab.schema());
    if matches.get_flag("list") {
        println!(
            "{}",
            serde_json::to_string_pretty(params.schema()).expect("schemas serialise")
        );
        return Ok(());
    }
    for spec in lab.schema() {
        if let Some(value) = matches.get_one::<String>(spec.name) {
            params
                .assign(&format!("{}={value}", spec.name))
                .map_err(|e| format!("--{}: {e}", spec.name))?;
        }
    }
    let layout = match (matches.get_one::<String>("map"), lab.needs_map()) {
        (Some(map), true) => Some(GridLayout::new(load_map(Some(map))?)),
        (None, true) => return Err(format!("--map is required for the {} lab", lab.name())),
        _ => None,
    };
    let seed = *matches
        .get_one::<u64>("seed")
        .expect("the seed has a default");
    println!("{}", lab.compute(layout.as_ref(), &params, seed)?);
    Ok(())
}
