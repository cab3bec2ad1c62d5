// ExecEval.cpp: statements and expressions of the reference interpreter (see Exec.h).
//
// Fixed-point operations, with operands rescaled to the result's price p first where the
// hardware would align them (raw_a, raw_b at pa, pb):
//   a ± b    rescale(raw_a, pa -> p) ± rescale(raw_b, pb -> p)
//   a · b    rescale(raw_a · raw_b, pa·pb -> p)              (exact 64-bit product)
//   a / b    round(raw_a · 2^s / raw_b), 2^s = pa / (pb · p)  (pre-shifted dividend)
//   f(a)     round(f(raw_a · pa) / p) for sqrt, sin, cos
#include "exec/Exec.h"

#include <cmath>
#include <stdexcept>

namespace fx::exec {

void Machine::exec(const std::vector<const ir::Stmt *> &body, Frame &f) {
  for (const ir::Stmt *s : body)
    if (!exec(s, f))
      return;
}

namespace {
// A place in memory rather than a local scalar (a register on the target).
bool in_memory(const ir::Place &p) {
  return !p.path.empty() || p.root->kind == ir::Var::Global || p.root->is_ref;
}
} // namespace

bool Machine::exec(const ir::Stmt *s, Frame &f) {
  if (f.returned)
    return false;
  switch (s->kind) {
  case ir::Stmt::Assign: {
    flow_.stores += in_memory(s->lhs);
    const V v = eval(s->value, f);
    store(cell_of(s->lhs, f), v, mode_ == Mode::Fixed ? eprice(s->value) : 1.0);
    return true;
  }
  case ir::Stmt::Copy: {
    const int64_t d = cell_of(s->lhs, f), src = cell_of(s->src, f);
    flow_.loads += s->lhs.type->cells();
    flow_.stores += s->lhs.type->cells();
    for (int64_t i = 0; i < s->lhs.type->cells(); ++i)
      store(d + i, mem_[src + i], cell_price_[src + i]);
    return true;
  }
  case ir::Stmt::Decl: {
    if (s->value)
      store(f.base(s->var->id), eval(s->value, f), mode_ == Mode::Fixed ? eprice(s->value) : 1.0);
    return true;
  }
  case ir::Stmt::For: {
    const int64_t c = f.base(s->var->id);
    for (int64_t i = s->from; s->step > 0 ? i < s->to : i > s->to; i += s->step) {
      mem_[c].f = static_cast<double>(i);
      mem_[c].raw = i;
      ++flow_.iterations;
      exec(s->body, f);
      if (f.returned)
        return false;
    }
    return true;
  }
  case ir::Stmt::If: {
    const V c = eval(s->cond, f);
    ++flow_.branches;
    const bool t = mode_ != Mode::Fixed ? c.f != 0 : c.raw != 0;
    exec(t ? s->body : s->other, f);
    return !f.returned;
  }
  case ir::Stmt::Return: {
    if (s->value) {
      const V v = eval(s->value, f);
      f.ret = v;
      f.ret_price = mode_ == Mode::Fixed ? eprice(s->value) : 1.0;
    }
    f.returned = true;
    return false;
  }
  case ir::Stmt::CallStmt: eval(s->value, f); return true;
  case ir::Stmt::Block: exec(s->body, f); return !f.returned;
  case ir::Stmt::Relate:
    // A relation of the real algorithm: checked on the float and exact runs (the fixed
    // values may break it by their rounding). Within a few ulps of the magnitudes it
    // compares, as the rounding of those runs allows.
    if (mode_ != Mode::Fixed && !relation_holds(s->relation, f)) {
      ++assume_viol_;
      ++assume_by_expr_[s->relation->id];
    }
    return true;
  }
  return true;
}

// A polynomial of a relation and the sum of its terms' magnitudes (for the rounding slack).
long double Machine::relation_value(const ir::Expr *e, Frame &f, long double &mag) {
  switch (e->op) {
  case ir::Op::Const: mag = std::fabs(static_cast<long double>(e->value)); return e->value;
  case ir::Op::Load: {
    const long double v = mem_[cell_of(e->place, f)].f;
    mag = std::fabs(v);
    return v;
  }
  case ir::Op::ToReal: return relation_value(e->args[0], f, mag);
  case ir::Op::Neg: return -relation_value(e->args[0], f, mag);
  default: {
    long double ma = 0, mb = 0;
    const long double a = relation_value(e->args[0], f, ma), b = relation_value(e->args[1], f, mb);
    mag = e->op == ir::Op::Mul ? ma * mb : ma + mb;
    return e->op == ir::Op::Add ? a + b : e->op == ir::Op::Sub ? a - b : a * b;
  }
  }
}

bool Machine::relation_holds(const ir::Expr *e, Frame &f) {
  if (e->op == ir::Op::And)
    return relation_holds(e->args[0], f) && relation_holds(e->args[1], f);
  long double ma = 0, mb = 0;
  const long double a = relation_value(e->args[0], f, ma), b = relation_value(e->args[1], f, mb);
  const long double slack = std::ldexp(ma + mb, mode_ == Mode::Float ? -44 : -56);
  switch (e->op) {
  case ir::Op::Lt: return a < b + slack;
  case ir::Op::Le: return a <= b + slack;
  case ir::Op::Gt: return a + slack > b;
  default: return a + slack >= b; // Ge
  }
}

Machine::V Machine::eval(const ir::Expr *e, Frame &f) {
  ++ops_;
  ++op_counts_[static_cast<size_t>(e->op)];
  if (e->op == ir::Op::Load && in_memory(e->place))
    ++flow_.loads;
  V r = eval_op(e, f);
  if (mode_ == Mode::Float)
    r.f = static_cast<double>(r.f); // each operation rounded to double, as compiled code
  return r;
}

// Per operation, a transfer function (Ops.def lists them; a missing one does not compile).
// In fixed mode a real value is the raw integer at its node's price; operand() brings an
// operand to the node's price, real() reads an operand as a number.
Machine::V Machine::operand(const ir::Expr *e, const ir::Expr *a, Frame &f) {
  V v = eval(a, f);
  if (mode_ == Mode::Fixed && a->type == ir::Scalar::Real && e->type == ir::Scalar::Real)
    v.raw = rescale(v.raw, eprice(a), eprice(e));
  return v;
}

long double Machine::real(const ir::Expr *a, const V &v) const {
  return mode_ == Mode::Fixed ? static_cast<long double>(v.raw) * eprice(a) : v.f;
}

// Operand `side` of e as e reads it: a double word narrowed once to one word's price where
// the plan reads it so (scale::Pricing::narrow_read), as the emitted fx_wnarrow does.
long double Machine::read(const ir::Expr *e, int side, const V &v) const {
  const ir::Expr *a = e->args[side];
  if (mode_ == Mode::Fixed && a->type == ir::Scalar::Real && static_cast<size_t>(e->id) < pricing_->narrow_read.size()) {
    const double nr = pricing_->narrow_read[e->id][side];
    if (nr > 0)
      return static_cast<long double>(rescale(v.raw, eprice(a), nr)) * nr;
  }
  return real(a, v);
}

Machine::V Machine::eval_op(const ir::Expr *e, Frame &f) {
  using Transfer = V (Machine::*)(const ir::Expr *, Frame &);
  static const Transfer table[] = {
#define FX_OP(E, name, arity, kind, source, runtime) &Machine::op_##E,
#include "ir/Ops.def"
  };
  return (this->*table[static_cast<int>(e->op)])(e, f);
}

Machine::V Machine::op_Const(const ir::Expr *e, Frame &) {
  V r;
  r.f = e->value;
  r.raw = e->type == ir::Scalar::Real && mode_ == Mode::Fixed ? to_raw(e->value, eprice(e))
                                                               : static_cast<long long>(e->value);
  return r;
}

Machine::V Machine::op_Load(const ir::Expr *e, Frame &f) { return load(cell_of(e->place, f), e); }

Machine::V Machine::op_Neg(const ir::Expr *e, Frame &f) {
  V r = operand(e, e->args[0], f);
  r.f = -r.f;
  r.raw = -r.raw;
  return r;
}

Machine::V Machine::add_sub(const ir::Expr *e, Frame &f, bool add) {
  V r;
  if (e->type != ir::Scalar::Real || mode_ != Mode::Fixed) { // float values, or integers (exact)
    const V a = eval(e->args[0], f), b = eval(e->args[1], f);
    if (mode_ == Mode::Float) // in double, as the compiled code (no double rounding)
      r.f = add ? double(a.f) + double(b.f) : double(a.f) - double(b.f);
    else
      r.f = add ? a.f + b.f : a.f - b.f;
    r.raw = add ? a.raw + b.raw : a.raw - b.raw;
    return r;
  }
  const V a = operand(e, e->args[0], f), b = operand(e, e->args[1], f);
  r.raw = add ? a.raw + b.raw : a.raw - b.raw;
  check_word(r.raw, ebits(e));
  return r;
}
Machine::V Machine::op_Add(const ir::Expr *e, Frame &f) { return add_sub(e, f, true); }
Machine::V Machine::op_Sub(const ir::Expr *e, Frame &f) { return add_sub(e, f, false); }

Machine::V Machine::op_Mul(const ir::Expr *e, Frame &f) {
  V r;
  const V a = eval(e->args[0], f), b = eval(e->args[1], f);
  if (mode_ != Mode::Fixed || e->type != ir::Scalar::Real) {
    r.f = mode_ == Mode::Float ? static_cast<long double>(double(a.f) * double(b.f)) : a.f * b.f;
    r.raw = a.raw * b.raw;
    return r;
  }
  const double p = eprice(e);
  const __int128 prod = static_cast<__int128>(a.raw) * b.raw; // at pa * pb
  const double pp = eprice(e->args[0]) * eprice(e->args[1]);
  // rescale a 128-bit product: powers of two by a rounding shift
  int ea = 0;
  if (std::frexp(pp, &ea) == 0.5 && std::frexp(p, &ea) == 0.5) {
    int e1 = 0, e2 = 0;
    std::frexp(pp, &e1);
    std::frexp(p, &e2);
    const int s = e2 - e1;
    r.raw = s <= 0 ? static_cast<long long>(prod << -s) : div_round(prod, static_cast<__int128>(1) << s);
  } else {
    r.raw = static_cast<long long>(std::llround(static_cast<long double>(prod) * pp / p));
  }
  check_word(r.raw, ebits(e));
  return r;
}

Machine::V Machine::op_Div(const ir::Expr *e, Frame &f) {
  V r;
  const V a = eval(e->args[0], f), b = eval(e->args[1], f);
  const bool fx = mode_ == Mode::Fixed;
  if (!fx || e->type != ir::Scalar::Real) {
    if (e->type == ir::Scalar::Int) {
      const long long x = fx ? a.raw : int_of(a.f);
      const long long y = fx ? b.raw : int_of(b.f);
      if (y == 0) throw std::domain_error("integer division by zero");
      const long long q = x / y;
      r.f = static_cast<double>(q);
      r.raw = q;
      return r;
    }
    r.f = mode_ == Mode::Float ? static_cast<long double>(double(a.f) / double(b.f)) : a.f / b.f;
    return r;
  }
  if (b.raw == 0)
    throw std::domain_error("fixed-point division by zero");
  // q = (raw_a pa) / (raw_b pb) / p = raw_a * 2^s / raw_b with 2^s = pa / (pb p)
  const long double ratio = static_cast<long double>(eprice(e->args[0])) / (eprice(e->args[1]) * eprice(e));
  int s = 0;
  const long double m = std::frexp(ratio, &s);
  if (m == 0.5L) {
    s -= 1;
    if (s >= 0)
      r.raw = div_round(static_cast<__int128>(a.raw) << s, b.raw);
    else
      r.raw = div_round(a.raw, static_cast<__int128>(b.raw) << -s);
  } else {
    r.raw = static_cast<long long>(std::llround(static_cast<long double>(a.raw) * ratio / b.raw));
  }
  check_word(r.raw, ebits(e));
  return r;
}

// A function of the math library: in float mode libm in double, as the compiled source; else
// in long double (fixed point: the argument as the runtime reads it, asin and acos clamped to
// [-1, 1]), the result rounded to the node's price.
Machine::V Machine::math(const ir::Expr *e, Frame &f, long double (*exact)(long double), double (*dbl)(double),
                         bool clamp_unit) {
  V r;
  const V a = eval(e->args[0], f);
  const long double x = read(e, 0, a);
  const bool fx = mode_ == Mode::Fixed;
  const long double u = fx && clamp_unit ? std::max(-1.0L, std::min(1.0L, x)) : x;
  const long double y = mode_ == Mode::Float ? dbl(static_cast<double>(x)) : exact(u);
  r.f = static_cast<double>(y);
  if (fx)
    r.raw = std::llround(y / eprice(e));
  return r;
}
namespace {
long double sqrt0(long double x) { return sqrtl(std::max(0.0L, x)); }
double sin_d(double x) { return std::sin(x); }
double cos_d(double x) { return std::cos(x); }
double sqrt_d(double x) { return std::sqrt(x); }
double asin_d(double x) { return std::asin(x); }
double acos_d(double x) { return std::acos(x); }
double exp_d(double x) { return std::exp(x); }
double log_d(double x) { return std::log(x); }
long double sin_l(long double x) { return sinl(x); }
long double cos_l(long double x) { return cosl(x); }
long double asin_l(long double x) { return asinl(x); }
long double acos_l(long double x) { return acosl(x); }
long double exp_l(long double x) { return expl(x); }
long double log_l(long double x) { return logl(x); }
} // namespace
Machine::V Machine::op_Sin(const ir::Expr *e, Frame &f) { return math(e, f, sin_l, sin_d, false); }
Machine::V Machine::op_Cos(const ir::Expr *e, Frame &f) { return math(e, f, cos_l, cos_d, false); }
Machine::V Machine::op_Sqrt(const ir::Expr *e, Frame &f) { return math(e, f, sqrt0, sqrt_d, false); }
Machine::V Machine::op_Asin(const ir::Expr *e, Frame &f) { return math(e, f, asin_l, asin_d, true); }
Machine::V Machine::op_Acos(const ir::Expr *e, Frame &f) { return math(e, f, acos_l, acos_d, true); }
Machine::V Machine::op_Exp(const ir::Expr *e, Frame &f) { return math(e, f, exp_l, exp_d, false); }
Machine::V Machine::op_Log(const ir::Expr *e, Frame &f) { return math(e, f, log_l, log_d, false); }

Machine::V Machine::op_Atan2(const ir::Expr *e, Frame &f) {
  V r;
  const V a = eval(e->args[0], f);
  const long double y = read(e, 0, a);
  const V b = eval(e->args[1], f);
  const long double x = read(e, 1, b);
  const long double t = mode_ == Mode::Float ? std::atan2(static_cast<double>(y), static_cast<double>(x)) : atan2l(y, x);
  r.f = static_cast<double>(t);
  if (mode_ == Mode::Fixed)
    r.raw = std::llround(t / eprice(e));
  return r;
}

Machine::V Machine::op_Fabs(const ir::Expr *e, Frame &f) {
  V r = operand(e, e->args[0], f);
  r.f = std::fabs(r.f);
  r.raw = r.raw < 0 ? -r.raw : r.raw;
  return r;
}

Machine::V Machine::min_max(const ir::Expr *e, Frame &f, bool mn) {
  V r;
  V a = eval(e->args[0], f), b = eval(e->args[1], f);
  r.f = mn ? std::fmin(a.f, b.f) : std::fmax(a.f, b.f);
  if (mode_ != Mode::Fixed)
    return r;
  // as emitted (fx_min_at, fx_wmin_at): compared exactly at the operands' own prices (a double
  // word narrowed first where the plan reads it so), the winner alone brought to the
  // result's price (the loser need not fit there)
  long long raw[2];
  double at[2];
  for (int side = 0; side < 2; ++side) {
    const V &v = side ? b : a;
    const double from = eprice(e->args[side]);
    const double nr =
        static_cast<size_t>(e->id) < pricing_->narrow_read.size() ? pricing_->narrow_read[e->id][side] : 0.0;
    raw[side] = nr > 0 ? rescale(v.raw, from, nr) : v.raw;
    at[side] = nr > 0 ? nr : from;
  }
  // a raw word times a power-of-two price is exact in long double (64-bit significand)
  const long double x = static_cast<long double>(raw[0]) * at[0], y = static_cast<long double>(raw[1]) * at[1];
  const int w = mn ? (x <= y ? 0 : 1) : (x >= y ? 0 : 1);
  r.raw = rescale(raw[w], at[w], eprice(e));
  return r;
}
Machine::V Machine::op_Min(const ir::Expr *e, Frame &f) { return min_max(e, f, true); }
Machine::V Machine::op_Max(const ir::Expr *e, Frame &f) { return min_max(e, f, false); }

// A comparison: both operands as numbers (reals at their prices, integers as they are).
template <typename Cmp> Machine::V Machine::compare(const ir::Expr *e, Frame &f, Cmp cmp) {
  V r;
  const bool fx = mode_ == Mode::Fixed;
  const V a = eval(e->args[0], f), b = eval(e->args[1], f);
  const long double x = e->args[0]->type == ir::Scalar::Real ? real(e->args[0], a) : (fx ? a.raw : a.f);
  const long double y = e->args[1]->type == ir::Scalar::Real ? real(e->args[1], b) : (fx ? b.raw : b.f);
  const bool t = cmp(x, y);
  r.f = t;
  r.raw = t;
  return r;
}
Machine::V Machine::op_Lt(const ir::Expr *e, Frame &f) { return compare(e, f, std::less<long double>()); }
Machine::V Machine::op_Le(const ir::Expr *e, Frame &f) { return compare(e, f, std::less_equal<long double>()); }
Machine::V Machine::op_Gt(const ir::Expr *e, Frame &f) { return compare(e, f, std::greater<long double>()); }
Machine::V Machine::op_Ge(const ir::Expr *e, Frame &f) { return compare(e, f, std::greater_equal<long double>()); }
Machine::V Machine::op_Eq(const ir::Expr *e, Frame &f) { return compare(e, f, std::equal_to<long double>()); }
Machine::V Machine::op_Ne(const ir::Expr *e, Frame &f) { return compare(e, f, std::not_equal_to<long double>()); }

bool Machine::truth(const V &v) const { return mode_ == Mode::Fixed ? v.raw != 0 : v.f != 0; }

// && and ||: the right operand only when the left one does not decide
Machine::V Machine::and_or(const ir::Expr *e, Frame &f, bool is_and) {
  V r;
  const bool av = truth(eval(e->args[0], f));
  const bool v = av != is_and ? av : truth(eval(e->args[1], f));
  r.f = v;
  r.raw = v;
  return r;
}
Machine::V Machine::op_And(const ir::Expr *e, Frame &f) { return and_or(e, f, true); }
Machine::V Machine::op_Or(const ir::Expr *e, Frame &f) { return and_or(e, f, false); }
Machine::V Machine::op_Not(const ir::Expr *e, Frame &f) {
  V r;
  const bool av = truth(eval(e->args[0], f));
  r.f = !av;
  r.raw = !av;
  return r;
}

Machine::V Machine::op_ToReal(const ir::Expr *e, Frame &f) {
  V r;
  const V a = eval(e->args[0], f);
  const bool fx = mode_ == Mode::Fixed;
  const long long i = fx ? a.raw : int_of(a.f);
  r.f = static_cast<double>(i);
  if (fx)
    r.raw = to_raw(static_cast<long double>(i), eprice(e));
  return r;
}
Machine::V Machine::op_ToInt(const ir::Expr *e, Frame &f) {
  V r;
  const V a = eval(e->args[0], f);
  r.raw = static_cast<long long>(std::trunc(read(e, 0, a)));
  r.f = static_cast<double>(r.raw);
  return r;
}

Machine::V Machine::op_Select(const ir::Expr *e, Frame &f) {
  return operand(e, e->args[truth(eval(e->args[0], f)) ? 1 : 2], f);
}

Machine::V Machine::op_Assume(const ir::Expr *e, Frame &f) {
  V r = operand(e, e->args[0], f);
  const long double x = mode_ == Mode::Fixed ? static_cast<long double>(r.raw) * eprice(e) : r.f;
  if (x < e->lo || x > e->hi) {
    ++assume_viol_;
    ++assume_by_expr_[e->id];
  }
  return r;
}

Machine::V Machine::op_Call(const ir::Expr *e, Frame &f) {
  const bool fx = mode_ == Mode::Fixed;
  std::vector<int64_t> refs;
  for (const ir::Place &pl : e->ref_args)
    refs.push_back(cell_of(pl, f));
  std::vector<V> args;
  std::vector<double> prices;
  for (const ir::Expr *a : e->args) {
    args.push_back(eval(a, f));
    prices.push_back(fx ? eprice(a) : 1.0);
  }
  V v = run(e->callee, refs, args, prices);
  // The callee's result comes back at its return expression's price; bring it to the
  // call node's price.
  if (fx && e->type == ir::Scalar::Real)
    v.raw = rescale(v.raw, last_ret_price_, eprice(e));
  return v;
}

} // namespace fx::exec
