"""quadtune.minimize: quadtune's optimisers on a Python objective."""

import numpy as np
import pytest

import quadtune

CENTRE = np.array([0.3, -1.2, 2.0])
BOUNDS = [(-5.0, 5.0)] * 3


def sphere(X):
    return ((np.asarray(X) - CENTRE) ** 2).sum(axis=-1)


def test_pso_finds_a_shifted_sphere_minimum():
    calls = []

    def fun(X):
        calls.append(len(X))
        return sphere(X)

    r = quadtune.minimize(fun, BOUNDS, seed=1, max_evaluations=3000, swarm_size=30)
    np.testing.assert_allclose(r.x, CENTRE, atol=1e-3)
    assert r.fun < 1e-6
    assert r.fun == sphere(r.x)
    # Batched: one Python call per generation of 30, not one per point.
    assert set(calls) == {30} and sum(calls) == r.evaluations
    assert list(r.history_best) == sorted(r.history_best, reverse=True)


def test_the_same_seed_gives_the_same_run_and_unbatched_matches_batched():
    a = quadtune.minimize(sphere, BOUNDS, seed=5, max_evaluations=600, swarm_size=20)
    b = quadtune.minimize(sphere, BOUNDS, seed=5, max_evaluations=600, swarm_size=20)
    c = quadtune.minimize(lambda x: float(sphere(x)), BOUNDS, seed=5, max_evaluations=600,
                          swarm_size=20, batched=False)
    np.testing.assert_array_equal(a.x, b.x)
    np.testing.assert_array_equal(a.x, c.x)
    assert a.fun == c.fun


@pytest.mark.parametrize("optimizer", ["nlopt:LN_NELDERMEAD", "nlopt:LN_BOBYQA", "random"])
def test_other_optimizers(optimizer):
    r = quadtune.minimize(sphere, BOUNDS, optimizer=optimizer, seed=2, max_evaluations=4000,
                          x0=[0.0, 0.0, 0.0])
    tol = 0.5 if optimizer == "random" else 1e-3
    np.testing.assert_allclose(r.x, CENTRE, atol=tol)
    assert r.optimizer == optimizer


def test_a_non_finite_cost_is_diverged_not_a_crash():
    def fun(X):
        v = sphere(X)
        v[X[:, 0] > 2.0] = np.nan
        return v

    r = quadtune.minimize(fun, BOUNDS, seed=1, max_evaluations=600, swarm_size=20)
    assert np.isfinite(r.fun) and r.x[0] <= 2.0


def test_errors_are_python_exceptions():
    with pytest.raises(ValueError, match=r"returned an array of shape \(2,\) for a batch of 10"):
        quadtune.minimize(lambda X: np.zeros(2), BOUNDS, swarm_size=10, max_evaluations=100)
    with pytest.raises(ZeroDivisionError):
        quadtune.minimize(lambda X: 1 / 0, BOUNDS, swarm_size=10, max_evaluations=100)
    with pytest.raises(ValueError, match="bounds"):
        quadtune.minimize(sphere, [(1.0, 2.0, 3.0)])
    with pytest.raises(ValueError):
        quadtune.minimize(sphere, [(2.0, 1.0)])  # inverted
    with pytest.raises(ValueError, match="optimizer"):
        quadtune.minimize(sphere, BOUNDS, optimizer="simplex")
