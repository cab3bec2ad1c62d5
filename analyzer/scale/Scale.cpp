// Scale.cpp: price selection (see Scale.h). Worked example: max|x| = 0.24 in 32 bits:
// 0.24 / (2^31 − 1) = 1.118e-10, log2 = −33.06, so Exp = −33 (2^-33 = 1.164e-10) and the
// raw maximum is 0.24 / 2^-33 = 2.06e9 < 2^31 − 1: one bit finer (Exp −34) would overflow.
#include "scale/Scale.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace fx::scale {

namespace {
double word_max(int bits) { return std::ldexp(1.0, bits - 1) - 1.0; }
int headroom(double raw, int bits) {
  if (raw < 1)
    return bits - 1;
  return std::max(0, static_cast<int>(std::floor(std::log2(word_max(bits) / raw))));
}
// The magnitude a value's word must hold: its exact range, and, once the roundoff pass has
// run, its fixed-point values, which rounding can put up to the error bound outside that
// range (1/(1 + sqrt a) < 1 exactly, but reaches 1.0 when a rounds to 0). A fixed range
// that is not bounded adds nothing: the word is then chosen for the exact range only.
double held_mag(const ranges::Interval &range, bool has_fixed, const ranges::Interval &fixed) {
  double mag = range.mag();
  if (has_fixed && fixed.bounded())
    mag = std::max(mag, fixed.mag());
  return mag;
}
// The price of a value that holds `range` exactly and `held` in fixed point: the finest
// that holds `held`, but never finer than the exact range's own price. (A value that is
// exactly 0 has a fixed-point error of a few LSB of its own price; letting those LSB choose
// a finer price would shrink it in every round of the roundoff fixpoint without end.)
Price held_price(const ranges::Interval &range, double held, int bits) {
  Price p = pow2_price(held, bits);
  const Price exact = pow2_price(range.mag(), bits);
  if (!p.unbounded && !exact.unbounded && exact.exp > p.exp) {
    p.exp = exact.exp;
    p.price = exact.price;
    p.raw_max = std::ldexp(held, -p.exp);
    p.headroom_bits = headroom(p.raw_max, bits);
  }
  return p;
}
} // namespace

Price pow2_price(double mag, int bits) {
  Price p;
  p.word_bits = bits;
  if (!std::isfinite(mag)) {
    p.unbounded = true;
    p.price = 0;
    return p;
  }
  if (mag == 0) {
    p.zero = true;
    p.exp = -(bits - 1);
    p.price = std::ldexp(1.0, p.exp);
    return p;
  }
  // Rounding to nearest can add half an LSB: the smallest e with mag 2^-e + 0.5 <= max.
  // mag = f 2^k with f in [0.5, 1), so e is k - (bits - 1) or one or two above; ldexp(mag,
  // -e) is exact (no price underflows on the way).
  int k = 0;
  std::frexp(mag, &k);
  int e = k - (bits - 1) - 1;
  while (std::ldexp(mag, -e) + 0.5 > word_max(bits))
    ++e;
  if (e > kMaxExp) { // beyond the prices fxscale works with: no safe price
    p.unbounded = true;
    p.too_large = true;
    p.price = 0;
    return p;
  }
  // A value below the finest price fxscale uses is held at that price (it rounds to a few
  // LSB or to 0; the roundoff pass counts that).
  e = std::max(e, kMinExp);
  p.exp = e;
  p.price = std::ldexp(1.0, e);
  p.raw_max = std::ldexp(mag, -e);
  p.headroom_bits = headroom(p.raw_max, bits);
  return p;
}

Price dictated_price(double price, double mag, int bits) {
  Price p;
  p.word_bits = bits;
  p.dictated = true;
  p.price = price;
  int e = 0;
  p.pow2 = std::frexp(price, &e) == 0.5;
  p.exp = e - 1;
  p.unbounded = !std::isfinite(mag);
  p.raw_max = mag / price;
  p.headroom_bits = headroom(p.raw_max, bits);
  return p;
}

std::string price_str(const Price &p) {
  char buf[64];
  if (p.pow2)
    std::snprintf(buf, sizeof buf, "2^%d", p.exp);
  else
    std::snprintf(buf, sizeof buf, "%.6g", p.price);
  return buf;
}

