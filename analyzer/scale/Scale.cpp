// Scale.cpp: price selection (see Scale.h). Worked example: max|x| = 0.24 in 32 bits:
// 0.24 / (2^31 − 1) = 1.118e-10, log2 = −33.06, so Exp = −33 (2^-33 = 1.164e-10) and the
// raw maximum is 0.24 / 2^-33 = 2.06e9 < 2^31 − 1: one bit finer (Exp −34) would overflow.
#include "scale/Scale.h"
#include "ir/Values.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace fx::scale {

namespace {
// The largest raw magnitude a word of `bits` holds, as a double the comparisons below can
// trust: 2^(bits-1) - 1 exactly up to 53 bits; beyond (a double word's 63), where that is not
// a double, 2^(bits-1) - 2^(bits-53), a double below it by more than a rounding of the raw
// values compared with it (a raw word within 2^10 LSB of 2^62 gets the next coarser price).
double word_max(int bits) {
  return bits <= 53 ? std::ldexp(1.0, bits - 1) - 1.0 : std::ldexp(1.0, bits - 1) - std::ldexp(1.0, bits - 53);
}
int headroom(double raw, int bits) {
  if (raw < 1)
    return bits - 1;
  return std::max(0, static_cast<int>(std::floor(std::log2(word_max(bits) / raw))));
}
// The magnitude a value's word must hold: its exact range, and, once the roundoff pass has
// run, its fixed-point values, which rounding can put up to the error bound outside that
// range (1/(1 + sqrt a) < 1 exactly, but reaches 1.0 when a rounds to 0). A fixed range
// that is not bounded adds nothing: the word is then chosen for the exact range only.
} // namespace

double held_mag(const ranges::Interval &range, bool has_fixed, const ranges::Interval &fixed) {
  double mag = range.mag();
  if (has_fixed && fixed.bounded())
    mag = std::max(mag, fixed.mag());
  return mag;
}

