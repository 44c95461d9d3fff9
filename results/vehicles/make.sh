#!/bin/bash
# Regenerates results/vehicles/: every tuning, every simulation and every
# figure of README.md, with the quadtune commands below (run from the
# repository root with the Release build; about a minute on one core).
#
#   results/vehicles/make.sh            # QUADTUNE=path/to/quadtune to use another build
#
# Each tuning writes results/vehicles/<run>/ (result.json, gains.csv,
# gains.md, history.csv, config.resolved.yaml); each simulation of its tuned
# gains writes <run>/<flight>/ (metrics.json, config.resolved.yaml,
# summary.txt: the command's own report, hover linearisation included) and
# its step plots, <run>/<flight>/plots/*.png (`quadtune plot`). The
# trajectory.csv each plot is drawn from is deleted once plotted, to keep the
# folder small (this script writes it again). Tunings run on one thread (the numbers are the same on any).
set -euo pipefail
Q=${QUADTUNE:-build/quadtune}
V=results/vehicles

# The cost references a run was normalised by, as a --set value: flights of
# other gains on that run's scenario are then on the same scale.
refs() {
  /usr/bin/python3 -c 'import json, sys
r = json.load(open(sys.argv[1]))["cost_references"]
print("cost.references={sivcl: %r, sst: %r, slrs: %r}" % (r["sivcl"], r["sst"], r["slrs"]))' "$1"
}

tune() {  # tune RUN CONFIG [--set ...]
  local run=$1 config=$2
  shift 2
  "$Q" tune "$config" --threads 1 --quiet --out "$V/$run" --force "$@" > /dev/null
}

fly() {  # fly RUN FLIGHT CONFIG [--set ...]: RUN's tuned gains on CONFIG
  local run=$1 flight=$2 config=$3
  shift 3
  local dir="$V/$run/$flight"
  # shellcheck disable=SC2046  # one word per --set line of tuned_gains.py
  "$Q" simulate "$config" $("$V/tuned_gains.py" "$V/$run/result.json") "$@" --out "$dir" \
    --force > "$dir.txt"
  mv "$dir.txt" "$dir/summary.txt"
  "$Q" plot "$dir" > /dev/null
  rm "$dir/trajectory.csv"
}

# ROAC on each preset's set-point case. Every flight states the cost
# references of the tuning it is compared with: `cost.references: auto`
# would normalise at the start gains, which the flight's --set replaces.
tune thesis_roac configs/thesis_tune.yaml
fly thesis_roac step configs/thesis_tune.yaml --set "$(refs $V/thesis_roac/result.json)"
tune hummingbird_roac configs/hummingbird_tune.yaml
fly hummingbird_roac step configs/hummingbird_tune.yaml \
  --set "$(refs $V/hummingbird_roac/result.json)"
tune crazyflie_roac configs/crazyflie_tune.yaml
CF_REFS=$(refs $V/crazyflie_roac/result.json)
fly crazyflie_roac step configs/crazyflie_tune.yaml --set "$CF_REFS"
# The same 30 s long: does the hover reached stay put?
fly crazyflie_roac hold30 configs/crazyflie_tune.yaml --set "$CF_REFS" \
  --set simulation.horizon=30

# Tuned with an ideal motor (everything else as crazyflie_roac, its cost
# references included), then flown with the measured 72 ms lag.
tune crazyflie_roac_ideal configs/crazyflie_tune.yaml --set vehicle.motor_time_constant=0 \
  --set "$CF_REFS"
fly crazyflie_roac_ideal step configs/crazyflie_tune.yaml --set vehicle.motor_time_constant=0 \
  --set "$CF_REFS"
fly crazyflie_roac_ideal lag configs/crazyflie_tune.yaml --set "$CF_REFS"

# configs/nano_tune.yaml's gains (the '+' frame, ideal motor, no drag, the
# thesis's NDO at -10, -15 rad/s) flown on the real vehicle with that NDO.
tune nano_roac configs/nano_tune.yaml
fly nano_roac lag configs/crazyflie_tune.yaml --set "controller.roac.observer.poles=[-10.0,-15.0]" \
  --set "$CF_REFS"

# GAC on the Crazyflie, and its ideal-motor counterpart flown with the lag.
tune crazyflie_gac configs/crazyflie_gac_tune.yaml
GAC_REFS=$(refs $V/crazyflie_gac/result.json)
fly crazyflie_gac step configs/crazyflie_gac_tune.yaml --set "$GAC_REFS"
tune crazyflie_gac_ideal configs/crazyflie_gac_tune.yaml --set vehicle.motor_time_constant=0 \
  --set "$GAC_REFS"
fly crazyflie_gac_ideal step configs/crazyflie_gac_tune.yaml --set vehicle.motor_time_constant=0 \
  --set "$GAC_REFS"
fly crazyflie_gac_ideal lag configs/crazyflie_gac_tune.yaml --set "$GAC_REFS"
