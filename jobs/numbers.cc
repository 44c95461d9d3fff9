#include "quadtune/jobs/numbers.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace quadtune::jobs {

std::string Significant(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

std::string CsvNumber(double v) { return std::isfinite(v) ? FormatDouble(v) : ""; }

nlohmann::ordered_json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

double Median(std::vector<double> values) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace quadtune::jobs
