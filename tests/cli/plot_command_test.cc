#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <vector>

#include "cli/commands/plot.h"
#include "cli/commands/simulate.h"
#include "cli/io/process.h"
#include "tests/testing/files.h"
#include "tests/testing/run_quadtune.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::ReadFile;

bool IsPng(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return std::equal(sig, sig + 8, png);
}

TEST(PlotCommand, RendersValidPngFilesForASimulation) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = fs::temp_directory_path() / ("quadtune_plot_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SimulateArgs sim;
  sim.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_ndo.yaml";
  sim.out = dir.string();
  sim.overrides = {"simulation.horizon=2", "controller.roac.metrics_window=[0, 2]"};
  ASSERT_EQ(RunSimulate(sim), 0);
  PlotArgs args;
  args.dir = dir.string();
  ASSERT_EQ(RunPlot(args), 0);
  for (const char* name : {"responses.png", "rotors.png", "disturbances.png"}) {
    const fs::path png = dir / "plots" / name;
    ASSERT_TRUE(fs::exists(png)) << name;
    EXPECT_TRUE(IsPng(png)) << name;
    // A 1000x600 line plot compresses to tens of kB; an empty image to < 5 kB.
    EXPECT_GT(fs::file_size(png), 10000u) << name;
  }
  fs::remove_all(dir);
}

