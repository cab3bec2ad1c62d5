// EmitCode.cpp: C99 for expressions, statements and functions (see Emit.h).
//
// Every real expression becomes an int32_t expression at its node's price 2^e (dictated
// non-power-of-two prices are converted to a power of two where they are combined):
//   const          INT32_C(round(c / 2^e))
//   load           fx_rescale(cell, e_cell, e)    (e_cell a constant or an exponent table)
//   a ± b          fx_add(fx_rescale(a, ea, e), fx_rescale(b, eb, e)), or, when an operand
//                  does not fit the result's word (scale::Form::Wide), fx_add_at(...)
//   a · b          fx_mul(a, b, s)                (64-bit product, rounding shift)
//   a / b          fx_div(a, b, s)                (pre-shifted dividend)
//   sqrt, sin, cos fx_sqrt(a, ea, e), ...
// Every exponent and shift is the plan's (scale::Align): emit decides nothing about scaling.
// Integers are plain int32_t C arithmetic (their ranges were checked against the word).
#include "emit/Emitter.h"
#include "ir/Values.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace fx::emit {

std::string Emitter::lvalue(const ir::Place &p) {
  if (!recording_ && !promoted_.empty())
    if (const auto t = place_text_.find(&p); t != place_text_.end())
      if (const auto a = promoted_.find(t->second); a != promoted_.end())
        return a->second;
  std::string s = place_text(p);
  if (recording_)
    place_text_[&p] = s;
  return s;
}

std::string Emitter::place_text(const ir::Place &p) {
  std::string s;
  if (p.root->kind == ir::Var::Global)
    used_globals_.insert(p.root);
  const bool ptr = p.root->kind == ir::Var::Param && p.root->is_ref;
  const bool arrow = ptr && !p.path.empty() && p.path[0].field >= 0;
  if (ptr && !arrow)
    s = "(*" + p.root->name + ")";
  else
    s = p.root->name;
  const ir::Type *t = p.root->type;
  for (size_t i = 0; i < p.path.size(); ++i) {
    const ir::PathStep &st = p.path[i];
    if (st.field >= 0) {
      s += (i == 0 && arrow ? "->" : ".") + t->st->fields[st.field].name;
      t = t->st->fields[st.field].type;
    } else {
      s += "[" + expr(st.index) + "]";
      t = t->elem;
    }
  }
  return s;
}

// A value between a power of two and a dictated price that is not one: a multiplication
// by the plan's constant ratio m 2^-s (scale::ratio).
std::string Emitter::convert(const std::string &v, double from_price, double to_price) {
  const scale::Ratio q = scale::ratio(from_price, to_price);
  return "fx_rescale_const(" + v + ", INT32_C(" + std::to_string(q.m) + "), " + std::to_string(q.s) + ")";
}

std::string Emitter::to_key(const std::string &v, int from_exp, int key, bool from_wide) {
  if (pow2_key(key)) {
    const int ke = exp_of_key(key);
    return wshift(v, std::to_string(from_exp), std::to_string(ke), from_wide, wide_key(key));
  }
  if (from_wide) {
    // a double word into a dictated price (never a double word's: fx-annotation): times the
    // ratio in the exact 128-bit product, rounded once to the key's price, where it fits one
    // word (narrowing it first at its own price would saturate: a double word's price is 31
    // bits finer than one word's)
    const scale::Ratio q = scale::ratio(std::ldexp(1.0, from_exp), plan_.keys[key].price);
    return "fx_wnarrow(fx_wmul(" + v + ", INT32_C(" + std::to_string(q.m) + "), " + std::to_string(q.s) + "), 0)";
  }
  return convert(v, std::ldexp(1.0, from_exp), plan_.keys[key].price);
}
std::string Emitter::from_key(const std::string &v, int key, int to_exp, bool to_wide) {
  if (pow2_key(key)) {
    const int ke = exp_of_key(key);
    return wshift(v, std::to_string(ke), std::to_string(to_exp), wide_key(key), to_wide);
  }
  const std::string c = convert(v, plan_.keys[key].price, std::ldexp(1.0, to_exp));
  return to_wide ? "((int64_t)" + c + ")" : c;
}

bool Emitter::place_wide(const ir::Place &p) const {
  bool w = p.root->annot.wide;
  const ir::Type *t = p.root->type;
  for (const ir::PathStep &st : p.path) {
    if (st.field >= 0) {
      w = t->st->fields[st.field].annot.wide;
      t = t->st->fields[st.field].type;
    } else {
      t = t->elem;
    }
  }
  return w;
}

namespace {
// The exponent difference to - from as C text (folded where both are literals).
std::string exp_diff(const std::string &to, const std::string &from) {
  try {
    size_t a = 0, b = 0;
    const long long t = std::stoll(to, &a), f = std::stoll(from, &b);
    if (a == to.size() && b == from.size())
      return std::to_string(t - f);
  } catch (...) {
  }
  return "(" + to + ") - (" + from + ")";
}
} // namespace