namespace {
// ", whose fixed-point values reach [lo, hi]" where those, not the exact range, set the word
// (a message naming only the exact range would say something false of it).
std::string held_note(const ranges::ValueRange &v) {
  if (!v.has_fixed || !v.fixed.bounded() || !(v.fixed.mag() > v.range.mag()))
    return "";
  return ", whose fixed-point values reach " + v.fixed.str() +
         " (a branch the fixed-point code may decide otherwise, or rounding past the range),";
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

// The exponent an operand's raw word is read at where the runtime takes it at its own price
// (every expression's price is a power of two; an unpriced one reads as its default).
int own_exp(const Plan &plan, const ir::Expr *a, int result_exp) {
  const Price &p = plan.exprs[a->id];
  return p.pow2 || p.price == 0 ? p.exp : result_exp;
}

// A real constant that is a positive power of two 2^k, held at a power-of-two price with a
// raw word that is itself a power of two (so multiplying by it only moves bits).
bool pow2_const(const Plan &plan, const ir::Expr *e, int &k) {
  const Price &p = plan.exprs[e->id];
  if (e->op != ir::Op::Const || e->type != ir::Scalar::Real || !(e->value > 0) || !p.pow2 || p.price <= 0)
    return false;
  int x = 0;
  if (std::frexp(e->value, &x) != 0.5)
    return false;
  k = x - 1;
  const double raw = e->value / p.price;
  int rx = 0;
  return raw >= 1 && std::frexp(raw, &rx) == 0.5 && std::fabs(k) < 400;
}

// An addend of a ± b aligned to the result's price: in the word, unless it cannot be held
// there; what the alignment loses (check's precision findings read it).
Operand addend(const Plan &plan, const ranges::Result &r, const ir::Expr *x, const Price &pr, int bits, bool &wide) {
  const Price &px = plan.exprs[x->id];
  const ranges::ExprRange &xr = r.exprs[x->id];
  Operand o;
  o.bits = shift_bits(px.price, pr.price);
  const double held = held_mag(xr.range, xr.has_fixed, xr.fixed);
  if (pr.pow2 && pr.price > 0 && !(held / std::ldexp(1.0, pr.exp) + 0.5 <= word_max(bits)))
    wide = true;
  const bool drops = !pr.unbounded && !pr.zero && xr.seen && !px.unbounded && px.price > 0 && px.price < pr.price;
  const double mag = xr.range.mag();
  const bool exact = mag == 0 || (x->op == ir::Op::Const && std::fmod(x->value, pr.price) == 0);
  if (drops && !exact) {
    o.lost = o.bits;
    o.vanishes = mag < pr.price;
  }
  return o;
}

// Which expressions are held in a double word: a load of double-word cells; an arithmetic
// operation, a selection, a min or max (a saturation) or an assumption on a double-word
// operand; and a product, quotient, sum, negation, min or max whose result goes straight into
// a double word (stored into a double-word cell, or an operand of a double-word sum or
// negation): a product of two words is exact in the double word, so an accumulator keeps
// every bit of its terms, and a clamp stored into one keeps its operands' bits.
std::vector<char> wide_exprs(const ir::Module &m, const ranges::Result &r, const Plan &plan) {
  std::vector<char> w(m.expr_count(), 0);
  auto real = [](const ir::Expr *e) { return e && e->type == ir::Scalar::Real; };
  auto arith = [](const ir::Expr *e) {
    switch (e->op) {
    case ir::Op::Add: case ir::Op::Sub: case ir::Op::Neg: case ir::Op::Mul: case ir::Op::Div:
    case ir::Op::Min: case ir::Op::Max: return true;
    default: return false;
    }
  };
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    const ranges::ExprRange &er = r.exprs[i];
    if (e->op == ir::Op::Load && real(e) && er.seen && !er.keys.empty()) {
      bool all = true;
      for (int k : er.keys)
        all = all && plan.keys[k].wide;
      w[i] = all;
    }
    if (e->op == ir::Op::Call && real(e) && e->callee && e->callee->ret_annot.wide)
      w[i] = 1;
  }
  // statements storing into double-word cells
  std::map<int, const ir::Stmt *> by_id;
  ir::each_stmt(m, [&](const ir::Stmt *s) { by_id[s->id] = s; });
  for (const auto &[sk, hull] : r.stores) {
    (void)hull;
    const auto s = by_id.find(sk.first);
    if (s == by_id.end() || !plan.keys[sk.second].wide)
      continue;
    const ir::Expr *v = s->second->value;
    if (real(v) && arith(v))
      w[v->id] = 1;
  }
  for (const auto &f : m.functions) // a double-word result returned
    if (f->ret_annot.wide)
      ir::each_stmt(f->body, [&](const ir::Stmt *s) {
        if (s->kind == ir::Stmt::Return && real(s->value) && arith(s->value))
          w[s->value->id] = 1;
      });
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < m.expr_count(); ++i) {
      const ir::Expr *e = m.expr(i);
      if (!real(e))
        continue;
      bool now = w[i];
      switch (e->op) {
      case ir::Op::Add: case ir::Op::Sub: case ir::Op::Neg: case ir::Op::Fabs: case ir::Op::Mul: case ir::Op::Div:
      case ir::Op::Assume: case ir::Op::Min: case ir::Op::Max:
        for (const ir::Expr *a : e->args)
          now = now || (real(a) && w[a->id]);
        break;
      case ir::Op::Select:
        for (size_t k = 1; k < e->args.size(); ++k)
          now = now || (real(e->args[k]) && w[e->args[k]->id]);
        break;
      default: break;
      }
      if (now && (e->op == ir::Op::Add || e->op == ir::Op::Sub || e->op == ir::Op::Neg))
        for (const ir::Expr *a : e->args) // its terms formed in the double word
          if (real(a) && arith(a) && !w[a->id]) {
            w[a->id] = 1;
            changed = true;
          }
      if (now && !w[i]) {
        w[i] = 1;
        changed = true;
      }
    }
  }
  return w;
}

