// Interval.cpp: outward-rounded interval arithmetic (see Interval.h).
#include "range/Interval.h"

#include <cstdio>

namespace fx::ranges {

std::string Interval::str() const {
  char buf[80];
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g]", lo, hi);
  return buf;
}

Interval widen(const Interval &a, double e) {
  if (e == 0)
    return a;
  if (!std::isfinite(e))
    return Interval::top();
  return Interval(down(a.lo - e), up(a.hi + e));
}

Interval hull(const Interval &a, const Interval &b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

Interval meet(const Interval &a, const Interval &b) {
  Interval r{std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
  return r.lo <= r.hi ? r : b;
}

namespace {
// Directed rounding from the exact error of each double operation (TwoSum, FMA): the
// result is moved one ulp outward only when the rounded value lies on the wrong side of
// the exact one, so exact results (1/1, 0.5 + 0.25) stay exact.
bool finite(double x) { return std::isfinite(x); }
double add_rd(double x, double y) {
  const double s = x + y;
  if (!finite(s)) return s;
  const double bb = s - x, err = (x - (s - bb)) + (y - bb); // exact sum = s + err
  return err < 0 ? std::nextafter(s, -INFINITY) : s;
}
double add_ru(double x, double y) {
  const double s = x + y;
  if (!finite(s)) return s;
  const double bb = s - x, err = (x - (s - bb)) + (y - bb);
  return err > 0 ? std::nextafter(s, INFINITY) : s;
}
// 0 * inf is taken as 0: an unbounded factor times an exact zero is zero.
double mul_rd(double x, double y) {
  if (x == 0 || y == 0) return 0;
  const double p = x * y;
  if (!finite(p)) return p;
  const double e = std::fma(x, y, -p); // exact product = p + e (barring underflow)
  if (std::fabs(p) < 1e-290) return std::nextafter(p, -INFINITY);
  return e < 0 ? std::nextafter(p, -INFINITY) : p;
}
double mul_ru(double x, double y) {
  if (x == 0 || y == 0) return 0;
  const double p = x * y;
  if (!finite(p)) return p;
  const double e = std::fma(x, y, -p);
  if (std::fabs(p) < 1e-290) return std::nextafter(p, INFINITY);
  return e > 0 ? std::nextafter(p, INFINITY) : p;
}
// q - x/y = r / y with r = q*y - x exact (FMA).
double div_rd(double x, double y) {
  const double q = x / y;
  if (!finite(q) || x == 0) return q;
  const double r = std::fma(q, y, -x);
  if (std::fabs(q) < 1e-290) return std::nextafter(q, -INFINITY);
  return (r > 0) == (y > 0) && r != 0 ? std::nextafter(q, -INFINITY) : q;
}
double div_ru(double x, double y) {
  const double q = x / y;
  if (!finite(q) || x == 0) return q;
  const double r = std::fma(q, y, -x);
  if (std::fabs(q) < 1e-290) return std::nextafter(q, INFINITY);
  return (r < 0) == (y > 0) && r != 0 ? std::nextafter(q, INFINITY) : q;
}
} // namespace

Interval operator+(const Interval &a, const Interval &b) { return {add_rd(a.lo, b.lo), add_ru(a.hi, b.hi)}; }
Interval operator-(const Interval &a, const Interval &b) { return {add_rd(a.lo, -b.hi), add_ru(a.hi, -b.lo)}; }
Interval operator-(const Interval &a) { return {-a.hi, -a.lo}; }

Interval operator*(const Interval &a, const Interval &b) {
  const double lo = std::min({mul_rd(a.lo, b.lo), mul_rd(a.lo, b.hi), mul_rd(a.hi, b.lo), mul_rd(a.hi, b.hi)});
  const double hi = std::max({mul_ru(a.lo, b.lo), mul_ru(a.lo, b.hi), mul_ru(a.hi, b.lo), mul_ru(a.hi, b.hi)});
  return {lo, hi};
}

Interval operator/(const Interval &a, const Interval &b) {
  if (b.contains_zero())
    return Interval::top();
  const double lo = std::min({div_rd(a.lo, b.lo), div_rd(a.lo, b.hi), div_rd(a.hi, b.lo), div_rd(a.hi, b.hi)});
  const double hi = std::max({div_ru(a.lo, b.lo), div_ru(a.lo, b.hi), div_ru(a.hi, b.lo), div_ru(a.hi, b.hi)});
  return {lo, hi};
}

Interval sqr(const Interval &a) {
  const double l = a.mig(), h = a.mag();
  return {std::max(0.0, mul_rd(l, l)), mul_ru(h, h)};
}

Interval sqrt(const Interval &a) {
  const double l = std::max(0.0, a.lo), h = std::max(0.0, a.hi);
  double sl = std::sqrt(l), sh = std::sqrt(h);
  if (std::fma(sl, sl, -l) > 0) sl = std::nextafter(sl, 0.0); // sl^2 > l: sl too big
  if (std::fma(sh, sh, -h) < 0) sh = std::nextafter(sh, INFINITY);
  return {std::max(0.0, sl), sh};
}

namespace {
// sin or cos over [lo, hi]: the extremes are at the ends or at the crests / troughs inside.
// For sin the crests are at pi/2 + 2k pi and the troughs at -pi/2 + 2k pi; for cos at 2k pi
// and pi + 2k pi. The end values come from libm on the exact (double) ends.
Interval trig(double lo, double hi, bool is_cos) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo >= 2 * M_PI)
    return {-1, 1};
  const double a = is_cos ? std::cos(lo) : std::sin(lo), b = is_cos ? std::cos(hi) : std::sin(hi);
  double l = std::min(a, b), h = std::max(a, b);
  const double crest = is_cos ? 0.0 : M_PI / 2, trough = is_cos ? M_PI : -M_PI / 2;
  const double kc = std::ceil((lo - crest) / (2 * M_PI));
  if (crest + 2 * M_PI * kc <= hi)
    h = 1;
  const double kt = std::ceil((lo - trough) / (2 * M_PI));
  if (trough + 2 * M_PI * kt <= hi)
    l = -1;
  // libm's sin and cos are within an ulp or two of the exact value: widen by a few ulps.
  const double eps = 4.5e-16;
  return {std::max(-1.0, l - eps), std::min(1.0, h + eps)};
}
} // namespace