std::string Emitter::wshift(const std::string &v, const std::string &from, const std::string &to, bool from_wide,
                            bool to_wide) {
  if (!from_wide && !to_wide)
    return shift(v, from, to);
  if (to_wide && from == to)
    return v; // a word reads as a double word where it is used (int64_t arguments)
  return std::string(to_wide ? "fx_wscale(" : "fx_wnarrow(") + v + ", " + exp_diff(to, from) + ")";
}

namespace {
bool int_literal(const std::string &s, long long &v) {
  if (s.empty() || s.size() > 18)
    return false;
  size_t i = s[0] == '-' ? 1 : 0;
  if (i == s.size())
    return false;
  for (size_t j = i; j < s.size(); ++j)
    if (s[j] < '0' || s[j] > '9')
      return false;
  v = std::stoll(s);
  return true;
}
// "INT32_C(n)", optionally followed by " /* comment */": n and the comment.
bool word_literal(const std::string &v, long long &n, std::string &rest) {
  if (v.rfind("INT32_C(", 0) != 0)
    return false;
  const size_t close = v.find(')');
  if (close == std::string::npos || !int_literal(v.substr(8, close - 8), n))
    return false;
  rest = v.substr(close + 1);
  return rest.empty() || (rest.rfind(" /* ", 0) == 0 && rest.find("*/") == rest.size() - 2);
}
// The whole of v is fx_rescale(x, a, b): x, a and b.
bool rescale_call(const std::string &v, std::string &x, std::string &a, std::string &b) {
  if (v.rfind("fx_rescale(", 0) != 0 || v.back() != ')')
    return false;
  int depth = 0;
  for (size_t i = 10; i < v.size(); ++i) { // the parenthesis after the name closes at the end
    depth += v[i] == '(' ? 1 : v[i] == ')' ? -1 : 0;
    if (depth == 0 && i + 1 != v.size())
      return false;
  }
  const std::string in = v.substr(11, v.size() - 12);
  const size_t c2 = in.rfind(", ");
  if (c2 == std::string::npos)
    return false;
  const size_t c1 = in.rfind(", ", c2 - 1);
  if (c1 == std::string::npos || c1 == 0)
    return false;
  x = in.substr(0, c1);
  a = in.substr(c1 + 2, c2 - c1 - 2);
  b = in.substr(c2 + 2);
  return true;
}
} // namespace

// An integer expression's value where it is a constant: literals, and the induction
// variables of the loops being unrolled, under + - *.
bool Emitter::int_value(const ir::Expr *e, long long &v) const {
  if (e->type == ir::Scalar::Real)
    return false;
  long long a = 0, b = 0;
  switch (e->op) {
  case ir::Op::Const: v = static_cast<long long>(e->value); return true;
  case ir::Op::Load: {
    if (!e->place.path.empty())
      return false;
    const auto it = bound_.find(e->place.root);
    if (it == bound_.end())
      return false;
    v = it->second;
    return true;
  }
  case ir::Op::Neg:
    if (!int_value(e->args[0], a))
      return false;
    v = -a;
    return true;
  case ir::Op::Add:
  case ir::Op::Sub:
  case ir::Op::Mul:
    if (!int_value(e->args[0], a) || !int_value(e->args[1], b))
      return false;
    v = e->op == ir::Op::Add ? a + b : e->op == ir::Op::Sub ? a - b : a * b;
    return true;
  default: return false;
  }
}

// An innermost loop of at most Options::unroll iterations (and at least one).
bool Emitter::unrolled(const ir::Stmt *s) const {
  if (opt_.unroll <= 0 || s->kind != ir::Stmt::For || s->step == 0)
    return false;
  const int64_t n = s->step > 0 ? (s->to - s->from + s->step - 1) / s->step : (s->from - s->to - s->step - 1) / -s->step;
  if (n < 1 || n > opt_.unroll)
    return false;
  std::function<bool(const std::vector<const ir::Stmt *> &)> has_loop = [&](const std::vector<const ir::Stmt *> &b) {
    for (const ir::Stmt *x : b)
      if (x->kind == ir::Stmt::For || has_loop(x->body) || has_loop(x->other))
        return true;
    return false;
  };
  return !has_loop(s->body);
}

