// quadtune plot DIR: PNG figures, through gnuplot, for whatever DIR holds.
//
//   history.csv           convergence.png    best J against evaluations (Fig. 4.6), and
//                                            its gap to the best J found, log-scaled
//   convergence.csv       convergence.png    one curve per optimiser (compare), likewise
//   data_profile.csv      data_profile.png   share of runs at the target
//   trajectory.csv        responses.png      z, phi, theta, psi against references (Fig. 4.7)
//                         rotors.png         applied rotor speeds (Fig. 4.8)
//                         disturbances.png   d_i and their estimates (Figs. 4.3, 4.16)
//                         gac.png            Psi and the constraint angles, each cone's
//                                            half-angle a limit line (Figs. 4.14, 4.15)
//                         sphere.png         the sensor's path on the sphere, each cone
//                                            a cap (Fig. 4.17); cones from config.resolved.yaml
//   table.csv (sweep)     sweep.png          J per point, as bars
//   overlay.csv           controllers.png    z and attitude error against time, one
//                                            curve per controller (compare, Fig. 4.18)
//   overlay_published.csv controllers_published.png  the same at the published gains
// Scripts and figures go to DIR/plots/; each PNG is rendered to a temporary
// name and renamed into place. Text is not "enhanced": names such as
// LN_COBYLA print as written, not with subscripts.
#include "cli/commands/plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "cli/io/output.h"
#include "config/config_tree.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Header(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
  return cols;
}

int Col(const std::vector<std::string>& cols, const std::string& name) {
  for (size_t i = 0; i < cols.size(); ++i)
    if (cols[i] == name) return static_cast<int>(i) + 1;  // gnuplot counts from 1
  return 0;
}

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

std::string Preamble(const fs::path& png, int width = 1000, int height = 600) {
  std::ostringstream os;
  os << "set terminal pngcairo noenhanced size " << width << "," << height << " font 'Sans,10'\n"
     << "set termoption noenhanced\n"
     << "set output " << Quote(png) << "\n"
     << "set datafile separator ','\nset grid\nset key outside right\nset format y '%g'\n";
  return os.str();
}

bool Render(const fs::path& dir, const std::string& name, const std::string& script,
            std::vector<std::string>* made, int width = 1000, int height = 600) {
  const fs::path plots = dir / "plots";
  fs::create_directories(plots);
  const fs::path tmp = plots / ("." + name + ".tmp.png");
  const fs::path gp = plots / (name + ".gp");
  WriteFileAtomic(gp, Preamble(tmp, width, height) + script);
  const std::string cmd = "gnuplot " + Quote(gp) + " 2>" + Quote(plots / (name + ".log"));
  if (std::system(cmd.c_str()) != 0 || !fs::exists(tmp) || fs::file_size(tmp) == 0) {
    std::cerr << "quadtune plot: gnuplot failed on " << gp.string() << " (see " << name
              << ".log)\n";
    fs::remove(tmp);
    return false;
  }
  fs::rename(tmp, plots / (name + ".png"));
  fs::remove(plots / (name + ".log"));
  made->push_back((plots / (name + ".png")).string());
  return true;
}

// The smallest finite number in the CSV's columns `use` (0-based; the best
// J found).
double MinimumOfColumns(const fs::path& csv, const std::vector<size_t>& use) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  double best = std::numeric_limits<double>::infinity();
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (size_t c = 0; std::getline(ss, cell, ','); ++c) {
      if (cell.empty() || std::find(use.begin(), use.end(), c) == use.end()) continue;
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end != cell.c_str() && std::isfinite(v)) best = std::min(best, v);
    }
  }
  return best;
}

// Two panels: the curves as they are, and their gap to the best J found on a
// log axis (every method ends within a per cent; a linear axis hides that).
// A gap of exactly 0 (the best itself) has no logarithm and is left out.
// `only`: the one column to draw (history.csv's best_J); empty: every
// column after the first (one per optimiser).
std::string ConvergenceScript(const fs::path& csv, const std::string& title,
                              const std::string& ylabel, const std::string& only = "") {
  const auto cols = Header(csv);
  std::vector<size_t> use;
  for (size_t c = 1; c < cols.size(); ++c)
    if (only.empty() || cols[c] == only) use.push_back(c);
  const double best = MinimumOfColumns(csv, use);
  std::ostringstream s;
  s << "set multiplot layout 2,1 title '" << title << "'\nset xlabel 'evaluations'\nset ylabel '"
    << ylabel << "'\nplot ";
  for (size_t c : use)
    s << (c != use.front() ? ", " : "") << Quote(csv) << " using 1:" << c + 1
      << " with steps lw 2 title '" << cols[c] << "'";
  std::ostringstream shown;
  shown.precision(6);
  shown << best;
  s << "\nset logscale y\nset format y '%.0e'\nset ylabel 'J - best J (" << shown.str()
    << ")'\nplot ";
  for (size_t c : use)
    s << (c != use.front() ? ", " : "") << Quote(csv) << " using 1:(($" << c + 1 << ") - "
      << FormatDouble(best) << " > 0 ? ($" << c + 1 << ") - " << FormatDouble(best)
      << " : 1/0) with steps lw 2 title '" << cols[c] << "'";
  s << "\nunset logscale y\nunset multiplot\n";
  return s.str();
}

