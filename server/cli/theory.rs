//! `policylab theory LAB`: the exact theory labs, one computation each, printed as JSON. Each
//! lab's options are built from its parameter schema, so names, ranges and defaults are the
//! page's and the API's (`policylab theory LAB --list` prints them).

use super::schema_options;
use super::simulate::load_map;
use clap::Arg;
use labs::env::gridworld::GridLayout;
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

pub fn run(args: &TheoryArgs) -> Result<(), String> {
    let lab = TheoryLab::parse(&args.lab)?;
    let map = Arg::new("map")
        .long("map")
        .help("a shipped map's name or a map file");
    let command = schema_options::command(
        format!("policylab theory {}", lab.name()),
        vec![map],
        &lab.schema(),
    );
    let Some((matches, params, seed)) =
        schema_options::parse(command, &args.options, lab.schema())?
    else {
        return Ok(());
    };
    let layout = match (matches.get_one::<String>("map"), lab.needs_map()) {
        (Some(map), true) => Some(GridLayout::new(load_map(Some(map))?)),
        (None, true) => return Err(format!("--map is required for the {} lab", lab.name())),
        _ => None,
    };
    println!("{}", lab.compute(layout.as_ref(), &params, seed)?);
    Ok(())
}
