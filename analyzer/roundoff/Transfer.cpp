// Transfer.cpp: the error transfer of every operation (see Transfer.h).
#include "roundoff/Transfer.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace fx::roundoff {

using ranges::AVal;
using ranges::down;
using ranges::up;

namespace {
// x·y of two error bounds or magnitudes, 0 when either is 0 (an exact operand times an
// unbounded error is exact: inf · 0 would be NaN, and a NaN bound compares as no error)
double mul0(double x, double y) { return x == 0 || y == 0 ? 0.0 : x * y; }
bool pow2(double x) {
  int ex = 0;
  return x > 0 && std::frexp(x, &ex) == 0.5;
}
// Every value in x rounded (monotonically, either way) to a multiple of p: between the
// multiples just outside x.
Interval rounded(const Interval &x, double p) {
  if (p <= 0 || !x.bounded())
    return x;
  if (pow2(p))
    return Interval(std::floor(x.lo / p) * p, std::ceil(x.hi / p) * p);
  return Interval(down(std::floor(down(x.lo / p)) * p), up(std::ceil(up(x.hi / p)) * p));
}
// The multiples of p inside x (a fixed-point value held at price p is one of them).
Interval on_grid(const Interval &x, double p) {
  if (p <= 0 || !x.bounded() || !pow2(p))
    return x;
  const Interval g(std::ceil(x.lo / p) * p, std::floor(x.hi / p) * p);
  return g.lo <= g.hi ? g : x;
}
// A constant held at price p (0: unpriced): its nearest grid point, the error of that.
void at_point(AVal &a, double value, double p) {
  const double q = p > 0 ? std::nearbyint(value / p) * p : value;
  a.err = std::fabs(value - q);
  a.price = p;
  a.fx = Interval::point(q);
  a.has_fx = true;
}
// The hull of the fixed-point values a cell or an expression holds, v's taken in.
void hull_in(Interval &fixed, bool &has, const AVal &v) {
  fixed = has ? hull(fixed, v.fixed()) : v.fixed();
  has = true;
}
// x is one multiple of the power of two p: a value held at a finer price moves to p exactly.
bool on_grid_point(const Interval &x, double p) {
  return p > 0 && pow2(p) && x.lo == x.hi && std::isfinite(x.lo) && std::floor(x.lo / p) * p == x.lo;
}
// The grid points of price p that enclose x (x itself off a power-of-two grid).
Interval grid_hull(const Interval &x, double p) {
  if (p <= 0 || !x.bounded() || !pow2(p))
    return x;
  return Interval(std::floor(x.lo / p) * p, std::ceil(x.hi / p) * p);
}
} // namespace

// ---- prices, roundings and rescales ----

double Transfer::price_of(const ir::Expr *e) const {
  return e->id < static_cast<int>(p_.expr_price.size()) ? p_.expr_price[e->id] : 0.0;
}

double Transfer::formed_price(const ir::Expr *e) const {
  return e->id < static_cast<int>(p_.formed_price.size()) ? p_.formed_price[e->id] : 0.0;
}

double Transfer::requant(double from, double to) const {
  if (to <= 0)
    return 0;
  int ex = 0;
  const bool pow2_ratio = from > 0 && std::frexp(from / to, &ex) == 0.5;
  if (pow2_ratio && from >= to)
    return 0; // exact: from = to * 2^k, a left shift
  // (a ratio that is not a power of two also goes through a constant: const_err below)
  return p_.rounding == scale::Rounding::Nearest ? 0.5 * to : to;
}

// A conversion by a ratio that is not a power of two multiplies by a 32-bit constant
// m 2^-s with m in [2^29, 2^30] rounded to an integer: its relative error is at most
// 0.5 / 2^29 = 2^-30, so a value of magnitude `mag` moves by up to mag 2^-30 (up to two LSB
// of the target price near the top of its word, not half an LSB).
double Transfer::const_err(double from, double to, double mag) const {
  if (to <= 0 || from <= 0 || pow2(from / to))
    return 0;
  return std::isfinite(mag) ? up(mag * std::ldexp(1.0, -30) * (1 + 1e-9)) : INFINITY;
}

