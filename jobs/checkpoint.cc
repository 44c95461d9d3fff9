#include "quadtune/jobs/checkpoint.h"

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "quadtune/config/config_tree.h"
#include "quadtune/core/format.h"
#include "quadtune/jobs/digest.h"
#include "quadtune/optim/problem.h"
#include "quadtune/optim/run_tracker.h"

namespace quadtune::jobs {
namespace {

// Doubles as text: shortest round trip, and inf / nan spelled out (JSON has
// no literal for them, and an infeasible point's cost is +inf).
nlohmann::ordered_json D(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return FormatDouble(v);
}
[[noreturn]] void Bad(const std::string& field, const std::string& rule) {
  throw std::runtime_error(field + ": " + rule);
}

// A double written by D: its shortest text, or nan / inf / -inf. Anything
// else (a JSON number, trailing characters) is refused, naming `field`.
double FromD(const nlohmann::json& j, const std::string& field) {
  if (!j.is_string()) Bad(field, "expected a number written as text, got " + j.dump());
  const std::string s = j.get<std::string>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) Bad(field, "'" + s + "' is not a number");
  return v;
}

const nlohmann::json& At(const nlohmann::json& j, const std::string& key,
                         const std::string& field) {
  if (!j.is_object() || !j.contains(key)) Bad(field + key, "missing");
  return j[key];
}

const nlohmann::json& Array(const nlohmann::json& j, const std::string& field) {
  if (!j.is_array()) Bad(field, "expected a list, got " + j.dump().substr(0, 40));
  return j;
}

// An integer count: a JSON integer within int64 (a float or a huge value
// would be cast with undefined behaviour).
int64_t Count(const nlohmann::json& j, const std::string& field) {
  if (j.is_number_unsigned() &&
      j.get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
    Bad(field, j.dump() + " exceeds the int64 range");
  if (!j.is_number_integer()) Bad(field, "expected an integer, got " + j.dump().substr(0, 40));
  return j.get<int64_t>();
}

nlohmann::ordered_json Vec(const Eigen::VectorXd& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(D(v[i]));
  return a;
}
Eigen::VectorXd FromVec(const nlohmann::json& j, const std::string& field) {
  Array(j, field);
  Eigen::VectorXd v(j.size());
  for (size_t i = 0; i < j.size(); ++i) v[i] = FromD(j[i], field + "[" + std::to_string(i) + "]");
  return v;
}
nlohmann::ordered_json Doubles(const std::vector<double>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (double x : v) a.push_back(D(x));
  return a;
}
std::vector<double> FromDoubles(const nlohmann::json& j, const std::string& field) {
  std::vector<double> v;
  for (const auto& x : Array(j, field))
    v.push_back(FromD(x, field + "[" + std::to_string(v.size()) + "]"));
  return v;
}
nlohmann::ordered_json Eval(const optim::Evaluation& e) {
  return {{"status", static_cast<int>(e.status)},
          {"cost", D(e.cost)},
          {"components", Doubles(e.components)},
          {"constraints", Doubles(e.constraints)}};
}
optim::Evaluation FromEval(const nlohmann::json& j, const std::string& field) {
  optim::Evaluation e;
  const int64_t status = Count(At(j, "status", field + "."), field + ".status");
  if (status < static_cast<int>(optim::EvaluationStatus::kNotEvaluated) ||
      status > static_cast<int>(optim::EvaluationStatus::kDiverged))
    Bad(field + ".status", std::to_string(status) + " is not an evaluation status (0 to 3)");
  e.status = static_cast<optim::EvaluationStatus>(status);
  e.cost = FromD(At(j, "cost", field + "."), field + ".cost");
  e.components = FromDoubles(At(j, "components", field + "."), field + ".components");
  e.constraints = FromDoubles(At(j, "constraints", field + "."), field + ".constraints");
  return e;
}

}  // namespace

nlohmann::ordered_json PsoStateToJson(const optim::PsoState& s) {
  nlohmann::ordered_json j;
  j["kind"] = "quadtune-pso-checkpoint";
  j["iteration"] = s.iteration;
  j["evaluations"] = s.evaluations;
  j["stall_iterations"] = s.stall_iterations;
  auto vecs = [](const std::vector<Eigen::VectorXd>& v) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& x : v) a.push_back(Vec(x));
    return a;
  };
  j["positions"] = vecs(s.positions);
  j["velocities"] = vecs(s.velocities);
  j["personal_best_positions"] = vecs(s.personal_best_positions);
  nlohmann::ordered_json pb = nlohmann::ordered_json::array();
  for (const auto& e : s.personal_best) pb.push_back(Eval(e));
  j["personal_best"] = pb;
  j["best_position"] = Vec(s.best_position);
  j["best"] = Eval(s.best);
  nlohmann::ordered_json h = nlohmann::ordered_json::array();
  for (const auto& e : s.history) h.push_back({e.evaluations, e.iteration, D(e.best_cost)});
  j["history"] = h;
  j["rng_state"] = s.rng_state;
  return j;
}

