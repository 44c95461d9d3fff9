// A table of results, written the same way in every format: sweep's
// table.csv/table.md/table.json, compare's summaries, tune's gains.csv,
// gains.md and history.csv are all Tables.
//
// A cell is missing (written empty in CSV, "n/a" in Markdown, null in JSON),
// a number or a text. CSV keeps full precision (FormatDouble); Markdown
// writes each number column to its column's significant digits (6 unless
// set, 0 for full precision); JSON writes numbers as they are.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

namespace quadtune::cli {

class Table {
 public:
  struct Missing {};
  using Cell = std::variant<Missing, double, int64_t, std::string>;
  // Whole numbers (counts, seeds, indices) as they are, never as doubles.
  static Cell Count(int64_t n) { return n; }
  // A double, or Missing when it is not finite.
  static Cell Number(double v);

  struct Column {
    std::string name;
    // Markdown: significant digits of the column's numbers (0: full
    // precision), and the text of its missing cells.
    int digits = 6;
    std::string missing = "n/a";
  };

  explicit Table(std::vector<Column> columns);
  // Columns with the default Markdown style.
  explicit Table(const std::vector<std::string>& names);

  // Appends a row; it must have one cell per column (a programmer error
  // otherwise: std::logic_error).
  void AddRow(std::vector<Cell> row);

  const std::vector<Column>& columns() const { return columns_; }
  const std::vector<std::vector<Cell>>& rows() const { return rows_; }

  // Header line and rows, comma-separated; a text with a comma, a quote or a
  // line break is quoted (RFC 4180).
  std::string Csv() const;
  // | a | b |, then |---|---|, then a line per row.
  std::string Markdown() const;
  // An array of objects keyed by column name.
  nlohmann::ordered_json Json() const;

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace quadtune::cli
