#include "quadtune/config/config_tree.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <variant>

#include "quadtune/config/run_config.h"
#include "quadtune/core/rotors.h"
#include "tests/testing/matchers.h"

namespace quadtune::config {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("quadtune_cfg_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
    return (path_ / name).string();
  }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

TEST(RunConfig, BadValueErrorNamesFileLineColumnKeyValueAndRule) {
  TempDir dir;
  const std::string file =
      dir.Write("bad.yaml", "name: x\nsimulation:\n  horizon: 5\n  time_step: -0.001\n");
  EXPECT_THROW_MESSAGE(config::LoadRunConfig(file, {}),
                       "bad\\.yaml:4:14: simulation\\.time_step = -0\\.001: must be > 0");
}

TEST(RunConfig, UnknownKeyIsAnErrorWithASuggestion) {
  TempDir dir;
  const std::string file =
      dir.Write("typo.yaml", "controller:\n  type: baseline\n  baseline:\n    kp_zz: 3\n");
  EXPECT_THROW_MESSAGE(
      config::LoadRunConfig(file, {}),
      "typo\\.yaml:4:5: unknown key 'controller\\.baseline\\.kp_zz' \\(did you mean 'kp_z'\\?\\)");
}

TEST(RunConfig, WrongTypeAndWrongLengthAreReported) {
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig("initial:\n  position: [1, 2]\n", "t.yaml"),
      "t\\.yaml:2:13: initial\\.position = \\(a list\\): must be a list of 3 numbers \\(got 2\\)");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("vehicle:\n  mass: heavy\n", "t.yaml"),
                       "t\\.yaml:2:9: vehicle\\.mass = heavy: must be a finite number");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("vehicle:\n  mass: .nan\n", "t.yaml"),
                       "must be a finite number");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("simulation:\n  integrator: euler\n", "t.yaml"),
                       "simulation\\.integrator = euler: must be one of: rk4, cvode");
}

TEST(RunConfig, ExtendsMergesMapsAndChildWins) {
  TempDir dir;
  dir.Write("base.yaml",
            "name: base\nvehicle:\n  mass: 0.7\n  w_max: 500\nsimulation:\n  horizon: 2\n");
  const std::string child =
      dir.Write("child.yaml", "extends: base.yaml\nname: child\nvehicle:\n  mass: 0.8\n");
  const config::RunConfig rc = config::LoadRunConfig(child, {});
  EXPECT_EQ(rc.scenario.name, "child");
  EXPECT_DOUBLE_EQ(rc.scenario.model.mass, 0.8);     // overridden
  EXPECT_DOUBLE_EQ(rc.scenario.model.w_max, 500.0);  // inherited
  EXPECT_DOUBLE_EQ(rc.scenario.simulation.horizon, 2.0);
}

TEST(RunConfig, ErrorsInABaseFileNameTheBaseFile) {
  TempDir dir;
  dir.Write("base.yaml", "vehicle:\n  mass: -1\n");
  const std::string child = dir.Write("child.yaml", "extends: base.yaml\n");
  EXPECT_THROW_MESSAGE(config::LoadRunConfig(child, {}),
                       "base\\.yaml:2:9: vehicle\\.mass = -1: must be > 0");
}

TEST(RunConfig, CyclicExtendsIsAnError) {
  TempDir dir;
  dir.Write("a.yaml", "extends: b.yaml\n");
  const std::string b = dir.Write("b.yaml", "extends: a.yaml\n");
  EXPECT_THROW_MESSAGE(config::LoadRunConfig(b, {}), "extends: cyclic chain");
}

TEST(RunConfig, SetOverridesAndIsValidatedAsStrictly) {
  const config::RunConfig rc =
      config::ParseRunConfig("simulation:\n  horizon: 5\n", "t.yaml",
                             {"simulation.horizon=2", "initial.euler_deg=[5, 0, 0]"});
  EXPECT_DOUBLE_EQ(rc.scenario.simulation.horizon, 2.0);
  EXPECT_NEAR(rc.scenario.initial.euler.x, 5.0 * M_PI / 180.0, 1e-15);
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("", "t.yaml", {"simulation.horizont=2"}),
                       "unknown key 'simulation\\.horizont' \\(did you mean 'horizon'\\?\\)");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("", "t.yaml", {"simulation.horizon"}),
                       "expected key.path=value");
}

