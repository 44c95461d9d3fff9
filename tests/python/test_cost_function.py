"""quadtune.CostFunction computes tune's own evaluations, bit for bit, and
quadtune.tune gives `quadtune tune`'s result."""

import json

import numpy as np
import pytest

import quadtune
from conftest import ROOT

# A short horizon and a small swarm: the identities do not depend on size.
TUNINGS = {
    "configs/roac_setpoint.yaml": {"simulation.horizon": 2.0, "tuning.pso.swarm_size": 8},
    "configs/gac_setpoint_tune.yaml": {"simulation.horizon": 2.0, "tuning.pso.swarm_size": 8},
}
BUDGET = 40


def cli_sets(overrides):
    out = []
    for k, v in overrides.items():
        out += ["--set", f"{k}={v}"]
    return out


@pytest.mark.parametrize("config", sorted(TUNINGS))
def test_cost_function_equals_tunes_evaluations(config, cli):
    overrides = TUNINGS[config]
    out = cli("tune", ROOT / config, *cli_sets(overrides), "--seed", "4", "--max-evals", BUDGET)
    result = json.loads((out / "result.json").read_text())
    cost = quadtune.CostFunction(quadtune.load_config(ROOT / config, overrides))
    best = np.array([[result["best"]["gains"][n] for n in cost.names]])
    initial = np.array([[result["initial"]["gains"][n] for n in cost.names]])
    # Exact equality: the same doubles in, the same simulation, the same J.
    assert cost(best)[0] == result["best"]["J"]
    assert cost(initial)[0] == result["initial"]["J"]
    np.testing.assert_array_equal(cost.initial, initial[0])


def test_cost_function_is_the_same_at_any_lane_width_and_thread_count():
    config = quadtune.load_config(ROOT / "configs/roac_setpoint.yaml",
                                  TUNINGS["configs/roac_setpoint.yaml"])
    wide = quadtune.CostFunction(config, threads=2)
    rng = np.random.default_rng(7)
    lo, hi = np.log10(wide.lower), np.log10(wide.upper)
    X = 10 ** rng.uniform(lo, hi, size=(11, wide.dimension))  # not a multiple of any width
    reference = wide(X)
    for lanes in quadtune._quadtune.supported_lane_widths():
        np.testing.assert_array_equal(quadtune.CostFunction(config, threads=1, lanes=lanes)(X),
                                      reference)
    # Each row alone gives its value in the batch.
    for i in range(3):
        assert wide(X[i])[0] == reference[i]


def test_cost_function_details_add_up():
    config = quadtune.load_config(ROOT / "configs/gac_setpoint_tune.yaml",
                                  TUNINGS["configs/gac_setpoint_tune.yaml"])
    cost = quadtune.CostFunction(config)
    d = cost.evaluate(np.vstack([cost.initial, cost.initial * 1.5]))
    assert cost.constraint_names == ["lyapunov_c"]
    assert d["constraints"].shape == (2, 1)
    for i in range(2):
        if d["status"][i] == "ok":
            # J is the sum of its terms (the thesis cost, weights folded in).
            assert d["J"][i] == pytest.approx(d["SIVCL"][i] + d["SST"][i] + d["SLRS"][i],
                                              rel=1e-12)


def test_cost_function_has_the_requirements_tune_reports():
    # configs/nano_tune.yaml: hover.min_damping >= 0.3. The constraint is
    # (0.3 - value) / 0.3 of the value result.json reports at the best gains.
    config = quadtune.load_config(ROOT / "configs/nano_tune.yaml",
                                  {"simulation.horizon": 2.0, "tuning.pso.swarm_size": 6})
    res = quadtune.tune(config, seed=2, max_evaluations=18, progress=False)
    cost = quadtune.CostFunction(config)
    assert cost.constraint_names == ["hover.min_damping >= 0.3"]
    best = np.array([[res.gains[n] for n in cost.names]])
    g = cost.evaluate(best)["constraints"][0, 0]
    (entry,) = res.result["constraints"]
    assert entry["metric"] == "hover.min_damping"
    assert g == pytest.approx((0.3 - entry["value"]) / 0.3, rel=0, abs=1e-15)


def test_python_tune_gives_the_clis_result(cli):
    config = "configs/roac_setpoint.yaml"
    overrides = TUNINGS[config]
    out = cli("tune", ROOT / config, *cli_sets(overrides), "--seed", "9", "--max-evals", BUDGET)
    expected = json.loads((out / "result.json").read_text())
    res = quadtune.tune(quadtune.load_config(ROOT / config, overrides), seed=9,
                        max_evaluations=BUDGET, progress=False)
    assert res.gains == expected["best"]["gains"]
    assert res.J == expected["best"]["J"]
    assert res.status == expected["status"]
    assert res.evaluations == expected["evaluations"] == BUDGET
    history = [l.split(",") for l in (out / "history.csv").read_text().splitlines()[1:]]
    np.testing.assert_array_equal(res.history["evaluations"], [int(h[0]) for h in history])
    np.testing.assert_array_equal(res.history["best_J"], [float(h[1]) for h in history])
    assert res.J == min(res.history["best_J"])


def test_cost_function_refuses_a_wrong_shape():
    cost = quadtune.CostFunction(quadtune.load_config(ROOT / "configs/roac_setpoint.yaml",
                                                      TUNINGS["configs/roac_setpoint.yaml"]))
    with pytest.raises(ValueError, match=r"shape \(n, 3\).*Lambda, Gamma1, K_D.*\(2, 4\)"):
        cost(np.ones((2, 4)))


def test_evaluate_gives_the_clis_evaluate_json(cli):
    config = "configs/roac_setpoint.yaml"
    out = cli("evaluate", ROOT / config, "--set", "simulation.horizon=2.0", "--samples", "3")
    expected = json.loads((out / "evaluate.json").read_text())
    got = quadtune.evaluate(quadtune.load_config(ROOT / config, {"simulation.horizon": 2.0}),
                            samples=3)
    strip = lambda d: {k: v for k, v in d.items() if "wall" not in k}
    assert strip(got) == strip(expected)


def test_evaluate_with_gain_error_gives_the_clis_and_a_dict_names_its_gains(cli, tmp_path):
    config = "configs/roac_setpoint.yaml"
    gains = {"Lambda": 2.5, "Gamma1": 0.3, "K_D": 1.7}
    result = tmp_path / "result.json"
    result.write_text(json.dumps({"best": {"gains": gains}}))
    out = cli("evaluate", ROOT / config, "--set", "simulation.horizon=1.0", "--samples", "3",
              "--gains", result, "--gain-tolerance", "0.05")
    expected = json.loads((out / "evaluate.json").read_text())
    native = quadtune.load_config(ROOT / config, {"simulation.horizon": 1.0})
    from_dict = quadtune.evaluate(native, gains=gains, samples=3, gain_tolerance=0.05)
    assert from_dict["perturbed_gains"] == expected["perturbed_gains"] == ["Gamma1", "K_D", "Lambda"]
    for mode in ("continuous", "sampled"):
        assert from_dict[mode] == expected[mode]
    exact = quadtune.evaluate(native, gains=gains, samples=3)
    assert exact["continuous"]["mean_J"] != from_dict["continuous"]["mean_J"]
