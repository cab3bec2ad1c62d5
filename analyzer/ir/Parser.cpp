// Parser.cpp: the textual IR read back (see Parser.h). The tokens of ir/Lexer.h, then
// recursive descent over the whole text: the top-level items first (structs, globals, draw
// hooks, function signatures; a body is skipped to its closing brace), then the struct
// layouts, then the bodies, so a struct or a function may be used before the line that
// defines it. The first error ends the parse (inside, a Fail unwinds to parse()).
#include "ir/Parser.h"
#include "ir/Lexer.h"

#include "llvm/Support/raw_ostream.h"

#include <cerrno>
#include <functional>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <vector>

namespace fx::ir {

char ParseError::ID = 0;

void ParseError::log(llvm::raw_ostream &os) const {
  os << path << ":" << line << ":" << col << ": error: " << message;
}

namespace {

using text::Fail;
using text::Tok;

const char *scalar_name(Scalar s) { return s == Scalar::Real ? "real" : s == Scalar::Int ? "int" : "bool"; }
std::string a_scalar(Scalar s) { return std::string(s == Scalar::Int ? "an " : "a ") + scalar_name(s); }

class Parser {
public:
  Parser(std::vector<Tok> toks, Module &m, const std::string &path) : t_(std::move(toks)), m_(m), path_(path) {}

  void module() {
    // Whether the text names its files: if not, nodes without a location are located in it.
    for (size_t i = 0; i + 1 < t_.size(); ++i)
      if (t_[i].kind == Tok::Ident && t_[i].text == "file" && (i == 0 || t_[i - 1].line != t_[i].line))
        located_ = true;
    if (!located_)
      m_.files.push_back(path_);
    std::vector<std::pair<Function *, size_t>> bodies;
    while (peek().kind != Tok::End) {
      const Tok &k = peek();
      if (is("file"))
        file();
      else if (is("struct"))
        struct_def();
      else if (is("global"))
        global();
      else if (is("draw"))
        draw();
      else if (is("kernel") || is("func"))
        bodies.push_back(function_header());
      else
        fail(k, "expected 'file', 'struct', 'global', 'draw', 'kernel' or 'func', found '" + k.text + "'");
    }
    layout();
    for (auto &[f, at] : bodies) {
      p_ = at;
      body(f);
    }
  }

private:
  std::vector<Tok> t_;
  size_t p_ = 0;
  Module &m_;
  std::string path_;
  bool located_ = false;
  std::map<std::string, StructType *> structs_;
  std::set<std::string> defined_structs_;
  std::map<std::string, Function *> functions_;
  std::map<std::string, const Var *> globals_;
  std::vector<std::map<std::string, const Var *>> scopes_;
  Function *cur_ = nullptr;

  [[noreturn]] void fail(const Tok &t, const std::string &msg) { throw Fail{t.line, t.col, msg}; }
  const Tok &peek(size_t k = 0) const { return t_[std::min(p_ + k, t_.size() - 1)]; }
  bool is(const char *text, size_t k = 0) const {
    const Tok &t = peek(k);
    return (t.kind == Tok::Ident || t.kind == Tok::Punct) && t.text == text;
  }
  const Tok &next() {
    const Tok &t = peek();
    if (p_ < t_.size() - 1)
      ++p_;
    return t;
  }
  std::string what(const Tok &t) const { return t.kind == Tok::End ? "the end of the file" : "'" + t.text + "'"; }
  const Tok &expect(const char *text) {
    if (!is(text))
      fail(peek(), std::string("expected '") + text + "', found " + what(peek()));
    return next();
  }
  std::string ident(const char *role) {
    if (peek().kind != Tok::Ident)
      fail(peek(), std::string("expected ") + role + ", found " + what(peek()));
    return next().text;
  }
  long long integer(const char *role) {
    if (peek().kind != Tok::Int)
      fail(peek(), std::string("expected ") + role + " (an integer), found " + what(peek()));
    const Tok &t = next();
    errno = 0;
    const long long v = std::strtoll(t.text.c_str(), nullptr, 10);
    if (errno == ERANGE)
      fail(t, "the integer " + t.text + " is out of range");
    return v;
  }
  double number(const char *role) {
    if (peek().kind == Tok::Ident && (peek().text == "inf" || peek().text == "nan"))
      return next().text == "inf" ? INFINITY : NAN;
    if (peek().kind != Tok::Int && peek().kind != Tok::Real)
      fail(peek(), std::string("expected ") + role + " (a number), found " + what(peek()));
    return std::strtod(next().text.c_str(), nullptr);
  }
  std::string string(const char *role) {
    if (peek().kind != Tok::String)
      fail(peek(), std::string("expected ") + role + " (a quoted string), found " + what(peek()));
    return next().text;
  }

