//! Options built from a lab's parameter schema: a few common ones, then `--NAME VALUE` for each
//! parameter, so that the command line's names, ranges and defaults are the page's and the
//! API's. `--list` prints the schema.

use super::CliError;
use clap::{Arg, ArgAction, ArgMatches, Command};
use labs::params::{ParamSpec, ParamValues};

/// `--seed`, `--json` and `--list`, which every such command has.
fn common(command: Command) -> Command {
    command
        .arg(
            Arg::new("seed")
                .long("seed")
                .value_name("SEED")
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
        )
}

/// What a parameter takes, for its help line.
fn allowed(spec: &ParamSpec) -> String {
    match spec.kind {
        labs::params::ParamKind::Flag => "0 or 1".to_string(),
        _ => format!("{} to {}", spec.min, spec.max),
    }
}

/// A parameter's flag: kebab-case, as command lines write it (`--clip-eps`).
pub fn flag(name: &str) -> String {
    name.replace('_', "-")
}

/// The command `bin_name` with its own options `own`, the common ones and one per parameter,
/// each under its kebab-case flag and, as aliases, the schema's snake_case name and the
/// parameter's other names (Stable-Baselines3's) in both spellings.
pub fn command(bin_name: String, own: Vec<Arg>, schema: &[ParamSpec]) -> Command {
    let mut command = common(Command::new("lab").bin_name(bin_name).no_binary_name(true)).args(own);
    for spec in schema {
        let flag = flag(spec.name);
        let mut aliases: Vec<String> = std::iter::once(spec.name)
            .chain(spec.aliases.iter().copied())
            .flat_map(|name| [name.to_string(), self::flag(name)])
            .filter(|alias| *alias != flag)
            .collect();
        aliases.sort();
        aliases.dedup();
        command = command.arg(
            Arg::new(spec.name)
                .long(flag)
                .aliases(aliases)
                .value_name("VALUE")
                .help(format!(
                    "{} [default: {}, {}]",
                    spec.help,
                    spec.default,
                    allowed(spec)
                )),
        );
    }
    command
}

/// What the options ask for: None when they asked for help (printed) or for the list of
/// parameters (printed); else the matches and the parameters, each checked against its range.
pub fn parse(
    command: Command,
    options: &[String],
    schema: Vec<ParamSpec>,
) -> Result<Option<(ArgMatches, ParamValues, u64)>, CliError> {
    let matches = match command.try_get_matches_from(options) {
        Ok(matches) => matches,
        Err(help) if help.kind() == clap::error::ErrorKind::DisplayHelp => {
            print!("{help}");
            return Ok(None);
        }
        Err(error) => {
            let said = error.to_string();
            return Err(said.trim_start_matches("error: ").trim().into());
        }
    };
    let mut params = ParamValues::defaults(schema);
    if matches.get_flag("list") {
        println!(
            "{}",
            serde_json::to_string_pretty(params.schema()).expect("schemas serialise")
        );
        return Ok(None);
    }
    let names: Vec<&'static str> = params.schema().iter().map(|spec| spec.name).collect();
    for name in names {
        if let Some(value) = matches.get_one::<String>(name) {
            params
                .assign(&format!("{name}={value}"))
                .map_err(|e| format!("--{}: {e}", flag(name)))?;
        }
    }
    let seed = *matches
        .get_one::<u64>("seed")
        .expect("the seed has a default");
    Ok(Some((matches, params, seed)))
}
