// The configuration error of GAC (docs/model.md section 8; thesis 3.55-3.76;
// Kulumani & Lee): an attractive trace term A(R) towards R_d, a logarithmic
// barrier B(R) for any number of cone constraints on a body-fixed sensor r,
// their product Psi = A B, its gradient e_R, and the matrices E and F of the
// time derivatives of e_RA and e_RB. Generic over the scalar type T; the
// geometry (G, alpha, r, cones, R_d) is configuration, shared by every lane.
//
//   A(R)   = 1/2 tr[G (I - R_d^T R)]                                    (3.58)
//   B_i(R) = 1 - (1/alpha) ln((cos theta_i - x_i) / (1 + cos theta_i)),
//            x_i = r^T R^T v_i (the cosine of the sensor-to-cone-axis angle)  (3.59)
//   B(R)   = 1 + sum_i (B_i(R) - 1)            (several cones, docs/model.md)
//   Psi    = A B                                                          (3.55)
//   e_RA   = 1/2 (G R_d^T R - R^T R_d G)^vee   (3.60 as printed drops an R)
//   e_RB   = sum_i (R^T v_i)^ r / (alpha (x_i - cos theta_i))             (3.61)
//   e_R    = e_RA B + A e_RB                                              (3.56)
//   d/dt e_RA = E Omega, E = 1/2 (tr[R^T R_d G] I - R^T R_d G)            (3.73)
//   d/dt e_RB = F Omega, F = sum_i F_i,
//     F_i = [x_i I - u_i r^T + w_i w_i^T / (x_i - cos theta_i)] / (alpha (x_i - cos theta_i)),
//     u_i = R^T v_i, w_i = u_i x r                                        (3.76)
//
// with the variation dR = R hat(eta): D_R A . dR = eta . e_RA,
// D_R B . dR = eta . e_RB, so e_R is exactly the gradient of Psi and
// d/dt Psi = e_R . Omega (3.78). Feasible attitudes have x_i < cos theta_i;
// outside that set B is not a number, which the simulator reports as a
// divergence rather than hiding a violated constraint.
#pragma once

#include <array>
#include <span>
#include <stdexcept>
#include <string>

#include "quadtune/core/check.h"
#include "quadtune/core/linalg.h"
#include "quadtune/core/so3.h"

namespace quadtune {

// The most cones one controller carries (fixed so that the step never
// allocates; the thesis uses four).
inline constexpr int kMaxGacCones = 8;

// One cone constraint: keep the sensor r at least `theta` away from the
// inertial unit vector `v`, i.e. r^T R^T v <= cos(theta) (3.54).
struct GacCone {
  Vec3<double> v{1.0, 0.0, 0.0};  // inertial, unit (config readers normalise)
  double theta = 0.0;             // rad, in (0, pi/2]
};

// Everything about the error function that is configuration, not state.
struct GacGeometry {
  Vec3<double> G{0.9, 1.1, 1.0};       // diag(G): distinct positive (thesis 4.3)
  double alpha = 15.0;                 // barrier shape: larger is a thinner barrier
  Vec3<double> sensor{1.0, 0.0, 0.0};  // r, body frame, unit
  int num_cones = 0;
  std::array<GacCone, kMaxGacCones> cones{};
  Mat3<double> R_d = Mat3<double>::Identity();  // desired attitude (Omega_d = 0)

  std::span<const GacCone> Cones() const { return {cones.data(), static_cast<size_t>(num_cones)}; }
  // Appends a cone; throws std::invalid_argument beyond kMaxGacCones.
  void AddCone(const GacCone& cone) {
    if (num_cones >= kMaxGacCones)
      throw std::invalid_argument("Invalid GacGeometry: more than " + std::to_string(kMaxGacCones) +
                                  " cones");
    cones[num_cones++] = cone;
  }

