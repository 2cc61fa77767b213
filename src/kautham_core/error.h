// The one error type of the motion core: what went wrong, and where (file, element or line).
#pragma once
#include <stdexcept>
#include <string>

namespace kautham {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  // "file: <element>: what" (line numbers when the XML parser gives them).
  Error(const std::string& file, const std::string& where, const std::string& what)
      : std::runtime_error(file + (where.empty() ? "" : ": " + where) + ": " + what) {}
};

}  // namespace kautham
