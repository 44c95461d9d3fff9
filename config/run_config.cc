#include "quadtune/config/run_config.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "quadtune/config/controller_configs.h"
#include "quadtune/config/cost_config.h"
#include "quadtune/config/cost_references.h"
#include "quadtune/config/internal/validate_at.h"
#include "quadtune/core/format.h"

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
  // The ranges are SimulationOptions::Validate's (and CvodeOptions's and
  // Envelope's), placed at the keys below; the workload limits are the
  // reader's own.
  o->time_step = m.Number("time_step", o->time_step);
  o->horizon = m.Number("horizon", o->horizon);
  // The workload caps (WorkloadLimits), before anything is allocated for them
  // (and before NumSteps, whose lround has no answer beyond a long). Only for
  // a positive step and horizon: Validate refuses the others below.
  const bool positive = o->time_step > 0.0 && o->horizon > 0.0;
  const double steps = std::round(o->horizon / o->time_step);
  if (positive && steps > static_cast<double>(limits.max_steps_per_simulation))
    m.Fail("horizon",
           "gives " + FormatDouble(steps) +
               " steps (horizon / time_step = " + FormatDouble(o->time_step) + "), " +
               RaiseLimitHint("max_steps_per_simulation", limits.max_steps_per_simulation));
  o->record_every =
      static_cast<int>(m.Integer("record_every", 10, 0, std::numeric_limits<int>::max()));
  if (positive && o->record_every > 0) {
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
  o->cvode.relative_tolerance = cv.Number("relative_tolerance", o->cvode.relative_tolerance);
  o->cvode.absolute_tolerance = cv.Number("absolute_tolerance", o->cvode.absolute_tolerance);
  o->cvode.max_step = cv.Number("max_step", 0.0);
  // Validate checks the CVODE options only for integrator: cvode; the
  // section is read (and must be right) either way.
  ValidateAt(cv,
             {{"relative_tolerance", &cv, "relative_tolerance"},
              {"absolute_tolerance", &cv, "absolute_tolerance"},
              {"max_step", &cv, "max_step"}},
             [o] { o->cvode.Validate(); });
  cv.Finish();
  ConfigMap control = m.Map("control");
  const std::string mode = control.Choice("mode", "continuous", {"continuous", "sampled"});
  o->control_mode = mode == "continuous" ? ControlMode::kContinuous : ControlMode::kSampled;
  // Positive in either mode (Validate checks it only where it is used).
  o->control_rate_hz = control.Number("rate_hz", o->control_rate_hz, Range::Positive());
  control.Finish();
  ConfigMap env = m.Map("envelope");
  Envelope& e = o->envelope;
  e.max_tilt_deg = env.Number("max_tilt_deg", e.max_tilt_deg);
  e.max_body_rate = env.Number("max_body_rate", e.max_body_rate);
  e.min_altitude = env.Number("min_altitude", e.min_altitude);
  e.max_altitude = env.Number("max_altitude", e.max_altitude);
  e.max_horizontal = env.Number("max_horizontal", e.max_horizontal);
  env.Finish();
  m.Finish();
  ValidateAt(m,
             Concat({FieldKeys(&m, {"time_step", "horizon", "record_every"}),
                     FieldKeys(&control, {"rate_hz", "mode"}, "control_"),
                     FieldKeys(&env, {"max_tilt_deg", "max_body_rate", "min_altitude",
                                      "max_altitude", "max_horizontal"})}),
             [o] { o->Validate(); });
}

