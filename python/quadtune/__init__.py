"""quadtune: closed-loop gain tuning of quadrotor attitude controllers.

The same engine as the ``quadtune`` command, from Python: the batched
simulator, the cost J = SIVCL + SST + SLRS, and the optimisers. Results are
the CLI's bit for bit.

    import quadtune
    cfg = quadtune.load_config("configs/roac_setpoint.yaml")
    sim = quadtune.simulate(cfg)             # sim.trajectory["z"], sim.metrics["J"]
    res = quadtune.tune(cfg, seed=1, max_evaluations=600)
    cost = quadtune.CostFunction(cfg)        # cost(X) for X of shape (n, d)

See docs/python.md for the whole API.
"""

import numbers as _numbers
import os as _os
import sys as _sys

try:
    import numpy as _np
except ImportError as _e:  # the wrong interpreter, most likely
    raise ImportError(
        f"quadtune needs numpy, which {_sys.executable} lacks: the module is built for "
        "Debian's /usr/bin/python3 (python3-numpy); run that one, or rebuild with "
        "-DPython_EXECUTABLE=<your python3>") from _e

from ._errors import ConfigError
from . import _quadtune

__version__ = _quadtune.__version__
__all__ = [
    "ConfigError",
    "Config",
    "Simulation",
    "TuningResult",
    "MinimizeResult",
    "CostFunction",
    "load_config",
    "simulate",
    "tune",
    "evaluate",
    "minimize",
    "optimizer_names",
]


class Config:
    """A run config, loaded and checked (``load_config`` makes one).

    Immutable: ``with_gains`` returns a new one. The file (its ``extends:``
    chain included) is read once, by ``load_config``: ``simulate``, ``tune``,
    ``evaluate`` and ``CostFunction`` all use that snapshot, so editing the
    file afterwards changes none of them (load it again to see the edit).
    Attributes: ``path``, ``overrides`` (the overrides applied, as
    ``key=value`` texts), ``controller`` (``"roac"``,
    ``"gac"``, ...), ``scenario``, ``gains`` (every gain of the controller by
    name), ``tuned_gains`` (the ``tuning:`` section's gains with their boxes).
    """

    def __init__(self, native):
        self._native = native

    @property
    def path(self):
        return self._native.path

    @property
    def overrides(self):
        return list(self._native.overrides)

    @property
    def controller(self):
        return self._native.controller

    @property
    def scenario(self):
        return self._native.scenario

    @property
    def gains(self):
        """Every gain of the controller by name, as this config sets it."""
        return {n: self._native.gain(n) for n in self._native.gain_names()}

    @property
    def tuned_gains(self):
        """The gains ``tune`` searches: name, lower, upper, log_scale, initial."""
        return self._native.tuned_gains()

    def to_yaml(self):
        """The config as ``config.resolved.yaml`` writes it: every key in force,
        defaults included. Gains set by ``with_gains`` are not YAML keys (a
        gain such as ``Lambda_phi`` is one entry of a list); they follow as a
        comment, and ``gains`` has their values."""
        text = self._native.to_yaml()
        if self._native.set_gains:
            text += "# with_gains: " + ", ".join(
                f"{n} = {v!r}" for n, v in self._native.set_gains) + "\n"
        return text

    def with_gains(self, **gains):
        """A copy with the named gains set (names as in ``gains``, e.g.
        ``Lambda_phi=5.0`` for ROAC, ``k_R=2.0`` for GAC). An unknown name
        raises ConfigError listing the known ones."""
        return Config(self._native.with_gains([(k, float(v)) for k, v in gains.items()]))

    def __repr__(self):
        return f"quadtune.Config({self.path!r}, controller={self.controller!r})"


def load_config(path, overrides=None):
    """Loads a config file (following ``extends:``) and checks it strictly.

    ``overrides`` maps dotted keys to values, placed and checked as ``--set``
    places and checks them: ``{"tuning.max_evaluations": 600,
    "simulation.horizon": 5.0}``; nested dicts stand for dotted keys
    (``{"simulation": {"horizon": 5.0}}``). Values are Python values, not
    YAML text: bool, int and float (numpy's scalars too), str (taken as it
    is: ``"a # b"`` is that string, not ``a`` and a comment; a NUL character
    is refused), and lists, tuples or 1-d arrays of those, whose items may be
    dicts (a map, as ``tuning.requirements``' entries). A bad key or value
    raises ``ConfigError`` with the key and rule of the CLI's message.
    """
    flat = _flatten(overrides) if overrides else None
    return Config(_quadtune.Config.load(_os.fspath(path), flat))


