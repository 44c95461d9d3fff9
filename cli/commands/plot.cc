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
//
// Results folders are shared, so nothing in one is ever run as code:
// gnuplot is started without a shell (cli/io/process.h) with DIR as its
// working directory, and its scripts name their files by fixed relative
// names ('trajectory.csv', 'plots/cone1.dat'), so no folder name reaches a
// script or a command line; every text from a file (a CSV header, an optimiser's name) reaches a
// script only as a single-quoted gnuplot string literal (Literal), where gnuplot substitutes
// nothing.
//
// Every input is read and checked before anything is written, like a config
// (docs/troubleshooting.md, "Plotting"): a regular file (a FIFO or a device
// is refused unopened or unread), at most --max-bytes, a CSV whose rows
// have the header's column count and whose number cells are numbers; an
// error names the file, line and column and exits 2.
#include "cli/commands/plot.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <tuple>
#include <vector>

#include "cli/io/output.h"
#include "cli/io/process.h"
#include "quadtune/config/config_tree.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;
using config::ConfigError;

// `text` as a gnuplot string literal that prints as written. Single quotes:
// inside them gnuplot does no backslash processing, no backquote (command)
// substitution and no @ (macro) substitution, and a quote is written twice
// (gnuplot's documentation, "quote marks" and "substitution"; the figures
// are noenhanced, so no markup either). A line break would end the command
// and other control characters do not print, so those are shown escaped
// (\n, \x01): the literal never spans two lines.
std::string Literal(const std::string& text) {
  std::string out = "'";
  for (char c : Shown(text)) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// ---- Reading the inputs ----

// What a path is when it is not a regular file.
std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

// Whether DIR holds something of this name (a dangling link included: it is
// an input that cannot be read, said so, not silently skipped).
bool Present(const fs::path& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

// The bytes of `path`, a regular file of at most `max_bytes`. stat refuses a
// FIFO or a device before it is opened; O_NONBLOCK keeps the open of one
// swapped in meanwhile from waiting for a writer, and fstat refuses it then.
// The read stops one byte past the limit, so a file that grows is refused
// too. `raise` says how to raise the limit.
std::string ReadInput(const fs::path& path, const std::string& shown, uint64_t max_bytes,
                      const std::string& raise) {
  auto refuse_kind = [&](mode_t mode) {
    throw ConfigError(shown + ": " + KindOf(mode) +
                      ", not a regular file (plot reads regular files only)");
  };
  auto refuse_size = [&](const std::string& size) {
    throw ConfigError(shown + ": " + size + " bytes, more than the limit of " +
                      std::to_string(max_bytes) + " bytes (" + raise + ")");
  };
  auto refuse_open = [&](int err) {
    throw ConfigError(shown + ": cannot read it (" +
                      (err == ELOOP ? std::string("a symbolic link loop") : std::strerror(err)) +
                      ")");
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) refuse_open(errno);
  if (!S_ISREG(st.st_mode)) refuse_kind(st.st_mode);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) refuse_open(errno);
  std::string text;
  try {
    if (::fstat(fd, &st) != 0) refuse_open(errno);
    if (!S_ISREG(st.st_mode)) refuse_kind(st.st_mode);
    if (static_cast<uint64_t>(st.st_size) > max_bytes) refuse_size(std::to_string(st.st_size));
    text.reserve(static_cast<size_t>(st.st_size));
    char buffer[65536];
    for (;;) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) refuse_open(errno);
      if (n == 0) break;
      text.append(buffer, static_cast<size_t>(n));
      if (text.size() > max_bytes) refuse_size("more than " + std::to_string(max_bytes));
    }
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return text;
}

