#include "quadtune/config/tuning_config.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <thread>

#include "quadtune/config/internal/validate_at.h"
#include "quadtune/core/format.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/gains.h"

namespace quadtune::config {
namespace {

constexpr long kIntMax = std::numeric_limits<int>::max();

// Each key written in `map` sets the options field of the same name.
std::vector<FieldKey> SameNames(ConfigMap& map) {
  std::vector<FieldKey> keys;
  for (const std::string& key : map.Keys()) keys.push_back({key, &map, key});
  return keys;
}

}  // namespace

WorkloadLimits ReadLimits(ConfigMap m) {
  WorkloadLimits l;
  l.max_swarm_size = m.Integer("max_swarm_size", l.max_swarm_size, 2, kIntMax);
  l.max_steps_per_simulation = m.Integer("max_steps_per_simulation", l.max_steps_per_simulation, 1);
  l.max_recorded_rows = m.Integer("max_recorded_rows", l.max_recorded_rows, 1);
  l.max_threads = m.Integer("max_threads", l.max_threads, 1, kIntMax);
  m.Finish();
  return l;
}

std::string RaiseLimitHint(const std::string& limit_key, long limit) {
  return "more than the limit limits." + limit_key + " = " + std::to_string(limit) +
         " (raise it in the config's limits: section, or with --set limits." + limit_key +
         "=N; see docs/troubleshooting.md)";
}

int ResolveThreads(const std::string& label, long requested, const WorkloadLimits& limits) {
  // Above the cap: the config's own wording, which says how to raise it.
  if (requested > limits.max_threads)
    throw ConfigError(label + ": " + RaiseLimitHint("max_threads", limits.max_threads));
  try {
    return optim::ResolveThreadCount(requested, limits.max_threads);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(label + ": " + e.what());
  }
}

namespace {

// One entry of tuning.requirements: {metric: KEY, min: X} or {metric: KEY, max: X}.
Requirement ReadRequirement(ConfigMap& r, const MetricCatalog& catalog) {
  Requirement q;
  if (!r.Has("metric")) r.Fail("metric", "is required (a metrics.json key or hover.*)");
  q.metric = r.String("metric", "");
  const std::optional<Requirement::Source> source = catalog.SourceOf(q.metric);
  if (!source) {
    const std::string best = ClosestMatch(q.metric, catalog.keys);
    std::string hover;
    for (const std::string& k : catalog.keys)
      if (k.rfind("hover.", 0) == 0) hover += (hover.empty() ? "" : ", ") + k;
    r.Fail("metric", "'" + q.metric + "' is not a metric of this run" +
                         (best.empty() ? "" : " (did you mean '" + best + "'?)") +
                         "; a requirement bounds a number metrics.json holds (dotted key, as "
                         "overshoot_pct.z) or one of " +
                         hover);
  }
  q.source = *source;
  if (const std::string why = NotARequirementBecause(q.metric); !why.empty())
    r.Fail("metric", "cannot be a requirement: " + why);
  if (q.source == Requirement::Source::kHover && !catalog.hover_mismatch.empty())
    r.Fail("metric",
           "cannot be a requirement for this config: " + catalog.hover_mismatch +
               "; gains it calls stable may diverge in the run. Bound what the run shows instead: "
               "settling_time_s.* (a run that diverges never settles), "
               "overshoot_pct.* or the controller's tracking errors");
  const bool has_min = r.Has("min"), has_max = r.Has("max");
  if (has_min == has_max) r.Fail(has_min ? "max" : "metric", "give exactly one of min and max");
  q.bound = has_min ? Requirement::Bound::kMin : Requirement::Bound::kMax;
  q.limit = r.RequiredNumber(has_min ? "min" : "max");
  r.Ignore(has_min ? "max" : "min");
  r.Finish();
  return q;
}

}  // namespace

TuningConfig ReadTuning(ConfigMap m, const ControllerSpec& spec, const WorkloadLimits& limits,
                        const std::function<MetricCatalog()>& metrics) {
  TuningConfig t;
  t.present = true;
  optim::OptimizerOptions& o = t.optimizer;
  o.optimizer = m.Choice("optimizer", "pso", optim::OptimizerNames());
  o.seed = static_cast<uint64_t>(m.Integer("seed", 1, 0));
  const long threads = m.Integer("threads", 0, 0);
  if (threads > limits.max_threads)
    m.Fail("threads", RaiseLimitHint("max_threads", limits.max_threads));
  o.threads = static_cast<int>(threads);
  o.max_evaluations = m.Integer("max_evaluations", 3000, 1);
  o.max_iterations = m.Integer("max_iterations", 0, 0);
  if (m.Has("target_cost"))
    o.target_cost = m.Number("target_cost", 0.0);
  else
    m.Ignore("target_cost");
  t.cost_kind = m.Choice("cost_kind", "auto", {"auto", "thesis", "itae"});

  const std::vector<std::string> known = GainNames(spec);
  for (ConfigMap& g : m.MapList("gains")) {
    TunedGain tg;
    if (!g.Has("name")) g.Fail("name", "is required");
    tg.name = g.String("name", "");
    if (std::find(known.begin(), known.end(), tg.name) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      g.Fail("name", "is not a gain of this controller; known gains: " + list);
    }
    tg.lower = g.RequiredNumber("lower");
    tg.upper = g.RequiredNumber("upper");
    if (!(tg.lower < tg.upper)) g.Fail("upper", "must be > lower (" + FormatDouble(tg.lower) + ")");
    // Every gain entry must stay strictly positive (the Lyapunov requirement
    // of ROAC and GAC, and a stable PD loop); k_Delta = 0 only switches GAC's
    // adaptation off.
    if (tg.name == "k_Delta" ? tg.lower < 0.0 : !(tg.lower > 0.0))
      g.Fail("lower", tg.name == "k_Delta"
                          ? "must be >= 0"
                          : "must be > 0: every gain entry stays strictly positive");
    if (tg.name == "c_fraction" && !(tg.upper < 1.0))
      g.Fail("upper", "must be < 1 (c = c_fraction * c_max)");
    tg.log_scale = g.Choice("scale", "linear", {"linear", "log"}) == "log";
    // The rule is optim's (ParameterTransform enforces it); here it is only
    // located at the key and said in the config's words.
    const optim::Scale scale = tg.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear;
    if (!optim::ScaleBoundRule(scale, tg.lower).empty())
      g.Fail("lower", "must be > 0 for scale: log");
    // The optimiser searches [lower, upper] (or its log10, always
    // representable): refused here, at the bound of larger magnitude, what
    // the optimisers would refuse (optim::SearchIntervalRule) after `tune`
    // made its output folder.
    const double search_lower = tg.log_scale ? std::log10(tg.lower) : tg.lower;
    const double search_upper = tg.log_scale ? std::log10(tg.upper) : tg.upper;
    if (const std::string rule = optim::SearchIntervalRule(search_lower, search_upper);
        !rule.empty())
      g.Fail(std::fabs(tg.lower) > std::fabs(tg.upper) ? "lower" : "upper",
             "[lower, upper] is no search interval: " + rule +
                 (tg.lower > 0.0 ? " (a gain spanning that many decades is searched with "
                                   "scale: log)"
                                 : ""));
    if (g.Has("initial")) {
      tg.initial = g.Number("initial", 0.0, Range::Closed(tg.lower, tg.upper));
    } else {
      g.Ignore("initial");
    }
    g.Finish();
    for (const TunedGain& prev : t.gains)
      if (prev.name == tg.name) g.Fail("name", "is listed twice");
    t.gains.push_back(tg);
  }
  if (t.present && t.gains.empty()) m.Fail("gains", "must list at least one gain");

  if (m.Has("requirements")) {
    std::vector<ConfigMap> entries = m.MapList("requirements");
    if (!entries.empty() && !metrics) m.Fail("requirements", "cannot be checked here");
    const MetricCatalog catalog = entries.empty() ? MetricCatalog{} : metrics();
    for (ConfigMap& r : entries) t.requirements.push_back(ReadRequirement(r, catalog));
  } else {
    m.Ignore("requirements");
  }

  ConfigMap rb = m.Map("robust");
  GainTolerance& robust = t.robust;
  robust.gain_tolerance = rb.Number("gain_tolerance", 0.0);
  const std::string members = rb.Choice("members", "auto", {"auto", "corners", "samples"});
  robust.members = members == "corners"   ? GainTolerance::Members::kCorners
                   : members == "samples" ? GainTolerance::Members::kSamples
                                          : GainTolerance::Members::kAuto;
  robust.samples = static_cast<int>(rb.Integer("samples", robust.samples, 1, kIntMax));
  robust.sample = rb.Choice("sample", "sign", {"sign", "uniform"}) == "uniform"
                      ? GainTolerance::Sample::kUniform
                      : GainTolerance::Sample::kSign;
  robust.seed = static_cast<uint64_t>(rb.Integer("seed", 1, 0));
  rb.Finish();
  ValidateAt(rb, SameNames(rb),
             [&robust, &t] { robust.Validate(static_cast<int>(t.gains.size())); });
  // Off, the resolved form leaves the section out, as it was before the
  // section existed.
  if (!robust.active()) m.Drop("robust");

  ConfigMap p = m.Map("pso");
  optim::PsoOptions& pso = o.pso;
  // Two particles at least, so that they have someone to learn from.
  const long swarm = p.Integer("swarm_size", pso.swarm_size, 2);
  if (swarm > limits.max_swarm_size)
    p.Fail("swarm_size", RaiseLimitHint("max_swarm_size", limits.max_swarm_size));
  pso.swarm_size = static_cast<int>(swarm);
  pso.velocity_rule =
      p.Choice("velocity_rule", "constriction", {"constriction", "inertia"}) == "constriction"
          ? optim::PsoOptions::VelocityRule::kConstriction
          : optim::PsoOptions::VelocityRule::kInertia;
  // PsoOptions::Validate checks the inertia weights ([0, 1)) only for the
  // inertia rule, where they are used; the reader keeps them >= 0 for the other.
  const Range inertia = pso.velocity_rule == optim::PsoOptions::VelocityRule::kInertia
                            ? Range::Any()
                            : Range::NonNegative();
  pso.inertia_start = p.Number("inertia_start", pso.inertia_start, inertia);
  pso.inertia_end = p.Number("inertia_end", pso.inertia_end, inertia);
  pso.cognitive = p.Number("cognitive", pso.cognitive);
  pso.social = p.Number("social", pso.social);
  // Validate's rule too, placed here at the key the config wrote, in the
  // config's words.
  if (pso.cognitive >= 0.0 && pso.social >= 0.0 &&
      pso.velocity_rule == optim::PsoOptions::VelocityRule::kConstriction &&
      !(pso.cognitive + pso.social > 4.0)) {
    p.Fail(p.Has("social") || !p.Has("cognitive") ? "social" : "cognitive",
           "cognitive + social = " + FormatDouble(pso.cognitive + pso.social) +
               " must be > 4 for velocity_rule: constriction");
  }
  pso.topology = p.Choice("topology", "global", {"global", "ring"}) == "global"
                     ? optim::PsoOptions::Topology::kGlobal
                     : optim::PsoOptions::Topology::kRing;
  pso.ring_neighbours =
      static_cast<int>(p.Integer("ring_neighbours", pso.ring_neighbours, 1, kIntMax));
  pso.max_velocity_fraction = p.Number("max_velocity_fraction", pso.max_velocity_fraction);
  pso.boundary = p.Choice("boundary", "reflect", {"reflect", "absorb"}) == "reflect"
                     ? optim::PsoOptions::Boundary::kReflect
                     : optim::PsoOptions::Boundary::kAbsorb;
  pso.initialization =
      p.Choice("initialization", "latin_hypercube", {"latin_hypercube", "uniform"}) == "uniform"
          ? optim::PsoOptions::Initialization::kUniform
          : optim::PsoOptions::Initialization::kLatinHypercube;
  pso.stall_iterations =
      static_cast<int>(p.Integer("stall_iterations", pso.stall_iterations, 0, kIntMax));
  pso.stall_relative_tolerance = p.Number("stall_relative_tolerance", pso.stall_relative_tolerance);
  p.Finish();
  // The ranges above are PsoOptions::Validate's.
  if (m.Has("pso") || o.optimizer == "pso") ValidateAt(p, SameNames(p), [&pso] { pso.Validate(); });
  // The resolved form holds only the chosen optimiser's section (config_tree.h).
  if (o.optimizer != "pso") m.Drop("pso");

  ConfigMap c = m.Map("cmaes");
  optim::CmaesOptions& cmaes = o.cmaes;
  // 0: the default 4 + floor(3 ln n); else two at least (mu = lambda / 2).
  const long population = c.Integer("population", cmaes.population, 0);
  if (population > limits.max_swarm_size)
    c.Fail("population", RaiseLimitHint("max_swarm_size", limits.max_swarm_size));
  cmaes.population = static_cast<int>(population);
  cmaes.initial_sigma = c.Number("initial_sigma", cmaes.initial_sigma);
  cmaes.active = c.Bool("active", cmaes.active);
  cmaes.boundary = c.Choice("boundary", "reflect", {"reflect", "resample"}) == "reflect"
                       ? optim::CmaesOptions::Boundary::kReflect
                       : optim::CmaesOptions::Boundary::kResample;
  cmaes.restarts = static_cast<int>(c.Integer("restarts", cmaes.restarts, 0, kIntMax));
  cmaes.tol_fun = c.Number("tol_fun", cmaes.tol_fun);
  cmaes.tol_x = c.Number("tol_x", cmaes.tol_x);
  cmaes.max_condition = c.Number("max_condition", cmaes.max_condition);
  c.Finish();
  // The ranges above are CmaesOptions::Validate's.
  if (m.Has("cmaes") || o.optimizer == "cmaes")
    ValidateAt(c, SameNames(c), [&cmaes] { cmaes.Validate(); });
  if (o.optimizer != "cmaes") m.Drop("cmaes");

  ConfigMap n = m.Map("nlopt");
  o.nlopt.local_algorithm = n.String("local_algorithm", o.nlopt.local_algorithm);
  o.nlopt.starts = static_cast<int>(n.Integer("starts", o.nlopt.starts, 1, kIntMax));
  o.nlopt.x_relative_tolerance = n.Number("x_relative_tolerance", o.nlopt.x_relative_tolerance);
  o.nlopt.f_relative_tolerance = n.Number("f_relative_tolerance", o.nlopt.f_relative_tolerance);
  o.nlopt.initial_step_fraction = n.Number("initial_step_fraction", o.nlopt.initial_step_fraction);
  o.nlopt.population = static_cast<int>(n.Integer("population", o.nlopt.population, 0, kIntMax));
  n.Finish();
  if (m.Has("nlopt") || o.optimizer.rfind("nlopt:", 0) == 0) {
    optim::NloptOptions chosen = o.nlopt;
    if (o.optimizer.rfind("nlopt:", 0) == 0) chosen.algorithm = o.optimizer.substr(6);
    // The ranges above are NloptOptions::Validate's.
    std::vector<FieldKey> keys = SameNames(n);
    keys.push_back({"algorithm", &m, "optimizer"});
    ValidateAt(n, keys, [&chosen] { chosen.Validate(); });
  }
  if (o.optimizer.rfind("nlopt:", 0) != 0) m.Drop("nlopt");

  ConfigMap ip = m.Map("ipopt");
  o.ipopt.starts = static_cast<int>(ip.Integer("starts", o.ipopt.starts, 1, kIntMax));
  o.ipopt.finite_difference_relative_step =
      ip.Number("finite_difference_relative_step", o.ipopt.finite_difference_relative_step);
  o.ipopt.tolerance = ip.Number("tolerance", o.ipopt.tolerance);
  {
    // Passed to Ipopt as written: integers as integers, other numbers as
    // reals, anything else as a string.
    ConfigMap opts = ip.Map("options");
    for (const std::string& key : opts.Keys()) {
      // Typed by its text, as the resolved form writes it back: a tag
      // (`!!str 5`) could not be honoured on the way to Ipopt and back.
      opts.RefuseTag(*opts.Raw(key), opts.KeyPath(key));
      const std::string text = opts.String(key, "");
      char* end = nullptr;
      const long as_int = std::strtol(text.c_str(), &end, 10);
      if (!text.empty() && *end == '\0') {
        o.ipopt.ipopt_options[key] = static_cast<int>(as_int);
        continue;
      }
      const double as_double = std::strtod(text.c_str(), &end);
      if (!text.empty() && *end == '\0')
        o.ipopt.ipopt_options[key] = as_double;
      else
        o.ipopt.ipopt_options[key] = text;
    }
    opts.Finish();
  }
  ip.Finish();
  // The ranges above are IpoptOptions::Validate's.
  if (m.Has("ipopt") || o.optimizer == "ipopt")
    ValidateAt(ip, SameNames(ip), [&o] { o.ipopt.Validate(); });
  if (o.optimizer != "ipopt") m.Drop("ipopt");
  m.Finish();
  // Everything above is checked at its key; this is the backstop, so that
  // `quadtune tune` never fails on its options after making its output folder.
  optim::OptimizerOptions resolved = o;
  if (resolved.threads == 0)
    resolved.threads = 1;  // 0 = every hardware thread, resolved at run time
  // With the dimension, so that budget rules (Ipopt's starts * (2 n + 1) <=
  // max_evaluations) are refused here, located at the optimiser's section.
  std::vector<FieldKey> run_keys = SameNames(m);
  run_keys.push_back({"algorithm", &m, "optimizer"});
  try {
    resolved.Validate(static_cast<int>(t.gains.size()));
  } catch (const CheckError& e) {
    if (e.struct_name() == "IpoptOptions") FailAtKey(e, SameNames(ip), ip);
    if (e.struct_name() == "NloptOptions") FailAtKey(e, SameNames(n), n);
    if (e.struct_name() == "PsoOptions") FailAtKey(e, SameNames(p), p);
    if (e.struct_name() == "CmaesOptions") FailAtKey(e, SameNames(c), c);
    FailAtKey(e, run_keys, m);
  }
  return t;
}

CostKind ResolveCostKind(const std::string& cost_kind, const std::string& optimizer) {
  if (cost_kind == "thesis") return CostKind::kThesis;
  if (cost_kind == "itae") return CostKind::kItae;
  const bool local = optimizer == "ipopt" || optimizer.rfind("nlopt:LN_", 0) == 0;
  return local ? CostKind::kItae : CostKind::kThesis;
}

}  // namespace quadtune::config