def _flatten(overrides, prefix=""):
    """{"a": {"b": 1}} -> {"a.b": 1}: nested dicts name the same keys as dots."""
    flat = {}
    for key, value in dict(overrides).items():
        path = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(_flatten(value, path + "."))
        else:
            flat[path] = value
    return flat


class Simulation:
    """One closed-loop run (``simulate`` makes it).

    ``trajectory``: a dict of 1-D numpy arrays keyed by trajectory.csv's
    column names (``t``, ``z``, ``phi``, ...), identical to the file's values.
    ``metrics``: a dict with the keys and values of metrics.json.
    """

    def __init__(self, raw):
        data = raw["data"]
        self.columns = list(raw["columns"])
        self.trajectory = {c: _np.ascontiguousarray(data[:, i]) for i, c in enumerate(self.columns)}
        self.metrics = raw["metrics"]
        self.resolved_yaml = raw["resolved_yaml"]

    def to_pandas(self):
        """The trajectory as a pandas DataFrame (needs pandas)."""
        import pandas

        return pandas.DataFrame(self.trajectory, columns=self.columns)

    def __repr__(self):
        n = len(self.trajectory.get("t", []))
        return f"quadtune.Simulation({n} rows, J={self.metrics.get('J')})"


def simulate(config):
    """Simulates the config's nominal scenario with its controller, as
    ``quadtune simulate`` does, and returns a ``Simulation``."""
    return Simulation(_quadtune.simulate(_native(config)))


class TuningResult:
    """What ``tune`` found.

    ``gains``: best gains by name (natural units); ``J`` and ``terms``
    (``SIVCL``, ``SST``, ``SLRS``) at the best; ``status`` (``"max_evaluations"``,
    ``"stalled"``, ...); ``feasible``; ``constraints`` (name, value, limit,
    margin); ``history``: numpy arrays ``evaluations``, ``iteration`` and
    ``best_J`` (the best so far after each iteration); ``result``: the whole
    result.json as a dict.
    """

    def __init__(self, raw):
        r = raw["result"]
        self.result = r
        best = r.get("best") or {}
        self.gains = dict(best.get("gains") or {})
        self.J = best.get("J")
        self.terms = {k: best.get(k) for k in ("SIVCL", "SST", "SLRS")}
        self.feasible = r.get("feasible")
        self.status = r.get("status")
        self.constraints = r.get("constraints", [])
        self.history = dict(raw["history"])
        self.evaluations = r.get("evaluations")

    def __repr__(self):
        return f"quadtune.TuningResult(J={self.J}, status={self.status!r}, gains={self.gains})"


# The widest whole numbers the engine's arguments hold. A seed of tune is the
# config's tuning.seed (a signed 64-bit number); evaluate's and minimize's
# seeds are unsigned 64-bit.
_INT32 = (-(2**31), 2**31 - 1)
_INT64 = (-(2**63), 2**63 - 1)
_TUNE_SEED = (0, 2**63 - 1)
_SEED = (0, 2**64 - 1)


def _whole(name, value, bounds):
    """``value`` as an int when it is a whole number (int, numpy integer) in
    ``bounds``; ``None`` stays ``None``. A float, a bool or a string is
    refused rather than truncated (``samples=2.5`` would silently be 2), and
    a number outside the range with its range, not pybind11's
    "incompatible function arguments"."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, _numbers.Integral):
        raise TypeError(f"{name}={value!r}: expected a whole number, got {type(value).__name__}")
    v = int(value)
    if not bounds[0] <= v <= bounds[1]:
        raise ValueError(f"{name}={v}: must be in [{bounds[0]}, {bounds[1]}]")
    return v


def tune(config, optimizer=None, seed=None, max_evaluations=None, threads=None, lanes=None,
         progress=True):
    """Minimises the config's cost over its ``tuning:`` gains, as
    ``quadtune tune`` does (same seed, same numbers), and returns a
    ``TuningResult``. ``None`` keeps the config's own setting. ``progress``
    prints the progress line on stderr. ``threads``: 0 is every hardware
    thread, as ``tuning.threads: 0`` is. Ctrl-C stops at the next batch and
    raises ``KeyboardInterrupt``. These settings are applied to the config
    as it was loaded, as its overrides are (and ``with_gains`` on top), so
    that they are checked and placed as the CLI's are."""
    native = _native(config)
    raw = _quadtune.tune(native, optimizer, _whole("seed", seed, _TUNE_SEED),
                         _whole("max_evaluations", max_evaluations, _INT64),
                         _whole("threads", threads, _INT64), _whole("lanes", lanes, _INT32),
                         _ProgressLine() if progress else None)
    return TuningResult(raw)


