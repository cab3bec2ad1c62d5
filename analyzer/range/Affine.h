// Affine.h: affine forms, the correlation-aware domain of the range stage.
//
// x = c + Σ_i a_i ε_i + e·ε*, ε_i ∈ [-1, 1] shared noise symbols, e ≥ 0 an anonymous
// error radius (nonlinear remainders, rounding of the analyser's own arithmetic, folded
// terms). Linear operations are exact on the shared symbols, so x − x is 0 and a
// polynomial's correlated terms cancel where intervals would add their widths. Every
// operation is sound: the anonymous radius absorbs the nonlinear remainder and a relative
// bound of the double rounding of every coefficient. Forms are capped at kMaxTerms symbols;
// the smallest terms are folded into e.
#ifndef FX_RANGE_AFFINE_H
#define FX_RANGE_AFFINE_H

#include "range/Interval.h"

#include <utility>
#include <vector>

namespace fx::ranges {

class Affine {
public:
  static constexpr size_t kMaxTerms = 48;

  Affine() = default;
  static Affine constant(double v);
  // A fresh symbol spanning the interval (which must be bounded).
  static Affine fresh(const Interval &iv, int symbol);

  Interval range() const;
  double center() const { return c_; }
  double radius() const; // Σ|a_i| + e
  size_t terms() const { return t_.size(); }
  bool bounded() const;

  friend Affine operator+(const Affine &a, const Affine &b);
  friend Affine operator-(const Affine &a, const Affine &b);
  friend Affine operator-(const Affine &a);
  Affine scaled(double k) const;
  friend Affine operator*(const Affine &a, const Affine &b);
  // 1/b by the min-range linearisation over b's true range `range` (which must exclude
  // zero, and may be tighter than b.range()); new_symbol carries the approximation error
  // so that later uses stay correlated.
  static Affine reciprocal(const Affine &b, const Interval &range, int new_symbol);
  // The range of a / b over the noise symbols' box, where b keeps one sign on it: a linear-
  // fractional function, so its extremes lie at vertices; each is found by Dinkelbach's
  // iteration and certified (max: (c_a − M c_b) + Σ|a_i − M b_i| ≤ 0 with outward rounding,
  // so a / b ≤ M everywhere). Where a and b share symbols (z / (z + 1)) this is far tighter
  // than the quotient of their ranges. Interval::top() where it does not apply or a
  // certificate fails.
  static Interval quotient_range(const Affine &a, const Affine &b);

private:
  void round_and_cap();
  double c_ = 0;
  std::vector<std::pair<int, double>> t_; // sorted by symbol
  double e_ = 0;
};

} // namespace fx::ranges

#endif // FX_RANGE_AFFINE_H