  // Throws std::invalid_argument naming the field, its value and the rule.
  void Validate() const {
    auto fail = [](const std::string& field, double value, const std::string& rule) {
      CheckFail("GacGeometry", field, CheckValueText(value), rule);
    };
    for (int i = 0; i < 3; ++i)
      if (!(G[i] > 0.0)) fail("G[" + std::to_string(i) + "]", G[i], "must be > 0");
    // Distinct entries make R_d the only minimum of A with three other,
    // isolated critical points (rotations by pi about the body axes).
    if (G.x == G.y || G.y == G.z || G.x == G.z)
      fail("G", G.x, "entries must be distinct (so that R_d is the only minimum of A)");
    if (!(alpha > 0.0)) fail("alpha", alpha, "must be > 0");
    if (!(std::abs(Norm(sensor) - 1.0) < 1e-9))
      fail("sensor (norm)", Norm(sensor), "must be a unit vector");
    if (num_cones < 0 || num_cones > kMaxGacCones)
      fail("num_cones", num_cones, "must be in [0, 8]");
    for (int i = 0; i < num_cones; ++i) {
      const std::string name = "cones[" + std::to_string(i) + "]";
      if (!(std::abs(Norm(cones[i].v) - 1.0) < 1e-9))
        fail(name + ".v (norm)", Norm(cones[i].v), "must be a unit vector");
      if (!(cones[i].theta > 0.0 && cones[i].theta <= 0.5 * M_PI))
        fail(name + ".theta", cones[i].theta, "must be in (0, pi/2]");
    }
    const double orthogonality = FrobeniusNorm(R_d.Transpose() * R_d - Mat3<double>::Identity());
    const double det = Dot(R_d.Column(0), Cross(R_d.Column(1), R_d.Column(2)));
    if (!(orthogonality < 1e-9) || !(det > 0.0))
      fail("R_d (orthogonality error)", orthogonality, "must be a rotation matrix");
  }
};

// The error function and its gradient at one attitude.
template <typename T>
struct GacAttitudeError {
  T A{}, B{}, Psi{};
  Vec3<T> e_RA{}, e_RB{}, e_R{};
  // x_i = r^T R^T v_i, the cosine of the angle between sensor and cone axis.
  std::array<T, kMaxGacCones> cos_to_cone{};
};

// cos(theta_i) of every cone (0 beyond num_cones): configuration, so a
// controller computes it once rather than at every evaluation.
inline std::array<double, kMaxGacCones> GacConeCosines(const GacGeometry& g) {
  std::array<double, kMaxGacCones> c{};
  for (int i = 0; i < g.num_cones; ++i) c[i] = std::cos(g.cones[i].theta);
  return c;
}

// Evaluates (3.55)-(3.61) at R; `cone_cosines` = GacConeCosines(g).
template <typename T>
GacAttitudeError<T> EvaluateGacAttitudeError(const GacGeometry& g,
                                             const std::array<double, kMaxGacCones>& cone_cosines,
                                             const Mat3<T>& R);

template <typename T>
GacAttitudeError<T> EvaluateGacAttitudeError(const GacGeometry& g, const Mat3<T>& R) {
  return EvaluateGacAttitudeError(g, GacConeCosines(g), R);
}

namespace internal {

// R_d^T R, entry (i, j), with R_d in double (shared by every lane): no
// matrix of broadcast constants is built.
template <typename T>
inline T DesiredTransposeTimes(const Mat3<double>& rd, const Mat3<T>& R, int i, int j) {
  return SumOfProducts(R(0, j), rd(0, i), R(1, j), rd(1, i), R(2, j), rd(2, i));
}

// A, B, e_RA and e_RB of (3.58)-(3.61), the cosines x_i into `cos_to_cone`
// where it is not null. EvaluateGacAttitudeError and the controller's law
// share it, so the two give the same bits; the law skips the cosines and
// the struct's zero-filled array (an 8-lane GacAttitudeError is over a
// kilobyte).
template <typename T>
void GacErrorTerms(const GacGeometry& g, const std::array<double, kMaxGacCones>& cone_cosines,
                   const Mat3<T>& R, T* A, T* B, Vec3<T>* e_RA, Vec3<T>* e_RB, T* cos_to_cone) {
  // K = G R_d^T R.
  const Mat3<T> k = Mat3<T>::Generate(
      [&](int i, int j) { return g.G[i] * internal::DesiredTransposeTimes(g.R_d, R, i, j); });
  // (3.58) A = 1/2 tr[G (I - R_d^T R)].
  *A = T(0.5) * ((g.G.x + g.G.y + g.G.z) - k.Trace());
  // (3.60) e_RA = 1/2 (K - K^T)^vee with K = G R_d^T R; Vee reads the skew
  // part (K - K^T)/2, so this is Vee(K).
  *e_RA = Vee(k);

  const Vec3<double>& r = g.sensor;
  // (3.59) B_i - 1 = -(1/alpha) ln((cos theta_i - x_i) / (1 + cos theta_i)),
  // summed as one logarithm of the product of the arguments (each in
  // (0, 1] on the feasible set, so the product neither overflows nor, short
  // of the boundary, underflows): one Log a stage instead of one a cone.
  T product = T(1);
  Mask<T> outside = Mask<T>(false);  // some argument negative: B is not a number there
  Vec3<T> e_rb{};
  for (int i = 0; i < g.num_cones; ++i) {
    const GacCone& cone = g.cones[i];
    const double cos_theta = cone_cosines[i];
    // u = R^T v_i, read off R's columns.
    const Vec3<T> u{SumOfProducts(R(0, 0), cone.v.x, R(1, 0), cone.v.y, R(2, 0), cone.v.z),
                    SumOfProducts(R(0, 1), cone.v.x, R(1, 1), cone.v.y, R(2, 1), cone.v.z),
                    SumOfProducts(R(0, 2), cone.v.x, R(1, 2), cone.v.y, R(2, 2), cone.v.z)};
    const T x = SumOfProducts(u.x, r.x, u.y, r.y, u.z, r.z);
    if (cos_to_cone != nullptr) cos_to_cone[i] = x;
    const T argument = (cos_theta - x) * (1.0 / (1.0 + cos_theta));
    outside = outside || !(argument >= T(0));
    product = product * argument;
    // (3.61) e_RB_i = (R^T v)^ r / (alpha (x - cos theta)).
    const Vec3<T> w{MulAdd(u.y, r.z, -(u.z * r.y)), MulAdd(u.z, r.x, -(u.x * r.z)),
                    MulAdd(u.x, r.y, -(u.y * r.x))};  // Cross(u, r)
    e_rb += (T(1) / (g.alpha * (x - cos_theta))) * w;
  }
  *e_RB = e_rb;
  T b = g.num_cones > 0 ? MulAdd(quadtune::Log(product), -1.0 / g.alpha, T(1)) : T(1);
  *B = Select(outside, T(NAN), b);  // two violated cones must not cancel in the product
}

// (3.56) e_R = e_RA B + A e_RB.
template <typename T>
inline Vec3<T> GacGradient(const T& A, const T& B, const Vec3<T>& e_RA, const Vec3<T>& e_RB) {
  return {MulAdd(B, e_RA.x, A * e_RB.x), MulAdd(B, e_RA.y, A * e_RB.y),
          MulAdd(B, e_RA.z, A * e_RB.z)};
}

}  // namespace internal

template <typename T>
GacAttitudeError<T> EvaluateGacAttitudeError(const GacGeometry& g,
                                             const std::array<double, kMaxGacCones>& cone_cosines,
                                             const Mat3<T>& R) {
  GacAttitudeError<T> e;
  internal::GacErrorTerms(g, cone_cosines, R, &e.A, &e.B, &e.e_RA, &e.e_RB, e.cos_to_cone.data());
  e.Psi = e.A * e.B;
  e.e_R = internal::GacGradient(e.A, e.B, e.e_RA, e.e_RB);
  return e;
}

// EvaluateGacAttitudeError(g, cone_cosines, R).e_R alone, bit for bit.
template <typename T>
Vec3<T> GacAttitudeGradient(const GacGeometry& g,
                            const std::array<double, kMaxGacCones>& cone_cosines,
                            const Mat3<T>& R) {
  T A, B;
  Vec3<T> e_RA, e_RB;
  internal::GacErrorTerms(g, cone_cosines, R, &A, &B, &e_RA, &e_RB, static_cast<T*>(nullptr));
  return internal::GacGradient(A, B, e_RA, e_RB);
}

// (3.73) E(R, R_d) = 1/2 (tr[R^T R_d G] I - R^T R_d G): d/dt e_RA = E Omega.
template <typename T>
Mat3<T> GacErrorMatrixE(const GacGeometry& g, const Mat3<T>& R) {
  Mat3<T> rd;
  for (int k = 0; k < 9; ++k) rd.m[k] = T(g.R_d.m[k]);
  Mat3<T> m = R.Transpose() * rd;  // R^T R_d
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = m(i, j) * g.G[j];  // R^T R_d G
  const T trace = m.Trace();
  Mat3<T> e = T(-0.5) * m;
  for (int i = 0; i < 3; ++i) e(i, i) += T(0.5) * trace;
  return e;
}

// (3.76) F(R) = sum_i F_i: d/dt e_RB = F Omega (derivation in docs/gac.md).
template <typename T>
Mat3<T> GacErrorMatrixF(const GacGeometry& g, const Mat3<T>& R) {
  const Vec3<T> r{T(g.sensor.x), T(g.sensor.y), T(g.sensor.z)};
  const Mat3<T> rt = R.Transpose();
  Mat3<T> f;
  for (int n = 0; n < g.num_cones; ++n) {
    const GacCone& cone = g.cones[n];
    const double cos_theta = std::cos(cone.theta);
    const Vec3<T> u = rt * Vec3<T>{T(cone.v.x), T(cone.v.y), T(cone.v.z)};
    const T x = Dot(r, u);
    const T inv = T(1) / (x - cos_theta);
    const Vec3<T> w = Cross(u, r);
    const T scale = inv * (1.0 / g.alpha);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const T term = (i == j ? x : T(0)) - u[i] * r[j] + w[i] * w[j] * inv;
        f(i, j) += scale * term;
      }
  }
  return f;
}

// The rotation angle of R_d^T R in [0, pi], rad (atan2: accurate at 0 and pi).
template <typename T>
T GacAttitudeAngle(const GacGeometry& g, const Mat3<T>& R) {
  const Mat3<T> q = Mat3<T>::Generate(
      [&](int i, int j) { return internal::DesiredTransposeTimes(g.R_d, R, i, j); });
  return RotationAngle(q);
}

}  // namespace quadtune