// vehicle.layout (with vehicle.arm_length) or vehicle.rotors place the
// rotors. The reader (ReadVehicle) reads only the explicit list: before
// anything reads the tree, a layout is replaced by the list it places, hub
// positions written as FormatDouble writes them (which reads back to the
// same double). So config.resolved.yaml holds the list whatever form the
// config used, and it loads back to the same bits.
void ExpandRotorLayout(ConfigValue* root, const Location& at) {
  if (root->kind == ConfigValue::Kind::kNull) root->kind = ConfigValue::Kind::kMap;
  if (root->kind != ConfigValue::Kind::kMap) return;  // the reader refuses it
  ConfigValue* vehicle = root->Find("vehicle");
  if (vehicle == nullptr) {
    ConfigValue empty;
    empty.kind = ConfigValue::Kind::kMap;
    empty.location = empty.key_location = at;
    root->map.emplace_back("vehicle", std::move(empty));
    vehicle = &root->map.back().second;
  }
  if (vehicle->kind == ConfigValue::Kind::kNull) vehicle->kind = ConfigValue::Kind::kMap;
  if (vehicle->kind != ConfigValue::Kind::kMap) return;  // the reader refuses it
  // A view that writes nowhere: its reads refuse a bad layout or arm length
  // at the key, as the reader would.
  ConfigMap probe(vehicle, "vehicle", ResolvedTree(), at);
  if (probe.Has("rotors")) {
    for (const char* key : {"layout", "arm_length"})
      if (probe.Has(key))
        probe.Fail(key,
                   "places the rotors, and so does vehicle.rotors: give layout and arm_length, "
                   "or rotors");
    return;
  }
  const std::string layout = probe.Choice("layout", "plus", {"plus", "x"});
  VehicleParams placed;
  placed.layout = layout == "plus" ? RotorLayout::kPlus : RotorLayout::kX;
  placed.arm_length = probe.Number("arm_length", placed.arm_length, Range::Positive());
  Location loc = vehicle->location;
  for (const char* key : {"arm_length", "layout"})
    if (const ConfigValue* v = vehicle->Find(key)) loc = v->location;
  auto scalar = [&loc](const std::string& text) {
    ConfigValue v;
    v.kind = ConfigValue::Kind::kScalar;
    v.scalar = text;
    v.location = v.key_location = loc;
    return v;
  };
  ConfigValue list;
  list.kind = ConfigValue::Kind::kSequence;
  list.location = list.key_location = loc;
  const std::array<RotorPosition, 4> positions = placed.RotorPositions();
  for (int i = 0; i < 4; ++i) {
    ConfigValue rotor;
    rotor.kind = ConfigValue::Kind::kMap;
    rotor.location = rotor.key_location = loc;
    ConfigValue position;
    position.kind = ConfigValue::Kind::kSequence;
    position.location = position.key_location = loc;
    for (double c : positions[i]) position.sequence.push_back(scalar(FormatDouble(c)));
    rotor.map.emplace_back("position", std::move(position));
    rotor.map.emplace_back("spin", scalar(placed.spin[i] > 0 ? "1" : "-1"));
    list.sequence.push_back(std::move(rotor));
  }
  std::erase_if(vehicle->map, [](const ConfigEntry& e) {
    return e.first == "layout" || e.first == "arm_length" || e.first == "rotors";
  });
  vehicle->map.emplace_back("rotors", std::move(list));
}

