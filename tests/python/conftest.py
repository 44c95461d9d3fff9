"""Shared fixtures of the Python suite: the repository, the CLI binary built
beside the module, and a runner for it. ctest (python/CMakeLists.txt) sets
QUADTUNE_SOURCE_DIR and QUADTUNE_BINARY and puts build/python on PYTHONPATH."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(os.environ.get("QUADTUNE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY = pathlib.Path(os.environ.get("QUADTUNE_BINARY", ROOT / "build" / "quadtune"))

# Short runs: the identities hold at any horizon and budget.
SHORT = {"simulation.horizon": 2.0}
SHORT_SET = ["--set", "simulation.horizon=2.0"]


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def cli(tmp_path):
    """Runs `quadtune ARGS... --out DIR` and returns DIR."""

    def run(*args, out="out"):
        out_dir = tmp_path / out
        subprocess.run([str(BINARY), *map(str, args), "--out", str(out_dir), "--quiet"]
                       if args[0] == "tune" else
                       [str(BINARY), *map(str, args), "--out", str(out_dir)],
                       check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
        return out_dir

    return run