TEST(RunConfig, ResolvedConfigShowsEveryDefault) {
  const config::RunConfig rc = config::ParseRunConfig("name: r\n", "t.yaml");
  const std::string text = config::EmitYaml(rc.resolved);
  for (const char* key :
       {"mass: 0.65", "time_step: 0.001", "integrator: rk4", "kp_z: 4", "w_max: 400"})
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
  // And reading the resolved form back gives the same scenario.
  const config::RunConfig again = config::ParseRunConfig(text, "resolved.yaml");
  EXPECT_EQ(again.scenario.simulation.NumSteps(), rc.scenario.simulation.NumSteps());
  EXPECT_DOUBLE_EQ(again.scenario.model.Izz, rc.scenario.model.Izz);
}

TEST(RunConfig, HoverBeyondTheRotorLimitIsRejected) {
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("vehicle:\n  w_max: 200\n", "t.yaml"),
                       "needs a hover rotor speed of 225\\.[0-9]+ rad/s, above w_max = 200");
}

TEST(RunConfig, DegreesAndRadiansCannotBothBeGiven) {
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig("initial:\n  euler: [0, 0, 0]\n  euler_deg: [0, 0, 0]\n", "t.yaml"),
      "give either euler or euler_deg");
}

TEST(RunConfig, YamlSyntaxErrorsAreLocated) {
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("vehicle:\n  mass: [1, 2\n", "t.yaml"),
                       "t\\.yaml:[0-9]+:[0-9]+: YAML syntax error");
}

// The number rule: every finite double reads as itself, subnormals
// included (strtod's ERANGE once refused 5e-324 as "not finite"); only a
// nonzero text below every double, which would read as 0, is refused.
TEST(RunConfig, EveryFiniteDoubleReadsAsItselfSubnormalsIncluded) {
  const double smallest = std::numeric_limits<double>::denorm_min();
  const RunConfig rc = ParseRunConfig(
      "initial:\n  position: [5e-324, -2.2e-308, 1.7976931348623157e308]\n", "t.yaml");
  EXPECT_EQ(rc.scenario.initial.position.x, smallest);
  EXPECT_EQ(rc.scenario.initial.position.y, -2.2e-308);  // below DBL_MIN: subnormal
  EXPECT_EQ(rc.scenario.initial.position.z, std::numeric_limits<double>::max());
  // The resolved form reads back to the same bits.
  const RunConfig again = ParseRunConfig(EmitYaml(rc.resolved), "config.resolved.yaml");
  EXPECT_EQ(again.scenario.initial.position.x, smallest);
  EXPECT_EQ(again.scenario.initial.position.y, -2.2e-308);
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  mass: 1e-400\n", "t.yaml"),
                       "^t\\.yaml:2:9: vehicle\\.mass = 1e-400: is nonzero but below the "
                       "smallest double \\(4\\.9e-324\\), so it would read as 0");
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  mass: 1e309\n", "t.yaml"),
                       "^t\\.yaml:2:9: vehicle\\.mass = 1e309: must be a finite number$");
}

