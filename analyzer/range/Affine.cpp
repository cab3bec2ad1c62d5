// Affine.cpp: affine arithmetic (see Affine.h).
#include "range/Affine.h"

#include <algorithm>
#include <cmath>

namespace fx::ranges {
namespace {
constexpr double kRel = 2.3e-16; // > 2^-52: bounds the rounding of one double operation
}

Affine Affine::constant(double v) {
  Affine a;
  a.c_ = v;
  return a;
}

Affine Affine::fresh(const Interval &iv, int symbol) {
  Affine a;
  a.c_ = iv.mid();
  const double r = up(std::max(iv.hi - a.c_, a.c_ - iv.lo));
  if (r > 0)
    a.t_.push_back({symbol, r});
  return a;
}

double Affine::radius() const {
  double r = e_;
  for (auto &p : t_)
    r += std::fabs(p.second);
  return r == 0 ? 0.0 : up(r * (1 + kRel));
}

bool Affine::bounded() const { return std::isfinite(c_) && std::isfinite(radius()); }

Interval Affine::range() const {
  const double r = radius();
  if (r == 0)
    return Interval::point(c_);
  return {down(c_ - r), up(c_ + r)};
}

void Affine::round_and_cap() {
  // Rounding of c and of every coefficient: relative kRel each.
  double err = std::fabs(c_) * kRel;
  for (auto &p : t_)
    err += std::fabs(p.second) * kRel;
  if (t_.size() > kMaxTerms) {
    std::vector<std::pair<int, double>> by = t_;
    std::nth_element(by.begin(), by.begin() + (by.size() - kMaxTerms), by.end(),
                     [](auto &x, auto &y) { return std::fabs(x.second) < std::fabs(y.second); });
    const double cut = std::fabs(by[by.size() - kMaxTerms].second);
    std::vector<std::pair<int, double>> kept;
    for (auto &p : t_) {
      if (std::fabs(p.second) < cut || (std::fabs(p.second) == cut && kept.size() >= kMaxTerms))
        err += std::fabs(p.second);
      else
        kept.push_back(p);
    }
    t_ = std::move(kept);
  }
  e_ = e_ + err == 0 ? 0.0 : up(e_ + err);
}

namespace {
std::vector<std::pair<int, double>> combine(const std::vector<std::pair<int, double>> &a, double ka,
                                            const std::vector<std::pair<int, double>> &b, double kb) {
  std::vector<std::pair<int, double>> out;
  out.reserve(a.size() + b.size());
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
      out.push_back({a[i].first, ka * a[i].second});
      ++i;
    } else if (i == a.size() || b[j].first < a[i].first) {
      out.push_back({b[j].first, kb * b[j].second});
      ++j;
    } else {
      const double v = ka * a[i].second + kb * b[j].second;
      if (v != 0)
        out.push_back({a[i].first, v});
      ++i;
      ++j;
    }
  }
  return out;
}
} // namespace

Affine operator+(const Affine &a, const Affine &b) {
  Affine r;
  r.c_ = a.c_ + b.c_;
  r.t_ = combine(a.t_, 1, b.t_, 1);
  r.e_ = a.e_ + b.e_;
  r.round_and_cap();
  return r;
}

Affine operator-(const Affine &a, const Affine &b) {
  Affine r;
  r.c_ = a.c_ - b.c_;
  r.t_ = combine(a.t_, 1, b.t_, -1);
  r.e_ = a.e_ + b.e_;
  r.round_and_cap();
  return r;
}

Affine operator-(const Affine &a) {
  Affine r = a;
  r.c_ = -a.c_;
  for (auto &p : r.t_)
    p.second = -p.second;
  return r;
}

Affine Affine::scaled(double k) const {
  Affine r;
  r.c_ = c_ * k;
  for (auto &p : t_)
    r.t_.push_back({p.first, p.second * k});
  r.e_ = e_ * std::fabs(k);
  r.round_and_cap();
  return r;
}

Affine operator*(const Affine &a, const Affine &b) {
  // (ca + xa)(cb + xb) = ca cb + ca xb + cb xa + xa xb, |xa xb| <= rad(a) rad(b).
  Affine r;
  r.c_ = a.c_ * b.c_;
  r.t_ = combine(a.t_, b.c_, b.t_, a.c_);
  r.e_ = a.e_ * std::fabs(b.c_) + b.e_ * std::fabs(a.c_) + a.radius() * b.radius();
  r.round_and_cap();
  return r;
}

