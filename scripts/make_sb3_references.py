"""Writes labs/testdata/ppo_sb3.json and labs/testdata/trpo_sb3.json: Stable-Baselines3's own
`PPO.train()` and sb3-contrib's `TRPO.train()` on a fixed batch, so that the engine's updates can
be checked number by number against them.

Each case starts from SB3's initialisation of the default `MlpPolicy` (separate 64-64 tanh
policy and value MLPs, orthogonal init) and a batch of random CartPole-like observations,
random actions and random advantages, written into the rollout buffer. The batch is one
minibatch, so the shuffles inside `train()` only reorder sums.

- PPO: `n_epochs=1` and `train()` called once per step, so SB3 logs each step's losses,
  approximate KL and clip fraction rather than their mean; the Adam state carries over between
  calls. `clip_grad_norm_`'s return value gives the norm before clipping. The parameters of
  both networks are kept before the first step and after the last.
- TRPO: one `train()`: the surrogate's gradient (the right-hand side of the conjugate-gradient
  solve), the natural direction it returns, the line search's outcome, and both networks'
  parameters after the policy step and the critic's Adam steps.

Not part of the test suite: it needs torch. On a machine with PyPI:
    python3 -m venv /tmp/sb3 && /tmp/sb3/bin/pip install stable-baselines3 sb3-contrib
    /tmp/sb3/bin/python scripts/make_sb3_references.py labs/testdata
"""

import json
import sys
from pathlib import Path

import numpy as np
import sb3_contrib
import sb3_contrib.trpo.trpo
import stable_baselines3
import torch
from sb3_contrib import TRPO
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger

BATCH = 64
PPO_STEPS = 3
PPO_CASES = [
    # rl-zoo's coefficients, a large learning rate so the ratio leaves the clip range, and a
    # gradient norm above max_grad_norm, so clipping is in force.
    dict(seed=1, learning_rate=1e-2, clip_range=0.1, ent_coef=0.0, vf_coef=0.5, max_grad_norm=0.5),
    # An entropy bonus, and a gradient-norm limit that does not bind.
    dict(seed=2, learning_rate=5e-3, clip_range=0.05, ent_coef=0.05, vf_coef=0.5, max_grad_norm=50.0),
]
TRPO_CASES = [
    # sb3-contrib's defaults for the trust region and the line search.
    dict(seed=3, target_kl=0.01, cg_max_steps=15, cg_damping=0.1, learning_rate=1e-3, n_critic_updates=10),
    # A wider trust region and less damping. (In both the full step is accepted: on a fresh,
    # near-uniform policy the KL stays below its quadratic model.)
    dict(seed=4, target_kl=0.5, cg_max_steps=10, cg_damping=0.05, learning_rate=3e-3, n_critic_updates=5),
]
SHRINK = 0.8
LINE_SEARCH_STEPS = 10


def float32s(values):
    """float32 values as the shortest decimals that read back as the same float32."""
    return [float(str(v)) for v in np.asarray(values, dtype=np.float32).flatten()]


def engine_layout(weights_and_biases):
    """Each layer's weight in the engine's layout (column-major `outputs x inputs`), then its bias."""
    flat = []
    for weight, bias in weights_and_biases:
        flat += float32s(weight.detach().t().contiguous())
        flat += float32s(bias.detach())
    return flat


def policy_layers(policy):
    extractor = policy.mlp_extractor
    return [extractor.policy_net[0], extractor.policy_net[2], policy.action_net]


def value_layers(policy):
    extractor = policy.mlp_extractor
    return [extractor.value_net[0], extractor.value_net[2], policy.value_net]


def network_parameters(policy):
    return {
        "policy": engine_layout((l.weight, l.bias) for l in policy_layers(policy)),
        "value": engine_layout((l.weight, l.bias) for l in value_layers(policy)),
    }


def actor_vector_in_engine_layout(policy, flat):
    """A vector over the actor's parameters in torch's order (each weight row-major, then its
    bias, layer by layer) rearranged into the engine's layout."""
    pairs, start = [], 0
    for layer in policy_layers(policy):
        w = flat[start : start + layer.weight.numel()].view(layer.weight.shape)
        start += layer.weight.numel()
        b = flat[start : start + layer.bias.numel()]
        start += layer.bias.numel()
        pairs.append((w, b))
    assert start == flat.numel()
    return engine_layout(pairs)


def on_one_batch(seed):
    """The arguments both algorithms share: the default policy, and one minibatch a rollout."""
    return dict(policy="MlpPolicy", env="CartPole-v1", n_steps=BATCH, batch_size=BATCH, seed=seed, device="cpu")


