// The quadtune command line: subcommands over YAML configs.
//
// Exit status: 0 success, 2 bad usage or a bad config (the message names the
// file, line and key), 1 an internal failure.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands/bench.h"
#include "cli/commands/check.h"
#include "cli/commands/compare.h"
#include "cli/commands/evaluate.h"
#include "cli/commands/plot.h"
#include "cli/commands/simulate.h"
#include "cli/commands/sweep.h"
#include "cli/commands/tune.h"
#include "cli/interrupt.h"
#include "cli/mpi/context.h"
#include "quadtune/config/config_tree.h"
#include "quadtune/jobs/version.h"
#include "quadtune/optim/minimize.h"

namespace {

// Who reports an error: under mpirun, ranks other than 0 say which they are.
std::string Who() {
  const quadtune::cli::MpiContext& world = quadtune::cli::MpiContext::World();
  return world.root() ? "quadtune" : "quadtune (rank " + std::to_string(world.rank()) + ")";
}

// A whole number given on the command line, read as text: digits only, so
// that "-3" is reported as written (a negative number read into an unsigned
// seed used to be reported as 18446744073709551613) and a negative count is
// refused rather than wrapped; and no larger than `max` (the largest T, or
// the range of the config key the flag sets), which the message states
// (CLI11's own conversion clamped 99999999999999999999 to the largest long
// without a word).
template <class T>
CLI::Validator WholeNumber(const std::string& noun, T max = std::numeric_limits<T>::max()) {
  return CLI::Validator(
      [noun, max](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits) return "must be a whole number >= 0, got '" + text + "'";
        T value{};
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error == std::errc::result_out_of_range || (error == std::errc() && value > max))
          return text + " is larger than the largest " + noun + ", " + std::to_string(max);
        if (error != std::errc() || end != text.data() + text.size())
          return "must be a whole number >= 0, got '" + text + "'";
        return "";
      },
      "INT>=0");
}

// A value that names a file, a folder or a name (`what`: "a folder"). CLI11
// takes whatever word follows an option as its value, so `--out --quiet`
// made a folder named --quiet, and an empty value (`--out ''`) silently
// meant the default. Both are refused: a value that starts with '-' is
// taken for a flag (a path that really starts with '-' can be written
// ./-name).
CLI::Validator Named(const std::string& what, bool path = true) {
  return CLI::Validator(
      [what, path](std::string& text) -> std::string {
        if (text.empty()) return "expected " + what + ", got an empty value";
        if (text[0] == '-')
          return "expected " + what + ", got '" + text + "' (a flag?" +
                 (path ? " A path that starts with '-' can be written ./" + text : "") + ")";
        return "";
      },
      "");
}

// --optimizer: a name of optim::OptimizerNames(), checked here rather than
// through the config: the value becomes a --set text, which YAML would read
// as a map for "nlopt:" and as something else again for other text.
CLI::Validator OptimizerName() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (const std::string named = Named("an optimizer name", false)(text); !named.empty())
          return named + "; the optimizers are pso, cmaes, random, ipopt and nlopt:<ALG>";
        const std::vector<std::string> names = quadtune::optim::OptimizerNames();
        if (std::find(names.begin(), names.end(), text) != names.end()) return "";
        std::string algorithms;
        for (const std::string& name : quadtune::optim::NloptAlgorithmNames())
          algorithms += (algorithms.empty() ? "" : ", ") + name;
        if (text == "nlopt:")
          return "'nlopt:' names no algorithm: expected nlopt:<ALG> with ALG one of " + algorithms;
        // Worded as the config's own refusal of the key the flag sets.
        std::string rule =
            "tuning.optimizer = " + text +
            ": must be one of: pso, cmaes, random, ipopt, nlopt:<ALG> with ALG one of " +
            algorithms;
        const std::string best = quadtune::config::ClosestMatch(text, names);
        return best.empty() ? rule : rule + " (did you mean '" + best + "'?)";
      },
      "");
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// CLI11 reports an unknown first word only as an unexpected argument; name it
// and the subcommands that exist.
bool ReportUnknownSubcommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-' || argv[1][0] == '\0') return false;
  const std::string word = argv[1];
  std::string names, best;
  size_t best_distance = std::numeric_limits<size_t>::max();
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == word) return false;
    names += (names.empty() ? "" : ", ") + sub->get_name();
    const size_t d = EditDistance(word, sub->get_name());
    if (d < best_distance) best_distance = d, best = sub->get_name();
  }
  std::cerr << "quadtune: unknown subcommand '" << word << "'";
  if (best_distance <= std::max<size_t>(2, word.size() / 3))
    std::cerr << " (did you mean '" << best << "'?)";
  std::cerr << "; the subcommands are: " << names << "\nRun with --help for more information.\n";
  return true;
}