std::string Emitter::shift(const std::string &v, const std::string &from, const std::string &to) {
  if (from == to)
    return v;
  long long f = 0, t = 0;
  if (int_literal(from, f) && int_literal(to, t)) {
    long long n = 0;
    std::string rest;
    if (word_literal(v, n, rest)) { // a constant moved exactly: no bit lost, no saturation
      long long m = 0;
      bool exact = false;
      if (n == 0) {
        exact = true;
      } else if (t > f && t - f < 62) {
        const long long d = 1LL << (t - f);
        exact = n % d == 0;
        m = n / d;
      } else if (f > t && f - t < 32) {
        m = n * (1LL << (f - t));
        exact = m >= INT32_MIN && m <= INT32_MAX;
      }
      if (exact)
        return "INT32_C(" + std::to_string(m) + ")" + rest;
    }
    // into a finer price and straight out of it: one move (the finer price holds the value:
    // the plan gave it that node's range)
    std::string x, a, b;
    long long av = 0, bv = 0;
    if (rescale_call(v, x, a, b) && int_literal(a, av) && int_literal(b, bv) && bv == f && bv < av && bv < t)
      return shift(x, a, to);
  }
  return "fx_rescale(" + v + ", " + from + ", " + to + ")";
}

// v (the C text of expression `from`) brought to 2^to_exp (a C expression).
std::string Emitter::rescale(const std::string &v, const ir::Expr *from, const std::string &to_exp, bool to_wide) {
  // (a double word's price is a power of two: FX_WIDE with FX_PRICE is fx-annotation)
  if ((wide(from) || to_wide) && expr_pow2(from))
    return wshift(v, std::to_string(expr_exp(from)), to_exp, wide(from), to_wide);
  if (!expr_pow2(from)) {
    int te = 0;
    try {
      te = std::stoi(to_exp);
    } catch (...) {
      failed_ = true;
      if (!quiet_)
        diags_.add(FindingId::Unsupported, from->loc, "emit: a dictated price meeting a per-element exponent table");
      return v;
    }
    return convert(v, plan_.exprs[from->id].price, std::ldexp(1.0, te));
  }
  return shift(v, std::to_string(expr_exp(from)), to_exp);
}

std::string Emitter::expr(const ir::Expr *e) {
  if (!recording_) {
    if (!active_.empty())
      if (const auto k = key_.find(e->id); k != key_.end())
        if (const auto a = active_.find(k->second); a != active_.end())
          return a->second;
    return expr_node(e);
  }
  parent_[e->id] = expr_stack_.empty() ? -1 : expr_stack_.back();
  expr_stack_.push_back(e->id);
  std::string s = expr_node(e);
  expr_stack_.pop_back();
  text_[e->id] = s;
  key_[e->id] = reuse_key(e, s);
  if (rec_ && cond_depth_ == 0 && std::find(rec_->begin(), rec_->end(), e) == rec_->end())
    rec_->push_back(e); // a node once, however many times its text is asked for
  return s;
}

// The C text of each operation: a function per operation of ir/Ops.def (an operation
// without one does not compile), through a table built from it. Node carries what they share.
std::string Emitter::expr_node(const ir::Expr *e) {
  if (!r_.exprs[e->id].seen)
    return "0 /* never evaluated */";
  const bool real = e->type == ir::Scalar::Real;
  const Node n{e, plan_.align[e->id], real, real ? std::to_string(expr_exp(e)) : "0", wide(e)};
  using Text = std::string (Emitter::*)(const Node &);
  static const Text table[] = {
#define FX_OP(E, name, arity, kind, source, runtime) &Emitter::op_##E,
#include "ir/Ops.def"
  };
  return (this->*table[static_cast<int>(e->op)])(n);
}

// The plan says how each operand is brought to the operation (scale::Align): operand `side`
// of the plan, the C text of expression `a`, at the exponent the plan reads it at.
std::string Emitter::operand(const Node &n, const ir::Expr *a, int side) {
  return rescale(expr(a), a, std::to_string(n.al.ops[side].exp), n.wide);
}
std::string Emitter::exp_of(const Node &n, int side) const { return std::to_string(n.al.ops[side].exp); }

// A product or quotient by a power of two: the other operand's raw word read at the plan's
// exponent, brought to the result's price (nothing to do when the two are equal).
std::string Emitter::by_pow2(const Node &n, const std::string &a, const std::string &note) {
  const std::string moved = wshift(a, std::to_string(n.al.shift), n.E, n.wide, n.wide);
  return moved == a ? "(" + a + note + ")" : moved + note;
}

std::string Emitter::op_Const(const Node &n) {
  if (!n.real)
    return std::to_string(static_cast<long long>(n.e->value));
  return std::string(n.wide ? "INT64_C(" : "INT32_C(") + std::to_string(n.al.raw) + ") /* " + short_num(n.e->value) + " */";
}