// A number cell as quadtune's writers write one (FormatDouble's %g, or an
// empty cell for no value): an optional minus, digits with an optional
// point, an optional exponent; or inf, -inf, nan, -nan (%g of a value that
// is not finite). Nothing else: no spaces, no hexadecimal, no trailing text.
// Empty and not-finite cells are numbers gnuplot leaves out of a curve.
bool ParseNumber(const std::string& s, double* value) {
  *value = std::numeric_limits<double>::quiet_NaN();
  if (s.empty() || s == "nan" || s == "-nan") return true;
  if (s == "inf" || s == "-inf") {
    *value = s[0] == '-' ? -HUGE_VAL : HUGE_VAL;
    return true;
  }
  size_t i = s[0] == '-' ? 1 : 0, digits = 0;
  for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) ++digits;
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) ++digits;
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const size_t exponent = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == exponent) return false;
  }
  if (i != s.size()) return false;
  *value = std::strtod(s.c_str(), nullptr);  // the C locale: quadtune sets none
  return true;
}

struct CsvField {
  std::string text;
  size_t line = 0, column = 0;  // where it starts, 1-based
};

// RFC 4180 records, as Table::Csv writes them: comma-separated, a field
// with a comma, a quote or a line break in quotes (a quote in it doubled);
// lines end with \n or \r\n. Every error names FILE:LINE:COLUMN.
class CsvParser {
 public:
  CsvParser(const std::string& text, std::string file) : text_(text), file_(std::move(file)) {}

  [[noreturn]] void Fail(size_t line, size_t column, const std::string& why) const {
    throw ConfigError(file_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                      why);
  }
  size_t line() const { return line_; }
  size_t column() const { return pos_ - line_start_ + 1; }

  // The next record's fields; false at the end of the text.
  bool Next(std::vector<CsvField>* fields) {
    fields->clear();
    if (pos_ >= text_.size()) return false;
    for (;;) {
      CsvField f;
      f.line = line_;
      f.column = column();
      if (pos_ < text_.size() && text_[pos_] == '"') {
        for (++pos_;; ++pos_) {
          if (pos_ >= text_.size()) Fail(f.line, f.column, "a quoted field with no closing quote");
          const char c = text_[pos_];
          if (c == '"' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
            f.text += '"';
            ++pos_;
          } else if (c == '"') {
            ++pos_;
            break;
          } else {
            f.text += c;
            if (c == '\n') {
              ++line_;
              line_start_ = pos_ + 1;
            }
          }
        }
        if (pos_ < text_.size() && text_[pos_] != ',' && !AtLineEnd())
          Fail(line_, column(),
               "text after a field's closing quote (a quote inside a quoted field is written "
               "twice)");
      } else {
        size_t end = text_.find_first_of(",\n", pos_);
        if (end == std::string::npos) end = text_.size();
        size_t stop = end;
        if (end < text_.size() && text_[end] == '\n' && stop > pos_ && text_[stop - 1] == '\r')
          --stop;
        f.text.assign(text_, pos_, stop - pos_);
        pos_ = stop;
      }
      fields->push_back(std::move(f));
      if (pos_ >= text_.size()) return true;  // the last line without its line break
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      pos_ += text_[pos_] == '\r' ? 2 : 1;  // AtLineEnd
      ++line_;
      line_start_ = pos_;
      return true;
    }
  }