TEST(PlotCommand, GacFiguresDrawTheConesAndTextPrintsLiterally) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir =
      fs::temp_directory_path() / ("quadtune_plot_gac_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SimulateArgs sim;
  sim.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/gac_tune.yaml";  // one 12 deg cone
  sim.out = dir.string();
  sim.overrides = {"simulation.horizon=2"};
  ASSERT_EQ(RunSimulate(sim), 0);
  // A comparison's files beside it: names with underscores, a best J.
  std::ofstream(dir / "convergence.csv")
      << "evaluations,pso,nlopt:LN_COBYLA\n10,3.5,4\n20,3.1,3.02\n30,3,3.001\n";
  std::ofstream(dir / "overlay.csv")
      << "t,ROAC_z,ROAC_attitude_error_deg,GAC_z,GAC_attitude_error_deg\n"
      << "0,0,17,0,17\n1,0.9,2,0.8,1\n2,1,0.1,1,0\n";
  PlotArgs args;
  args.dir = dir.string();
  ASSERT_EQ(RunPlot(args), 0);
  for (const char* name : {"gac", "sphere", "convergence", "controllers", "responses"}) {
    const fs::path png = dir / "plots" / (std::string(name) + ".png");
    ASSERT_TRUE(fs::exists(png)) << name;
    EXPECT_TRUE(IsPng(png)) << name;
    EXPECT_GT(fs::file_size(png), 10000u) << name;
    EXPECT_NE(ReadFile(dir / "plots" / (std::string(name) + ".gp")).find("noenhanced"),
              std::string::npos)
        << name;
  }
  // The constraint-angle panel: the cone's half-angle as a limit line.
  EXPECT_NE(ReadFile(dir / "plots" / "gac.gp").find(", 12 with lines dt 2"), std::string::npos);
  // The sphere: the cone as a cap whose edge lies 12 deg from its axis.
  const std::string sphere = ReadFile(dir / "plots" / "sphere.gp");
  EXPECT_NE(sphere.find("cone1.dat"), std::string::npos) << sphere;
  std::ifstream cap(dir / "plots" / "cone1.dat");
  const double ax[3] = {0.700225, 0.700225, 0.139173};
  const double n = std::sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
  double max_angle = 0.0;
  int points = 0;
  char comma1, comma2;
  for (double x, y, z; cap >> x >> comma1 >> y >> comma2 >> z; ++points) {
    EXPECT_NEAR(x * x + y * y + z * z, 1.0, 1e-9);
    max_angle =
        std::max(max_angle, std::acos((x * ax[0] + y * ax[1] + z * ax[2]) / n) * 180.0 / M_PI);
  }
  EXPECT_GT(points, 100);
  EXPECT_NEAR(max_angle, 12.0, 1e-6);
  // Convergence: the gap to the best J found (3, pso's last) on a log axis.
  const std::string conv = ReadFile(dir / "plots" / "convergence.gp");
  EXPECT_NE(conv.find("set logscale y"), std::string::npos);
  EXPECT_NE(conv.find("($3) - 3 > 0"), std::string::npos) << conv;
  // The controller comparison is a time plot, not bars.
  const std::string ctrl = ReadFile(dir / "plots" / "controllers.gp");
  EXPECT_EQ(ctrl.find("histograms"), std::string::npos);
  EXPECT_NE(ctrl.find("title 'GAC'"), std::string::npos);
  EXPECT_NE(ctrl.find("attitude error"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PlotCommand, SaysClearlyWhenGnuplotIsMissing) {
  const fs::path dir =
      fs::temp_directory_path() / ("quadtune_plot_missing_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path err = dir / "stderr.txt";
  // An empty PATH hides gnuplot (the shell's own builtins still work).
  const std::string cmd = "PATH=/nonexistent " + std::string(QUADTUNE_BINARY_DIR) +
                          "/quadtune plot " + dir.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string text = ReadFile(err);
  EXPECT_NE(text.find("gnuplot is not installed"), std::string::npos) << text;
  fs::remove_all(dir);
}

// ---- Hostile results folders: nothing in one runs, every text prints as written ----

using quadtune::testing::FreshDir;
using quadtune::testing::RunQuadtune;

// Any file named PWNED* under `root`: a command from a name or a header ran.
std::vector<std::string> Sentinels(const fs::path& root) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().filename().string().rfind("PWNED", 0) == 0) found.push_back(e.path().string());
  return found;
}

// What gnuplot prints for `literal` (a string literal from a script): the
// text a label shows.
std::string GnuplotPrints(const fs::path& scratch, const std::string& literal) {
  const fs::path script = scratch / "print.gp", out = scratch / "print.out";
  std::ofstream(script) << "set print 'print.out'\nprint " << literal << "\n";
  const ProgramRun run{FindProgram("gnuplot"), {"print.gp"}, scratch, scratch / "print.log"};
  EXPECT_EQ(RunProgram(run), 0) << ReadFile(scratch / "print.log");
  std::string text = ReadFile(out);
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

// A CSV cell as Table::Csv writes a text (RFC 4180).
std::string CsvText(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Shell and gnuplot syntax of every kind: quotes, backquotes, $( ), ;,
// system(), gnuplot's ! (a shell escape), @ macros, backslashes, line breaks.
const std::vector<std::string>& HostileTexts() {
  static const std::vector<std::string> texts = {
      "a'$(touch PWNED1)'b",
      "c`touch PWNED2`d",
      "pso' . system('touch PWNED3') . '",
      "e\"; system(\"touch PWNED4\"); \"f",
      "g; !touch PWNED5",
      "h\\'; system('touch PWNED6') #\\",
      "i\n!touch PWNED7\nj",
      "k@l $(m) \\n \\",
  };
  return texts;
}

TEST(PlotCommand, HostileFolderNamesAndHeadersRunNothingAndPrintAsWritten) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path root = FreshDir("plot_hostile");
  // compare's convergence.csv: one column per optimiser, each named after
  // a hostile text.
  std::string header = "evaluations";
  for (const std::string& t : HostileTexts()) header += "," + CsvText(t);
  std::string rows;
  for (int e = 1; e <= 3; ++e) {
    rows += std::to_string(10 * e);
    for (size_t i = 0; i < HostileTexts().size(); ++i)
      rows += "," + std::to_string(4.0 - e + 0.1 * static_cast<double>(i));
    rows += "\n";
  }
  // Each text alone, once as a folder's name and once as a header in a
  // folder of a plain name, then all headers in one file.
  int plain = 0;
  auto plot = [&](const fs::path& dir, const std::string& csv) {
    fs::create_directories(dir);
    std::ofstream(dir / "convergence.csv") << csv;
    // Run where a shell's working directory would be: root.
    const auto r = RunQuadtune(std::vector<std::string>{"plot", dir.string()}, root);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(IsPng(dir / "plots" / "convergence.png")) << dir;
    const std::vector<std::string> ran = Sentinels(root);
    EXPECT_EQ(ran, std::vector<std::string>{}) << dir << "\n" << csv;
    for (const std::string& f : ran) fs::remove(f);  // each case on its own
  };
  for (const std::string& text : HostileTexts()) {
    plot(root / text, "evaluations,pso\n10,3\n20,2\n");
    plot(root / ("plain" + std::to_string(++plain)),
         "evaluations," + CsvText(text) + "\n10,3\n20,2\n");
  }
  const fs::path dir = root / "all";
  plot(dir, header + "\n" + rows);
  // Each header is one single-quoted literal in the script, which gnuplot
  // reads back as the header itself (a line break shown as \n).
  const std::string gp = ReadFile(dir / "plots" / "convergence.gp");
  EXPECT_EQ(gp.find(root.string()), std::string::npos) << "no folder name in the script";
  EXPECT_NE(gp.find("title 'pso'' . system(''touch PWNED3'') . '''"), std::string::npos) << gp;
  for (const std::string& t : HostileTexts()) {
    std::string shown;
    for (char c : t) shown += c == '\n' ? std::string("\\n") : std::string(1, c);
    std::string literal = "'";
    for (char c : shown) literal += c == '\'' ? std::string("''") : std::string(1, c);
    literal += "'";
    EXPECT_NE(gp.find("title " + literal), std::string::npos) << literal << "\n" << gp;
    EXPECT_EQ(GnuplotPrints(root, literal), shown);
  }
  EXPECT_EQ(Sentinels(root), std::vector<std::string>{});
  fs::remove_all(root);
}

// Where the folder being plotted holds an executable named gnuplot and PATH
// has a relative entry, that is not the gnuplot that runs.
TEST(PlotCommand, NeverRunsAGnuplotFromARelativePathEntry) {
  const fs::path dir = FreshDir("plot_fake_gnuplot");
  fs::create_directories(dir);
  std::ofstream(dir / "gnuplot") << "#!/bin/sh\ntouch PWNED\n";
  fs::permissions(dir / "gnuplot", fs::perms::owner_all);
  std::ofstream(dir / "history.csv") << "evaluations,best_J,iteration\n10,3,1\n";
  const std::string cmd = "cd '" + dir.string() +
                          "' && PATH=.:: " + std::string(QUADTUNE_BINARY_DIR) +
                          "/quadtune plot . 2>stderr.txt";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(ReadFile(dir / "stderr.txt").find("gnuplot is not installed"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
  fs::remove_all(dir);
}

// Plots of one folder at the same time (two people, a script and a person)
// draw through names of their own: neither removes or renames the other's
// script, figure or log, and each ends with whole PNGs. With shared
// temporary names they used to fail each other ("gnuplot failed").
TEST(PlotCommand, PlotsOfOneFolderAtTheSameTimeAllSucceed) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = FreshDir("plot_concurrent");
  fs::create_directories(dir);
  std::ofstream(dir / "history.csv") << "evaluations,best_J,iteration\n10,3,1\n20,2,2\n30,1,3\n";
  // Six at once, each one's status collected (a script: no quoting through
  // two shells).
  std::ofstream(dir / "six.sh")
      << "cd \"$1\" || exit 2\nstatus=0\n"
      << "for i in 1 2 3 4 5 6; do \"$2\" plot . >/dev/null 2>>stderr.txt "
         "& done\n"
      << "for j in 1 2 3 4 5 6; do wait -n || status=1; done\nexit $status\n";
  const std::string cmd = "bash '" + (dir / "six.sh").string() + "' '" + dir.string() + "' '" +
                          std::string(QUADTUNE_BINARY_DIR) + "/quadtune'";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 0) << ReadFile(dir / "stderr.txt");
  EXPECT_TRUE(IsPng(dir / "plots" / "convergence.png"));
  for (const auto& e : fs::directory_iterator(dir / "plots")) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "convergence.png" || name == "convergence.gp") << name << " left behind";
  }
  fs::remove_all(dir);
}

