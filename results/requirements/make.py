#!/usr/bin/python3
"""What a damping requirement costs: results/requirements/.

Tunes each setup with no requirement, with the issue's hover.min_damping >= 0.3
and with a stricter >= 0.7, over 5 seeds at the same budget, then simulates
every tuned gain set and writes

  runs.csv        one row per (setup, requirement, seed): J, its terms, min
                  damping at hover, overshoot per output, feasibility, gains
  table.md        per setup and requirement: medians over the seeds, and the
                  gains of the seed with the lowest feasible J
  steps_<setup>.png  the step responses of those best gains, overlaid

Run from the repository root with the Python module built (it is part of the
Release build):

  PYTHONPATH=build/python /usr/bin/python3 results/requirements/make.py

It takes about 10 minutes on 2 cores. Numbers are the engine's: the same on
any thread count.
"""

import csv
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import quadtune  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SEEDS = [1, 2, 3, 4, 5]
BUDGET = 3000  # evaluations: 30 particles x 100 generations, as Table 4.2's runs

# The experiment: the thesis's tuning config (scalar Lambda, Gamma1,
# K_D, raw units) with the 27 g vehicle's values and the disturbances off.
NANO_ON_THESIS_LAYOUT = {
    "vehicle.mass": 0.027, "vehicle.Ixx": 1.395e-5, "vehicle.Iyy": 1.436e-5,
    "vehicle.Izz": 2.173e-5, "vehicle.Jr": 0.0, "vehicle.arm_length": 0.046,
    "vehicle.thrust_coeff": 2.88e-8, "vehicle.drag_coeff": 7.24e-10, "vehicle.w_max": 2500.0,
    "disturbance.d1.sinusoids": [], "disturbance.d2.sinusoids": [],
    "disturbance.d3.sinusoids": [], "disturbance.d4.sinusoids": [],
}

SETUPS = [
    ("thesis", "thesis vehicle (configs/roac_setpoint.yaml, raw units)",
     "configs/roac_setpoint.yaml", {}),
    ("nano", "nano vehicle (configs/nano_setpoint.yaml: K_D per channel, references: auto)",
     "configs/nano_setpoint.yaml", {}),
    ("nano_thesis_layout",
     "nano vehicle on the thesis's layout (roac_setpoint.yaml with the nano's values: "
     "scalar K_D, raw units; the issue's experiment)",
     "configs/roac_setpoint.yaml", NANO_ON_THESIS_LAYOUT),
]

LEVELS = [("none", None), ("damping>=0.3", 0.3), ("damping>=0.7", 0.7)]
OUTPUTS = ["z", "phi", "theta", "psi"]


def g3(x):
    """Three significant digits; 0 for rounding noise (an overshoot of 1e-14 %)."""
    return f"{x:.3g}" if abs(x) >= 1e-9 else "0"


def run(path, overrides, limit, seed):
    o = dict(overrides)
    o["tuning.max_evaluations"] = BUDGET
    if limit is not None:
        o["tuning.requirements"] = [{"metric": "hover.min_damping", "min": limit}]
    cfg = quadtune.load_config(path, overrides=o)
    res = quadtune.tune(cfg, seed=seed, progress=False)
    sim = quadtune.simulate(cfg.with_gains(**res.gains))
    return res, sim


def main():
    rows, best = [], {}
    for key, _, path, overrides in SETUPS:
        for level, limit in LEVELS:
            for seed in SEEDS:
                res, sim = run(os.path.join(os.getcwd(), path), overrides, limit, seed)
                r = res.result
                row = {
                    "setup": key, "requirement": level, "seed": seed,
                    "feasible": res.feasible, "J": res.J,
                    "SIVCL": res.terms["SIVCL"], "SST": res.terms["SST"],
                    "SLRS": res.terms["SLRS"],
                    "min_damping": r["linearization"]["min_damping"],
                }
                for out in OUTPUTS:
                    row["overshoot_pct_" + out] = sim.metrics["overshoot_pct"][out]
                for name, value in res.gains.items():
                    row["gain_" + name] = value
                rows.append(row)
                k = (key, level)
                if res.feasible and (k not in best or res.J < best[k][0]["J"]):
                    best[k] = (row, sim)
                print(f"{key:20s} {level:13s} seed {seed}: J {res.J:.6g}, "
                      f"min damping {row['min_damping']:.3f}, feasible {res.feasible}",
                      flush=True)

    fields = []
    for row in rows:
        fields += [f for f in row if f not in fields]
    with open(os.path.join(HERE, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)

    md = ["# Tuning with and without a damping requirement", "",
          f"PSO, {BUDGET} evaluations, seeds {SEEDS[0]}-{SEEDS[-1]}; medians over the seeds "
          "(the runs are in runs.csv). `min damping` is the least damping of the closed loop "
          "linearised at hover (result.json's linearization.min_damping); overshoot in %.", ""]
    for key, title, _, _ in SETUPS:
        md += [f"## {title}", "",
               "| requirement | feasible | J | SIVCL | SST | SLRS | min damping | overshoot z | "
               "overshoot phi | J vs none |", "|---|---|---|---|---|---|---|---|---|---|"]
        base = None
        for level, _ in LEVELS:
            sel = [r for r in rows if r["setup"] == key and r["requirement"] == level]
            med = {c: statistics.median(r[c] for r in sel)
                   for c in ["J", "SIVCL", "SST", "SLRS", "min_damping", "overshoot_pct_z",
                             "overshoot_pct_phi"]}
            base = med["J"] if base is None else base
            md.append(f"| {level} | {sum(r['feasible'] for r in sel)}/{len(sel)} | "
                      f"{med['J']:.4g} | {med['SIVCL']:.4g} | {med['SST']:.4g} | "
                      f"{med['SLRS']:.4g} | {med['min_damping']:.3f} | "
                      f"{g3(med['overshoot_pct_z'])} | {g3(med['overshoot_pct_phi'])} | "
                      f"{100.0 * (med['J'] / base - 1.0):+.1f} % |")
        md += ["", "Gains of the best feasible seed:", ""]
        names = [f[5:] for f in fields if f.startswith("gain_")
                 and any(r["setup"] == key and f in r for r in rows)]
        md += ["| requirement | seed | J | " + " | ".join(names) + " |",
               "|---|---|---|" + "---|" * len(names)]
        for level, _ in LEVELS:
            if (key, level) in best:
                r = best[(key, level)][0]
                md.append(f"| {level} | {r['seed']} | {r['J']:.5g} | " +
                          " | ".join(f"{r['gain_' + n]:.4g}" for n in names) + " |")
        md.append("")

        fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
        for level, _ in LEVELS:
            if (key, level) not in best:
                continue
            row, sim = best[(key, level)]
            t = sim.trajectory["t"]
            for ax, out in zip(axes.flat, OUTPUTS):
                scale = 1.0 if out == "z" else 180.0 / 3.141592653589793
                ax.plot(t, sim.trajectory[out] * scale,
                        label=f"{level} (J {row['J']:.4g}, min damping {row['min_damping']:.2f})")
        for ax, out in zip(axes.flat, OUTPUTS):
            ax.set_ylabel(out + (" (m)" if out == "z" else " (deg)"))
            ax.grid(True, alpha=0.3)
        for ax in axes[1]:
            ax.set_xlabel("t (s)")
        axes[0][0].legend(fontsize=8)
        fig.suptitle(title, fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(HERE, f"steps_{key}.png"), dpi=110)
        plt.close(fig)
        md += [f"![step responses](steps_{key}.png)", ""]

    with open(os.path.join(HERE, "table.md"), "w") as f:
        f.write("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