  // A node's location: `@line:col` or `@file:line:col` attached to what precedes it, or (a
  // file without `file` lines) where the node starts in this text.
  SrcLoc loc_after(const Tok &start, bool attached) {
    if (is("@") && peek().space_before != attached) {
      const Tok &at = next();
      long long a = integer("a line"), b = 0, c = -1;
      expect(":");
      b = integer("a column");
      if (is(":") && peek(1).kind == Tok::Int && !peek(1).space_before) {
        next();
        c = integer("a column");
      }
      SrcLoc l;
      l.file = c >= 0 ? static_cast<int>(a) : 0;
      l.line = static_cast<unsigned>(c >= 0 ? b : a);
      l.col = static_cast<unsigned>(c >= 0 ? c : b);
      if (l.file < 0 || l.file >= static_cast<int>(m_.files.size()))
        fail(at, "a location in file " + std::to_string(l.file) + ", which no 'file' line names");
      return l;
    }
    SrcLoc l;
    if (!located_) {
      l.file = 0;
      l.line = start.line;
      l.col = start.col;
    }
    return l;
  }
  SrcLoc node_loc(const Tok &start) { return loc_after(start, true); }
  SrcLoc stmt_loc(const Tok &start) { return loc_after(start, false); }

  void file() {
    const Tok &k = next();
    const long long n = integer("the file's number");
    if (n != static_cast<long long>(m_.files.size()))
      fail(k, "file " + std::to_string(n) + " out of order (expected file " + std::to_string(m_.files.size()) + ")");
    m_.files.push_back(string("the file's path"));
  }

  const Type *type() {
    const Tok &at = peek();
    const std::string name = ident("a type");
    const Type *t = nullptr;
    if (name == "real" || name == "int" || name == "bool") {
      t = m_.scalar(name == "real" ? Scalar::Real : name == "int" ? Scalar::Int : Scalar::Bool);
    } else {
      auto it = structs_.find(name);
      if (it == structs_.end())
        fail(at, "unknown type '" + name + "'");
      t = m_.struct_type(it->second);
    }
    std::vector<long long> dims;
    while (is("[")) {
      next();
      const Tok &d = peek();
      dims.push_back(integer("an array length"));
      if (dims.back() < 1 || dims.back() > (1LL << 24))
        fail(d, "an array length must be 1 to 2^24, not " + d.text);
      expect("]");
    }
    long long cells = 1;
    for (auto d = dims.rbegin(); d != dims.rend(); ++d) {
      t = m_.array_of(t, *d);
      cells *= *d;
      if (cells > (1LL << 24))
        fail(at, "a type of more than 2^24 cells");
    }
    return t;
  }

  Annot annotations() {
    Annot a;
    for (;;) {
      if (is("range") && is("(", 1)) {
        const Tok &k = next();
        if (a.has_range)
          fail(k, "a second range");
        next();
        a.lo = number("the range's low bound");
        expect(",");
        a.hi = number("the range's high bound");
        expect(")");
        if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.lo > a.hi)
          fail(k, "a range needs finite bounds with lo <= hi");
        a.has_range = true;
        a.range_loc = node_loc(k);
      } else if (is("price") && is("(", 1)) {
        const Tok &k = next();
        if (a.has_price)
          fail(k, "a second price");
        next();
        a.price = number("the price");
        expect(")");
        if (!std::isfinite(a.price) || !(a.price > 0))
          fail(k, "a price must be finite and positive");
        a.has_price = true;
        a.price_loc = node_loc(k);
      } else if (is("wide") && !is("(", 1) && !is(":", 1)) {
        const Tok &k = next();
        if (a.wide)
          fail(k, "a second wide");
        a.wide = true;
        a.wide_loc = node_loc(k);
      } else {
        return a;
      }
    }
  }