// The alignment plan of every operation (Scale.h, Form).
void align(const ir::Module &m, const ranges::Result &r, Plan &plan) {
  plan.align.assign(m.expr_count(), Align());
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    if (!r.exprs[i].seen)
      continue;
    const bool real = e->type == ir::Scalar::Real;
    const Price &p = plan.exprs[i];
    const int E = p.exp;
    Align &al = plan.align[i];
    auto own = [&](int side) {
      Operand o;
      o.exp = own_exp(plan, e->args[side], E);
      return o;
    };
    auto at_result = [&](int side) {
      Operand o;
      o.exp = E;
      o.bits = shift_bits(plan.exprs[e->args[side]->id].price, p.price);
      return o;
    };
    switch (e->op) {
    case ir::Op::Const:
      if (real) {
        al.form = Form::Constant;
        al.raw = quantise(e->value, p.price);
      }
      break;
    case ir::Op::Neg:
    case ir::Op::Fabs:
      if (real) {
        al.form = Form::Word;
        al.ops[0] = at_result(0);
      }
      break;
    case ir::Op::Select:
      if (real) { // the arms (args 1 and 2) at the result's price
        al.form = Form::Word;
        Operand a, b;
        a.exp = b.exp = E;
        al.ops[0] = a;
        al.ops[1] = b;
      }
      break;
    case ir::Op::Add:
    case ir::Op::Sub: {
      if (!real)
        break;
      bool wide = false;
          for (int side = 0; side < 2; ++side)
        al.ops[side] = addend(plan, r, e->args[side], p, p.wide ? kWideBits : plan.word_bits, wide);
      al.form = wide ? Form::Wide : Form::Word;
      for (int side = 0; side < 2; ++side)
        al.ops[side].exp = wide ? own_exp(plan, e->args[side], E) : E;
      break;
    }
    case ir::Op::Mul:
    case ir::Op::Div: {
      if (!real)
        break;
      al.ops[0] = own(0);
      al.ops[1] = own(1);
      const int ea = al.ops[0].exp, eb = al.ops[1].exp;
      const bool div = e->op == ir::Op::Div;
      al.form = div ? Form::Quotient : Form::Product;
      al.shift = div ? ea - eb - E : E - ea - eb;
      const double pa = plan.exprs[e->args[0]->id].price, pb = plan.exprs[e->args[1]->id].price;
      al.wide_bits = div ? shift_bits(p.price * pb, pa) : shift_bits(pa * pb, p.price);
      int k = 0;
      if (!div && ir::same_loaded_value(e->args[0], e->args[1])) {
        al.form = Form::Square;
        al.shift = E - 2 * ea;
        break;
      }
      for (int side = div ? 1 : 0; side < 2; ++side)
        if (pow2_const(plan, e->args[side], k)) {
          // fx_mul(a, 2^j, s) rounds a 2^j / 2^s, which is the other operand's raw word read
          // at 2^(e_other + k) and moved to the result's price (same value, same rounding,
          // same saturation), without the 64-bit product
          al.form = Form::Scaled;
          al.scaled_side = side;
          al.shift = div ? ea - k : al.ops[1 - side].exp + k;
          break;
        }
      break;
    }
    case ir::Op::Sin:
    case ir::Op::Cos:
    case ir::Op::Sqrt:
    case ir::Op::Asin:
    case ir::Op::Acos:
    case ir::Op::Exp:
    case ir::Op::Log:
    case ir::Op::ToInt:
    case ir::Op::Atan2:
    case ir::Op::Min:
    case ir::Op::Max:
      al.form = Form::OwnPrices;
      for (size_t side = 0; side < e->args.size(); ++side) {
        al.ops[side] = own(static_cast<int>(side));
        const ir::Expr *a = e->args[side];
        const bool wide_min_max = (e->op == ir::Op::Min || e->op == ir::Op::Max) && plan.exprs[e->id].wide;
        if (a->type == ir::Scalar::Real && plan.exprs[a->id].wide && !wide_min_max) {
          // these take one word: the double word narrowed once, to the finest price of one
          // word that holds it (a min or max held in a double word compares them as they are)
          const ranges::ExprRange &ar = r.exprs[a->id];
          const Price np = held_price(ar.range, held_mag(ar.range, ar.has_fixed, ar.fixed), plan.word_bits);
          if (!np.unbounded) {
            al.ops[side].exp = np.exp;
            al.ops[side].narrowed = true;
          }
        }
      }
      break;
    case ir::Op::Lt:
    case ir::Op::Le:
    case ir::Op::Gt:
    case ir::Op::Ge:
    case ir::Op::Eq:
    case ir::Op::Ne:
      if (e->args[0]->type == ir::Scalar::Real && e->args[1]->type == ir::Scalar::Real) {
        al.ops[0] = own(0);
        al.ops[1] = own(1);
        // the coarser one scaled to the finer price may not fit 64 bits
        al.form = std::abs(al.ops[0].exp - al.ops[1].exp) > 31 ? Form::CompareWide : Form::Compare;
        al.shift = std::min(al.ops[0].exp, al.ops[1].exp); // compare exactly at the finer price
      }
      break;
    case ir::Op::Assume: {
      // checked at the operand's own price, before it is brought to the assumed range's price
      const ir::Expr *x = e->args[0];
      al.check_exp = own_exp(plan, x, E);
      const Price &px = plan.exprs[x->id];
      std::tie(al.lo_raw, al.hi_raw) = raw_enclosing(e->lo, e->hi, std::ldexp(1.0, al.check_exp), px.wide);
      if (!px.wide && (x->op == ir::Op::Div || x->op == ir::Op::Mul) && x->type == ir::Scalar::Real && (px.pow2 || px.price == 0) &&
          !ir::same_loaded_value(x->args[0], x->args[1])) {
        // a product or quotient computed at the assumed range's price: assumed on the wide
        // value, then narrowed
        const int xa = own_exp(plan, x->args[0], E), xb = own_exp(plan, x->args[1], E);
        al.form = Form::AssumeWide;
        al.ops[0].exp = xa;
        al.ops[1].exp = xb;
        al.shift = x->op == ir::Op::Div ? xa - xb - px.exp : px.exp - xa - xb;
      } else {
        al.form = Form::Assume;
        al.ops[0] = own(0);
      }
      break;
    }
    default: break;
    }
  }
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

