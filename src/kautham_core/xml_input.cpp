#include "xml_input.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "error.h"

namespace kautham {

std::string where(const tinyxml2::XMLElement* e) { return "line " + std::to_string(e->GetLineNum()) + ", <" + e->Name() + ">"; }

std::string text_of(const tinyxml2::XMLElement* e) { return e->GetText() ? e->GetText() : ""; }

void require_regular_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::regular) return;
  const char* what = status.type() == fs::file_type::not_found ? "no such file"
                     : status.type() == fs::file_type::directory ? "a directory, not a file"
                     : status.type() == fs::file_type::fifo ? "a FIFO, not a regular file"
                     : status.type() == fs::file_type::block || status.type() == fs::file_type::character ? "a device, not a regular file"
                     : status.type() == fs::file_type::socket ? "a socket, not a regular file"
                                                              : "not a readable regular file";
  throw Error(path, "", what);
}

std::string read_text_file(const std::string& path) {
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw Error(path, "", "cannot be read");
  return text.str();
}

std::string excerpt(const std::string& input, size_t max_length) {
  std::string out;
  for (size_t i = 0; i < input.size() && out.size() < max_length; ++i) {
    const unsigned char c = static_cast<unsigned char>(input[i]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  return input.size() > max_length ? out + "..." : out;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& file, const std::string& place) {
  std::vector<double> values;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (*end || !std::isfinite(v)) throw Error(file, place, "expected numbers, found '" + excerpt(word) + "'");
    values.push_back(v);
  }
  return values;
}

double number_attribute(const tinyxml2::XMLElement* e, const char* name, const std::string& file, bool required, double fallback) {
  const char* text = e->Attribute(name);
  if (!text) {
    if (required) throw Error(file, where(e), std::string("missing attribute '") + name + "'");
    return fallback;
  }
  const std::vector<double> v = parse_numbers(text, file, where(e) + " attribute '" + name + "'");
  if (v.size() != 1) throw Error(file, where(e), std::string("attribute '") + name + "' must be one number");
  return v[0];
}

}  // namespace kautham
