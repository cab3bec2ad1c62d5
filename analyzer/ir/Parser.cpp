// Parser.cpp: the textual IR read back (see Parser.h). The tokens of ir/Lexer.h, then
// recursive descent over the whole text: the top-level items first (structs, globals, draw
// hooks, function signatures; a body is skipped to its closing brace), then the struct
// layouts, then the bodies, so a struct or a function may be used before the line that
// defines it. The first error ends the parse (inside, a Fail unwinds to parse()).
#include "ir/Parser.h"
#include "ir/ParserImpl.h"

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

namespace parser {

void Parser::file() {
  const Tok &k = next();
  const long long n = integer("the file's number");
  if (n != static_cast<long long>(m_.files.size()))
    fail(k, "file " + std::to_string(n) + " out of order (expected file " + std::to_string(m_.files.size()) + ")");
  m_.files.push_back(string("the file's path"));
}

const Type *Parser::type() {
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

Annot Parser::annotations() {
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

void Parser::struct_def() {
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
const Type *Parser::forward_type() {
  if (peek().kind == Tok::Ident && !is("real") && !is("int") && !is("bool") && !structs_.count(peek().text)) {
    m_.structs.push_back(std::make_unique<StructType>());
    StructType *st = m_.structs.back().get();
    st->name = peek().text;
    structs_[st->name] = st;
  }
  return type();
}

// Offsets and sizes once every struct is known (a struct containing itself is an error).
void Parser::layout() {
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

void Parser::global() {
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

void Parser::draw() {
  const Tok &k = next();
  DrawHook h;
  h.kernel = ident("the kernel's name");
  h.qual_name = string("the draw function's qualified name");
  h.loc = node_loc(k);
  m_.draws.push_back(h);
}

std::pair<Function *, size_t> Parser::function_header() {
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

} // namespace parser

llvm::Expected<std::unique_ptr<Module>> parse(llvm::StringRef text, const std::string &path) {
  auto m = std::make_unique<Module>();
  try {
    parser::Parser p(text::lex(text), *m, path);
    p.module();
  } catch (const text::Fail &f) {
    return llvm::make_error<ParseError>(path, f.line, f.col, f.message);
  }
  if (m->kernels().empty())
    return llvm::make_error<ParseError>(path, 1, 1, "no kernel in the file (nothing to analyse)");
  return m;
}

} // namespace fx::ir
