// Interval.h: closed real intervals with outward rounding, the base domain of the range stage.
//
// Every operation returns an interval that contains the exact real result for all operand
// values in the operand intervals: bounds computed in double are widened by one ulp
// outward (nextafter), so floating rounding inside the analyser never makes a range
// unsound. An empty interval is never produced; [-inf, inf] is "unbounded".
#ifndef FX_RANGE_INTERVAL_H
#define FX_RANGE_INTERVAL_H

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace fx::ranges {

struct Interval {
  double lo = 0, hi = 0;

  Interval() = default;
  Interval(double l, double h) : lo(l), hi(h) {}
  static Interval point(double v) { return {v, v}; }
  static Interval top() {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }
  bool bounded() const { return std::isfinite(lo) && std::isfinite(hi); }
  bool contains(double v) const { return lo <= v && v <= hi; }
  bool contains(const Interval &o) const { return lo <= o.lo && o.hi <= hi; }
  bool contains_zero() const { return lo <= 0 && hi >= 0; }
  double mag() const { return std::max(std::fabs(lo), std::fabs(hi)); } // max |x|
  double mig() const { return contains_zero() ? 0.0 : std::min(std::fabs(lo), std::fabs(hi)); }
  double width() const { return hi - lo; }
  double mid() const { return 0.5 * lo + 0.5 * hi; }
  bool operator==(const Interval &o) const { return lo == o.lo && hi == o.hi; }
  std::string str() const;
};

inline double down(double v) { return std::isfinite(v) ? std::nextafter(v, -INFINITY) : v; }
inline double up(double v) { return std::isfinite(v) ? std::nextafter(v, INFINITY) : v; }

Interval hull(const Interval &a, const Interval &b);
// Intersection; if empty (only possible when the caller's facts contradict), returns b.
Interval meet(const Interval &a, const Interval &b);

// [lo − e, hi + e] rounded outward (e ≥ 0; an infinite e gives top()).
Interval widen(const Interval &a, double e);

Interval operator+(const Interval &a, const Interval &b);
Interval operator-(const Interval &a, const Interval &b);
Interval operator-(const Interval &a);
Interval operator*(const Interval &a, const Interval &b);
// Division by an interval containing zero gives top() (the caller reports fx-domain).
Interval operator/(const Interval &a, const Interval &b);
Interval sqr(const Interval &a);
Interval sqrt(const Interval &a); // of the part >= 0
Interval sin(const Interval &a);
Interval cos(const Interval &a);
Interval asin(const Interval &a); // of the part in [-1, 1]
Interval acos(const Interval &a);
Interval atan2(const Interval &y, const Interval &x);
Interval exp(const Interval &a);
Interval log(const Interval &a); // of the part > 0
Interval fabs(const Interval &a);
Interval min(const Interval &a, const Interval &b);
Interval max(const Interval &a, const Interval &b);

} // namespace fx::ranges

#endif // FX_RANGE_INTERVAL_H
