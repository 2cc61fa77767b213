// S-expressions with source positions: the first stage of PDDL parsing.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "ff/error.h"
#include "ff/limits.h"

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

// Reading section by section. on_section receives each list directly inside the top-level list
// whose head is a keyword (":action", ":init", ...) when it closes, with the top-level list as
// read so far; the section is then dropped from the tree. Inside a section headed `streamed`,
// each list goes to on_item as soon as it closes and is dropped too: a large (:init ...) is never
// held whole. The budget (may be null) is charged for the nodes held and ticked per token.
struct SExprStream {
  std::function<void(const SExpr& root, const SExpr& section)> on_section;
  const char* streamed = nullptr;
  std::function<void(const SExpr& item)> on_item;
  Budget* budget = nullptr;
};

// Reads exactly one top-level list; comments (';' to end of line) are skipped, symbols lower-cased.
// Input that does not start with '(' and bytes other than printable ASCII and white space are
// refused without being quoted. Nesting deeper than kMaxNesting is refused, so hostile input
// cannot exhaust the stack later.
constexpr int kMaxNesting = 1000;
SExpr read_sexpr(const std::string& text, const std::string& file, const SExprStream& stream = {});

}  // namespace ff::pddl
