#!/usr/bin/python3
"""quadtune's CMA-ES against two peers at equal settings; writes results/cmaes_peer/.

    scripts/cmaes_peer.py [--bench build/bench/cmaes_peer] [--seeds 15] [--out results/cmaes_peer]

bench/cmaes_peer (built where libpagmo-dev is installed) runs quadtune's
CMA-ES (classic and active weights) and pagmo2's cmaes and prints every
function's shift, rotation and check values; this script runs the `cmaes`
Python library (python3-cmaes, scripts/packages-bench.txt) on the same
functions, rebuilt in numpy and checked against the bench's values, with
the same lambda, sigma0 (0.3 of the box, in the box normalised to [0, 1]^n
as quadtune does it), first mean (the box centre), bounds and budget, and
writes the table: median and interquartile range of the final best f over
the seeds, and a two-sided sign test over the seed-paired runs.

quadtune (classic weights) is paired with pagmo (classic weights, as
pagmo's cmaes has them); quadtune with active = true with the `cmaes`
library (which uses the tutorial's negative weights).
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np
import cmaes


def of_z(name, z):
    n = len(z)
    if name == "sphere":
        return float(np.sum(z * z))
    if name == "rotated_ellipsoid":
        return float(np.sum(10.0 ** (6.0 * np.arange(n) / (n - 1)) * z * z))
    if name == "rosenbrock":
        return float(np.sum(100.0 * (z[1:] - z[:-1] ** 2) ** 2 + (1.0 - z[:-1]) ** 2))
    if name == "rotated_rastrigin":
        return float(10.0 * n + np.sum(z * z - 10.0 * np.cos(2.0 * np.pi * z)))
    raise ValueError(name)


def make_function(spec):
    shift = np.array(spec["shift"])
    rotation = np.array(spec["rotation"])
    return lambda x: of_z(spec["name"], rotation @ (x - shift))


def run_cmaes_library(spec, f, box, sigma0, seed):
    n, lam, budget = spec["n"], spec["lambda"], spec["budget"]
    lower, width = -box, 2.0 * box
    optimizer = cmaes.CMA(mean=np.full(n, 0.5), sigma=sigma0, bounds=np.array([[0.0, 1.0]] * n),
                          seed=seed, population_size=lam)
    best = math.inf
    for _ in range(budget // lam):
        told = []
        for _ in range(lam):
            u = optimizer.ask()
            value = f(lower + u * width)
            best = min(best, value)
            told.append((u, value))
        optimizer.tell(told)
    return best


def quartiles(values):
    q1, med, q3 = np.percentile(values, [25, 50, 75])
    return med, q1, q3


def sign_test(ours, peer):
    wins = sum(a < b for a, b in zip(ours, peer))
    losses = sum(a > b for a, b in zip(ours, peer))
    m = wins + losses
    if m == 0:
        return wins, losses, 1.0
    k = min(wins, losses)
    p = min(1.0, 2.0 * sum(math.comb(m, i) for i in range(k + 1)) / 2.0**m)
    return wins, losses, p


def cell(values):
    med, q1, q3 = quartiles(values)
    return f"{med:.3g} [{q1:.3g}, {q3:.3g}]"


def verdict(wins, losses, p):
    if p < 0.05:
        return "quadtune better" if wins > losses else "**peer better**"
    return "level"


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default=os.path.join(root, "build", "bench", "cmaes_peer"))
    parser.add_argument("--seeds", type=int, default=15)
    parser.add_argument("--out", default=os.path.join(root, "results", "cmaes_peer"))
    args = parser.parse_args()

    uptime_before = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    data = json.loads(subprocess.run([args.bench, str(args.seeds)], check=True,
                                     capture_output=True, text=True).stdout)
    box, sigma0 = data["box"], data["sigma0"]
    rows = []
    for spec in data["functions"]:
        f = make_function(spec)
        for x, expected in zip(spec["check_points"], spec["check_values"]):
            got = f(np.array(x))
            if not math.isclose(got, expected, rel_tol=1e-12, abs_tol=1e-12):
                sys.exit(f"{spec['name']} n={spec['n']}: numpy f = {got!r}, bench f = {expected!r}")
        spec["cmaes_library"] = [run_cmaes_library(spec, f, box, sigma0, s)
                                 for s in range(1, args.seeds + 1)]
        rows.append(spec)
    uptime_after = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "runs.json"), "w") as out:
        json.dump({"box": box, "sigma0": sigma0, "seeds": args.seeds,
                   "cmaes_library_version": cmaes.__version__, "functions": rows}, out, indent=1)

    lines = [
        "# quadtune's CMA-ES against pagmo2's cmaes and the `cmaes` Python library",
        "",
        "Written by `scripts/cmaes_peer.py` (do not edit by hand). Command:",
        "",
        "```",
        f"scripts/cmaes_peer.py --seeds {args.seeds}   # runs build/bench/cmaes_peer, then the "
        "`cmaes` library",
        "```",
        "",
        f"Equal settings for all: box [-{box:g}, {box:g}]^n, lambda = 4 + floor(3 ln n), "
        f"sigma0 = {sigma0:g} of the box width, first mean at the box centre, budget 500 n "
        "evaluations, no stop criteria (the budget ends every run); the final best f over "
        f"seeds 1..{args.seeds} (f_min = 0). Shifted optimum (uniform in [-3, 3]^n, fixed), "
        "rotations from the QR of a fixed Gaussian matrix (bench/cmaes_peer.cc). Bounds: "
        "quadtune either reflects into the box and updates with the drawn sample "
        "(`boundary: reflect`, the default) or resamples up to 100 times, clips and updates "
        "with the evaluated point (`boundary: resample`); pagmo clips (force_bounds) and "
        "updates with the clipped point; the `cmaes` library resamples then clips. pagmo spends its first "
        "lambda evaluations on the centre (its mean starts at its population's best).",
        "",
        "Cells: median [25th, 75th percentile]. Sign test: seed-paired, two-sided, ties "
        "dropped; W/L = runs where quadtune ended lower / higher than the peer. Medians "
        "near 1e-30 are rounding noise at f_min = 0, whatever the verdict says.",
    ]
    tables = [
        ("Classic weights: quadtune (`active: false`, the default) against pagmo2 2.18 `cmaes` "
         "(classic weights, clipping).", "pagmo2", "pagmo",
         [("reflect", "quadtune"), ("resample", "quadtune_resample")]),
        (f"Active weights: quadtune (`active: true`) against the `cmaes` library "
         f"{cmaes.__version__} (CyberAgent's; the tutorial's negative weights, resampling).",
         "cmaes lib", "cmaes_library",
         [("reflect", "quadtune_active"), ("resample", "quadtune_active_resample")]),
    ]
    for title, peer_name, peer_key, variants in tables:
        lines += ["", title, "",
                  f"| function | n | budget | {peer_name} | quadtune, boundary: reflect | W/L | p | "
                  f"verdict | quadtune, boundary: resample | W/L | p | verdict |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            row = f"| {r['name']} | {r['n']} | {r['budget']} | {cell(r[peer_key])} |"
            for _, key in variants:
                w, l, p = sign_test(r[key], r[peer_key])
                row += f" {cell(r[key])} | {w}/{l} | {p:.2g} | {verdict(w, l, p)} |"
            lines.append(row)
    lines += [
        "",
        "Machine load (`uptime`) before and after:",
        "",
        "```",
        uptime_before,
        uptime_after,
        "```",
        "",
        "Every run's final f: `runs.json`.",
        "",
    ]
    with open(os.path.join(args.out, "README.md"), "w") as out:
        out.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
