"""The imitation library's MCE IRL iteration, timed: its backward and forward passes
(mce_partition_fh and mce_occupancy_measures, the whole of an iteration but the gradient's
product) on the 32x32 open gridworld `policylab irl` is timed on in the README (slip 0.1,
H = 100, the goal absorbing).

Not part of the test suite: it needs the imitation library. On a machine with PyPI:
    python3 -m venv /tmp/imitation && /tmp/imitation/bin/pip install numpy scipy torch gymnasium
    /tmp/imitation/bin/pip install --no-deps imitation seals stable-baselines3
    /tmp/imitation/bin/python scripts/compare_imitation_mce.py
"""
import time, statistics
import numpy as np
from imitation.algorithms import mce_irl

n_side, slip, H = 32, 0.1, 100
n = n_side * n_side
moves = [(-1, 0), (0, 1), (1, 0), (0, -1)]
goal = n - 1
T = np.zeros((n, 4, n))
for s in range(n):
    r, c = divmod(s, n_side)
    for a in range(4):
        if s == goal:
            T[s, a, s] = 1.0
            continue
        for taken, (dr, dc) in enumerate(moves):
            p = slip / 4 + (1 - slip) * (taken == a)
            nr, nc = r + dr, c + dc
            nxt = nr * n_side + nc if 0 <= nr < n_side and 0 <= nc < n_side else s
            T[s, a, nxt] += p

class Env:
    def __init__(self):
        self.transition_matrix = T
        self.horizon = H
        self.initial_state_dist = np.eye(n)[0]
        self.state_dim = n
        self.action_dim = 4
        self.obs_dim = n
        self.reward_matrix = np.full(n, -1.0)

env = Env()
reward = np.random.default_rng(0).normal(size=n)
times = []
for _ in range(7):
    start = time.perf_counter()
    _, _, pi = mce_irl.mce_partition_fh(env, reward=reward, discount=1.0)
    mce_irl.mce_occupancy_measures(env, pi=pi, discount=1.0)
    times.append(time.perf_counter() - start)
print(f"imitation MCE IRL iteration: median {1000 * statistics.median(times):.0f} ms, fastest {1000 * min(times):.0f} ms")
