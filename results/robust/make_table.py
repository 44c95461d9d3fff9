#!/usr/bin/python3
"""results/robust: the nominal and the robust optimum side by side.

Reads the two tunings and their held-out evaluations (the commands in
results/robust/README.md), scores both gain sets on the nominal case
(configs/roac_setpoint.yaml, one plant) through quadtune's own CostFunction
(the cost `tune` minimises, bit for bit): J, J at the gains as printed
(6 significant digits) and the worst J over the 2^3 corners of +-1 %, and
writes table.md, table.json and heldout_ecdf.png.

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
NOMINAL_CONFIG = os.path.join(ROOT, "configs", "roac_setpoint.yaml")
RUNS = [("nominal", "configs/roac_setpoint.yaml"), ("robust", "configs/roac_setpoint_robust.yaml")]


def read_json(*parts):
    with open(os.path.join(HERE, *parts)) as f:
        return json.load(f)


def heldout(name, suffix):
    ev = read_json(f"{name}_heldout{suffix}", "evaluate.json")
    with open(os.path.join(HERE, f"{name}_heldout{suffix}", "evaluate.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r.get("mode", "continuous") == "continuous"]
    costs = [float(r["J"]) for r in rows]
    return ev["continuous"], costs


def main():
    cost = quadtune.CostFunction(quadtune.load_config(NOMINAL_CONFIG), threads=0)
    names = cost.names
    table = []
    curves = {}
    for name, config in RUNS:
        result = read_json(name, "result.json")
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
            "evaluations": result["evaluations"] if "evaluations" in result else None,
            "wall_time_s": result.get("wall_time_s"),
        }
        for suffix, label in (("", "heldout"), ("_gt", "heldout_gain_error")):
            summary, costs = heldout(name, suffix)
            row[label] = {"mean_J": summary["mean_J"], "worst_J": summary["worst_J"],
                          "cvar_J": summary["cvar_J"], "diverged": summary["diverged"]}
            curves[(name, label)] = np.sort(costs)
        table.append(row)
    with open(os.path.join(HERE, "table.json"), "w") as f:
        json.dump(table, f, indent=2)
        f.write("\n")
    lines = ["| | " + " | ".join(r["tuning"] for r in table) + " |",
             "|---|" + "---|" * len(table)]

    def add(label, get, digits=5):
        lines.append(f"| {label} | " + " | ".join(f"{get(r):.{digits}g}" for r in table) + " |")

    for n in names:
        add(n, lambda r, n=n: r["gains"][n], 6)
    add("J tuned (its own objective)", lambda r: r["objective_J"], 6)
    add("nominal J (roac_setpoint, one plant)", lambda r: r["nominal_J"], 6)
    add("nominal J at the printed gains", lambda r: r["nominal_J_printed"], 6)
    add("nominal worst J at +-1 % (8 corners)", lambda r: r["nominal_worst_J_1pct"], 6)
    for label, title in (("heldout", "100 held-out plants"),
                         ("heldout_gain_error", "100 held-out plants, gains +-1 % uniform")):
        add(f"{title}: mean J", lambda r, l=label: r[l]["mean_J"])
        add(f"{title}: worst J", lambda r, l=label: r[l]["worst_J"])
        add(f"{title}: CVaR(0.8)", lambda r, l=label: r[l]["cvar_J"])
    with open(os.path.join(HERE, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    styles = {"nominal": "tab:red", "robust": "tab:blue"}
    for (name, label), c in curves.items():
        y = np.arange(1, len(c) + 1) / len(c)
        ax.step(c, y, where="post", color=styles[name],
                linestyle="-" if label == "heldout" else "--",
                label=f"{name} optimum, " + ("exact gains" if label == "heldout"
                                               else "gains +-1 %"))
    ax.set_xlabel("J on a held-out plant (roac_setpoint, thesis cost)")
    ax.set_ylabel("fraction of the 100 plants")
    ax.set_title("Held-out J: nominal against robust optimum")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "heldout_ecdf.png"), dpi=120)


if __name__ == "__main__":
    main()
