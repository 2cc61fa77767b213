// Reading numbers from Kautham's XML files (problems, control sets, task files), with errors that
// name the file, the line and the element. One helper for every reader.
#pragma once
#include <tinyxml2.h>

#include <cstdint>
#include <string>
#include <vector>

namespace kautham {

// "line 12, <Home>"
std::string where(const tinyxml2::XMLElement* e);
// Every whitespace-separated word of `text` as a finite number; throws naming file and place.
std::vector<double> parse_numbers(const std::string& text, const std::string& file, const std::string& place);
// The attribute as one finite number; `fallback` when absent and not required.
double number_attribute(const tinyxml2::XMLElement* e, const char* name, const std::string& file, bool required, double fallback = 0);
// Text of an element, "" when it has none.
std::string text_of(const tinyxml2::XMLElement* e);
// Files are read only when they are regular files: a FIFO would block the reader for ever and a
// device never end; and only up to max_file_size() bytes, refused before reading (a 2 GB URDF or
// mesh would hold the reader for minutes and gigabytes). Throws kautham::Error saying why not.
void require_regular_file(const std::string& path);
// The size limit of every file read (problems, URDFs, meshes, control sets, task files),
// process-wide: default 256 MiB (kautham_node's ~max_file_size_mb).
constexpr std::uintmax_t kDefaultMaxFileSize = 256u << 20;
void set_max_file_size(std::uintmax_t bytes);
std::uintmax_t max_file_size();
// The whole text of a regular file.
std::string read_text_file(const std::string& path);
// Input quoted in a message: at most a short printable excerpt, so that no file is disclosed
// through an error and no control character reaches a log.
std::string excerpt(const std::string& input, size_t max_length = 32);

}  // namespace kautham
