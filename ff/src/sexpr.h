// S-expressions with source positions: the first stage of PDDL parsing.
#pragma once
#include <string>
#include <vector>

#include "ff/error.h"

namespace ff::pddl {

struct SExpr {
  bool is_list = false;
  std::string atom;  // lower-cased symbol when !is_list
  std::vector<SExpr> items;
  // Position; the file name is shared (read_sexpr's argument, which must outlive the tree) rather
  // than copied into every token.
  const std::string* file = nullptr;
  int line = 0, column = 0;

  Location where() const { return Location{*file, line, column}; }
  bool is(const char* symbol) const { return !is_list && atom == symbol; }
  bool starts_with(const char* symbol) const { return is_list && !items.empty() && items[0].is(symbol); }
};

// Reads exactly one top-level list; comments (';' to end of line) are skipped, symbols lower-cased.
// Nesting deeper than kMaxNesting is refused, so hostile input cannot exhaust the stack later.
constexpr int kMaxNesting = 1000;
SExpr read_sexpr(const std::string& text, const std::string& file);

}  // namespace ff::pddl
