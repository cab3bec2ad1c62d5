// Lexer.h: the tokens of the textual IR (ir/Parser.h), for the parser only. A token knows
// its line and column and whether space precedes it: `x@3:4` (a node's location, attached)
// and `x @3:4` (a statement's) differ only in that.
#ifndef FX_IR_LEXER_H
#define FX_IR_LEXER_H

#include "llvm/ADT/StringRef.h"

#include <string>
#include <vector>

namespace fx::ir::text {

struct Tok {
  enum Kind { Ident, Int, Real, String, Punct, End } kind = End;
  std::string text;
  unsigned line = 0, col = 0;
  bool space_before = false; // whitespace (or a line break) between it and the token before
};

struct Fail {
  unsigned line, col;
  std::string message;
};

// The tokens of a text, ending with Tok::End; a character outside the grammar, or a string
// without its closing quote, is a Fail at its position.
std::vector<Tok> lex(llvm::StringRef s);

} // namespace fx::ir::text

#endif // FX_IR_LEXER_H
