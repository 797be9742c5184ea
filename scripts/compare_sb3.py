"""Stable-Baselines3's PPO on CartPole-v1 with rl-zoo's configuration, measured the way
`policylab bench` measures policylab: steps and seconds to solve per seed (the mean return of
the last 20 finished episodes >= 475 after an update, confirmed by an untimed 20-episode
deterministic evaluation), then the median and the maximum, as one JSON object.

With `--policylab target/release/policylab` each SB3 seed is followed by the same seed of
policylab's headline configuration (`bench`'s: the zoo's, with the clip range annealed), so that
both are timed in the same minutes on a host whose speed drifts, and the object also holds
policylab's seeds and the two ratios, time to solve (SB3's median over policylab's) and
throughput (env steps per second over all solved seeds).

With `--repeats N` every seed of each runs N times, in turn (SB3, policylab, SB3, ...), and
each seed's seconds are the median of its N runs (its steps are the same every time: both are
seeded): a burst of load on a shared host then moves neither side's figure, where it could add
0.4 s to one of policylab's 0.7 s runs (seen on the project's machine) and move the ratio by a
third. Each seed's `seconds_of_runs` lists them all.

Not part of the test suite: it needs torch. On a machine with PyPI:
    python3 -m venv /tmp/sb3 && /tmp/sb3/bin/pip install stable-baselines3
    /tmp/sb3/bin/python scripts/compare_sb3.py --seeds 0-9
"""

import argparse
import json
import statistics
import subprocess
import time

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.env_util import make_vec_env

SOLVED = 475.0
WINDOW = 20
BUDGET = 100_000


def linear(initial):
    return lambda progress_remaining: progress_remaining * initial


def evaluate(model, seed, episodes=WINDOW):
    env = gym.make("CartPole-v1")
    total = 0.0
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed + episode)
        done = False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, reward, terminated, truncated, _ = env.step(int(action))
            total += reward
            done = terminated or truncated
    return total / episodes


class SolveWatch(BaseCallback):
    """Checks the solve criterion after every update (at the start of the next rollout)."""

    def __init__(self, seed):
        super().__init__()
        self.seed = seed
        self.solved = None
        self.untimed = 0.0

    def _on_training_start(self):
        self.start = time.perf_counter()

    def _on_rollout_start(self):
        episodes = list(self.model.ep_info_buffer)
        if self.solved or len(episodes) < WINDOW:
            return
        if np.mean([e["r"] for e in episodes[-WINDOW:]]) < SOLVED:
            return
        seconds = time.perf_counter() - self.start - self.untimed
        began = time.perf_counter()
        eval_return = evaluate(self.model, self.seed + 10_000)
        self.untimed += time.perf_counter() - began
        if eval_return >= SOLVED:
            self.solved = (self.model.num_timesteps, seconds, eval_return)

    def _on_step(self):
        return self.solved is None


def run(seed):
    env = make_vec_env("CartPole-v1", n_envs=8, seed=seed)
    model = PPO(
        "MlpPolicy", env, n_steps=32, batch_size=256, gae_lambda=0.8, gamma=0.98,
        n_epochs=20, ent_coef=0.0, learning_rate=linear(1e-3), clip_range=linear(0.2),
        seed=seed, device="cpu", verbose=0,
    )
    watch = SolveWatch(seed)
    model.learn(BUDGET, callback=watch)
    steps, seconds, eval_return = watch.solved or (None, None, None)
    return {"seed": seed, "steps_to_solve": steps, "seconds_to_solve": seconds,
            "eval_return": eval_return}


def run_policylab(binary, seed):
    command = [binary, "train", "--algo", "ppo-clip", "--seed", str(seed),
               "--set", "anneal_clip=1", "--json"]
    lines = subprocess.run(command, capture_output=True, text=True, check=True).stdout.splitlines()
    result = json.loads(lines[-1])["summary"]["seeds"][0]
    return {key: result[key] for key in ("seed", "steps_to_solve", "seconds_to_solve",
                                         "eval_return")}


def median_of_runs(runs):
    """One seed's runs as one: the steps of the first run, the median of their seconds."""
    assert len({r["steps_to_solve"] for r in runs}) == 1, f"a seed solved at different steps: {runs}"
    seconds = [r["seconds_to_solve"] for r in runs]
    merged = dict(runs[0])
    if None not in seconds:
        merged["seconds_to_solve"] = statistics.median(seconds)
    merged["seconds_of_runs"] = seconds
    return merged


def summary(seeds):
    solved = [s for s in seeds if s["steps_to_solve"] is not None]

    def median(key):
        return statistics.median(s[key] for s in solved) if solved else None

    everyone_solved = len(solved) == len(seeds)
    return {
        "seeds": seeds,
        "unsolved_seeds": len(seeds) - len(solved),
        "median_seconds_to_solve": median("seconds_to_solve"),
        "median_steps_to_solve": median("steps_to_solve"),
        "max_steps_to_solve": max(s["steps_to_solve"] for s in solved) if everyone_solved else None,
        "steps_per_second": (sum(s["steps_to_solve"] for s in solved)
                             / sum(s["seconds_to_solve"] for s in solved)) if solved else None,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0-9", help="a range A-B, inclusive")
    parser.add_argument("--policylab", help="a policylab binary to time seed by seed beside SB3")
    parser.add_argument("--repeats", type=int, default=1,
                        help="runs of every seed on each side, the median of their seconds kept")
    args = parser.parse_args()
    first, last = (int(s) for s in args.seeds.split("-"))
    torch.set_num_threads(1)
    sb3, ours = [], []
    for seed in range(first, last + 1):
        sb3_runs, our_runs = [], []
        for _ in range(args.repeats):
            sb3_runs.append(run(seed))
            if args.policylab:
                our_runs.append(run_policylab(args.policylab, seed))
        sb3.append(median_of_runs(sb3_runs))
        if args.policylab:
            ours.append(median_of_runs(our_runs))
    figures = {"sb3_cartpole_ppo_zoo": summary(sb3)}
    if args.policylab:
        theirs, mine = figures["sb3_cartpole_ppo_zoo"], summary(ours)
        figures["policylab_cartpole_ppo_zoo"] = mine
        if theirs["median_seconds_to_solve"] and mine["median_seconds_to_solve"]:
            figures["times_faster_to_solve"] = (theirs["median_seconds_to_solve"]
                                                / mine["median_seconds_to_solve"])
            figures["times_the_throughput"] = mine["steps_per_second"] / theirs["steps_per_second"]
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
