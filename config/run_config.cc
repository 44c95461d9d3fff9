#include "config/run_config.h"

#include <cmath>
#include <sstream>

#include "config/controller_configs.h"
#include "config/cost_config.h"
#include "core/format.h"

namespace quadtune::config {
namespace {

constexpr double kDeg = M_PI / 180.0;

Vec3<double> ReadVec3(ConfigMap& m, const std::string& key, const Vec3<double>& def,
                      double scale = 1.0) {
  const std::vector<double> v = m.Numbers(key, {def.x / scale, def.y / scale, def.z / scale}, 3);
  return {v[0] * scale, v[1] * scale, v[2] * scale};
}

// Reads `name` or `name_deg` (exactly one may be given).
Vec3<double> ReadAngles(ConfigMap& m, const std::string& name, const Vec3<double>& def) {
  if (m.Has(name) && m.Has(name + "_deg"))
    m.Fail(name, "give either " + name + " or " + name + "_deg, not both");
  if (m.Has(name)) {
    m.Ignore(name + "_deg");
    return ReadVec3(m, name, def);
  }
  m.Ignore(name);
  return ReadVec3(m, name + "_deg", def, kDeg);
}

void ReadSimulation(ConfigMap m, SimulationOptions* o, const WorkloadLimits& limits) {
  o->time_step = m.Number("time_step", o->time_step, Range::Positive());
  o->horizon = m.Number("horizon", o->horizon, Range::Positive());
  if (o->time_step > o->horizon)
    m.Fail("time_step", "must not exceed simulation.horizon (" + FormatDouble(o->horizon) + ")");
  // The workload caps (WorkloadLimits), before anything is allocated for them
  // (and before NumSteps, whose lround has no answer beyond a long).
  const double steps = std::round(o->horizon / o->time_step);
  if (steps > static_cast<double>(limits.max_steps_per_simulation))
    m.Fail("horizon",
           "gives " + FormatDouble(steps) +
               " steps (horizon / time_step = " + FormatDouble(o->time_step) + "), " +
               RaiseLimitHint("max_steps_per_simulation", limits.max_steps_per_simulation));
  if (std::fabs(o->NumSteps() * o->time_step - o->horizon) > 1e-9 * o->horizon)
    m.Fail("horizon",
           "must be a whole number of time steps (time_step = " + FormatDouble(o->time_step) + ")");
  o->record_every =
      static_cast<int>(m.Integer("record_every", 10, 0, std::numeric_limits<int>::max()));
  if (o->record_every > 0) {
    const double rows = std::floor(steps / o->record_every);  // and the row at t = 0
    if (rows > static_cast<double>(limits.max_recorded_rows))
      m.Fail("record_every", "records " + FormatDouble(rows) +
                                 " trajectory rows (steps / record_every), " +
                                 RaiseLimitHint("max_recorded_rows", limits.max_recorded_rows) +
                                 "; or record fewer: a larger record_every, 0 for none");
  }
  const std::string integrator = m.Choice("integrator", "rk4", {"rk4", "cvode"});
  o->integrator = integrator == "rk4" ? IntegratorKind::kRk4 : IntegratorKind::kCvode;
  ConfigMap cv = m.Map("cvode");
  const std::string method = cv.Choice("method", "bdf", {"bdf", "adams"});
  o->cvode.method = method == "bdf" ? CvodeOptions::Method::kBdf : CvodeOptions::Method::kAdams;
  o->cvode.relative_tolerance =
      cv.Number("relative_tolerance", o->cvode.relative_tolerance, Range::Positive());
  o->cvode.absolute_tolerance =
      cv.Number("absolute_tolerance", o->cvode.absolute_tolerance, Range::Positive());
  o->cvode.max_step = cv.Number("max_step", 0.0, Range::NonNegative());
  cv.Finish();
  ConfigMap control = m.Map("control");
  const std::string mode = control.Choice("mode", "continuous", {"continuous", "sampled"});
  o->control_mode = mode == "continuous" ? ControlMode::kContinuous : ControlMode::kSampled;
  o->control_rate_hz = control.Number("rate_hz", o->control_rate_hz, Range::Positive());
  if (o->control_mode == ControlMode::kSampled) {
    // The same rule as SimulationOptions::Validate, located at the key.
    const double ratio = 1.0 / (o->control_rate_hz * o->time_step);
    if (ratio < 1.0 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-6)
      control.Fail("rate_hz", "its period must be a whole multiple of time_step (" +
                                  FormatDouble(o->time_step) + ")");
    if (o->integrator == IntegratorKind::kCvode)
      control.Fail("mode",
                   "the CVODE reference integrator runs the continuous closed loop only (use "
                   "integrator: rk4)");
  }
  control.Finish();
  ConfigMap env = m.Map("envelope");
  Envelope& e = o->envelope;
  e.max_tilt_deg = env.Number("max_tilt_deg", e.max_tilt_deg, {0.0, 180.0, false, true});
  e.max_body_rate = env.Number("max_body_rate", e.max_body_rate, Range::Positive());
  e.min_altitude = env.Number("min_altitude", e.min_altitude);
  e.max_altitude = env.Number("max_altitude", e.max_altitude);
  if (!(e.min_altitude < e.max_altitude))
    env.Fail("max_altitude", "must be > " + env.KeyPath("min_altitude") + " (" +
                                 FormatDouble(e.min_altitude) + ")");
  e.max_horizontal = env.Number("max_horizontal", e.max_horizontal, Range::Positive());
  env.Finish();
  m.Finish();
  try {
    o->Validate();
  } catch (const std::invalid_argument& err) {
    throw ConfigError(m.location().ToString() + ": simulation: " + err.what());
  }
}

RunConfig ReadRunConfig(ConfigValue tree, const std::string& source,
                        const std::vector<std::string>& extra_sections) {
  RunConfig rc;
  rc.source = source;
  rc.resolved = YAML::Node(YAML::NodeType::Map);
  ConfigMap root(&tree, "", rc.resolved, Location{source, 1, 1});
  // The limits bound what the sections below may ask for, so they are read
  // first; the resolved form gets them at the end (root.Map below).
  rc.limits = ReadLimits(
      ConfigMap(tree.Find("limits"), "limits", YAML::Node(YAML::NodeType::Map), root.location()));
  Scenario& s = rc.scenario;
  s.name = root.String("name", "unnamed");
  root.String("description", "");
  const ConfigMap vehicle = root.Map("vehicle");
  s.model = ReadVehicle(vehicle, VehicleParams{});

  ConfigMap plant = root.Map("plant");
  const std::string model = plant.Choice("model", "full", {"full", "design", "rigid_body"});
  s.plant_model = model == "full"     ? PlantModel::kFull
                  : model == "design" ? PlantModel::kDesign
                                      : PlantModel::kRigidBody;
  const double mass_factor = plant.Number("mass_factor", 1.0, Range::Positive());
  const std::vector<double> inertia_factor =
      plant.NumberOrNumbers("inertia_factor", {1, 1, 1}, 3, Range::Positive());
  s.plant = s.model;
  s.plant.mass *= mass_factor;
  s.plant.Ixx *= inertia_factor[0];
  s.plant.Iyy *= inertia_factor[1];
  s.plant.Izz *= inertia_factor[2];
  for (ConfigMap& c : plant.MapList("changes")) {
    ParameterChange change;
    change.time = c.RequiredNumber("time", Range::NonNegative());
    change.mass_factor = c.Number("mass_factor", 1.0, Range::Positive());
    const std::vector<double> f =
        c.NumberOrNumbers("inertia_factor", {1, 1, 1}, 3, Range::Positive());
    change.inertia_factor = {f[0], f[1], f[2]};
    if (!s.schedule.changes.empty() && !(change.time > s.schedule.changes.back().time))
      c.Fail("time", "must be later than the previous change's time (" +
                         FormatDouble(s.schedule.changes.back().time) + ")");
    c.Finish();
    s.schedule.changes.push_back(change);
  }
  plant.Finish();

  ConfigMap dist = root.Map("disturbance");
  const std::string kind = dist.Choice("kind", "acceleration", {"acceleration", "force_torque"});
  s.disturbance.kind =
      kind == "acceleration" ? DisturbanceKind::kAcceleration : DisturbanceKind::kForceTorque;
  s.disturbance.start_time = dist.Number("start_time", 0.0, Range::NonNegative());
  s.disturbance.end_time = dist.Number("end_time", 1e300, Range::NonNegative());
  if (!(s.disturbance.end_time > s.disturbance.start_time))
    dist.Fail("end_time",
              "must be > disturbance.start_time (" + FormatDouble(s.disturbance.start_time) + ")");
  for (int i = 0; i < 4; ++i)
    s.disturbance.channels[i] = ReadSignal(dist, "d" + std::to_string(i + 1), 1.0);
  dist.Finish();

  ConfigMap ic = root.Map("initial");
  s.initial.position = ReadVec3(ic, "position", {});
  s.initial.velocity = ReadVec3(ic, "velocity", {});
  s.initial.euler = ReadAngles(ic, "euler", {});
  s.initial.body_rates = ReadAngles(ic, "body_rates", {});
  ic.Finish();

  ConfigMap ref = root.Map("reference");
  const char* names[4] = {"z", "phi", "theta", "psi"};
  s.references[0] = ReadSignal(ref, "z", 1.0);
  for (int i = 1; i < 4; ++i) {
    const std::string n = names[i];
    if (ref.Has(n) && ref.Has(n + "_deg"))
      ref.Fail(n, "give either " + n + " or " + n + "_deg, not both");
    if (ref.Has(n)) {
      ref.Ignore(n + "_deg");
      s.references[i] = ReadSignal(ref, n, 1.0);
    } else {
      ref.Ignore(n);
      s.references[i] = ReadSignal(ref, n + "_deg", kDeg);
    }
  }
  ref.Finish();

  ReadSimulation(root.Map("simulation"), &s.simulation, rc.limits);
  s.measurement = ReadMeasurementNoise(root.Map("measurement"));
  {
    // The rotors must hold hover at the heaviest true mass (Scenario::Validate's
    // rule, located at vehicle.w_max).
    const double heaviest = s.plant.mass * s.schedule.MaxMassFactor();
    const double w_hover = std::sqrt(heaviest * s.plant.g / (4.0 * s.plant.thrust_coeff));
    if (!(w_hover < s.plant.w_max)) {
      std::ostringstream rule;
      rule << "too low to hover: the heaviest true mass " << heaviest
           << " kg needs a hover rotor speed of " << w_hover
           << " rad/s, above w_max = " << s.plant.w_max;
      vehicle.Fail("w_max", rule.str());
    }
  }
  try {
    s.Validate();
  } catch (const std::invalid_argument& e) {
    // Every rule above is checked at its key first; this is the backstop.
    throw ConfigError(root.location().ToString() + ": " + e.what());
  }
  rc.controller = ReadController(root.Map("controller"), s);
  const std::vector<std::string> outputs = ControllerOutputNames(rc.controller);
  rc.cost = ReadCost(root.Map("cost"), outputs, &s.simulation.settling_bands);
  ReadScenarioSampling(root.Map("scenarios"), &rc.sampling, &rc.aggregation);
  if (root.Has("tuning"))
    rc.tuning = ReadTuning(root.Map("tuning"), rc.controller, rc.limits);
  else
    root.Ignore("tuning");
  ReadLimits(root.Map("limits"));
  for (const std::string& extra : extra_sections) root.Ignore(extra);
  root.Finish();
  rc.tree = std::move(tree);
  return rc;
}

}  // namespace

VehicleParams ReadVehicle(ConfigMap m, const VehicleParams& d) {
  VehicleParams p;
  p.g = m.Number("g", d.g, Range::Positive());
  p.mass = m.Number("mass", d.mass, Range::Positive());
  p.Ixx = m.Number("Ixx", d.Ixx, Range::Positive());
  p.Iyy = m.Number("Iyy", d.Iyy, Range::Positive());
  p.Izz = m.Number("Izz", d.Izz, Range::Positive());
  p.Jr = m.Number("Jr", d.Jr, Range::NonNegative());
  p.arm_length = m.Number("arm_length", d.arm_length, Range::Positive());
  p.thrust_coeff = m.Number("thrust_coeff", d.thrust_coeff, Range::Positive());
  p.drag_coeff = m.Number("drag_coeff", d.drag_coeff, Range::Positive());
  p.w_min = m.Number("w_min", d.w_min, Range::NonNegative());
  p.w_max = m.Number("w_max", d.w_max, Range::Positive());
  if (!(p.w_min < p.w_max))
    m.Fail("w_max", "must be > " + m.KeyPath("w_min") + " (" + FormatDouble(p.w_min) + ")");
  p.motor_time_constant =
      m.Number("motor_time_constant", d.motor_time_constant, Range::NonNegative());
  m.Finish();
  return p;
}

Signal ReadSignal(ConfigMap& parent, const std::string& key, double scale) {
  Signal s;
  if (!parent.IsMap(key)) {
    s.constant = parent.Number(key, 0.0) * scale;
    return s;
  }
  ConfigMap m = parent.Map(key);
  s.constant = m.Number("constant", 0.0) * scale;
  for (ConfigMap& step : m.MapList("steps")) {
    Step st;
    st.time = step.RequiredNumber("time", Range::NonNegative());
    st.amplitude = step.RequiredNumber("amplitude") * scale;
    step.Finish();
    s.steps.push_back(st);
  }
  for (ConfigMap& w : m.MapList("sinusoids")) {
    Sinusoid sn;
    sn.amplitude = w.RequiredNumber("amplitude") * scale;
    sn.frequency = w.RequiredNumber("frequency", Range::NonNegative());
    sn.phase = w.Number("phase", 0.0);
    w.Finish();
    s.sinusoids.push_back(sn);
  }
  m.Finish();
  return s;
}

ControllerSpec ReadController(ConfigMap m, const Scenario& scenario) {
  const std::string type = m.Choice("type", "baseline", {"baseline", "roac", "gac", "pd_so3"});
  // Only the chosen type's section may appear.
  for (const char* other : {"baseline", "roac", "gac", "pd_so3"}) {
    if (other != type && m.Has(other))
      m.Fail(other,
             "is a section for controller.type = " + std::string(other) + ", but type is " + type);
    m.Ignore(other);
  }
  ControllerSpec result;
  if (type == "roac") {
    result = ReadRoacSpec(m.Map("roac"), scenario);
  } else if (type == "gac") {
    result = ReadGacSpec(m.Map("gac"), scenario);
  } else if (type == "pd_so3") {
    result = ReadPdSo3Spec(m.Map("pd_so3"), scenario);
  } else {
    ConfigMap g = m.Map("baseline");
    BaselineSpec spec;
    BaselineGains& b = spec.gains;
    b.kp_z = g.Number("kp_z", b.kp_z, Range::Positive());
    b.kd_z = g.Number("kd_z", b.kd_z, Range::Positive());
    const std::vector<double> kp = g.NumberOrNumbers(
        "kp_attitude", {b.kp_attitude.begin(), b.kp_attitude.end()}, 3, Range::Positive());
    const std::vector<double> kd = g.NumberOrNumbers(
        "kd_attitude", {b.kd_attitude.begin(), b.kd_attitude.end()}, 3, Range::Positive());
    for (int i = 0; i < 3; ++i) b.kp_attitude[i] = kp[i], b.kd_attitude[i] = kd[i];
    g.Finish();
    result = spec;
  }
  m.Finish();
  return result;
}

std::vector<std::string> ControllerOutputNames(const ControllerSpec& spec) {
  if (std::holds_alternative<GacSpec>(spec)) return {"attitude_error"};
  return AltitudeAttitudeOutputNames();
}

RunConfig ReadRunConfigTree(ConfigValue tree, const std::string& source) {
  return ReadRunConfig(std::move(tree), source, {});
}

RunConfig LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides,
                        const std::vector<std::string>& extra_sections) {
  ConfigValue tree = LoadConfigFile(path);
  for (const std::string& o : overrides) ApplyOverride(o, &tree);
  return ReadRunConfig(std::move(tree), path, extra_sections);
}

RunConfig ParseRunConfig(const std::string& text, const std::string& name,
                         const std::vector<std::string>& overrides,
                         const std::vector<std::string>& extra_sections) {
  ConfigValue tree = ParseConfigText(text, name);
  for (const std::string& o : overrides) ApplyOverride(o, &tree);
  return ReadRunConfig(std::move(tree), name, extra_sections);
}

}  // namespace quadtune::config
