#include "sexpr.h"

namespace ff::pddl {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
// Symbols are printable ASCII: whatever else a file holds is refused, never echoed back.
bool is_symbol_char(char c) { return c > ' ' && c < 127 && c != '(' && c != ')' && c != ';'; }

size_t count_nodes(const SExpr& e) {
  size_t n = 1;
  for (const SExpr& c : e.items) n += count_nodes(c);
  return n;
}

bool is_section(const SExpr& e) { return !e.items.empty() && !e.items[0].is_list && e.items[0].atom[0] == ':'; }

}  // namespace

SExpr read_sexpr(const std::string& text, const std::string& file, const SExprStream& stream) {
  Budget* const budget = stream.budget;
  // A node's own size plus a share of its parent's item array: what the held tree costs.
  constexpr size_t kNodeBytes = 2 * sizeof(SExpr);
  auto dropped = [&](const SExpr& e) { if (budget) budget->release(count_nodes(e) * kNodeBytes); };
  std::vector<SExpr> open;  // lists being read, innermost last
  SExpr result;
  bool have_result = false, seen_token = false;
  int line = 1, column = 1;
  size_t i = 0;
  const size_t n = text.size();
  auto here = [&] { return Location{file, line, column}; };
  auto place = [&](SExpr& e) {
    e.file = &file;
    e.line = line;
    e.column = column;
    if (budget) {
      budget->tick("parsing");
      budget->charge(kNodeBytes, "parsing");
    }
  };
  while (i < n) {
    const char c = text[i];
    if (c == '\n') { ++line; column = 1; ++i; continue; }
    if (is_space(c)) { ++column; ++i; continue; }
    if (c == ';') {
      while (i < n && text[i] != '\n') { ++i; ++column; }
      continue;
    }
    if (!seen_token && c != '(')
      throw Error(here(), "does not look like PDDL: expected '(define ...)' at the start of the file");
    seen_token = true;
    if (have_result) throw Error(here(), "unexpected text after the closing ')' of the definition");
    if (c == '(') {
      if (static_cast<int>(open.size()) >= kMaxNesting)
        throw Error(here(), "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
      SExpr list;
      list.is_list = true;
      place(list);
      open.push_back(std::move(list));
      ++i;
      ++column;
    } else if (c == ')') {
      if (open.empty()) throw Error(here(), "unmatched ')'");
      SExpr done = std::move(open.back());
      open.pop_back();
      if (open.empty()) {
        result = std::move(done);
        have_result = true;
      } else if (open.size() == 1 && stream.on_section && is_section(done)) {
        stream.on_section(open[0], done);
        dropped(done);
      } else if (open.size() == 2 && stream.on_item && open[1].items.size() == 1 && is_section(open[1]) &&
                 stream.streamed && open[1].items[0].atom == stream.streamed && done.is_list) {
        stream.on_item(done);
        dropped(done);
      } else {
        open.back().items.push_back(std::move(done));
      }
      ++i;
      ++column;
    } else if (!is_symbol_char(c)) {
      static const char kHex[] = "0123456789abcdef";
      const unsigned char b = static_cast<unsigned char>(c);
      throw Error(here(), std::string("unexpected byte 0x") + kHex[b >> 4] + kHex[b & 15] +
                              ": PDDL is ASCII text (names of printable characters)");
    } else {
      // A '?' inside a symbol starts a new one: "aircraft?a" is "aircraft" then "?a", as in IPC files.
      size_t end = i + 1;
      while (end < n && is_symbol_char(text[end]) && text[end] != '?') ++end;
      SExpr symbol;
      place(symbol);
      symbol.atom.assign(text, i, end - i);
      for (char& ch : symbol.atom)
        if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
      column += static_cast<int>(end - i);
      i = end;
      open.back().items.push_back(std::move(symbol));
    }
  }
  if (!open.empty()) {
    const SExpr& o = open.back();
    throw Error(here(), "unexpected end of file: the '(' at line " + std::to_string(o.line) + ", column " +
                            std::to_string(o.column) + " is never closed");
  }
  if (!have_result) throw Error(here(), "empty file: expected '(define ...)'");
  return result;
}

}  // namespace ff::pddl
