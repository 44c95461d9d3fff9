// quadtune._quadtune: the compiled half of the Python module. The public
// API, its docstrings and its plain-Python conveniences (pandas, the error
// fields) are in python/quadtune/__init__.py; this file exposes the engine
// with the fewest conversions that keep it exact:
//  - configs are the CLI's own RunConfig, loaded by the same reader;
//  - simulate, tune and evaluate return the reports the commands write, so
//    the files and the Python values cannot drift apart;
//  - CostFunction evaluates the same TuningProblem tune minimises, batched
//    on the SIMD lanes and the thread pool with the GIL released.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/config/tuning_config.h"
#include "quadtune/core/simd.h"
#include "quadtune/jobs/evaluate.h"
#include "quadtune/jobs/simulate.h"
#include "quadtune/jobs/tune.h"
#include "quadtune/jobs/tune_result.h"
#include "quadtune/jobs/tuning_setup.h"
#include "quadtune/jobs/version.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/problem.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/tuning_problem.h"

namespace py = pybind11;

namespace quadtune::python {
namespace {

// One override as the config tree holds it. Python values are converted as
// they are, never through YAML text: a str is a string scalar verbatim ('a #
// b' stays 'a # b', where YAML would read a comment), numbers and bools
// become the scalars a config writes for them.
struct Override {
  std::string key;  // a dotted key path
  config::ConfigValue value;
  // Where it came from, for messages: "overrides['KEY']" for load_config's
  // overrides, "seed=" and the like for tune's and CostFunction's arguments.
  std::string source;
};

// A config as it was at load_config, and how to read it with more settings:
// the file (its extends: chain included) is read once, so that simulate,
// tune and CostFunction all see the same config even after the file is
// edited; tune's and CostFunction's own settings are overrides applied on
// top of the config's, and gains set by with_gains after them.
struct Config {
  std::string path;
  std::vector<Override> overrides;
  std::vector<std::pair<std::string, double>> gains;  // with_gains, in call order
  config::ConfigValue file;                           // the file's tree, as read at load
  config::RunConfig rc;

  static Config Load(std::string path, std::vector<Override> overrides) {
    Config c;
    c.path = std::move(path);
    c.overrides = std::move(overrides);
    c.file = config::LoadConfigFile(c.path);
    c.rc = c.Read({});
    return c;
  }

  // The snapshot read again with `extra` overrides after the config's own,
  // and with_gains's gains applied.
  config::RunConfig Read(const std::vector<Override>& extra) const {
    config::ConfigValue tree = file;
    for (const std::vector<Override>* list : {&overrides, &extra})
      for (const Override& o : *list) config::ApplyOverrideValue(o.key, o.value, &tree, o.source);
    config::RunConfig out = config::ReadRunConfigTree(std::move(tree), path);
    ApplyGains(&out.controller);
    return out;
  }

  void ApplyGains(ControllerSpec* spec) const {
    for (const auto& [name, value] : gains) SetGain(spec, name, value);
  }