// The runtime's stated error: trig_err_lsb LSBs of the result, and for sin/cos at least that
// many LSBs of 2^-30 (their core works at 2^-31, fx_runtime.h).
double Transfer::runtime_err(const ir::Expr *e, double p) const {
  const bool trig = e->op == ir::Op::Sin || e->op == ir::Op::Cos;
  return p_.trig_err_lsb * (trig ? std::max(p, std::ldexp(1.0, -30)) : p);
}

Interval Transfer::convert(const Interval &x, double from, double to) const {
  if (to <= 0)
    return x;
  if (from > 0 && pow2(from / to) && from >= to)
    return x; // an exact left shift
  // Through a 32-bit constant multiplier when the ratio is not a power of two: the
  // constant's own error (const_err).
  return rounded(widen(x, const_err(from, to, x.mag())), to);
}

void Transfer::settle(AVal &r, const Interval &computed) const {
  if (std::isnan(r.err)) // no transfer should give one; if it did, it is no bound, never 0
    r.err = INFINITY;
  const Interval R = r.range();
  Interval F = meet(widen(R, r.err), computed);
  F = on_grid(F, r.price);
  if (F.bounded() && R.bounded()) { // both the fixed and the exact value are known to lie in ranges
    // (a difference of two doubles is 0 only when they are equal: then so are both values)
    const double cap = std::max(F.hi - R.lo, R.hi - F.lo);
    r.err = std::min(r.err, cap > 0 ? up(cap) : 0.0);
  }
  r.fx = F;
  r.has_fx = true;
}

void Transfer::to_price(AVal &v, double p) const {
  if (p <= 0)
    return;
  if (v.price <= 0) { // a value just computed at p
    v.price = p;
    if (!v.has_fx) {
      settle(v, Interval::top());
      seal(v);
    }
    return;
  }
  if (v.price == p)
    return;
  const Interval F = convert(v.fixed(), v.price, p);
  const double shift = requant(v.price, p), constant = const_err(v.price, p, v.fixed().mag());
  const double rescale = shift + constant;
  if (rescale == 0) { // an exact shift to a finer price: the same value, its error and form
    v.price = p;
    settle(v, F);
    return;
  }
  Form f = form_of(v) + directed(shift) + rounding(constant);
  v.err += rescale;
  take(v, std::move(f));
  v.price = p;
  settle(v, F);
  seal(v);
}

// ---- Taylor forms ----

Form Transfer::rounding(double bound) const { return taylor_ ? Form::fresh(next_symbol_++, bound) : Form(); }

// The runtime's shifts, products, quotients and rescales round as the target does
// (fx_runtime.h): truncating, to the grid point below (fixed − exact in (−LSB, 0]), a
// one-sided symbol; to nearest, either way. Input quantisation, constants and the runtime's
// stated errors stay two-sided: their direction is not the runtime's to fix (exec quantises
// inputs to nearest, verify and the emitted NAME_to_raw as the target rounds).
Form Transfer::directed(double bound) const {
  if (p_.rounding != scale::Rounding::Truncate || !one_sided_)
    return rounding(bound);
  return taylor_ ? Form::floor(next_symbol_++, bound) : Form();
}

Form Transfer::form_of(const AVal &a) const {
  if (!taylor_)
    return {};
  if (a.form && a.err == a.form_err)
    return *a.form;
  return rounding(a.err); // no form, or one the walk's own changes left behind
}

void Transfer::take(AVal &r, Form f) const {
  r.taylor = false;
  if (!taylor_) {
    r.form.reset();
    return;
  }
  const double b = f.bound();
  if (b < r.err || (taylor_only_ && std::isfinite(b))) {
    r.err = b;
    r.taylor = true;
  }
  r.form = std::make_shared<const Form>(std::move(f));
}

void Transfer::seal(AVal &r) const { r.form_err = r.err; }

void Transfer::own_symbol(AVal &a) const {
  take(a, rounding(a.err));
  seal(a);
}

// ---- memory ----

