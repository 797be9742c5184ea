//! The presets that ship with each lab: one click sets up an experiment of the lab sheet.

use crate::store::Preset;

const BUILTIN: [(&str, &str, &str); 10] = [
    (
        "ppo",
        "PPO-Clip, rl-zoo defaults",
        "env=cartpole&algo=ppo-clip&anneal_clip=1",
    ),
    (
        "ppo",
        "clip range too wide",
        "env=cartpole&algo=ppo-clip&clip_eps=0.8&anneal_lr=0",
    ),
    (
        "ppo",
        "clip range too narrow",
        "env=cartpole&algo=ppo-clip&clip_eps=0.002",
    ),
    (
        "ppo",
        "VPG reusing its batch",
        "env=cartpole&algo=vpg&policy_epochs=20&anneal_lr=0&seed=2",
    ),
    (
        "ppo",
        "adaptive KL penalty",
        "env=cartpole&algo=ppo-kl&adaptive_beta=1",
    ),
    (
        "ppo",
        "TRPO on the cliff, tabular",
        "env=gridworld&map=cliff&algo=trpo&hidden_layers=0&learning_rate=0.05&gamma=0.99",
    ),
    (
        "compare",
        "lambda 0 vs 0.95 vs 1",
        "env=cartpole&algo=ppo-clip&seeds=3&configs=gae_lambda%3D0|gae_lambda%3D0.95|gae_lambda%3D1",
    ),
    (
        "compare",
        "epsilon 0.1 vs 0.3",
        "env=cartpole&algo=ppo-clip&seeds=3&configs=clip_eps%3D0.1|clip_eps%3D0.3",
    ),
    (
        "compare",
        "VPG: one step vs twenty",
        "env=cartpole&algo=vpg&seeds=3&configs=policy_epochs%3D1|policy_epochs%3D20",
    ),
    // GAIL paid log D, never positive: the episode's end is the best it can hope for, and the
    // policy jumps off the cliff instead of imitating the walk along it.
    (
        "gail",
        "a reward that only punishes: ending pays",
        "env=gridworld&map=cliff&reward_form=1",
    ),
];

pub const LABS_WITH_PRESETS: [&str; 4] = ["ppo", "compare", "gae", "gail"];

pub fn builtin(lab: &str) -> Vec<Preset> {
    BUILTIN
        .iter()
        .filter(|(l, _, _)| *l == lab)
        .map(|&(lab, name, query)| Preset {
            lab: lab.into(),
            name: name.into(),
            query: query.into(),
            builtin: true,
        })
        .collect()
}
