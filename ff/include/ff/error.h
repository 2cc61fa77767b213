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

// A token of the input for a message: in quotes, cut to 40 characters, so that a message never
// carries a file's contents (the lexer admits only printable ASCII into tokens).
inline std::string quoted(const std::string& token) {
  constexpr size_t kMax = 40;
  if (token.size() <= kMax) return "'" + token + "'";
  return "'" + token.substr(0, kMax) + "...' (" + std::to_string(token.size()) + " characters)";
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
