//! `policylab theory LAB`: the exact theory labs, one computation each, printed as JSON. Each
//! lab's options are built from its parameter schema, so names, ranges and defaults are the
//! page's and the API's (`policylab theory LAB --list` prints them).

use super::CliError;
use super::schema_options;
use super::simulate::load_map;
use clap::Arg;
use labs::env::gridworld::GridLayout;
use labs::theory::TheoryLab;

pub fn run(lab: TheoryLab, options: &[String]) -> Result<(), CliError> {
    let map = Arg::new("map")
        .long("map")
        .help("a shipped map's name or a map file");
    let command = schema_options::command(
        format!("policylab theory {}", lab.name()),
        vec![map],
        &lab.schema(),
    );
    let Some((matches, params, seed)) = schema_options::parse(command, options, lab.schema())?
    else {
        return Ok(());
    };
    let layout = match (matches.get_one::<String>("map"), lab.needs_map()) {
        (Some(map), true) => Some(GridLayout::new(load_map(Some(map))?)),
        (None, true) => return Err(format!("--map is required for the {} lab", lab.name()).into()),
        _ => None,
    };
    println!("{}", lab.compute(layout.as_ref(), &params, seed)?);
    Ok(())
}
