"""The coefficients of `rational_tanh` (labs/src/nn/mod.rs): tanh(x) ~ x P(x^2) / Q(x^2) on
[0, CLAMP], P cubic and Q quartic with Q(0) = 1, minimising the largest relative error.

The relative error of x P(t) / Q(t) against tanh(x) is that of P(t) / Q(t) against
g(t) = tanh(sqrt t) / sqrt t, and |P - g Q| <= d g Q is linear in the coefficients for a fixed
d (Q is kept >= 1e-3 on the grid, so the inequality means what it says): bisection on d, each
step a feasibility LP on a grid dense near both ends, gives the minimax fit. Prints the largest
relative error (exact arithmetic; float32 evaluation adds a few ulps) and the coefficients in
float32, lowest degree first.

Not part of the test suite: it needs numpy and scipy. On a machine with PyPI:
    python3 -m venv /tmp/fit && /tmp/fit/bin/pip install numpy scipy
    /tmp/fit/bin/python scripts/fit_tanh.py
"""

import numpy as np
from scipy.optimize import linprog

CLAMP = 7.905311  # tanh(CLAMP) is within 2.7e-7 of 1, as Eigen's fast tanh clamps
P_DEGREE, Q_DEGREE = 3, 4
GRID = 3000


def fit(clamp, p_degree, q_degree):
    uniform = np.linspace(0, clamp, GRID)
    dense_at_ends = clamp * np.sin(np.linspace(0, np.pi / 2, GRID)) ** 2
    x = np.unique(np.concatenate([uniform, dense_at_ends]))
    g = np.ones_like(x)
    g[1:] = np.tanh(x[1:]) / x[1:]
    scaled = (x / clamp) ** 2  # a variable on [0, 1], for the LP's conditioning
    p_terms = np.vstack([scaled**j for j in range(p_degree + 1)]).T
    q_terms = np.vstack([scaled**j for j in range(1, q_degree + 1)]).T

    def coefficients_within(d):
        # P - g Q <= d g Q and g Q - P <= d g Q, with Q = 1 + q_terms . q
        above = np.hstack([p_terms, -(g * (1 + d))[:, None] * q_terms]), g * (1 + d)
        below = np.hstack([-p_terms, (g * (1 - d))[:, None] * q_terms]), -g * (1 - d)
        positive = np.hstack([np.zeros_like(p_terms), -q_terms]), np.full(len(x), 1 - 1e-3)
        a = np.vstack([above[0], below[0], positive[0]])
        b = np.concatenate([above[1], below[1], positive[1]])
        n = a.shape[1]
        solved = linprog(np.zeros(n), A_ub=a, b_ub=b, bounds=[(None, None)] * n, method="highs")
        return solved.x if solved.status == 0 else None

    low, high, best = 1e-12, 1e-2, None
    while high / low > 1.05:
        middle = np.sqrt(low * high)
        found = coefficients_within(middle)
        if found is None:
            low = middle
        else:
            high, best = middle, found
    unscale = lambda values, first: values / clamp ** (2 * np.arange(first, first + len(values)))
    p = unscale(best[: p_degree + 1], 0)
    q = np.concatenate([[1.0], unscale(best[p_degree + 1 :], 1)])
    return high, p, q


if __name__ == "__main__":
    error, p, q = fit(CLAMP, P_DEGREE, Q_DEGREE)
    print(f"largest relative error {error:.3g} on [0, {CLAMP}]")
    print("P:", ", ".join(repr(float(np.float32(c))) for c in p))
    print("Q:", ", ".join(repr(float(np.float32(c))) for c in q))
