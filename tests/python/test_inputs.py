"""What the module makes of the values it is given: overrides as Python
values (never YAML text), what an objective returns, non-finite gains, the
meaning of threads, and a Config as one snapshot of its file."""

import os

import numpy as np
import pytest

import quadtune
from conftest import ROOT

ROAC = ROOT / "configs/roac_setpoint.yaml"
SHORT = {"simulation.horizon": 0.5, "tuning.pso.swarm_size": 4}


# Overrides ----------------------------------------------------------------

def test_a_string_override_is_the_string_itself():
    # YAML would read '#' as a comment, a NUL as the end, ':' as a map.
    for text in ["a # b", "nlopt:", "[1, 2]", "{x: 1}", "  padded  ", "'quoted'", "null"]:
        assert quadtune.load_config(ROAC, {"name": text}).scenario == text
    with pytest.raises(quadtune.ConfigError,
                       match=r"overrides\['name'\]: a NUL character at offset 1"):
        quadtune.load_config(ROAC, {"name": "a\x00b"})
    with pytest.raises(quadtune.ConfigError, match=r"overrides\['name'\]: the string is not UTF-8"):
        quadtune.load_config(ROAC, {"name": "\ud800"})


def test_a_string_is_not_parsed_into_a_list_or_a_number():
    with pytest.raises(quadtune.ConfigError, match="tuning.requirements"):
        quadtune.load_config(ROOT / "configs/baseline_tune.yaml",
                             {"tuning.requirements": "[{metric: overshoot_pct.z, max: 5}]"})
    # A number's text is read as the number it spells, as a config's is.
    assert "horizon: 0.5" in quadtune.load_config(ROAC, {"simulation.horizon": "0.5"}).to_yaml()
    with pytest.raises(quadtune.ConfigError, match="simulation.horizon = 0.5 # s"):
        quadtune.load_config(ROAC, {"simulation.horizon": "0.5 # s"})


def test_numpy_scalars_are_numbers_like_pythons():
    plain = quadtune.load_config(ROAC, {"tuning.max_evaluations": 600, "simulation.horizon": 0.5,
                                        "controller.roac.adapt_disturbance": False,
                                        "initial.euler_deg": [5.0, 5, 0.0]}).to_yaml()
    for numpy_values in [
        {"tuning.max_evaluations": np.int64(600), "simulation.horizon": np.float64(0.5),
         "controller.roac.adapt_disturbance": np.bool_(False),
         "initial.euler_deg": [np.float32(5.0), np.int32(5), np.float64(0.0)]},
        {"tuning.max_evaluations": np.uint16(600), "simulation.horizon": np.float32(0.5),
         "controller.roac.adapt_disturbance": False,
         "initial.euler_deg": np.array([5.0, 5.0, 0.0])},
    ]:
        assert quadtune.load_config(ROAC, numpy_values).to_yaml() == plain


def test_an_override_of_another_type_is_named():
    for value, name in [(None, "NoneType"), (object(), "object"), (1j, "complex")]:
        with pytest.raises(quadtune.ConfigError,
                           match=rf"overrides\['name'\]: expected a number, bool, string or "
                                 rf"list, got {name}"):
            quadtune.load_config(ROAC, {"name": value})
    with pytest.raises(quadtune.ConfigError, match=r"overrides\['initial.euler_deg'\]\[1\]: "
                                                   "expected a number"):
        quadtune.load_config(ROAC, {"initial.euler_deg": [1.0, None, 2.0]})
    with pytest.raises(quadtune.ConfigError, match="2-d numpy array"):
        quadtune.load_config(ROAC, {"initial.euler_deg": np.zeros((1, 3))})


