// ParserImpl.h: internal to ir/: the textual IR's recursive-descent parser (Parser.h), shared
// by Parser.cpp (the top-level items: files, structs, globals, draw hooks, signatures) and
// ParserBody.cpp (function bodies: statements, places, expressions).
#ifndef FX_IR_PARSERIMPL_H
#define FX_IR_PARSERIMPL_H

#include "ir/IR.h"
#include "ir/Lexer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fx::ir::parser {

using text::Fail;
using text::Tok;

inline const char *scalar_name(Scalar s) { return s == Scalar::Real ? "real" : s == Scalar::Int ? "int" : "bool"; }
inline std::string a_scalar(Scalar s) { return std::string(s == Scalar::Int ? "an " : "a ") + scalar_name(s); }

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

  void file();
  const Type *type();
  Annot annotations();
  void struct_def();
  // A field's type may name a struct defined further down.
  const Type *forward_type();
  // Offsets and sizes once every struct is known (a struct containing itself is an error).
  void layout();
  void global();
  void draw();
  std::pair<Function *, size_t> function_header();
  void body(Function *f);
  const Var *lookup(const Tok &at, const std::string &name);
  void declare(const Tok &at, const Var *v);
  // The statements up to the closing brace (consumed), in a scope of their own.
  std::vector<const Stmt *> block();
  Place place();
  void want(const Tok &at, const Expr *e, Scalar s, const std::string &role);
  const Expr *expr();
  Expr *operation();
  Expr *call();
  void assignable(const Tok &at, const Place &p);
  // A word of the grammar that may also be a variable's name (a variable `block`, `call` or
  // `var`): a keyword only where a place cannot follow (an assignment's '=', a field or an
  // index attached to it).
  bool keyword(const char *word) const;
  const Stmt *stmt();
};

} // namespace fx::ir::parser

#endif // FX_IR_PARSERIMPL_H