def fill_buffer(model, seed):
    """Writes a random batch into the model's rollout buffer and returns it for the tests."""
    model.set_logger(Logger(folder=None, output_formats=[]))
    rng = np.random.default_rng(seed)
    obs = (rng.normal(size=(BATCH, 4)) * [1.0, 1.0, 0.1, 1.0]).astype(np.float32)
    actions = rng.integers(0, 2, size=BATCH)
    advantages = rng.normal(0.5, 2.0, size=BATCH).astype(np.float32)
    with torch.no_grad():
        obs_t = torch.as_tensor(obs)
        values, log_prob_taken, _ = model.policy.evaluate_actions(obs_t, torch.as_tensor(actions))
        log_probs = model.policy.get_distribution(obs_t).distribution.logits
    values = values.flatten().numpy()
    returns = values + advantages
    buffer = model.rollout_buffer
    buffer.observations[:] = obs.reshape(BATCH, 1, 4)
    buffer.actions[:] = actions.reshape(BATCH, 1, 1)
    buffer.values[:] = values.reshape(BATCH, 1)
    buffer.log_probs[:] = log_prob_taken.numpy().reshape(BATCH, 1)
    buffer.advantages[:] = advantages.reshape(BATCH, 1)
    buffer.returns[:] = returns.reshape(BATCH, 1)
    buffer.full = True
    return {
        "initial_parameters": network_parameters(model.policy),
        "obs": float32s(obs),
        "actions": actions.tolist(),
        "log_probs": float32s(log_probs),
        "log_prob_taken": float32s(log_prob_taken),
        "values": float32s(values),
        "advantages": float32s(advantages),
        "returns": float32s(returns),
    }


def record_returns(module, name):
    """Replaces `module.name` by a wrapper that keeps every value the function returns."""
    kept = []
    original = getattr(module, name)

    def recording(*args, **kwargs):
        value = original(*args, **kwargs)
        kept.append(value)
        return value

    setattr(module, name, recording)
    return kept


def ppo_case(grad_norms, seed, learning_rate, clip_range, ent_coef, vf_coef, max_grad_norm):
    model = PPO(
        **on_one_batch(seed),
        n_epochs=1,
        learning_rate=learning_rate,
        clip_range=clip_range,
        ent_coef=ent_coef,
        vf_coef=vf_coef,
        max_grad_norm=max_grad_norm,
    )
    batch = fill_buffer(model, seed)
    steps = []
    for _ in range(PPO_STEPS):
        model.train()
        logged = model.logger.name_to_value
        steps.append(
            {
                "policy_loss": logged["train/policy_gradient_loss"],
                "value_loss": logged["train/value_loss"],
                "entropy": -logged["train/entropy_loss"],
                "approx_kl": float(logged["train/approx_kl"]),
                "clip_fraction": logged["train/clip_fraction"],
                "grad_norm": float(grad_norms[-1]),
            }
        )
    return {
        "learning_rate": learning_rate,
        "clip_eps": clip_range,
        "ent_coef": ent_coef,
        "vf_coef": vf_coef,
        "max_grad_norm": max_grad_norm,
        "adam_eps": model.policy.optimizer.defaults["eps"],
        **batch,
        "steps": steps,
        "final_parameters": network_parameters(model.policy),
    }


def trpo_case(solves, seed, target_kl, cg_max_steps, cg_damping, learning_rate, n_critic_updates):
    model = TRPO(
        **on_one_batch(seed),
        learning_rate=learning_rate,
        target_kl=target_kl,
        cg_max_steps=cg_max_steps,
        cg_damping=cg_damping,
        line_search_shrinking_factor=SHRINK,
        line_search_max_iter=LINE_SEARCH_STEPS,
        n_critic_updates=n_critic_updates,
    )
    batch = fill_buffer(model, seed)
    gradients = record_returns(model, "_compute_actor_grad")
    model.train()
    logged = model.logger.name_to_value
    _, objective_gradient, _, _ = gradients[-1]
    return {
        "max_kl": target_kl,
        "cg_iters": cg_max_steps,
        "cg_damping": cg_damping,
        "line_search_shrink": SHRINK,
        "line_search_steps": LINE_SEARCH_STEPS,
        "learning_rate": learning_rate,
        "critic_updates": n_critic_updates,
        "adam_eps": model.policy.optimizer.defaults.get("eps"),
        **batch,
        "surrogate_gradient": actor_vector_in_engine_layout(model.policy, objective_gradient.detach()),
        "natural_direction": actor_vector_in_engine_layout(model.policy, solves[-1].detach()),
        "line_search_accepted": bool(logged["train/is_line_search_success"]),
        "kl": logged["train/kl_divergence_loss"],
        "value_loss": logged["train/value_loss"],
        "final_parameters": network_parameters(model.policy),
    }


def write(path, producer, cases):
    reference = {
        "source": f"{producer} (torch {torch.__version__}), written by scripts/make_sb3_references.py",
        "layout": (
            "4-64-64-2 policy and 4-64-64-1 value MLPs, tanh; parameters flat, layer by layer, "
            "W column-major (outputs x inputs) then b; obs row-major, 4 per sample; log_probs 2 per sample"
        ),
        "cases": cases,
    }
    path.write_text(json.dumps(reference) + "\n")


def main():
    torch.set_num_threads(1)
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "labs/testdata")
    grad_norms = record_returns(torch.nn.utils, "clip_grad_norm_")
    solves = record_returns(sb3_contrib.trpo.trpo, "conjugate_gradient_solver")
    write(
        out / "ppo_sb3.json",
        f"Stable-Baselines3 {stable_baselines3.__version__} PPO.train()",
        [ppo_case(grad_norms, **case) for case in PPO_CASES],
    )
    write(
        out / "trpo_sb3.json",
        f"sb3-contrib {sb3_contrib.__version__} TRPO.train()",
        [trpo_case(solves, **case) for case in TRPO_CASES],
    )


if __name__ == "__main__":
    main()