// A YAML tag is a type the file asks for: read where it is the key's type,
// refused where it is not, and any tag outside the core schema is refused
// where it is written (it used to be ignored: `!!str 0.5` was a number).
TEST(RunConfig, YamlTagsAreHonouredOrRefused) {
  const RunConfig rc = ParseRunConfig(
      "name: !!str 2024\n"
      "vehicle: !!map\n"
      "  mass: !!float 0.5\n"
      "  Ixx: !!int 1\n"
      "simulation:\n"
      "  record_every: !!int 5\n"
      "  horizon: !!null\n"
      "initial:\n"
      "  position: !!seq [!!float 1, 0, 0]\n"
      "measurement:\n"
      "  delay_steps: !!int 0\n"
      "tuning:\n"
      "  gains: !!seq\n"
      "    - !!map {name: kp_z, lower: 1, upper: 10}\n"
      "  pso:\n"
      "    swarm_size: 10\n"
      "plant:\n"
      "  model: !!str full\n",
      "t.yaml");
  EXPECT_EQ(rc.scenario.name, "2024");
  EXPECT_EQ(rc.scenario.model.mass, 0.5);
  EXPECT_EQ(rc.scenario.model.Ixx, 1.0);
  EXPECT_EQ(rc.scenario.simulation.record_every, 5);
  EXPECT_EQ(rc.scenario.simulation.horizon, SimulationOptions{}.horizon);  // null: the default
  EXPECT_EQ(rc.scenario.initial.position.x, 1.0);
  auto refused = [](const std::string& text, const std::string& pattern) {
    EXPECT_THROW_MESSAGE(ParseRunConfig(text, "t.yaml"), pattern);
  };
  refused("vehicle:\n  mass: !!str 0.5\n",
          "^t\\.yaml:2:9: vehicle\\.mass = 0\\.5: tagged !!str: a string, not a number$");
  refused("simulation:\n  record_every: !!float 5\n",
          "^t\\.yaml:2:17: simulation\\.record_every = 5: tagged !!float: a float, not an "
          "integer$");
  refused("plant:\n  model: !!int 3\n",
          "^t\\.yaml:2:10: plant\\.model = 3: tagged !!int: an integer, not a string$");
  refused("scenarios:\n  include_nominal: !!str true\n",
          "tagged !!str: a string, not true or false$");
  refused("initial:\n  position: [!!str 1, 0, 0]\n",
          "^t\\.yaml:2:14: initial\\.position\\[0\\] = 1: tagged !!str: a string, not a "
          "number$");
  refused("vehicle: !!seq\n  mass: 1\n",
          "^t\\.yaml:1:10: vehicle: tagged !!seq \\(a list\\), "
          "but the value is a map$");
  refused("vehicle:\n  mass: !!int 0.5\n",
          "^t\\.yaml:2:9: vehicle\\.mass = 0\\.5: tagged !!int \\(an integer\\), but the "
          "value is not an integer$");
  refused("vehicle:\n  mass: !!binary 0.5\n", "the YAML tag !!binary is not read");
  refused("vehicle:\n  mass: !!float .inf\n",
          "^t\\.yaml:2:9: vehicle\\.mass = \\.inf: must be a finite number$");
  refused("vehicle:\n  mass: !kg 0.5\n",
          "^t\\.yaml:2:9: vehicle\\.mass = 0\\.5: the YAML tag "
          "!kg is not read");
  refused(
      "tuning:\n  gains: [{name: kp_z, lower: 1, upper: 10}]\n  optimizer: ipopt\n"
      "  ipopt:\n    options: {print_level: !!str 5}\n",
      "tuning\\.ipopt\\.options\\.print_level = 5: tagged !!str, but this value is "
      "passed on as its text");
  // A --set value is YAML too.
  EXPECT_THROW_MESSAGE(ParseRunConfig("", "t.yaml", {"vehicle.mass=!!str 0.5"}),
                       "vehicle\\.mass = 0\\.5: tagged !!str: a string, not a number$");
}

// One document per config text: a second is refused at its line (it used
// to be dropped without a word), a broken second one is a syntax error.
TEST(RunConfig, ASecondYamlDocumentIsRefusedAtItsLine) {
  EXPECT_THROW_MESSAGE(
      ParseRunConfig("vehicle:\n  mass: 0.5\n---\nvehicle:\n  mass: -1\n", "t.yaml"),
      "^t\\.yaml:4:1: config: a second YAML document \\(after '---'\\); a "
      "config text holds one document");
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  mass: 0.5\n---\nvehicle: [\n", "t.yaml"),
                       "^t\\.yaml:[0-9]+:[0-9]+: YAML syntax error");
  EXPECT_THROW_MESSAGE(ParseRunConfig("", "t.yaml", {"vehicle.mass=1\n---\n2"}),
                       "a second YAML document");
  // A document marker alone is one document.
  EXPECT_EQ(ParseRunConfig("---\nvehicle:\n  mass: 0.5\n", "t.yaml").scenario.model.mass, 0.5);
}

