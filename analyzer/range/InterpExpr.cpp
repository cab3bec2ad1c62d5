// InterpExpr.cpp: expressions of the abstract interpreter: ranges, affine forms, symbolic
// nodes, and (roundoff pass) error bounds.
//
// Error bounds (roundoff pass, prices given): err bounds |fixed − exact real| where the
// fixed value is computed with every operation's result at its price and the target's
// rounding (nearest: half an LSB per rounding; truncation: one LSB). With operands
// a ± ea, b ± eb and result price p:
//   a ± b   ea + eb + requant(pa → p) + requant(pb → p)
//   a · b   |a| eb + |b| ea + ea eb + requant(pa·pb → p)     (64-bit product, then shift)
//   a / b   (ea + |a/b| eb) / min|b̃| + round(p)            (pre-shifted 64-bit dividend)
//   sqrt a  min(√ea, ea/(√min a + √min ã)) + runtime error
//   sin, cos  ea + runtime error                            (Lipschitz 1)
// requant(q → p) is 0 when p divides q by a power of two (an exact left shift), else one
// rounding at p; a ratio q/p that is not a power of two also goes through a 32-bit
// constant, whose error const_err adds (|x| 2^-30). The runtime error of sqrt/sin/cos is Pricing::trig_err_lsb LSBs of p.
// The same pass bounds the fixed-point values ã themselves (AVal::fx): the operation on the
// operands' fixed values, rounded to the grid of p (any monotone rounding stays between the
// grid points around the exact result), met with range ± err and snapped to the grid. That
// is the range the word must hold (scale), the divisor's min|b̃| above, and a cap on err:
// |ã − a| ≤ max(ã_hi − a_lo, a_hi − ã_lo).
#include "range/Interp.h"

#include <cmath>