std::string Emitter::op_Load(const Node &n) {
  const ir::Expr *e = n.e;
  const ranges::ExprRange &er = r_.exprs[e->id];
  if (long long v = 0; !n.real && !bound_.empty() && int_value(e, v))
    return std::to_string(v); // the induction variable of a loop being unrolled
  const std::string lv = lvalue(e->place);
  if (!n.real)
    return lv;
  if (!er.keys.empty() && !pow2_key(er.keys[0]))
    return from_key(lv, er.keys[0], expr_exp(e), n.wide); // a dictated price, converted once at the load
  const std::string ke = place_exp(e->place, er.keys);
  return wshift(lv, ke, n.E, n.wide, n.wide);
}

std::string Emitter::op_Neg(const Node &n) {
  if (n.wide)
    return "fx_wneg(" + operand(n, n.e->args[0], 0) + ")";
  return n.real ? "fx_neg(" + operand(n, n.e->args[0], 0) + ")" : "(-" + expr(n.e->args[0]) + ")";
}

std::string Emitter::add_sub(const Node &n, bool add) {
  const ir::Expr *e = n.e;
  if (!n.real) {
    if (long long v = 0; !bound_.empty() && int_value(e, v))
      return std::to_string(v);
    return "(" + expr(e->args[0]) + (add ? " + " : " - ") + expr(e->args[1]) + ")";
  }
  if (n.al.form == scale::Form::Word) {
    // (the right operand's text first: common subexpressions keep the numbers they had)
    const std::string b = operand(n, e->args[1], 1), a = operand(n, e->args[0], 0);
    if (n.wide)
      return std::string(add ? "fx_wadd(" : "fx_wsub(") + a + ", " + b + ")";
    return std::string(add ? "fx_add(" : "fx_sub(") + a + ", " + b + ")";
  }
  if (n.wide) { // a cancelling sum: exact in 128 bits (fx_wadd_at), then rounded once
    const std::string a = operand(n, e->args[0], 0), b = operand(n, e->args[1], 1);
    return std::string(add ? "fx_wadd_at(" : "fx_wsub_at(") + a + ", " + exp_of(n, 0) + ", " + b + ", " + exp_of(n, 1) +
           ", " + n.E + ")";
  }
  const std::string a = operand(n, e->args[0], 0), b = operand(n, e->args[1], 1);
  return std::string(add ? "fx_add_at(" : "fx_sub_at(") + a + ", " + exp_of(n, 0) + ", " + b + ", " + exp_of(n, 1) +
         ", " + n.E + ")";
}
std::string Emitter::op_Add(const Node &n) { return add_sub(n, true); }
std::string Emitter::op_Sub(const Node &n) { return add_sub(n, false); }

std::string Emitter::op_Mul(const Node &n) {
  const ir::Expr *e = n.e;
  if (!n.real) {
    if (long long v = 0; !bound_.empty() && int_value(e, v))
      return std::to_string(v);
    return "(" + expr(e->args[0]) + " * " + expr(e->args[1]) + ")";
  }
  if (n.wide && n.al.form == scale::Form::Square) {
    const std::string a = operand(n, e->args[0], 0);
    return std::string(wide(e->args[0]) ? "fx_wmul(" + a + ", " + a : "fx_mul_wide(" + a + ", " + a) + ", " +
           std::to_string(n.al.shift) + ")";
  }
  if (n.al.form == scale::Form::Square) // non-negative, and seen to be
    return "fx_sqr(" + operand(n, e->args[0], 0) + ", " + std::to_string(n.al.shift) + ")";
  if (n.al.form == scale::Form::Scaled) { // by a positive power of two: a shift, or a free change of price
    const int other = 1 - n.al.scaled_side;
    return by_pow2(n, operand(n, e->args[other], other), " /* x " + short_num(e->args[n.al.scaled_side]->value) + " */");
  }
  const std::string a = operand(n, e->args[0], 0), b = operand(n, e->args[1], 1);
  if (n.wide) // two words: their product is exact in 64 bits; else the 128-bit product
    return std::string(wide(e->args[0]) || wide(e->args[1]) ? "fx_wmul(" : "fx_mul_wide(") + a + ", " + b + ", " +
           std::to_string(n.al.shift) + ")";
  return "fx_mul(" + a + ", " + b + ", " + std::to_string(n.al.shift) + ")";
}

std::string Emitter::op_Div(const Node &n) {
  const ir::Expr *e = n.e;
  if (!n.real)
    return "(" + expr(e->args[0]) + " / " + expr(e->args[1]) + ")";
  if (n.al.form == scale::Form::Scaled) // by a positive power of two: a shift (as for a product)
    return by_pow2(n, operand(n, e->args[0], 0), " /* / " + short_num(e->args[1]->value) + " */");
  const std::string a = operand(n, e->args[0], 0), b = operand(n, e->args[1], 1);
  if (n.wide)
    return "fx_wdiv(" + a + ", " + b + ", " + std::to_string(n.al.shift) + ")";
  return "fx_div(" + a + ", " + b + ", " + std::to_string(n.al.shift) + ")";
}