  // The overrides as --set texts, for display (a string value is shown as
  // it is, unquoted).
  std::vector<std::string> OverrideTexts() const {
    std::vector<std::string> out;
    for (const Override& o : overrides) out.push_back(o.key + "=" + config::RenderFlow(o.value));
    return out;
  }
};

py::object Object(py::handle value) { return py::reinterpret_borrow<py::object>(value); }

std::string TypeName(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

config::ConfigValue Scalar(std::string text) {
  config::ConfigValue v;
  v.kind = config::ConfigValue::Kind::kScalar;
  v.scalar = std::move(text);
  return v;
}

// `value` as a config value: bool, int and float (numpy's scalar types
// included), str, a list or tuple (or a 1-d numpy array) of those, and, in a
// list, a dict with str keys (a map: tuning.requirements' entries). `where`
// names it in messages ("overrides['a.b'][2]"). `budget` and `depth` bound
// what one override may expand to, as the config reader bounds a text.
config::ConfigValue ToConfigValue(py::handle value, const std::string& where, size_t* budget,
                                  int depth) {
  // Kept for the process (released: no decref after the interpreter ends).
  static const py::handle numpy = py::module_::import("numpy").release();
  if (*budget == 0)
    throw config::ConfigError(where + ": more than " + std::to_string(config::kMaxConfigValues) +
                              " values in one override");
  --*budget;
  if (depth > config::kMaxConfigNesting)
    throw config::ConfigError(where + ": nested more than " +
                              std::to_string(config::kMaxConfigNesting) + " levels deep");
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, numpy.attr("bool_")))
    return Scalar(py::cast<bool>(py::bool_(Object(value))) ? "true" : "false");
  if (py::isinstance<py::int_>(value) || py::isinstance(value, numpy.attr("integer")))
    return Scalar(py::str(py::int_(Object(value))).cast<std::string>());
  if (py::isinstance<py::float_>(value) || py::isinstance(value, numpy.attr("floating")))
    return Scalar(py::repr(py::float_(Object(value))).cast<std::string>());  // shortest round trip
  if (py::isinstance<py::str>(value)) {
    Py_ssize_t size = 0;
    const char* utf8 = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
    if (utf8 == nullptr) {  // a lone surrogate: no UTF-8 text (a config's values are)
      PyErr_Clear();
      throw config::ConfigError(where + ": the string is not UTF-8 text (a lone surrogate?)");
    }
    std::string text(utf8, static_cast<size_t>(size));
    if (const size_t nul = text.find('\0'); nul != std::string::npos)
      throw config::ConfigError(where + ": a NUL character at offset " + std::to_string(nul) +
                                " of the string (config values are text without NUL)");
    if (text.size() > config::kMaxConfigBytes)
      throw config::ConfigError(where + ": a string of " + std::to_string(text.size()) +
                                " bytes, more than the limit of " +
                                std::to_string(config::kMaxConfigBytes));
    return Scalar(std::move(text));
  }
  const bool array = py::isinstance<py::array>(value);
  if (array && py::reinterpret_borrow<py::array>(value).ndim() != 1)
    throw config::ConfigError(where + ": expected a number, bool, string or list, got a " +
                              std::to_string(py::reinterpret_borrow<py::array>(value).ndim()) +
                              "-d numpy array");
  if (array || py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    config::ConfigValue v;
    v.kind = config::ConfigValue::Kind::kSequence;
    for (py::handle item : value)
      v.sequence.push_back(ToConfigValue(
          item, where + "[" + std::to_string(v.sequence.size()) + "]", budget, depth + 1));
    return v;
  }
  if (depth > 0 && py::isinstance<py::dict>(value)) {
    // A map inside a list (a top-level dict names dotted keys instead).
    config::ConfigValue v;
    v.kind = config::ConfigValue::Kind::kMap;
    for (auto item : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first))
        throw config::ConfigError(where + ": a map's keys are names (str), got " +
                                  TypeName(item.first));
      const std::string name = item.first.cast<std::string>();
      v.map.emplace_back(name,
                         ToConfigValue(item.second, where + "['" + name + "']", budget, depth + 1));
    }
    return v;
  }
  throw config::ConfigError(where + ": expected a number, bool, string or list, got " +
                            TypeName(value));
}

Override MakeOverride(const std::string& key, py::handle value) {
  size_t budget = config::kMaxConfigValues;
  const std::string where = "overrides['" + key + "']";
  return {key, ToConfigValue(value, where, &budget, 0), where};
}

// A flat dict of dotted keys (quadtune.load_config flattens nested dicts).
std::vector<Override> Overrides(const std::optional<py::dict>& overrides) {
  std::vector<Override> out;
  if (!overrides) return out;
  for (auto item : *overrides) {
    if (!py::isinstance<py::str>(item.first))
      throw config::ConfigError("overrides: keys are dotted key paths (str), got " +
                                TypeName(item.first));
    out.push_back(MakeOverride(item.first.cast<std::string>(), item.second));
  }
  return out;
}

