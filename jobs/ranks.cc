#include "quadtune/jobs/ranks.h"

#include <stdexcept>

namespace quadtune::jobs {
namespace {

class OneRank final : public Ranks {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void Send(int, RankTag, std::string_view) const override {
    throw std::logic_error("Ranks::Send with a single rank");
  }
  std::string Receive(int, RankTag, int*) const override {
    throw std::logic_error("Ranks::Receive with a single rank");
  }
};

}  // namespace

const Ranks& SingleRank() {
  static const OneRank single;
  return single;
}

}  // namespace quadtune::jobs
