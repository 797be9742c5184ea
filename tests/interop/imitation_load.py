"""Loads an npz of demonstrations the way the imitation library does, and prints them as JSON.

imitation 1.0.1's `imitation.data.serialize.load` reads an .npz with `np.load(path,
allow_pickle=True)`, then splits `obs` at `indices + arange(n) + 1` (each trajectory has one more
observation than actions) and `acts`, `infos` and `rews` at `indices`, and pairs the pieces with
`terminal` into `TrajectoryWithRew`s, whose checks are repeated here: one more observation than
actions, an info per action, at least one action, one float reward per action. The library
itself needs torch and datasets to import, so its loading steps are followed here with numpy
alone.

    python3 imitation_load.py FILE.npz
"""
import json
import sys

import numpy as np


def load(path):
    data = np.load(path, allow_pickle=True)
    n = len(data["indices"])
    obs = np.split(data["obs"], data["indices"] + np.arange(n) + 1)
    acts = np.split(data["acts"], data["indices"])
    infos = np.split(data["infos"], data["indices"])
    rews = np.split(data["rews"], data["indices"])
    trajectories = []
    for o, a, i, t, r in zip(obs, acts, infos, data["terminal"], rews):
        assert len(o) == len(a) + 1, "one more observation than actions"
        assert len(i) == len(a), "an info per action"
        assert len(a) > 0, "at least one action"
        assert r.shape == (len(a),) and np.issubdtype(r.dtype, np.floating), "a float reward per action"
        assert all(isinstance(info, dict) for info in i), "infos are dicts"
        trajectories.append({
            "obs": o.tolist(), "acts": a.tolist(), "rews": r.tolist(), "terminal": bool(t),
        })
    dtypes = {name: [str(data[name].dtype), list(data[name].shape)] for name in ["obs", "acts", "rews", "terminal", "indices"]}
    return {"trajectories": trajectories, "dtypes": dtypes}


if __name__ == "__main__":
    print(json.dumps(load(sys.argv[1])))