// A JSON value as Python objects, through Python's own json module (the
// same text the CLI writes, so the same keys, order and numbers).
py::object JsonToPython(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::array_t<double> Vector(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// An array's shape as numpy writes it: (3,), (40, 1).
std::string ShapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

py::dict Simulate(const Config& c) {
  jobs::SimulationReport report;
  {
    py::gil_scoped_release release;
    report = jobs::RunSimulation(c.rc);
  }
  const Trajectory& t = report.result.trajectory;
  const auto rows = static_cast<py::ssize_t>(t.rows.size());
  const auto cols = static_cast<py::ssize_t>(t.columns.size());
  py::array_t<double> data({rows, cols});
  auto m = data.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < rows; ++r)
    for (py::ssize_t k = 0; k < cols; ++k) m(r, k) = t.rows[r][k];
  py::dict out;
  out["columns"] = t.columns;
  out["data"] = data;
  out["metrics"] = JsonToPython(report.metrics);
  out["resolved_yaml"] = report.resolved_yaml;
  return out;
}

// Ctrl-C while the engine runs without the GIL: Python's SIGINT handler only
// sets a flag, which PyErr_CheckSignals reads on the main thread. The
// optimiser's progress callback runs on the thread that called tune, so it
// takes the GIL, asks, and keeps the exception to raise once the run has
// stopped and written its report.
class SignalPoll {
 public:
  bool operator()() {
    py::gil_scoped_acquire acquire;
    if (pending_) return true;
    if (PyErr_CheckSignals() == 0) return false;
    PyErr_Fetch(&type_, &value_, &traceback_);
    pending_ = true;
    return true;
  }
  // With the GIL held, inside a catch of py::error_already_set: keeps the
  // exception (a KeyboardInterrupt raised in Python code the run called,
  // such as its progress line) to raise once the run has stopped; the next
  // poll says stop.
  void Keep(py::error_already_set& e) {
    if (pending_) return;
    e.restore();
    PyErr_Fetch(&type_, &value_, &traceback_);
    pending_ = true;
  }
  // With the GIL held: raises what the poll caught, if anything.
  void RaiseIfPending() {
    if (!pending_) return;
    pending_ = false;
    PyErr_Restore(type_, value_, traceback_);
    throw py::error_already_set();
  }

 private:
  bool pending_ = false;
  PyObject *type_ = nullptr, *value_ = nullptr, *traceback_ = nullptr;
};

py::dict Tune(const Config& c, const std::optional<std::string>& optimizer,
              std::optional<uint64_t> seed, std::optional<long> max_evaluations,
              std::optional<long> threads, std::optional<int> lanes, py::object progress) {
  // As tune's flags are: overrides after the config's own.
  std::vector<Override> extra;
  // None keeps the config's; "" is a name like any other, and refused.
  if (optimizer) extra.push_back({"tuning.optimizer", Scalar(*optimizer), "tune(optimizer=)"});
  if (seed) extra.push_back({"tuning.seed", Scalar(std::to_string(*seed)), "tune(seed=)"});
  if (threads)
    extra.push_back({"tuning.threads", Scalar(std::to_string(*threads)), "tune(threads=)"});
  if (max_evaluations)
    extra.push_back({"tuning.max_evaluations", Scalar(std::to_string(*max_evaluations)),
                     "tune(max_evaluations=)"});
  const config::RunConfig rc = c.Read(extra);
  jobs::TuneOptions options;
  options.setup.lanes = lanes;
  options.setup.lanes_label = "tune(lanes=)";
  auto poll = std::make_shared<SignalPoll>();
  options.interrupt = [poll] { return (*poll)(); };
  jobs::TuneReport report;
  std::exception_ptr failure;
  {
    py::gil_scoped_release release;
    try {
      const jobs::TuningSetup setup(rc, options.setup);
      // The progress line is Python's (quadtune._ProgressLine, on
      // sys.stderr), called with the GIL, as the signal poll is. Ctrl-C can
      // land inside it: the poll keeps it, and the run stops at the batch.
      if (!progress.is_none()) {
        const int64_t total = setup.options().max_evaluations;
        options.on_progress = [&progress, poll, total](int64_t evaluations, double best) {
          py::gil_scoped_acquire acquire;
          try {
            progress(evaluations, best, total);
          } catch (py::error_already_set& e) {
            poll->Keep(e);
          }
        };
      }
      report = jobs::RunTuning(setup, options);
    } catch (...) {
      failure = std::current_exception();
    }
  }
  if (!progress.is_none()) progress.attr("finish")();  // the line ends, however the run did
  if (failure) std::rethrow_exception(failure);
  poll->RaiseIfPending();
  py::dict out;
  out["result"] = JsonToPython(jobs::TuneResultJson(report));
  std::vector<double> evaluations, best, iteration;
  for (const optim::HistoryEntry& h : report.result.history) {
    evaluations.push_back(static_cast<double>(h.evaluations));
    iteration.push_back(static_cast<double>(h.iteration));
    best.push_back(h.best_cost);
  }
  py::dict history;
  history["evaluations"] = Vector(evaluations).attr("astype")("int64");
  history["iteration"] = Vector(iteration).attr("astype")("int64");
  history["best_J"] = Vector(best);
  out["history"] = history;
  return out;
}

py::object Evaluate(const Config& c, const std::optional<std::string>& gains_file, int samples,
                    std::optional<uint64_t> seed, double cvar_level, double gain_tolerance,
                    const std::vector<std::string>& perturbed_gains, std::optional<int> threads) {
  jobs::EvaluateOptions options;
  options.gains = gains_file.value_or("");
  options.samples = samples;
  options.seed = seed;
  options.cvar_level = cvar_level;
  options.gain_tolerance = gain_tolerance;
  options.perturbed_gains = perturbed_gains;
  options.threads = threads;
  options.names = {"evaluate(samples=)", "evaluate(cvar_level=)", "evaluate(threads=)",
                   "evaluate(gains=)", "evaluate(gain_tolerance=)"};
  jobs::EvaluateReport report;
  {
    py::gil_scoped_release release;
    report = jobs::EvaluateGains(c.rc, options);  // validates the options first
  }
  return JsonToPython(jobs::EvaluateJson(report));
}

// The cost tune minimises, as a batched function of the tuned gains in their
// natural units (the columns of gains.csv), evaluated exactly as tune
// evaluates them: the same evaluator, cost kind, scenario set and problem.
class CostFunction {
 public:
  CostFunction(const Config& c, const std::optional<std::string>& optimizer,
               std::optional<long> threads, std::optional<int> lanes)
      : setup_(std::make_unique<jobs::TuningSetup>(
            c.Read(optimizer ? std::vector<Override>{{"tuning.optimizer", Scalar(*optimizer),
                                                      "CostFunction(optimizer=)"}}
                             : std::vector<Override>{}),
            jobs::TuningSetupOptions{lanes, "CostFunction(lanes=)"})),
        problem_(&setup_->problem()) {
    // None: the config's tuning.threads; 0 there and here: every hardware thread.
    const config::RunConfig& rc = setup_->config();
    const long requested = threads.value_or(rc.tuning.optimizer.threads);
    pool_ = std::make_unique<optim::ThreadPool>(
        config::ResolveThreads("threads=" + std::to_string(requested), requested, rc.limits));
  }

  // Evaluates the rows of `gains` (n x d). Fills J and, when asked, the
  // terms, constraints and status.
  py::dict Evaluate(py::array_t<double, py::array::c_style | py::array::forcecast> gains,
                    bool details) {
    const int d = problem_->Dimension();
    if (gains.ndim() == 1 && gains.shape(0) == d)
      gains = gains.reshape({py::ssize_t{1}, py::ssize_t{d}});
    if (gains.ndim() != 2 || gains.shape(1) != d)
      throw py::value_error("gains: expected an array of shape (n, " + std::to_string(d) +
                            ") in the order " + Join(problem_->ParameterNames()) + ", got shape " +
                            ShapeText(gains));
    const py::ssize_t n = gains.shape(0);
    auto g = gains.unchecked<2>();
    std::vector<Eigen::VectorXd> xs(static_cast<size_t>(n), Eigen::VectorXd(d));
    const std::vector<std::string> names = problem_->ParameterNames();
    for (py::ssize_t i = 0; i < n; ++i)
      for (int k = 0; k < d; ++k) {
        // One rule for inf and NaN: a gain is a finite number (a config and
        // a result.json say the same), whatever the controller would make of it.
        if (!std::isfinite(g(i, k)))
          throw py::value_error(
              "gains[" + std::to_string(i) + ", " + std::to_string(k) + "] (" + names[k] +
              ") = " + py::repr(py::float_(g(i, k))).cast<std::string>() + ": must be finite");
        xs[i][k] = g(i, k);
      }
    std::vector<optim::Evaluation> out(xs.size());
    {
      py::gil_scoped_release release;
      const auto start = std::chrono::steady_clock::now();
      optim::EvaluateOptions options;
      options.pool = pool_.get();
      problem_->EvaluateBatch(xs, out, options);
      last_seconds_ =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    py::array_t<double> J(n);
    auto j = J.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) j(i) = out[i].cost;
    py::dict result;
    result["J"] = J;
    if (!details) return result;
    const std::vector<std::string> terms = problem_->ComponentNames();
    for (size_t t = 0; t < terms.size(); ++t) {
      py::array_t<double> a(n);
      auto m = a.mutable_unchecked<1>();
      for (py::ssize_t i = 0; i < n; ++i)
        m(i) = t < out[i].components.size() ? out[i].components[t] : std::nan("");
      result[py::str(terms[t])] = a;
    }
    const int nc = problem_->NumConstraints();
    py::array_t<double> c({n, static_cast<py::ssize_t>(nc)});
    auto cm = c.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i)
      for (int k = 0; k < nc; ++k) cm(i, k) = out[i].constraints[k];
    result["constraints"] = c;
    py::list status;
    for (const optim::Evaluation& e : out) status.append(optim::ToString(e.status));
    result["status"] = status;
    return result;
  }

  std::vector<std::string> names() const { return problem_->ParameterNames(); }
  std::vector<std::string> constraint_names() const { return problem_->ConstraintNames(); }
  py::array_t<double> lower() const { return ToArray(problem_->LowerBounds()); }
  py::array_t<double> upper() const { return ToArray(problem_->UpperBounds()); }
  py::array_t<double> initial() const { return ToArray(problem_->InitialPoint()); }
  std::vector<bool> log_scale() const {
    std::vector<bool> out;
    for (const TunedGain& g : problem_->gains()) out.push_back(g.log_scale);
    return out;
  }
  int lanes() const { return setup_->evaluator().lanes(); }
  int threads() const { return pool_->NumThreads(); }
  double last_call_seconds() const { return last_seconds_; }

 private:
  static py::array_t<double> ToArray(const Eigen::VectorXd& v) {
    return Vector(std::vector<double>(v.data(), v.data() + v.size()));
  }
  static std::string Join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  // Built once, as tune builds it (jobs/tuning_setup.h).
  std::unique_ptr<jobs::TuningSetup> setup_;
  const TuningProblem* problem_;
  std::unique_ptr<optim::ThreadPool> pool_;
  double last_seconds_ = 0.0;
};

