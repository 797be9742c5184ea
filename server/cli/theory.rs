//! `policylab theory`: the exact theory labs, one computation each, printed as JSON.

use super::simulate::load_map;
use labs::env::gridworld::GridLayout;
use labs::theory::surrogate::{default_path, tenths};
use serde_json::json;

#[derive(Debug, clap::Args)]
pub struct TheoryArgs {
    #[command(subcommand)]
    pub lab: TheoryLab,
}

#[derive(Debug, clap::Subcommand)]
pub enum TheoryLab {
    /// The surrogate L_pi(pi'), the true improvement J(pi') - J(pi), the mean KL and the
    /// improvement bound along pi_alpha = (1 - alpha) uniform + alpha greedy(A^uniform).
    Surrogate(SurrogateArgs),
}

#[derive(Debug, clap::Args)]
pub struct SurrogateArgs {
    /// A shipped map's name or a map file.
    #[arg(long)]
    pub map: String,
    /// The discount factor, below 1.
    #[arg(long, default_value_t = 0.9)]
    pub gamma: f64,
    /// Print JSON (the only output format).
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &TheoryArgs) -> Result<(), String> {
    match &args.lab {
        TheoryLab::Surrogate(args) => {
            let mdp = GridLayout::new(load_map(Some(&args.map))?).model();
            let candidates =
                default_path(&mdp, args.gamma, &tenths()).map_err(|e| format!("--gamma: {e}"))?;
            println!("{}", json!({ "candidates": candidates }));
            Ok(())
        }
    }
}
