// Small fixed-size vectors and matrices for the simulation hot path.
//
// Eigen is used wherever a user or a test meets matrices; inside the
// closed-loop step we use these plain value types instead, because they work
// unchanged when T is a SIMD batch (one lane per simulation) and they never
// allocate. Conversions to and from Eigen live at the bottom for double.
#pragma once

#include <Eigen/Core>
#include <array>

#include "quadtune/core/scalar.h"

namespace quadtune {

template <typename T>
struct Vec3 {
  T x{}, y{}, z{};

  T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }

  friend Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3 operator*(const T& s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend Vec3 operator*(const Vec3& a, const T& s) { return {a.x * s, a.y * s, a.z * s}; }
  Vec3& operator+=(const Vec3& b) {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  Vec3& operator-=(const Vec3& b) {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
};

template <typename T>
inline T Dot(const Vec3<T>& a, const Vec3<T>& b) {
  return SumOfProducts(a.x, b.x, a.y, b.y, a.z, b.z);
}
// Each component as one product and one fused multiply-subtract.
template <typename T>
inline Vec3<T> Cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {MulAdd(a.y, b.z, -(a.z * b.y)), MulAdd(a.z, b.x, -(a.x * b.z)),
          MulAdd(a.x, b.y, -(a.y * b.x))};
}
template <typename T>
inline T SquaredNorm(const Vec3<T>& a) {
  return Dot(a, a);
}
template <typename T>
inline T Norm(const Vec3<T>& a) {
  return Sqrt(Dot(a, a));
}
// Element-wise product (diagonal matrix times vector).
template <typename T>
inline Vec3<T> CwiseProduct(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}

// Row-major 3x3 matrix.
template <typename T>
struct Mat3 {
  std::array<T, 9> m{};

  static Mat3 Identity() {
    Mat3 r;
    r(0, 0) = T(1);
    r(1, 1) = T(1);
    r(2, 2) = T(1);
    return r;
  }
  static Mat3 FromColumns(const Vec3<T>& c0, const Vec3<T>& c1, const Vec3<T>& c2) {
    Mat3 r;
    for (int i = 0; i < 3; ++i) {
      r(i, 0) = c0[i];
      r(i, 1) = c1[i];
      r(i, 2) = c2[i];
    }
    return r;
  }
  T& operator()(int i, int j) { return m[3 * i + j]; }
  const T& operator()(int i, int j) const { return m[3 * i + j]; }
  Vec3<T> Column(int j) const { return {m[j], m[3 + j], m[6 + j]}; }
  Vec3<T> Row(int i) const { return {m[3 * i], m[3 * i + 1], m[3 * i + 2]}; }

  // The operators build their result in one aggregate initialisation, not
  // by filling a zeroed matrix: for an 8-lane batch a Mat3 is 576 bytes, and
  // the zero-fill and the copy were a tenth of a GAC step's time.
  template <class F>
  static Mat3 Generate(F&& f) {
    return Mat3{{f(0, 0), f(0, 1), f(0, 2), f(1, 0), f(1, 1), f(1, 2), f(2, 0), f(2, 1), f(2, 2)}};
  }
  template <class F>
  static Mat3 GenerateLinear(F&& f) {
    return Mat3{{f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7), f(8)}};
  }

  Mat3 Transpose() const {
    return Generate([this](int i, int j) { return (*this)(j, i); });
  }
  T Trace() const { return m[0] + m[4] + m[8]; }

  friend Mat3 operator+(const Mat3& a, const Mat3& b) {
    return GenerateLinear([&](int k) { return a.m[k] + b.m[k]; });
  }
  friend Mat3 operator-(const Mat3& a, const Mat3& b) {
    return GenerateLinear([&](int k) { return a.m[k] - b.m[k]; });
  }
  friend Mat3 operator*(const T& s, const Mat3& a) {
    return GenerateLinear([&](int k) { return s * a.m[k]; });
  }
  friend Mat3 operator*(const Mat3& a, const Mat3& b) {
    return Generate([&](int i, int j) { return RowTimesColumn(a, b, i, j); });
  }
  friend Vec3<T> operator*(const Mat3& a, const Vec3<T>& v) {
    return {SumOfProducts(a(0, 0), v.x, a(0, 1), v.y, a(0, 2), v.z),
            SumOfProducts(a(1, 0), v.x, a(1, 1), v.y, a(1, 2), v.z),
            SumOfProducts(a(2, 0), v.x, a(2, 1), v.y, a(2, 2), v.z)};
  }

 private:
  static T RowTimesColumn(const Mat3& a, const Mat3& b, int i, int j) {
    return SumOfProducts(a(i, 0), b(0, j), a(i, 1), b(1, j), a(i, 2), b(2, j));
  }
};

// Diagonal matrix times matrix, as used for G R in the geometric controller.
template <typename T>
inline Mat3<T> DiagTimes(const Vec3<T>& d, const Mat3<T>& a) {
  return Mat3<T>::Generate([&](int i, int j) { return d[i] * a(i, j); });
}

// Frobenius norm.
template <typename T>
inline T FrobeniusNorm(const Mat3<T>& a) {
  T s = a.m[0] * a.m[0];
  for (int k = 1; k < 9; ++k) s = MulAdd(a.m[k], a.m[k], s);
  return Sqrt(s);
}

// --- Conversions for double (tests, config, reports) ---------------------
inline Eigen::Vector3d ToEigen(const Vec3<double>& v) { return {v.x, v.y, v.z}; }
inline Vec3<double> FromEigen(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Matrix3d ToEigen(const Mat3<double>& a) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, j);
  return r;
}
inline Mat3<double> FromEigen(const Eigen::Matrix3d& a) {
  Mat3<double> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, j);
  return r;
}

}  // namespace quadtune
