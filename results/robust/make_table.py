#!/usr/bin/python3
"""results/robust: the nominal and the robust optimum side by side.

Reads the two tunings and their held-out evaluations (the commands in
results/robust/README.md), scores both gain sets on the nominal case
(configs/roac_setpoint.yaml, one plant) through quadtune's own CostFunction
(the cost `tune` minimises, bit for bit): J, J at the gains as printed
(6 significant digits) and the worst J over the 2^d corners of +-1 %, and
writes table.md, table.json and heldout_ecdf.png. The same for the
Crazyflie 2.x (configs/crazyflie_tune.yaml against
configs/crazyflie_robust_tune.yaml, files prefixed crazyflie_).

    PYTHONPATH=build/python /usr/bin/python3 results/robust/make_table.py
"""
import csv
import itertools
import json
import os

import numpy as np

import quadtune

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
# (case, prefix of its folders, the nominal config, the two tunings' configs)
CASES = [
    ("thesis vehicle", "", "configs/roac_setpoint.yaml",
     [("nominal", "configs/roac_setpoint.yaml"), ("robust", "configs/roac_setpoint_robust.yaml")]),
    ("Crazyflie 2.x", "crazyflie_", "configs/crazyflie_tune.yaml",
     [("nominal", "configs/crazyflie_tune.yaml"),
      ("robust", "configs/crazyflie_robust_tune.yaml")]),
]


def read_json(*parts):
    with open(os.path.join(HERE, *parts)) as f:
        return json.load(f)


def heldout(name, suffix):
    ev = read_json(f"{name}_heldout{suffix}", "evaluate.json")
    with open(os.path.join(HERE, f"{name}_heldout{suffix}", "evaluate.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r.get("mode", "continuous") == "continuous"]
    costs = [float(r["J"]) for r in rows]
    return ev["continuous"], costs


def case_table(prefix, nominal_config, runs):
    cost = quadtune.CostFunction(quadtune.load_config(os.path.join(ROOT, nominal_config)),
                                 threads=0)
    names = cost.names
    table = []
    curves = {}
    for name, config in runs:
        result = read_json(prefix + name, "result.json")
        gains = np.array([result["best"]["gains"][n] for n in names])
        printed = np.array([float(f"{g:.6g}") for g in gains])
        corners = np.array([gains * (1.0 + 0.01 * np.array(s))
                            for s in itertools.product([-1.0, 1.0], repeat=len(names))])
        J = cost(np.vstack([gains, printed, corners]))
        row = {
            "tuning": name,
            "config": config,
            "gains": {n: float(g) for n, g in zip(names, gains)},
            "objective_J": result["best"]["J"],
            "nominal_J": float(J[0]),
            "nominal_J_printed": float(J[1]),
            "nominal_worst_J_1pct": float(J[2:].max()),
            "nominal_config": nominal_config,
        }
        for suffix, label in (("", "heldout"), ("_gt", "heldout_gain_error")):
            summary, costs = heldout(prefix + name, suffix)
            row[label] = {"mean_J": summary["mean_J"], "worst_J": summary["worst_J"],
                          "cvar_J": summary["cvar_J"], "diverged": summary["diverged"]}
            curves[(name, label)] = np.sort(costs)
        table.append(row)
    return table, curves, names


def markdown(table, names):
    lines = ["| | " + " | ".join(r["tuning"] for r in table) + " |",
             "|---|" + "---|" * len(table)]

    def add(label, get, digits=5):
        lines.append(f"| {label} | " + " | ".join(f"{get(r):.{digits}g}" for r in table) + " |")

    for n in names:
        add(n, lambda r, n=n: r["gains"][n], 6)
    add("J tuned (its own objective)", lambda r: r["objective_J"], 6)
    add("nominal J (the nominal config, one plant)", lambda r: r["nominal_J"], 6)
    add("nominal J at the printed gains", lambda r: r["nominal_J_printed"], 6)
    add(f"nominal worst J at +-1 % ({2 ** len(names)} corners)",
        lambda r: r["nominal_worst_J_1pct"], 6)
    for label, title in (("heldout", "100 held-out plants"),
                         ("heldout_gain_error", "100 held-out plants, gains +-1 % uniform")):
        add(f"{title}: mean J", lambda r, l=label: r[l]["mean_J"])
        add(f"{title}: worst J", lambda r, l=label: r[l]["worst_J"])
        add(f"{title}: CVaR(0.8)", lambda r, l=label: r[l]["cvar_J"])
    return lines


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(CASES), figsize=(13, 4.5))
    everything = {}
    md = []
    for ax, (case, prefix, nominal_config, runs) in zip(axes, CASES):
        table, curves, names = case_table(prefix, nominal_config, runs)
        everything[case] = table
        md += [f"### {case}", ""] + markdown(table, names) + [""]
        plot(ax, curves, case, nominal_config)
    with open(os.path.join(HERE, "table.json"), "w") as f:
        json.dump(everything, f, indent=2)
        f.write("\n")
    with open(os.path.join(HERE, "table.md"), "w") as f:
        f.write("\n".join(md))
    print("\n".join(md))
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "heldout_ecdf.png"), dpi=110)


def plot(ax, curves, case, nominal_config):
    styles = {"nominal": "tab:red", "robust": "tab:blue"}
    for (name, label), c in curves.items():
        y = np.arange(1, len(c) + 1) / len(c)
        ax.step(c, y, where="post", color=styles[name],
                linestyle="-" if label == "heldout" else "--",
                label=f"{name} optimum, " + ("exact gains" if label == "heldout"
                                               else "gains +-1 %"))
    ax.set_xlabel(f"J on a held-out plant ({os.path.basename(nominal_config)})")
    ax.set_ylabel("fraction of the 100 plants")
    ax.set_title(f"{case}: nominal against robust optimum")
    ax.grid(True, alpha=0.3)
    ax.legend()


if __name__ == "__main__":
    main()