// The forbidden cones of a GAC run (unit axis, half-angle in degrees), from
// the folder's config.resolved.yaml; empty when there is none.
std::vector<std::pair<std::array<double, 3>, double>> Cones(const fs::path& dir) {
  std::vector<std::pair<std::array<double, 3>, double>> cones;
  if (!fs::exists(dir / "config.resolved.yaml")) return cones;
  // A missing or malformed value throws: the figure then goes without caps.
  auto at = [](const config::ConfigValue* map, const char* key) {
    const config::ConfigValue* v = map != nullptr ? map->Find(key) : nullptr;
    if (v == nullptr) throw std::runtime_error(std::string("no ") + key);
    return v;
  };
  auto number = [](const config::ConfigValue* v, size_t i) {
    if (v->kind != config::ConfigValue::Kind::kSequence || i >= v->sequence.size() ||
        v->sequence[i].kind != config::ConfigValue::Kind::kScalar)
      throw std::runtime_error("not a list of numbers");
    return std::stod(v->sequence[i].scalar);
  };
  try {
    const config::ConfigValue root =
        config::LoadConfigFile((dir / "config.resolved.yaml").string());
    const config::ConfigValue* controller = root.Find("controller");
    const config::ConfigValue* gac = controller != nullptr ? controller->Find("gac") : nullptr;
    const config::ConfigValue* list = gac != nullptr ? gac->Find("constraints") : nullptr;
    if (list == nullptr || list->kind != config::ConfigValue::Kind::kSequence) return cones;
    for (const config::ConfigValue& c : list->sequence) {
      const config::ConfigValue* axis = at(&c, "v");
      std::array<double, 3> v = {number(axis, 0), number(axis, 1), number(axis, 2)};
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (!(n > 0)) continue;
      for (double& x : v) x /= n;
      const config::ConfigValue* theta = at(&c, "theta_deg");
      if (theta->kind != config::ConfigValue::Kind::kScalar)
        throw std::runtime_error("theta_deg: not a number");
      cones.emplace_back(v, std::stod(theta->scalar));
    }
  } catch (const std::exception&) {
    cones.clear();  // a figure without caps rather than none at all
  }
  return cones;
}

// Cone i as a cap on the unit sphere: rings at polar angles 0..theta about
// its axis (gnuplot grid blocks, one per ring, comma-separated like every
// data file here), the last ring its edge.
std::string CapData(const std::array<double, 3>& a, double theta_deg) {
  // Two unit vectors orthogonal to the axis.
  std::array<double, 3> e1 = std::fabs(a[2]) < 0.9 ? std::array<double, 3>{-a[1], a[0], 0.0}
                                                   : std::array<double, 3>{0.0, -a[2], a[1]};
  double n = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& x : e1) x /= n;
  const std::array<double, 3> e2 = {a[1] * e1[2] - a[2] * e1[1], a[2] * e1[0] - a[0] * e1[2],
                                    a[0] * e1[1] - a[1] * e1[0]};
  std::ostringstream os;
  os.precision(12);
  const int rings = 8, points = 48;
  for (int k = 0; k <= rings; ++k) {
    const double v = theta_deg * M_PI / 180.0 * k / rings;
    for (int j = 0; j <= points; ++j) {
      const double u = 2.0 * M_PI * j / points;
      for (int d = 0; d < 3; ++d)
        os << (d ? "," : "")
           << std::cos(v) * a[d] + std::sin(v) * (std::cos(u) * e1[d] + std::sin(u) * e2[d]);
      os << "\n";
    }
    os << "\n";
  }
  return os.str();
}