namespace fx::ranges {

double Interp::price_of(const ir::Expr *e) const {
  return pricing_ && e->id < static_cast<int>(pricing_->expr_price.size()) ? pricing_->expr_price[e->id] : 0.0;
}

double Interp::formed_price(const ir::Expr *e) const {
  return pricing_ && e->id < static_cast<int>(pricing_->formed_price.size()) ? pricing_->formed_price[e->id] : 0.0;
}

double Interp::requant(double from, double to) const {
  if (!pricing_ || to <= 0)
    return 0;
  int ex = 0;
  const bool pow2_ratio = from > 0 && std::frexp(from / to, &ex) == 0.5;
  if (pow2_ratio && from >= to)
    return 0; // exact: from = to * 2^k, a left shift
  // (a ratio that is not a power of two also goes through a constant: const_err below)
  return pricing_->rounding == Rounding::Nearest ? 0.5 * to : to;
}


namespace {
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
// The grid points of price p that enclose x (x itself off a power-of-two grid).
Interval grid_hull(const Interval &x, double p) {
  if (p <= 0 || !x.bounded() || !pow2(p))
    return x;
  return Interval(std::floor(x.lo / p) * p, std::ceil(x.hi / p) * p);
}
} // namespace

Interval Interp::fixed_of(const AVal &a) const { return a.has_fx ? a.fx : widen(a.range(), a.err); }

double Interp::flip_spread(const AVal &a, const AVal &b) const {
  const Interval h = hull(hull(fixed_of(a), fixed_of(b)), hull(a.range(), b.range()));
  return h.bounded() ? up(h.hi - h.lo) : INFINITY;
}

void Interp::note_fixed(Interval &hull_of, bool &has, const AVal &v) const {
  const Interval fx = fixed_of(v);
  hull_of = has ? hull(hull_of, fx) : fx;
  has = true;
}

// A conversion by a ratio that is not a power of two multiplies by a 32-bit constant
// m 2^-s with m in [2^29, 2^30] rounded to an integer: its relative error is at most
// 0.5 / 2^29 = 2^-30, so a value of magnitude `mag` moves by up to mag 2^-30 (up to two LSB
// of the target price near the top of its word, not half an LSB).
double Interp::const_err(double from, double to, double mag) const {
  if (!pricing_ || to <= 0 || from <= 0 || pow2(from / to))
    return 0;
  return std::isfinite(mag) ? up(mag * std::ldexp(1.0, -30) * (1 + 1e-9)) : INFINITY;
}

Interval Interp::convert(const Interval &x, double from, double to) const {
  if (!pricing_ || to <= 0)
    return x;
  if (from > 0 && pow2(from / to) && from >= to)
    return x; // an exact left shift
  // Through a 32-bit constant multiplier when the ratio is not a power of two: the
  // constant's own error (const_err).
  return rounded(widen(x, const_err(from, to, x.mag())), to);
}

void Interp::settle(AVal &r, const Interval &computed) const {
  const Interval R = r.range();
  Interval F = meet(widen(R, r.err), computed);
  F = on_grid(F, r.price);
  if (F.bounded() && R.bounded()) // both the fixed and the exact value are known to lie in ranges
    r.err = std::min(r.err, up(std::max(F.hi - R.lo, R.hi - F.lo)));
  r.fx = F;
  r.has_fx = true;
}

void Interp::to_price(AVal &v, double p) const {
  if (!pricing_ || p <= 0)
    return;
  if (v.price <= 0) { // a value just computed at p
    v.price = p;
    if (!v.has_fx)
      settle(v, Interval::top());
    return;
  }
  if (v.price == p)
    return;
  const Interval F = convert(fixed_of(v), v.price, p);
  v.err += requant(v.price, p) + const_err(v.price, p, fixed_of(v).mag());
  v.price = p;
  settle(v, F);
}

void Interp::record(const ir::Expr *e, const AVal &v) {
  ExprRange &r = res_.exprs[e->id];
  const Interval rg = v.range();
  r.range = r.seen ? hull(r.range, rg) : rg;
  r.seen = true;
  r.assumed = r.assumed || v.assumed();
  r.err = std::max(r.err, v.err);
  if (pricing_ && e->type == ir::Scalar::Real)
    note_fixed(r.fixed, r.has_fixed, v);
}

void Interp::domain(const ir::Expr *e, const std::string &msg) {
  if (ps_.emit && reported_.insert({-5, e->id}).second)
    diags_.add(FindingId::Domain, e->loc, msg);
}

AVal Interp::eval(const ir::Expr *e, Frame &f) {
  ++ops;
  AVal v = eval_op(e, f);
  if (pricing_ && e->type == ir::Scalar::Real)
    to_price(v, price_of(e));
  record(e, v);
  return v;
}

namespace {
AVal boolean(bool can_true, bool can_false) {
  AVal a;
  a.iv = Interval(can_false ? 0.0 : 1.0, can_true ? 1.0 : 0.0);
  return a;
}
} // namespace

// The transfer function of each operation: one per operation of ir/Ops.def (an operation
// without one does not compile), through a table built from it.
AVal Interp::eval_op(const ir::Expr *e, Frame &f) {
  using Transfer = AVal (Interp::*)(const ir::Expr *, Frame &);
  static const Transfer table[] = {
#define FX_OP(E, name, arity, kind, source, runtime) &Interp::op_##E,
#include "ir/Ops.def"
  };
  return (this->*table[static_cast<int>(e->op)])(e, f);
}

AVal Interp::op_Const(const ir::Expr *e, Frame &) {
  AVal a;
  a.iv = Interval::point(e->value);
  a.af = Affine::constant(e->value);
  a.has_af = e->type == ir::Scalar::Real;
  a.vid = next_vid_++;
  a.sym = syms_.constant(e->value);
  const double p = price_of(e);
  if (pricing_ && p > 0) {
    const double q = std::nearbyint(e->value / p) * p;
    a.err = std::fabs(e->value - q);
    a.price = p;
    a.fx = Interval::point(q);
    a.has_fx = true;
  }
  return a;
}

AVal Interp::op_Load(const ir::Expr *e, Frame &f) {
  std::vector<int64_t> cells = resolve(e->place, f, e->loc);
  if (cells.empty())
    return make(Interval::top(), true);
  ExprRange &er = res_.exprs[e->id];
  AVal v;
  for (size_t i = 0; i < cells.size(); ++i) {
    AVal c = load(cells[i], e);
    const int key = cell_key_[cells[i]];
    if (std::find(er.keys.begin(), er.keys.end(), key) == er.keys.end())
      er.keys.push_back(key);
    if (pricing_ && e->type == ir::Scalar::Real)
      to_price(c, price_of(e));
    v = i == 0 ? c : join(v, c);
  }
  return v;
}

AVal Interp::arith_op(const ir::Expr *e, Frame &f) {
  AVal a = eval(e->args[0], f);
  if (e->op == ir::Op::Neg)
    return arith(e, a, nullptr);
  AVal b = eval(e->args[1], f);
  return arith(e, a, &b);
}

AVal Interp::op_Neg(const ir::Expr *e, Frame &f) { return arith_op(e, f); }

AVal Interp::op_Add(const ir::Expr *e, Frame &f) { return arith_op(e, f); }

AVal Interp::op_Sub(const ir::Expr *e, Frame &f) { return arith_op(e, f); }

AVal Interp::op_Mul(const ir::Expr *e, Frame &f) { return arith_op(e, f); }

AVal Interp::op_Div(const ir::Expr *e, Frame &f) { return arith_op(e, f); }


AVal Interp::op_Sin(const ir::Expr *e, Frame &f) { return sin_cos(e, eval(e->args[0], f), nullptr); }

AVal Interp::op_Cos(const ir::Expr *e, Frame &f) { return sin_cos(e, eval(e->args[0], f), nullptr); }

AVal Interp::op_Sqrt(const ir::Expr *e, Frame &f) { return sqrt_of(e, eval(e->args[0], f), nullptr); }

AVal Interp::op_Asin(const ir::Expr *e, Frame &f) { return asin_acos(e, eval(e->args[0], f), nullptr); }

AVal Interp::op_Acos(const ir::Expr *e, Frame &f) { return asin_acos(e, eval(e->args[0], f), nullptr); }

AVal Interp::op_Exp(const ir::Expr *e, Frame &f) { return exp_of_arg(e, eval(e->args[0], f), nullptr); }

AVal Interp::op_Log(const ir::Expr *e, Frame &f) { return log_of_arg(e, eval(e->args[0], f), nullptr); }

AVal Interp::op_Fabs(const ir::Expr *e, Frame &f) { return fabs_of(e, eval(e->args[0], f), nullptr); }


AVal Interp::op_Atan2(const ir::Expr *e, Frame &f) {
  const AVal a = eval(e->args[0], f), b = eval(e->args[1], f);
  return atan2_of(e, a, &b);
}

AVal Interp::op_Min(const ir::Expr *e, Frame &f) {
  const AVal a = eval(e->args[0], f), b = eval(e->args[1], f);
  return min_max(e, a, &b);
}

AVal Interp::op_Max(const ir::Expr *e, Frame &f) {
  const AVal a = eval(e->args[0], f), b = eval(e->args[1], f);
  return min_max(e, a, &b);
}

AVal Interp::comparison(const ir::Expr *e, Frame &f) {
  const AVal av = eval(e->args[0], f), bv = eval(e->args[1], f);
  const Interval a = av.range(), b = bv.range();
  // A branch flip: the fixed operands' errors reach across the boundary somewhere.
  bool flip = false;
  if (pricing_ && e->args[0]->type != ir::Scalar::Bool && (av.err > 0 || bv.err > 0)) {
    Interval d = a - b;
    if (av.has_af && bv.has_af && av.af.bounded() && bv.af.bounded())
      d = meet(d, (av.af - bv.af).range());
    const double tol = up(av.err + bv.err);
    flip = !(d.lo > tol || d.hi < -tol);
  }
  AVal r = [&] {
    switch (e->op) {
    case ir::Op::Lt: return boolean(a.lo < b.hi, a.hi >= b.lo);
    case ir::Op::Le: return boolean(a.lo <= b.hi, a.hi > b.lo);
    case ir::Op::Gt: return boolean(a.hi > b.lo, a.lo <= b.hi);
    case ir::Op::Ge: return boolean(a.hi >= b.lo, a.lo < b.hi);
    case ir::Op::Eq: return boolean(a.lo <= b.hi && b.lo <= a.hi, !(a.lo == a.hi && b.lo == b.hi && a.lo == b.lo));
    default: return boolean(!(a.lo == a.hi && b.lo == b.hi && a.lo == b.lo), a.lo <= b.hi && b.lo <= a.hi);
    }
  }();
  r.flip = flip;
  return r;
}

AVal Interp::op_Lt(const ir::Expr *e, Frame &f) { return comparison(e, f); }

AVal Interp::op_Le(const ir::Expr *e, Frame &f) { return comparison(e, f); }

AVal Interp::op_Gt(const ir::Expr *e, Frame &f) { return comparison(e, f); }

AVal Interp::op_Ge(const ir::Expr *e, Frame &f) { return comparison(e, f); }

AVal Interp::op_Eq(const ir::Expr *e, Frame &f) { return comparison(e, f); }

AVal Interp::op_Ne(const ir::Expr *e, Frame &f) { return comparison(e, f); }

AVal Interp::logic(const ir::Expr *e, Frame &f) {
  const AVal av = eval(e->args[0], f), bv = eval(e->args[1], f);
  const Interval a = av.range(), b = bv.range();
  AVal r = e->op == ir::Op::And ? boolean(a.hi > 0 && b.hi > 0, a.lo == 0 || b.lo == 0)
                                : boolean(a.hi > 0 || b.hi > 0, a.lo == 0 && b.lo == 0);
  r.flip = av.flip || bv.flip;
  return r;
}

AVal Interp::op_And(const ir::Expr *e, Frame &f) { return logic(e, f); }

AVal Interp::op_Or(const ir::Expr *e, Frame &f) { return logic(e, f); }

AVal Interp::op_Not(const ir::Expr *e, Frame &f) {
  const AVal av = eval(e->args[0], f);
  const Interval a = av.range();
  AVal r = boolean(a.lo == 0, a.hi > 0);
  r.flip = av.flip;
  return r;
}

AVal Interp::op_ToReal(const ir::Expr *e, Frame &f) {
  AVal a = eval(e->args[0], f);
  AVal r = a;
  r.vid = next_vid_++;
  if (!r.has_af && r.iv.bounded()) {
    r.af = Affine::fresh(r.iv, next_symbol_++);
    r.has_af = true;
  }
  if (r.sym < 0)
    r.sym = syms_.leaf(r.iv);
  r.err = 0;
  r.has_fx = false;
  r.price = 0;
  if (pricing_) {
    // the integer's own error (a truncation that rounding moved), then its conversion
    r.err = a.err + requant(1.0, price_of(e));
    r.price = price_of(e);
    settle(r, convert(widen(a.range(), a.err), 1.0, r.price));
  }
  return r;
}

AVal Interp::op_ToInt(const ir::Expr *e, Frame &f) {
  const AVal a = eval(e->args[0], f);
  AVal r;
  r.iv = Interval(std::trunc(a.range().lo), std::trunc(a.range().hi));
  r.assumed_lo = a.assumed_lo;
  r.assumed_hi = a.assumed_hi;
  r.vid = next_vid_++;
  if (pricing_ && a.err > 0) {
    // |trunc(x̃) − trunc(x)| <= floor(|x̃ − x|) + 1, and 0 where every value the fixed and
    // the exact operand can take truncates to one integer
    const Interval w = widen(hull(a.range(), fixed_of(a)), a.err);
    if (!w.bounded())
      r.err = INFINITY;
    else if (std::trunc(w.lo) != std::trunc(w.hi))
      r.err = std::floor(a.err) + 1;
  }
  return r;
}

AVal Interp::op_Select(const ir::Expr *e, Frame &f) {
  const AVal cv = eval(e->args[0], f);
  const Interval c = cv.range();
  if (pricing_ && cv.flip && e->type != ir::Scalar::Bool) {
    // the fixed code may take the other arm: both arms, and the error covers the jump
    AVal a = eval(e->args[1], f), b = eval(e->args[2], f);
    if (e->type == ir::Scalar::Real) {
      to_price(a, price_of(e));
      to_price(b, price_of(e));
    }
    AVal r = join(a, b);
    r.err = std::max(r.err, flip_spread(a, b));
    return r;
  }
  if (c.lo > 0)
    return eval(e->args[1], f);
  if (c.hi <= 0 && c.lo >= 0)
    return eval(e->args[2], f);
  AVal a = eval(e->args[1], f), b = eval(e->args[2], f);
  if (pricing_ && e->type == ir::Scalar::Real) { // both arms at the select's price, then joined
    to_price(a, price_of(e));
    to_price(b, price_of(e));
  }
  return join(a, b);
}

AVal Interp::op_Call(const ir::Expr *e, Frame &f) {
  std::optional<AVal> r = call(e, f);
  return r ? *r : make(Interval::top(), true);
}

AVal Interp::op_Assume(const ir::Expr *e, Frame &f) {
  AVal a = eval(e->args[0], f);
  const Interval ann(e->lo, e->hi), r = a.range();
  bool proven = ann.contains(r);
  if (!proven && prover_ && opt_.use_z3 && a.sym >= 0 && r.bounded())
    proven = prover_->proves_within(syms_, a.sym, ann.lo, ann.hi, 1000000 + e->id);
  if (proven) {
    a.iv = meet(r, ann);
    return a;
  }
  auto &viol = ps_.violations[{e->id, -1}];
  viol.loc = e->loc;
  viol.value = viol.set ? hull(viol.value, r) : r;
  viol.set = true;
  viol.is_assume = true;
  AVal c = make(meet(r, ann), true);
  c.err = a.err;
  c.why = e->id;
  if (pricing_) {
    // The checked build tests the fixed value against the grid points of its price that
    // enclose [lo, hi]: a bound off the grid lets the fixed value round to the point
    // beyond it, where the exact value never goes (emit/EmitCode.cpp, Op::Assume).
    c.price = a.price;
    settle(c, meet(fixed_of(a), grid_hull(ann, a.price)));
  }
  return c;
}

AVal Interp::arith(const ir::Expr *e, const AVal &a, const AVal *b) {
  AVal r;
  r.vid = next_vid_++;
  r.set_assumed(a.assumed() || (b && b->assumed()));
  r.why = a.why >= 0 ? a.why : b ? b->why : -1;
  if (e->op == ir::Op::Neg) { // -[lo, hi] = [-hi, -lo]
    r.assumed_lo = a.assumed_hi;
    r.assumed_hi = a.assumed_lo;
  }
  const Interval ra = a.range(), rb = b ? b->range() : Interval();
  const bool af = e->type == ir::Scalar::Real && a.has_af && (!b || b->has_af);
  switch (e->op) {
  case ir::Op::Neg:
    r.iv = -ra;
    if (af) r.af = -a.af;
    break;
  case ir::Op::Add:
    r.iv = ra + rb;
    if (af) r.af = a.af + b->af;
    break;
  case ir::Op::Sub:
    r.iv = ra - rb;
    if (af) r.af = a.af - b->af;
    break;
  case ir::Op::Mul:
    r.iv = a.vid == b->vid ? sqr(ra) : ra * rb; // x·x is a square: never negative
    if (af) r.af = a.af * b->af;
    break;
  default: // Div
    if (e->type == ir::Scalar::Int) {
      if (rb.contains_zero()) {
        domain(e, "integer divisor range " + rb.str() + " contains zero");
        r.iv = Interval::top();
        return r;
      }
      const Interval q = ra / rb;
      r.iv = Interval(std::trunc(q.lo), std::trunc(q.hi));
      return r;
    }
    if (rb.contains_zero()) {
      domain(e, "divisor range " + rb.str() + " contains zero");
      r.iv = Interval::top();
      r.has_af = false;
      r.sym = syms_.leaf(r.iv);
      return r;
    }
    r.iv = ra / rb;
    if (af) r.af = a.af * Affine::reciprocal(b->af, rb, next_symbol_++);
    break;
  }
  if (e->type == ir::Scalar::Int && r.iv.bounded()) // integer results are integers
    r.iv = Interval(std::ceil(r.iv.lo), std::floor(r.iv.hi));
  r.has_af = af && r.af.bounded();
  if (e->type == ir::Scalar::Real)
    r.sym = syms_.op(e->op, a.sym, b ? b->sym : -1, r.range());
  if (pricing_ && e->type == ir::Scalar::Int && (a.err > 0 || (b && b->err > 0))) {
    // integers are exact in the word, but one made from a rounded real carries its error
    const double eb = b ? b->err : 0;
    switch (e->op) {
    case ir::Op::Neg: r.err = a.err; break;
    case ir::Op::Add:
    case ir::Op::Sub: r.err = up(a.err + eb); break;
    case ir::Op::Mul: r.err = up(ra.mag() * eb + rb.mag() * a.err + a.err * eb); break;
    default: r.err = INFINITY; break; // a truncating quotient of inexact integers
    }
  }
  if (pricing_ && e->type == ir::Scalar::Real) {
    const double p = price_of(e), pa = price_of(e->args[0]), pb = b ? price_of(e->args[1]) : 0;
    const double eb = b ? b->err : 0;
    const Interval fa = fixed_of(a), fb = b ? fixed_of(*b) : Interval();
    Interval computed; // the fixed-point result from the fixed-point operands
    switch (e->op) {
    case ir::Op::Neg:
      r.err = a.err;
      computed = -fa;
      break;
    case ir::Op::Add:
    case ir::Op::Sub: {
      r.err = a.err + eb + requant(pa, p) + requant(pb, p);
      const Interval ca = convert(fa, pa, p), cb = convert(fb, pb, p);
      computed = e->op == ir::Op::Add ? ca + cb : ca - cb;
      break;
    }
    case ir::Op::Mul: {
      // formed at pa·pb, or where the plan shifts by a power of two, at its exponent (exact
      // when that is no finer than the result's price)
      const double formed = formed_price(e) > 0 ? formed_price(e) : pa * pb;
      r.err = ra.mag() * eb + rb.mag() * a.err + a.err * eb + requant(formed, p);
      computed = convert(a.vid == b->vid ? sqr(fa) : fa * fb, formed, p);
      break;
    }
    default: {
      // ã/b̃ − a/b = (ã − a)/b̃ + (a/b)(b − b̃)/b̃, and |b̃| is at least the fixed divisor's mig.
      const double den = fb.mig(), formed = formed_price(e);
      r.err = den > 0 ? (a.err + r.range().mag() * eb) / den + requant(formed, p) : INFINITY;
      computed = fb.contains_zero() ? Interval::top() : convert(fa / fb, formed, p);
    }
    }
    r.price = p;
    settle(r, computed);
  }
  return r;
}

// What the math transfer functions share: a fresh value of the result's range (assumed where
// an operand is, with its symbolic form), and the runtime's stated error: trig_err_lsb LSBs of
// the result, and for sin/cos at least that many LSBs of 2^-30 (their core works at 2^-31,
// fx_runtime.h).
AVal Interp::fresh_math(const ir::Expr *e, const AVal &a, const AVal *b, const Interval &iv) {
  AVal r = make(iv, a.assumed() || (b && b->assumed()));
  r.why = a.why >= 0 ? a.why : b ? b->why : -1;
  r.sym = syms_.op(e->op, a.sym, b ? b->sym : -1, iv);
  return r;
}

double Interp::runtime_err(const ir::Expr *e, double p) const {
  const bool trig = e->op == ir::Op::Sin || e->op == ir::Op::Cos;
  return pricing_ ? pricing_->trig_err_lsb * (trig ? std::max(p, std::ldexp(1.0, -30)) : p) : 0;
}

AVal Interp::sin_cos(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const double p = price_of(e);
  const double rt = runtime_err(e, p);
  auto fresh = [&](const Interval &iv) { return fresh_math(e, a, b, iv); };
  // The runtime reduces |angle| < 8 rad exactly (fx_runtime.h); beyond, its result is
  // meaningless (and at coarse prices the angle has no fractional bits left at all).
  if (!(ra.mag() < 8.0 - 1e-6))
    domain(e, std::string(e->op == ir::Op::Sin ? "sin" : "cos") + " of an argument range " + ra.str() +
                  " reaching 8 rad: the runtime's exact range reduction holds below 8 rad; wrap the angle "
                  "into [-pi, pi] before the call (if (a > M_PI) a -= 2 * M_PI; ...)");
  AVal r = fresh(e->op == ir::Op::Sin ? sin(ra) : cos(ra));
  r.err = a.err + rt;
  if (pricing_) {
    const Interval fa = fixed_of(a);
    r.price = p;
    settle(r, rounded(widen(e->op == ir::Op::Sin ? sin(fa) : cos(fa), rt), p));
  }
  return r;
}

AVal Interp::asin_acos(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const double p = price_of(e);
  auto fresh = [&](const Interval &iv) { return fresh_math(e, a, b, iv); };
  const bool is_asin = e->op == ir::Op::Asin;
  const char *name = is_asin ? "asin" : "acos";
  if (ra.lo < -1 || ra.hi > 1)
    domain(e, std::string(name) + " of an argument range " + ra.str() +
                  " reaching outside [-1, 1]: clamp it first (fmin(fmax(x, -1.0), 1.0)) where rounding or "
                  "noise can carry a ratio past 1");
  AVal r = fresh(is_asin ? asin(ra) : acos(ra));
  if (pricing_) {
    // The runtime: within 2^-28 rad before its one rounding (fx_runtime.h), counted here as
    // trig_err_lsb LSBs of the result plus 2^-28. Propagated: |f(x~) - f(x)| <= L |x~ - x|
    // with L = 1 / sqrt(1 - m^2) (m the largest |x| either can take), and never more than
    // the modulus of continuity acos(1 - d) (the steepest place is at +-1).
    const double rt_inv = pricing_->trig_err_lsb * p + std::ldexp(1.0, -28);
    const Interval fa = fixed_of(a);
    const double m = std::min(1.0, widen(ra, a.err).mag());
    const double lip = m < 1 ? a.err / std::sqrt((1 - m) * (1 + m)) : INFINITY;
    const double cont = std::acos(std::max(-1.0, 1.0 - a.err));
    r.err = up(std::min(lip, cont) * (1 + 1e-12) + rt_inv);
    r.price = p;
    settle(r, rounded(widen(is_asin ? asin(fa) : acos(fa), rt_inv), p));
  }
  return r;
}

AVal Interp::exp_of_arg(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const double p = price_of(e);
  auto fresh = [&](const Interval &iv) { return fresh_math(e, a, b, iv); };
  if (ra.hi > 88)
    domain(e, "exp of an argument range " + ra.str() + " reaching 88: its result leaves every word");
  AVal r = fresh(exp(ra));
  if (pricing_) {
    // The runtime: within 2^-46 relative before its one rounding. Propagated: the slope
    // e^x at the largest argument either can take.
    const Interval fa = fixed_of(a);
    const double top = std::exp(std::max(widen(ra, a.err).hi, fa.hi)) * (1 + 1e-15);
    const double rt_e = pricing_->trig_err_lsb * p + top * std::ldexp(1.0, -46);
    r.err = up(top * a.err * (1 + 1e-12) + rt_e);
    r.price = p;
    settle(r, meet(rounded(widen(exp(fa), rt_e), p), Interval(0, INFINITY)));
  }
  return r;
}

AVal Interp::log_of_arg(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const double p = price_of(e);
  auto fresh = [&](const Interval &iv) { return fresh_math(e, a, b, iv); };
  if (!(ra.lo > 0))
    domain(e, "log of an argument range " + ra.str() + " reaching zero or below");
  AVal r = fresh(log(meet(ra, Interval(std::max(ra.lo, 1e-300), INFINITY))));
  if (pricing_) {
    // The runtime: within 2^-50 before its one rounding. Propagated: the slope 1/x at the
    // smallest argument either can take; a fixed argument that can reach 0 is a domain error.
    const Interval fa = fixed_of(a);
    const double bottom = std::min(widen(ra, a.err).lo, fa.lo);
    if (ra.lo > 0 && !(bottom > 0))
      domain(e, "log of an argument whose fixed-point value can reach zero (range " + ra.str() +
                    ", its error bound " + std::to_string(a.err) + "): bound it further from 0");
    const double rt_l = pricing_->trig_err_lsb * p + std::ldexp(1.0, -50);
    r.err = bottom > 0 ? up(a.err / bottom * (1 + 1e-12) + rt_l) : INFINITY;
    r.price = p;
    settle(r, rounded(widen(log(meet(fa, Interval(std::max(bottom, 1e-300), INFINITY))), rt_l), p));
  }
  return r;
}

AVal Interp::atan2_of(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const double p = price_of(e);
  auto fresh = [&](const Interval &iv) { return fresh_math(e, a, b, iv); };
  const Interval rx = b->range(); // atan2(y = a, x = b)
  if (ra.lo <= 0 && ra.hi >= 0 && rx.lo <= 0 && rx.hi >= 0)
    domain(e, "atan2 of a box containing (0, 0): y " + ra.str() + ", x " + rx.str() +
                  " (the angle is undefined there; bound one operand away from 0)");
  AVal r = fresh(atan2(ra, rx));
  if (pricing_) {
    // The runtime: within 2^-52 rad before its one rounding. Propagated: the gradient of
    // atan2 has length 1 / r, so |d angle| <= (e_y + e_x) / r_min over the box the exact and
    // fixed operands span; a box touching the origin or the cut along the negative x axis
    // can flip the angle by 2 pi.
    const double rt_a = pricing_->trig_err_lsb * p + std::ldexp(1.0, -52);
    const Interval wy = hull(widen(ra, a.err), fixed_of(a)), wx = hull(widen(rx, b->err), fixed_of(*b));
    const bool cut = wx.lo < 0 && wy.lo <= 0 && wy.hi >= 0;
    const double dy = wy.lo > 0 ? wy.lo : wy.hi < 0 ? -wy.hi : 0, dx = wx.lo > 0 ? wx.lo : wx.hi < 0 ? -wx.hi : 0;
    const double rmin = std::sqrt(dx * dx + dy * dy) * (1 - 1e-12);
    const double prop = cut || rmin == 0 ? 2 * M_PI : std::min(2 * M_PI, (a.err + b->err) / rmin);
    r.err = up(prop * (1 + 1e-12) + rt_a);
    r.price = p;
    settle(r, rounded(widen(atan2(fixed_of(a), fixed_of(*b)), rt_a), p));
  }
  return r;
}

AVal Interp::sqrt_of(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const double p = price_of(e);
  const double rt = runtime_err(e, p);
  auto fresh = [&](const Interval &iv) { return fresh_math(e, a, b, iv); };
  if (ra.lo < 0)
    domain(e, "sqrt of a range reaching below zero " + ra.str());
  AVal r = fresh(sqrt(ra));
  if (pricing_) {
    // |√x̃ − √x| = |x̃ − x| / (√x̃ + √x) ≤ min(√|x̃ − x|, |x̃ − x| / (√min x̃ + √min x)).
    const Interval fa = fixed_of(a);
    const double den = std::sqrt(std::max(0.0, ra.lo)) + std::sqrt(std::max(0.0, fa.lo));
    r.err = std::min(std::sqrt(a.err), den > 0 ? a.err / den : INFINITY) + rt;
    r.price = p;
    // The runtime's integer square root is never negative.
    settle(r, meet(rounded(widen(sqrt(fa), rt), p), Interval(0, INFINITY)));
  }
  return r;
}

AVal Interp::fabs_of(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  auto fresh = [&](const Interval &iv) { return fresh_math(e, a, b, iv); };
  if (ra.lo >= 0) return a;
  AVal r;
  if (ra.hi <= 0) {
    r = a;
    r.vid = next_vid_++;
    r.iv = -ra;
    r.af = -a.af;
    r.sym = syms_.op(ir::Op::Neg, a.sym, -1, r.iv);
    r.fx = -fixed_of(a);
  } else {
    r = fresh(fabs(ra));
    r.fx = fabs(fixed_of(a));
  }
  r.err = a.err;
  r.price = a.price;
  r.has_fx = pricing_ != nullptr;
  return r;
}

AVal Interp::min_max(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const double p = price_of(e);
  auto fresh = [&](const Interval &iv) { return fresh_math(e, a, b, iv); };
  // Min, Max
  const Interval rb = b->range();
  const bool mn = e->op == ir::Op::Min;
  // Decided when the exact operands and (roundoff pass) their fixed values are ordered
  // the same way; else the fixed code may pick the other one (within max(ea, eb): min and
  // max are 1-Lipschitz), which the general case below bounds.
  const bool fixed_ab = !pricing_ || fixed_of(a).hi <= fixed_of(*b).lo;
  const bool fixed_ba = !pricing_ || fixed_of(*b).hi <= fixed_of(a).lo;
  if (ra.hi <= rb.lo && fixed_ab) return mn ? a : *b;
  if (rb.hi <= ra.lo && fixed_ba) return mn ? *b : a;
  AVal r = fresh(mn ? min(ra, rb) : max(ra, rb));
  // The range rests on an assumption only if the operand supplying a bound does:
  // min's upper bound comes from the smaller hi, its lower from the smaller lo.
  const AVal &lo_src = (mn ? ra.lo <= rb.lo : ra.lo >= rb.lo) ? a : *b;
  const AVal &hi_src = (mn ? ra.hi <= rb.hi : ra.hi >= rb.hi) ? a : *b;
  r.assumed_lo = lo_src.assumed_lo;
  r.assumed_hi = hi_src.assumed_hi;
  // the winner is brought from its own price to the result's (fx_min_at): one rounding
  r.err = std::max(up(a.err + requant(a.price, p)), up(b->err + requant(b->price, p)));
  if (pricing_) { // each operand at the result's price, then the smaller (larger)
    const Interval ca = convert(fixed_of(a), a.price, p), cb = convert(fixed_of(*b), b->price, p);
    r.price = p;
    settle(r, mn ? min(ca, cb) : max(ca, cb));
  }
  return r;
}

} // namespace fx::ranges
