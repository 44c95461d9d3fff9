#include "quadtune/jobs/metrics_json.h"

#include "quadtune/jobs/numbers.h"

namespace quadtune::jobs {

nlohmann::ordered_json MetricsJson(const RunMetrics& m) {
  switch (m.kind()) {
    case RunMetrics::Kind::kNull: return nullptr;
    case RunMetrics::Kind::kBool: return m.bool_value();
    case RunMetrics::Kind::kInteger: return m.integer_value();
    case RunMetrics::Kind::kNumber: return JsonNumber(m.number_value());
    case RunMetrics::Kind::kText: return m.text_value();
    case RunMetrics::Kind::kList: {
      nlohmann::ordered_json j = nlohmann::ordered_json::array();
      for (size_t i = 0; i < m.size(); ++i) j.push_back(MetricsJson(m.value(i)));
      return j;
    }
    case RunMetrics::Kind::kRecord: {
      nlohmann::ordered_json j = nlohmann::ordered_json::object();
      for (size_t i = 0; i < m.size(); ++i) j[m.key(i)] = MetricsJson(m.value(i));
      return j;
    }
  }
  return nullptr;
}

nlohmann::ordered_json SimulationMetrics(const SimulationResult& result) {
  return MetricsJson(MeasureSimulation(result));
}

nlohmann::ordered_json CostMetrics(const CostBreakdown& cost) {
  return MetricsJson(MeasureCost(cost));
}

nlohmann::ordered_json CostReferencesJson(const config::AutoCostReferences& references) {
  return {{"sivcl", JsonNumber(references.sivcl)},
          {"sst", JsonNumber(references.sst)},
          {"slrs", JsonNumber(references.slrs)},
          {"notes", references.notes}};
}

}  // namespace quadtune::jobs