  void struct_def() {
    next();
    const Tok &at = peek();
    const std::string name = ident("the struct's name");
    StructType *st = nullptr;
    if (name == "real" || name == "int" || name == "bool" || name == "void")
      fail(at, "a struct named '" + name + "' (a type name of the textual IR)");
    if (defined_structs_.count(name))
      fail(at, "struct '" + name + "' is defined twice");
    defined_structs_.insert(name);
    if (auto it = structs_.find(name); it != structs_.end()) {
      st = it->second;
    } else {
      m_.structs.push_back(std::make_unique<StructType>());
      st = m_.structs.back().get();
      st->name = name;
      structs_[name] = st;
    }
    st->loc = node_loc(at);
    expect("{");
    std::set<std::string> names;
    while (!is("}")) {
      const Tok &f = peek();
      Field fl;
      fl.name = ident("a field's name");
      if (!names.insert(fl.name).second)
        fail(f, "field '" + fl.name + "' is declared twice");
      fl.loc = node_loc(f);
      expect(":");
      fl.type = forward_type();
      fl.annot = annotations();
      st->fields.push_back(fl);
    }
    next();
  }

  // A field's type may name a struct defined further down.
  const Type *forward_type() {
    if (peek().kind == Tok::Ident && !is("real") && !is("int") && !is("bool") && !structs_.count(peek().text)) {
      m_.structs.push_back(std::make_unique<StructType>());
      StructType *st = m_.structs.back().get();
      st->name = peek().text;
      structs_[st->name] = st;
    }
    return type();
  }

  // Offsets and sizes once every struct is known (a struct containing itself is an error).
  void layout() {
    for (auto &[name, st] : structs_)
      if (!defined_structs_.count(name))
        fail(peek(), "struct '" + name + "' is used but never defined");
    std::map<const StructType *, int> state; // 1: in progress, 2: done
    std::function<void(StructType *)> visit = [&](StructType *st) {
      if (state[st] == 2)
        return;
      if (state[st] == 1)
        throw Fail{st->loc.line, st->loc.col, "struct '" + st->name + "' contains itself"};
      state[st] = 1;
      int64_t off = 0;
      for (Field &f : st->fields) {
        const Type *e = f.type;
        while (e->kind == Type::ArrayT)
          e = e->elem;
        if (e->kind == Type::StructT)
          visit(const_cast<StructType *>(e->st));
        f.offset = off;
        off += f.type->cells();
      }
      st->cells = off;
      state[st] = 2;
    };
    for (auto &st : m_.structs)
      visit(st.get());
  }

  void global() {
    next();
    const Tok &at = peek();
    Var *g = m_.new_var();
    g->kind = Var::Global;
    g->name = ident("the table's name");
    g->is_const = true;
    g->loc = node_loc(at);
    if (globals_.count(g->name))
      fail(at, "table '" + g->name + "' is defined twice");
    expect(":");
    g->type = type();
    const Type *e = g->type;
    while (e->kind == Type::ArrayT)
      e = e->elem;
    if (e->kind != Type::ScalarT)
      fail(at, "a constant table holds numbers, not structs");
    expect("=");
    expect("{");
    while (!is("}")) {
      g->init.push_back(number("a table value"));
      if (!is("}"))
        expect(",");
    }
    next();
    if (static_cast<int64_t>(g->init.size()) != g->type->cells())
      fail(at, "table '" + g->name + "' has " + std::to_string(g->init.size()) + " values for " +
                   std::to_string(g->type->cells()) + " cells");
    globals_[g->name] = g;
    m_.globals.push_back(g);
  }

  void draw() {
    const Tok &k = next();
    DrawHook h;
    h.kernel = ident("the kernel's name");
    h.qual_name = string("the draw function's qualified name");
    h.loc = node_loc(k);
    m_.draws.push_back(h);
  }

