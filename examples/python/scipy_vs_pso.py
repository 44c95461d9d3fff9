#!/usr/bin/env python3
"""quadtune's cost driven by scipy.optimize (Nelder-Mead) against quadtune's
own PSO, at an equal budget of evaluations.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/scipy_vs_pso.py [--budget 600]

CostFunction is the cost `quadtune tune` minimises, bit for bit; any
optimiser that calls a function can use it. Nelder-Mead searches the log10
of the gains (the config's scale: log) from the config's start, clipped
into the box.
"""

import _interpreter

_interpreter.ensure()

import argparse
import pathlib

import numpy as np
import scipy.optimize

import quadtune

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=str(ROOT / "configs/roac_setpoint.yaml"))
    parser.add_argument("--budget", type=int, default=600)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    config = quadtune.load_config(args.config)
    cost = quadtune.CostFunction(config)
    lo, hi = np.log10(cost.lower), np.log10(cost.upper)
    calls = 0

    def objective(s):
        nonlocal calls
        calls += 1
        return float(cost(10 ** np.clip(s, lo, hi))[0])

    nm = scipy.optimize.minimize(objective, np.log10(cost.initial), method="Nelder-Mead",
                                 options={"maxfev": args.budget, "xatol": 1e-6, "fatol": 1e-9})
    pso = quadtune.tune(config, seed=args.seed, max_evaluations=args.budget, progress=False)
    # The PSO's best, re-evaluated through the same CostFunction: identical.
    assert cost([pso.gains[n] for n in cost.names])[0] == pso.J

    print(f"cost at the start (Table 4.2's gains): {cost(cost.initial)[0]:.6g}")
    stop = "budget spent" if calls >= args.budget else "its own tolerance"
    print(f"scipy Nelder-Mead: J = {nm.fun:.6g} after {calls} evaluations ({stop}) "
          f"(gains {dict(zip(cost.names, np.round(10 ** np.clip(nm.x, lo, hi), 4)))})")
    print(f"quadtune PSO:      J = {pso.J:.6g} after {pso.evaluations} evaluations "
          f"(gains { {n: round(v, 4) for n, v in pso.gains.items()} })")


if __name__ == "__main__":
    main()