// A token that no YAML rule consumes ends each document where it began: the
// parser's own document loop then collects empty documents until memory
// runs out (a fuzzer timeout). Here it is a syntax error at the token,
// after a first document or as the whole text, and the parse ends.
TEST(RunConfig, AStrayTokenOutsideAFlowCollectionIsASyntaxErrorNotAHang) {
  EXPECT_THROW_MESSAGE(ParseRunConfig(",", "t.yaml"),
                       "^t\\.yaml:1:1: YAML syntax error: unexpected ','");
  EXPECT_THROW_MESSAGE(ParseRunConfig("\n,\n", "t.yaml"),
                       "^t\\.yaml:2:1: YAML syntax error: unexpected ','");
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  mass: 0.5\n...\n,\n", "t.yaml"),
                       "^t\\.yaml:4:1: YAML syntax error: unexpected ','");
  EXPECT_THROW_MESSAGE(ParseRunConfig("", "t.yaml", {"vehicle.mass=,"}), "YAML syntax error");
}

// The rotor geometry: a layout's resolved form is the explicit list it
// places, which loads back to the same text and the same hub positions.
TEST(RunConfig, RotorLayoutResolvesToTheExplicitListAndLoadsBack) {
  for (const char* text : {"name: r\n", "vehicle:\n  layout: x\n  arm_length: 0.046\n",
                           "vehicle:\n  layout: plus\n"}) {
    const RunConfig rc = ParseRunConfig(text, "t.yaml");
    const std::string resolved = EmitYaml(rc.resolved);
    EXPECT_NE(resolved.find("rotors:"), std::string::npos) << resolved;
    EXPECT_EQ(resolved.find("layout"), std::string::npos) << resolved;
    EXPECT_EQ(resolved.find("arm_length"), std::string::npos) << resolved;
    const RunConfig again = ParseRunConfig(resolved, "config.resolved.yaml");
    EXPECT_EQ(EmitYaml(again.resolved), resolved);
    EXPECT_EQ(again.scenario.model.RotorPositions(), rc.scenario.model.RotorPositions());
    EXPECT_EQ(again.scenario.plant.spin, rc.scenario.plant.spin);
  }
  const RunConfig x = ParseRunConfig("vehicle:\n  layout: x\n  arm_length: 0.046\n", "t.yaml");
  const double a = 0.046 * M_SQRT1_2;
  const std::array<RotorPosition, 4> hubs = x.scenario.plant.RotorPositions();
  EXPECT_EQ(hubs[0], (RotorPosition{a, a, 0.0}));
  EXPECT_EQ(hubs[1], (RotorPosition{a, -a, 0.0}));
  EXPECT_EQ(hubs[2], (RotorPosition{-a, -a, 0.0}));
  EXPECT_EQ(hubs[3], (RotorPosition{-a, a, 0.0}));
  // The default is the thesis's '+' frame, with its closed forms.
  const RunConfig plus = ParseRunConfig("name: r\n", "t.yaml");
  EXPECT_TRUE(RotorModel(plus.scenario.plant).is_plus());
  EXPECT_EQ(plus.scenario.plant.RotorPositions()[1], (RotorPosition{0.0, -0.23, 0.0}));
}

