// Printer.cpp: the textual form of the IR, for tests and `fxscale analyze --dump-ir`.
//
// Deterministic: structs, globals and functions in module order; one statement per line;
// a statement's source line as a trailing comment. Example:
//   kernel f(ref s: S) {
//     s.x = add(load s.x, const 1)   ; line 7
//   }
#include "ir/IR.h"

#include <cstdio>
#include <sstream>

namespace fx::ir {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string type_str(const Type *t) {
  if (!t)
    return "void";
  switch (t->kind) {
  case Type::ScalarT:
    return t->scalar == Scalar::Real ? "real" : t->scalar == Scalar::Int ? "int" : "bool";
  case Type::ArrayT: return type_str(t->elem) + "[" + std::to_string(t->length) + "]";
  case Type::StructT: return t->st->name;
  }
  return "?";
}

std::string annot_str(const Annot &a) {
  std::string s;
  if (a.has_range)
    s += " range(" + num(a.lo) + ", " + num(a.hi) + ")";
  if (a.has_price)
    s += " price(" + num(a.price) + ")";
  return s;
}

class Printer {
public:
  std::ostringstream os;

  std::string place(const Place &p) {
    std::string s = p.root->name;
    const Type *t = p.root->type;
    for (const PathStep &st : p.path) {
      if (st.field >= 0) {
        const Field &f = t->st->fields[st.field];
        s += "." + f.name;
        t = f.type;
      } else {
        s += "[" + expr(st.index) + "]";
        t = t->elem;
      }
    }
    return s;
  }

  std::string expr(const Expr *e) {
    switch (e->op) {
    case Op::Const: return e->type == Scalar::Real ? num(e->value) : std::to_string((long long)e->value);
    case Op::Load: return place(e->place);
    case Op::Call: {
      std::string s = "call " + e->callee->name + "(";
      size_t ai = 0, ri = 0;
      for (size_t i = 0; i < e->callee->params.size(); ++i) {
        if (i)
          s += ", ";
        s += e->callee->params[i]->is_ref ? "ref " + place(e->ref_args[ri++]) : expr(e->args[ai++]);
      }
      return s + ")";
    }
    case Op::Assume:
      return "assume(" + expr(e->args[0]) + ", " + num(e->lo) + ", " + num(e->hi) + ")";
    default: break;
    }
    std::string s = std::string(op_name(e->op)) + "(";
    for (size_t i = 0; i < e->args.size(); ++i)
      s += (i ? ", " : "") + expr(e->args[i]);
    return s + ")";
  }

  void stmts(const std::vector<const Stmt *> &body, int depth) {
    for (const Stmt *s : body)
      stmt(s, depth);
  }

  void line(int depth, const std::string &text, SrcLoc loc) {
    os << std::string(2 * depth, ' ') << text;
    if (loc.valid())
      os << "   ; line " << loc.line;
    os << '\n';
  }

  void stmt(const Stmt *s, int d) {
    switch (s->kind) {
    case Stmt::Assign: line(d, place(s->lhs) + " = " + expr(s->value), s->loc); break;
    case Stmt::Copy: line(d, place(s->lhs) + " = copy " + place(s->src), s->loc); break;
    case Stmt::Decl:
      line(d, "var " + s->var->name + ": " + type_str(s->var->type) + annot_str(s->var->annot) +
                  (s->value ? " = " + expr(s->value) : ""),
           s->loc);
      break;
    case Stmt::For:
      line(d, "for " + s->var->name + " = " + std::to_string(s->from) + " to " +
                  std::to_string(s->to) + " step " + std::to_string(s->step) + " {",
           s->loc);
      stmts(s->body, d + 1);
      line(d, "}", {});
      break;
    case Stmt::If:
      line(d, "if " + expr(s->cond) + " {", s->loc);
      stmts(s->body, d + 1);
      if (!s->other.empty()) {
        line(d, "} else {", {});
        stmts(s->other, d + 1);
      }
      line(d, "}", {});
      break;
    case Stmt::Return: line(d, s->value ? "return " + expr(s->value) : "return", s->loc); break;
    case Stmt::CallStmt: line(d, expr(s->value), s->loc); break;
    case Stmt::Block:
      line(d, "{", s->loc);
      stmts(s->body, d + 1);
      line(d, "}", {});
      break;
    }
  }
};

} // namespace

std::string print(const Module &m) {
  Printer p;
  for (auto &st : m.structs) {
    p.os << "struct " << st->name << " {\n";
    for (const Field &f : st->fields)
      p.os << "  " << f.name << ": " << type_str(f.type) << annot_str(f.annot) << "\n";
    p.os << "}\n";
  }
  for (const Var *g : m.globals)
    p.os << "global " << g->name << ": " << type_str(g->type) << " (" << g->init.size()
         << " cells)\n";
  for (auto &f : m.functions) {
    if (!f->defined)
      continue;
    p.os << (f->is_kernel ? "kernel " : "func ") << f->name << "(";
    for (size_t i = 0; i < f->params.size(); ++i) {
      const Var *v = f->params[i];
      p.os << (i ? ", " : "") << (v->is_ref ? (v->is_const ? "cref " : "ref ") : "") << v->name
           << ": " << type_str(v->type) << annot_str(v->annot);
    }
    p.os << ") -> " << type_str(f->ret) << annot_str(f->ret_annot) << " {\n";
    p.stmts(f->body, 1);
    p.os << "}\n";
  }
  return p.os.str();
}

} // namespace fx::ir
