#pragma once
// Writing tuned numbers back into a skills_typeN.xml: attribute values and whole <motion>
// elements are replaced in the text, so comments, order and every untouched number stay as they
// were. The tuners use it for --out; the result is validated by loading it again.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "behaviors/motion/skill_params.hpp"

namespace ssl::bench {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The skills file tuning starts from: $SSL_SKILLS_DIR's if set, else the shipped one.
inline std::string skills_file(int type) {
  const char* dir = std::getenv("SSL_SKILLS_DIR");
  return std::string(dir ? dir : SSL_SHIPPED_SKILLS_DIR) + "/skills_type" + std::to_string(type) + ".xml";
}

// Sets attribute `attr` of the first <element ...> to `value`, adding it if the element has none.
inline void set_attribute(std::string& xml, const std::string& element, const std::string& attr, double value) {
  const auto open = xml.find("<" + element + " ");
  if (open == std::string::npos) throw std::runtime_error("no <" + element + "> in the skills file");
  const auto close = xml.find('>', open);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", value);
  const auto at = xml.find(" " + attr + "=\"", open);
  if (at == std::string::npos || at > close) {  // an optional attribute the file leaves out
    const auto before = xml[close - 1] == '/' ? close - 1 : close;
    xml.insert(before, " " + attr + "=\"" + buf + "\"");
    return;
  }
  const auto begin = at + attr.size() + 3;
  const auto end = xml.find('"', begin);
  xml.replace(begin, end - begin, buf);
}

// Replaces the element that starts with `open_prefix` (e.g. `<motion name="get_up_front"`), from
// the start of its line through `close_tag`, with `element`.
inline void set_element(std::string& xml, const std::string& open_prefix, const std::string& close_tag,
                        const std::string& element) {
  const auto open = xml.find(open_prefix);
  if (open == std::string::npos) throw std::runtime_error("no " + open_prefix + " in the skills file");
  const auto line = xml.rfind('\n', open) + 1;
  const auto end = xml.find(close_tag, open) + close_tag.size();
  xml.replace(line, end - line, element);
}

inline void set_motion(std::string& xml, const std::string& name, const std::string& element) {
  set_element(xml, "<motion name=\"" + name + "\"", "</motion>", element);
}

// Validates by parsing, then writes through a temporary file and a rename.
inline void write_skills(const std::string& path, const std::string& xml) {
  behaviors::parse_skill_params(xml, path);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << xml;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename to " + path);
}

}  // namespace ssl::bench