TEST(RunConfig, ExplicitRotorsAreReadAndABadGeometryIsRefusedAtItsKey) {
  const RunConfig rc = ParseRunConfig(
      "vehicle:\n  rotors:\n"
      "    - {position: [0.12, 0.2, 0.02], spin: 1}\n"
      "    - {position: [0.12, -0.2, 0.02], spin: -1}\n"
      "    - {position: [-0.12, -0.2, 0.02], spin: 1}\n"
      "    - {position: [-0.12, 0.2, 0.02], spin: -1}\n",
      "t.yaml");
  EXPECT_EQ(rc.scenario.plant.RotorPositions()[3], (RotorPosition{-0.12, 0.2, 0.02}));
  EXPECT_FALSE(RotorModel(rc.scenario.plant).is_plus());
  // Spins that tie yaw to pitch: no independent torques.
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  rotors:\n"
                                      "    - {position: [0.1, 0.1, 0], spin: 1}\n"
                                      "    - {position: [0.1, -0.1, 0], spin: 1}\n"
                                      "    - {position: [-0.1, -0.1, 0], spin: -1}\n"
                                      "    - {position: [-0.1, 0.1, 0], spin: -1}\n",
                                      "t.yaml"),
                       "^t\\.yaml:3:5: vehicle\\.rotors.*cannot produce independent thrust");
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  rotors:\n"
                                      "    - {position: [0.1, 0.1, 0], spin: 1}\n"
                                      "    - {position: [0.1, -0.1, 0], spin: -1}\n"
                                      "    - {position: [-0.1, -0.1, 0], spin: 2}\n"
                                      "    - {position: [-0.1, 0.1, 0], spin: -1}\n",
                                      "t.yaml"),
                       "vehicle\\.rotors\\[2\\]\\.spin = 2: must be \\+1 or -1");
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  rotors:\n"
                                      "    - {position: [0.1, 0.1, 0], spin: 1}\n",
                                      "t.yaml"),
                       "vehicle\\.rotors.*must list 4 rotors \\(got 1");
  EXPECT_THROW_MESSAGE(
      ParseRunConfig("vehicle:\n  layout: x\n  rotors: [{position: [0, 0, 0], spin: 1}]\n",
                     "t.yaml"),
      "^t\\.yaml:2:11: vehicle\\.layout = x: places the rotors, and so does vehicle\\.rotors");
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  layout: y\n", "t.yaml"),
                       "^t\\.yaml:2:11: vehicle\\.layout = y");
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  arm_length: -1\n", "t.yaml"),
                       "^t\\.yaml:2:15: vehicle\\.arm_length = -1: must be > 0");
}

TEST(RunConfig, DragIsReadOffByDefaultAndWindWithoutDragIsRefused) {
  const RunConfig off = ParseRunConfig("name: r\n", "t.yaml");
  EXPECT_FALSE(off.scenario.plant.aero.Enabled());
  const RunConfig on = ParseRunConfig(
      "vehicle:\n  aero: {body_drag: [0.01, 0.02, 0.03], rotor_drag: 1e-4, induced_drag: 2e-4}\n"
      "disturbance:\n  wind: [1, 2, 0]\n",
      "t.yaml");
  EXPECT_EQ(on.scenario.plant.aero.body_drag, (std::array<double, 3>{0.01, 0.02, 0.03}));
  EXPECT_EQ(on.scenario.plant.aero.induced_drag, 2e-4);
  EXPECT_EQ(on.scenario.disturbance.wind, (std::array<double, 3>{1.0, 2.0, 0.0}));
  const RunConfig again = ParseRunConfig(EmitYaml(on.resolved), "config.resolved.yaml");
  EXPECT_EQ(EmitYaml(again.resolved), EmitYaml(on.resolved));
  EXPECT_EQ(again.scenario.plant.aero.rotor_drag, 1e-4);
  EXPECT_THROW_MESSAGE(ParseRunConfig("disturbance:\n  wind: [1, 0, 0]\n", "t.yaml"),
                       "^t\\.yaml:2:9: disturbance\\.wind.*acts only through the vehicle's drag");
  EXPECT_THROW_MESSAGE(ParseRunConfig("vehicle:\n  aero: {rotor_drag: -1}\n", "t.yaml"),
                       "vehicle\\.aero\\.rotor_drag = -1: must be >= 0");
  EXPECT_THROW_MESSAGE(
      ParseRunConfig("vehicle:\n  aero: {rotor_drag: 1e-4}\nplant:\n  model: design\n", "t.yaml"),
      "vehicle\\.aero.*is drag on the full 6-DOF plant");
}

