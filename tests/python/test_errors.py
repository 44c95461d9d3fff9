"""Bad input raises a Python exception that says where and why, never a crash."""

import os
import signal
import threading

import pytest

import quadtune
from conftest import ROOT


def test_a_bad_value_in_a_file_names_file_line_key_and_rule(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(f"extends: {ROOT / 'configs/roac_setpoint.yaml'}\n"
                    "simulation:\n  time_step: -0.001\n")
    with pytest.raises(quadtune.ConfigError) as e:
        quadtune.load_config(path)
    err = e.value
    assert err.file == str(path)
    assert (err.line, err.column) == (3, 14)
    assert err.key == "simulation.time_step"
    assert err.value == "-0.001"
    assert err.rule == "must be > 0"
    assert isinstance(err, ValueError)


def test_a_bad_override_names_its_key_and_rule():
    with pytest.raises(quadtune.ConfigError) as e:
        quadtune.load_config(ROOT / "configs/roac_setpoint.yaml", {"simulation.time_step": -1})
    assert e.value.key == "simulation.time_step"
    assert e.value.rule == "must be > 0"
    assert e.value.file is None


def test_a_misspelt_key_gets_a_did_you_mean():
    with pytest.raises(quadtune.ConfigError, match="did you mean 'horizon'"):
        quadtune.load_config(ROOT / "configs/roac_setpoint.yaml", {"simulation.horizn": 5})


def test_other_refusals():
    with pytest.raises(quadtune.ConfigError, match="cannot read config file"):
        quadtune.load_config(ROOT / "configs/no_such_file.yaml")
    cfg = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml")
    with pytest.raises(quadtune.ConfigError, match="unknown roac gain 'k_R'; known gains: Lambda"):
        cfg.with_gains(k_R=1.0)
    with pytest.raises(quadtune.ConfigError, match="no tuning: section"):
        quadtune.CostFunction(quadtune.load_config(ROOT / "configs/gac_setpoint.yaml"))
    with pytest.raises(quadtune.ConfigError, match=r"overrides\['a.b'\]: expected a number"):
        quadtune.load_config(ROOT / "configs/roac_setpoint.yaml", {"a.b": object()})
    with pytest.raises(TypeError):
        quadtune.simulate(42)


def test_overrides_take_python_values():
    cfg = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml",
                               {"simulation.horizon": 0.5, "controller.roac.adapt_disturbance": False,
                                "scenarios.samples": 0})
    assert "horizon: 0.5" in cfg.to_yaml()
    assert "adapt_disturbance: false" in cfg.to_yaml()
    nested = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml",
                                  {"simulation": {"horizon": 0.5},
                                   "controller": {"roac": {"adapt_disturbance": False}},
                                   "scenarios.samples": 0})
    assert nested.to_yaml() == cfg.to_yaml()


def test_a_dict_inside_a_list_is_a_yaml_map(tmp_path):
    # tuning.requirements' entries, as the YAML text would write them.
    as_dicts = quadtune.load_config(
        ROOT / "configs/baseline_tune.yaml",
        {"tuning.requirements": [{"metric": "hover.min_damping", "min": 0.3},
                                 {"metric": "overshoot_pct.z", "max": 5}]})
    as_yaml = tmp_path / "requirements.yaml"
    as_yaml.write_text(f"extends: {ROOT / 'configs/baseline_tune.yaml'}\n"
                       "tuning:\n  requirements: [{metric: hover.min_damping, min: 0.3}, "
                       "{metric: overshoot_pct.z, max: 5}]\n")
    assert "metric: hover.min_damping" in as_dicts.to_yaml()
    assert as_dicts.to_yaml() == quadtune.load_config(as_yaml).to_yaml()
    with pytest.raises(quadtune.ConfigError, match="did you mean 'overshoot_pct.z'"):
        quadtune.load_config(ROOT / "configs/baseline_tune.yaml",
                             {"tuning.requirements": [{"metric": "overshot_pct.z", "max": 5}]})


def interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_during_tune_raises_keyboard_interrupt():
    cfg = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml",
                               {"tuning.pso.swarm_size": 8, "tuning.pso.stall_iterations": 0})
    timer = interrupt_after(0.5)
    try:
        with pytest.raises(KeyboardInterrupt):
            # Hours of work without the interrupt: if Ctrl-C did not stop the
            # run, ctest's timeout would fail the suite.
            quadtune.tune(cfg, max_evaluations=10**7, threads=1, progress=False)
    finally:
        timer.cancel()
    # The engine is usable afterwards.
    assert quadtune.tune(cfg, max_evaluations=16, progress=False).evaluations == 16


