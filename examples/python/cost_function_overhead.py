#!/usr/bin/env python3
"""How much of a CostFunction call is Python: the call's wall time against
the seconds it spent in the engine with the GIL released
(CostFunction.last_call_seconds), over repeated calls on 32 candidates.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/cost_function_overhead.py
"""

import _interpreter

_interpreter.ensure()

import pathlib
import time

import numpy as np

import quadtune

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main(candidates=32, repeats=20):
    cost = quadtune.CostFunction(quadtune.load_config(ROOT / "configs/roac_setpoint.yaml"))
    rng = np.random.default_rng(1)
    X = 10 ** rng.uniform(np.log10(cost.lower), np.log10(cost.upper), (candidates, cost.dimension))
    cost(X)  # warm-up
    wall = engine = 0.0
    for _ in range(repeats):
        start = time.perf_counter()
        cost(X)
        wall += time.perf_counter() - start
        engine += cost.last_call_seconds
    overhead = wall - engine
    print(f"{candidates} candidates x {repeats} calls, lanes {cost.lanes}, threads {cost.threads}, "
          f"{quadtune._quadtune.instruction_set}")
    print(f"per call: wall {wall / repeats * 1e3:.3f} ms, engine {engine / repeats * 1e3:.3f} ms, "
          f"Python {overhead / repeats * 1e6:.1f} us = {100 * overhead / wall:.3f} % of the call")


if __name__ == "__main__":
    main()
