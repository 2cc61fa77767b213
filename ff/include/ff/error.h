// The one error type of the task planner: a message with the place it refers to.
#pragma once
#include <stdexcept>
#include <string>

namespace ff {

struct Location {
  std::string file;  // path, or "<domain>" / "<problem>" for text given directly
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;
};

// Input text for a message: cut to 40 characters ("..." marks the cut) and other bytes than
// printable ASCII shown as '?', so that a message never carries a file's contents (the PDDL lexer
// admits only printable ASCII into tokens; plan files and node requests may hold anything).
constexpr size_t kExcerptLength = 40;
inline std::string printable(const std::string& text, size_t length = kExcerptLength) {
  std::string out = text.substr(0, length);
  for (char& c : out)
    if (c < ' ' || c > '~') c = '?';
  return text.size() > length ? out + "..." : out;
}

// 'abc', or 'abcd...' (100001 characters) when cut.
inline std::string quoted(const std::string& token) {
  std::string q = "'" + printable(token) + "'";
  if (token.size() > kExcerptLength) q += " (" + std::to_string(token.size()) + " characters)";
  return q;
}

class Error : public std::runtime_error {
 public:
  Error(const Location& where, const std::string& what)
      : std::runtime_error(format(where, what)), where_(where), what_(what) {}
  const Location& where() const { return where_; }
  const std::string& reason() const { return what_; }

 private:
  static std::string format(const Location& w, const std::string& what) {
    if (w.line > 0) return w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": " + what;
    return w.file.empty() ? what : w.file + ": " + what;
  }
  Location where_;
  std::string what_;
};

}  // namespace ff
