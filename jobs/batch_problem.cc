#include "quadtune/jobs/batch_problem.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "quadtune/optim/parallel_for.h"

namespace quadtune::jobs {
namespace {

// Raw bytes of plain values, so that doubles arrive bit for bit.
class Writer {
 public:
  template <typename T>
  void Put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void PutDoubles(const double* data, size_t n) {
    Put<uint64_t>(n);
    if (n > 0) bytes_.append(reinterpret_cast<const char*>(data), n * sizeof(double));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T Get() {
    T v;
    Take(&v, sizeof v);
    return v;
  }
  std::vector<double> GetDoubles() {
    std::vector<double> v(Get<uint64_t>());
    Take(v.data(), v.size() * sizeof(double));
    return v;
  }
  std::string Rest() { return bytes_.substr(offset_); }

 private:
  void Take(void* out, size_t n) {
    if (offset_ + n > bytes_.size()) throw std::runtime_error("batch message truncated");
    if (n == 0) return;  // an empty vector's data() may be null: memcpy must not see it
    std::memcpy(out, bytes_.data() + offset_, n);
    offset_ += n;
  }
  const std::string& bytes_;
  size_t offset_ = 0;
};

// Slice replies start with one of these.
constexpr char kSliceOk = 'O', kSliceFailed = 'E';

void PutEvaluation(Writer& w, const optim::Evaluation& e) {
  w.Put<int32_t>(static_cast<int32_t>(e.status));
  w.Put<double>(e.cost);
  w.PutDoubles(e.components.data(), e.components.size());
  w.PutDoubles(e.constraints.data(), e.constraints.size());
  w.Put<double>(e.stopped_above);
}

optim::Evaluation GetEvaluation(Reader& r) {
  optim::Evaluation e;
  e.status = static_cast<optim::EvaluationStatus>(r.Get<int32_t>());
  e.cost = r.Get<double>();
  e.components = r.GetDoubles();
  e.constraints = r.GetDoubles();
  e.stopped_above = r.Get<double>();
  return e;
}

}  // namespace

DistributedBatchProblem::DistributedBatchProblem(const optim::Problem& inner, const Ranks& mpi)
    : ForwardingProblem(inner), mpi_(mpi) {}

DistributedBatchProblem::~DistributedBatchProblem() {
  if (!mpi_.root() || mpi_.size() == 1) return;
  try {
    for (int r = 1; r < mpi_.size(); ++r) mpi_.Send(r, RankTag::kBatch, "");
  } catch (...) {
    // A destructor must not throw; a rank that cannot be told is lost anyway
    // and the launcher ends the run.
  }
}

void DistributedBatchProblem::EvaluateBatch(std::span<const Eigen::VectorXd> xs,
                                            std::span<optim::Evaluation> out,
                                            const optim::EvaluateOptions& options) const {
  const int ranks = mpi_.size();
  if (ranks == 1) return inner_.EvaluateBatch(xs, out, options);
  if (!mpi_.root())
    throw std::logic_error("DistributedBatchProblem::EvaluateBatch on a rank other than 0");
  if (xs.size() != out.size())
    throw std::invalid_argument("DistributedBatchProblem::EvaluateBatch: size mismatch");
  const size_t n = xs.size();
  // Point i goes to rank i % ranks: interleaving spreads cheap (skipped,
  // infeasible) and expensive points alike.
  for (int r = 1; r < ranks; ++r) {
    Writer w;
    w.Put<uint8_t>(options.skip_cost_when_infeasible ? 1 : 0);
    w.Put<double>(options.constraint_tolerance);
    w.Put<uint64_t>(n <= static_cast<size_t>(r) ? 0 : (n - 1 - r) / ranks + 1);
    for (size_t i = r; i < n; i += ranks)
      w.PutDoubles(xs[i].data(), static_cast<size_t>(xs[i].size()));
    // Each point's early-stopping threshold travels with it (none: empty).
    std::vector<double> slice;
    if (!options.thresholds.empty())
      for (size_t i = r; i < n; i += ranks) slice.push_back(options.thresholds[i]);
    w.PutDoubles(slice.data(), slice.size());
    mpi_.Send(r, RankTag::kBatch, w.bytes());
  }
  std::vector<Eigen::VectorXd> mine;
  std::vector<double> mine_thresholds;
  for (size_t i = 0; i < n; i += ranks) {
    mine.push_back(xs[i]);
    if (!options.thresholds.empty()) mine_thresholds.push_back(options.thresholds[i]);
  }
  std::vector<optim::Evaluation> mine_out(mine.size());
  optim::EvaluateOptions mine_options = options;
  mine_options.thresholds = mine_thresholds;
  inner_.EvaluateBatch(mine, mine_out, mine_options);
  for (size_t k = 0; k < mine.size(); ++k) out[k * ranks] = std::move(mine_out[k]);
  for (int r = 1; r < ranks; ++r) {
    const std::string reply = mpi_.Receive(r, RankTag::kSlice);
    Reader rd(reply);
    if (rd.Get<char>() == kSliceFailed)
      throw std::runtime_error("batch evaluation failed on rank " + std::to_string(r) + ": " +
                               rd.Rest());
    remote_count_.fetch_add(rd.Get<int64_t>());
    for (size_t i = r; i < n; i += ranks) out[i] = GetEvaluation(rd);
  }
}

void DistributedBatchProblem::Serve(int threads, const std::function<int64_t()>& counter) const {
  if (mpi_.root()) throw std::logic_error("DistributedBatchProblem::Serve on rank 0");
  optim::ThreadPool pool(threads);
  for (;;) {
    const std::string message = mpi_.Receive(0, RankTag::kBatch);
    if (message.empty()) return;
    Writer w;
    try {
      Reader rd(message);
      optim::EvaluateOptions options;
      options.skip_cost_when_infeasible = rd.Get<uint8_t>() != 0;
      options.constraint_tolerance = rd.Get<double>();
      options.pool = &pool;
      std::vector<Eigen::VectorXd> xs(rd.Get<uint64_t>());
      for (Eigen::VectorXd& x : xs) {
        const std::vector<double> v = rd.GetDoubles();
        x = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
      }
      const std::vector<double> thresholds = rd.GetDoubles();
      if (!thresholds.empty() && thresholds.size() != xs.size())
        throw std::runtime_error("batch message: thresholds do not match the points");
      options.thresholds = thresholds;
      std::vector<optim::Evaluation> out(xs.size());
      const int64_t before = counter ? counter() : 0;
      inner_.EvaluateBatch(xs, out, options);
      w.Put<char>(kSliceOk);
      w.Put<int64_t>(counter ? counter() - before : 0);
      for (const optim::Evaluation& e : out) PutEvaluation(w, e);
    } catch (const std::exception& e) {
      w = Writer();
      w.Put<char>(kSliceFailed);
      w.bytes() += e.what();
    }
    mpi_.Send(0, RankTag::kSlice, w.bytes());
  }
}

}  // namespace quadtune::jobs
