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

} // namespace fx::ranges
