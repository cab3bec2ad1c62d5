// Parser.h: the textual IR read back (the form ir::print writes), so that every stage can be
// tested on IR directly, without Clang, and an IR file can be analysed and emitted like a
// source file (`fxscale analyze FILE.fxir`).
//
// The located form (print with PrintOptions::locations, `fxscale analyze --dump-ir=located`)
// parses into the module it was printed from: print(parse(text)) == text. A hand-written
// file without `file` lines has its nodes located in itself, so findings point into it.
// Grammar (one item or statement per line; `;` starts a comment; `@line:col` right after
// a node is its location, ` @line:col` after a statement the statement's):
//   file N "path"
//   struct S { field: type [range(lo, hi)] [price(p)] [wide] ... }
//   global t: real[3] = {0.5, 0.25, 0.125}
//   draw kernel "qualified::draw_function"
//   kernel|func f ["qual::name"]([ref|cref|const] p: type [annotations], ...) -> type|void [annotations] {
//     var [const] x: type [annotations] [= expr]
//     place = expr            place = copy place
//     for i = FROM to TO step STEP {      if expr {  } else {      block {
//     return [expr]           call f(expr, ref place)
//   }
//   expr: 1.0 (real), 1 (int), true/false, place (a load), op(args) for an operation of
//   Ops.def, assume(expr, lo, hi), call f(...); place: var{.field|[int expr]}.
// Every error is a ParseError at the line and column of the text where it is found: a
// syntax error, an unknown name, a type that does not match (operands, assignments, calls,
// returns, conditions), a malformed annotation or loop, a constant table of the wrong size.
#ifndef FX_IR_PARSER_H
#define FX_IR_PARSER_H

#include "ir/IR.h"

#include "llvm/ADT/StringRef.h"
#include "llvm/Support/Error.h"

#include <memory>
#include <string>

namespace fx::ir {

class ParseError : public llvm::ErrorInfo<ParseError> {
public:
  static char ID;
  ParseError(std::string path, unsigned line, unsigned col, std::string message)
      : path(std::move(path)), line(line), col(col), message(std::move(message)) {}
  // "path:line:col: error: message", as a compiler says it
  void log(llvm::raw_ostream &os) const override;
  std::error_code convertToErrorCode() const override { return llvm::inconvertibleErrorCode(); }
  std::string path;
  unsigned line, col;
  std::string message;
};

// Parse the text of an IR file; `path` names it in errors (and locates the nodes of a file
// without `file` lines).
llvm::Expected<std::unique_ptr<Module>> parse(llvm::StringRef text, const std::string &path);

} // namespace fx::ir

#endif // FX_IR_PARSER_H
