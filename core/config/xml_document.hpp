#pragma once
// A configuration file that has been parsed and validated against its schema, read through
// typed accessors. Every accessor that fails throws ConfigError naming the file and line of
// the element, so readers of robot models, experiments and formations need no error plumbing.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/config/xml_schema.hpp"

struct _xmlDoc;
struct _xmlNode;

namespace ssl::core {

struct XmlLoadLimits {
  // Configuration files are hand-written and small; anything near this is a mistake (or an
  // attack) and is refused before parsing.
  std::size_t max_bytes = 8u << 20;
};

class XmlDocument;

// A view of one element; cheap to copy, keeps its document alive.
class XmlElement {
 public:
  std::string_view name() const;
  int line() const;
  const std::string& file() const;

  std::optional<XmlElement> find_child(std::string_view name) const;
  XmlElement child(std::string_view name) const;  // throws when missing
  // Child elements in document order; all of them when `name` is empty.
  std::vector<XmlElement> children(std::string_view name = {}) const;

  bool has_attribute(std::string_view name) const;
  std::optional<std::string> find_attribute(std::string_view name) const;
  std::string attribute(std::string_view name) const;  // throws when missing
  std::string text() const;                            // concatenated text content, trimmed

  // Typed attribute: bool, int, std::int64_t, float, double or std::string.
  template <class T>
  T get(std::string_view attr) const {
    return convert<T>(attribute(attr), attr);
  }
  template <class T>
  T get_or(std::string_view attr, T fallback) const {
    auto raw = find_attribute(attr);
    return raw ? convert<T>(*raw, attr) : fallback;
  }
  // Typed attribute that must lie in [lo, hi]; for limits the schema cannot express.
  template <class T>
  T get_in(std::string_view attr, T lo, T hi) const {
    static_assert(std::is_arithmetic_v<T>);
    T v = get<T>(attr);
    if (v < lo || v > hi) fail_range(attr, std::to_string(v), std::to_string(lo), std::to_string(hi));
    return v;
  }
  // The same, with a fallback when the attribute is absent (a present one must be in range).
  template <class T>
  T get_in_or(std::string_view attr, T lo, T hi, T fallback) const {
    return has_attribute(attr) ? get_in<T>(attr, lo, hi) : fallback;
  }
  template <class T>
  T text_as() const {
    return convert<T>(text(), {});
  }

  [[noreturn]] void fail(const std::string& message) const;

 private:
  friend class XmlDocument;
  XmlElement(std::shared_ptr<const void> owner, const std::string* file, _xmlNode* node)
      : owner_(std::move(owner)), file_(file), node_(node) {}

  template <class T>
  T convert(const std::string& raw, std::string_view attr) const;
  [[noreturn]] void fail_type(std::string_view attr, const std::string& raw, const char* expected) const;
  [[noreturn]] void fail_range(std::string_view attr, const std::string& value, const std::string& lo,
                               const std::string& hi) const;

  std::shared_ptr<const void> owner_;
  const std::string* file_;
  _xmlNode* node_;
};

class XmlDocument {
 public:
  // Reads, parses and validates; throws ConfigError with every problem found.
  static XmlDocument load(const std::filesystem::path& file, const XmlSchema& schema,
                          XmlLoadLimits limits = {});
  // Same, for text already in memory; `source_name` stands in for the file name in errors.
  static XmlDocument parse(std::string_view text, std::string source_name, const XmlSchema& schema,
                           XmlLoadLimits limits = {});

  XmlElement root() const;
  const std::string& file() const;

 private:
  struct State;
  explicit XmlDocument(std::shared_ptr<State> state) : state_(std::move(state)) {}
  std::shared_ptr<State> state_;
};

template <>
std::string XmlElement::convert<std::string>(const std::string& raw, std::string_view attr) const;
template <>
bool XmlElement::convert<bool>(const std::string& raw, std::string_view attr) const;
template <>
int XmlElement::convert<int>(const std::string& raw, std::string_view attr) const;
template <>
std::int64_t XmlElement::convert<std::int64_t>(const std::string& raw, std::string_view attr) const;
template <>
float XmlElement::convert<float>(const std::string& raw, std::string_view attr) const;
template <>
double XmlElement::convert<double>(const std::string& raw, std::string_view attr) const;

}  // namespace ssl::core