// The runtime function of Ops.def: the argument and both exponents.
std::string Emitter::runtime_call(const Node &n) {
  return std::string(ir::op_info(n.e->op).runtime) + "(" + operand(n, n.e->args[0], 0) + ", " + exp_of(n, 0) + ", " +
         n.E + ")";
}
std::string Emitter::op_Sin(const Node &n) { return runtime_call(n); }
std::string Emitter::op_Cos(const Node &n) { return runtime_call(n); }
std::string Emitter::op_Sqrt(const Node &n) { return runtime_call(n); }
std::string Emitter::op_Asin(const Node &n) { return runtime_call(n); }
std::string Emitter::op_Acos(const Node &n) { return runtime_call(n); }
std::string Emitter::op_Exp(const Node &n) { return runtime_call(n); }
std::string Emitter::op_Log(const Node &n) { return runtime_call(n); }

std::string Emitter::op_Atan2(const Node &n) { // each operand at its own price: the runtime aligns them exactly
  const std::string y = operand(n, n.e->args[0], 0), x = operand(n, n.e->args[1], 1);
  return "fx_atan2(" + y + ", " + exp_of(n, 0) + ", " + x + ", " + exp_of(n, 1) + ", " + n.E + ")";
}

std::string Emitter::op_Fabs(const Node &n) {
  return std::string(n.wide ? "fx_wabs(" : "fx_abs(") + operand(n, n.e->args[0], 0) + ")";
}

// Compared exactly at the operands' own prices: the loser may not fit the result's price.
std::string Emitter::min_max(const Node &n, bool min) {
  const std::string a = operand(n, n.e->args[0], 0), b = operand(n, n.e->args[1], 1);
  if (n.wide) // a saturation of a double word: compared and kept in the double word
    return std::string(min ? "fx_wmin_at(" : "fx_wmax_at(") + a + ", " + exp_of(n, 0) + ", " + b + ", " +
           exp_of(n, 1) + ", " + n.E + ")";
  return std::string(min ? "fx_min_at(" : "fx_max_at(") + a + ", " + exp_of(n, 0) + ", " + b + ", " + exp_of(n, 1) +
         ", " + n.E + ")";
}
std::string Emitter::op_Min(const Node &n) { return min_max(n, true); }
std::string Emitter::op_Max(const Node &n) { return min_max(n, false); }

std::string Emitter::compare(const Node &n, const char *op) {
  const ir::Expr *a = n.e->args[0], *b = n.e->args[1];
  if (a->type != ir::Scalar::Real || b->type != ir::Scalar::Real)
    return "(" + expr(a) + op + expr(b) + ")";
  if (wide(a) || wide(b)) { // exactly, at the operands' own prices
    const std::string x = rescale(expr(a), a, exp_of(n, 0), true), y = rescale(expr(b), b, exp_of(n, 1), true);
    return "(fx_wcmp_at(" + x + ", " + exp_of(n, 0) + ", " + y + ", " + exp_of(n, 1) + ")" + op + "0)";
  }
  const std::string x = operand(n, a, 0), y = operand(n, b, 1);
  if (n.al.form == scale::Form::CompareWide)
    return "(fx_cmp_at(" + x + ", " + exp_of(n, 0) + ", " + y + ", " + exp_of(n, 1) + ")" + op + "0)";
  return "(fx_scale64(" + x + ", " + std::to_string(n.al.shift - n.al.ops[0].exp) + ")" + op + "fx_scale64(" + y +
         ", " + std::to_string(n.al.shift - n.al.ops[1].exp) + "))";
}
std::string Emitter::op_Lt(const Node &n) { return compare(n, " < "); }
std::string Emitter::op_Le(const Node &n) { return compare(n, " <= "); }
std::string Emitter::op_Gt(const Node &n) { return compare(n, " > "); }
std::string Emitter::op_Ge(const Node &n) { return compare(n, " >= "); }
std::string Emitter::op_Eq(const Node &n) { return compare(n, " == "); }
std::string Emitter::op_Ne(const Node &n) { return compare(n, " != "); }

std::string Emitter::and_or(const Node &n, bool is_and) {
  const std::string a = expr(n.e->args[0]);
  ++cond_depth_; // the right operand is evaluated only on one outcome of the left
  const std::string b = expr(n.e->args[1]);
  --cond_depth_;
  return "(" + a + (is_and ? " && " : " || ") + b + ")";
}
std::string Emitter::op_And(const Node &n) { return and_or(n, true); }
std::string Emitter::op_Or(const Node &n) { return and_or(n, false); }
std::string Emitter::op_Not(const Node &n) { return "(!" + expr(n.e->args[0]) + ")"; }