void Transfer::entry(AVal &a, int key, const Interval &iv) const {
  // an input that can only be one point of the price's grid (FX_RANGE(0, 0)) is held exactly
  a.err = on_grid_point(iv, p_.key_price[key]) ? 0.0 : requant(0, p_.key_price[key]);
  a.price = p_.key_price[key];
  a.fx = convert(iv, 0, a.price);
  a.has_fx = true;
  own_symbol(a);
}

void Transfer::table(AVal &a, int key, double value) const {
  at_point(a, value, p_.key_price[key]);
  own_symbol(a);
}

Interval Transfer::index_cells(const AVal &index) const {
  return index.err > 0 ? widen(index.range(), index.err) : index.range();
}

void Transfer::store(AVal &v, int key) const { to_price(v, p_.key_price[key]); }

void Transfer::clamped(AVal &c, const AVal &v, const Interval &clamped) const {
  c.err = v.err;
  take(c, form_of(v));
  c.price = v.price;
  c.fx = meet(v.fixed(), widen(clamped, v.err));
  c.has_fx = true;
  seal(c);
}

void Transfer::join(AVal &j, const AVal &a, const AVal &b) const {
  j.err = std::max(a.err, b.err);
  take(j, Form::either(form_of(a), form_of(b)));
  j.price = a.price == b.price ? a.price : 0;
  j.fx = hull(a.fixed(), b.fixed());
  j.has_fx = true;
  seal(j);
}

double Transfer::flip_spread(const AVal &a, const AVal &b) const {
  const Interval h = hull(hull(a.fixed(), b.fixed()), hull(a.range(), b.range()));
  return h.bounded() ? up(h.hi - h.lo) : INFINITY;
}

void Transfer::note(ranges::ValueRange &vr, const AVal &v) const {
  if (v.err >= vr.err)
    vr.taylor = v.taylor;
  vr.err = std::max(vr.err, v.err);
  if (vr.scalar == ir::Scalar::Real)
    hull_in(vr.fixed, vr.has_fixed, v);
}

void Transfer::note(ranges::ExprRange &r, const ir::Expr *e, const AVal &v) const {
  if (e->type == ir::Scalar::Real)
    hull_in(r.fixed, r.has_fixed, v);
}

// ---- expressions ----

void Transfer::at_price(const ir::Expr *e, AVal &v) const {
  if (e->type == ir::Scalar::Real)
    to_price(v, price_of(e));
}

void Transfer::constant(const ir::Expr *e, AVal &a) const {
  if (price_of(e) > 0) {
    at_point(a, e->value, price_of(e));
    own_symbol(a);
  }
}

bool Transfer::flips(const ir::Expr *cmp, const AVal &a, const AVal &b) const {
  if (cmp->args[0]->type == ir::Scalar::Bool || !(a.err > 0 || b.err > 0))
    return false;
  Interval d = a.range() - b.range();
  if (a.has_af && b.has_af && a.af.bounded() && b.af.bounded())
    d = meet(d, (a.af - b.af).range());
  const double tol = up(a.err + b.err);
  return !(d.lo > tol || d.hi < -tol);
}

void Transfer::assume(const ir::Expr *e, const AVal &a, AVal &c) const {
  // The checked build tests the fixed value against the grid points of its price that
  // enclose [lo, hi]: a bound off the grid lets the fixed value round to the point beyond
  // it, where the exact value never goes (emit/EmitCode.cpp, Op::Assume).
  c.err = a.err;
  take(c, form_of(a));
  c.price = a.price;
  settle(c, meet(a.fixed(), grid_hull(Interval(e->lo, e->hi), a.price)));
  seal(c);
}

