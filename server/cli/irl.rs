//! `policylab irl` (MaxEnt IRL) and `policylab apprenticeship` (the projection method) on a
//! gridworld, headless, each printed as one JSON object. The demonstrations are a file the lab
//! exported (`--demos`) or episodes of the map's optimal policy (`--expert optimal`, the
//! default); `irl --transfer-map` also takes the recovered reward to a changed map. The
//! parameters are the page's (`--list` prints them).

use super::CliError;
use super::imitation::read_demonstrations;
use super::schema_options;
use super::simulate::load_map;
use clap::Arg;
use labs::env::gridworld::{GridLayout, GridMap};
use labs::irl::lab::{
    APPRENTICESHIP_OPENING, FeatureSet, IRL_OPENING, IrlSession, Opening, apprenticeship,
    apprenticeship_schema, schema,
};

fn options(opening: Opening) -> Vec<Arg> {
    vec![
        Arg::new("map").long("map").help(format!(
            "a shipped map's name or a map file (default: the demonstrations' map, or {})",
            opening.map
        )),
        Arg::new("demos")
            .long("demos")
            .help("a demonstrations file exported by the lab"),
        Arg::new("expert")
            .long("expert")
            .value_parser(["optimal"])
            .help(
                "without --demos: demonstrations of the map's optimal policy (--episodes of them)",
            ),
        Arg::new("features")
            .long("features")
            .default_value(opening.features)
            .help("onehot, coords or celltype, or several joined by commas (coords,celltype)"),
        Arg::new("transfer-map")
            .long("transfer-map")
            .help("a changed map (name or file) to take the recovered reward to"),
    ]
}

/// What both inverse-RL commands read: the map, the feature set, the demonstrations (None:
/// the optimal policy's), the parameters, the seed and the rest of the options.
struct Inputs {
    layout: GridLayout,
    features: FeatureSet,
    demonstrations: Option<Vec<labs::imitation::trajectory::Trajectory>>,
    params: labs::params::ParamValues,
    seed: u64,
    matches: clap::ArgMatches,
}

fn inputs(
    name: &str,
    opening: Opening,
    schema: Vec<labs::params::ParamSpec>,
    options: &[String],
) -> Result<Option<Inputs>, CliError> {
    let command =
        schema_options::command(format!("policylab {name}"), self::options(opening), &schema);
    let Some((matches, params, seed)) = schema_options::parse(command, options, schema)? else {
        return Ok(None);
    };
    let features = FeatureSet::parse(matches.get_one::<String>("features").expect("a default"))
        .map_err(|e| format!("--features: {e}"))?;
    if matches.contains_id("demos") && matches.contains_id("expert") {
        return Err("--demos and --expert optimal each give the demonstrations: choose one".into());
    }
    let file = matches
        .get_one::<String>("demos")
        .map(|path| read_demonstrations(path, true, matches.contains_id("map")))
        .transpose()?;
    if let Some(env) = file
        .as_ref()
        .and_then(|f| f.env.as_deref())
        .filter(|&e| e != "gridworld")
    {
        return Err(format!("--demos: recorded on {env}; IRL runs on a gridworld").into());
    }
    let recorded_on = file.as_ref().and_then(|f| f.map_text.as_deref());
    let map = match (matches.get_one::<String>("map"), recorded_on) {
        (Some(name), _) => load_map(Some(name))?,
        (None, Some(text)) => GridMap::parse(text).map_err(|e| format!("--demos: its map: {e}"))?,
        (None, None) => load_map(Some(opening.map))?,
    };
    Ok(Some(Inputs {
        layout: GridLayout::new(map),
        features,
        demonstrations: file.map(|f| f.trajectories),
        params,
        seed,
        matches,
    }))
}

impl Inputs {
    /// `compute` (MaxEnt IRL's session, apprenticeship learning) on these inputs.
    fn apply<T>(
        &self,
        compute: impl FnOnce(
            &GridLayout,
            FeatureSet,
            Option<Vec<labs::imitation::trajectory::Trajectory>>,
            &labs::params::ParamValues,
            u64,
        ) -> Result<T, String>,
    ) -> Result<T, CliError> {
        let demonstrations = self.demonstrations.clone();
        compute(
            &self.layout,
            self.features.clone(),
            demonstrations,
            &self.params,
            self.seed,
        )
        .map_err(|e| format!("--demos: {e}").into())
    }
}

pub fn run(options: &[String]) -> Result<(), CliError> {
    let Some(input) = inputs("irl", IRL_OPENING, schema(), options)? else {
        return Ok(());
    };
    let mut session = input.apply(IrlSession::new)?;
    let mut history = Vec::new();
    while !session.finished() {
        history.push(session.step());
    }
    let mut summary = session.summary();
    summary["history"] = serde_json::json!(history);
    if let Some(name) = input.matches.get_one::<String>("transfer-map") {
        let changed =
            load_map(Some(name)).map_err(|e| e.to_string().replace("--map", "--transfer-map"))?;
        summary["transfer"] = session.transfer(&GridLayout::new(changed));
    }
    println!("{summary}");
    Ok(())
}

/// `policylab apprenticeship`: the projection method from the same inputs as `irl`.
pub fn run_apprenticeship(options: &[String]) -> Result<(), CliError> {
    let Some(input) = inputs(
        "apprenticeship",
        APPRENTICESHIP_OPENING,
        apprenticeship_schema(),
        options,
    )?
    else {
        return Ok(());
    };
    if input.matches.contains_id("transfer-map") {
        return Err("--transfer-map is irl's: apprenticeship finds a mixture of policies, not a reward to carry".into());
    }
    println!("{}", input.apply(apprenticeship)?);
    Ok(())
}