// What a Python objective returned, for a message: its type, and an
// array's shape.
std::string Described(py::handle value) {
  if (value.is_none()) return "None";
  if (py::isinstance<py::array>(value))
    return "an array of shape " + ShapeText(py::reinterpret_borrow<py::array>(value));
  return "a " + TypeName(value);
}

// An unbatched objective's cost: a real number (a Python or numpy number,
// or a 0-d array); anything else, None included, is a TypeError that says
// what came back.
double OneCost(py::handle value) {
  // Kept for the process (released: no decref after the interpreter ends).
  static const py::handle numpy = py::module_::import("numpy").release();
  const bool number =
      !py::isinstance<py::bool_>(value) &&
      (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
       py::isinstance(value, numpy.attr("number")) ||
       (py::isinstance<py::array>(value) && py::reinterpret_borrow<py::array>(value).ndim() == 0));
  if (number) {
    try {
      return py::float_(Object(value)).cast<double>();
    } catch (const py::error_already_set&) {  // a complex number, a 0-d array of text
    }
  }
  throw py::type_error("minimize: fun(x) returned " + Described(value) +
                       "; expected a number (batched=False: fun(x) with x of shape (d,) "
                       "returns one float)");
}

// A Python objective as an optim::Problem. `batched`: fun takes the (n, d)
// batch and returns n costs; otherwise one (d,) point and a float. Python
// runs one call at a time, so the batch is evaluated on the caller with the
// GIL held, whatever the optimiser's thread count.
class PythonProblem : public optim::Problem {
 public:
  PythonProblem(py::function fun, Eigen::VectorXd lower, Eigen::VectorXd upper, bool batched,
                std::vector<std::string> names)
      : fun_(std::move(fun)),
        lower_(std::move(lower)),
        upper_(std::move(upper)),
        batched_(batched),
        names_(std::move(names)) {}