def test_an_optimizer_name_is_a_name_not_yaml_and_an_empty_one_is_refused():
    cfg = quadtune.load_config(ROAC, SHORT)
    for name in ["", "nlopt:", "pso # random"]:
        with pytest.raises(quadtune.ConfigError,
                           match=r"tuning.optimizer = .*must be one of: pso, cmaes, random, ipopt"):
            quadtune.tune(cfg, optimizer=name, max_evaluations=8, progress=False)
        with pytest.raises(quadtune.ConfigError, match=r"tuning.optimizer = .*must be one of"):
            quadtune.CostFunction(cfg, optimizer=name)


def test_config_overrides_are_shown_as_key_value_texts():
    cfg = quadtune.load_config(ROAC, {"name": "a # b", "initial.euler_deg": [1, 2.5, 0]})
    assert cfg.overrides == ["name=a # b", "initial.euler_deg=[1, 2.5, 0]"]


# What an objective returns ------------------------------------------------

def test_an_unbatched_objective_must_return_a_number():
    bounds = [(-1.0, 1.0)] * 2
    for returned, shown in [(None, "None"), ("1.0", "a str"), ([1.0], "a list"),
                            (np.ones(1), r"an array of shape \(1,\)")]:
        with pytest.raises(TypeError, match=rf"minimize: fun\(x\) returned {shown}; expected a "
                                            r"number \(batched=False"):
            quadtune.minimize(lambda x, r=returned: r, bounds, max_evaluations=8, swarm_size=4,
                              batched=False)
    # numpy's numbers and 0-d arrays are numbers.
    for kind in [np.float64, np.float32, np.int64, lambda v: np.array(v)]:
        r = quadtune.minimize(lambda x, k=kind: k(float((x ** 2).sum())), bounds,
                              max_evaluations=8, swarm_size=4, batched=False)
        assert r.evaluations == 8


def test_a_batched_objective_is_told_the_shape_it_returned_and_the_one_expected():
    bounds = [(-1.0, 1.0)] * 2
    with pytest.raises(ValueError, match=r"fun returned an array of shape \(4, 1\) for a batch "
                                         r"of 4 points; expected n costs, an array of shape \(4,\)"):
        quadtune.minimize(lambda X: (X ** 2).sum(axis=1, keepdims=True), bounds,
                          max_evaluations=8, swarm_size=4)
    with pytest.raises(ValueError, match=r"shape \(3,\) for a batch of 4 points"):
        quadtune.minimize(lambda X: np.zeros(3), bounds, max_evaluations=8, swarm_size=4)
    with pytest.raises(TypeError, match="fun returned None for a batch of 4 points"):
        quadtune.minimize(lambda X: None, bounds, max_evaluations=8, swarm_size=4)
    with pytest.raises(TypeError, match="fun returned a str for a batch"):
        quadtune.minimize(lambda X: "0", bounds, max_evaluations=8, swarm_size=4)


# Non-finite gains -----------------------------------------------------------

def test_with_gains_refuses_inf_as_it_refuses_nan():
    cfg = quadtune.load_config(ROAC)
    for value in [float("inf"), float("-inf"), float("nan")]:
        with pytest.raises(quadtune.ConfigError, match=r"with_gains: Lambda_phi = -?(inf|nan): "
                                                       "must be finite"):
            cfg.with_gains(Lambda_phi=value)


def test_a_diverged_candidate_costs_the_finite_divergence_charge():
    cfg = quadtune.load_config(ROAC, {"simulation.horizon": 0.5})
    cost = quadtune.CostFunction(cfg, threads=1)
    J = cost(np.array([[1e300, 1.0, 1.0]]))[0]  # diverges at once
    # core/cost.h: kDivergedCostBase * (1 + (T - t_div) / T), kDivergedCostBase = 2e6.
    assert np.isfinite(J) and 2e6 <= J <= 4e6


# threads: 0 ------------------------------------------------------------------

def expected_all_threads():
    return min(os.cpu_count() or 1, 1024)