RunConfig ReadRunConfig(ConfigValue tree, const std::string& source,
                        const std::vector<std::string>& extra_sections) {
  RunConfig rc;
  rc.source = source;
  ExpandRotorLayout(&tree, Location{source, 1, 1});
  ConfigMap root(&tree, "", rc.resolved, Location{source, 1, 1});
  // The limits bound what the sections below may ask for, so they are read
  // first; the resolved form gets them at the end (root.Map below).
  rc.limits = ReadLimits(ConfigMap(tree.Find("limits"), "limits", ResolvedTree(), root.location()));
  Scenario& s = rc.scenario;
  s.name = root.String("name", "unnamed");
  root.String("description", "");
  ConfigMap vehicle = root.Map("vehicle");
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
  // The changes' ranges and order are ParameterSchedule::Validate's.
  std::vector<ConfigMap> changes = plant.MapList("changes");
  std::vector<FieldKey> change_keys;
  for (size_t i = 0; i < changes.size(); ++i) {
    ConfigMap& c = changes[i];
    ParameterChange change;
    change.time = c.RequiredNumber("time");
    change.mass_factor = c.Number("mass_factor", 1.0);
    const std::vector<double> f = c.NumberOrNumbers("inertia_factor", {1, 1, 1}, 3);
    change.inertia_factor = {f[0], f[1], f[2]};
    c.Finish();
    s.schedule.changes.push_back(change);
    change_keys = Concat({change_keys, FieldKeys(&c, {"time", "mass_factor", "inertia_factor"},
                                                 Indexed("changes", i) + ".")});
  }
  ValidateAt(plant, change_keys, [&s] { s.schedule.Validate(); });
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
  const Vec3<double> wind = ReadVec3(dist, "wind", {});
  s.disturbance.wind = {wind.x, wind.y, wind.z};
  // Wind acts only through drag, and drag only in the full plant: a setting
  // that would change nothing is refused rather than ignored.
  if ((wind.x != 0.0 || wind.y != 0.0 || wind.z != 0.0) && !s.plant.aero.Enabled())
    dist.Fail("wind", "acts only through the vehicle's drag, and vehicle.aero is off (all zero)");
  if (s.plant.aero.Enabled() && s.plant_model != PlantModel::kFull)
    vehicle.Fail("aero", "is drag on the full 6-DOF plant; plant.model = " + model +
                             " has no translation to drag (use plant.model: full)");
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
  // Every section above was validated at its keys; what remains is the
  // scenario's own rule: the rotors must hold hover at the heaviest true mass.
  ValidateAt(root, {{"plant.w_max", &vehicle, "w_max"}}, [&s] { s.Validate(); });
  rc.controller = ReadController(root.Map("controller"), s);
  const std::vector<std::string> outputs = ControllerOutputNames(rc.controller);
  bool auto_references = false;
  rc.cost = ReadCost(root.Map("cost"), outputs, &s.simulation.settling_bands, &auto_references);
  ReadScenarioSampling(root.Map("scenarios"), &rc.sampling, &rc.aggregation);
  if (root.Has("tuning"))
    rc.tuning = ReadTuning(root.Map("tuning"), rc.controller, rc.limits, [&rc, &s] {
      // What requirements may name: the keys of a two-step run of the
      // scenario (read and validated above) at the config's gains.
      MetricCatalog catalog = MetricCatalog::Probe(s, rc.controller, rc.cost);
      // The sampled variants' delay is the scenario set's (the nominal keeps
      // its own measurement model).
      if (catalog.hover_mismatch.empty() && rc.sampling.samples > 0 &&
          rc.sampling.noise.delay_steps > 0)
        catalog.hover_mismatch =
            "the sampled scenarios read states delayed by "
            "scenarios.noise.delay_steps = " +
            std::to_string(rc.sampling.noise.delay_steps) +
            " steps, a delay the linearisation at hover leaves out";
      return catalog;
    });
  else
    root.Ignore("tuning");
  ReadLimits(root.Map("limits"));
  for (const std::string& extra : extra_sections) root.Ignore(extra);
  root.Finish();
  // Last: it needs the scenario, the controller and the tuning's start point.
  // Every input was validated above, so this should not throw; if the
  // simulation still refuses, the error is a ConfigError like every other.
  if (auto_references) {
    try {
      rc.auto_references = ResolveAutoReferences(&rc);
    } catch (const std::invalid_argument& e) {
      root.Fail("cost",
                std::string("references: auto could not run the initial gains: ") + e.what());
    }
  }
  rc.tree = std::move(tree);
  return rc;
}

}  // namespace