  int Dimension() const override { return static_cast<int>(lower_.size()); }
  Eigen::VectorXd LowerBounds() const override { return lower_; }
  Eigen::VectorXd UpperBounds() const override { return upper_; }
  std::vector<std::string> ParameterNames() const override {
    return names_.empty() ? optim::Problem::ParameterNames() : names_;
  }

  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions&) const override {
    py::gil_scoped_acquire acquire;
    const int d = Dimension();
    const auto n = static_cast<py::ssize_t>(xs.size());
    std::vector<double> costs(xs.size());
    if (batched_) {
      py::array_t<double> batch({n, static_cast<py::ssize_t>(d)});
      auto m = batch.mutable_unchecked<2>();
      for (py::ssize_t i = 0; i < n; ++i)
        for (int k = 0; k < d; ++k) m(i, k) = xs[i][k];
      const py::object returned = fun_(batch);
      const std::string expected = " for a batch of " + std::to_string(n) +
                                   " points; expected n costs, an array of shape (" +
                                   std::to_string(n) +
                                   ",) (batched=True: fun(X) with X of shape (n, d))";
      if (returned.is_none() || py::isinstance<py::str>(returned) ||
          py::isinstance<py::bytes>(returned))
        throw py::type_error("minimize: fun returned " + Described(returned) + expected);
      auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(returned);
      if (!r)
        throw py::type_error("minimize: fun returned " + Described(returned) +
                             ", not an array of numbers," + expected);
      if (r.ndim() != 1 || r.shape(0) != n)
        throw py::value_error("minimize: fun returned an array of shape " + ShapeText(r) +
                              expected);
      for (py::ssize_t i = 0; i < n; ++i) costs[i] = r.at(i);
    } else {
      for (py::ssize_t i = 0; i < n; ++i) {
        py::array_t<double> x(d);
        std::copy(xs[i].data(), xs[i].data() + d, x.mutable_data());
        costs[i] = OneCost(fun_(x));
      }
    }
    for (size_t i = 0; i < xs.size(); ++i) {
      out[i].components.clear();
      out[i].constraints.clear();
      if (std::isfinite(costs[i])) {
        out[i].status = optim::EvaluationStatus::kOk;
        out[i].cost = costs[i];
      } else {
        out[i].status = optim::EvaluationStatus::kDiverged;
        out[i].cost = std::numeric_limits<double>::infinity();
      }
    }
  }

 private:
  py::function fun_;
  Eigen::VectorXd lower_, upper_;
  bool batched_;
  std::vector<std::string> names_;
};