std::string Emitter::op_ToReal(const Node &n) { // an int, not a word: no fold
  return "fx_rescale(" + expr(n.e->args[0]) + ", 0, " + n.E + ")";
}
std::string Emitter::op_ToInt(const Node &n) {
  return "fx_trunc_int(" + operand(n, n.e->args[0], 0) + ", " + exp_of(n, 0) + ")";
}

std::string Emitter::op_Select(const Node &n) {
  const ir::Expr *e = n.e;
  const std::string c = expr(e->args[0]);
  ++cond_depth_; // each arm is evaluated only on its outcome
  const std::string a = n.real ? operand(n, e->args[1], 0) : expr(e->args[1]);
  const std::string b = n.real ? operand(n, e->args[2], 1) : expr(e->args[2]);
  --cond_depth_;
  return "(" + c + " ? " + a + " : " + b + ")";
}

std::string Emitter::op_Assume(const Node &n) {
  // checked at the operand's own price, before it is brought to the assumed range's price
  // (the operand's text is made where it is used: a text made and dropped would count as an
  // evaluation for reuse), between the grid points that enclose [lo, hi] (a fixed value
  // rounded to the point just past a bound off the grid keeps the assumption, as the exact
  // value may be at the bound)
  const scale::Align &al = n.al;
  const std::string lo = std::to_string(al.lo_raw), hi = std::to_string(al.hi_raw);
  const ir::Expr *x = n.e->args[0];
  if (al.form == scale::Form::AssumeWide) {
    // a product or quotient computed at the assumed range's price: assumed on the wide
    // value, then narrowed
    const std::string num = operand(n, x->args[0], 0), den = operand(n, x->args[1], 1);
    const std::string q = std::string("fx_narrow(fx_assume64(") + (x->op == ir::Op::Div ? "fx_div_wide(" : "fx_mul_wide(") +
                          num + ", " + den + ", " + std::to_string(al.shift) + "), " + lo + ", " + hi + "))";
    return shift(q, std::to_string(al.check_exp), n.E);
  }
  if (n.wide) {
    const std::string chk = "fx_assume64(" + operand(n, x, 0) + ", INT64_C(" + lo + "), INT64_C(" + hi + "))";
    return wshift(chk, std::to_string(al.check_exp), n.E, true, true);
  }
  const std::string chk = "fx_assume(" + operand(n, x, 0) + ", INT32_C(" + lo + "), INT32_C(" + hi + "))";
  return shift(chk, std::to_string(al.check_exp), n.E);
}

std::string Emitter::op_Call(const Node &n) {
  const ir::Expr *e = n.e;
  std::string s = e->callee->name + "(";
  size_t ai = 0, ri = 0;
  for (size_t i = 0; i < e->callee->params.size(); ++i) {
    const ir::Var *p = e->callee->params[i];
    s += i ? ", " : "";
    if (p->is_ref) {
      const std::string lv = lvalue(e->ref_args[ri++]);
      // a whole pointer parameter passes on as it is
      s += lv.size() > 3 && lv.rfind("(*", 0) == 0 && lv.back() == ')' && lv.find('[') == std::string::npos
               ? lv.substr(2, lv.size() - 3)
               : "&" + lv;
    } else {
      const ir::Expr *a = e->args[ai++];
      if (a->type == ir::Scalar::Real)
        s += to_key(rescale(expr(a), a, std::to_string(expr_exp(a)), wide(a)), expr_exp(a), key_of_cell(p, 0), wide(a));
      else
        s += expr(a);
    }
  }
  s += ")";
  if (!n.real)
    return s;
  return from_key(s, key_of_result(e->callee), expr_exp(e), n.wide);
}

void Emitter::stmt(const ir::Stmt *s, int depth, std::ostringstream &o) {
  const std::string ind(2 * depth, ' ');
  if (recording_) {
    // the nodes a simple statement (or an if's condition) evaluates every time it runs; none
    // where a call of the statement writes through a reference (the order is the callee's)
    std::vector<const ir::Expr *> *saved = rec_;
    std::vector<const ir::Expr *> nodes;
    const bool simple = s->kind != ir::Stmt::For && s->kind != ir::Stmt::Block;
    rec_ = simple ? &nodes : nullptr;
    if (s->kind == ir::Stmt::If) { // the condition only: the branches record their own
      (void)expr(s->cond);
      rec_ = nullptr;
    }
    stmt_text(s, depth, o);
    rec_ = saved;
    if (!nodes.empty() && !writes_by_calls(s))
      recs_[s->id] = nodes;
    return;
  }
  reuse_before(s, ind, o);
  promote_before(s, ind, o);
  stmt_text(s, depth, o);
  promote_after(s, ind, o);
  reuse_after(s);
}

