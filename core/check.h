// Checks for Options::Validate and friends, in the manner of Ceres's
// OPTION_GT and Drake's DRAKE_THROW_UNLESS / DRAKE_DEMAND.
//
// User input that breaks a rule throws ONE structured error, CheckError,
// which carries the struct, the field (with its index: "lambda[2]"), the
// offending value and the rule, and whose what() reads
//
//   Invalid RoacOptions::min_tilt_cosine = 1.5: must be in (0, 1]
//
// Numbers are written %g-style (6 significant digits), so the message stays
// short; integers are written whole. Because the parts are fields, the config
// layer (config/) can catch a CheckError and place it at the YAML key that set
// the field, so each range is written once, here, in Validate.
//
// A broken invariant of the code itself (not of its input) is a programmer
// error: QUADTUNE_DEMAND(condition, message) throws std::logic_error naming
// the file and line, so the two kinds never mix.
//
// Header only: optim/ uses it too, and links nothing of core/.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace quadtune {

// A value that breaks a documented rule of an options struct.
class CheckError : public std::invalid_argument {
 public:
  // `value` is the value as text (see CheckValueText); empty when the rule is
  // about the field as a whole (a list of the wrong length), and then what()
  // leaves out " = VALUE". `bound_field` is the other field a rule compares
  // with ("a_min[0]" in "must be > a_min[0] (0.2)"), empty when none, so that
  // the config layer can name that field's key in its place.
  CheckError(std::string struct_name, std::string field, std::string value, std::string rule,
             std::string bound_field = {})
      : std::invalid_argument(Format(struct_name, field, value, rule)),
        struct_name_(std::move(struct_name)),
        field_(std::move(field)),
        value_(std::move(value)),
        rule_(std::move(rule)),
        bound_field_(std::move(bound_field)) {}

  const std::string& struct_name() const { return struct_name_; }  // "RoacOptions"
  const std::string& field() const { return field_; }              // "lambda[2]", "time_step"
  const std::string& value() const { return value_; }              // "1.5", "" (none)
  const std::string& rule() const { return rule_; }                // "must be in (0, 1]"
  const std::string& bound_field() const { return bound_field_; }  // "a_min[0]", "" (none)

  // The field without a trailing index: "lambda[2]" -> "lambda",
  // "changes[1].inertia_factor[0]" -> "changes[1].inertia_factor",
  // "changes[1].time" -> itself.
  std::string FieldName() const {
    const long i = FieldIndex();
    return i < 0 ? field_ : field_.substr(0, field_.rfind('['));
  }
  // The trailing index of the field, or -1: "lambda[2]" -> 2, "changes[1].time" -> -1.
  long FieldIndex() const {
    if (field_.empty() || field_.back() != ']') return -1;
    const size_t open = field_.rfind('[');
    if (open == std::string::npos || open + 2 > field_.size() - 1) return -1;
    char* end = nullptr;
    const long i = std::strtol(field_.c_str() + open + 1, &end, 10);
    return end == field_.c_str() + field_.size() - 1 && i >= 0 ? i : -1;
  }

 private:
  static std::string Format(const std::string& s, const std::string& f, const std::string& v,
                            const std::string& r) {
    std::string out = "Invalid " + s + "::" + f;
    if (!v.empty()) out += " = " + v;
    return out + ": " + r;
  }

  std::string struct_name_, field_, value_, rule_, bound_field_;
};

// A number as a message shows it: %g (6 significant digits) for floating
// point, whole for integers. Not for files (core/format.h keeps every digit).
template <typename T>
std::string CheckValueText(T value) {
  static_assert(std::is_arithmetic_v<T>);
  if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", static_cast<double>(value));
    return buffer;
  }
}

// "name[i]", the field name of a list entry.
inline std::string Indexed(std::string_view name, size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}

// Throws CheckError(struct_name, field, value, rule, bound_field).
[[noreturn]] inline void CheckFail(std::string_view struct_name, std::string_view field,
                                   std::string value, std::string rule,
                                   std::string_view bound_field = {}) {
  throw CheckError(std::string(struct_name), std::string(field), std::move(value), std::move(rule),
                   std::string(bound_field));
}

// Throws CheckError with `rule` unless `condition` holds: the form for rules
// that are not a bound ("must be a whole number of time steps").
template <typename T>
void CheckThat(bool condition, std::string_view struct_name, std::string_view field, T value,
               std::string_view rule) {
  if (!condition) CheckFail(struct_name, field, CheckValueText(value), std::string(rule));
}

namespace check_internal {

// "name (0.1)" when the bound is another field, "0.1" otherwise.
template <typename T>
std::string Bound(T bound, std::string_view bound_name) {
  if (bound_name.empty()) return CheckValueText(bound);
  return std::string(bound_name) + " (" + CheckValueText(bound) + ")";
}

}  // namespace check_internal