Eigen::VectorXd ToEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

py::dict Minimize(py::function fun, const std::vector<double>& lower,
                  const std::vector<double>& upper, const std::string& optimizer,
                  std::optional<uint64_t> seed, long max_evaluations, bool batched,
                  std::optional<std::vector<double>> x0, std::optional<int> swarm_size,
                  std::vector<std::string> names) {
  if (lower.size() != upper.size() || lower.empty())
    throw py::value_error("bounds: expected d (lower, upper) pairs, d >= 1");
  PythonProblem problem(std::move(fun), ToEigen(lower), ToEigen(upper), batched, std::move(names));
  optim::ValidateProblem(problem);
  optim::OptimizerOptions options;
  options.optimizer = optimizer;
  options.seed = seed;
  options.max_evaluations = max_evaluations;
  options.threads = 1;  // Python evaluates one call at a time
  // The population of either population method: PSO's swarm, CMA-ES's lambda.
  if (swarm_size) options.pso.swarm_size = options.cmaes.population = *swarm_size;
  if (x0) options.initial_points = {ToEigen(*x0)};
  options.callback = [](const optim::Progress&) {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    return false;
  };
  options.Validate(problem.Dimension());
  optim::Result r;
  {
    py::gil_scoped_release release;
    r = optim::Minimize(problem, options);
  }
  py::dict out;
  out["x"] = Vector(std::vector<double>(r.best_x.data(), r.best_x.data() + r.best_x.size()));
  out["fun"] = r.best_cost;
  out["status"] = optim::ToString(r.status);
  out["message"] = r.message;
  out["optimizer"] = r.optimizer;
  out["seed"] = r.seed;
  out["evaluations"] = r.evaluations;
  out["iterations"] = r.iterations;
  std::vector<double> evaluations, best;
  for (const optim::HistoryEntry& h : r.history) {
    evaluations.push_back(static_cast<double>(h.evaluations));
    best.push_back(h.best_cost);
  }
  out["history_evaluations"] = Vector(evaluations).attr("astype")("int64");
  out["history_best"] = Vector(best);
  return out;
}

}  // namespace
}  // namespace quadtune::python