void TrajectoryPlots(const fs::path& dir, std::vector<std::string>* made, bool* ok) {
  const fs::path csv = dir / "trajectory.csv";
  const auto cols = Header(csv);
  const std::string data = Quote(csv);
  std::ostringstream r;
  r << "set multiplot layout 2,2 title 'Responses against references'\nset xlabel 't (s)'\n";
  const char* outputs[4] = {"z", "phi", "theta", "psi"};
  for (const char* o : outputs) {
    const int c = Col(cols, o), ref = Col(cols, std::string(o) + "_ref");
    if (c == 0) continue;
    const bool angle = std::string(o) != "z";
    const std::string scale = angle ? "*180/pi" : "";
    r << "set ylabel '" << o << (angle ? " (deg)" : " (m)") << "'\n"
      << "plot " << data << " using 1:($" << c << scale << ") with lines lw 2 title '" << o << "'";
    if (ref) r << ", '' using 1:($" << ref << scale << ") with lines dt 2 lw 2 title 'reference'";
    r << "\n";
  }
  r << "unset multiplot\n";
  *ok &= Render(dir, "responses", r.str(), made);

  std::ostringstream w;
  w << "set title 'Applied rotor speeds'\nset xlabel 't (s)'\nset ylabel 'w (rad/s)'\nplot ";
  for (int i = 1; i <= 4; ++i)
    w << (i > 1 ? ", " : "") << data << " using 1:" << Col(cols, "w" + std::to_string(i))
      << " with lines title 'w" << i << "'";
  w << "\n";
  *ok &= Render(dir, "rotors", w.str(), made);

  if (Col(cols, "d1") && Col(cols, "d1_hat")) {
    std::ostringstream d;
    d << "set multiplot layout 2,2 title 'Disturbances and their estimates'\nset xlabel 't (s)'\n";
    for (int i = 1; i <= 4; ++i) {
      const std::string n = "d" + std::to_string(i);
      d << "plot " << data << " using 1:" << Col(cols, n) << " with lines lw 2 title '" << n
        << "', '' using 1:" << Col(cols, n + "_hat") << " with lines dt 2 lw 2 title '" << n
        << " estimate'\n";
    }
    d << "unset multiplot\n";
    *ok &= Render(dir, "disturbances", d.str(), made);
  }
  if (Col(cols, "Psi")) {
    std::ostringstream g;
    g << "set multiplot layout 2,1\nset xlabel 't (s)'\nset ylabel 'Psi'\nset logscale y\nplot "
      << data << " using 1:" << Col(cols, "Psi")
      << " with lines lw 2 title 'Psi = A B'\nunset logscale y\n"
      << "set ylabel 'angle to cone axis (deg)'\nplot ";
    bool first = true;
    for (int i = 1; Col(cols, "constraint_angle_deg_" + std::to_string(i)); ++i) {
      g << (first ? "" : ", ") << data
        << " using 1:" << Col(cols, "constraint_angle_deg_" + std::to_string(i))
        << " with lines lw 2 title 'cone " << i << "'";
      first = false;
    }
    const auto cones = Cones(dir);
    for (size_t i = 0; i < cones.size() && !first; ++i)
      g << ", " << FormatDouble(cones[i].second) << " with lines dt 2 lw 2 lc " << i + 1
        << " title 'cone " << i + 1 << " half-angle " << FormatDouble(cones[i].second)
        << " deg (limit)'";
    if (first) g << data << " using 1:(0) with lines title 'no cones'";
    g << "\nunset multiplot\n";
    *ok &= Render(dir, "gac", g.str(), made);
  }
  if (Col(cols, "sensor_x")) {
    std::ostringstream s;
    s << "set title 'Sensor direction R r on the unit sphere'\nset view equal xyz\nset xrange "
         "[-1:1]\nset yrange [-1:1]\n"
      << "set zrange [-1:1]\nset parametric\nset isosamples 18,12\nset urange [0:2*pi]\nset vrange "
         "[-pi/2:pi/2]\n"
      << "splot cos(u)*cos(v),sin(u)*cos(v),sin(v) with lines lc rgb '#dddddd' title '', " << data
      << " using " << Col(cols, "sensor_x") << ":" << Col(cols, "sensor_y") << ":"
      << Col(cols, "sensor_z") << " with lines lw 3 lc rgb 'red' title 'sensor path'";
    const auto cones = Cones(dir);
    if (!cones.empty()) {
      // Look down the first cone's axis (gnuplot's view: rot_x from the +z
      // axis, rot_z about it; rot_z = azimuth + 90 deg faces the azimuth).
      const auto& a = cones.front().first;
      const double az = std::atan2(a[1], a[0]) * 180.0 / M_PI,
                   el = std::asin(std::clamp(a[2], -1.0, 1.0)) * 180.0 / M_PI;
      const std::string view = "set view " + FormatDouble(std::clamp(90.0 - el, 0.0, 180.0)) +
                               ", " + FormatDouble(std::fmod(az + 90.0 + 720.0, 360.0)) + "\n";
      const std::string script = s.str();
      s.str("");
      s << view << script;
    }
    for (size_t i = 0; i < cones.size(); ++i) {
      const fs::path cap = dir / "plots" / ("cone" + std::to_string(i + 1) + ".dat");
      fs::create_directories(cap.parent_path());
      WriteFileAtomic(cap, CapData(cones[i].first, cones[i].second));
      s << ", " << Quote(cap) << " using 1:2:3 with lines lw 1 lc rgb '#3060c0' title 'cone "
        << i + 1 << " (forbidden, " << FormatDouble(cones[i].second) << " deg)'";
    }
    s << "\n";
    *ok &= Render(dir, "sphere", s.str(), made);
  }
}

}  // namespace

