#!/usr/bin/python3
"""Prints the `--set` overrides that put a tuning's best gains into its config.

    results/vehicles/tuned_gains.py results/vehicles/<run>/result.json

reads the tuned gains (result.json, "best") and the start values of the
gains it did not tune (config.resolved.yaml beside it), and prints one
`--set key=value` per line (no spaces inside a value; every number in the
shortest form that reads back as the same double), for
`quadtune simulate CONFIG $(results/vehicles/tuned_gains.py RESULT)`. ROAC's per-channel gains
(Lambda_phi, K_D_z, ...) and scalar ones (Lambda, K_D) and GAC's k_R,
k_Omega, c and k_Delta are known; any other name is an error.
"""

import json
import os
import sys

import yaml

AXES = ["z", "phi", "theta", "psi"]
ROAC = {"Lambda": "lambda", "Gamma1": "gamma1", "K_D": "k_d", "Gamma2": "gamma2"}
GAC = ["k_R", "k_Omega", "c", "k_Delta"]


def main(path):
    with open(path) as f:
        gains = json.load(f)["best"]["gains"]
    with open(os.path.join(os.path.dirname(path), "config.resolved.yaml")) as f:
        controller = yaml.safe_load(f)["controller"]
    kind = controller["type"]
    sets = {}
    if kind == "roac":
        roac = controller["roac"]
        for name, value in gains.items():
            matrix, axis = name, ""
            for a in AXES:
                if name.endswith("_" + a):
                    matrix, axis = name[: -len(a) - 1], a
            if matrix not in ROAC:
                sys.exit(f"unknown roac gain {name}")
            key = ROAC[matrix]
            current = sets.get(key, list(roac[key]) if isinstance(roac[key], list) else [roac[key]] * 4)
            if axis:
                current[AXES.index(axis)] = value
            else:
                current = [value] * 4
            sets[key] = current
        for key, values in sets.items():
            print(f"--set controller.roac.{key}=[{','.join(repr(v) for v in values)}]")
    elif kind == "gac":
        for name, value in gains.items():
            if name not in GAC:
                sys.exit(f"unknown gac gain {name}")
            print(f"--set controller.gac.{name}={value!r}")
    else:
        sys.exit(f"controller {kind}: not known here")


if __name__ == "__main__":
    main(sys.argv[1])