// The presets under vehicles/: each is a config on its own (every key a
// vehicle has), used by a config in one line (extends:) with any key still
// overridable.
TEST(VehiclePresets, EachLoadsAndIsUsedInOneLineWithEveryKeyOverridable) {
  const std::string dir = std::string(QUADTUNE_SOURCE_DIR) + "/vehicles/";
  for (const char* name : {"thesis.yaml", "crazyflie_2x.yaml", "asctec_hummingbird.yaml"})
    EXPECT_NO_THROW(LoadRunConfig(dir + name, {})) << name;
  // The thesis preset is the default vehicle, bit for bit.
  EXPECT_EQ(EmitYaml(LoadRunConfig(dir + "thesis.yaml", {}).resolved),
            EmitYaml(ParseRunConfig("", dir + "thesis.yaml").resolved));
  TempDir tmp;
  const std::string path = tmp.Write("cf.yaml", "extends: " + dir +
                                                    "crazyflie_2x.yaml\n"
                                                    "vehicle:\n  mass: 0.031\n");
  const RunConfig cf = LoadRunConfig(path, {"vehicle.motor_time_constant=0.03"});
  EXPECT_EQ(cf.scenario.model.mass, 0.031);                  // the config's
  EXPECT_EQ(cf.scenario.model.Izz, 2.173e-5);                // the preset's
  EXPECT_EQ(cf.scenario.model.motor_time_constant, 0.03);    // --set's
  EXPECT_EQ(cf.scenario.model.aero.rotor_drag, 1.02506e-6);  // the preset's
  const double a = 0.046 * M_SQRT1_2;
  EXPECT_EQ(cf.scenario.model.RotorPositions()[0], (RotorPosition{a, a, 0.0}));
  EXPECT_EQ(LoadRunConfig(dir + "crazyflie_2x.yaml", {}).scenario.model.motor_time_constant, 0.072);
}

// configs/nano_setpoint.yaml takes the Crazyflie preset and overrides the
// frame, the motor and the drag back to the vehicle its published numbers
// were computed on: the '+' frame with the numbers it wrote out before.
TEST(VehiclePresets, NanoSetpointIsTheCrazyflieAsAPlusFrameWithIdealMotorsAndNoDrag) {
  const RunConfig rc =
      LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/nano_setpoint.yaml", {});
  const VehicleParams& v = rc.scenario.model;
  EXPECT_EQ(v.mass, 0.027);
  EXPECT_EQ(v.Ixx, 1.395e-5);
  EXPECT_EQ(v.Iyy, 1.436e-5);
  EXPECT_EQ(v.Izz, 2.173e-5);
  EXPECT_EQ(v.Jr, 0.0);
  EXPECT_EQ(v.thrust_coeff, 2.88e-8);
  EXPECT_EQ(v.drag_coeff, 7.24e-10);
  EXPECT_EQ(v.w_min, 0.0);
  EXPECT_EQ(v.w_max, 2500.0);
  EXPECT_EQ(v.motor_time_constant, 0.0);
  EXPECT_FALSE(v.aero.Enabled());
  EXPECT_TRUE(RotorModel(v).is_plus());
  EXPECT_EQ(v.RotorPositions()[0], (RotorPosition{0.046, 0.0, 0.0}));
}

// The resolved form writes only the keys that apply (config_tree.h), so
// that it loads back: one case per key whose use depends on another.
struct ConditionalKey {
  const char* name;
  const char* config;
  const char* absent;  // a line the resolved form must not hold ("" for none)
};

class ResolvedForm : public ::testing::TestWithParam<ConditionalKey> {};