void Emitter::stmt_text(const ir::Stmt *s, int depth, std::ostringstream &o) {
  const std::string ind(2 * depth, ' ');
  const std::string lc = loc_comment(s->loc);
  auto keys_of_stmt = [&](const ir::Stmt *st) {
    std::vector<int> keys;
    for (auto it = r_.stores.lower_bound({st->id, -1}); it != r_.stores.end() && it->first.first == st->id; ++it)
      keys.push_back(it->first.second);
    return keys;
  };
  switch (s->kind) {
  case ir::Stmt::Assign: {
    const std::string lv = lvalue(s->lhs);
    if (s->lhs.type->scalar != ir::Scalar::Real) {
      o << ind << lc << " " << lv << " = " << expr(s->value) << ";\n";
      return;
    }
    const std::vector<int> keys = keys_of_stmt(s);
    if (keys.empty()) {
      o << ind << lc << " /* never executed */\n";
      return;
    }
    if (!pow2_key(keys[0])) {
      o << ind << lc << " " << lv << " = " << to_key(expr(s->value), expr_exp(s->value), keys[0], wide(s->value)) << ";\n";
      return;
    }
    o << ind << lc << " " << lv << " = " << rescale(expr(s->value), s->value, place_exp(s->lhs, keys), wide_key(keys[0]))
      << ";\n";
    return;
  }
  case ir::Stmt::Copy:
    o << ind << lc << " " << lvalue(s->lhs) << " = " << lvalue(s->src) << ";\n";
    return;
  case ir::Stmt::Decl: {
    if (!read_vars_.count(s->var)) { // a constant folded into its uses (b0 of a biquad), or unused
      o << ind << lc << " /* " << s->var->name << ": folded into its uses */\n";
      return;
    }
    o << ind << lc << " " << type_decl(s->var->type, s->var->name, s->var->annot.wide) << ";\n";
    if (s->value) {
      ir::Place p;
      p.root = s->var;
      p.type = s->var->type;
      const std::vector<int> keys = keys_of_stmt(s);
      if (s->var->type->scalar != ir::Scalar::Real)
        o << ind << s->var->name << " = " << expr(s->value) << ";\n";
      else if (!keys.empty() && !pow2_key(keys[0]))
        o << ind << s->var->name << " = " << to_key(expr(s->value), expr_exp(s->value), keys[0], wide(s->value)) << ";\n";
      else if (!keys.empty())
        o << ind << s->var->name << " = " << rescale(expr(s->value), s->value, place_exp(p, keys), wide_key(keys[0]))
          << ";\n";
    }
    return;
  }
  case ir::Stmt::For:
    if (!recording_ && unrolled(s)) {
      // each iteration a block of its own (its locals are its own), the induction variable
      // a constant in it
      o << ind << lc << " /* for " << s->var->name << " from " << s->from << (s->step > 0 ? " below " : " above ")
        << s->to << " by " << s->step << ", unrolled */\n";
      for (int64_t v = s->from; s->step > 0 ? v < s->to : v > s->to; v += s->step) {
        bound_[s->var] = v;
        o << ind << "{ /* " << s->var->name << " = " << v << " */\n";
        for (const ir::Stmt *b : s->body)
          stmt(b, depth + 1, o);
        o << ind << "}\n";
      }
      bound_.erase(s->var);
      return;
    }
    o << ind << lc << " for (int32_t " << s->var->name << " = " << s->from << "; " << s->var->name
      << (s->step > 0 ? " < " : " > ") << s->to << "; " << s->var->name << " += " << s->step << ") {\n";
    for (const ir::Stmt *b : s->body)
      stmt(b, depth + 1, o);
    o << ind << "}\n";
    return;
  case ir::Stmt::If:
    o << ind << lc << " if (" << expr(s->cond) << ") {\n";
    for (const ir::Stmt *b : s->body)
      stmt(b, depth + 1, o);
    if (!s->other.empty()) {
      o << ind << "} else {\n";
      for (const ir::Stmt *b : s->other)
        stmt(b, depth + 1, o);
    }
    o << ind << "}\n";
    return;
  case ir::Stmt::Return:
    if (!s->value) {
      o << ind << lc << " return;\n";
    } else if (s->value->type == ir::Scalar::Real) {
      o << ind << lc << " return " << to_key(expr(s->value), expr_exp(s->value), key_of_result(cur_), wide(s->value))
        << ";\n";
    } else {
      o << ind << lc << " return " << expr(s->value) << ";\n";
    }
    return;
  case ir::Stmt::CallStmt: o << ind << lc << " (void)" << expr(s->value) << ";\n"; return;
  case ir::Stmt::Relate: // a fact for the analysis (verify's reference run rejects trials breaking it), no code
    o << ind << lc << " /* fx::assume: a relation the analysis relies on; not computed here */\n";
    return;
  case ir::Stmt::Block:
    o << ind << "{\n";
    for (const ir::Stmt *b : s->body)
      stmt(b, depth + 1, o);
    o << ind << "}\n";
    return;
  }
}

