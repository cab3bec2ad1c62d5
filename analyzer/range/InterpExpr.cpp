// InterpExpr.cpp: expressions of the abstract interpreter: ranges, affine forms, symbolic
// nodes. In the roundoff pass each value's error part comes from the error transfer
// (range/ErrorTransfer.h, roundoff/Transfer.cpp), asked at the same points.
#include "range/Interp.h"

#include <cmath>

namespace fx::ranges {

void Interp::record(const ir::Expr *e, const AVal &v) {
  ExprRange &r = res_.exprs[e->id];
  const Interval rg = v.range();
  r.range = r.seen ? hull(r.range, rg) : rg;
  r.seen = true;
  r.assumed = r.assumed || v.assumed();
  if (v.err >= r.err)
    r.taylor = v.taylor;
  r.err = std::max(r.err, v.err);
  if (tr_)
    tr_->note(r, e, v);
  if (tr_ && flipping_ > 0) {
    r.flip_range = r.has_flip ? hull(r.flip_range, rg) : rg;
    r.has_flip = true;
  }
}

void Interp::domain(const ir::Expr *e, const std::string &msg) {
  if (ps_.emit && reported_.insert({-5, e->id}).second)
    diags_.add(FindingId::Domain, e->loc, msg);
}

AVal Interp::eval(const ir::Expr *e, Frame &f) {
  ++ops;
  AVal v = eval_op(e, f);
  if (tr_)
    tr_->at_price(e, v);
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
  if (tr_)
    tr_->constant(e, a);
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
    if (tr_)
      tr_->at_price(e, c);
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
  const bool flip = tr_ && tr_->flips(e, av, bv);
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
  if (tr_)
    tr_->op(e, a, nullptr, r);
  return r;
}

AVal Interp::op_ToInt(const ir::Expr *e, Frame &f) {
  const AVal a = eval(e->args[0], f);
  AVal r;
  r.iv = Interval(std::trunc(a.range().lo), std::trunc(a.range().hi));
  r.assumed_lo = a.assumed_lo;
  r.assumed_hi = a.assumed_hi;
  r.vid = next_vid_++;
  if (tr_)
    tr_->op(e, a, nullptr, r);
  return r;
}

// The two arms of a ?: (each refined by the condition, as an if's arms are: hits < 10 ?
// hits + 1 : 10 is at most 10; relaxed by the error bounds where the fixed-point code may
// decide it otherwise). The arms store nothing, so memory is restored exactly after each: the
// cells keep their values (and correlations) outside the arms. An arm holding a call is not
// refined (its stores would have to be joined back).
void Interp::select_arms(const ir::Expr *e, Frame &f, bool relax, AVal &a, AVal &b) {
  if (has_call(e->args[1]) || has_call(e->args[2])) {
    a = eval(e->args[1], f);
    b = eval(e->args[2], f);
    return;
  }
  std::vector<AVal> before = mem_;
  refine(e->args[0], true, f, relax);
  a = eval(e->args[1], f);
  mem_ = before;
  refine(e->args[0], false, f, relax);
  b = eval(e->args[2], f);
  mem_ = std::move(before);
}

AVal Interp::op_Select(const ir::Expr *e, Frame &f) {
  const AVal cv = eval(e->args[0], f);
  const Interval c = cv.range();
  AVal a, b;
  if (tr_ && cv.flip && e->type != ir::Scalar::Bool) {
    // the fixed code may take the other arm: both arms, and the error covers the jump
    ++flipping_;
    select_arms(e, f, true, a, b);
    --flipping_;
    tr_->at_price(e, a);
    tr_->at_price(e, b);
    AVal r = join(a, b);
    r.err = std::max(r.err, tr_->flip_spread(a, b));
    return r;
  }
  if (c.lo > 0)
    return eval(e->args[1], f);
  if (c.hi <= 0 && c.lo >= 0)
    return eval(e->args[2], f);
  select_arms(e, f, false, a, b);
  if (tr_) { // both arms at the select's price, then joined
    tr_->at_price(e, a);
    tr_->at_price(e, b);
  }
  return join(a, b);
}

bool Interp::has_call(const ir::Expr *e) {
  if (e->op == ir::Op::Call)
    return true;
  for (const ir::Expr *a : e->args)
    if (has_call(a))
      return true;
  for (const ir::PathStep &st : e->place.path) // the index of a load
    if (st.index && has_call(st.index))
      return true;
  return false;
}

AVal Interp::op_Call(const ir::Expr *e, Frame &f) {
  std::optional<AVal> r = call(e, f);
  return r ? *r : make(Interval::top(), true);
}

AVal Interp::op_Assume(const ir::Expr *e, Frame &f) {
  AVal a = eval(e->args[0], f);
  const Interval ann(e->lo, e->hi), r = a.range();
  bool proven = ann.contains(r);
  int assumed_by = -1;
  if (!proven && prover_ && opt_.use_z3 && a.sym >= 0 && r.bounded())
    proven = prove_within(a.sym, ann.lo, ann.hi, 1000000 + e->id, assumed_by);
  if (proven) {
    a.iv = meet(r, ann);
    if (assumed_by >= 0) { // from an fx::assume that is itself assumed
      a.set_assumed(true);
      a.why = assumed_by;
    }
    return a;
  }
  auto &viol = ps_.violations[{e->id, -1}];
  viol.loc = e->loc;
  viol.value = viol.set ? hull(viol.value, r) : r;
  viol.set = true;
  viol.is_assume = true;
  viol.assumed = ann;
  AVal c = make(meet(r, ann), true);
  c.why = e->id;
  if (tr_)
    tr_->assume(e, a, c);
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
      if (tr_) // a dividend made from a rounded real carries its error
        tr_->op(e, a, b, r);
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
    if (af) { // a quotient of correlated forms (z / (z + 1)): its linear-fractional range
      if (opt_.linear_fractional)
        r.iv = meet(r.iv, Affine::quotient_range(a.af, b->af));
      r.af = a.af * Affine::reciprocal(b->af, rb, next_symbol_++);
    }
    break;
  }
  if (e->type == ir::Scalar::Int && r.iv.bounded()) // integer results are integers
    r.iv = Interval(std::ceil(r.iv.lo), std::floor(r.iv.hi));
  r.has_af = af && r.af.bounded();
  if (e->type == ir::Scalar::Real)
    r.sym = syms_.op(e->op, a.sym, b ? b->sym : -1, r.range());
  if (tr_)
    tr_->op(e, a, b, r);
  return r;
}