Affine Affine::reciprocal(const Affine &b, const Interval &iv, int new_symbol) {
  const bool neg = iv.hi < 0;
  const double l = neg ? -iv.hi : iv.lo, h = neg ? -iv.lo : iv.hi;
  // For x in [l, h], 0 < l: 1/x = alpha x + g(x) with alpha = -1/h^2, and
  // g(x) = 1/x + x/h^2 decreasing on [l, h], so g in [2/h, 1/l + l/h^2].
  const double alpha = -1.0 / (h * h);
  const double glo = down(2.0 / h), ghi = up(up(1.0 / l) + up(l / (h * h)));
  Affine x = neg ? -b : b;
  Affine r = x.scaled(alpha);
  r.c_ += 0.5 * (glo + ghi);
  const double rad = up(0.5 * (ghi - glo) + std::fabs(r.c_) * kRel);
  if (rad > 0)
    r.t_.push_back({new_symbol, rad}); // new symbols are the largest ids: order kept
  r.round_and_cap();
  return neg ? -r : r;
}

namespace {
// a / b over the box, both as rows of coefficients over the same symbols (index 0 the
// constant): the largest value, certified, or +inf.
double lf_max(const std::vector<double> &a, const std::vector<double> &b) {
  const size_t n = a.size();
  std::vector<double> eps(n, 0.0);
  eps[0] = 1.0;
  auto value = [&](double &num, double &den) {
    num = 0;
    den = 0;
    for (size_t i = 0; i < n; ++i) {
      num += a[i] * eps[i];
      den += b[i] * eps[i];
    }
  };
  double num = 0, den = 0;
  value(num, den);
  double lambda = num / den;
  for (int it = 0; it < 32; ++it) { // Dinkelbach: the vertex maximising a − λ b
    for (size_t i = 1; i < n; ++i)
      eps[i] = a[i] - lambda * b[i] >= 0 ? 1.0 : -1.0;
    value(num, den);
    const double next = num / den;
    if (!(next > lambda))
      break;
    lambda = next;
  }
  // Certificate: max over the box of a − M b is (a_0 − M b_0) + Σ|a_i − M b_i|; with b > 0 on
  // the box it is <= 0 iff a / b <= M everywhere. Each term is bounded above with the
  // rounding of its two operations.
  // M is λ raised past the rounding of the check itself: that changes the sum by about
  // δ · min b, which must exceed the terms' rounding.
  double mag = 0, minb = b[0];
  for (size_t i = 0; i < n; ++i) {
    mag += std::fabs(a[i]) + std::fabs(lambda * b[i]);
    if (i > 0)
      minb -= std::fabs(b[i]);
  }
  if (!(minb > 0) || !std::isfinite(mag))
    return INFINITY;
  for (double grow : {8.0, 1e3, 1e6}) {
    const double M = up(lambda + grow * (mag * 2 * kRel) / minb + 1e-15 * std::fabs(lambda));
    double f = 0;
    for (size_t i = 0; i < n; ++i) {
      const double t = a[i] - M * b[i];
      const double err = (std::fabs(a[i]) + std::fabs(M * b[i])) * (2 * kRel);
      f = up(f + up((i == 0 ? t : std::fabs(t)) + err));
    }
    if (f <= 0)
      return M;
  }
  return INFINITY;
}
} // namespace

Interval Affine::quotient_range(const Affine &a, const Affine &b) {
  if (!a.bounded() || !b.bounded() || a.t_.empty() || b.t_.empty())
    return Interval::top();
  { // independent forms (no shared symbol): the quotient of the ranges is already exact
    size_t i = 0, j = 0;
    while (i < a.t_.size() && j < b.t_.size() && a.t_[i].first != b.t_[j].first)
      a.t_[i].first < b.t_[j].first ? ++i : ++j;
    if (i == a.t_.size() || j == b.t_.size())
      return Interval::top();
  }
  // rows over the union of the shared symbols, then a's and b's own error radii (independent)
  std::vector<double> ra{a.c_}, rb{b.c_};
  size_t i = 0, j = 0;
  while (i < a.t_.size() || j < b.t_.size()) {
    if (j == b.t_.size() || (i < a.t_.size() && a.t_[i].first < b.t_[j].first)) {
      ra.push_back(a.t_[i++].second);
      rb.push_back(0);
    } else if (i == a.t_.size() || b.t_[j].first < a.t_[i].first) {
      ra.push_back(0);
      rb.push_back(b.t_[j++].second);
    } else {
      ra.push_back(a.t_[i++].second);
      rb.push_back(b.t_[j++].second);
    }
  }
  ra.push_back(a.e_);
  rb.push_back(0);
  ra.push_back(0);
  rb.push_back(b.e_);
  // b must keep one sign on the box: make it positive
  const Interval br = b.range();
  if (br.lo <= 0 && br.hi >= 0)
    return Interval::top();
  if (br.hi < 0)
    for (size_t k = 0; k < ra.size(); ++k) {
      ra[k] = -ra[k];
      rb[k] = -rb[k];
    }
  const double hi = lf_max(ra, rb);
  for (double &v : ra)
    v = -v;
  const double lo = -lf_max(ra, rb);
  if (!std::isfinite(hi) || !std::isfinite(lo) || lo > hi)
    return Interval::top();
  return Interval(lo, hi);
}

} // namespace fx::ranges