Interval sin(const Interval &a) { return trig(a.lo, a.hi, false); }
Interval cos(const Interval &a) { return trig(a.lo, a.hi, true); }

// asin, acos of the part in [-1, 1] (monotone: the ends), and atan2 over a box: the
// corners when the box stays off the origin and off the cut along the negative x axis (an
// angle's extremes over a convex set away from both are at its extreme points), else all
// of [-pi, pi] ([min, pi] for a box with y >= 0 touching the cut). libm's results widened
// by a few ulps (glibc's are within 1 ulp).
Interval asin(const Interval &a) {
  const double lo = std::max(-1.0, a.lo), hi = std::min(1.0, a.hi);
  if (lo > hi)
    return {-M_PI / 2, M_PI / 2};
  const double eps = 4.5e-16;
  return {std::max(-M_PI / 2 - eps, std::asin(lo) - eps * 4), std::min(M_PI / 2 + eps, std::asin(hi) + eps * 4)};
}
Interval acos(const Interval &a) {
  const double lo = std::max(-1.0, a.lo), hi = std::min(1.0, a.hi);
  if (lo > hi)
    return {0, M_PI};
  const double eps = 4.5e-16;
  return {std::max(0.0, std::acos(hi) - eps * 8), std::min(M_PI + eps * 8, std::acos(lo) + eps * 8)};
}
Interval atan2(const Interval &y, const Interval &x) {
  const double pi_up = M_PI + 1e-15;
  if (!std::isfinite(y.lo) || !std::isfinite(y.hi) || !std::isfinite(x.lo) || !std::isfinite(x.hi))
    return {-pi_up, pi_up};
  const bool on_cut = x.lo < 0 && y.lo <= 0 && y.hi >= 0;
  const bool origin = x.lo <= 0 && x.hi >= 0 && y.lo <= 0 && y.hi >= 0;
  double l = INFINITY, h = -INFINITY;
  for (double yy : {y.lo, y.hi})
    for (double xx : {x.lo, x.hi}) {
      const double t = std::atan2(yy == 0 ? 0.0 : yy, xx); // +0: the angle C gives on the cut
      l = std::min(l, t);
      h = std::max(h, t);
    }
  if (origin || (on_cut && y.lo < 0))
    return {-pi_up, pi_up};
  const double eps = 1e-15;
  if (on_cut) // y >= 0 touching the cut: up to pi
    return {l - eps, pi_up};
  return {std::max(-pi_up, l - eps), std::min(pi_up, h + eps)};
}

// exp and log, monotone: libm at the ends, widened by a few ulps (glibc's are within 1).
Interval exp(const Interval &a) {
  return {std::max(0.0, std::exp(a.lo) * (1 - 1e-15)), std::exp(a.hi) * (1 + 1e-15)};
}
Interval log(const Interval &a) {
  if (!(a.hi > 0))
    return {-INFINITY, -INFINITY};
  const double lo = a.lo > 0 ? std::log(a.lo) : -INFINITY, hi = std::log(a.hi);
  return {lo - 1e-15 * (1 + std::fabs(lo)), hi + 1e-15 * (1 + std::fabs(hi))};
}

Interval fabs(const Interval &a) { return {a.mig(), a.mag()}; }
Interval min(const Interval &a, const Interval &b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
Interval max(const Interval &a, const Interval &b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

} // namespace fx::ranges