namespace {
// The variables an expression tree reads (loads, indices, places bound to references).
void reads_of(const ir::Expr *e, std::set<const ir::Var *> &out);
void reads_of(const ir::Expr *e, std::set<const ir::Var *> &out) { reads(e, out); }
void reads_of(const ir::Place &p, std::set<const ir::Var *> &out) { reads(p, out); }
void reads_of(const std::vector<const ir::Stmt *> &body, std::set<const ir::Var *> &out) {
  for (const ir::Stmt *s : body) {
    reads_of(s->value, out);
    reads_of(s->cond, out);
    reads_of(s->lhs, out);
    if (s->kind == ir::Stmt::Copy) {
      out.insert(s->src.root);
      reads_of(s->src, out);
    }
    if (s->kind == ir::Stmt::Assign || s->kind == ir::Stmt::Copy)
      out.insert(s->lhs.root); // a later store keeps the variable
    if (s->kind == ir::Stmt::For)
      out.insert(s->var);
    reads_of(s->body, out);
    reads_of(s->other, out);
  }
}
} // namespace

void Emitter::function(const ir::Function *f, std::ostringstream &c, std::ostringstream &h) {
  cur_ = f;
  ref_params_agree(f);
  read_vars_.clear();
  reads_of(f->body, read_vars_);
  std::string sig = (f->ret ? (f->ret_annot.wide ? "int64_t " : "int32_t ") : "void ") + f->name + "(";
  for (size_t i = 0; i < f->params.size(); ++i) {
    const ir::Var *p = f->params[i];
    sig += i ? ", " : "";
    if (p->is_ref) // (*name)[3] for an array; *name for a scalar (parentheses there are noise)
      sig += std::string(p->is_const ? "const " : "") +
             type_decl(p->type, p->type->kind == ir::Type::ArrayT ? "(*" + p->name + ")" : "*" + p->name, p->annot.wide);
    else
      sig += (p->annot.wide ? "int64_t " : "int32_t ") + p->name;
  }
  if (f->params.empty())
    sig += "void";
  sig += ")";
  // (*s) for a struct reads oddly: use a plain pointer for struct parameters
  for (const ir::Var *p : f->params)
    if (p->is_ref && p->type->kind == ir::Type::StructT) {
      const std::string from = "struct " + p->type->st->name + " (*" + p->name + ")";
      const size_t at = sig.find(from);
      if (at != std::string::npos)
        sig.replace(at, from.size(), "struct " + p->type->st->name + " *" + p->name);
    }
  std::string ret_price;
  if (f->ret && f->ret->scalar == ir::Scalar::Real) {
    const int k = key_of_result(f);
    if (k >= 0)
      ret_price = " /* returns at price " + scale::price_str(plan_.keys[k]) + " */";
  }
  h << loc_comment(f->loc) << (f->is_kernel ? " /* kernel */" : "") << ret_price << "\n" << sig << ";\n";
  if (f->is_kernel) {
    std::string iface;
    for (const ir::Var *p : f->params)
      if (p->type->kind != ir::Type::StructT)
        iface += interface(c_name(f->name + "_" + p->name), ir::without_index(m_.values().info(m_.values().cell(p, 0)).name),
                           cells_of(p));
    if (f->ret && f->ret->scalar == ir::Scalar::Real)
      iface += interface(c_name(f->name + "_return"), f->name + "'s result", {key_of_result(f)});
    if (!iface.empty())
      h << "/* the interface of " << f->name << ": prices (the value of one LSB; raw = value / price, rounded as the "
        << "target rounds) */\n" << iface;
    h << "\n";
  }
  c << loc_comment(f->loc) << "\n" << sig << " {\n";
  for (const ir::Var *p : f->params)
    c << "  (void)" << p->name << ";\n";
  // first pass: the texts (Reuse.cpp); second: the code, with the values computed once
  text_.clear();
  key_.clear();
  place_text_.clear();
  parent_.clear();
  recs_.clear();
  recording_ = quiet_ = true;
  {
    // what the first pass uses is not what the code uses (unrolled, a table is not read)
    const std::set<std::string> tables = used_tables_;
    const std::set<const ir::Var *> globals = used_globals_;
    std::ostringstream scratch;
    for (const ir::Stmt *s : f->body)
      stmt(s, 1, scratch);
    used_tables_ = tables;
    used_globals_ = globals;
  }
  recording_ = quiet_ = false;
  plan_reuse(f);
  if (!opt_.reuse) {
    temps_before_.clear();
    temps_after_.clear();
    promotions_.clear();
  }
  for (const ir::Stmt *s : f->body)
    stmt(s, 1, c);
  c << "}\n\n";
}


} // namespace fx::emit