class _ProgressLine:
    """tune's progress on ``sys.stderr`` (where a notebook shows it too): at
    most 10 lines a second on a terminal, redrawn in place, else one every
    5 s. Called with (evaluations, best J, budget) after each generation."""

    def __init__(self):
        import time
        self._clock = time.monotonic
        self._start = self._last = self._clock()
        self._tty = hasattr(_sys.stderr, "isatty") and _sys.stderr.isatty()
        self._printed = False

    def __call__(self, done, best, total):
        now = self._clock()
        if now - self._last < (0.1 if self._tty else 5.0) and done < total:
            return
        self._last = now
        elapsed = now - self._start
        fraction = min(1.0, done / max(total, 1))
        eta = elapsed * (1.0 - fraction) / fraction if fraction > 0 else 0.0
        if self._tty:
            bar = "#" * int(fraction * 30)
            _sys.stderr.write(f"\rtune [{bar:<30}] {100 * fraction:3.0f}%  {done} evals  "
                              f"best J {best:.6g}  ETA {eta:.0f} s ")
        else:
            _sys.stderr.write(f"tune: {done}/{total} evaluations, best J {best:.6g}, "
                              f"elapsed {elapsed:.1f} s, ETA {eta:.0f} s\n")
        _sys.stderr.flush()
        self._printed = True

    def finish(self):
        if self._tty and self._printed:
            _sys.stderr.write("\n")


def evaluate(config, gains=None, samples=20, seed=None, cvar_level=0.8, threads=None,
             gain_tolerance=0.0):
    """Robustness of gains on held-out sampled scenarios, as
    ``quadtune evaluate`` does; returns evaluate.json as a dict.

    ``gain_tolerance`` T > 0: each held-out sample flies the gains times
    (1 + u) instead, u uniform in [-T, T], seeded (``--gain-tolerance``): the
    gains of the dict, the result or the file, else the config's tuning
    gains. The
    sampled mass and inertia factors multiply the scenario's own plant
    (``held_out.factors_multiply`` says which), not the nominal vehicle.

    ``gains``: ``None`` (the config's own), a dict of gains by name, a
    ``TuningResult``, or the path of a tune result.json. ``seed`` defaults
    to the config's scenarios.seed + 1000003 (scenarios the tuning never saw).
    """
    native = _native(config)
    gains_file = None
    perturbed = []
    if isinstance(gains, TuningResult):
        gains = gains.gains
    if isinstance(gains, dict):
        native = native.with_gains([(k, float(v)) for k, v in gains.items()])
        perturbed = [str(k) for k in gains]
    elif gains is not None:
        gains_file = _os.fspath(gains)
    return _quadtune.evaluate(native, gains_file, _whole("samples", samples, _INT32),
                              _whole("seed", seed, _SEED), float(cvar_level),
                              float(gain_tolerance), perturbed,
                              _whole("threads", threads, _INT32))