std::string q_format(const Price &p, int bits) {
  if (!p.pow2 || p.zero || p.unbounded)
    return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "Q%d.%d", bits - 1 + p.exp, -p.exp);
  return buf;
}

Plan choose(const ir::Module &m, const ranges::Result &r, DiagList &diags, int bits, const Locks *locks) {
  Plan plan;
  plan.word_bits = bits;
  plan.keys.resize(r.values.size());
  std::map<std::tuple<int, unsigned, unsigned, std::string>, int> unbounded; // per declaration
  for (size_t k = 0; k < r.values.size(); ++k) {
    const ranges::ValueRange &v = r.values[k];
    if (!v.seen) {
      // A field no kernel touches keeps its annotation's price (the caller still converts
      // it through the header); it is no source of findings.
      if (v.scalar == ir::Scalar::Real && v.annot && v.annot->has_range) {
        const ranges::Interval ann(v.annot->lo, v.annot->hi);
        plan.keys[k] = v.annot->has_price ? dictated_price(v.annot->price, ann.mag(), bits)
                                          : held_price(ann, ann.mag(), bits);
      }
      continue;
    }
    const double mag = held_mag(v.range, v.has_fixed, v.fixed);
    Price p;
    if (v.scalar != ir::Scalar::Real) {
      p = dictated_price(1.0, mag, bits);
      p.dictated = false;
      if (p.raw_max > word_max(bits))
        diags.add(FindingId::Overflow, v.decl_loc,
                  "integer '" + v.name + "' with range " + v.range.str() + " exceeds a " +
                      std::to_string(bits) + "-bit word");
    } else if (v.annot && v.annot->has_price) {
      p = dictated_price(v.annot->price, mag, bits);
      if (p.unbounded || p.raw_max > word_max(bits)) {
        Diag &d = diags.add(FindingId::Overflow, v.annot->price_loc,
                            "'" + v.name + "' with range " + v.range.str() + " does not fit a " +
                                std::to_string(bits) + "-bit word at its dictated price " +
                                price_str(p) + " (needs " +
                                std::to_string(static_cast<int>(std::ceil(std::log2(p.raw_max + 1))) + 1) +
                                " bits)");
        d.fix = "a coarser dictated price, or a narrower range";
      }
    } else {
      p = held_price(v.range, mag, bits);
      const auto lock = locks ? locks->find(v.name) : Locks::const_iterator();
      if (locks && lock != locks->end() && !p.unbounded && lock->second != p.price) {
        Price l = dictated_price(lock->second, mag, bits);
        l.dictated = false;
        if (l.pow2 && l.exp >= kMinExp && l.exp <= kMaxExp && l.raw_max + 0.5 <= word_max(bits)) {
          p = l;
        } else {
          Diag &d = diags.add(FindingId::LockMoved, v.decl_loc,
                              "the price of '" + v.name + "' must move from its locked " + price_str(l) + " to " +
                                  price_str(p) + ": its range " + v.range.str() + " does not fit a " +
                                  std::to_string(bits) + "-bit word at the locked price");
          d.fix = "accept the new price (analyze --baseline FILE --accept, and lock that), or narrow the "
                  "range back";
        }
      }
      if (p.too_large)
        diags.add(FindingId::Overflow, v.decl_loc,
                  "'" + v.name + "' with range " + v.range.str() + " is beyond the magnitudes fxscale prices (2^" +
                      std::to_string(kMaxExp + bits - 1) + "): no price is safe");
      else if (p.unbounded)
        ++unbounded[{v.decl_loc.file, v.decl_loc.line, v.decl_loc.col, v.name.substr(0, v.name.find('['))}];
    }
    plan.keys[k] = p;
  }
  for (auto &[decl, cells] : unbounded) {
    ir::SrcLoc l;
    l.file = std::get<0>(decl);
    l.line = std::get<1>(decl);
    l.col = std::get<2>(decl);
    diags.add(FindingId::Overflow, l,
              "'" + std::get<3>(decl) + "'" + (cells > 1 ? " (" + std::to_string(cells) + " cells)" : "") +
                  " has no finite range: no price is safe");
  }
  plan.exprs.resize(m.expr_count());
  // The operand of fx::range(e, lo, hi) is priced for the assumed range: the assumption is
  // about e itself, so e is computed directly at the finer price (a violated assumption then
  // overflows, which the checked build counts, instead of silently losing precision).
  std::map<int, ranges::Interval> assumed;
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    if (e->op == ir::Op::Assume && r.exprs[i].seen)
      assumed[e->args[0]->id] = ranges::Interval(e->lo, e->hi);
  }
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    ranges::ExprRange er = r.exprs[i];
    if (!er.seen || e->type != ir::Scalar::Real)
      continue;
    if (assumed.count(i) && e->op != ir::Op::Load) {
      er.range = ranges::meet(er.range, assumed[i]);
      er.fixed = ranges::meet(er.fixed, assumed[i]); // the checked build tests the fixed value
    }
    Price p;
    bool dict = e->op == ir::Op::Load && !er.keys.empty();
    for (int k : er.keys)
      dict = dict && plan.keys[k].dictated && plan.keys[k].price == plan.keys[er.keys[0]].price;
    // A load takes its cell's price when that is a power of two; a dictated price that is
    // not is converted once, at the load, to the finest power of two holding the value, so
    // that every operation works on powers of two (and the conversion is counted once).
    if ((dict || (e->op == ir::Op::Load && er.keys.size() == 1)) && plan.keys[er.keys[0]].pow2)
      p = plan.keys[er.keys[0]];
    else
      p = held_price(er.range, held_mag(er.range, er.has_fixed, er.fixed), bits);
    if (e->op == ir::Op::Mul || e->op == ir::Op::Div)
      p.word_bits = 2 * bits; // formed in the wide intermediate, then rounded to `price`
    plan.exprs[i] = p;
    if (p.unbounded) {
      bool root_cause = true;
      for (const ir::Expr *a : e->args)
        root_cause = root_cause && r.exprs[a->id].range.bounded();
      // A division by a range containing zero is already an fx-domain finding.
      const bool domain = e->op == ir::Op::Div && r.exprs[e->args[1]->id].range.contains_zero();
      if (root_cause && !domain && e->op != ir::Op::Load && e->op != ir::Op::Call)
        diags.add(FindingId::Overflow, e->loc,
                  std::string("the result of '") + ir::op_name(e->op) + "' has " +
                      (p.too_large ? "a range beyond the magnitudes fxscale prices" : "no finite range") +
                      ": no price is safe");
    }
  }
  // Alignment of sums: each operand is brought to the result's price in the result's word,
  // unless one of them cannot be held there; then the sum is formed in 64 bits.
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    if ((e->op != ir::Op::Add && e->op != ir::Op::Sub) || e->type != ir::Scalar::Real || !r.exprs[i].seen ||
        !plan.exprs[i].pow2 || plan.exprs[i].price <= 0)
      continue;
    for (const ir::Expr *a : e->args) {
      const ranges::ExprRange &ar = r.exprs[a->id];
      const double mag = held_mag(ar.range, ar.has_fixed, ar.fixed);
      if (!(mag / std::ldexp(1.0, plan.exprs[i].exp) + 0.5 <= word_max(bits)))
        plan.exprs[i].wide = true;
    }
  }
  return plan;
}

ranges::Pricing to_pricing(const Plan &plan, ranges::Rounding rounding) {
  ranges::Pricing p;
  p.rounding = rounding;
  for (const Price &k : plan.keys)
    p.key_price.push_back(k.price);
  for (const Price &e : plan.exprs)
    p.expr_price.push_back(e.price);
  return p;
}

} // namespace fx::scale

namespace fx::scale {
bool same_prices(const Plan &a, const Plan &b) {
  auto same = [](const std::vector<Price> &x, const std::vector<Price> &y) {
    if (x.size() != y.size())
      return false;
    for (size_t i = 0; i < x.size(); ++i)
      if (x[i].price != y[i].price)
        return false;
    return true;
  };
  return same(a.keys, b.keys) && same(a.exprs, b.exprs);
}
} // namespace fx::scale
