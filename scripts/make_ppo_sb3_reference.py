"""Writes labs/testdata/ppo_sb3.json: Stable-Baselines3's own `PPO.train()` run on a fixed
batch, one Adam step at a time, so the engine's PPO-Clip update can be checked number by
number against it (losses, approximate KL, clip fraction and gradient norm of each step, and
every parameter of both networks after the last step).

Each case starts from SB3's initialisation of the default `MlpPolicy` (separate 64-64 tanh
policy and value MLPs, orthogonal init) and a batch of random CartPole-like observations,
random actions, and random advantages. The batch is one minibatch, so the shuffle inside
`train()` only reorders sums. `n_epochs=1` and `train()` called once per step, so SB3 logs each
step's figures rather than their mean; the Adam state carries over between calls. The
parameters are kept before the first step and after the last.

Not part of the test suite: it needs torch. On a machine with PyPI:
    python3 -m venv /tmp/sb3 && /tmp/sb3/bin/pip install stable-baselines3
    /tmp/sb3/bin/python scripts/make_ppo_sb3_reference.py > labs/testdata/ppo_sb3.json
"""

import json

import numpy as np
import stable_baselines3
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger

BATCH = 64
STEPS = 3
CASES = [
    # rl-zoo's coefficients, a large learning rate so the ratio leaves the clip range, and a
    # gradient norm above max_grad_norm, so clipping is in force.
    dict(seed=1, learning_rate=1e-2, clip_range=0.1, ent_coef=0.0, vf_coef=0.5, max_grad_norm=0.5),
    # An entropy bonus, and a gradient-norm limit that does not bind.
    dict(seed=2, learning_rate=5e-3, clip_range=0.05, ent_coef=0.05, vf_coef=0.5, max_grad_norm=50.0),
]


def float32s(values):
    """float32 values as the shortest decimals that read back as the same float32."""
    return [float(str(v)) for v in np.asarray(values, dtype=np.float32).flatten()]


def flat_parameters(linears):
    """Each layer's weight in the engine's layout (column-major `outputs x inputs`), then its bias."""
    flat = []
    for layer in linears:
        flat += float32s(layer.weight.detach().t().contiguous())
        flat += float32s(layer.bias.detach())
    return flat


def network_parameters(policy):
    extractor = policy.mlp_extractor
    return {
        "policy": flat_parameters([extractor.policy_net[0], extractor.policy_net[2], policy.action_net]),
        "value": flat_parameters([extractor.value_net[0], extractor.value_net[2], policy.value_net]),
    }


def record_grad_norms():
    """Keeps what SB3's own `clip_grad_norm_` call returns: the norm before clipping."""
    norms = []
    clip = torch.nn.utils.clip_grad_norm_

    def recording(*args, **kwargs):
        norm = clip(*args, **kwargs)
        norms.append(float(norm))
        return norm

    torch.nn.utils.clip_grad_norm_ = recording
    return norms


def make_case(norms, seed, learning_rate, clip_range, ent_coef, vf_coef, max_grad_norm):
    model = PPO(
        "MlpPolicy",
        "CartPole-v1",
        n_steps=BATCH,
        batch_size=BATCH,
        n_epochs=1,
        learning_rate=learning_rate,
        clip_range=clip_range,
        ent_coef=ent_coef,
        vf_coef=vf_coef,
        max_grad_norm=max_grad_norm,
        seed=seed,
        device="cpu",
    )
    model.set_logger(Logger(folder=None, output_formats=[]))
    rng = np.random.default_rng(seed)
    obs = (rng.normal(size=(BATCH, 4)) * [1.0, 1.0, 0.1, 1.0]).astype(np.float32)
    actions = rng.integers(0, 2, size=BATCH)
    advantages = rng.normal(0.5, 2.0, size=BATCH).astype(np.float32)
    initial = network_parameters(model.policy)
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
    steps = []
    for _ in range(STEPS):
        model.train()
        logged = model.logger.name_to_value
        steps.append(
            {
                "policy_loss": logged["train/policy_gradient_loss"],
                "value_loss": logged["train/value_loss"],
                "entropy": -logged["train/entropy_loss"],
                "approx_kl": float(logged["train/approx_kl"]),
                "clip_fraction": logged["train/clip_fraction"],
                "grad_norm": norms[-1],
            }
        )
    return {
        "learning_rate": learning_rate,
        "clip_eps": clip_range,
        "ent_coef": ent_coef,
        "vf_coef": vf_coef,
        "max_grad_norm": max_grad_norm,
        "adam_eps": model.policy.optimizer.defaults["eps"],
        "initial_parameters": initial,
        "obs": float32s(obs),
        "actions": actions.tolist(),
        "log_probs": float32s(log_probs),
        "log_prob_taken": float32s(log_prob_taken),
        "values": float32s(values),
        "advantages": float32s(advantages),
        "returns": float32s(returns),
        "steps": steps,
        "final_parameters": network_parameters(model.policy),
    }


def main():
    torch.set_num_threads(1)
    norms = record_grad_norms()
    reference = {
        "source": (
            f"Stable-Baselines3 {stable_baselines3.__version__} PPO.train() (torch {torch.__version__}), "
            "written by scripts/make_ppo_sb3_reference.py"
        ),
        "layout": (
            "4-64-64-2 policy and 4-64-64-1 value MLPs, tanh; parameters flat, layer by layer, "
            "W column-major (outputs x inputs) then b; obs row-major, 4 per sample; log_probs 2 per sample"
        ),
        "cases": [make_case(norms, **case) for case in CASES],
    }
    print(json.dumps(reference))


if __name__ == "__main__":
    main()
