//! `policylab bench`: speed figures of the engine, printed as JSON or a table. Figures, not
//! pass/fail: compare them over time on the same machine.

use crate::cli::BenchArgs;
use labs::nn::mlp::{Activation, Mlp, MlpConfig, Tape};
use serde_json::{Value, json};
use std::time::{Duration, Instant};

const GROUPS: [&str; 1] = ["nn"];

pub fn run(args: &BenchArgs) -> Result<(), String> {
    let groups: Vec<&str> = match args.only.as_deref() {
        None => GROUPS.to_vec(),
        Some(group) if GROUPS.contains(&group) => vec![group],
        Some(other) => {
            return Err(format!(
                "--only: unknown benchmark group '{other}' ({})",
                GROUPS.join(", ")
            ));
        }
    };
    let mut figures = serde_json::Map::new();
    for group in groups {
        if group == "nn" {
            figures.insert("nn_forward_backward".into(), nn_forward_backward());
        }
    }
    let figures = Value::Object(figures);
    if args.json {
        println!("{figures}");
    } else {
        println!(
            "{}",
            serde_json::to_string_pretty(&figures).expect("figures serialise")
        );
    }
    Ok(())
}

/// Repeats `work` for at least `budget` and returns repetitions per second.
fn rate(budget: Duration, mut work: impl FnMut()) -> f64 {
    work();
    let start = Instant::now();
    let mut repetitions = 0u64;
    while start.elapsed() < budget {
        work();
        repetitions += 1;
    }
    repetitions as f64 / start.elapsed().as_secs_f64()
}

/// Forward and backward passes of the 4-64-64-2 tanh network of the CartPole policy, batch 256.
fn nn_forward_backward() -> Value {
    let batch = 256;
    let config = MlpConfig {
        sizes: vec![4, 64, 64, 2],
        activation: Activation::Tanh,
        hidden_gain: 2f64.sqrt(),
        output_gain: 0.01,
    };
    let net = Mlp::<f32>::new(&config, &mut labs::seeded_rng(0));
    let input: Vec<f32> = (0..4 * batch)
        .map(|i| ((i * 37 % 101) as f32 / 50.0) - 1.0)
        .collect();
    let d_output = vec![1.0f32 / batch as f32; 2 * batch];
    let mut grad = vec![0.0f32; net.num_params()];
    let mut tape = Tape::default();
    let passes_per_second = rate(Duration::from_secs(2), || {
        net.forward(&input, batch, &mut tape);
        net.backward(&mut tape, &d_output, &mut grad);
    });
    json!({
        "network": "4-64-64-2 tanh, f32",
        "batch": batch,
        "samples_per_second": (passes_per_second * batch as f64).round(),
    })
}