TEST_P(ResolvedForm, LoadsBackToTheSameTextAndTheSameController) {
  const ConditionalKey& c = GetParam();
  const config::RunConfig rc = config::ParseRunConfig(c.config, "t.yaml");
  const std::string text = config::EmitYaml(rc.resolved);
  if (*c.absent != '\0')
    EXPECT_EQ(text.find(c.absent), std::string::npos) << c.absent << " in:\n" << text;
  config::RunConfig again;
  ASSERT_NO_THROW(again = config::ParseRunConfig(text, "resolved.yaml")) << text;
  EXPECT_EQ(config::EmitYaml(again.resolved), text);
  // The same controller, number for number (the spec as the engine gets it).
  if (const auto* roac = std::get_if<RoacSpec>(&rc.controller)) {
    const RoacSpec& back = std::get<RoacSpec>(again.controller);
    EXPECT_EQ(back.gains.gamma1, roac->gains.gamma1);
    EXPECT_EQ(back.gains.gamma2, roac->gains.gamma2);
    EXPECT_EQ(back.gains.lambda, roac->gains.lambda);
    EXPECT_EQ(back.observer.enabled, roac->observer.enabled);
    if (roac->observer.enabled) EXPECT_EQ(back.observer.l1, roac->observer.l1);  // off: not used
  }
  if (const auto* gac = std::get_if<GacSpec>(&rc.controller)) {
    const GacSpec& back = std::get<GacSpec>(again.controller);
    EXPECT_EQ(back.gains.kp_z, gac->gains.kp_z);
    EXPECT_EQ(back.gains.k_R, gac->gains.k_R);
  }
  EXPECT_EQ(again.tuning.optimizer.optimizer, rc.tuning.optimizer.optimizer);
  if (rc.tuning.optimizer.optimizer == "pso")
    EXPECT_EQ(again.tuning.optimizer.pso.swarm_size, rc.tuning.optimizer.pso.swarm_size);
  if (rc.tuning.optimizer.optimizer == "cmaes") {
    const optim::CmaesOptions& a = again.tuning.optimizer.cmaes;
    const optim::CmaesOptions& b = rc.tuning.optimizer.cmaes;
    EXPECT_EQ(a.population, b.population);
    EXPECT_EQ(a.restarts, b.restarts);
    EXPECT_EQ(a.initial_sigma, b.initial_sigma);
    EXPECT_EQ(a.active, b.active);
    EXPECT_EQ(a.tol_fun, b.tol_fun);
    EXPECT_EQ(a.tol_x, b.tol_x);
    EXPECT_EQ(a.max_condition, b.max_condition);
  }
}

const char kTuneKp[] = "tuning:\n  gains: [{name: kp_z, lower: 1, upper: 50}]\n";

INSTANTIATE_TEST_SUITE_P(
    ConditionalKeys, ResolvedForm,
    ::testing::Values(
        ConditionalKey{"roac_no_disturbance_adaptation",
                       "controller: {type: roac, roac: {adapt_disturbance: false}}\n", "gamma2"},
        ConditionalKey{"roac_observer_on",
                       "controller: {type: roac, roac: {observer: {enabled: true}}}\n", "gamma2"},
        ConditionalKey{"roac_observer_on_with_gamma2",
                       "controller: {type: roac, roac: {gamma2: 0.3, observer: {enabled: true}}}\n",
                       ""},
        ConditionalKey{"roac_no_parameter_adaptation",
                       "controller: {type: roac, roac: {adapt_parameters: false, gamma1: 2}}\n",
                       "gamma1"},
        ConditionalKey{"roac_observer_off_with_gains",
                       "controller: {type: roac, roac: {observer: {enabled: false, gains: [20, "
                       "100, 20, 100, 20, 100, "
                       "20, 100]}}}\n",
                       "gains:"},
        ConditionalKey{"gac_rigid_body", "plant: {model: rigid_body}\ncontroller: {type: gac}\n",
                       "\n    altitude:"},
        ConditionalKey{
            "gac_rigid_body_torque_limit",
            "plant: {model: rigid_body}\ncontroller: {type: gac, gac: {torque_limit: 0.5}}\n",
            "\n    altitude:"},
        ConditionalKey{"gac_full", "controller: {type: gac}\n", ""},
        ConditionalKey{"ipopt_with_a_pso_section",
                       "tuning:\n  optimizer: ipopt\n  gains: [{name: kp_z, lower: 1, upper: "
                       "50}]\n  pso: {swarm_size: "
                       "9}\n",
                       "pso:"},
        ConditionalKey{
            "nlopt",
            "tuning:\n  optimizer: nlopt:LN_COBYLA\n  gains: [{name: kp_z, lower: 1, upper: 50}]\n",
            "ipopt:"},
        ConditionalKey{"pso", kTuneKp, "cmaes:"},
        ConditionalKey{"cmaes_with_a_pso_section",
                       "tuning:\n  optimizer: cmaes\n  gains: [{name: kp_z, lower: 1, upper: "
                       "50}]\n  pso: {swarm_size: 9}\n  cmaes: {population: 12, restarts: 2}\n",
                       "pso:"}),
    [](const ::testing::TestParamInfo<ConditionalKey>& info) {
      return std::string(info.param.name);
    });

}  // namespace
}  // namespace quadtune::config