VehicleParams ReadVehicle(ConfigMap m, const VehicleParams& d) {
  // The ranges are VehicleParams::Validate's, placed at the keys.
  // Each key once: read in this order, and the table ValidateAt places
  // VehicleParams::Validate's rule with.
  static constexpr std::pair<const char*, double VehicleParams::*> kFields[] = {
      {"g", &VehicleParams::g},
      {"mass", &VehicleParams::mass},
      {"Ixx", &VehicleParams::Ixx},
      {"Iyy", &VehicleParams::Iyy},
      {"Izz", &VehicleParams::Izz},
      {"Jr", &VehicleParams::Jr},
      {"thrust_coeff", &VehicleParams::thrust_coeff},
      {"drag_coeff", &VehicleParams::drag_coeff},
      {"w_min", &VehicleParams::w_min},
      {"w_max", &VehicleParams::w_max},
      {"motor_time_constant", &VehicleParams::motor_time_constant}};
  VehicleParams p;
  std::vector<FieldKey> keys;
  for (const auto& [key, field] : kFields) {
    keys.push_back({key, &m, key});
    p.*field = m.Number(key, d.*field);
  }
  // The rotors, as an explicit list (ExpandRotorLayout has put a layout's
  // list here): each a hub position and a spin direction.
  std::vector<ConfigMap> rotors = m.MapList("rotors");
  if (rotors.size() != 4)
    m.Fail("rotors", "must list 4 rotors (got " + std::to_string(rotors.size()) +
                         "; docs/extending.md says what more would take)");
  p.layout = RotorLayout::kExplicit;
  p.arm_length = 0.0;
  for (int i = 0; i < 4; ++i) {
    ConfigMap& r = rotors[i];
    if (!r.Has("position")) r.Fail("position", "is required: the hub's [x, y, z] in m");
    const std::vector<double> pos = r.Numbers("position", {}, 3);
    p.rotor_positions[i] = {pos[0], pos[1], pos[2]};
    p.spin[i] = r.RequiredNumber("spin");
    if (p.spin[i] != 1.0 && p.spin[i] != -1.0)
      r.Fail("spin", "must be +1 or -1 (the sense of rotation about body z)");
    r.Finish();
    // The largest lever, for what reads arm_length (a scale, not a place).
    p.arm_length = std::max(p.arm_length, std::hypot(pos[0], pos[1]));
  }
  if (!(p.arm_length > 0.0)) p.arm_length = d.arm_length;  // refused below: all on the z axis
  keys.push_back({"rotor_positions", &m, "rotors"});
  keys.push_back({"spin", &m, "rotors"});
  // Drag, off (zero) by default (core/aerodynamics.h).
  ConfigMap aero = m.Map("aero");
  const std::vector<double> body =
      aero.Numbers("body_drag", {d.aero.body_drag[0], d.aero.body_drag[1], d.aero.body_drag[2]}, 3);
  p.aero.body_drag = {body[0], body[1], body[2]};
  p.aero.rotor_drag = aero.Number("rotor_drag", d.aero.rotor_drag);
  p.aero.induced_drag = aero.Number("induced_drag", d.aero.induced_drag);
  aero.Finish();
  keys.push_back({"aero.body_drag", &aero, "body_drag"});
  keys.push_back({"aero.rotor_drag", &aero, "rotor_drag"});
  keys.push_back({"aero.induced_drag", &aero, "induced_drag"});
  ValidateAt(m, keys, [&p] { p.Validate(); });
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
  // The types, their order in the message and the default (the first) are
  // the table's (config/controller_configs.h).
  const std::span<const ControllerReader> readers = ControllerReaders();
  std::vector<std::string> types;
  for (const ControllerReader& reader : readers) types.push_back(reader.type);
  const std::string type = m.Choice("type", types.front(), types);
  // Only the chosen type's section may appear.
  for (const std::string& other : types) {
    if (other != type && m.Has(other))
      m.Fail(other, "is a section for controller.type = " + other + ", but type is " + type);
    m.Ignore(other);
  }
  ControllerSpec result;
  for (const ControllerReader& reader : readers)
    if (reader.type == type) result = reader.read(m.Map(type), scenario);
  m.Finish();
  return result;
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
