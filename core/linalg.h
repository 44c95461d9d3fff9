// Small fixed-size vectors and matrices for the simulation hot path.
//
// Eigen is used wherever a user or a test meets matrices; inside the
// closed-loop step we use these plain value types instead, because they work
// unchanged when T is a SIMD batch (one lane per simulation) and they never
// allocate. Conversions to and from Eigen live at the bottom for double.
#pragma once

#include <Eigen/Core>
#include <array>

#include "core/scalar.h"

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
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T>
inline Vec3<T> Cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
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

  Mat3 Transpose() const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = (*this)(j, i);
    return r;
  }
  T Trace() const { return m[0] + m[4] + m[8]; }

  friend Mat3 operator+(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int k = 0; k < 9; ++k) r.m[k] = a.m[k] + b.m[k];
    return r;
  }
  friend Mat3 operator-(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int k = 0; k < 9; ++k) r.m[k] = a.m[k] - b.m[k];
    return r;
  }
  friend Mat3 operator*(const T& s, const Mat3& a) {
    Mat3 r;
    for (int k = 0; k < 9; ++k) r.m[k] = s * a.m[k];
    return r;
  }
  friend Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
    return r;
  }
  friend Vec3<T> operator*(const Mat3& a, const Vec3<T>& v) {
    return {a(0, 0) * v.x + a(0, 1) * v.y + a(0, 2) * v.z,
            a(1, 0) * v.x + a(1, 1) * v.y + a(1, 2) * v.z,
            a(2, 0) * v.x + a(2, 1) * v.y + a(2, 2) * v.z};
  }
};

// Diagonal matrix times matrix, as used for G R in the geometric controller.
template <typename T>
inline Mat3<T> DiagTimes(const Vec3<T>& d, const Mat3<T>& a) {
  Mat3<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = d[i] * a(i, j);
  return r;
}

// Frobenius norm.
template <typename T>
inline T FrobeniusNorm(const Mat3<T>& a) {
  T s = T(0);
  for (int k = 0; k < 9; ++k) s += a.m[k] * a.m[k];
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