class CostFunction:
    """The cost ``tune`` minimises, as a batched function of the gains.

    ``cost = CostFunction(config)``; ``cost(X)`` takes an ``(n, d)`` array of
    gains in natural units, columns in ``cost.names`` order (the ``tuning:``
    gains), and returns the ``(n,)`` costs J, bit for bit the values ``tune``
    computes for the same gains. A diverged run costs what ``tune`` charges
    it, a finite number: 2e6 * (1 + (T - t_div) / T) for horizon T and
    divergence time t_div (core/cost.h's kDivergedCostBase), between 2e6 and
    4e6 and more the earlier it diverged, above every finished run's cost
    (capped at 1e6); over a scenario set it is aggregated as any other. A gain that is not finite (inf or NaN) is refused
    with a ``ValueError`` naming its row and column. The batch runs on the
    SIMD lanes and the thread pool with the GIL released. ``threads``:
    ``None`` takes the config's ``tuning.threads``; 0 (there or here) is every
    hardware thread.

    ``cost.evaluate(X)`` returns a dict: ``J``, ``SIVCL``, ``SST``, ``SLRS``,
    ``constraints`` (``(n, m)``, ``g <= 0`` holds; names in
    ``cost.constraint_names``) and ``status``. ``lower``, ``upper``,
    ``initial`` and ``log_scale`` describe the search box. ``optimizer``
    selects the cost kind as tune would for that optimiser (smooth for
    gradient methods when ``tuning.cost_kind`` is auto).
    """

    def __init__(self, config, threads=None, lanes=None, optimizer=None):
        self._native = _quadtune.CostFunction(_native(config), optimizer,
                                              _whole("threads", threads, _INT64),
                                              _whole("lanes", lanes, _INT32))

    def __call__(self, gains):
        return self._native.evaluate(gains, False)["J"]

    def evaluate(self, gains):
        return self._native.evaluate(gains, True)

    names = property(lambda self: list(self._native.names))
    constraint_names = property(lambda self: list(self._native.constraint_names))
    lower = property(lambda self: self._native.lower)
    upper = property(lambda self: self._native.upper)
    initial = property(lambda self: self._native.initial)
    log_scale = property(lambda self: list(self._native.log_scale))
    lanes = property(lambda self: self._native.lanes)
    threads = property(lambda self: self._native.threads)
    dimension = property(lambda self: len(self._native.names))
    last_call_seconds = property(
        lambda self: self._native.last_call_seconds,
        doc="Seconds the last call spent in the engine (GIL released): the "
            "rest of its wall time is the Python overhead.")

    def __repr__(self):
        return f"quadtune.CostFunction(names={self.names}, lanes={self.lanes}, threads={self.threads})"


class MinimizeResult(dict):
    """``minimize``'s result: ``x``, ``fun``, ``status``, ``message``,
    ``evaluations``, ``iterations``, ``history_evaluations``, ``history_best``
    (as keys and as attributes)."""

    __getattr__ = dict.__getitem__


def minimize(fun, bounds, optimizer="pso", seed=0, max_evaluations=2000, batched=True, x0=None,
             swarm_size=None, names=None):
    """Minimises a Python function with quadtune's optimisers.

    ``bounds``: a sequence of ``(lower, upper)`` pairs, one per parameter.
    With ``batched=True`` (the default), ``fun(X)`` takes an ``(n, d)`` array
    and returns ``n`` costs, so a vectorised objective costs one Python call
    per batch (a PSO generation); with ``batched=False``, ``fun(x)`` takes
    one ``(d,)`` point and returns a number. Anything else (``None``, a
    string, an array of the wrong shape) raises ``TypeError`` or
    ``ValueError`` saying what came back and what was expected. A non-finite
    cost counts as diverged. ``seed`` fixes the run: the same seed, the same result.
    ``optimizer``: any of ``optimizer_names()`` (``"pso"``, ``"cmaes"``,
    ``"random"``, ``"nlopt:LN_NELDERMEAD"``, ``"ipopt"``, ...).
    ``swarm_size``: the population of ``"pso"`` (particles) and of
    ``"cmaes"`` (lambda; default ``4 + floor(3 ln d)``).
    """
    b = _np.asarray(bounds, dtype=float)
    if b.ndim != 2 or b.shape[1] != 2:
        raise ValueError(f"bounds: expected (lower, upper) pairs, got shape {b.shape}")
    raw = _quadtune.minimize(fun, list(b[:, 0]), list(b[:, 1]), optimizer,
                             _whole("seed", seed, _SEED),
                             _whole("max_evaluations", max_evaluations, _INT64), bool(batched),
                             None if x0 is None else [float(v) for v in x0],
                             _whole("swarm_size", swarm_size, _INT32), list(names or []))
    return MinimizeResult(raw)


def optimizer_names():
    """The optimiser names ``tune`` and ``minimize`` accept."""
    return list(_quadtune.optimizer_names())


def _native(config):
    if isinstance(config, Config):
        return config._native
    if isinstance(config, (str, _os.PathLike)):
        return load_config(config)._native
    raise TypeError(f"expected a quadtune.Config or a config path, got {type(config).__name__}")