// value > bound (NaN fails). `bound_name` names the bound when it is another
// field: CheckGt("RoacBounds", "a_max[0]", 0.1, 0.2, "a_min") says
// "must be > a_min (0.2)".
template <typename T>
void CheckGt(std::string_view struct_name, std::string_view field, T value, T bound,
             std::string_view bound_name = {}) {
  if (!(value > bound))
    CheckFail(struct_name, field, CheckValueText(value),
              "must be > " + check_internal::Bound(bound, bound_name), bound_name);
}

// value >= bound (NaN fails).
template <typename T>
void CheckGe(std::string_view struct_name, std::string_view field, T value, T bound,
             std::string_view bound_name = {}) {
  if (!(value >= bound))
    CheckFail(struct_name, field, CheckValueText(value),
              "must be >= " + check_internal::Bound(bound, bound_name), bound_name);
}

// value < bound (NaN fails).
template <typename T>
void CheckLt(std::string_view struct_name, std::string_view field, T value, T bound,
             std::string_view bound_name = {}) {
  if (!(value < bound))
    CheckFail(struct_name, field, CheckValueText(value),
              "must be < " + check_internal::Bound(bound, bound_name), bound_name);
}

// value <= bound (NaN fails).
template <typename T>
void CheckLe(std::string_view struct_name, std::string_view field, T value, T bound,
             std::string_view bound_name = {}) {
  if (!(value <= bound))
    CheckFail(struct_name, field, CheckValueText(value),
              "must be <= " + check_internal::Bound(bound, bound_name), bound_name);
}

// Which ends of an interval belong to it.
enum class Ends {
  kClosed,      // [lo, hi]
  kOpen,        // (lo, hi)
  kOpenClosed,  // (lo, hi]
  kClosedOpen,  // [lo, hi)
};

// value in the interval from lo to hi with the given ends (NaN fails):
// "must be in (0, 1]".
template <typename T>
void CheckIn(std::string_view struct_name, std::string_view field, T value, T lo, T hi, Ends ends) {
  const bool lo_closed = ends == Ends::kClosed || ends == Ends::kClosedOpen;
  const bool hi_closed = ends == Ends::kClosed || ends == Ends::kOpenClosed;
  const bool ok = (lo_closed ? value >= lo : value > lo) && (hi_closed ? value <= hi : value < hi);
  if (!ok)
    CheckFail(struct_name, field, CheckValueText(value),
              std::string("must be in ") + (lo_closed ? "[" : "(") + CheckValueText(lo) + ", " +
                  CheckValueText(hi) + (hi_closed ? "]" : ")"));
}

// value is finite (neither infinite nor NaN).
inline void CheckFinite(std::string_view struct_name, std::string_view field, double value) {
  if (!std::isfinite(value)) CheckFail(struct_name, field, CheckValueText(value), "must be finite");
}

// Finite and > bound: "must be finite" for inf or NaN, "must be > bound" for
// a finite value below it, so each message states the rule the value broke.
inline void CheckFiniteGt(std::string_view struct_name, std::string_view field, double value,
                          double bound, std::string_view bound_name = {}) {
  CheckFinite(struct_name, field, value);
  CheckGt(struct_name, field, value, bound, bound_name);
}

// Finite and >= bound (as CheckFiniteGt).
inline void CheckFiniteGe(std::string_view struct_name, std::string_view field, double value,
                          double bound, std::string_view bound_name = {}) {
  CheckFinite(struct_name, field, value);
  CheckGe(struct_name, field, value, bound, bound_name);
}

// Finite and > 0.
inline void CheckPositive(std::string_view struct_name, std::string_view field, double value) {
  CheckFiniteGt(struct_name, field, value, 0.0);
}

// Finite and >= 0.
inline void CheckNonNegative(std::string_view struct_name, std::string_view field, double value) {
  CheckFiniteGe(struct_name, field, value, 0.0);
}

namespace check_internal {

[[noreturn]] inline void DemandFailed(const char* condition, const char* file, int line,
                                      const std::string& message) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": QUADTUNE_DEMAND(" +
                         condition + ") failed: " + message);
}

}  // namespace check_internal

}  // namespace quadtune

// QUADTUNE_DEMAND(condition, message): a programmer's assumption, not a
// user's input. Throws std::logic_error("FILE:LINE: QUADTUNE_DEMAND(condition)
// failed: message") when `condition` is false. Use CheckGt and friends for
// anything a config or a caller's options can get wrong.
#define QUADTUNE_DEMAND(condition, message)                                              \
  do {                                                                                   \
    if (!(condition))                                                                    \
      ::quadtune::check_internal::DemandFailed(#condition, __FILE__, __LINE__, message); \
  } while (0)
