#pragma once
// An XSD schema, parsed once and shared: the contract a configuration file is checked against
// before any of its values is read (see DESIGN.md, "Files users touch").
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/config_error.hpp"

struct _xmlSchema;
struct _xmlDoc;

namespace ssl::core {

class XmlSchema {
 public:
  // `name` is what errors in the schema itself are reported against (a file name, or the
  // name of an embedded schema). Throws ConfigError when the schema is not valid XSD.
  static XmlSchema from_text(std::string_view xsd, std::string name);
  static XmlSchema from_file(const std::filesystem::path& file);

  const std::string& name() const { return name_; }
  // Names of the global elements, i.e. the roots a document may have.
  const std::vector<std::string>& root_elements() const { return roots_; }

  // Every schema violation in `doc`, each with its line; empty when the document is valid.
  // Safe to call from several threads at once on the same schema.
  std::vector<ConfigDiagnostic> validate(_xmlDoc* doc, const std::string& file) const;

 private:
  XmlSchema() = default;
  std::string name_;
  std::vector<std::string> roots_;
  std::shared_ptr<_xmlDoc> doc_;  // the schema may point into the document it was built from
  std::shared_ptr<_xmlSchema> schema_;
};

}  // namespace ssl::core