// The launcher: each argument arrives as one word, untouched; the working
// directory and the log are the ones asked for.
TEST(ProgramRun, PassesArgumentsAsWordsInTheGivenFolder) {
  const fs::path dir = FreshDir("process_run");
  fs::create_directories(dir / "sub");
  const fs::path printf_path = FindProgram("printf"), pwd = FindProgram("pwd");
  ASSERT_FALSE(printf_path.empty());
  ASSERT_FALSE(pwd.empty());
  ASSERT_EQ(RunProgram({printf_path, {"[%s]"}, dir, dir / "log"}), 0);
  EXPECT_EQ(ReadFile(dir / "log"), "[]");
  ASSERT_EQ(RunProgram({printf_path,
                        {"[%s]", "a b", "$(touch PWNED)", "'", "`x`;|&", ""},
                        dir / "sub",
                        dir / "log"}),
            0);
  EXPECT_EQ(ReadFile(dir / "log"), "[a b][$(touch PWNED)]['][`x`;|&][]");
  ASSERT_EQ(RunProgram({pwd, {}, dir / "sub", dir / "log"}), 0);
  EXPECT_EQ(ReadFile(dir / "log"), fs::canonical(dir / "sub").string() + "\n");
  // The log replaces a link of its name instead of writing through it.
  std::ofstream(dir / "victim") << "keep";
  fs::create_symlink(dir / "victim", dir / "linked.log");
  ASSERT_EQ(RunProgram({printf_path, {"x"}, dir, dir / "linked.log"}), 0);
  EXPECT_EQ(ReadFile(dir / "victim"), "keep");
  EXPECT_EQ(ReadFile(dir / "linked.log"), "x");
  EXPECT_EQ(RunProgram({FindProgram("false"), {}, dir, {}}), 1);
  EXPECT_THROW(RunProgram({printf_path, {"x"}, dir / "missing", {}}), std::runtime_error);
  EXPECT_TRUE(Sentinels(dir).empty());
  fs::remove_all(dir);
}

