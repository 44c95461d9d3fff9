#include "cli/io/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cli/io/output.h"
#include "quadtune/jobs/numbers.h"

namespace quadtune::cli {
namespace {

// The side of the box `gain` presses on ("lower", "upper"), or "".
std::string AtBound(const jobs::SweepPointReport& p, const std::string& gain) {
  if (!p.at_bound) return "";
  for (const auto& [name, side] : *p.at_bound)
    if (name == gain) return side;
  return "";
}

const double* Gain(const jobs::SweepPointReport& p, const std::string& gain) {
  for (const auto& g : p.gains)
    if (g.first == gain) return &g.second;
  return nullptr;
}

std::vector<std::string> PointColumns(const jobs::SweepReport& r, bool markdown) {
  std::vector<std::string> columns = {"point"};
  for (const std::string& a : r.axis_labels) columns.push_back(a);
  for (const char* c : {"optimizer", "seed"})
    if (std::find(r.axis_labels.begin(), r.axis_labels.end(), c) == r.axis_labels.end())
      columns.push_back(c);
  for (const auto& g : r.gains) columns.push_back(g);
  // The CSV's; the Markdown marks the gains instead. It follows the gains, so
  // that the last columns stay wall_time_s, status.
  if (!markdown) columns.push_back("at_bound");
  for (const char* c : {"J", "SIVCL", "SST", "SLRS", "evaluations", "wall_time_s", "status"})
    columns.push_back(c);
  return columns;
}

// A point's cell in the CSV (every digit) or the Markdown (6 significant
// digits, a gain at a bound marked). No value (no feasible point, a
// diverged run): Missing, as compare writes it.
Table::Cell PointCell(const jobs::SweepReport& r, const jobs::SweepPointReport& p,
                      const std::string& col, bool markdown) {
  if (col == "at_bound") {
    std::string out;
    for (const auto& g : r.gains)
      if (const std::string side = AtBound(p, g); !side.empty())
        out += (out.empty() ? "" : ";") + g + "=" + side;
    return out;
  }
  if (col == "point") return Table::Count(p.point);
  for (size_t a = 0; a < r.axis_labels.size(); ++a)
    if (col == r.axis_labels[a]) return p.axes[a];
  if (col == "optimizer") return p.optimizer;
  if (col == "status") return p.status;
  if (col == "seed") return Table::Count(static_cast<int64_t>(p.seed));
  if (col == "evaluations") return Table::Count(p.evaluations);
  double x = NAN;
  const double* gain = Gain(p, col);
  if (gain != nullptr)
    x = *gain;
  else if (col == "J")
    x = p.J;
  else if (col == "SIVCL")
    x = p.SIVCL;
  else if (col == "SST")
    x = p.SST;
  else if (col == "SLRS")
    x = p.SLRS;
  else if (col == "wall_time_s")
    x = p.wall_time_s;
  if (!std::isfinite(x)) return Table::Missing{};
  if (markdown && gain != nullptr && !AtBound(p, col).empty()) return jobs::Significant(x) + "\\*";
  return x;
}

bool AnyMarkedGain(const jobs::SweepReport& r) {
  for (const jobs::SweepPointReport& p : r.points)
    for (const auto& [name, value] : p.gains)
      if (std::isfinite(value) && !AtBound(p, name).empty()) return true;
  return false;
}

nlohmann::ordered_json PointJson(const jobs::SweepPointReport& p) {
  nlohmann::ordered_json row;
  row["point"] = p.point;
  row["axes"] = p.axes;
  row["optimizer"] = p.optimizer;
  row["seed"] = p.seed;
  nlohmann::ordered_json gains = nlohmann::ordered_json::object();
  for (const auto& [name, value] : p.gains) gains[name] = jobs::JsonNumber(value);
  row["gains"] = gains;
  if (p.at_bound) {
    nlohmann::ordered_json at_bound = nlohmann::ordered_json::object();
    for (const auto& [name, side] : *p.at_bound)
      at_bound[name] = side.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(side);
    row["at_bound"] = at_bound;
  }
  row["J"] = jobs::JsonNumber(p.J);
  row["SIVCL"] = jobs::JsonNumber(p.SIVCL);
  row["SST"] = jobs::JsonNumber(p.SST);
  row["SLRS"] = jobs::JsonNumber(p.SLRS);
  row["evaluations"] = p.evaluations;
  row["wall_time_s"] = p.wall_time_s;
  row["status"] = p.status;
  return row;
}

}  // namespace

Table SweepPointsTable(const jobs::SweepReport& r, bool markdown) {
  const std::vector<std::string> columns = PointColumns(r, markdown);
  Table t(columns);
  for (const jobs::SweepPointReport& p : r.points) {
    std::vector<Table::Cell> row;
    for (const std::string& c : columns) row.push_back(PointCell(r, p, c, markdown));
    t.AddRow(std::move(row));
  }
  return t;
}

Table SweepAggregatesTable(const jobs::SweepReport& r) {
  std::vector<std::string> columns = {"group", "runs", "J"};
  columns.insert(columns.end(), r.gains.begin(), r.gains.end());
  Table t(columns);
  for (const jobs::SweepAggregate& g : r.aggregates) {
    std::vector<Table::Cell> row = {g.group, Table::Count(static_cast<int64_t>(g.runs))};
    for (const auto& [name, st] : g.quantities) {
      if (!st) {  // no run of the group has one: n/a keeps the columns aligned
        row.push_back(Table::Missing{});
        continue;
      }
      row.push_back(jobs::Significant(st->median) + " [" + jobs::Significant(st->min) + ", " +
                    jobs::Significant(st->max) + "] +- " + jobs::Significant(st->std));
    }
    t.AddRow(std::move(row));
  }
  return t;
}

SweepFiles RenderSweepReport(const jobs::SweepReport& r) {
  SweepFiles f;
  f.csv = SweepPointsTable(r, false).Csv();
  std::ostringstream md;
  md << "# Sweep " << r.source << "\n\n" << SweepPointsTable(r, true).Markdown();
  if (AnyMarkedGain(r))
    md << "\n\\* at a bound of its box (within 1 % of the box on its search scale): the box, not "
          "the cost, chose it; widen the box.\n";
  md << "\nAggregates over seeds (median [min, max] +- standard deviation):\n\n"
     << SweepAggregatesTable(r).Markdown();
  f.md = md.str();
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const jobs::SweepPointReport& p : r.points) rows.push_back(PointJson(p));
  nlohmann::ordered_json aggregates = nlohmann::ordered_json::array();
  for (const jobs::SweepAggregate& g : r.aggregates) {
    nlohmann::ordered_json a;
    a["group"] = g.group;
    a["runs"] = g.runs;
    for (const auto& [name, st] : g.quantities)
      if (st)
        a[name] = {{"median", st->median}, {"min", st->min}, {"max", st->max}, {"std", st->std}};
    aggregates.push_back(a);
  }
  f.json["sweep"] = r.source;
  f.json["base"] = r.base;
  f.json["rows"] = rows;
  f.json["aggregates"] = aggregates;
  return f;
}

void WriteSweepFiles(const std::filesystem::path& dir, const SweepFiles& f) {
  WriteFileAtomic(dir / "table.csv", f.csv);
  WriteFileAtomic(dir / "table.md", f.md);
  WriteFileAtomic(dir / "table.json", f.json.dump(2) + "\n");
}

void PrintSweepSummary(const jobs::SweepReport& r, std::ostream& os) {
  os << RenderSweepReport(r).md;
}

}  // namespace quadtune::cli