Ratio ratio(double from_price, double to_price) {
  const double x = from_price / to_price;
  int e = 0;
  std::frexp(x, &e);
  Ratio q;
  q.s = 30 - e; // m = x 2^s in [2^29, 2^30)
  q.m = std::llround(std::ldexp(x, q.s));
  return q;
}

double shift_bits(double from_price, double to_price) {
  return from_price > 0 && to_price > 0 ? std::log2(to_price / from_price) : 0.0;
}

long long quantise(double value, double price) { return std::llround(value / price); }

std::pair<long long, long long> raw_inside(double lo, double hi, double price, bool wide) {
  const double lim = wide ? std::ldexp(1.0, kWideBits - 1) - 1024 : 2147483647.0; // (a double below 2^62)
  return {static_cast<long long>(std::max(std::ceil(lo / price), wide ? -lim : -2147483648.0)),
          static_cast<long long>(std::min(std::floor(hi / price), lim))};
}

std::pair<long long, long long> raw_enclosing(double lo, double hi, double price, bool wide) {
  const double lim = wide ? std::ldexp(1.0, kWideBits - 1) - 1024 : 2147483647.0; // (a double below 2^62)
  return {std::llround(std::max(std::floor(lo / price), wide ? -lim : -2147483648.0)),
          std::llround(std::min(std::ceil(hi / price), lim))};
}