// The options several subcommands share, declared once so that they read
// the same everywhere.
void AddOutputOptions(CLI::App* command, std::string* out, bool* force) {
  command->add_option("--out", *out, "Output folder (default: a new folder under results/runs/)")
      ->check(Named("a folder"));
  command->add_flag("--force", *force, "Write into an existing, non-empty output folder");
}

void AddOverrides(CLI::App* command, std::vector<std::string>* overrides,
                  const char* what = "a config key") {
  command
      ->add_option("--set", *overrides,
                   std::string("Override ") + what + ": key.path=value (repeatable)")
      ->check(Named("key.path=value", false));
}

void AddBatchOptions(CLI::App* command, std::optional<int>* threads, std::optional<int>* lanes) {
  command
      ->add_option("--threads", *threads,
                   "Threads for each tuning's batches (0 = every hardware thread)")
      ->check(WholeNumber<int>("thread count"));
  command
      ->add_option("--lanes", *lanes,
                   "SIMD lanes per batch (default: the widest; 1: the scalar path)")
      ->check(WholeNumber<int>("lane count"));
}

int Main(int argc, char** argv) {
  using namespace quadtune::cli;
  CLI::App app{"quadtune: offline gain tuning for nonlinear quadrotor attitude controllers"};
  app.set_version_flag("--version", std::string("quadtune ") + quadtune::jobs::Version());
  app.require_subcommand(1);

  SimulateArgs simulate;
  CLI::App* sim = app.add_subcommand(
      "simulate",
      "Simulate one config and write trajectory.csv, metrics.json and config.resolved.yaml");
  sim->add_option("config", simulate.config, "YAML config")
      ->required()
      ->check(Named("a YAML config"));
  AddOutputOptions(sim, &simulate.out, &simulate.force);
  AddOverrides(sim, &simulate.overrides);

  TuneArgs tune;
  CLI::App* tun = app.add_subcommand(
      "tune",
      "Tune a config's gains and write result.json, history.csv, gains.csv, config.resolved.yaml");
  tun->add_option("config", tune.config, "YAML config with a tuning: section")
      ->check(Named("a YAML config"));
  tun->add_option("--checkpoint-every", tune.checkpoint_every,
                  "PSO: write DIR/checkpoint.json every K generations")
      ->check(WholeNumber<int>("interval"));
  tun->add_option("--resume", tune.resume,
                  "Continue the interrupted run in DIR (needs its checkpoint.json)")
      ->check(Named("a folder"));
  tun->add_option("--optimizer", tune.optimizer,
                  "pso | cmaes | random | ipopt | nlopt:<ALG> (overrides tuning.optimizer)")
      ->check(OptimizerName());
  // tuning.seed's range (a config reads it as a signed 64-bit integer).
  tun->add_option("--seed", tune.seed, "Seed of the run (overrides tuning.seed)")
      ->check(WholeNumber<uint64_t>("seed", std::numeric_limits<int64_t>::max()));
  tun->add_option("--threads", tune.threads,
                  "Threads for batch evaluation; 0 = every hardware thread (overrides "
                  "tuning.threads)")
      ->check(WholeNumber<int>("thread count"));
  tun->add_option("--max-evals", tune.max_evals,
                  "Evaluation budget (overrides tuning.max_evaluations)")
      ->check(WholeNumber<long>("budget"));
  tun->add_option("--lanes", tune.lanes,
                  "SIMD lanes per batch of simulations; 1 = scalar path (default: widest)")
      ->check(WholeNumber<int>("lane count"));
  tun->add_flag("--no-early-stop{false}", tune.early_stop,
                "Simulate every candidate to the end (same results, slower)");
  AddOutputOptions(tun, &tune.out, &tune.force);
  AddOverrides(tun, &tune.overrides);
  tun->add_flag("--quiet", tune.quiet, "No progress on stderr");

  SweepArgs sweep;
  CLI::App* swp = app.add_subcommand(
      "sweep", "Run a tuning per point of a sweep's axes; write table.csv, table.md, table.json");
  swp->add_option("config", sweep.config, "Sweep YAML config (sweep: base, set, axes)")
      ->check(Named("a YAML config"));
  swp->add_option("--resume", sweep.resume, "Finish the sweep in DIR, skipping finished points")
      ->check(Named("a folder"));
  AddOutputOptions(swp, &sweep.out, &sweep.force);
  AddOverrides(swp, &sweep.overrides, "a key of every point's config");
  AddBatchOptions(swp, &sweep.threads, &sweep.lanes);
  swp->add_flag("--quiet", sweep.quiet, "No progress on stderr");
  swp->add_flag("--no-early-stop{false}", sweep.early_stop,
                "Simulate every candidate to the end (same results, slower)");

  CompareArgs compare;
  CLI::App* cmp = app.add_subcommand(
      "compare",
      "Compare optimisers (or controllers) on one cost; write compare.csv and compare.md");
  cmp->add_option("config", compare.config, "Compare YAML config (compare: ...)")
      ->required()
      ->check(Named("a YAML config"));
  AddOutputOptions(cmp, &compare.out, &compare.force);
  AddOverrides(cmp, &compare.overrides, "a key of every run's config");
  AddBatchOptions(cmp, &compare.threads, &compare.lanes);
  cmp->add_flag("--quiet", compare.quiet, "No progress on stderr");
  cmp->add_flag("--no-early-stop{false}", compare.early_stop,
                "Simulate every candidate to the end (same results, slower)");

  EvaluateArgs evaluate;
  CLI::App* evl = app.add_subcommand(
      "evaluate", "Evaluate gains on held-out sampled scenarios (continuous and sampled-data)");
  evl->add_option("config", evaluate.config, "YAML config")
      ->required()
      ->check(Named("a YAML config"));
  evl->add_option("--gains", evaluate.gains, "A tune result.json whose best gains to evaluate")
      ->check(Named("a tune result.json"));
  evl->add_option("--samples", evaluate.samples, "Number of held-out scenarios (default 20)")
      ->check(WholeNumber<int>("sample count"));
  evl->add_option("--seed", evaluate.seed,
                  "Seed of the held-out samples (default: the tuning's + 1000003)")
      ->check(WholeNumber<uint64_t>("seed"));
  evl->add_option("--cvar-level", evaluate.cvar_level, "CVaR level (default 0.8: the worst 20 %)");
  evl->add_option("--gain-tolerance", evaluate.gain_tolerance,
                  "Relative gain error of each held-out sample: it flies the gains times "
                  "(1 + u), u uniform in [-T, T], seeded (default 0: the gains as given)");
  AddOutputOptions(evl, &evaluate.out, &evaluate.force);
  AddOverrides(evl, &evaluate.overrides);
  evl->add_option("--threads", evaluate.threads, "Threads; 0 = every hardware thread (the default)")
      ->check(WholeNumber<int>("thread count"));

  PlotArgs plot;
  CLI::App* plt =
      app.add_subcommand("plot", "Render PNG figures (through gnuplot) for a results folder");
  plt->add_option("dir", plot.dir, "A folder written by simulate, tune, sweep or compare")
      ->required()
      ->check(Named("a folder"));
  plt->add_option("--max-bytes", plot.max_bytes,
                  "Largest CSV to read, in bytes (default 268435456: 256 MiB)")
      ->check(WholeNumber<uint64_t>("byte count").description(""))
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return text.find_first_not_of('0') == std::string::npos
                       ? "must be a whole number >= 1, got '" + text + "'"
                       : "";
          },
          "INT>=1"));

  BenchArgs bench;
  CLI::App* ben = app.add_subcommand(
      "bench", "Measure the engine's speed (ns/step, evaluations/s, the reference tuning)");
  ben->add_flag("--quick", bench.quick, "Short horizons and a short tuning (seconds)");
  ben->add_option("--json", bench.json, "Write the figures to this JSON file")
      ->check(Named("a file"));
  ben->add_option("--lanes", bench.lanes, "SIMD lanes (default: the widest)")
      ->check(WholeNumber<int>("lane count"));
  ben->add_option("--configs", bench.config_dir,
                  "Folder with roac_setpoint.yaml, gac_tune.yaml, baseline_tune.yaml")
      ->check(Named("a folder"));
  CLI::Option* pagmo_option =
      ben->add_option(
             "--pagmo", bench.pagmo,
             "The pagmo2 comparison program (default: bench/pagmo_bench beside this executable)")
          ->check(Named("a program"));
  CLI::Option* scaling_flag =
      ben->add_flag("--scaling", bench.scaling,
                    "How cost grows: time and peak memory against horizon, swarm size, scenarios "
                    "and threads, with log-log fits and plots (minutes; --quick: seconds)");
  CLI::Option* out_option =
      ben->add_option("--out", bench.out, "Folder for --scaling's scaling.json, .csv and PNGs")
          ->capture_default_str()
          ->check(Named("a folder"));
  // --stop-limit is a run of its own: the options of the others would be
  // silently ignored, so they are refused.
  ben->add_flag("--stop-limit", bench.stop_limit,
                "What exact early stopping could save at most: the reference tuning replayed "
                "under oracle and clairvoyant stop rules, lock-step and with ideal refill "
                "(10 s; --quick: under 1 s)")
      ->excludes(scaling_flag)
      ->excludes(out_option)
      ->excludes(pagmo_option);

  CheckArgs check;
  CLI::App* chk = app.add_subcommand("check", "Validate a config and print its resolved form");
  chk->add_option("config", check.config, "YAML config")->required()->check(Named("a YAML config"));
  AddOverrides(chk, &check.overrides);

  ExitAtOnceOnInterrupt();
  if (ReportUnknownSubcommand(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // Only sweep and tune share their work among ranks; under mpirun the other
  // commands run on rank 0 alone.
  if (!MpiContext::World().root() && !swp->parsed() && !tun->parsed()) return 0;
  try {
    if (sim->parsed()) return RunSimulate(simulate);
    if (chk->parsed()) return RunCheck(check);
    if (cmp->parsed()) return RunCompare(compare);
    if (plt->parsed()) return RunPlot(plot);
    if (evl->parsed()) return RunEvaluate(evaluate);
    if (swp->parsed()) {
      if (sweep.config.empty() == sweep.resume.empty()) {
        std::cerr << "quadtune sweep: give a CONFIG or --resume DIR (one of them)\nRun with --help "
                     "for more information.\n";
        return 2;
      }
      return RunSweep(sweep);
    }

    if (ben->parsed()) return RunBench(bench);
    if (tun->parsed()) {
      if (tune.config.empty() == tune.resume.empty()) {
        std::cerr << "quadtune tune: give a CONFIG or --resume DIR (one of them)\nRun with --help "
                     "for more information.\n";
        return 2;
      }
      return RunTune(tune);
    }
  } catch (const quadtune::config::ConfigError& e) {
    std::cerr << Who() << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << Who() << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << Who() << ": internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace

// Under mpirun every rank runs the same command (docs/scaling.md); a failing
// rank ends them all, since the others may be waiting for it.
int main(int argc, char** argv) {
  quadtune::cli::MpiSession mpi(&argc, &argv);
  return mpi.Exit(Main(argc, argv));
}