std::string Transfer::op(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const {
  using Fn = std::string (Transfer::*)(const ir::Expr *, const AVal &, const AVal *, AVal &) const;
  static const Fn table[] = {
#define FX_OP(E, name, arity, kind, source, runtime) &Transfer::op_##E,
#include "ir/Ops.def"
  };
  const size_t id = static_cast<size_t>(e->id);
  const AVal *oa = &a, *ob = b;
  AVal na, nb;
  if (id < p_.narrow_read.size() && (p_.narrow_read[id][0] > 0 || p_.narrow_read[id][1] > 0)) {
    // a double word read as one word: that rounding first (Pricing::narrow_read)
    na = a;
    to_price(na, p_.narrow_read[id][0]);
    oa = &na;
    if (b) {
      nb = *b;
      to_price(nb, p_.narrow_read[id][1]);
      ob = &nb;
    }
  }
  std::string msg = (this->*table[static_cast<int>(e->op)])(e, *oa, ob, r);
  seal(r);
  return msg;
}

std::string Transfer::none(const ir::Expr *, const AVal &, const AVal *, AVal &) const { return {}; }

// Operations whose error part the walk asks for through their own hooks (constant, at_price,
// flips, join, assume) or that carry none of their own (logic, calls: their parts are the
// values they pass on).
std::string Transfer::op_Const(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Load(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Lt(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Le(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Gt(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Ge(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Eq(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Ne(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_And(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Or(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Not(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Call(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Assume(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }
std::string Transfer::op_Select(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return none(e, a, b, r); }

std::string Transfer::op_Neg(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return arith(e, a, b, r); }
std::string Transfer::op_Add(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return arith(e, a, b, r); }
std::string Transfer::op_Sub(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return arith(e, a, b, r); }
std::string Transfer::op_Mul(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return arith(e, a, b, r); }
std::string Transfer::op_Div(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const { return arith(e, a, b, r); }

std::string Transfer::arith(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const {
  const Interval ra = a.range(), rb = b ? b->range() : Interval();
  const double eb = b ? b->err : 0;
  if (e->type == ir::Scalar::Int && (a.err > 0 || eb > 0)) {
    // integers are exact in the word, but one made from a rounded real carries its error
    switch (e->op) {
    case ir::Op::Neg: r.err = a.err; break;
    case ir::Op::Add:
    case ir::Op::Sub: r.err = up(a.err + eb); break;
    case ir::Op::Mul: r.err = up(mul0(ra.mag(), eb) + mul0(rb.mag(), a.err) + mul0(a.err, eb)); break;
    default: {
      // a truncating quotient: with an exact divisor b, |ã/b − a/b| <= ea / min|b|, and
      // |trunc(x̃) − trunc(x)| <= floor(|x̃ − x|) + 1; 0 where every dividend the fixed and the
      // exact code can see gives one quotient. An inexact divisor: the fixed quotient lies in
      // trunc of the fixed operands' quotient hull (trunc is monotone), the exact one in the
      // result's range, so the error is at most their spread; none where the fixed divisor may
      // be 0.
      const Interval w = widen(ra, a.err) / rb;
      if (eb > 0) {
        const Interval fb = widen(rb, eb), q = widen(ra, a.err) / fb, R = r.range();
        const double cap =
            fb.contains_zero() || !q.bounded() || !R.bounded()
                ? INFINITY
                : std::max(std::trunc(q.hi) - R.lo, R.hi - std::trunc(q.lo));
        r.err = cap > 0 ? up(cap) : 0.0;
      } else if (!w.bounded() || rb.contains_zero())
        r.err = INFINITY;
      else if (std::trunc(w.lo) != std::trunc(w.hi))
        r.err = std::floor(up(a.err / rb.mig())) + 1;
      else
        r.err = 0;
      break;
    }
    }
  }
  if (e->type != ir::Scalar::Real)
    return {};
  const double p = price_of(e), pa = price_of(e->args[0]), pb = b ? price_of(e->args[1]) : 0;
  const Interval fa = a.fixed(), fb = b ? b->fixed() : Interval();
  Interval computed; // the fixed-point result from the fixed-point operands
  switch (e->op) {
  case ir::Op::Neg:
    r.err = a.err;
    take(r, -form_of(a));
    computed = -fa;
    break;
  case ir::Op::Add:
  case ir::Op::Sub: {
    // an operand that is one point of the result's grid (a constant such as the 1 of z + 1)
    // is rescaled exactly
    const double qa = on_grid_point(fa, p) ? 0 : requant(pa, p), qb = on_grid_point(fb, p) ? 0 : requant(pb, p);
    r.err = a.err + eb + qa + qb;
    // Each operand is rescaled before the sum, so a subtrahend's rounding enters negated: a
    // floor of b makes b̃ smaller and a − b̃ larger. (The form also counts a rescale's
    // constant, which the plan's power-of-two ratios avoid.)
    const Form ta = form_of(a) + directed(qa), tb = form_of(*b) + directed(qb);
    const Form constants = rounding(const_err(pa, p, fa.mag()) + const_err(pb, p, fb.mag()));
    take(r, (e->op == ir::Op::Add ? ta + tb : ta - tb) + constants);
    const Interval ca = convert(fa, pa, p), cb = convert(fb, pb, p);
    computed = e->op == ir::Op::Add ? ca + cb : ca - cb;
    break;
  }
  case ir::Op::Mul: {
    // formed at pa·pb, or where the plan shifts by a power of two, at its exponent (exact
    // when that is no finer than the result's price)
    const double formed = formed_price(e) > 0 ? formed_price(e) : pa * pb;
    r.err = mul0(ra.mag(), eb) + mul0(rb.mag(), a.err) + mul0(a.err, eb) + requant(formed, p);
    // x·x: one fixed-point value in both factors (one exact value is not enough: a copy
    // rounded to another price, t = x; x * t, has its own fixed value and error)
    const bool square = a.vid == b->vid && a.price == b->price && a.err == eb && a.form == b->form;
    const Form fa_form = form_of(a), fb_form = square ? fa_form : form_of(*b);
    take(r, Form::product(fa_form, ra, a.err, fb_form, rb, eb) + directed(requant(formed, p)));
    computed = convert(square ? sqr(fa) : fa * fb, formed, p);
    break;
  }
  default: {
    // ã/b̃ − a/b = (ã − a)/b̃ + (a/b)(b − b̃)/b̃, and |b̃| is at least the fixed divisor's mig.
    const double den = fb.mig(), formed = formed_price(e);
    r.err = den > 0 ? (a.err + r.range().mag() * eb) / den + requant(formed, p) : INFINITY;
    if (den > 0)
      take(r, Form::quotient(form_of(a), a.err, form_of(*b), eb, r.range(), rb, fb) + directed(requant(formed, p)));
    computed = fb.contains_zero() ? Interval::top() : convert(fa / fb, formed, p);
  }
  }
  r.price = p;
  settle(r, computed);
  return {};
}

std::string Transfer::op_ToReal(const ir::Expr *e, const AVal &a, const AVal *, AVal &r) const {
  // the integer's own error (a truncation that rounding moved), then its conversion
  r.err = a.err + requant(1.0, price_of(e));
  take(r, rounding(r.err)); // an integer's error has no form: one symbol
  r.price = price_of(e);
  settle(r, convert(widen(a.range(), a.err), 1.0, r.price));
  return {};
}

std::string Transfer::op_ToInt(const ir::Expr *, const AVal &a, const AVal *, AVal &r) const {
  if (a.err > 0) {
    // |trunc(x̃) − trunc(x)| <= floor(|x̃ − x|) + 1, and 0 where every value the fixed and
    // the exact operand can take truncates to one integer
    const Interval w = widen(hull(a.range(), a.fixed()), a.err);
    if (!w.bounded())
      r.err = INFINITY;
    else if (std::trunc(w.lo) != std::trunc(w.hi))
      r.err = std::floor(a.err) + 1;
  }
  return {};
}

std::string Transfer::op_Sin(const ir::Expr *e, const AVal &a, const AVal *, AVal &r) const {
  const double p = price_of(e), rt = runtime_err(e, p);
  r.err = a.err + rt; // Lipschitz 1
  // slope cos a (sin) or -sin a (cos); |f''| <= 1
  take(r, form_of(a).through(e->op == ir::Op::Sin ? cos(a.range()) : -sin(a.range()), 1.0, a.err) + rounding(rt));
  r.price = p;
  settle(r, rounded(widen(e->op == ir::Op::Sin ? sin(a.fixed()) : cos(a.fixed()), rt), p));
  return {};
}

std::string Transfer::op_Cos(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const {
  return op_Sin(e, a, b, r); // the same slope, shifted
}

std::string Transfer::op_Asin(const ir::Expr *e, const AVal &a, const AVal *, AVal &r) const {
  // The runtime: within 2^-28 rad before its one rounding (fx_runtime.h), counted here as
  // trig_err_lsb LSBs of the result plus 2^-28. Propagated: |f(x~) - f(x)| <= L |x~ - x|
  // with L = 1 / sqrt(1 - m^2) (m the largest |x| either can take), and never more than
  // the modulus of continuity acos(1 - d) (the steepest place is at +-1).
  const double p = price_of(e);
  const double rt_inv = p_.trig_err_lsb * p + std::ldexp(1.0, -28);
  const Interval fa = a.fixed();
  const double m = std::min(1.0, widen(a.range(), a.err).mag());
  const double lip = m < 1 ? a.err / std::sqrt((1 - m) * (1 + m)) : INFINITY;
  const double cont = std::acos(std::max(-1.0, 1.0 - a.err));
  r.err = up(std::min(lip, cont) * (1 + 1e-12) + rt_inv);
  if (m < 1) {
    // slope ±1/sqrt(1 - a²) on the exact range; |f''| = |x| / (1 - x²)^(3/2) <= m / (1 - m²)^(3/2)
    const Interval ra = a.range(), one = Interval::point(1);
    Interval slope = one / sqrt(one - sqr(ra));
    if (e->op == ir::Op::Acos)
      slope = -slope;
    const double curv = up(m / std::pow((1 - m) * (1 + m), 1.5) * (1 + 1e-12));
    take(r, form_of(a).through(slope, curv, a.err) + rounding(rt_inv));
  }
  r.price = p;
  settle(r, rounded(widen(e->op == ir::Op::Asin ? asin(fa) : acos(fa), rt_inv), p));
  return {};
}

std::string Transfer::op_Acos(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const {
  return op_Asin(e, a, b, r); // the same slope, mirrored
}

std::string Transfer::op_Exp(const ir::Expr *e, const AVal &a, const AVal *, AVal &r) const {
  // The runtime: within 2^-46 relative before its one rounding. Propagated: the slope
  // e^x at the largest argument either can take.
  const double p = price_of(e);
  const Interval fa = a.fixed();
  const double top = std::exp(std::max(widen(a.range(), a.err).hi, fa.hi)) * (1 + 1e-15);
  const double rt_e = p_.trig_err_lsb * p + top * std::ldexp(1.0, -46);
  r.err = up(top * a.err * (1 + 1e-12) + rt_e);
  take(r, form_of(a).through(exp(a.range()), top, a.err) + rounding(rt_e)); // f'' = e^x <= top
  r.price = p;
  settle(r, meet(rounded(widen(exp(fa), rt_e), p), Interval(0, INFINITY)));
  return {};
}

std::string Transfer::op_Log(const ir::Expr *e, const AVal &a, const AVal *, AVal &r) const {
  // The runtime: within 2^-50 before its one rounding. Propagated: the slope 1/x at the
  // smallest argument either can take; a fixed argument that can reach 0 is a domain error.
  const Interval ra = a.range();
  const double p = price_of(e);
  const Interval fa = a.fixed();
  const double bottom = std::min(widen(ra, a.err).lo, fa.lo);
  std::string domain;
  if (ra.lo > 0 && !(bottom > 0))
    domain = "log of an argument whose fixed-point value can reach zero (range " + ra.str() +
             ", its fixed-point values " + fa.str() + "): bound it further from 0";
  const double rt_l = p_.trig_err_lsb * p + std::ldexp(1.0, -50);
  r.err = bottom > 0 ? up(a.err / bottom * (1 + 1e-12) + rt_l) : INFINITY;
  if (bottom > 0 && ra.lo > 0) // slope 1/a; |f''| = 1/x² <= 1/bottom²
    take(r, form_of(a).through(Interval::point(1) / ra, up(1 / down(bottom * bottom)), a.err) + rounding(rt_l));
  r.price = p;
  settle(r, rounded(widen(log(meet(fa, Interval(std::max(bottom, 1e-300), INFINITY))), rt_l), p));
  return domain;
}

std::string Transfer::op_Atan2(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const {
  // atan2(y = a, x = b). The runtime: within 2^-52 rad before its one rounding. Propagated:
  // the gradient of atan2 has length 1 / r, so |d angle| <= (e_y + e_x) / r_min over the box
  // the exact and fixed operands span; a box touching the origin or the cut along the
  // negative x axis can flip the angle by 2 pi.
  const double p = price_of(e);
  const double rt_a = p_.trig_err_lsb * p + std::ldexp(1.0, -52);
  const Interval wy = hull(widen(a.range(), a.err), a.fixed()), wx = hull(widen(b->range(), b->err), b->fixed());
  const bool cut = wx.lo < 0 && wy.lo <= 0 && wy.hi >= 0;
  const double dy = wy.lo > 0 ? wy.lo : wy.hi < 0 ? -wy.hi : 0, dx = wx.lo > 0 ? wx.lo : wx.hi < 0 ? -wx.hi : 0;
  const double rmin = std::sqrt(dx * dx + dy * dy) * (1 - 1e-12);
  const double prop = cut || rmin == 0 ? 2 * M_PI : std::min(2 * M_PI, (a.err + b->err) / rmin);
  r.err = up(prop * (1 + 1e-12) + rt_a);
  take(r, rounding(r.err)); // no form of its own: one symbol
  r.price = p;
  settle(r, rounded(widen(atan2(a.fixed(), b->fixed()), rt_a), p));
  return {};
}

std::string Transfer::op_Sqrt(const ir::Expr *e, const AVal &a, const AVal *, AVal &r) const {
  // |√x̃ − √x| = |x̃ − x| / (√x̃ + √x) ≤ min(√|x̃ − x|, |x̃ − x| / (√min x̃ + √min x)).
  const double p = price_of(e), rt = runtime_err(e, p);
  const Interval fa = a.fixed();
  const double den = std::sqrt(std::max(0.0, a.range().lo)) + std::sqrt(std::max(0.0, fa.lo));
  r.err = std::min(std::sqrt(a.err), den > 0 ? a.err / den : INFINITY) + rt;
  const double low = std::min(widen(a.range(), a.err).lo, fa.lo);
  if (low > 0 && a.range().lo > 0) // slope 1/(2 sqrt a); |f''| = x^(-3/2) / 4 <= low^(-3/2) / 4
    take(r, form_of(a).through(Interval::point(0.5) / sqrt(a.range()), up(0.25 / down(std::pow(low, 1.5))), a.err) +
                rounding(rt));
  else
    take(r, rounding(r.err));
  r.price = p;
  // The runtime's integer square root is never negative.
  settle(r, meet(rounded(widen(sqrt(fa), rt), p), Interval(0, INFINITY)));
  return {};
}

std::string Transfer::op_Fabs(const ir::Expr *, const AVal &a, const AVal *, AVal &r) const {
  // exact: the fixed value's magnitude (a negative range: its negation)
  const bool negative = a.range().hi <= 0 && a.fixed().hi <= 0; // exact and fixed values
  r.fx = negative ? -a.fixed() : fabs(a.fixed());
  r.err = a.err;
  // |ã| − |a| = s ẽa for some s in [-1, 1]; −ẽa where both values are at most 0
  take(r, negative ? -form_of(a) : form_of(a).times(Interval(-1, 1)));
  r.price = a.price;
  r.has_fx = true;
  return {};
}

std::string Transfer::op_Min(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const {
  // the winner is brought from its own price to the result's (fx_min_at): one rounding
  const double p = price_of(e);
  r.err = std::max(up(a.err + requant(a.price, p)), up(b->err + requant(b->price, p)));
  // min(x̃, ỹ) − min(x, y) lies between the two errors: a convex combination of them
  take(r, Form::either(form_of(a) + directed(requant(a.price, p)), form_of(*b) + directed(requant(b->price, p))));
  // each operand at the result's price, then the smaller (larger)
  const Interval ca = convert(a.fixed(), a.price, p), cb = convert(b->fixed(), b->price, p);
  r.price = p;
  settle(r, e->op == ir::Op::Min ? min(ca, cb) : max(ca, cb));
  return {};
}

std::string Transfer::op_Max(const ir::Expr *e, const AVal &a, const AVal *b, AVal &r) const {
  return op_Min(e, a, b, r);
}

} // namespace fx::roundoff