PYBIND11_MODULE(_quadtune, m) {
  using namespace quadtune;
  using namespace quadtune::python;
  m.doc() = "The compiled engine behind the quadtune package (use `import quadtune`).";
  m.attr("__version__") = jobs::Version();
  m.attr("instruction_set") = InstructionSetName();

  // ConfigError is a Python class (quadtune/_errors.py) that parses the
  // location out of the message; the message is the CLI's, word for word.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const config::ConfigError& e) {
      py::object cls = py::module_::import("quadtune._errors").attr("ConfigError");
      PyErr_SetObject(cls.ptr(), cls(e.what()).ptr());
    }
  });

  py::class_<Config>(m, "Config")
      .def_static(
          "load",
          [](std::string path, const std::optional<py::dict>& overrides) {
            return Config::Load(std::move(path), Overrides(overrides));
          },
          py::arg("path"), py::arg("overrides"))
      .def_readonly("path", &Config::path)
      .def_property_readonly("overrides", &Config::OverrideTexts)
      .def_property_readonly("source", [](const Config& c) { return c.rc.source; })
      .def_property_readonly("controller",
                             [](const Config& c) { return ControllerTypeName(c.rc.controller); })
      .def_property_readonly("scenario", [](const Config& c) { return c.rc.scenario.name; })
      .def("to_yaml", [](const Config& c) { return config::EmitYaml(c.rc.resolved); })
      .def("gain_names", [](const Config& c) { return GainNames(c.rc.controller); })
      .def("gain",
           [](const Config& c, const std::string& name) { return GetGain(c.rc.controller, name); })
      .def("tuned_gains",
           [](const Config& c) {
             py::list out;
             for (const TunedGain& g : c.rc.tuning.gains) {
               py::dict d;
               d["name"] = g.name;
               d["lower"] = g.lower;
               d["upper"] = g.upper;
               d["log_scale"] = g.log_scale;
               d["initial"] = g.initial ? py::cast(*g.initial) : py::none();
               out.append(d);
             }
             return out;
           })
      .def_readonly("set_gains", &Config::gains)
      .def("with_gains",
           [](const Config& c, const std::vector<std::pair<std::string, double>>& gains) {
             Config out = c;
             for (const auto& [name, value] : gains) {
               if (!std::isfinite(value))
                 throw config::ConfigError(c.rc.source + ": with_gains: " + name + " = " +
                                           py::repr(py::float_(value)).cast<std::string>() +
                                           ": must be finite");
               try {
                 SetGain(&out.rc.controller, name, value);
               } catch (const std::invalid_argument& e) {
                 throw config::ConfigError(c.rc.source + ": with_gains: " + e.what());
               }
               out.gains.emplace_back(name, value);
             }
             return out;
           });

  m.def("simulate", &Simulate, py::arg("config"));
  m.def("tune", &Tune, py::arg("config"), py::arg("optimizer"), py::arg("seed"),
        py::arg("max_evaluations"), py::arg("threads"), py::arg("lanes"), py::arg("progress"));
  m.def("evaluate", &Evaluate, py::arg("config"), py::arg("gains_file"), py::arg("samples"),
        py::arg("seed"), py::arg("cvar_level"), py::arg("gain_tolerance"),
        py::arg("perturbed_gains"), py::arg("threads"));
  m.def("minimize", &Minimize, py::arg("fun"), py::arg("lower"), py::arg("upper"),
        py::arg("optimizer"), py::arg("seed"), py::arg("max_evaluations"), py::arg("batched"),
        py::arg("x0"), py::arg("swarm_size"), py::arg("names"));
  m.def("optimizer_names", &optim::OptimizerNames);
  m.def("supported_lane_widths", &SupportedLaneWidths);

  py::class_<CostFunction>(m, "CostFunction")
      .def(py::init<const Config&, const std::optional<std::string>&, std::optional<long>,
                    std::optional<int>>(),
           py::arg("config"), py::arg("optimizer"), py::arg("threads"), py::arg("lanes"))
      .def("evaluate", &CostFunction::Evaluate, py::arg("gains"), py::arg("details"))
      .def_property_readonly("names", &CostFunction::names)
      .def_property_readonly("constraint_names", &CostFunction::constraint_names)
      .def_property_readonly("lower", &CostFunction::lower)
      .def_property_readonly("upper", &CostFunction::upper)
      .def_property_readonly("initial", &CostFunction::initial)
      .def_property_readonly("log_scale", &CostFunction::log_scale)
      .def_property_readonly("lanes", &CostFunction::lanes)
      .def_property_readonly("threads", &CostFunction::threads)
      .def_property_readonly("last_call_seconds", &CostFunction::last_call_seconds);
}
