// Lexer.cpp: see Lexer.h.
#include "ir/Lexer.h"

#include <cctype>

namespace fx::ir::text {

std::vector<Tok> lex(llvm::StringRef s) {
  std::vector<Tok> out;
  unsigned line = 1, col = 1;
  size_t i = 0;
  bool space = true;
  auto adv = [&](size_t n) {
    for (size_t k = 0; k < n && i < s.size(); ++k, ++i) {
      if (s[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
  };
  auto is_ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      adv(1);
      space = true;
      continue;
    }
    if (c == ';') {
      while (i < s.size() && s[i] != '\n')
        adv(1);
      space = true;
      continue;
    }
    Tok t;
    t.line = line;
    t.col = col;
    t.space_before = space;
    space = false;
    const size_t start = i;
    const bool sign = c == '-' && i + 1 < s.size() &&
                      (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '.' ||
                       s.substr(i + 1).startswith("inf"));
    if (std::isdigit(static_cast<unsigned char>(c)) || sign || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      size_t j = i + (sign ? 1 : 0);
      if (s.substr(j).startswith("inf")) {
        j += 3;
        t.kind = Tok::Real;
      } else {
        t.kind = Tok::Int;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])))
          ++j;
        if (j < s.size() && s[j] == '.') {
          t.kind = Tok::Real;
          ++j;
          while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])))
            ++j;
        }
        if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
          size_t k = j + 1;
          if (k < s.size() && (s[k] == '+' || s[k] == '-'))
            ++k;
          if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
            t.kind = Tok::Real;
            j = k;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])))
              ++j;
          }
        }
      }
      t.text = s.substr(start, j - start).str();
      adv(j - start);
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      for (;;) {
        while (j < s.size() && is_ident(s[j]))
          ++j;
        if (j + 2 < s.size() && s[j] == ':' && s[j + 1] == ':' && (std::isalpha(static_cast<unsigned char>(s[j + 2])) || s[j + 2] == '_'))
          j += 2; // a qualified name: Outer::Inner
        else
          break;
      }
      t.kind = Tok::Ident;
      t.text = s.substr(start, j - start).str();
      adv(j - start);
    } else if (c == '"') {
      size_t j = i + 1;
      std::string v;
      while (j < s.size() && s[j] != '"' && s[j] != '\n') {
        if (s[j] == '\\' && j + 1 < s.size())
          ++j;
        v += s[j++];
      }
      if (j >= s.size() || s[j] != '"')
        throw Fail{t.line, t.col, "a string without its closing quote"};
      t.kind = Tok::String;
      t.text = v;
      adv(j + 1 - start);
    } else if (c == '-' && i + 1 < s.size() && s[i + 1] == '>') {
      t.kind = Tok::Punct;
      t.text = "->";
      adv(2);
    } else if (std::string("(){}[],:=.@").find(c) != std::string::npos) {
      t.kind = Tok::Punct;
      t.text = std::string(1, c);
      adv(1);
    } else {
      throw Fail{t.line, t.col, std::string("unexpected character '") + c + "'"};
    }
    out.push_back(std::move(t));
  }
  Tok end;
  end.line = line;
  end.col = col;
  end.space_before = true;
  out.push_back(end);
  return out;
}

} // namespace fx::ir::text