 private:
  bool AtLineEnd() const {
    return text_[pos_] == '\n' ||
           (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n');
  }

  const std::string& text_;
  std::string file_;
  size_t pos_ = 0, line_start_ = 0;
  size_t line_ = 1;
};

// What a figure needs of one CSV.
struct CsvSpec {
  std::string name;                   // in DIR
  std::vector<std::string> required;  // columns it cannot do without
  // Every column holds numbers; otherwise only the first and `required`
  // do (table.csv's other columns hold texts: optimiser names, statuses).
  bool all_numbers = true;
  std::vector<std::string> keep;  // columns whose cells are kept (table.csv's point and J)
};

// A CSV read and checked: gnuplot reads the file itself (by `name`,
// relative to DIR), skipping the header's lines; the checks guarantee it
// finds what was checked.
struct CsvInput {
  std::string name;
  std::string shown;  // DIR/name, as messages show it
  std::vector<std::string> header;
  size_t header_lines = 1;  // a quoted name may hold a line break
  // Per column: the smallest and the largest finite number (+inf, -inf: none).
  std::vector<double> smallest, largest;
  std::vector<std::vector<std::string>> kept;  // per row: the cells of CsvSpec::keep
};

CsvInput ReadCsv(const fs::path& dir, const std::string& shown_dir, const CsvSpec& spec,
                 uint64_t max_bytes) {
  const std::string shown = Shown((fs::path(shown_dir) / spec.name).string());
  const std::string text =
      ReadInput(dir / spec.name, shown, max_bytes, "raise it with quadtune plot --max-bytes N");
  CsvParser csv(text, shown);
  CsvInput in;
  in.name = spec.name;
  in.shown = shown;
  std::vector<CsvField> fields;
  if (!csv.Next(&fields)) csv.Fail(1, 1, "an empty file (a CSV starts with its header line)");
  for (const CsvField& f : fields) in.header.push_back(f.text);
  in.header_lines = csv.line() - 1;
  auto joined = [&] {
    std::string all;
    for (const std::string& h : in.header) all += (all.empty() ? "" : ",") + h;
    return Shown(all, 200);
  };
  if (in.header.size() < 2)
    csv.Fail(1, 1,
             "a header of one column ('" + joined() + "'): a figure needs x and at least one y");
  std::vector<bool> number(in.header.size(), spec.all_numbers);
  number[0] = true;
  for (const std::string& r : spec.required) {
    const auto at = std::find(in.header.begin(), in.header.end(), r);
    if (at == in.header.end())
      csv.Fail(1, 1, "no column '" + r + "' (the header is '" + joined() + "')");
    number[static_cast<size_t>(at - in.header.begin())] = true;
  }
  std::vector<size_t> keep;
  for (const std::string& k : spec.keep)
    keep.push_back(
        static_cast<size_t>(std::find(in.header.begin(), in.header.end(), k) - in.header.begin()));
  in.smallest.assign(in.header.size(), HUGE_VAL);
  in.largest.assign(in.header.size(), -HUGE_VAL);
  size_t rows = 0;
  while (csv.Next(&fields)) {
    ++rows;
    if (fields.size() > in.header.size()) {
      const CsvField& extra = fields[in.header.size()];
      csv.Fail(extra.line, extra.column,
               "a row of " + std::to_string(fields.size()) + " fields; the header has " +
                   std::to_string(in.header.size()) + " columns");
    }
    if (fields.size() < in.header.size()) {
      const CsvField& last = fields.back();
      csv.Fail(last.line, last.column + last.text.size(),
               "a row of " + std::to_string(fields.size()) + " field" +
                   (fields.size() == 1 ? "" : "s") + "; the header has " +
                   std::to_string(in.header.size()) + " columns");
    }
    for (size_t c = 0; c < fields.size(); ++c) {
      if (!number[c]) continue;
      double v = 0.0;
      if (!ParseNumber(fields[c].text, &v))
        csv.Fail(fields[c].line, fields[c].column,
                 "column '" + Shown(in.header[c], 60) + "' = '" + Shown(fields[c].text, 60) +
                     "': not a number (a number, inf, nan or an empty cell)");
      if (std::isfinite(v)) {
        in.smallest[c] = std::min(in.smallest[c], v);
        in.largest[c] = std::max(in.largest[c], v);
      }
    }
    if (!keep.empty()) {
      std::vector<std::string> row;
      for (size_t k : keep) row.push_back(fields[k].text);
      in.kept.push_back(std::move(row));
    }
  }
  if (rows == 0) csv.Fail(in.header_lines + 1, 1, "no rows after the header");
  return in;
}

int Col(const std::vector<std::string>& cols, const std::string& name) {
  for (size_t i = 0; i < cols.size(); ++i)
    if (cols[i] == name) return static_cast<int>(i) + 1;  // gnuplot counts from 1
  return 0;
}

// The columns (0-based) whose names end in `suffix` (overlay.csv's
// NAME_z, one per controller).
std::vector<size_t> Suffixed(const std::vector<std::string>& cols, const std::string& suffix) {
  std::vector<size_t> found;
  for (size_t c = 1; c < cols.size(); ++c)
    if (cols[c].size() > suffix.size() &&
        cols[c].compare(cols[c].size() - suffix.size(), suffix.size(), suffix) == 0)
      found.push_back(c);
  return found;
}

// The CSV as a plot names it: its fixed name in DIR, its header skipped.
std::string Data(const CsvInput& csv) {
  return Literal(csv.name) + " skip " + std::to_string(csv.header_lines);
}

// ---- The figures ----

// Where a figure is drawn: gnuplot runs in `dir`.
struct Canvas {
  fs::path dir;
  fs::path gnuplot;
  std::vector<std::string>* made;
};

std::string Preamble(const std::string& png, int width, int height) {
  std::ostringstream os;
  os << "set terminal pngcairo noenhanced size " << width << "," << height << " font 'Sans,10'\n"
     << "set termoption noenhanced\n"
     << "set output " << Literal(png) << "\n"
     << "set datafile separator ','\nset grid\nset key outside right\nset format y '%g'\n";
  return os.str();
}

bool Render(const Canvas& canvas, const std::string& name, const std::string& script,
            int width = 1000, int height = 600) {
  const fs::path plots = canvas.dir / "plots";
  fs::create_directories(plots);
  // This run's own names while it draws (two plots of one folder at once
  // must not remove or rename each other's files); the script, the figure
  // and, on a failure, the log then take their place.
  const std::string own = "." + name + "." + std::to_string(::getpid());
  const std::string tmp = "plots/" + own + ".tmp.png";  // relative to DIR
  std::error_code ec;
  fs::remove(canvas.dir / tmp, ec);  // a link left in its place is not written through
  const fs::path gp = plots / (own + ".gp");
  WriteFileAtomic(gp, Preamble(tmp, width, height) + script);
  const fs::path log = plots / (own + ".log");
  const int status = RunProgram({canvas.gnuplot, {"plots/" + own + ".gp"}, canvas.dir, log});
  fs::rename(gp, plots / (name + ".gp"), ec);
  const bool drawn = status == 0 && fs::is_regular_file(fs::symlink_status(canvas.dir / tmp, ec)) &&
                     fs::file_size(canvas.dir / tmp, ec) > 0 && !ec;
  if (!drawn) {
    fs::rename(log, plots / (name + ".log"), ec);
    std::cerr << "quadtune plot: gnuplot failed on " << Shown((plots / (name + ".gp")).string())
              << " (see " << Shown((plots / (name + ".log")).string()) << ")\n";
    fs::remove(canvas.dir / tmp, ec);
    return false;
  }
  fs::rename(canvas.dir / tmp, plots / (name + ".png"));
  fs::remove(log, ec);
  canvas.made->push_back((plots / (name + ".png")).string());
  return true;
}

// Two panels: the curves as they are, and their gap to the best J found on a
// log axis (every method ends within a per cent; a linear axis hides that).
// A gap of exactly 0 (the best itself) has no logarithm and is left out;
// where every value is the best (a tuning of one generation) there is no
// gap to draw, and the figure is the first panel alone.
// `only`: the one column to draw (history.csv's best_J); empty: every
// column after the first (one per optimiser). Empty when the columns hold no
// finite number (a tuning that never found a feasible point): no curve.
std::string ConvergenceScript(const CsvInput& csv, const std::string& title,
                              const std::string& ylabel, const std::string& only = "") {
  const auto& cols = csv.header;
  std::vector<size_t> use;
  for (size_t c = 1; c < cols.size(); ++c)
    if (only.empty() || cols[c] == only) use.push_back(c);
  double best = HUGE_VAL, worst = -HUGE_VAL;
  for (size_t c : use) {
    best = std::min(best, csv.smallest[c]);
    worst = std::max(worst, csv.largest[c]);
  }
  if (!std::isfinite(best)) return "";
  const bool gaps = worst > best;
  std::ostringstream s;
  s << "set multiplot layout " << (gaps ? 2 : 1) << ",1 title " << Literal(title)
    << "\nset xlabel 'evaluations'\n"
    << "set ylabel " << Literal(ylabel) << "\nplot ";
  for (size_t c : use)
    s << (c != use.front() ? ", " : "") << Data(csv) << " using 1:" << c + 1
      << " with steps lw 2 title " << Literal(cols[c]);
  if (!gaps) return s.str() + "\nunset multiplot\n";
  std::ostringstream shown;
  shown.precision(6);
  shown << best;
  s << "\nset logscale y\nset format y '%.0e'\nset ylabel 'J - best J (" << shown.str()
    << ")'\nplot ";
  for (size_t c : use)
    s << (c != use.front() ? ", " : "") << Data(csv) << " using 1:(($" << c + 1 << ") - "
      << FormatDouble(best) << " > 0 ? ($" << c + 1 << ") - " << FormatDouble(best)
      << " : 1/0) with steps lw 2 title " << Literal(cols[c]);
  s << "\nunset logscale y\nunset multiplot\n";
  return s.str();
}

struct Cone {
  std::array<double, 3> axis;  // unit
  double theta_deg;
};

// The forbidden cones of a GAC run, from DIR's config.resolved.yaml (read
// like any config: bounded, errors located); none when there is no file or
// no controller.gac.constraints.
std::vector<Cone> Cones(const fs::path& dir, const std::string& shown_dir) {
  std::vector<Cone> cones;
  const fs::path path = dir / "config.resolved.yaml";
  if (!Present(path)) return cones;
  const std::string shown = Shown((fs::path(shown_dir) / "config.resolved.yaml").string());
  const config::ConfigValue root = config::ParseConfigText(
      ReadInput(path, shown, config::kMaxConfigBytes,
                "the limit of every config; docs/troubleshooting.md, Limits"),
      shown);
  const config::ConfigValue* controller = root.Find("controller");
  const config::ConfigValue* gac = controller != nullptr ? controller->Find("gac") : nullptr;
  const config::ConfigValue* list = gac != nullptr ? gac->Find("constraints") : nullptr;
  if (list == nullptr) return cones;
  const std::string key = "controller.gac.constraints";
  auto fail = [](const config::ConfigValue& v, const std::string& what, const std::string& why) {
    throw ConfigError(v.location.ToString() + ": " + what + ": " + why);
  };
  auto number = [&](const config::ConfigValue& v, const std::string& what) {
    double x = 0.0;
    if (v.kind != config::ConfigValue::Kind::kScalar || !ParseNumber(v.scalar, &x) ||
        !std::isfinite(x))
      fail(v, what, "must be a finite number");
    return x;
  };
  if (list->kind != config::ConfigValue::Kind::kSequence) fail(*list, key, "must be a list");
  for (size_t i = 0; i < list->sequence.size(); ++i) {
    const config::ConfigValue& c = list->sequence[i];
    const std::string at = key + "[" + std::to_string(i) + "]";
    const config::ConfigValue* axis =
        c.kind == config::ConfigValue::Kind::kMap ? c.Find("v") : nullptr;
    const config::ConfigValue* theta =
        c.kind == config::ConfigValue::Kind::kMap ? c.Find("theta_deg") : nullptr;
    if (axis == nullptr || theta == nullptr) fail(c, at, "must be a map with v and theta_deg");
    if (axis->kind != config::ConfigValue::Kind::kSequence || axis->sequence.size() != 3)
      fail(*axis, at + ".v", "must be a list of 3 numbers");
    std::array<double, 3> v{};
    for (size_t d = 0; d < 3; ++d)
      v[d] = number(axis->sequence[d], at + ".v[" + std::to_string(d) + "]");
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(n > 0) || !std::isfinite(n)) fail(*axis, at + ".v", "must be a direction (not zero)");
    for (double& x : v) x /= n;
    const double t = number(*theta, at + ".theta_deg");
    if (!(t > 0 && t <= 90)) fail(*theta, at + ".theta_deg", "must be in (0, 90]");
    cones.push_back({v, t});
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

// `cones` from config.resolved.yaml (Cones), read before anything is drawn.
void TrajectoryPlots(const Canvas& canvas, const CsvInput& csv, const std::vector<Cone>& cones,
                     bool* ok) {
  const auto& cols = csv.header;
  const std::string data = Data(csv);
  auto has_all = [&](std::initializer_list<std::string> names) {
    return std::all_of(names.begin(), names.end(),
                       [&](const std::string& n) { return Col(cols, n) != 0; });
  };
  const char* outputs[4] = {"z", "phi", "theta", "psi"};
  if (std::any_of(std::begin(outputs), std::end(outputs),
                  [&](const char* o) { return Col(cols, o) != 0; })) {
    std::ostringstream r;
    r << "set multiplot layout 2,2 title 'Responses against references'\nset xlabel 't (s)'\n";
    for (const char* o : outputs) {
      const int c = Col(cols, o), ref = Col(cols, std::string(o) + "_ref");
      if (c == 0) continue;
      const bool angle = std::string(o) != "z";
      const std::string scale = angle ? "*180/pi" : "";
      r << "set ylabel '" << o << (angle ? " (deg)" : " (m)") << "'\n"
        << "plot " << data << " using 1:($" << c << scale << ") with lines lw 2 title '" << o
        << "'";
      if (ref)
        r << ", " << data << " using 1:($" << ref << scale
          << ") with lines dt 2 lw 2 title 'reference'";
      r << "\n";
    }
    r << "unset multiplot\n";
    *ok &= Render(canvas, "responses", r.str());
  }

  if (has_all({"w1", "w2", "w3", "w4"})) {
    std::ostringstream w;
    w << "set title 'Applied rotor speeds'\nset xlabel 't (s)'\nset ylabel 'w (rad/s)'\nplot ";
    for (int i = 1; i <= 4; ++i)
      w << (i > 1 ? ", " : "") << data << " using 1:" << Col(cols, "w" + std::to_string(i))
        << " with lines title 'w" << i << "'";
    w << "\n";
    *ok &= Render(canvas, "rotors", w.str());
  }

  if (has_all({"d1", "d2", "d3", "d4", "d1_hat", "d2_hat", "d3_hat", "d4_hat"})) {
    std::ostringstream d;
    d << "set multiplot layout 2,2 title 'Disturbances and their estimates'\nset xlabel 't (s)'\n";
    for (int i = 1; i <= 4; ++i) {
      const std::string n = "d" + std::to_string(i);
      d << "plot " << data << " using 1:" << Col(cols, n) << " with lines lw 2 title '" << n
        << "', " << data << " using 1:" << Col(cols, n + "_hat") << " with lines dt 2 lw 2 title '"
        << n << " estimate'\n";
    }
    d << "unset multiplot\n";
    *ok &= Render(canvas, "disturbances", d.str());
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
    for (size_t i = 0; i < cones.size() && !first; ++i)
      g << ", " << FormatDouble(cones[i].theta_deg) << " with lines dt 2 lw 2 lc " << i + 1
        << " title 'cone " << i + 1 << " half-angle " << FormatDouble(cones[i].theta_deg)
        << " deg (limit)'";
    if (first) g << data << " using 1:(0) with lines title 'no cones'";
    g << "\nunset multiplot\n";
    *ok &= Render(canvas, "gac", g.str());
  }
  if (has_all({"sensor_x", "sensor_y", "sensor_z"})) {
    std::ostringstream s;
    if (!cones.empty()) {
      // Look down the first cone's axis (gnuplot's view: rot_x from the +z
      // axis, rot_z about it; rot_z = azimuth + 90 deg faces the azimuth).
      const auto& a = cones.front().axis;
      const double az = std::atan2(a[1], a[0]) * 180.0 / M_PI,
                   el = std::asin(std::clamp(a[2], -1.0, 1.0)) * 180.0 / M_PI;
      s << "set view " << FormatDouble(std::clamp(90.0 - el, 0.0, 180.0)) << ", "
        << FormatDouble(std::fmod(az + 90.0 + 720.0, 360.0)) << "\n";
    }
    s << "set title 'Sensor direction R r on the unit sphere'\nset view equal xyz\nset xrange "
         "[-1:1]\nset yrange [-1:1]\n"
      << "set zrange [-1:1]\nset parametric\nset isosamples 18,12\nset urange [0:2*pi]\nset vrange "
         "[-pi/2:pi/2]\n"
      << "splot cos(u)*cos(v),sin(u)*cos(v),sin(v) with lines lc rgb '#dddddd' title '', " << data
      << " using " << Col(cols, "sensor_x") << ":" << Col(cols, "sensor_y") << ":"
      << Col(cols, "sensor_z") << " with lines lw 3 lc rgb 'red' title 'sensor path'";
    for (size_t i = 0; i < cones.size(); ++i) {
      const std::string cap = "plots/cone" + std::to_string(i + 1) + ".dat";  // relative to DIR
      fs::create_directories(canvas.dir / "plots");
      WriteFileAtomic(canvas.dir / cap, CapData(cones[i].axis, cones[i].theta_deg));
      s << ", " << Literal(cap) << " using 1:2:3 with lines lw 1 lc rgb '#3060c0' title 'cone "
        << i + 1 << " (forbidden, " << FormatDouble(cones[i].theta_deg) << " deg)'";
    }
    s << "\n";
    *ok &= Render(canvas, "sphere", s.str());
  }
}

// What each input file needs to be (the figures read these columns).
const std::vector<CsvSpec>& Specs() {
  static const std::vector<CsvSpec> specs = {
      {"history.csv", {"best_J"}, true, {}},
      {"convergence.csv", {}, true, {}},
      {"data_profile.csv", {}, true, {}},
      {"trajectory.csv", {}, true, {}},
      {"table.csv", {"point", "J"}, false, {"point", "J"}},
      {"overlay.csv", {}, true, {}},
      {"overlay_published.csv", {}, true, {}},
  };
  return specs;
}

}  // namespace

int RunPlot(const PlotArgs& args) {
  const fs::path dir = args.dir;
  if (!fs::is_directory(dir)) throw ConfigError("plot: '" + Shown(args.dir) + "' is not a folder");
  const fs::path gnuplot = FindProgram("gnuplot");
  if (gnuplot.empty()) {
    std::cerr << "quadtune plot: gnuplot is not installed; install the Debian package gnuplot-nox "
                 "(scripts/bootstrap does) and run again\n";
    return 1;
  }
  // Every input is read and checked before anything is written.
  std::vector<std::pair<std::string, CsvInput>> inputs;
  for (const CsvSpec& spec : Specs())
    if (Present(dir / spec.name))
      inputs.emplace_back(spec.name, ReadCsv(dir, args.dir, spec, args.max_bytes));
  auto input = [&](const std::string& name) -> const CsvInput* {
    for (const auto& [n, in] : inputs)
      if (n == name) return &in;
    return nullptr;
  };
  if (inputs.empty()) {
    std::cerr << "quadtune plot: nothing to plot in '" << Shown(args.dir)
              << "' (expected history.csv, trajectory.csv, table.csv, convergence.csv or "
                 "overlay.csv)\n";
    return 2;
  }
  for (const char* file : {"overlay.csv", "overlay_published.csv"})
    if (const CsvInput* o = input(file);
        o != nullptr &&
        (Suffixed(o->header, "_z").empty() || Suffixed(o->header, "_attitude_error_deg").empty()))
      throw ConfigError(o->shown +
                        ":1:1: no NAME_z and NAME_attitude_error_deg columns (a pair per "
                        "controller, as compare writes them)");
  std::vector<Cone> cones;
  if (const CsvInput* t = input("trajectory.csv");
      t != nullptr && (Col(t->header, "Psi") || Col(t->header, "sensor_x")))
    cones = Cones(dir, args.dir);
  std::error_code ec;
  const fs::file_status plots = fs::symlink_status(dir / "plots", ec);
  if (fs::exists(plots) && !fs::is_directory(plots))
    throw ConfigError("plot: '" + Shown((dir / "plots").string()) + "' is " +
                      (fs::is_symlink(plots) ? "a symbolic link" : "not a folder") +
                      "; plot writes its figures into a folder of that name (remove it)");

  std::vector<std::string> made;
  const Canvas canvas{dir, gnuplot, &made};
  bool ok = true;
  auto convergence = [&](const CsvInput& csv, const std::string& script) {
    if (script.empty()) {
      std::cerr << "quadtune plot: " << csv.name
                << " holds no finite cost to draw; convergence.png not drawn\n";
      return;
    }
    ok &= Render(canvas, "convergence", script, 1000, 800);
  };
  if (const CsvInput* h = input("history.csv"))
    convergence(*h, ConvergenceScript(*h, "Best cost against evaluations", "best J", "best_J"));
  if (const CsvInput* c = input("convergence.csv"))
    convergence(*c, ConvergenceScript(*c, "Median best cost over seeds", "median best J"));
  if (const CsvInput* p = input("data_profile.csv")) {
    std::ostringstream s;
    s << "set title 'Data profile'\nset xlabel 'evaluations'\n"
      << "set ylabel 'share of runs at the target'\nplot ";
    for (size_t c = 1; c < p->header.size(); ++c)
      s << (c > 1 ? ", " : "") << Data(*p) << " using 1:" << c + 1 << " with lines lw 2 title "
        << Literal(p->header[c]);
    s << "\n";
    ok &= Render(canvas, "data_profile", s.str());
  }
  if (const CsvInput* t = input("trajectory.csv")) TrajectoryPlots(canvas, *t, cones, &ok);
  if (const CsvInput* t = input("table.csv")) {
    // The points and their J as data in the script: table.csv's text
    // columns (quoted names, statuses) are not gnuplot's to parse. The
    // cells are checked numbers (ReadCsv).
    std::string points;
    bool any = false;
    for (const std::vector<std::string>& row : t->kept) {
      points += row[0] + "," + row[1] + "\n";
      double j = 0.0;
      any |= ParseNumber(row[1], &j) && std::isfinite(j);
    }
    if (!any)
      std::cerr << "quadtune plot: table.csv holds no finite J; sweep.png not drawn\n";
    else
      ok &= Render(canvas, "sweep",
                   "$points << EOD\n" + points +
                       "EOD\nset title 'Tuned cost per sweep point'\nset style data histograms\n"
                       "set style fill solid 0.7\nset xlabel 'point'\nset ylabel 'J'\n"
                       "set boxwidth 0.8\nplot $points using 2:xtic(1) title 'J'\n");
  }
  // The controller comparison against time (Fig. 4.18): z above, the
  // attitude error angle below, one curve per controller.
  for (const auto& [file, name, what] :
       {std::tuple<const char*, const char*, const char*>{"overlay.csv", "controllers",
                                                          "tuned gains (best seed)"},
        {"overlay_published.csv", "controllers_published", "published gains"}}) {
    const CsvInput* csv = input(file);
    if (csv == nullptr) continue;
    const auto& cols = csv->header;
    std::ostringstream s;
    s << "set multiplot layout 2,1 title 'Controllers at their " << what
      << "'\nset xlabel 't (s)'\nset ylabel 'z (m)'\nplot ";
    const char* sep = "";
    for (size_t c : Suffixed(cols, "_z")) {
      s << sep << Data(*csv) << " using 1:" << c + 1 << " with lines lw 2 title "
        << Literal(cols[c].substr(0, cols[c].size() - 2));
      sep = ", ";
    }
    s << "\nset ylabel 'attitude error (deg)'\nplot ";
    sep = "";
    const std::string suffix = "_attitude_error_deg";
    for (size_t c : Suffixed(cols, suffix)) {
      s << sep << Data(*csv) << " using 1:" << c + 1 << " with lines lw 2 title "
        << Literal(cols[c].substr(0, cols[c].size() - suffix.size()));
      sep = ", ";
    }
    s << "\nunset multiplot\n";
    ok &= Render(canvas, name, s.str(), 1000, 800);
  }
  for (const auto& m : made) std::cout << m << "\n";
  return ok ? 0 : 1;
}

}  // namespace quadtune::cli
