"""Writes a policylab demonstrations file (JSON) as an npz in the layout the imitation library
saved before its HuggingFace format, and `imitation.data.serialize.load` still reads:
`np.savez_compressed` of the trajectories end to end, `infos` an object array of dicts,
`terminal` one flag per trajectory, `indices` the running total of their lengths without the
last. Observations as a Gymnasium space holds them: a gridworld's state index as int64, one per
row (Discrete); CartPole's state as float32 rows of 4 (Box).

    python3 imitation_save.py DEMONSTRATIONS.json OUT.npz
"""
import json
import sys

import numpy as np


def save(source, out):
    with open(source) as f:
        file = json.load(f)
    trajectories = file["trajectories"]
    if file["env"] == "gridworld":
        obs = [np.array([o[0] for o in t["obs"]], dtype=np.int64) for t in trajectories]
    else:
        obs = [np.array(t["obs"], dtype=np.float32) for t in trajectories]
    np.savez_compressed(
        out,
        obs=np.concatenate(obs),
        acts=np.concatenate([np.array(t["acts"], dtype=np.int64) for t in trajectories]),
        infos=np.concatenate([np.full(len(t["acts"]), {}) for t in trajectories]),
        terminal=np.array([t["terminal"] for t in trajectories]),
        rews=np.concatenate([np.array(t["rews"], dtype=np.float32) for t in trajectories]),
        indices=np.cumsum([len(t["acts"]) for t in trajectories[:-1]]),
    )


if __name__ == "__main__":
    save(sys.argv[1], sys.argv[2])
