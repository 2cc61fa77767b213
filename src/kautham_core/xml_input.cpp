#include "xml_input.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "error.h"

namespace kautham {

std::string where(const tinyxml2::XMLElement* e) { return "line " + std::to_string(e->GetLineNum()) + ", <" + e->Name() + ">"; }

std::string text_of(const tinyxml2::XMLElement* e) { return e->GetText() ? e->GetText() : ""; }

namespace {
std::atomic<std::uintmax_t> max_file_size_{kDefaultMaxFileSize};

std::string size_text(std::uintmax_t bytes) {
  if (bytes < (1u << 20)) return std::to_string(bytes) + " bytes";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  return text;
}
}  // namespace

void set_max_file_size(std::uintmax_t bytes) { max_file_size_ = bytes; }
std::uintmax_t max_file_size() { return max_file_size_; }

void require_regular_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::regular) {
    const std::uintmax_t size = fs::file_size(path, error);
    if (!error && size > max_file_size_)
      throw Error(path, "", "is " + size_text(size) + ", more than the " + size_text(max_file_size_) + " a file may have (the size limit, ~max_file_size_mb)");
    return;
  }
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
