#include "cli/io/table.h"

#include <cmath>
#include <stdexcept>

#include "quadtune/core/format.h"
#include "quadtune/jobs/numbers.h"

namespace quadtune::cli {
namespace {

std::string CsvText(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

Table::Cell Table::Number(double v) {
  if (!std::isfinite(v)) return Missing{};
  return v;
}

Table::Table(std::vector<Column> columns) : columns_(std::move(columns)) {}

Table::Table(const std::vector<std::string>& names) {
  for (const std::string& n : names) columns_.push_back({n});
}

void Table::AddRow(std::vector<Cell> row) {
  if (row.size() != columns_.size())
    throw std::logic_error("Table::AddRow: " + std::to_string(row.size()) + " cells for " +
                           std::to_string(columns_.size()) + " columns");
  rows_.push_back(std::move(row));
}

std::string Table::Csv() const {
  std::string out;
  for (size_t c = 0; c < columns_.size(); ++c) out += (c ? "," : "") + CsvText(columns_[c].name);
  out += "\n";
  for (const auto& row : rows_) {
    for (size_t c = 0; c < row.size(); ++c) {
      if (c) out += ",";
      const Cell& cell = row[c];
      if (const double* d = std::get_if<double>(&cell))
        out += FormatDouble(*d);
      else if (const int64_t* n = std::get_if<int64_t>(&cell))
        out += std::to_string(*n);
      else if (const std::string* s = std::get_if<std::string>(&cell))
        out += CsvText(*s);
    }
    out += "\n";
  }
  return out;
}

std::string Table::Markdown() const {
  std::string out = "|";
  for (const Column& c : columns_) out += " " + c.name + " |";
  out += "\n|";
  for (size_t c = 0; c < columns_.size(); ++c) out += "---|";
  out += "\n";
  for (const auto& row : rows_) {
    out += "|";
    for (size_t c = 0; c < row.size(); ++c) {
      const Cell& cell = row[c];
      std::string text = columns_[c].missing;
      if (const double* d = std::get_if<double>(&cell))
        text =
            columns_[c].digits > 0 ? jobs::Significant(*d, columns_[c].digits) : FormatDouble(*d);
      else if (const int64_t* n = std::get_if<int64_t>(&cell))
        text = std::to_string(*n);
      else if (const std::string* s = std::get_if<std::string>(&cell))
        text = *s;
      out += " " + text + " |";
    }
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json Table::Json() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& row : rows_) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (size_t c = 0; c < row.size(); ++c) {
      const Cell& cell = row[c];
      nlohmann::ordered_json v = nullptr;
      if (const double* d = std::get_if<double>(&cell))
        v = *d;
      else if (const int64_t* n = std::get_if<int64_t>(&cell))
        v = *n;
      else if (const std::string* s = std::get_if<std::string>(&cell))
        v = *s;
      o[columns_[c].name] = v;
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace quadtune::cli
