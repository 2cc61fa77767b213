#include "sexpr.h"

#include <cctype>

namespace ff::pddl {

SExpr read_sexpr(const std::string& text, const std::string& file) {
  std::vector<SExpr> open;  // lists being read, innermost last
  SExpr result;
  bool have_result = false;
  int line = 1, column = 1;
  size_t i = 0;
  auto here = [&] { return Location{file, line, column}; };
  auto advance = [&] {
    if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
    ++i;
  };
  while (i < text.size()) {
    char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') advance();
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) { advance(); continue; }
    if (have_result) throw Error(here(), "unexpected text after the closing ')' of the definition");
    if (c == '(') {
      if (static_cast<int>(open.size()) >= kMaxNesting)
        throw Error(here(), "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
      SExpr list;
      list.is_list = true;
      list.where = here();
      open.push_back(std::move(list));
      advance();
    } else if (c == ')') {
      if (open.empty()) throw Error(here(), "unmatched ')'");
      SExpr done = std::move(open.back());
      open.pop_back();
      if (open.empty()) { result = std::move(done); have_result = true; }
      else open.back().items.push_back(std::move(done));
      advance();
    } else {
      SExpr symbol;
      symbol.where = here();
      // A '?' inside a symbol starts a new one: "aircraft?a" is "aircraft" then "?a", as in IPC files.
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '(' &&
             text[i] != ')' && text[i] != ';' && !(text[i] == '?' && !symbol.atom.empty())) {
        symbol.atom += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
        advance();
      }
      if (open.empty()) throw Error(symbol.where, "expected '(' before '" + symbol.atom + "'");
      open.back().items.push_back(std::move(symbol));
    }
  }
  if (!open.empty()) {
    const Location& o = open.back().where;
    throw Error(here(), "unexpected end of file: the '(' at line " + std::to_string(o.line) + ", column " +
                            std::to_string(o.column) + " is never closed");
  }
  if (!have_result) throw Error(Location{file, line, column}, "empty file: expected '(define ...)'");
  return result;
}

}  // namespace ff::pddl
