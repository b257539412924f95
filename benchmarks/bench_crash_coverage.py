"""Coverage of the crash estimate's 95 % interval on samples from a known tail (issue 36).

Each seeded replicate draws ``--encounters`` encounters of which a share ``zeta`` exceeds u = -2 by a GPD(xi,
sigma) excess (the rest below u), then runs :func:`sumo_ai2.safety.extremes.pot_estimate` at that threshold
with ``--boot`` bootstrap samples. The true P(X >= 0) = zeta * (1 + xi * 2 / sigma) ** (-1 / xi). Prints one
JSON object: the replicates, how many intervals hold the truth (and the share), the refusals, and the median
relative width of the interval.

Usage: ``python benchmarks/bench_crash_coverage.py [--replicates 200] [--boot 200] [--encounters 2000]
[--zeta 0.05] [--xi -0.1] [--sigma 0.8]``
"""

from __future__ import annotations

import argparse
import json

import numpy as np
from scipy import stats

from sumo_ai2.safety import extremes


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--replicates", type=int, default=200)
    p.add_argument("--boot", type=int, default=200)
    p.add_argument("--encounters", type=int, default=2000)
    p.add_argument("--zeta", type=float, default=0.05)
    p.add_argument("--xi", type=float, default=-0.1)
    p.add_argument("--sigma", type=float, default=0.8)
    a = p.parse_args()
    u = -2.0
    truth = a.zeta * (1 + a.xi * -u / a.sigma) ** (-1 / a.xi)
    held = refused = 0
    widths = []
    for seed in range(a.replicates):
        rng = np.random.default_rng(seed)
        k = rng.binomial(a.encounters, a.zeta)
        x = np.concatenate([u + stats.genpareto.rvs(a.xi, 0, a.sigma, size=k, random_state=rng),
                            u - rng.uniform(0.1, 3.0, a.encounters - k)])
        est = extremes.pot_estimate(x, np.ones_like(x), np.arange(x.size), x.size, u, n_boot=a.boot, seed=seed)
        if est["verdict"] != extremes.ESTIMATED:
            refused += 1
            continue
        held += bool(est["low"] <= truth <= est["high"])
        widths.append((est["high"] - est["low"]) / truth)
    print(json.dumps({"replicates": a.replicates, "boot": a.boot, "encounters": a.encounters, "truth": truth,
                      "held": held, "coverage": held / max(a.replicates - refused, 1), "refused": refused,
                      "median_relative_width": float(np.median(widths)) if widths else None}))


if __name__ == "__main__":
    main()