int RunPlot(const PlotArgs& args) {
  const fs::path dir = args.dir;
  if (!fs::is_directory(dir)) throw config::ConfigError("plot: '" + args.dir + "' is not a folder");
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    std::cerr << "quadtune plot: gnuplot is not installed; install the Debian package gnuplot-nox "
                 "(scripts/bootstrap does) and run again\n";
    return 1;
  }
  std::vector<std::string> made;
  bool ok = true;
  if (fs::exists(dir / "history.csv")) {
    ok &= Render(
        dir, "convergence",
        ConvergenceScript(dir / "history.csv", "Best cost against evaluations", "best J", "best_J"),
        &made, 1000, 800);
  }
  for (const char* name : {"convergence", "data_profile"}) {
    const fs::path csv = dir / (std::string(name) + ".csv");
    if (!fs::exists(csv)) continue;
    if (std::string(name) == "convergence") {
      ok &=
          Render(dir, name, ConvergenceScript(csv, "Median best cost over seeds", "median best J"),
                 &made, 1000, 800);
      continue;
    }
    const auto cols = Header(csv);
    std::ostringstream s;
    s << "set title '"
      << (std::string(name) == "convergence" ? "Median best cost over seeds" : "Data profile")
      << "'\nset xlabel 'evaluations'\nset ylabel '"
      << (std::string(name) == "convergence" ? "median best J" : "share of runs at the target")
      << "'\nplot ";
    for (size_t c = 1; c < cols.size(); ++c)
      s << (c > 1 ? ", " : "") << Quote(csv) << " using 1:" << c + 1 << " with lines lw 2 title '"
        << cols[c] << "'";
    s << "\n";
    ok &= Render(dir, name, s.str(), &made);
  }
  if (fs::exists(dir / "trajectory.csv")) TrajectoryPlots(dir, &made, &ok);
  if (fs::exists(dir / "table.csv")) {
    const auto cols = Header(dir / "table.csv");
    ok &= Render(dir, "sweep",
                 "set title 'Tuned cost per sweep point'\nset style data histograms\nset style "
                 "fill solid 0.7\n"
                 "set xlabel 'point'\nset ylabel 'J'\nset boxwidth 0.8\nplot " +
                     Quote(dir / "table.csv") + " using " + std::to_string(Col(cols, "J")) +
                     ":xtic(1) title 'J'\n",
                 &made);
  }
  // The controller comparison against time (Fig. 4.18): z above, the
  // attitude error angle below, one curve per controller.
  for (const auto& [file, name, what] :
       {std::tuple<const char*, const char*, const char*>{"overlay.csv", "controllers",
                                                          "tuned gains (best seed)"},
        {"overlay_published.csv", "controllers_published", "published gains"}}) {
    const fs::path csv = dir / file;
    if (!fs::exists(csv)) continue;
    const auto cols = Header(csv);
    std::ostringstream s;
    s << "set multiplot layout 2,1 title 'Controllers at their " << what
      << "'\nset xlabel 't (s)'\nset ylabel 'z (m)'\nplot ";
    bool first = true;
    for (size_t c = 1; c < cols.size(); ++c) {
      const std::string& n = cols[c];
      if (n.size() < 2 || n.compare(n.size() - 2, 2, "_z") != 0) continue;
      s << (first ? "" : ", ") << Quote(csv) << " using 1:" << c + 1 << " with lines lw 2 title '"
        << n.substr(0, n.size() - 2) << "'";
      first = false;
    }
    s << "\nset ylabel 'attitude error (deg)'\nplot ";
    first = true;
    const std::string suffix = "_attitude_error_deg";
    for (size_t c = 1; c < cols.size(); ++c) {
      const std::string& n = cols[c];
      if (n.size() <= suffix.size() ||
          n.compare(n.size() - suffix.size(), suffix.size(), suffix) != 0)
        continue;
      s << (first ? "" : ", ") << Quote(csv) << " using 1:" << c + 1 << " with lines lw 2 title '"
        << n.substr(0, n.size() - suffix.size()) << "'";
      first = false;
    }
    s << "\nunset multiplot\n";
    ok &= Render(dir, name, s.str(), &made, 1000, 800);
  }
  if (made.empty() && ok) {
    std::cerr
        << "quadtune plot: nothing to plot in '" << args.dir
        << "' (expected history.csv, trajectory.csv, table.csv, convergence.csv or overlay.csv)\n";
    return 2;
  }
  for (const auto& m : made) std::cout << m << "\n";
  return ok ? 0 : 1;
}

}  // namespace quadtune::cli