// What the math transfer functions share: a fresh value of the result's range (assumed where
// an operand is, with its symbolic form).
AVal Interp::fresh_math(const ir::Expr *e, const AVal &a, const AVal *b, const Interval &iv) {
  AVal r = make(iv, a.assumed() || (b && b->assumed()));
  r.why = a.why >= 0 ? a.why : b ? b->why : -1;
  r.sym = syms_.op(e->op, a.sym, b ? b->sym : -1, iv);
  return r;
}

// The roundoff pass: the error part of a math function's result (and the domain finding of
// fixed-point operands that leave the domain the exact ones keep).
AVal Interp::with_error(const ir::Expr *e, const AVal &a, const AVal *b, AVal r) {
  if (tr_) {
    std::string msg = tr_->op(e, a, b, r);
    if (!msg.empty())
      ps_.fixed_domain.emplace(e->id, std::make_pair(e->loc, std::move(msg)));
  }
  return r;
}

AVal Interp::sin_cos(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  // The runtime reduces |angle| < 8 rad exactly (fx_runtime.h); beyond, its result is
  // meaningless (and at coarse prices the angle has no fractional bits left at all).
  if (!(ra.mag() < 8.0 - 1e-6))
    domain(e, std::string(e->op == ir::Op::Sin ? "sin" : "cos") + " of an argument range " + ra.str() +
                  " reaching 8 rad: the runtime's exact range reduction holds below 8 rad; wrap the angle "
                  "into [-pi, pi] before the call (if (a > M_PI) a -= 2 * M_PI; ...)");
  return with_error(e, a, b, fresh_math(e, a, b, e->op == ir::Op::Sin ? sin(ra) : cos(ra)));
}

