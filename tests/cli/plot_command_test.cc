#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli/commands/plot.h"
#include "cli/commands/simulate.h"
#include "tests/testing/files.h"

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
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot not installed";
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
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot not installed";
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

}  // namespace
}  // namespace quadtune::cli
