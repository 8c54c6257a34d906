#include "core/config/xml_schema.hpp"

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>

#include <fstream>
#include <sstream>
#include <string_view>

namespace ssl::core {
namespace {

constexpr std::size_t kMaxDiagnostics = 20;

struct Collector {
  std::string file;
  std::vector<ConfigDiagnostic> diagnostics;
  std::size_t dropped = 0;
};

std::string chomp(const char* text) {
  std::string s = text ? text : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string node_name(const xmlNode* node) {
  return node && node->name ? reinterpret_cast<const char*>(node->name) : "";
}

// libxml2 reports a repeated element as merely "not expected"; saying that it is a duplicate,
// and where the first one is, is what a person editing the file needs.
std::string explain(const xmlError* error) {
  std::string message = chomp(error->message);
  const auto* node = static_cast<const xmlNode*>(error->node);
  if (node && node->type == XML_ELEMENT_NODE &&
      message.find("This element is not expected") != std::string::npos) {
    for (const xmlNode* prev = node->prev; prev; prev = prev->prev) {
      if (prev->type == XML_ELEMENT_NODE && node_name(prev) == node_name(node)) {
        return "duplicate element <" + node_name(node) + ">: already given at line " +
               std::to_string(xmlGetLineNo(prev)) + " (" + message + ")";
      }
    }
  }
  return message;
}

void collect(void* user, xmlErrorPtr error) {
  auto* c = static_cast<Collector*>(user);
  if (!error || error->level == XML_ERR_WARNING) return;
  if (c->diagnostics.size() >= kMaxDiagnostics) {
    ++c->dropped;
    return;
  }
  int line = error->line;
  if (error->node) line = static_cast<int>(xmlGetLineNo(static_cast<xmlNode*>(error->node)));
  c->diagnostics.push_back({c->file, line, explain(error)});
}

std::vector<std::string> global_elements(xmlDoc* doc) {
  std::vector<std::string> roots;
  xmlNode* top = xmlDocGetRootElement(doc);
  for (xmlNode* n = top ? top->children : nullptr; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE || node_name(n) != "element") continue;
    if (xmlChar* name = xmlGetProp(n, reinterpret_cast<const xmlChar*>("name"))) {
      roots.emplace_back(reinterpret_cast<const char*>(name));
      xmlFree(name);
    }
  }
  return roots;
}

}  // namespace

XmlSchema XmlSchema::from_text(std::string_view xsd, std::string name) {
  xmlInitParser();
  // Parsed here rather than by the schema parser, which would print its errors to stderr.
  std::shared_ptr<xmlDoc> doc(
      xmlReadMemory(xsd.data(), static_cast<int>(xsd.size()), name.c_str(), nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      [](xmlDoc* d) {
        if (d) xmlFreeDoc(d);
      });
  if (!doc) throw ConfigError(name, 1, "schema is not well-formed XML");
  Collector collector{name, {}, 0};
  std::unique_ptr<xmlSchemaParserCtxt, decltype(&xmlSchemaFreeParserCtxt)> parser(
      xmlSchemaNewDocParserCtxt(doc.get()), xmlSchemaFreeParserCtxt);
  if (!parser) throw ConfigError(name, 0, "cannot create a schema parser");
  xmlSchemaSetParserStructuredErrors(parser.get(), collect, &collector);
  xmlSchema* raw = xmlSchemaParse(parser.get());
  if (!raw) {
    if (collector.diagnostics.empty()) collector.diagnostics.push_back({name, 0, "not a valid XSD schema"});
    throw ConfigError(std::move(collector.diagnostics));
  }
  XmlSchema schema;
  schema.name_ = std::move(name);
  schema.roots_ = global_elements(doc.get());
  schema.doc_ = doc;
  schema.schema_.reset(raw, xmlSchemaFree);
  return schema;
}

XmlSchema XmlSchema::from_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string(), 0, "cannot open schema file");
  std::ostringstream text;
  text << in.rdbuf();
  return from_text(text.str(), file.string());
}

std::vector<ConfigDiagnostic> XmlSchema::validate(_xmlDoc* doc, const std::string& file) const {
  Collector collector{file, {}, 0};
  std::unique_ptr<xmlSchemaValidCtxt, decltype(&xmlSchemaFreeValidCtxt)> ctxt(
      xmlSchemaNewValidCtxt(schema_.get()), xmlSchemaFreeValidCtxt);
  if (!ctxt) return {{file, 0, "cannot create a schema validation context"}};
  xmlSchemaSetValidStructuredErrors(ctxt.get(), collect, &collector);
  // Fill in the defaults the schema declares, so readers see one value wherever it came from.
  xmlSchemaSetValidOptions(ctxt.get(), XML_SCHEMA_VAL_VC_I_CREATE);
  const int rc = xmlSchemaValidateDoc(ctxt.get(), doc);
  if (rc != 0 && collector.diagnostics.empty()) {
    collector.diagnostics.push_back({file, 0, "document does not follow schema " + name_});
  }
  if (collector.dropped > 0) {
    collector.diagnostics.push_back(
        {file, collector.diagnostics.back().line, std::to_string(collector.dropped) + " more errors not shown"});
  }
  return std::move(collector.diagnostics);
}

}  // namespace ssl::core
