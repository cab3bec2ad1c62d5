// Printer.cpp: the textual form of the IR, for tests, `fxscale analyze --dump-ir` and the
// IR parser (Parser.h reads it back).
//
// Deterministic: files, structs, globals, draw hooks and functions in module order; one
// statement per line. The plain form puts a statement's source line in a trailing comment;
// the located form (PrintOptions::locations) writes every node's location as `@line:col`
// (`@file:line:col` outside file 0) after it, so the parsed module is the printed one.
// Example (plain):
//   kernel f(ref s: S) -> void {
//     s.x = add(s.x, 1.0)   ; line 7
//   }
// Real constants always show a '.' or an exponent (1.0, not 1): an integer constant is an
// int, true and false are bools.
#include "ir/IR.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace fx::ir {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A real number as a real literal of the text: never confused with an integer.
std::string real_num(double v) {
  if (std::isnan(v))
    return "nan";
  if (std::isinf(v))
    return v < 0 ? "-inf" : "inf";
  std::string s = num(v);
  if (s.find_first_of(".en") == std::string::npos)
    s += ".0";
  return s;
}

// A type as C writes it: the element, then the dimensions outermost first (real[2][3]).
std::string type_str(const Type *t) {
  if (!t)
    return "void";
  std::string dims;
  for (; t->kind == Type::ArrayT; t = t->elem)
    dims += "[" + std::to_string(t->length) + "]";
  if (t->kind == Type::StructT)
    return t->st->name + dims;
  return (t->scalar == Scalar::Real ? "real" : t->scalar == Scalar::Int ? "int" : "bool") + dims;
}

class Printer {
public:
  explicit Printer(const PrintOptions &opt) : opt_(opt) {}
  std::ostringstream os;

  // A node's location in the located form ("" in the plain form, or where unknown).
  std::string at(SrcLoc l) const {
    if (!opt_.locations || !l.valid())
      return "";
    return "@" + (l.file != 0 ? std::to_string(l.file) + ":" : std::string()) + std::to_string(l.line) + ":" +
           std::to_string(l.col);
  }

  std::string annot(const Annot &a) const {
    std::string s;
    if (a.has_range)
      s += " range(" + num(a.lo) + ", " + num(a.hi) + ")" + at(a.range_loc);
    if (a.has_price)
      s += " price(" + num(a.price) + ")" + at(a.price_loc);
    if (a.wide)
      s += " wide" + at(a.wide_loc);
    return s;
  }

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

  std::string expr(const Expr *e) { return node(e) + at(e->loc); }

  std::string node(const Expr *e) {
    switch (e->op) {
    case Op::Const:
      if (e->type == Scalar::Real)
        return real_num(e->value);
      if (e->type == Scalar::Bool)
        return e->value != 0 ? "true" : "false";
      return std::to_string(static_cast<long long>(e->value));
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
    case Op::Assume: return "assume(" + expr(e->args[0]) + ", " + num(e->lo) + ", " + num(e->hi) + ")";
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

  // One statement line: its text, its location (the located form: after the text, before an
  // opening brace; the plain form: the line in a trailing comment), and the brace.
  void line(int depth, const std::string &text, SrcLoc loc, bool opens = false) {
    os << std::string(2 * depth, ' ') << text;
    if (opt_.locations) {
      const std::string l = at(loc);
      os << (l.empty() ? "" : " " + l) << (opens ? " {" : "");
    } else {
      os << (opens ? " {" : "");
      if (loc.valid())
        os << "   ; line " << loc.line;
    }
    os << '\n';
  }
  void close(int depth, const char *text = "}") { os << std::string(2 * depth, ' ') << text << '\n'; }

  std::string var(const Var *v) { return v->name + at(v->loc); }

  void stmt(const Stmt *s, int d) {
    switch (s->kind) {
    case Stmt::Assign: line(d, place(s->lhs) + " = " + expr(s->value), s->loc); break;
    case Stmt::Copy: line(d, place(s->lhs) + " = copy " + place(s->src), s->loc); break;
    case Stmt::Decl:
      line(d, std::string("var ") + (s->var->is_const ? "const " : "") + var(s->var) + ": " + type_str(s->var->type) +
                  annot(s->var->annot) + (s->value ? " = " + expr(s->value) : ""),
           s->loc);
      break;
    case Stmt::For:
      line(d, "for " + var(s->var) + " = " + std::to_string(s->from) + " to " + std::to_string(s->to) + " step " +
                  std::to_string(s->step),
           s->loc, true);
      stmts(s->body, d + 1);
      close(d);
      break;
    case Stmt::If:
      line(d, "if " + expr(s->cond), s->loc, true);
      stmts(s->body, d + 1);
      if (!s->other.empty()) {
        close(d, "} else {");
        stmts(s->other, d + 1);
      }
      close(d);
      break;
    case Stmt::Return: line(d, s->value ? "return " + expr(s->value) : "return", s->loc); break;
    case Stmt::CallStmt: line(d, expr(s->value), s->loc); break;
    case Stmt::Relate: line(d, "relate " + expr(s->relation), s->loc); break;
    case Stmt::Block:
      line(d, "block", s->loc, true);
      stmts(s->body, d + 1);
      close(d);
      break;
    }
  }

  void module(const Module &m) {
    if (opt_.locations)
      for (size_t i = 0; i < m.files.size(); ++i) {
        os << "file " << i << " \"";
        for (char c : m.files[i])
          os << (c == '"' || c == '\\' ? "\\" : "") << c;
        os << "\"\n";
      }
    for (auto &st : m.structs) {
      os << "struct " << st->name << at(st->loc) << " {\n";
      for (const Field &f : st->fields)
        os << "  " << f.name << at(f.loc) << ": " << type_str(f.type) << annot(f.annot) << "\n";
      os << "}\n";
    }
    for (const Var *g : m.globals) {
      os << "global " << var(g) << ": " << type_str(g->type) << " = {";
      for (size_t i = 0; i < g->init.size(); ++i)
        os << (i ? ", " : "") << real_num(g->init[i]);
      os << "}\n";
    }
    for (const DrawHook &h : m.draws)
      os << "draw " << h.kernel << " \"" << h.qual_name << "\"" << at(h.loc) << "\n";
    for (auto &f : m.functions) {
      if (!f->defined)
        continue;
      os << (f->is_kernel ? "kernel " : "func ") << f->name << at(f->loc);
      if (!f->qual_name.empty() && f->qual_name != f->name)
        os << " \"" << f->qual_name << "\"";
      os << "(";
      for (size_t i = 0; i < f->params.size(); ++i) {
        const Var *v = f->params[i];
        os << (i ? ", " : "") << (v->is_ref ? (v->is_const ? "cref " : "ref ") : v->is_const ? "const " : "")
           << var(v) << ": " << type_str(v->type) << annot(v->annot);
      }
      os << ") -> " << type_str(f->ret) << annot(f->ret_annot) << " {\n";
      stmts(f->body, 1);
      os << "}\n";
    }
  }

private:
  PrintOptions opt_;
};

} // namespace

std::string print(const Module &m, const PrintOptions &opt) {
  Printer p(opt);
  p.module(m);
  return p.os.str();
}

} // namespace fx::ir