Plan choose(const ir::Module &m, const ranges::Result &r, DiagList &diags, int bits, const Locks *locks) {
  Plan plan;
  plan.word_bits = bits;
  plan.keys.resize(r.values.size());
  std::map<std::tuple<int, unsigned, unsigned, std::string>, int> unbounded; // per declaration
  const int narrow_bits = bits;
  for (size_t k = 0; k < r.values.size(); ++k) {
    const ranges::ValueRange &v = r.values[k];
    const bool wide = v.scalar == ir::Scalar::Real && v.annot && v.annot->wide;
    const int bits = wide ? kWideBits : narrow_bits; // the word this value is held in
    auto mark = [&](Price &p) {
      if (wide) {
        p.wide = true;
        p.word_bits = 64;
      }
    };
    if (!v.seen) {
      // A field no kernel touches keeps its annotation's price (the caller still converts
      // it through the header); it is no source of findings.
      if (v.scalar == ir::Scalar::Real && v.annot && v.annot->has_range) {
        const ranges::Interval ann(v.annot->lo, v.annot->hi);
        plan.keys[k] = v.annot->has_price ? dictated_price(v.annot->price, ann.mag(), bits)
                                          : held_price(ann, ann.mag(), bits);
        mark(plan.keys[k]);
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
      const int word_now = wide ? 64 : narrow_bits;
      if (locks && lock != locks->end() && lock->second.word_bits > 0 && lock->second.word_bits != word_now) {
        // FX_WIDE added or removed: the value's word, and with it its interface, moved
        Diag &d = diags.add(FindingId::LockMoved, v.decl_loc,
                            "'" + v.name + "' is locked as a " + std::to_string(lock->second.word_bits) +
                                "-bit value at " + price_str(dictated_price(lock->second.price, mag, bits)) +
                                " but is now held in " +
                                (wide ? "a double word (FX_WIDE)" : "one " + std::to_string(narrow_bits) + "-bit word") +
                                ": its word and price move with its declaration (an interface where it is one), now " + price_str(p));
        d.fix = "accept the new price (analyze --baseline FILE --accept, and lock that)";
      } else if (locks && lock != locks->end() && !p.unbounded && lock->second.price != p.price) {
        Price l = dictated_price(lock->second.price, mag, bits);
        l.dictated = false;
        if (l.pow2 && l.exp >= kMinExp && l.exp <= kMaxExp && l.raw_max + 0.5 <= word_max(bits)) {
          p = l;
        } else {
          Diag &d = diags.add(FindingId::LockMoved, v.decl_loc,
                              "the price of '" + v.name + "' must move from its locked " + price_str(l) + " to " +
                                  price_str(p) + ": its range " + v.range.str() + held_note(v) + " does not fit a " +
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
    mark(p);
    plan.keys[k] = p;
  }
  // a helper's reference parameter is read by one emitted function for every call: the cells
  // bound to one of its elements share the coarsest price among them
  unify_bound(m, r, plan, locks, diags);
  const std::vector<char> wide_expr = wide_exprs(m, r, plan);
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
  // The value of an assignment holds only what it stores (ranges::analyze narrows its exact
  // range to it); its fixed-point hull, from the roundoff pass's own interpretation, is
  // narrowed the same way, widened by its error bound.
  const std::map<int, ranges::Stored> stored = ranges::stored_by_value(m, r);
  for (int i = 0; i < m.expr_count(); ++i) {
    const ir::Expr *e = m.expr(i);
    ranges::ExprRange er = r.exprs[i];
    if (!er.seen || e->type != ir::Scalar::Real)
      continue;
    if (assumed.count(i) && e->op != ir::Op::Load) {
      er.range = ranges::meet(er.range, assumed[i]);
      er.fixed = ranges::meet(er.fixed, assumed[i]); // the checked build tests the fixed value
    }
    if (auto st = stored.find(i); st != stored.end() && e->op != ir::Op::Load && er.has_fixed &&
                                  std::isfinite(er.err) && st->second.hull.bounded() && er.fixed.bounded()) {
      // the fixed value may stand its error bound past the exact values
      const ranges::Interval exact = ranges::hull(er.range, st->second.hull);
      er.fixed = ranges::meet(er.fixed, ranges::Interval(exact.lo - er.err, exact.hi + er.err));
    }
    Price p;
    bool dict = e->op == ir::Op::Load && !er.keys.empty();
    for (int k : er.keys)
      dict = dict && plan.keys[k].dictated && plan.keys[k].price == plan.keys[er.keys[0]].price;
    // A load takes its cell's price when that is a power of two; a dictated price that is
    // not is converted once, at the load, to the finest power of two holding the value, so
    // that every operation works on powers of two (and the conversion is counted once).
    const bool wide = wide_expr[i];
    if ((dict || (e->op == ir::Op::Load && er.keys.size() == 1)) && plan.keys[er.keys[0]].pow2)
      p = plan.keys[er.keys[0]];
    else
      p = held_price(er.range, held_mag(er.range, er.has_fixed, er.fixed), wide ? kWideBits : bits);
    p.wide = wide;
    p.word_bits = wide ? 64 : bits;
    if (e->op == ir::Op::Mul || e->op == ir::Op::Div)
      p.word_bits = wide ? 128 : 2 * bits; // formed in the wide intermediate, then rounded to `price`
    plan.exprs[i] = p;
    if (p.unbounded) {
      bool root_cause = true;
      for (const ir::Expr *a : e->args)
        root_cause = root_cause && r.exprs[a->id].range.bounded();
      // A division by a range containing zero is already an fx-domain finding.
      const bool domain = e->op == ir::Op::Div && r.exprs[e->args[1]->id].range.contains_zero();
      if (e->op == ir::Op::Const && !std::isfinite(e->value))
        diags.add(FindingId::Overflow, e->loc,
                  std::string("the constant ") + (std::isnan(e->value) ? "NaN" : e->value > 0 ? "+infinity" : "-infinity") +
                      " has no finite value: no price holds it");
      else if (root_cause && !domain && e->op != ir::Op::Load && e->op != ir::Op::Call) {
        // the operation as a reader names it (the IR's op names are internal: 'mul', 'const')
        const std::string what = e->op == ir::Op::Const ? "the constant " + ir::shortest(e->value)
                                 : e->op == ir::Op::Add  ? "the sum"
                                 : e->op == ir::Op::Sub  ? "the difference"
                                 : e->op == ir::Op::Mul  ? "the product"
                                 : e->op == ir::Op::Div  ? "the quotient"
                                 : e->op == ir::Op::Neg  ? "the negation"
                                 : std::string("the result of '") + ir::op_name(e->op) + "'";
        diags.add(FindingId::Overflow, e->loc,
                  what + " has " + (p.too_large ? "a range beyond the magnitudes fxscale prices" : "no finite range") +
                      ": no price is safe");
      }
    }
  }
  align(m, r, plan);
  return plan;
}

Pricing to_pricing(const Plan &plan, Rounding rounding) {
  Pricing p;
  p.rounding = rounding;
  for (const Price &k : plan.keys)
    p.key_price.push_back(k.price);
  for (const Price &e : plan.exprs)
    p.expr_price.push_back(e.price);
  auto bits = [&](const Price &x) { return x.price > 0 ? (x.wide ? kWideBits : plan.word_bits) - 1 : 0; };
  for (const Price &k : plan.keys)
    p.key_bits.push_back(bits(k));
  for (const Price &e : plan.exprs)
    p.expr_bits.push_back(bits(e));
  for (const Align &a : plan.align) {
    p.formed_price.push_back(a.form == Form::Scaled ? std::ldexp(1.0, a.shift) : 0.0);
    p.narrow_read.push_back({a.ops[0].narrowed ? std::ldexp(1.0, a.ops[0].exp) : 0.0,
                             a.ops[1].narrowed ? std::ldexp(1.0, a.ops[1].exp) : 0.0});
  }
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

bool same_forms(const Plan &a, const Plan &b) {
  if (a.align.size() != b.align.size())
    return false;
  for (size_t i = 0; i < a.align.size(); ++i)
    if (a.align[i].form != b.align[i].form)
      return false;
  return true;
}
} // namespace fx::scale