optim::PsoState PsoStateFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("kind") || j["kind"] != "quadtune-pso-checkpoint")
    throw std::runtime_error("not a quadtune PSO checkpoint (no kind: quadtune-pso-checkpoint)");
  optim::PsoState s;
  s.iteration = Count(At(j, "iteration", ""), "iteration");
  s.evaluations = Count(At(j, "evaluations", ""), "evaluations");
  s.stall_iterations = Count(At(j, "stall_iterations", ""), "stall_iterations");
  auto vecs = [&](const char* key, std::vector<Eigen::VectorXd>* out) {
    for (const auto& x : Array(At(j, key, ""), key))
      out->push_back(FromVec(x, std::string(key) + "[" + std::to_string(out->size()) + "]"));
  };
  vecs("positions", &s.positions);
  vecs("velocities", &s.velocities);
  vecs("personal_best_positions", &s.personal_best_positions);
  for (const auto& e : Array(At(j, "personal_best", ""), "personal_best"))
    s.personal_best.push_back(
        FromEval(e, "personal_best[" + std::to_string(s.personal_best.size()) + "]"));
  s.best_position = FromVec(At(j, "best_position", ""), "best_position");
  s.best = FromEval(At(j, "best", ""), "best");
  for (const auto& h : Array(At(j, "history", ""), "history")) {
    const std::string f = "history[" + std::to_string(s.history.size()) + "]";
    if (!h.is_array() || h.size() != 3) Bad(f, "expected [evaluations, iteration, best cost]");
    s.history.push_back({Count(h[0], f + "[0]"), Count(h[1], f + "[1]"), FromD(h[2], f + "[2]")});
  }
  const nlohmann::json& rng = At(j, "rng_state", "");
  if (!rng.is_string()) Bad("rng_state", "expected the random engine's state as text");
  s.rng_state = rng.get<std::string>();
  return s;
}

nlohmann::ordered_json CheckpointToJson(const optim::PsoState& state,
                                        const CheckpointConfig& config) {
  const nlohmann::ordered_json body = PsoStateToJson(state);
  nlohmann::ordered_json j;
  j["kind"] = body["kind"];
  j["config"] = {{"sha256", config.sha256},
                 {"seed", config.seed ? nlohmann::ordered_json(*config.seed) : nullptr},
                 {"optimizer", config.optimizer},
                 {"max_evaluations", config.max_evaluations},
                 {"resolved_yaml", config.resolved_yaml}};
  for (const auto& [key, value] : body.items())
    if (key != "kind") j[key] = value;
  return j;
}

CheckpointConfig CheckpointConfigFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("config"))
    Bad("config",
        "missing: the checkpoint does not record the config it was written for (an older "
        "quadtune wrote it), so a resume cannot tell whether config.resolved.yaml still holds; "
        "start the run again");
  const nlohmann::json& c = j["config"];
  auto text = [&c](const char* key) {
    const nlohmann::json& v = At(c, key, "config.");
    if (!v.is_string())
      Bad(std::string("config.") + key, "expected text, got " + v.dump().substr(0, 40));
    return v.get<std::string>();
  };
  CheckpointConfig out;
  out.resolved_yaml = text("resolved_yaml");
  out.sha256 = text("sha256");
  out.optimizer = text("optimizer");
  const nlohmann::json& seed = At(c, "seed", "config.");
  if (!seed.is_null()) {
    if (!seed.is_number_unsigned()) Bad("config.seed", "expected an unsigned integer or null");
    out.seed = seed.get<uint64_t>();
  }
  out.max_evaluations = Count(At(c, "max_evaluations", "config."), "config.max_evaluations");
  // The digest guards the text: a checkpoint edited by hand is not trusted.
  if (Sha256Hex(out.resolved_yaml) != out.sha256)
    Bad("config.sha256", "does not match config.resolved_yaml (the checkpoint was altered)");
  return out;
}