  std::pair<Function *, size_t> function_header() {
    const bool kernel = next().text == "kernel";
    const Tok &at = peek();
    const std::string name = ident("the function's name");
    if (functions_.count(name))
      fail(at, "function '" + name + "' is defined twice");
    m_.functions.push_back(std::make_unique<Function>());
    Function *f = m_.functions.back().get();
    functions_[name] = f;
    f->name = name;
    f->is_kernel = kernel;
    f->defined = true;
    f->loc = node_loc(at);
    f->qual_name = peek().kind == Tok::String ? string("the qualified name") : name;
    expect("(");
    std::set<std::string> names;
    while (!is(")")) {
      Var *v = m_.new_var();
      v->kind = Var::Param;
      v->owner = f;
      if (is("ref") || is("cref")) {
        v->is_ref = true;
        v->is_const = next().text == "cref";
      } else if (is("const")) {
        next();
        v->is_const = true;
      }
      const Tok &pn = peek();
      v->name = ident("a parameter's name");
      if (!names.insert(v->name).second)
        fail(pn, "parameter '" + v->name + "' is declared twice");
      v->loc = node_loc(pn);
      expect(":");
      v->type = v->is_ref ? forward_type() : type(); // a struct is passed by reference
      if (!v->is_ref && v->type->kind != Type::ScalarT)
        fail(pn, "a struct or array parameter is passed by reference (ref or cref)");
      v->annot = annotations();
      f->params.push_back(v);
      if (!is(")"))
        expect(",");
    }
    next();
    expect("->");
    if (is("void")) {
      next();
    } else {
      const Tok &rt = peek();
      f->ret = type();
      if (f->ret->kind != Type::ScalarT)
        fail(rt, "a function returns a number (or void)");
    }
    f->ret_annot = annotations();
    const size_t body_at = p_;
    expect("{");
    for (int depth = 1; depth > 0;) { // the body waits until every signature is known
      if (peek().kind == Tok::End)
        fail(peek(), "function '" + name + "' has no closing '}'");
      const Tok &t = next();
      if (t.kind == Tok::Punct && t.text == "{")
        ++depth;
      else if (t.kind == Tok::Punct && t.text == "}")
        --depth;
    }
    return {f, body_at};
  }

  void body(Function *f) {
    cur_ = f;
    scopes_.assign(1, {});
    for (const Var *v : f->params)
      scopes_.back()[v->name] = v;
    expect("{");
    f->body = block();
  }

  const Var *lookup(const Tok &at, const std::string &name) {
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
      if (auto it = s->find(name); it != s->end())
        return it->second;
    if (auto it = globals_.find(name); it != globals_.end())
      return it->second;
    fail(at, "unknown variable '" + name + "'");
  }

  void declare(const Tok &at, const Var *v) {
    if (scopes_.back().count(v->name))
      fail(at, "'" + v->name + "' is declared twice in one block");
    scopes_.back()[v->name] = v;
  }

  // The statements up to the closing brace (consumed), in a scope of their own.
  std::vector<const Stmt *> block() {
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

  Place place() {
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

  void want(const Tok &at, const Expr *e, Scalar s, const std::string &role) {
    if (e->type != s)
      fail(at, role + " is " + a_scalar(s) + ", not " + a_scalar(e->type));
  }

  const Expr *expr() {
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

  Expr *operation() {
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

  Expr *call() {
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

  void assignable(const Tok &at, const Place &p) {
    if (p.root->kind == Var::Global)
      fail(at, "'" + p.root->name + "' is a constant table");
    if (p.root->is_const)
      fail(at, "'" + p.root->name + "' is read-only");
  }

  // A word of the grammar that may also be a variable's name (a variable `block`, `call` or
  // `var`): a keyword only where a place cannot follow (an assignment's '=', a field or an
  // index attached to it).
  bool keyword(const char *word) const {
    return is(word) && !is("=", 1) && !((is(".", 1) || is("[", 1)) && !peek(1).space_before);
  }

  const Stmt *stmt() {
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
};

} // namespace

llvm::Expected<std::unique_ptr<Module>> parse(llvm::StringRef text, const std::string &path) {
  auto m = std::make_unique<Module>();
  try {
    Parser p(text::lex(text), *m, path);
    p.module();
  } catch (const Fail &f) {
    return llvm::make_error<ParseError>(path, f.line, f.col, f.message);
  }
  if (m->kernels().empty())
    return llvm::make_error<ParseError>(path, 1, 1, "no kernel in the file (nothing to analyse)");
  return m;
}

} // namespace fx::ir
