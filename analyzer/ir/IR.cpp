// IR.cpp: type construction, node allocation and cell naming of the IR.
#include "ir/IR.h"
#include "ir/Values.h"

#include <cstdio>
#include <cstdlib>

#include <sstream>

namespace fx::ir {

const OpInfo &op_info(Op op) {
  static const OpInfo table[] = {
#define FX_OP(E, name, arity, kind, source, runtime) {name, arity, OpKind::kind, source, runtime},
#include "ir/Ops.def"
  };
  return table[static_cast<int>(op)];
}

int64_t Type::cells() const {
  switch (kind) {
  case ScalarT: return 1;
  case ArrayT: return length * elem->cells();
  case StructT: return st->cells;
  }
  return 0;
}

const Type *Module::scalar(Scalar s) {
  for (auto &t : types_)
    if (t->kind == Type::ScalarT && t->scalar == s)
      return t.get();
  auto t = std::make_unique<Type>();
  t->kind = Type::ScalarT;
  t->scalar = s;
  types_.push_back(std::move(t));
  return types_.back().get();
}

const Type *Module::array_of(const Type *elem, int64_t n) {
  for (auto &t : types_)
    if (t->kind == Type::ArrayT && t->elem == elem && t->length == n)
      return t.get();
  auto t = std::make_unique<Type>();
  t->kind = Type::ArrayT;
  t->elem = elem;
  t->length = n;
  types_.push_back(std::move(t));
  return types_.back().get();
}

const Type *Module::struct_type(const StructType *st) {
  for (auto &t : types_)
    if (t->kind == Type::StructT && t->st == st)
      return t.get();
  auto t = std::make_unique<Type>();
  t->kind = Type::StructT;
  t->st = st;
  types_.push_back(std::move(t));
  return types_.back().get();
}

Var *Module::new_var() {
  vars_.push_back(std::make_unique<Var>());
  vars_.back()->id = static_cast<int>(vars_.size()) - 1;
  return vars_.back().get();
}

Expr *Module::new_expr(Op op, Scalar type, SrcLoc loc) {
  exprs_.push_back(std::make_unique<Expr>());
  Expr *e = exprs_.back().get();
  e->id = static_cast<int>(exprs_.size()) - 1;
  e->op = op;
  e->type = type;
  e->loc = loc;
  return e;
}

Stmt *Module::new_stmt(Stmt::Kind kind, SrcLoc loc) {
  stmts_.push_back(std::make_unique<Stmt>());
  Stmt *s = stmts_.back().get();
  s->id = static_cast<int>(stmts_.size()) - 1;
  s->kind = kind;
  s->loc = loc;
  return s;
}

Module::Module() = default;
Module::~Module() = default;

const Values &Module::values() const {
  if (!values_)
    values_ = std::make_unique<Values>(*this);
  return *values_;
}

std::vector<const Function *> Module::kernels() const {
  std::vector<const Function *> out;
  for (auto &f : functions)
    if (f->is_kernel && f->defined)
      out.push_back(f.get());
  return out;
}

std::string Module::loc_str(SrcLoc l) const {
  if (!l.valid())
    return "<unknown>";
  std::ostringstream os;
  os << files[l.file] << ':' << l.line << ':' << l.col;
  return os.str();
}

// Walk down the type to the cell; the name restarts at every struct boundary, so the
// result names the innermost struct's field.
CellInfo describe_cell(const Var *root, int64_t cell) {
  CellInfo info;
  std::string prefix = root->kind == Var::Global
                           ? root->name
                           : (root->owner ? root->owner->name + "::" : std::string()) + root->name;
  std::string path;
  const Annot *annot = &root->annot;
  SrcLoc loc = root->loc;
  const Type *t = root->type;
  while (t->kind != Type::ScalarT) {
    if (t->kind == Type::ArrayT) {
      const int64_t per = t->elem->cells();
      path += "[" + std::to_string(cell / per) + "]";
      cell %= per;
      t = t->elem;
      continue;
    }
    const StructType *st = t->st;
    const Field *f = &st->fields.back();
    for (const Field &fd : st->fields)
      if (cell >= fd.offset && cell < fd.offset + fd.type->cells()) {
        f = &fd;
        break;
      }
    prefix = st->name + "::" + f->name;
    path.clear();
    annot = &f->annot;
    loc = f->loc;
    cell -= f->offset;
    t = f->type;
  }
  info.name = prefix + path;
  info.annot = annot;
  info.scalar = t->scalar;
  info.decl_loc = loc;
  return info;
}

void each_stmt(const std::vector<const Stmt *> &body, const std::function<void(const Stmt *)> &fn) {
  std::vector<const Stmt *> todo(body.begin(), body.end());
  while (!todo.empty()) {
    const Stmt *s = todo.back();
    todo.pop_back();
    fn(s);
    todo.insert(todo.end(), s->body.begin(), s->body.end());
    todo.insert(todo.end(), s->other.begin(), s->other.end());
  }
}
void each_stmt(const Module &m, const std::function<void(const Stmt *)> &fn) {
  for (auto &f : m.functions)
    each_stmt(f->body, fn);
}

std::map<int, const Expr *> assigned_values(const Module &m) {
  std::map<int, const Expr *> out;
  each_stmt(m, [&](const Stmt *s) {
    if ((s->kind == Stmt::Assign || s->kind == Stmt::Decl) && s->value)
      out[s->id] = s->value;
  });
  return out;
}

namespace {
const Expr *non_polynomial(const Expr *e) {
  switch (e->op) {
  case Op::Const:
  case Op::Load: return nullptr;
  case Op::Neg:
  case Op::ToReal:
  case Op::Add:
  case Op::Sub:
  case Op::Mul:
    for (const Expr *a : e->args)
      if (const Expr *bad = non_polynomial(a))
        return bad;
    return nullptr;
  default: return e;
  }
}
} // namespace

const Expr *non_relation(const Expr *e) {
  switch (e->op) {
  case Op::And:
    if (const Expr *bad = non_relation(e->args[0]))
      return bad;
    return non_relation(e->args[1]);
  case Op::Lt:
  case Op::Le:
  case Op::Gt:
  case Op::Ge:
    if (e->args[0]->type == Scalar::Bool || e->args[1]->type == Scalar::Bool)
      return e;
    if (const Expr *bad = non_polynomial(e->args[0]))
      return bad;
    return non_polynomial(e->args[1]);
  default: return e;
  }
}

void collect_locals(const std::vector<const Stmt *> &body, std::vector<const Var *> &out) {
  for (const Stmt *s : body) {
    if ((s->kind == Stmt::Decl || s->kind == Stmt::For) && s->var)
      out.push_back(s->var);
    collect_locals(s->body, out);
    collect_locals(s->other, out);
  }
}

std::string shortest(double v) {
  char b[40];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    if (std::strtod(b, nullptr) == v)
      break;
  }
  return b;
}

bool natural_less(const std::string &a, const std::string &b) {
  size_t i = 0, j = 0;
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      size_t ie = i, je = j;
      while (ie < a.size() && digit(a[ie]))
        ++ie;
      while (je < b.size() && digit(b[je]))
        ++je;
      // compare by value: strip leading zeros, then the longer run is larger
      size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0')
        ++is;
      while (js + 1 < je && b[js] == '0')
        ++js;
      if (ie - is != je - js)
        return ie - is < je - js;
      const int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0)
        return c < 0;
      if (ie - i != je - j) // equal values: fewer leading zeros first
        return ie - i < je - j;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j])
      return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

} // namespace fx::ir
