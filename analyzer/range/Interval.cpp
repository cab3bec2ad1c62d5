// Interval.cpp: outward-rounded interval arithmetic (see Interval.h).
#include "range/Interval.h"

#include <cstdio>

namespace fx::range {

std::string Interval::str() const {
  char buf[80];
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g]", lo, hi);
  return buf;
}

Interval hull(const Interval &a, const Interval &b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

Interval meet(const Interval &a, const Interval &b) {
  Interval r{std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
  return r.lo <= r.hi ? r : b;
}

Interval operator+(const Interval &a, const Interval &b) { return {down(a.lo + b.lo), up(a.hi + b.hi)}; }
Interval operator-(const Interval &a, const Interval &b) { return {down(a.lo - b.hi), up(a.hi - b.lo)}; }
Interval operator-(const Interval &a) { return {-a.hi, -a.lo}; }

namespace {
// 0 * inf is taken as 0: an unbounded factor times an exact zero is zero.
double mul0(double x, double y) { return (x == 0 || y == 0) ? 0.0 : x * y; }
} // namespace

Interval operator*(const Interval &a, const Interval &b) {
  const double p[4] = {mul0(a.lo, b.lo), mul0(a.lo, b.hi), mul0(a.hi, b.lo), mul0(a.hi, b.hi)};
  return {down(*std::min_element(p, p + 4)), up(*std::max_element(p, p + 4))};
}

Interval operator/(const Interval &a, const Interval &b) {
  if (b.contains_zero())
    return Interval::top();
  const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return {down(*std::min_element(p, p + 4)), up(*std::max_element(p, p + 4))};
}

Interval sqr(const Interval &a) {
  const double l = a.mig(), h = a.mag();
  return {std::max(0.0, down(l * l)), up(h * h)};
}

Interval sqrt(const Interval &a) {
  const double l = std::max(0.0, a.lo), h = std::max(0.0, a.hi);
  return {std::max(0.0, down(std::sqrt(l))), up(std::sqrt(h))};
}

namespace {
// sin over [lo, hi]: the extremes are at the ends or at the crest/trough points
// pi/2 + k pi inside the interval.
Interval sin_impl(double lo, double hi, double phase) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo >= 2 * M_PI)
    return {-1, 1};
  double a = std::sin(lo + phase), b = std::sin(hi + phase);
  double l = std::min(a, b), h = std::max(a, b);
  // crest at x + phase = pi/2 + 2k pi, trough at -pi/2 + 2k pi
  const double k1 = std::ceil((lo + phase - M_PI / 2) / (2 * M_PI));
  if (M_PI / 2 + 2 * M_PI * k1 - phase <= hi)
    h = 1;
  const double k2 = std::ceil((lo + phase + M_PI / 2) / (2 * M_PI));
  if (-M_PI / 2 + 2 * M_PI * k2 - phase <= hi)
    l = -1;
  // libm sin is faithful to within an ulp or two; widen by a few ulps.
  const double eps = 4e-16;
  return {std::max(-1.0, l - eps), std::min(1.0, h + eps)};
}
} // namespace

Interval sin(const Interval &a) { return sin_impl(a.lo, a.hi, 0.0); }
Interval cos(const Interval &a) { return sin_impl(a.lo, a.hi, M_PI / 2); }

Interval fabs(const Interval &a) { return {a.mig(), a.mag()}; }
Interval min(const Interval &a, const Interval &b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
Interval max(const Interval &a, const Interval &b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

} // namespace fx::range
