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
  }
  return true;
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

Machine::V Machine::eval_op(const ir::Expr *e, Frame &f) {
  V r;
  const bool fx = mode_ == Mode::Fixed;
  const double p = fx ? eprice(e) : 1.0;
  auto operand = [&](const ir::Expr *a) {
    V v = eval(a, f);
    if (fx && a->type == ir::Scalar::Real && e->type == ir::Scalar::Real)
      v.raw = rescale(v.raw, eprice(a), p);
    return v;
  };
  auto real = [&](const ir::Expr *a, const V &v) -> long double {
    return fx ? static_cast<long double>(v.raw) * eprice(a) : v.f;
  };
  switch (e->op) {
  case ir::Op::Const:
    r.f = e->value;
    r.raw = e->type == ir::Scalar::Real && fx ? to_raw(e->value, p) : static_cast<long long>(e->value);
    return r;
  case ir::Op::Load: return load(cell_of(e->place, f), e);
  case ir::Op::Neg: {
    r = operand(e->args[0]);
    r.f = -r.f;
    r.raw = -r.raw;
    return r;
  }
  case ir::Op::Add:
  case ir::Op::Sub: {
    if (e->type != ir::Scalar::Real || !fx) { // float values, or integers (exact)
      const V a = eval(e->args[0], f), b = eval(e->args[1], f);
      if (mode_ == Mode::Float) // in double, as the compiled code (no double rounding)
        r.f = e->op == ir::Op::Add ? double(a.f) + double(b.f) : double(a.f) - double(b.f);
      else
        r.f = e->op == ir::Op::Add ? a.f + b.f : a.f - b.f;
      r.raw = e->op == ir::Op::Add ? a.raw + b.raw : a.raw - b.raw;
      return r;
    }
    const V a = operand(e->args[0]), b = operand(e->args[1]);
    r.raw = e->op == ir::Op::Add ? a.raw + b.raw : a.raw - b.raw;
    check_word(r.raw, word_bits_);
    return r;
  }
  case ir::Op::Mul: {
    const V a = eval(e->args[0], f), b = eval(e->args[1], f);
    if (!fx || e->type != ir::Scalar::Real) {
      r.f = mode_ == Mode::Float ? static_cast<long double>(double(a.f) * double(b.f)) : a.f * b.f;
      r.raw = a.raw * b.raw;
      return r;
    }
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
    check_word(r.raw, word_bits_);
    return r;
  }
  case ir::Op::Div: {
    const V a = eval(e->args[0], f), b = eval(e->args[1], f);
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
    const long double ratio = static_cast<long double>(eprice(e->args[0])) / (eprice(e->args[1]) * p);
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
    check_word(r.raw, word_bits_);
    return r;
  }
  case ir::Op::Sin:
  case ir::Op::Cos:
  case ir::Op::Sqrt:
  case ir::Op::Asin:
  case ir::Op::Acos:
  case ir::Op::Exp:
  case ir::Op::Log:
  case ir::Op::Atan2: {
    const V a = eval(e->args[0], f);
    const long double x = real(e->args[0], a);
    long double y;
    const bool dbl = mode_ == Mode::Float; // libm in double, as the compiled source
    // fixed point: the argument as the runtime reads it (asin, acos clamp to [-1, 1])
    const long double u = fx ? std::max(-1.0L, std::min(1.0L, x)) : x;
    if (e->op == ir::Op::Sin)
      y = dbl ? std::sin(static_cast<double>(x)) : sinl(x);
    else if (e->op == ir::Op::Cos)
      y = dbl ? std::cos(static_cast<double>(x)) : cosl(x);
    else if (e->op == ir::Op::Asin)
      y = dbl ? std::asin(static_cast<double>(x)) : asinl(u);
    else if (e->op == ir::Op::Acos)
      y = dbl ? std::acos(static_cast<double>(x)) : acosl(u);
    else if (e->op == ir::Op::Exp)
      y = dbl ? std::exp(static_cast<double>(x)) : expl(x);
    else if (e->op == ir::Op::Log)
      y = dbl ? std::log(static_cast<double>(x)) : logl(x);
    else if (e->op == ir::Op::Atan2) {
      const V b = eval(e->args[1], f);
      const long double xb = real(e->args[1], b);
      y = dbl ? std::atan2(static_cast<double>(x), static_cast<double>(xb)) : atan2l(x, xb);
    } else
      y = dbl ? std::sqrt(static_cast<double>(x)) : sqrtl(std::max(0.0L, x));
    r.f = static_cast<double>(y);
    if (fx)
      r.raw = std::llround(y / p);
    return r;
  }
  case ir::Op::Fabs: {
    r = operand(e->args[0]);
    r.f = std::fabs(r.f);
    r.raw = r.raw < 0 ? -r.raw : r.raw;
    return r;
  }
  case ir::Op::Min:
  case ir::Op::Max: {
    const V a = operand(e->args[0]), b = operand(e->args[1]);
    const bool mn = e->op == ir::Op::Min;
    if (fx)
      r.raw = mn ? std::min(a.raw, b.raw) : std::max(a.raw, b.raw);
    r.f = mn ? std::fmin(a.f, b.f) : std::fmax(a.f, b.f);
    return r;
  }
  case ir::Op::Lt:
  case ir::Op::Le:
  case ir::Op::Gt:
  case ir::Op::Ge:
  case ir::Op::Eq:
  case ir::Op::Ne: {
    const V a = eval(e->args[0], f), b = eval(e->args[1], f);
    const long double x = e->args[0]->type == ir::Scalar::Real ? real(e->args[0], a) : (fx ? a.raw : a.f);
    const long double y = e->args[1]->type == ir::Scalar::Real ? real(e->args[1], b) : (fx ? b.raw : b.f);
    bool t = false;
    switch (e->op) {
    case ir::Op::Lt: t = x < y; break;
    case ir::Op::Le: t = x <= y; break;
    case ir::Op::Gt: t = x > y; break;
    case ir::Op::Ge: t = x >= y; break;
    case ir::Op::Eq: t = x == y; break;
    default: t = x != y; break;
    }
    r.f = t;
    r.raw = t;
    return r;
  }
  case ir::Op::And:
  case ir::Op::Or: {
    const V a = eval(e->args[0], f);
    const bool av = fx ? a.raw != 0 : a.f != 0;
    if (e->op == ir::Op::And && !av) return r;
    if (e->op == ir::Op::Or && av) { r.f = 1; r.raw = 1; return r; }
    const V b = eval(e->args[1], f);
    const bool bv = fx ? b.raw != 0 : b.f != 0;
    r.f = bv;
    r.raw = bv;
    return r;
  }
  case ir::Op::Not: {
    const V a = eval(e->args[0], f);
    const bool av = fx ? a.raw != 0 : a.f != 0;
    r.f = !av;
    r.raw = !av;
    return r;
  }
  case ir::Op::ToReal: {
    const V a = eval(e->args[0], f);
    const long long i = fx ? a.raw : int_of(a.f);
    r.f = static_cast<double>(i);
    if (fx)
      r.raw = to_raw(static_cast<long double>(i), p);
    return r;
  }
  case ir::Op::ToInt: {
    const V a = eval(e->args[0], f);
    const long double x = real(e->args[0], a);
    r.raw = static_cast<long long>(std::trunc(x));
    r.f = static_cast<double>(r.raw);
    return r;
  }
  case ir::Op::Select: {
    const V c = eval(e->args[0], f);
    const bool t = fx ? c.raw != 0 : c.f != 0;
    return operand(e->args[t ? 1 : 2]);
  }
  case ir::Op::Assume: {
    r = operand(e->args[0]);
    const long double x = fx ? static_cast<long double>(r.raw) * p : r.f;
    if (x < e->lo || x > e->hi) {
      ++assume_viol_;
      ++assume_by_expr_[e->id];
    }
    return r;
  }
  case ir::Op::Call: {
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
      v.raw = rescale(v.raw, last_ret_price_, p);
    return v;
  }
  }
  return r;
}

} // namespace fx::exec