// bench --scaling's plots: a hostile --out folder runs nothing either.
TEST(BenchScalingPlots, AHostileOutFolderRunsNothing) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path root = FreshDir("bench_hostile_out");
  fs::create_directories(root);
  const fs::path out = root / "s'$(touch PWNED1)'`touch PWNED2`";
  const auto r = RunQuadtune(
      std::vector<std::string>{"bench", "--scaling", "--quick", "--out", out.string()}, root);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(IsPng(out / "scaling_horizon.png"));
  EXPECT_EQ(Sentinels(root), std::vector<std::string>{});
  fs::remove_all(root);
}

// ---- Inputs read like a config: bounded, checked, errors located, exit 2 ----

struct Refusal {
  int status = -1;
  std::string err;
};

// `quadtune plot ARGS DIR` under a time limit (a read that blocks must fail
// the test, not hang it).
Refusal PlotWithin(const fs::path& dir, const std::string& args = "") {
  const fs::path err = dir.parent_path() / (dir.filename().string() + ".err");
  const std::string cmd = "timeout 60 " + std::string(QUADTUNE_BINARY_DIR) + "/quadtune plot " +
                          args + " '" + dir.string() + "' >/dev/null 2>'" + err.string() +
                          "' </dev/null";
  const int status = std::system(cmd.c_str());
  Refusal r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(err)};
  fs::remove(err);
  return r;
}

// DIR/name holding `text`, beside a trajectory that would plot: the error
// must come before any figure, so plots/ must stay absent.
fs::path FolderWith(const std::string& test, const std::string& name, const std::string& text) {
  const fs::path dir = FreshDir(test);
  fs::create_directories(dir);
  std::ofstream(dir / "trajectory.csv") << "t,z,z_ref\n0,0,1\n1,0.5,1\n2,0.9,1\n";
  std::ofstream(dir / name) << text;
  return dir;
}

