// Every plant and controller of core/ checked against the contracts of
// core/concepts.h, for one run (double) and for a SIMD batch, with the
// optional forms each is meant to have: losing an in-place form would not
// break a build, only make it slower, so that is asserted too.
#include "quadtune/core/concepts.h"

#include "quadtune/core/baseline_controller.h"
#include "quadtune/core/design_model_plant.h"
#include "quadtune/core/gac_controller.h"
#include "quadtune/core/pd_so3_controller.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/rigid_body_plant.h"
#include "quadtune/core/roac_controller.h"
#include "quadtune/core/simd.h"

namespace quadtune {
namespace {

template <typename T>
constexpr bool SatisfiesContracts() {
  static_assert(Plant<QuadrotorPlant, T>);
  static_assert(MeasuresWithoutEuler<QuadrotorPlant, T> && MeasuresInPlace<QuadrotorPlant, T>);
  static_assert(ActuatesInPlace<QuadrotorPlant, T> && UnwrapsYaw<QuadrotorPlant, T>);

  static_assert(Plant<RigidBodyPlant, T>);
  static_assert(MeasuresWithoutEuler<RigidBodyPlant, T> && UnwrapsYaw<RigidBodyPlant, T>);
  static_assert(ActuatesInPlace<RigidBodyPlant, T>);

  // psi is a state of the design model: Measure never unwraps it.
  static_assert(Plant<DesignModelPlant, T>);
  static_assert(!MeasuresInPlace<DesignModelPlant, T> && !UnwrapsYaw<DesignModelPlant, T>);

  static_assert(Controller<BaselineController<T>> && ReadsEulerAngles<BaselineController<T>>);
  static_assert(!EvaluatesInPlace<BaselineController<T>> && !ProjectsState<BaselineController<T>>);

  static_assert(Controller<RoacController<T>> && ReadsEulerAngles<RoacController<T>>);
  static_assert(EvaluatesInPlace<RoacController<T>> && ProjectsState<RoacController<T>>);

  // GAC works on R itself.
  static_assert(Controller<GacController<T>> && !ReadsEulerAngles<GacController<T>>);
  static_assert(DeclaresEulerAngleUse<GacController<T>> && EvaluatesInPlace<GacController<T>>);

  // The worked example of docs/extending.md: the required members only.
  static_assert(Controller<PdSo3Controller<T>> && ReadsEulerAngles<PdSo3Controller<T>>);
  static_assert(!EvaluatesInPlace<PdSo3Controller<T>> && !ProjectsState<PdSo3Controller<T>>);
  return true;
}

template <int W>
constexpr bool LanesSatisfyContracts() {
  if constexpr (HasLaneWidth<W>::value) return SatisfiesContracts<Lane<W>>();
  return true;
}

static_assert(SatisfiesContracts<double>());
static_assert(LanesSatisfyContracts<2>() && LanesSatisfyContracts<4>() &&
              LanesSatisfyContracts<8>());

}  // namespace
}  // namespace quadtune