AVal Interp::asin_acos(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const bool is_asin = e->op == ir::Op::Asin;
  const char *name = is_asin ? "asin" : "acos";
  if (ra.lo < -1 || ra.hi > 1)
    domain(e, std::string(name) + " of an argument range " + ra.str() +
                  " reaching outside [-1, 1]: clamp it first (fmin(fmax(x, -1.0), 1.0)) where rounding or "
                  "noise can carry a ratio past 1");
  return with_error(e, a, b, fresh_math(e, a, b, is_asin ? asin(ra) : acos(ra)));
}

AVal Interp::exp_of_arg(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  if (ra.hi > 88)
    domain(e, "exp of an argument range " + ra.str() + " reaching 88: its result leaves every word");
  return with_error(e, a, b, fresh_math(e, a, b, exp(ra)));
}

AVal Interp::log_of_arg(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  if (!(ra.lo > 0))
    domain(e, "log of an argument range " + ra.str() + " reaching zero or below");
  return with_error(e, a, b, fresh_math(e, a, b, log(meet(ra, Interval(std::max(ra.lo, 1e-300), INFINITY)))));
}

AVal Interp::atan2_of(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const Interval rx = b->range(); // atan2(y = a, x = b)
  if (ra.lo <= 0 && ra.hi >= 0 && rx.lo <= 0 && rx.hi >= 0)
    domain(e, "atan2 of a box containing (0, 0): y " + ra.str() + ", x " + rx.str() +
                  " (the angle is undefined there; bound one operand away from 0)");
  return with_error(e, a, b, fresh_math(e, a, b, atan2(ra, rx)));
}

AVal Interp::sqrt_of(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  if (ra.lo < 0)
    domain(e, "sqrt of a range reaching below zero " + ra.str());
  return with_error(e, a, b, fresh_math(e, a, b, sqrt(ra)));
}

AVal Interp::fabs_of(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  // a sign the exact range decides, and (roundoff pass) the fixed values keep: |ã| is ã (−ã)
  // only where ã cannot round across 0
  if (ra.lo >= 0 && (!tr_ || a.fixed().lo >= 0)) return a;
  AVal r;
  if (ra.hi <= 0 && (!tr_ || a.fixed().hi <= 0)) {
    r = a;
    r.vid = next_vid_++;
    r.iv = -ra;
    r.af = -a.af;
    r.sym = syms_.op(ir::Op::Neg, a.sym, -1, r.iv);
  } else {
    r = fresh_math(e, a, b, fabs(ra));
  }
  return with_error(e, a, b, r);
}

AVal Interp::min_max(const ir::Expr *e, const AVal &a, const AVal *b) {
  const Interval ra = a.range();
  const Interval rb = b->range();
  const bool mn = e->op == ir::Op::Min;
  // Decided when the exact operands and (roundoff pass) their fixed values are ordered
  // the same way; else the fixed code may pick the other one (within max(ea, eb): min and
  // max are 1-Lipschitz), which the general case below bounds.
  const bool fixed_ab = !tr_ || a.fixed().hi <= b->fixed().lo;
  const bool fixed_ba = !tr_ || b->fixed().hi <= a.fixed().lo;
  if (ra.hi <= rb.lo && fixed_ab) return mn ? a : *b;
  if (rb.hi <= ra.lo && fixed_ba) return mn ? *b : a;
  AVal r = fresh_math(e, a, b, mn ? min(ra, rb) : max(ra, rb));
  // The range rests on an assumption only if the operand supplying a bound does:
  // min's upper bound comes from the smaller hi, its lower from the smaller lo.
  const AVal &lo_src = (mn ? ra.lo <= rb.lo : ra.lo >= rb.lo) ? a : *b;
  const AVal &hi_src = (mn ? ra.hi <= rb.hi : ra.hi >= rb.hi) ? a : *b;
  r.assumed_lo = lo_src.assumed_lo;
  r.assumed_hi = hi_src.assumed_hi;
  return with_error(e, a, b, r);
}

} // namespace fx::ranges