def test_threads_zero_is_every_hardware_thread_everywhere(tmp_path):
    cfg = quadtune.load_config(ROAC, SHORT)
    assert quadtune.CostFunction(cfg, threads=0).threads == expected_all_threads()
    # The config's tuning.threads: 0 (its default) means the same.
    assert quadtune.CostFunction(cfg).threads == expected_all_threads()
    assert quadtune.CostFunction(cfg, threads=2).threads == 2
    res = quadtune.tune(cfg, max_evaluations=8, threads=0, progress=False)
    assert res.result["threads"] == expected_all_threads()
    assert quadtune.evaluate(cfg, samples=1, threads=0)["samples"] == 1
    with pytest.raises(quadtune.ConfigError, match=r"tuning.threads = -1: must be >= 0"):
        quadtune.tune(cfg, max_evaluations=8, threads=-1, progress=False)


# One config, one snapshot -------------------------------------------------

def test_a_config_is_a_snapshot_of_its_file(tmp_path):
    path = tmp_path / "c.yaml"
    original = f"extends: {ROAC}\nsimulation:\n  horizon: 0.5\ntuning:\n  pso:\n    swarm_size: 4\n"
    path.write_text(original)
    cfg = quadtune.load_config(path)
    twin = tmp_path / "twin.yaml"
    twin.write_text(original)
    X = np.array([[5.0, 2.0, 1.5]])
    before = quadtune.CostFunction(cfg, threads=1)(X)
    # The file changes after load_config: the Config does not.
    path.write_text(original.replace("horizon: 0.5", "horizon: 0.25"))
    assert quadtune.simulate(cfg).trajectory["t"][-1] == pytest.approx(0.5)
    np.testing.assert_array_equal(quadtune.CostFunction(cfg, threads=1)(X), before)
    tuned = quadtune.tune(cfg, seed=1, max_evaluations=8, threads=1, progress=False)
    same = quadtune.tune(quadtune.load_config(twin), seed=1, max_evaluations=8, threads=1,
                         progress=False)
    assert tuned.result["config_sha256"] == same.result["config_sha256"]
    assert tuned.J == same.J
    # Loaded again, it reads the edit.
    assert quadtune.simulate(quadtune.load_config(path)).trajectory["t"][-1] == pytest.approx(0.25)


# Whole-number arguments ---------------------------------------------------

def test_whole_number_arguments_are_checked_not_truncated_or_left_to_pybind11():
    # Each used to reach pybind11 ("incompatible function arguments") or
    # int() (samples=2.5 ran 2 samples).
    cfg = quadtune.load_config(ROAC, SHORT)
    with pytest.raises(ValueError, match=r"seed=-1: must be in \[0, 9223372036854775807\]"):
        quadtune.tune(cfg, seed=-1, max_evaluations=8)
    with pytest.raises(ValueError, match=r"seed=18446744073709551616: must be in"):
        quadtune.tune(cfg, seed=2**64, max_evaluations=8)
    with pytest.raises(TypeError, match=r"max_evaluations=8.5: expected a whole number, got float"):
        quadtune.tune(cfg, max_evaluations=8.5)
    with pytest.raises(TypeError, match=r"samples=2.5: expected a whole number, got float"):
        quadtune.evaluate(cfg, samples=2.5)
    with pytest.raises(TypeError, match=r"threads=True: expected a whole number, got bool"):
        quadtune.CostFunction(cfg, threads=True)
    with pytest.raises(ValueError, match=r"seed=-3: must be in \[0, 18446744073709551615\]"):
        quadtune.minimize(lambda x: (x**2).sum(1), [(-1, 1)] * 2, seed=-3, max_evaluations=40)
    with pytest.raises(TypeError, match=r"swarm_size='8': expected a whole number, got str"):
        quadtune.minimize(lambda x: (x**2).sum(1), [(-1, 1)] * 2, swarm_size="8",
                          max_evaluations=40)
    # numpy integers are whole numbers; the seed's whole range is usable.
    r = quadtune.minimize(lambda x: (x**2).sum(1), [(-1, 1)] * 2, seed=np.uint64(2**64 - 1),
                          max_evaluations=np.int64(40), swarm_size=np.int32(8))
    assert r.evaluations == 40
