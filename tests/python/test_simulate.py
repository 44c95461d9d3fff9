"""quadtune.simulate gives what `quadtune simulate` writes, value for value."""

import csv
import json

import numpy as np
import pytest

import quadtune
from conftest import ROOT, SHORT, SHORT_SET

CONFIGS = ["configs/roac_setpoint.yaml", "configs/gac_setpoint.yaml", "configs/gac_published.yaml",
           "configs/pd_so3_setpoint.yaml"]


def without_wall(metrics):
    return {k: v for k, v in metrics.items() if "wall" not in k}


@pytest.mark.parametrize("config", CONFIGS)
def test_simulate_matches_the_cli_files(config, cli):
    out = cli("simulate", ROOT / config, *SHORT_SET)
    sim = quadtune.simulate(quadtune.load_config(ROOT / config, SHORT))

    with open(out / "trajectory.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert sim.columns == rows[0]
    # The CSV holds every double in a form that reads back exactly.
    table = np.array([[float(v) for v in r] for r in rows[1:]])
    for i, name in enumerate(rows[0]):
        np.testing.assert_array_equal(sim.trajectory[name], table[:, i], err_msg=name)

    with open(out / "metrics.json") as f:
        metrics = json.load(f)
    assert list(sim.metrics) == list(metrics)
    assert without_wall(sim.metrics) == without_wall(metrics)
    assert sim.resolved_yaml == (out / "config.resolved.yaml").read_text()


def test_record_every_thins_the_trajectory_not_the_metrics():
    cfg = quadtune.load_config(ROOT / CONFIGS[0], {**SHORT, "simulation.record_every": 1})
    thin = quadtune.load_config(ROOT / CONFIGS[0], {**SHORT, "simulation.record_every": 10})
    a, b = quadtune.simulate(cfg), quadtune.simulate(thin)
    np.testing.assert_array_equal(a.trajectory["z"][::10], b.trajectory["z"])
    assert len(a.trajectory["z"]) == 10 * (len(b.trajectory["z"]) - 1) + 1
    assert a.metrics["J"] == b.metrics["J"]


def test_to_yaml_is_the_resolved_config_and_reloads_to_the_same_run(tmp_path):
    cfg = quadtune.load_config(ROOT / CONFIGS[1], SHORT)
    path = tmp_path / "resolved.yaml"
    path.write_text(cfg.to_yaml())
    again = quadtune.load_config(path)
    assert again.to_yaml().replace(str(path), "") == cfg.to_yaml().replace(str(path), "")
    np.testing.assert_array_equal(quadtune.simulate(again).trajectory["phi"],
                                  quadtune.simulate(cfg).trajectory["phi"])


def test_with_gains_changes_the_run_as_the_yaml_would(tmp_path):
    base = quadtune.load_config(ROOT / CONFIGS[1], SHORT)
    assert base.controller == "gac"
    tuned = base.with_gains(k_R=base.gains["k_R"] * 2)
    assert tuned.gains["k_R"] == 2 * base.gains["k_R"]
    assert base.gains["k_R"] != tuned.gains["k_R"]  # the original is unchanged
    via_yaml = quadtune.load_config(ROOT / CONFIGS[1],
                                    {**SHORT, "controller.gac.k_R": tuned.gains["k_R"]})
    np.testing.assert_array_equal(quadtune.simulate(tuned).trajectory["phi"],
                                  quadtune.simulate(via_yaml).trajectory["phi"])
    assert "# with_gains: k_R" in tuned.to_yaml()


def test_to_pandas_when_pandas_is_there():
    pandas = pytest.importorskip("pandas")
    sim = quadtune.simulate(quadtune.load_config(ROOT / CONFIGS[0], SHORT))
    df = sim.to_pandas()
    assert isinstance(df, pandas.DataFrame)
    assert list(df.columns) == sim.columns