namespace {

// A value as a message shows it: one line, shortened.
std::string Shown(const config::ConfigValue& v) {
  std::string text = config::RenderFlow(v);
  if (text.size() > 80) text = text.substr(0, 77) + "...";
  return text;
}

bool MayChange(const std::string& key) {
  for (const char* k : kResumeMayChange)
    if (key == k) return true;
  return false;
}

// The first key at which the resolved trees `was` and `now` differ, in
// `was`'s order ("" where they agree), with each side as a message shows it.
struct Difference {
  std::string key, was, now;
};
std::optional<Difference> FirstDifference(const config::ConfigValue& was,
                                          const config::ConfigValue& now, const std::string& key) {
  using Kind = config::ConfigValue::Kind;
  if (MayChange(key)) return std::nullopt;
  auto whole = [&] { return Difference{key, key + " = " + Shown(was), key + " = " + Shown(now)}; };
  if (was.kind != now.kind) return whole();
  if (was.kind == Kind::kScalar && was.scalar != now.scalar) return whole();
  if (was.kind == Kind::kSequence) {
    if (was.sequence.size() != now.sequence.size()) return whole();
    for (size_t i = 0; i < was.sequence.size(); ++i)
      if (auto d = FirstDifference(was.sequence[i], now.sequence[i],
                                   key + "[" + std::to_string(i) + "]"))
        return d;
  }
  if (was.kind == Kind::kMap) {
    auto child = [&key](const std::string& k) { return key.empty() ? k : key + "." + k; };
    for (const config::ConfigEntry& e : was.map) {
      const std::string k = child(e.first);
      const config::ConfigValue* other = now.Find(e.first);
      if (!other) {
        if (MayChange(k)) continue;
        return Difference{k, k + " = " + Shown(e.second), "no " + k};
      }
      if (auto d = FirstDifference(e.second, *other, k)) return d;
    }
    for (const config::ConfigEntry& e : now.map) {
      const std::string k = child(e.first);
      if (!was.Find(e.first) && !MayChange(k))
        return Difference{k, "no " + k, k + " = " + Shown(e.second)};
    }
  }
  return std::nullopt;
}

}  // namespace

void CheckCheckpointConfig(const CheckpointConfig& recorded, const std::string& resolved_yaml_now,
                           const std::string& checkpoint_file, const std::string& config_file) {
  if (Sha256Hex(resolved_yaml_now) == recorded.sha256) return;
  config::ConfigValue was, now;
  try {
    was =
        config::ParseConfigText(recorded.resolved_yaml, checkpoint_file + " config.resolved_yaml");
    now = config::ParseConfigText(resolved_yaml_now, config_file);
  } catch (const config::ConfigError& e) {
    throw config::ConfigError(checkpoint_file + ": its config cannot be compared: " + e.what());
  }
  const std::optional<Difference> d = FirstDifference(was, now, "");
  if (!d) return;  // only what a resume may change differs
  throw config::ConfigError(
      checkpoint_file + ": written for " + d->was + ", but " + config_file +
      " with this command's options now gives " + d->now +
      ": --resume continues only the run its checkpoint came from (restore the config, or "
      "start a new run)");
}

