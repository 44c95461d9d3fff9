// Gain tolerance as a dimension of the tuning objective: a candidate's
// cost is aggregated not only over the scenario set but also over copies
// of its gains perturbed by a relative tolerance, so that the optimum a
// user flies is one whose printed (or mistrimmed) gains cost what the table
// says. The members are fixed before the tuning starts, like the scenario
// set's samples (common random numbers), so every candidate is scored on
// the same perturbations.
//
//   tuning:
//     robust:
//       gain_tolerance: 0.01   # relative: each tuned gain g becomes g (1 + 0.01 s)
//       members: auto          # auto | corners | samples
//       samples: 8             # members: samples: how many perturbed copies
//       sample: sign           # sign (s in {-1, +1}) | uniform (s in [-1, 1])
//       seed: 1                # fixes the sampled copies
//
// Member 0 is always the candidate's own gains (s = 0). Corners are the 2^d
// sign vectors of the d tuned gains (d <= 4), corner k having s_i = +1
// where bit i of k is set and -1 elsewhere; auto takes the corners for
// d <= 4 and `samples` sign vectors otherwise. Sampled vectors are drawn
// independently (with replacement: for few gains two samples may be the
// same corner, which then weighs twice, as in any Monte Carlo set). Only
// the tuned gains are perturbed: they are the numbers the tuning prints.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace quadtune {

struct GainTolerance {
  enum class Members { kAuto, kCorners, kSamples };
  enum class Sample { kSign, kUniform };

  double gain_tolerance = 0.0;  // 0: off (one member, the gains themselves)
  Members members = Members::kAuto;
  int samples = 8;  // members: samples (and auto for d > 4)
  Sample sample = Sample::kSign;
  uint64_t seed = 1;

  bool active() const { return gain_tolerance > 0.0; }
  // Throws CheckError: gain_tolerance in [0, 0.5) (a factor 1 - s t must
  // stay positive, and half a gain is no tolerance), samples in [1, 4096].
  void Validate() const;
  // Throws CheckError for members: corners with d > kMaxCornerDimension.
  void Validate(int dimension) const;
  // The relative offsets t s of every member for d tuned gains, member 0
  // the zero vector; a member's gains are g_i (1 + offset_i). One member
  // (the zero vector) when the tolerance is off.
  std::vector<Eigen::VectorXd> RelativeOffsets(int dimension) const;

  // 2^4 = 16 corners: beyond that, sampled sign vectors cover the box's
  // extremes at a cost that does not double with every gain.
  static constexpr int kMaxCornerDimension = 4;
};

std::string ToString(GainTolerance::Members m);
std::string ToString(GainTolerance::Sample s);

}  // namespace quadtune
