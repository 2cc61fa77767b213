#include "task_file.h"

#include <tinyxml2.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <filesystem>
#include <fstream>

#include "error.h"
#include "xml_input.h"

namespace kautham {

namespace {
// A robot or link index: a whole number in [0, INT_MAX], in digits (as task_file.rng's xsd:int); 0 when absent.
int index_attribute(const tinyxml2::XMLElement* e, const char* name, const std::string& path) {
  const char* text = e->Attribute(name);
  if (!text) return 0;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  while (end != text && std::isspace(static_cast<unsigned char>(*end))) ++end;
  if (end == text || *end || errno || v < 0 || v > std::numeric_limits<int>::max())
    throw Error(path, where(e), std::string("attribute '") + name + "' must be a whole number from 0, found " + excerpt(text));
  return static_cast<int>(v);
}

std::string number_text(double v) {  // the shortest text that reads back as the same double
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}
}  // namespace

TaskFile read_task_file(const std::string& path) {
  require_regular_file(path);
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(path, doc.ErrorLineNum() ? "line " + std::to_string(doc.ErrorLineNum()) : "", "cannot read the task file: " + std::string(doc.ErrorName()));
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "Task") throw Error(path, root ? where(root) : "", "expected the root element <Task>");
  TaskFile task;
  task.name = root->Attribute("name") ? root->Attribute("name") : "";
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "Initialstate") {
      if (e != root->FirstChildElement()) throw Error(path, where(e), "<Initialstate> comes once, before every Transit and Transfer");
      for (const tinyxml2::XMLElement* o = e->FirstChildElement(); o; o = o->NextSiblingElement()) {
        if (std::string(o->Name()) != "Object" || !o->Attribute("object")) throw Error(path, where(o), "expected <Object object=\"NAME\">");
        const std::vector<double> p = parse_numbers(text_of(o), path, where(o));
        if (p.size() != 7) throw Error(path, where(o), "a pose needs 7 numbers (x y z ax ay az angle), found " + std::to_string(p.size()));
        std::array<double, 7> pose;
        std::copy(p.begin(), p.end(), pose.begin());
        task.objects.push_back({o->Attribute("object"), pose});
      }
    } else if (tag == "Transit" || tag == "Transfer") {
      TaskSegment s;
      s.kind = tag;
      if (tag == "Transfer") {
        if (!e->Attribute("object")) throw Error(path, where(e), "missing attribute 'object'");
        s.object = e->Attribute("object");
        s.robot = index_attribute(e, "robot", path);
        s.link = index_attribute(e, "link", path);
      }
      for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::string(c->Name()) != "Conf") throw Error(path, where(c), "expected <Conf>");
        s.rows.push_back(parse_numbers(text_of(c), path, where(c)));
        if (s.rows.back().empty()) throw Error(path, where(c), "a <Conf> needs numbers (a configuration), found none");
      }
      task.segments.push_back(std::move(s));
    } else {
      throw Error(path, where(e), "unknown element: expected Initialstate, Transit or Transfer");
    }
  }
  return task;
}

void write_task_file(const std::string& path, const TaskFile& task) {
  auto numbers = [](auto begin, auto end) {
    std::string text = " ";
    for (auto it = begin; it != end; ++it) text += number_text(*it) + ' ';
    return text;
  };
  tinyxml2::XMLPrinter xml;  // escapes names
  xml.PushHeader(false, true);
  xml.OpenElement("Task");
  xml.PushAttribute("name", task.name.c_str());
  xml.OpenElement("Initialstate");
  for (const auto& [name, pose] : task.objects) {
    xml.OpenElement("Object");
    xml.PushAttribute("object", name.c_str());
    xml.PushText(numbers(pose.begin(), pose.end()).c_str());
    xml.CloseElement();
  }
  xml.CloseElement();
  for (const TaskSegment& s : task.segments) {
    xml.OpenElement(s.kind.c_str());
    if (s.kind == "Transfer") {
      xml.PushAttribute("object", s.object.c_str());
      xml.PushAttribute("robot", s.robot);
      xml.PushAttribute("link", s.link);
    }
    for (const std::vector<double>& row : s.rows) {
      xml.OpenElement("Conf");
      xml.PushText(numbers(row.begin(), row.end()).c_str());
      xml.CloseElement();
    }
    xml.CloseElement();
  }
  xml.CloseElement();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << xml.CStr();
    if (!f) {
      std::remove(tmp.c_str());
      throw Error(path, "", "cannot write the task file");
    }
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace kautham