namespace {

template <typename T>
[[noreturn]] void Invalid(const std::string& field, const T& value, const std::string& rule) {
  std::ostringstream os;
  os << field << " = " << value << ": " << rule;
  throw std::invalid_argument(os.str());
}

bool SameDouble(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool SameEvaluation(const optim::Evaluation& a, const optim::Evaluation& b) {
  if (a.status != b.status || !SameDouble(a.cost, b.cost) ||
      a.constraints.size() != b.constraints.size())
    return false;
  for (size_t k = 0; k < a.constraints.size(); ++k)
    if (!SameDouble(a.constraints[k], b.constraints[k])) return false;
  return true;
}

void CheckEvaluation(const optim::Evaluation& e, const std::string& field, int num_constraints) {
  using optim::EvaluationStatus;
  if (e.status == EvaluationStatus::kNotEvaluated)
    Invalid(field + ".status", 0, "a point the run evaluated cannot be 'not evaluated'");
  if (e.status == EvaluationStatus::kOk && !std::isfinite(e.cost))
    Invalid(field + ".cost", e.cost, "must be finite for status ok");
  if (e.status != EvaluationStatus::kOk && !(e.cost == INFINITY || std::isfinite(e.cost)))
    Invalid(field + ".cost", e.cost, "must be finite or inf");
  if (static_cast<int>(e.constraints.size()) != num_constraints)
    Invalid(field + ".constraints", "a list of " + std::to_string(e.constraints.size()),
            "must hold one value per constraint (" + std::to_string(num_constraints) + ")");
  for (size_t k = 0; k < e.constraints.size(); ++k)
    if (std::isnan(e.constraints[k]))
      Invalid(field + ".constraints[" + std::to_string(k) + "]", "nan", "must be a number");
  if (e.status == EvaluationStatus::kOk)
    for (size_t k = 0; k < e.components.size(); ++k)
      if (!std::isfinite(e.components[k]))
        Invalid(field + ".components[" + std::to_string(k) + "]", e.components[k],
                "must be finite for status ok");
}

void CheckPoints(const std::vector<Eigen::VectorXd>& xs, const std::string& field,
                 const CheckpointShape& shape, bool velocities) {
  const Eigen::Index n = shape.lower.size();
  if (xs.size() != static_cast<size_t>(shape.swarm_size))
    Invalid(field, "a list of " + std::to_string(xs.size()),
            "must hold one entry per particle (tuning.pso.swarm_size = " +
                std::to_string(shape.swarm_size) + ")");
  for (size_t i = 0; i < xs.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    if (xs[i].size() != n)
      Invalid(f, "a list of " + std::to_string(xs[i].size()),
              "must hold one value per tuned gain (" + std::to_string(n) + ")");
    for (Eigen::Index d = 0; d < n; ++d) {
      const double x = xs[i][d];
      const std::string fd = f + "[" + std::to_string(d) + "]";
      if (!std::isfinite(x)) Invalid(fd, x, "must be finite");
      if (velocities) {
        // The same product PSO clamps with, and a hair of slack for it.
        const double limit = shape.max_velocity_fraction * (shape.upper[d] - shape.lower[d]);
        if (std::fabs(x) > limit * (1 + 1e-12))
          Invalid(fd, FormatDouble(x), "exceeds the velocity limit " + FormatDouble(limit));
      } else if (!(x >= shape.lower[d] && x <= shape.upper[d])) {
        Invalid(fd, FormatDouble(x),
                "lies outside the search box [" + FormatDouble(shape.lower[d]) + ", " +
                    FormatDouble(shape.upper[d]) + "]");
      }
    }
  }
}

}  // namespace

void ValidatePsoState(const optim::PsoState& s, const CheckpointShape& shape) {
  const int64_t swarm = shape.swarm_size;
  if (s.iteration < 1)
    Invalid("iteration", s.iteration, "must be >= 1 (the initial swarm is generation 1)");
  if (s.evaluations < 0) Invalid("evaluations", s.evaluations, "must be >= 0");
  int64_t expected = 0, next = 0;
  if (__builtin_mul_overflow(s.iteration, swarm, &expected))
    Invalid("iteration", s.iteration, "times the swarm size overflows the evaluation count");
  if (s.evaluations != expected)
    Invalid("evaluations", s.evaluations,
            "must be iteration * swarm_size = " + std::to_string(s.iteration) + " * " +
                std::to_string(swarm) + " = " + std::to_string(expected) +
                " (every generation evaluates the whole swarm)");
  if (s.evaluations > shape.max_evaluations)
    Invalid("evaluations", s.evaluations,
            "exceeds tuning.max_evaluations = " + std::to_string(shape.max_evaluations) +
                " (raise it with --max-evals)");
  if (__builtin_add_overflow(s.evaluations, swarm, &next))
    Invalid("evaluations", s.evaluations, "plus one generation overflows the evaluation count");
  if (s.stall_iterations < 0 || s.stall_iterations >= s.iteration)
    Invalid("stall_iterations", s.stall_iterations,
            "must be in [0, iteration - 1 = " + std::to_string(s.iteration - 1) + "]");
  if (s.history.size() != static_cast<size_t>(s.iteration))
    Invalid("history", "a list of " + std::to_string(s.history.size()),
            "must hold one entry per generation (iteration = " + std::to_string(s.iteration) + ")");
  for (size_t k = 0; k < s.history.size(); ++k) {
    const optim::HistoryEntry& h = s.history[k];
    const std::string f = "history[" + std::to_string(k) + "]";
    if (h.iteration != static_cast<int64_t>(k) + 1)
      Invalid(f + "[1]", h.iteration, "must be " + std::to_string(k + 1));
    if (h.evaluations != (static_cast<int64_t>(k) + 1) * swarm)
      Invalid(f + "[0]", h.evaluations,
              "must be " + std::to_string((static_cast<int64_t>(k) + 1) * swarm));
    if (std::isnan(h.best_cost) || h.best_cost == -INFINITY)
      Invalid(f + "[2]", h.best_cost, "must be a cost or inf");
    if (k > 0 && h.best_cost > s.history[k - 1].best_cost)
      Invalid(f + "[2]", FormatDouble(h.best_cost),
              "a best cost cannot rise (it was " + FormatDouble(s.history[k - 1].best_cost) + ")");
  }
  CheckPoints(s.positions, "positions", shape, false);
  CheckPoints(s.velocities, "velocities", shape, true);
  CheckPoints(s.personal_best_positions, "personal_best_positions", shape, false);
  CheckPoints({s.best_position}, "best_position", CheckpointShape{1, shape.lower, shape.upper},
              false);
  if (s.personal_best.size() != static_cast<size_t>(swarm))
    Invalid("personal_best", "a list of " + std::to_string(s.personal_best.size()),
            "must hold one entry per particle (" + std::to_string(swarm) + ")");
  for (size_t i = 0; i < s.personal_best.size(); ++i)
    CheckEvaluation(s.personal_best[i], "personal_best[" + std::to_string(i) + "]",
                    shape.num_constraints);
  CheckEvaluation(s.best, "best", shape.num_constraints);
  const bool feasible = optim::TotalViolation(s.best.constraints) <= shape.constraint_tolerance;
  const double recorded =
      feasible && s.best.status == optim::EvaluationStatus::kOk ? s.best.cost : INFINITY;
  if (!SameDouble(s.history.back().best_cost, recorded))
    Invalid("best.cost", FormatDouble(s.best.cost),
            "does not match the last history entry's best cost " +
                FormatDouble(s.history.back().best_cost));
  // The run's best is one of the personal bests (the particle that found it
  // kept it) and none of them is better.
  bool found = false;
  for (size_t i = 0; i < s.personal_best.size(); ++i) {
    if (optim::DebBetter(s.personal_best[i], s.best, shape.constraint_tolerance))
      Invalid("best.cost", FormatDouble(s.best.cost),
              "personal_best[" + std::to_string(i) + "] is better (" +
                  FormatDouble(s.personal_best[i].cost) + "): the best does not match the swarm");
    found = found || (s.personal_best_positions[i] == s.best_position &&
                      SameEvaluation(s.personal_best[i], s.best));
  }
  if (!found)
    Invalid("best_position", "a point",
            "is no particle's personal best with the same evaluation: the best does not match the "
            "swarm");
  std::istringstream rng_in(s.rng_state);
  std::mt19937_64 rng;
  rng_in >> rng;
  if (!rng_in)
    Invalid("rng_state", "'" + s.rng_state.substr(0, 20) + "...'",
            "is not a std::mt19937_64 state");
}

}  // namespace quadtune::jobs