TEST(PlotCommand, MalformedCsvIsALocatedErrorWithNothingWritten) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"history.csv", "", "history.csv:1:1: an empty file"},
      {"history.csv", "evaluations,best_J,iteration\n",
       "history.csv:2:1: no rows after the header"},
      {"history.csv", "evaluations,iteration\n10,1\n", "history.csv:1:1: no column 'best_J'"},
      {"history.csv", "evaluations,best_J,iteration\n10,3,1\n20,abc,2\n",
       "history.csv:3:4: column 'best_J' = 'abc': not a number"},
      {"history.csv", "evaluations,best_J,iteration\n10,3,1\n20, 2,2\n",
       "history.csv:3:4: column 'best_J' = ' 2': not a number"},
      {"history.csv", "evaluations,best_J,iteration\n10,0x1p3,1\n",
       "history.csv:2:4: column 'best_J' = '0x1p3': not a number"},
      {"convergence.csv", "evaluations,pso,cmaes\n10,3,4\n20,2,3,9\n",
       "convergence.csv:3:8: a row of 4 fields; the header has 3 columns"},
      {"convergence.csv", "evaluations,pso,cmaes\n10,3,4\n20,2\n",
       "convergence.csv:3:5: a row of 2 fields; the header has 3 columns"},
      {"data_profile.csv", "evaluations,\"pso\n10,1\n",
       "data_profile.csv:1:13: a quoted field with no closing quote"},
      {"data_profile.csv", "evaluations,\"pso\"x\n10,1\n",
       "data_profile.csv:1:18: text after a field's closing quote"},
      {"overlay.csv", "t,a,b\n0,1,2\n", "overlay.csv:1:1: no NAME_z and NAME_attitude_error_deg"},
      {"table.csv", "point,optimizer,J\n0,pso,x\n",
       "table.csv:2:7: column 'J' = 'x': not a number"},
      {"trajectory.csv", "t\n0\n", "trajectory.csv:1:1: a header of one column"},
  };
  for (const auto& [name, text, message] : cases) {
    const fs::path dir = FolderWith("plot_malformed", name, text);
    const Refusal r = PlotWithin(dir);
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(dir.string() + "/" + message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "plots")) << message;
    fs::remove_all(dir);
  }
}

