#!/usr/bin/env python3
"""The main job from Python: tune ROAC's Lambda, Gamma1 and K_D on the
thesis's set-point case (configs/roac_setpoint.yaml, Table 4.2) with PSO,
then plot the tuned response against the thesis's gains.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/tune_roac.py [--out DIR]

Writes DIR/tuned_vs_thesis.png (with matplotlib; without it, the two
trajectories as CSV) and prints the gains and costs.
"""

import _interpreter

_interpreter.ensure()

import argparse
import pathlib

import quadtune

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=str(ROOT / "configs/roac_setpoint.yaml"))
    parser.add_argument("--out", default="results_python")
    parser.add_argument("--seed", type=int, default=None, help="default: the config's")
    parser.add_argument("--max-evaluations", type=int, default=None, help="default: the config's")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    config = quadtune.load_config(args.config)
    thesis = quadtune.simulate(config)  # the config's gains are Table 4.2's best
    result = quadtune.tune(config, seed=args.seed, max_evaluations=args.max_evaluations)
    tuned = quadtune.simulate(config.with_gains(**result.gains))

    print(f"{'gain':8} {'thesis':>10} {'tuned':>10}")
    for name, value in result.gains.items():
        print(f"{name:8} {config.gains[name]:10.4g} {value:10.4g}")
    print(f"J: thesis {thesis.metrics['J']:.6g}, tuned {tuned.metrics['J']:.6g} "
          f"({result.status}, {result.evaluations} evaluations)")
    # The tuned run's J is the optimiser's best: the same simulation.
    assert tuned.metrics["J"] == result.J

    outputs = [("z", "z [m]", 1.0), ("phi", "phi [deg]", 57.29577951308232),
               ("theta", "theta [deg]", 57.29577951308232), ("psi", "psi [deg]", 57.29577951308232)]
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        for label, sim in (("thesis", thesis), ("tuned", tuned)):
            path = out / f"{label}_trajectory.csv"
            cols = ["t"] + [o[0] for o in outputs]
            with open(path, "w") as f:
                f.write(",".join(cols) + "\n")
                for row in zip(*(sim.trajectory[c] for c in cols)):
                    f.write(",".join(repr(float(v)) for v in row) + "\n")
        print(f"matplotlib is not installed: trajectories in {out}/")
        return
    fig, axes = plt.subplots(len(outputs), 1, sharex=True, figsize=(7, 8))
    for ax, (name, label, scale) in zip(axes, outputs):
        for sim, style, who in ((thesis, "--", "thesis gains"), (tuned, "-", "tuned")):
            ax.plot(sim.trajectory["t"], sim.trajectory[name] * scale, style, label=who)
        ax.plot(tuned.trajectory["t"], tuned.trajectory[name + "_ref"] * scale, ":", color="grey",
                label="reference")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="lower right")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"roac_setpoint: J {thesis.metrics['J']:.4g} (thesis) -> {tuned.metrics['J']:.4g}")
    fig.tight_layout()
    path = out / "tuned_vs_thesis.png"
    fig.savefig(path, dpi=120)
    print(f"plot: {path}")


if __name__ == "__main__":
    main()
