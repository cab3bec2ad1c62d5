// ParserBody.cpp: the textual IR's function bodies (see Parser.h, ParserImpl.h): statements,
// places and expressions, each checked for its type where it is read.
#include "ir/ParserImpl.h"

#include <cmath>
#include <cstdlib>
#include <functional>

namespace fx::ir::parser {

void Parser::body(Function *f) {
  cur_ = f;
  scopes_.assign(1, {});
  for (const Var *v : f->params)
    scopes_.back()[v->name] = v;
  expect("{");
  f->body = block();
}

const Var *Parser::lookup(const Tok &at, const std::string &name) {
  for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
    if (auto it = s->find(name); it != s->end())
      return it->second;
  if (auto it = globals_.find(name); it != globals_.end())
    return it->second;
  fail(at, "unknown variable '" + name + "'");
}

void Parser::declare(const Tok &at, const Var *v) {
  if (scopes_.back().count(v->name))
    fail(at, "'" + v->name + "' is declared twice in one block");
  scopes_.back()[v->name] = v;
}

// The statements up to the closing brace (consumed), in a scope of their own.
std::vector<const Stmt *> Parser::block() {
  scopes_.emplace_back();
  std::vector<const Stmt *> out;
  while (!is("}")) {
    if (peek().kind == Tok::End)
      fail(peek(), "expected '}' before the end of the file");
    out.push_back(stmt());
  }
  next();
  scopes_.pop_back();
  return out;
}

Place Parser::place() {
  const Tok &at = peek();
  Place p;
  p.root = lookup(at, ident("a variable"));
  const Type *t = p.root->type;
  for (;;) {
    if (is(".") && !peek().space_before) {
      next();
      const Tok &ft = peek();
      const std::string name = ident("a field");
      if (t->kind != Type::StructT)
        fail(ft, "'." + name + "' on a value that is not a struct");
      int idx = -1;
      for (size_t i = 0; i < t->st->fields.size(); ++i)
        if (t->st->fields[i].name == name)
          idx = static_cast<int>(i);
      if (idx < 0)
        fail(ft, "struct '" + t->st->name + "' has no field '" + name + "'");
      PathStep s;
      s.field = idx;
      p.path.push_back(s);
      t = t->st->fields[idx].type;
    } else if (is("[") && !peek().space_before) {
      const Tok &bt = next();
      if (t->kind != Type::ArrayT)
        fail(bt, "an index on a value that is not an array");
      PathStep s;
      s.index = expr();
      if (s.index->type != Scalar::Int)
        fail(bt, "an array index is an int, not " + a_scalar(s.index->type));
      expect("]");
      p.path.push_back(s);
      t = t->elem;
    } else {
      break;
    }
  }
  p.type = t;
  return p;
}

void Parser::want(const Tok &at, const Expr *e, Scalar s, const std::string &role) {
  if (e->type != s)
    fail(at, role + " is " + a_scalar(s) + ", not " + a_scalar(e->type));
}

const Expr *Parser::expr() {
  const Tok &at = peek();
  Expr *e = nullptr;
  if (at.kind == Tok::Int || at.kind == Tok::Real) {
    next();
    e = m_.new_expr(Op::Const, at.kind == Tok::Real ? Scalar::Real : Scalar::Int, {});
    e->value = std::strtod(at.text.c_str(), nullptr);
  } else if (is("true") || is("false")) {
    next();
    e = m_.new_expr(Op::Const, Scalar::Bool, {});
    e->value = at.text == "true" ? 1 : 0;
  } else if (is("call") && peek(1).kind == Tok::Ident && peek(1).space_before) {
    e = call();
  } else if (at.kind == Tok::Ident && is("(", 1) && !peek(1).space_before) {
    e = operation();
  } else if (at.kind == Tok::Ident) {
    const Place p = place();
    if (p.type->kind != Type::ScalarT)
      fail(at, "a whole struct or array used as a number (copy it, or pass it by reference)");
    e = m_.new_expr(Op::Load, p.type->scalar, {});
    e->place = p;
  } else {
    fail(at, "expected an expression, found " + what(at));
  }
  e->loc = node_loc(at);
  return e;
}

Expr *Parser::operation() {
  const Tok &at = next();
  int op = -1;
  for (int i = 0; i < kOpCount; ++i)
    if (at.text == op_name(static_cast<Op>(i)))
      op = i;
  const Op o = static_cast<Op>(op);
  if (op < 0 || o == Op::Const || o == Op::Load || o == Op::Call)
    fail(at, "unknown operation '" + at.text + "'");
  next(); // (
  std::vector<const Expr *> args;
  std::vector<Tok> starts;
  double lo = 0, hi = 0;
  if (o == Op::Assume) {
    starts.push_back(peek());
    args.push_back(expr());
    expect(",");
    lo = number("the assumed low bound");
    expect(",");
    hi = number("the assumed high bound");
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
      fail(at, "an assumed range needs finite bounds with lo <= hi");
  } else {
    while (!is(")")) {
      starts.push_back(peek());
      args.push_back(expr());
      if (!is(")"))
        expect(",");
    }
  }
  expect(")");
  const OpInfo &info = op_info(o);
  if (static_cast<int>(args.size()) != info.arity)
    fail(at, std::string("'") + info.name + "' takes " + std::to_string(info.arity) + " operand(s), not " +
                 std::to_string(args.size()));
  Scalar type = Scalar::Real;
  auto all = [&](Scalar s, const char *role) {
    for (size_t i = 0; i < args.size(); ++i)
      want(starts[i], args[i], s, role);
  };
  switch (info.kind) {
  case OpKind::Arith:
    type = args[0]->type;
    if (type == Scalar::Bool)
      fail(starts[0], std::string("arithmetic on a bool ('") + info.name + "')");
    all(type, "the other operand");
    break;
  case OpKind::Math: all(Scalar::Real, "an operand of a math function"); break;
  case OpKind::Compare:
    type = Scalar::Bool;
    all(args[0]->type, "the other operand of a comparison");
    break;
  case OpKind::Logic:
    type = Scalar::Bool;
    all(Scalar::Bool, "an operand of a logical operation");
    break;
  case OpKind::Convert:
    type = o == Op::ToReal ? Scalar::Real : Scalar::Int;
    want(starts[0], args[0], o == Op::ToReal ? Scalar::Int : Scalar::Real, "the operand");
    break;
  case OpKind::Special:
    if (o == Op::Assume) {
      want(starts[0], args[0], Scalar::Real, "an assumed value");
    } else { // select
      want(starts[0], args[0], Scalar::Bool, "a select's condition");
      type = args[1]->type;
      want(starts[2], args[2], type, "the other arm of a select");
    }
    break;
  case OpKind::Leaf: break;
  }
  Expr *e = m_.new_expr(o, type, {});
  e->args = args;
  e->lo = lo;
  e->hi = hi;
  return e;
}

Expr *Parser::call() {
  next();
  const Tok &at = peek();
  const std::string name = ident("the called function");
  auto it = functions_.find(name);
  if (it == functions_.end())
    fail(at, "unknown function '" + name + "'");
  const Function *f = it->second;
  Expr *e = m_.new_expr(Op::Call, f->ret ? f->ret->scalar : Scalar::Int, {});
  e->callee = f;
  expect("(");
  for (size_t i = 0; i < f->params.size(); ++i) {
    if (i)
      expect(",");
    const Var *p = f->params[i];
    const Tok &a = peek();
    if (p->is_ref) {
      expect("ref");
      const Place pl = place();
      if (pl.type != p->type)
        fail(a, "argument " + std::to_string(i + 1) + " of '" + name + "' does not have the parameter's type");
      if (!p->is_const && pl.root->is_const)
        fail(a, "argument " + std::to_string(i + 1) + " of '" + name + "' binds a read-only value to a writable reference");
      e->ref_args.push_back(pl);
    } else {
 if (is("ref") && peek(1).kind == Tok::Ident && peek(1).space_before)
        fail(a, "parameter " + std::to_string(i + 1) + " of '" + name + "' is passed by value");
      const Expr *v = expr();
      want(a, v, p->type->scalar, "argument " + std::to_string(i + 1) + " of '" + name + "'");
      e->args.push_back(v);
    }
  }
  if (!is(")"))
    fail(peek(), "'" + name + "' takes " + std::to_string(f->params.size()) + " argument(s)");
  next();
  return e;
}

void Parser::assignable(const Tok &at, const Place &p) {
  if (p.root->kind == Var::Global)
    fail(at, "'" + p.root->name + "' is a constant table");
  if (p.root->is_const)
    fail(at, "'" + p.root->name + "' is read-only");
}

// A word of the grammar that may also be a variable's name (a variable `block`, `call` or
// `var`): a keyword only where a place cannot follow (an assignment's '=', a field or an
// index attached to it).
bool Parser::keyword(const char *word) const {
  return is(word) && !is("=", 1) && !((is(".", 1) || is("[", 1)) && !peek(1).space_before);
}

const Stmt *Parser::stmt() {
  const Tok &at = peek();
  if (keyword("var")) {
    next();
    Var *v = m_.new_var();
    v->kind = Var::Local;
    v->owner = cur_;
    if (is("const") && peek(1).kind == Tok::Ident && !is(":", 1)) {
      next();
      v->is_const = true;
    }
    const Tok &nt = peek();
    v->name = ident("the variable's name");
    v->loc = node_loc(nt);
    expect(":");
    v->type = type();
    v->annot = annotations();
    const Expr *init = nullptr;
    if (is("=")) {
      next();
      const Tok &vt = peek();
      if (v->type->kind != Type::ScalarT)
        fail(vt, "a struct or array is declared without a value, then copied");
      init = expr();
      want(vt, init, v->type->scalar, "the initial value of '" + v->name + "'");
    }
    declare(nt, v);
    Stmt *s = m_.new_stmt(Stmt::Decl, stmt_loc(at));
    s->var = v;
    s->value = init;
    return s;
  }
  if (is("for")) {
    next();
    Var *v = m_.new_var();
    v->kind = Var::Local;
    v->owner = cur_;
    v->type = m_.scalar(Scalar::Int);
    const Tok &nt = peek();
    v->name = ident("the loop variable");
    v->loc = node_loc(nt);
    expect("=");
    const long long from = integer("the first value");
    expect("to");
    const long long to = integer("the bound");
    expect("step");
    const Tok &st = peek();
    const long long step = integer("the step");
    if (step == 0)
      fail(st, "a loop's step is not 0");
    if ((step > 0 && from > to) || (step < 0 && from < to))
      fail(st, "the loop runs away from its bound (from " + std::to_string(from) + " to " + std::to_string(to) +
                   " step " + std::to_string(step) + ")");
    Stmt *s = m_.new_stmt(Stmt::For, stmt_loc(at));
    s->var = v;
    s->from = from;
    s->to = to;
    s->step = step;
    expect("{");
    scopes_.emplace_back();
    declare(nt, v);
    s->body = block();
    scopes_.pop_back();
    return s;
  }
  if (is("if")) {
    next();
    const Tok &ct = peek();
    const Expr *c = expr();
    want(ct, c, Scalar::Bool, "a condition");
    Stmt *s = m_.new_stmt(Stmt::If, stmt_loc(at));
    s->cond = c;
    expect("{");
    s->body = block();
    if (is("else")) {
      next();
      expect("{");
      s->other = block();
    }
    return s;
  }
  if (keyword("block")) {
    next();
    Stmt *s = m_.new_stmt(Stmt::Block, stmt_loc(at));
    expect("{");
    s->body = block();
    return s;
  }
  if (is("return")) {
    next();
    const Expr *v = nullptr;
    if (peek().line == at.line && !is("}") && !(is("@") && peek().space_before)) {
      const Tok &vt = peek();
      v = expr();
      if (!cur_->ret)
        fail(vt, "'" + cur_->name + "' returns void");
      want(vt, v, cur_->ret->scalar, "the value '" + cur_->name + "' returns");
    } else if (cur_->ret) {
      fail(at, "'" + cur_->name + "' returns " + a_scalar(cur_->ret->scalar));
    }
    Stmt *s = m_.new_stmt(Stmt::Return, stmt_loc(at));
    s->value = v;
    return s;
  }
  if (keyword("relate")) {
    next();
    const Tok &ct = peek();
    const Expr *c = expr();
    want(ct, c, Scalar::Bool, "a relation");
    if (non_relation(c))
      fail(ct, "a relation is comparisons (<, <=, >, >=) of polynomials (+, -, *) joined by &&");
    Stmt *s = m_.new_stmt(Stmt::Relate, stmt_loc(at));
    s->relation = c;
    return s;
  }
  if (keyword("call")) {
    const Expr *c = expr();
    Stmt *s = m_.new_stmt(Stmt::CallStmt, stmt_loc(at));
    s->value = c;
    return s;
  }
  if (at.kind != Tok::Ident)
    fail(at, "expected a statement, found " + what(at));
  const Place lhs = place();
  expect("=");
  if (is("copy") && peek(1).kind == Tok::Ident && peek(1).space_before) {
    next();
    const Tok &st = peek();
    const Place src = place();
    if (lhs.type != src.type || lhs.type->kind == Type::ScalarT)
      fail(st, "a copy is of a whole struct or array of the destination's type");
    assignable(at, lhs);
    Stmt *s = m_.new_stmt(Stmt::Copy, stmt_loc(at));
    s->lhs = lhs;
    s->src = src;
    return s;
  }
  if (lhs.type->kind != Type::ScalarT)
    fail(at, "a whole struct or array is assigned with copy");
  assignable(at, lhs);
  const Tok &vt = peek();
  const Expr *v = expr();
  want(vt, v, lhs.type->scalar, "the value stored into '" + lhs.root->name + "'");
  Stmt *s = m_.new_stmt(Stmt::Assign, stmt_loc(at));
  s->lhs = lhs;
  s->value = v;
  return s;
}
} // namespace fx::ir::parser
