#!/usr/bin/env bash
# quadtune under `mpirun -n 2` against one process (docs/scaling.md):
#
#   mpi_test.sh MODE QUADTUNE SOURCE_DIR WORK_DIR [MPIEXEC]
#
#   sweep      tests/data/sweep_tiny.yaml: table.csv, table.md, table.json and
#              every point's files identical but for wall times; then --resume
#              under mpirun after removing two points gives the same table
#   tune       a short PSO tuning: history.csv and gains.csv byte-identical,
#              result.json identical but for wall_time_s
#   rank-dies  rank 1 killed mid-run: mpirun fails (non-zero) within 60 s
#
# Exits 77 (ctest's skip code) when MPI is absent.
set -euo pipefail
mode=$1 qt=$2 src=$3 work=$4 mpiexec=${5:-}
if [[ -z "$mpiexec" ]] || ! command -v "$mpiexec" >/dev/null; then
  echo "skipped: quadtune was built without MPI (QUADTUNE_WITH_MPI off) or mpirun is missing"
  exit 77
fi
# Open MPI refuses to run as root unless told; containers and CI run as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=("$mpiexec" -n 2)
"$mpiexec" --version 2>&1 | grep -q "Open MPI" && mpi=("$mpiexec" --oversubscribe -n 2)
cd "$src"
rm -rf "$work"
mkdir -p "$work"

# Wall times differ between any two runs: blank them before comparing.
strip_csv() { sed -E 's/,[^,]*,([^,]*)$/,WALL,\1/' "$1"; }  # wall_time_s is the next-to-last column
strip_md() { sed -E 's/\| [^|]* \| ([^|]*) \|$/| WALL | \1 |/' "$1"; }
strip_json() { grep -v '"wall_time_s"' "$1"; }
same() {  # same LABEL FILE_A FILE_B (already stripped)
  if ! diff -u "$2" "$3" >"$work/diff.txt"; then
    echo "FAIL: $1 differs between one process and mpirun -n 2:"
    head -40 "$work/diff.txt"
    exit 1
  fi
  echo "ok: $1"
}
compare_sweeps() {  # compare_sweeps DIR_A DIR_B
  same table.csv <(strip_csv "$1/table.csv") <(strip_csv "$2/table.csv")
  same table.md <(strip_md "$1/table.md") <(strip_md "$2/table.md")
  same table.json <(strip_json "$1/table.json") <(strip_json "$2/table.json")
}

case "$mode" in
  sweep)
    "$qt" sweep tests/data/sweep_tiny.yaml --out "$work/one" --quiet >/dev/null
    "${mpi[@]}" "$qt" sweep tests/data/sweep_tiny.yaml --out "$work/two" --quiet >/dev/null
    compare_sweeps "$work/one" "$work/two"
    for p in "$work"/one/points/*; do
      name=$(basename "$p")
      for f in history.csv gains.csv config.resolved.yaml; do
        same "points/$name/$f" "$p/$f" "$work/two/points/$name/$f"
      done
      same "points/$name/result.json" <(strip_json "$p/result.json") <(strip_json "$work/two/points/$name/result.json")
    done
    # --resume under mpirun: the sweep died after two points.
    cp -r "$work/one" "$work/partial"
    rm -rf "$work/partial/points/002" "$work/partial/points/003" "$work/partial"/table.*
    "${mpi[@]}" "$qt" sweep --resume "$work/partial" --quiet >/dev/null
    [[ -f "$work/partial/points/003/result.json" ]] || { echo "FAIL: --resume did not run point 003"; exit 1; }
    # A resumed sweep names its config by absolute path in table.md/json; the
    # rows are what must match.
    same "resumed table.csv" <(strip_csv "$work/one/table.csv") <(strip_csv "$work/partial/table.csv")
    ;;
  tune)
    # Three generations of 4 particles, each generation split over the two
    # ranks; a small swarm keeps the robustness check after the run (32
    # simulations a particle) small.
    args=(tune configs/baseline_tune.yaml --set simulation.horizon=0.5 --max-evals 12 --set tuning.pso.swarm_size=4
          --threads 2 --quiet)
    "$qt" "${args[@]}" --out "$work/one" >/dev/null
    "${mpi[@]}" "$qt" "${args[@]}" --out "$work/two" >/dev/null
    for f in history.csv gains.csv config.resolved.yaml; do same "$f" "$work/one/$f" "$work/two/$f"; done
    same result.json <(strip_json "$work/one/result.json") <(strip_json "$work/two/result.json")
    ;;
  rank-dies)
    # Rank 1 is killed after a second of a tuning far longer than that; the
    # run must end with an error instead of rank 0 waiting for it forever.
    set +e
    timeout 60 "${mpi[@]}" bash -c '
      args=(tune configs/baseline_tune.yaml --max-evals 100000 --threads 1 --quiet --out "$1")
      if [[ "$OMPI_COMM_WORLD_RANK" == 1 ]]; then exec timeout -s KILL 1 "$0" "${args[@]}"; fi
      exec "$0" "${args[@]}"' "$qt" "$work/run" >"$work/log.txt" 2>&1
    rc=$?
    set -e
    if [[ $rc -eq 124 ]]; then echo "FAIL: the run hung after rank 1 died"; cat "$work/log.txt"; exit 1; fi
    if [[ $rc -eq 0 ]]; then echo "FAIL: the run succeeded although rank 1 died"; exit 1; fi
    echo "ok: mpirun failed with status $rc after rank 1 died:"
    grep -v '^\s*$' "$work/log.txt" | head -12
    ;;
  *)
    echo "unknown mode $mode"
    exit 2
    ;;
esac