def test_ctrl_c_inside_the_progress_line_stops_the_run_and_ends_the_line(monkeypatch):
    # The progress line is Python code the run calls with the GIL: a Ctrl-C
    # that lands there is kept, the run stops at the batch, the line is
    # ended, and KeyboardInterrupt is raised (not lost in the optimiser).
    seen = {"calls": 0, "finished": False}

    class Line:
        def __call__(self, done, best, total):
            seen["calls"] += 1
            if seen["calls"] == 2:
                raise KeyboardInterrupt

        def finish(self):
            seen["finished"] = True

    monkeypatch.setattr(quadtune, "_ProgressLine", Line)
    cfg = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml",
                               {"simulation.horizon": 1.0, "tuning.pso.swarm_size": 8,
                                "tuning.pso.stall_iterations": 0})
    with pytest.raises(KeyboardInterrupt):
        quadtune.tune(cfg, max_evaluations=10**7, threads=1)
    assert seen["calls"] == 2 and seen["finished"]


def test_ctrl_c_during_minimize_raises_keyboard_interrupt():
    import time

    def slow(X):
        time.sleep(0.01)
        return (X ** 2).sum(axis=1)

    timer = interrupt_after(0.3)
    try:
        with pytest.raises(KeyboardInterrupt):
            # Hours without the interrupt (10 ms a batch of 10).
            quadtune.minimize(slow, [(-1, 1)] * 2, max_evaluations=10**8, swarm_size=10)
    finally:
        timer.cancel()


def test_evaluate_checks_its_arguments_as_the_cli_does():
    # The CLI's rules, in the words of Python's arguments.
    cfg = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml", {"simulation.horizon": 1.0})
    with pytest.raises(quadtune.ConfigError, match=r"evaluate\(samples=\) 0: must be >= 1"):
        quadtune.evaluate(cfg, samples=0)
    with pytest.raises(quadtune.ConfigError, match=r"evaluate\(cvar_level=\): must be in"):
        quadtune.evaluate(cfg, samples=2, cvar_level=1.5)
    with pytest.raises(quadtune.ConfigError,
                       match=r"evaluate\(threads=\) -1: must be >= 0 \(0: every hardware thread\)"):
        quadtune.evaluate(cfg, samples=2, threads=-1)
    with pytest.raises(quadtune.ConfigError, match="cannot read the file"):
        quadtune.evaluate(cfg, gains=ROOT / "no_such_result.json")


def test_hostile_cost_function_inputs_are_answered_not_crashed():
    import numpy as np

    cfg = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml",
                               {"simulation.horizon": 0.5, "tuning.pso.swarm_size": 8})
    cost = quadtune.CostFunction(cfg, threads=1)
    assert cost(np.empty((0, 3))).shape == (0,)
    # One rule for inf and NaN, naming the entry and its gain.
    with pytest.raises(ValueError, match=r"gains\[0, 0\] \(Lambda\) = nan: must be finite"):
        cost(np.array([[np.nan, 1.0, 1.0]]))
    with pytest.raises(ValueError, match=r"gains\[1, 2\] \(K_D\) = inf: must be finite"):
        cost(np.array([[1.0, 1.0, 1.0], [1.0, 1.0, np.inf]]))
    with pytest.raises(ValueError, match=r"gains\[0, 1\] \(Gamma1\) = -inf: must be finite"):
        cost(np.array([[1.0, -np.inf, 1.0]]))
    # Gains the controller cannot take are refused by name, as in a config.
    with pytest.raises(ValueError, match=r"RoacGains::lambda\[0\] = -1: must be > 0"):
        cost(np.array([[-1.0, 1.0, 1.0]]))
    # Outside the box but valid: evaluated as given (a diverged run is charged its penalty).
    far = cost(np.array([[1e300, 1.0, 1.0], [1.0, 1.0, 1e6]]))
    assert far.shape == (2,) and not np.isnan(far).any()
    with pytest.raises(ValueError, match="expected an array of shape"):
        cost(np.ones((2, 3, 1)))
    with pytest.raises(quadtune.ConfigError, match=r"threads=-1: must be >= 0 \(0: every hardware thread\)"):
        quadtune.CostFunction(cfg, threads=-1)
    with pytest.raises(quadtune.ConfigError, match="max_threads"):
        quadtune.CostFunction(cfg, threads=100000)
    with pytest.raises(ValueError, match=r"CostFunction\(lanes=\) 3: this build supports"):
        quadtune.CostFunction(cfg, lanes=3)


def test_an_override_is_named_as_the_caller_wrote_it():
    # load_config's overrides and tune's arguments, not the CLI's --set.
    with pytest.raises(quadtune.ConfigError) as e:
        quadtune.load_config(ROOT / "configs/roac_setpoint.yaml", {"simulation.horizon": True})
    assert str(e.value).startswith("overrides['simulation.horizon']: simulation.horizon = true:")
    assert (e.value.key, e.value.value, e.value.file) == ("simulation.horizon", "true", None)
    cfg = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml", {"simulation.horizon": 0.5})
    with pytest.raises(quadtune.ConfigError) as e:
        quadtune.tune(cfg, max_evaluations=0)
    assert str(e.value).startswith("tune(max_evaluations=): tuning.max_evaluations = 0:")
    assert (e.value.key, e.value.value) == ("tuning.max_evaluations", "0")