// What quadtune's writers write is read: empty cells (no value), inf and
// nan (a diverged run's %g), quoted texts in table.csv with commas, quotes
// and line breaks, a header name with a line break.
TEST(PlotCommand, ReadsWhatTheWritersWrite) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = FreshDir("plot_writers");
  fs::create_directories(dir);
  std::ofstream(dir / "history.csv") << "evaluations,best_J,iteration\n10,,1\n20,inf,2\n30,4,3\n"
                                        "40,-nan,4\n50,2.5e-1,5\n";
  std::ofstream(dir / "table.csv")
      << "point,optimizer,seed,J,status\n0,\"a,b\",1,3.5,ok\n1,\"q\"\"r\nnext\",2,,\"no point, "
         "\"\"diverged\"\"\"\n2,pso,3,2.25,ok\n";
  std::ofstream(dir / "convergence.csv") << "evaluations,\"two\nlines\",pso\n10,3,4\n20,2,3\n";
  const Refusal r = PlotWithin(dir);
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* name : {"convergence", "sweep"})
    EXPECT_TRUE(IsPng(dir / "plots" / (std::string(name) + ".png"))) << name;
  // The sweep's points go to gnuplot as data, the J of each (none for 1).
  EXPECT_NE(ReadFile(dir / "plots" / "sweep.gp").find("$points << EOD\n0,3.5\n1,\n2,2.25\nEOD\n"),
            std::string::npos);
  // The header's two lines are skipped as one header.
  EXPECT_NE(ReadFile(dir / "plots" / "convergence.gp").find("'convergence.csv' skip 2 using"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(PlotCommand, RefusesFifosDevicesAndFilesOverTheLimit) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  {  // A FIFO with no writer: refused, never waited on.
    const fs::path dir = FreshDir("plot_fifo");
    fs::create_directories(dir);
    ASSERT_EQ(::mkfifo((dir / "trajectory.csv").c_str(), 0644), 0);
    const Refusal r = PlotWithin(dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(dir.string() + "/trajectory.csv: a FIFO, not a regular file"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "plots"));
    fs::remove_all(dir);
  }
  {  // /dev/zero behind a link (read without a bound, it once grew to 24 GB).
    const fs::path dir = FolderWith("plot_zero", "convergence.csv", "");
    fs::remove(dir / "convergence.csv");
    fs::create_symlink("/dev/zero", dir / "convergence.csv");
    const Refusal r = PlotWithin(dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("convergence.csv: a character device, not a regular file"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "plots"));
    fs::remove_all(dir);
  }
  {  // A config.resolved.yaml that is a FIFO: refused too.
    const fs::path dir = FreshDir("plot_fifo_config");
    fs::create_directories(dir);
    std::ofstream(dir / "trajectory.csv")
        << "t,Psi,sensor_x,sensor_y,sensor_z\n0,1,1,0,0\n1,2,0,1,0\n";
    ASSERT_EQ(::mkfifo((dir / "config.resolved.yaml").c_str(), 0644), 0);
    const Refusal r = PlotWithin(dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("config.resolved.yaml: a FIFO"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "plots"));
    fs::remove_all(dir);
  }
  {  // Over --max-bytes: refused, and plotted once the limit is raised.
    std::string text = "evaluations,best_J,iteration\n";
    for (int i = 1; i <= 100; ++i)
      text += std::to_string(i) + "," + std::to_string(200 - i) + "," + std::to_string(i) + "\n";
    const fs::path dir = FolderWith("plot_big", "history.csv", text);
    const Refusal r = PlotWithin(dir, "--max-bytes 1000");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("history.csv: " + std::to_string(text.size()) +
                         " bytes, more than the limit of 1000 bytes (raise it with quadtune plot "
                         "--max-bytes N)"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "plots"));
    EXPECT_EQ(PlotWithin(dir, "--max-bytes " + std::to_string(text.size())).status, 0);
    EXPECT_TRUE(IsPng(dir / "plots" / "convergence.png"));
    fs::remove_all(dir);
  }
  {  // plots/ is a link someone left: the figures would go elsewhere.
    const fs::path dir = FolderWith("plot_linked", "x", "");
    const fs::path elsewhere = dir.string() + "_elsewhere";
    fs::create_directories(elsewhere);
    fs::create_symlink(elsewhere, dir / "plots");
    const Refusal r = PlotWithin(dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("plots' is a symbolic link"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(elsewhere));
    fs::remove_all(elsewhere);
    fs::remove_all(dir);
  }
}

// config.resolved.yaml (the cones of a GAC run) is read as a config: a
// malformed value is a located error, not a figure without its cones.
TEST(PlotCommand, MalformedResolvedConfigIsALocatedError) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = FreshDir("plot_bad_cones");
  fs::create_directories(dir);
  std::ofstream(dir / "trajectory.csv")
      << "t,Psi,sensor_x,sensor_y,sensor_z\n0,1,1,0,0\n1,2,0,1,0\n";
  std::ofstream(dir / "config.resolved.yaml")
      << "controller:\n  gac:\n    constraints:\n      - {v: [1, 0, 0], theta_deg: abc}\n";
  Refusal r = PlotWithin(dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("config.resolved.yaml:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("controller.gac.constraints[0].theta_deg: must be a finite number"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "plots"));
  std::ofstream(dir / "config.resolved.yaml") << "controller: [unclosed\n";
  r = PlotWithin(dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("config.resolved.yaml:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "plots"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadtune::cli
