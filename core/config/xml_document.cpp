#include "core/config/xml_document.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <fstream>

#include "core/text/parse_number.hpp"

namespace ssl::core {

struct XmlDocument::State {
  std::string file;
  xmlDoc* doc = nullptr;
  ~State() {
    if (doc) xmlFreeDoc(doc);
  }
};

namespace {

const char* cstr(const xmlChar* s) { return reinterpret_cast<const char*>(s); }
const xmlChar* xstr(const std::string& s) { return reinterpret_cast<const xmlChar*>(s.c_str()); }

// The parser goes on reporting after the first fatal error; the first one is the real cause.
struct FirstError {
  std::string message;
  int line = 0;
  bool seen = false;
};

void keep_first(void* user, xmlErrorPtr error) {
  auto* ctxt = static_cast<xmlParserCtxt*>(user);
  auto* first = static_cast<FirstError*>(ctxt->_private);
  if (!first || first->seen || !error || error->level == XML_ERR_WARNING) return;
  first->seen = true;
  first->message = error->message ? error->message : "";
  first->line = error->line;
}

int line_at(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

std::string roots_text(const XmlSchema& schema) {
  std::string out;
  for (const auto& r : schema.root_elements()) out += (out.empty() ? "<" : ", <") + r + ">";
  return out.empty() ? "the schema's root" : out;
}

}  // namespace

XmlDocument XmlDocument::load(const std::filesystem::path& file, const XmlSchema& schema,
                              XmlLoadLimits limits) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(name, 0, "cannot open file");
  std::string text;
  // Read at most one byte past the limit: enough to know it is exceeded, never the whole file.
  text.resize(limits.max_bytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw ConfigError(name, 0, "read error");
  return parse(text, name, schema, limits);
}

XmlDocument XmlDocument::parse(std::string_view text, std::string source_name, const XmlSchema& schema,
                               XmlLoadLimits limits) {
  xmlInitParser();
  const std::string expected = "expected an XML document with root " + roots_text(schema);
  if (text.size() > limits.max_bytes) {
    throw ConfigError(source_name, line_at(text, limits.max_bytes),
                      "file is larger than the " + std::to_string(limits.max_bytes) +
                          "-byte limit for configuration files (reading stopped here)");
  }
  if (trim(text).empty()) throw ConfigError(source_name, 1, "file is empty; " + expected);

  std::unique_ptr<xmlParserCtxt, decltype(&xmlFreeParserCtxt)> ctxt(xmlNewParserCtxt(), xmlFreeParserCtxt);
  if (!ctxt) throw ConfigError(source_name, 0, "cannot create an XML parser");
  // No network, no entity substitution, no DTD loading: a configuration file is plain data.
  const int options = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES;
  auto state = std::make_shared<State>();
  state->file = source_name;
  FirstError first;
  ctxt->_private = &first;
  ctxt->sax->serror = keep_first;
  state->doc = xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()), source_name.c_str(),
                                 nullptr, options);
  if (!state->doc || !ctxt->wellFormed) {
    const xmlError* last = &ctxt->lastError;
    std::string message = first.seen ? first.message : (last->message ? last->message : "");
    const int line = first.seen ? first.line : last->line;
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    throw ConfigError(source_name, line > 0 ? line : 1, "not well-formed XML: " + message);
  }
  if (state->doc->intSubset) {
    // libxml2 keeps no line for the DOCTYPE node; find it in the text.
    const auto at = text.find("<!DOCTYPE");
    throw ConfigError(source_name, at == std::string_view::npos ? 1 : line_at(text, at),
                      "a DOCTYPE is not allowed in configuration files");
  }
  xmlNode* root = xmlDocGetRootElement(state->doc);
  if (!root) throw ConfigError(source_name, 1, "no root element; " + expected);
  const auto& roots = schema.root_elements();
  if (!roots.empty() && std::find(roots.begin(), roots.end(), cstr(root->name)) == roots.end()) {
    throw ConfigError(source_name, static_cast<int>(xmlGetLineNo(root)),
                      std::string("wrong root element <") + cstr(root->name) + ">; " + expected);
  }
  auto diagnostics = schema.validate(state->doc, source_name);
  if (!diagnostics.empty()) throw ConfigError(std::move(diagnostics));
  return XmlDocument(std::move(state));
}

XmlElement XmlDocument::root() const { return XmlElement(state_, &state_->file, xmlDocGetRootElement(state_->doc)); }
const std::string& XmlDocument::file() const { return state_->file; }

std::string_view XmlElement::name() const { return cstr(node_->name); }
int XmlElement::line() const { return static_cast<int>(xmlGetLineNo(node_)); }
const std::string& XmlElement::file() const { return *file_; }

std::optional<XmlElement> XmlElement::find_child(std::string_view name) const {
  for (xmlNode* n = node_->children; n; n = n->next) {
    if (n->type == XML_ELEMENT_NODE && name == cstr(n->name)) return XmlElement(owner_, file_, n);
  }
  return std::nullopt;
}

XmlElement XmlElement::child(std::string_view name) const {
  if (auto c = find_child(name)) return *c;
  fail("missing element <" + std::string(name) + "> in <" + std::string(this->name()) + ">");
}

std::vector<XmlElement> XmlElement::children(std::string_view name) const {
  std::vector<XmlElement> out;
  for (xmlNode* n = node_->children; n; n = n->next) {
    if (n->type == XML_ELEMENT_NODE && (name.empty() || name == cstr(n->name))) out.push_back(XmlElement(owner_, file_, n));
  }
  return out;
}

bool XmlElement::has_attribute(std::string_view name) const {
  return xmlHasProp(node_, xstr(std::string(name))) != nullptr;
}

std::optional<std::string> XmlElement::find_attribute(std::string_view name) const {
  xmlChar* value = xmlGetProp(node_, xstr(std::string(name)));
  if (!value) return std::nullopt;
  std::string out = cstr(value);
  xmlFree(value);
  return out;
}

std::string XmlElement::attribute(std::string_view name) const {
  if (auto v = find_attribute(name)) return *v;
  fail("missing attribute '" + std::string(name) + "' on <" + std::string(this->name()) + ">");
}

std::string XmlElement::text() const {
  xmlChar* content = xmlNodeGetContent(node_);
  std::string out = content ? cstr(content) : "";
  if (content) xmlFree(content);
  return std::string(trim(out));
}

void XmlElement::fail(const std::string& message) const { throw ConfigError(*file_, line(), message); }

void XmlElement::fail_type(std::string_view attr, const std::string& raw, const char* expected) const {
  const std::string where = attr.empty() ? "content of <" + std::string(name()) + ">"
                                         : "attribute '" + std::string(attr) + "' of <" + std::string(name()) + ">";
  fail(where + ": expected " + expected + ", got '" + raw + "'");
}

void XmlElement::fail_range(std::string_view attr, const std::string& value, const std::string& lo,
                            const std::string& hi) const {
  fail("attribute '" + std::string(attr) + "' of <" + std::string(name()) + ">: " + value + " is out of range [" +
       lo + ", " + hi + "]");
}

template <>
std::string XmlElement::convert<std::string>(const std::string& raw, std::string_view) const {
  return raw;
}
template <>
bool XmlElement::convert<bool>(const std::string& raw, std::string_view attr) const {
  if (auto v = parse_bool(trim(raw))) return *v;
  fail_type(attr, raw, "true or false");
}
template <>
int XmlElement::convert<int>(const std::string& raw, std::string_view attr) const {
  if (auto v = parse_int(trim(raw))) return *v;
  fail_type(attr, raw, "an integer");
}
template <>
std::int64_t XmlElement::convert<std::int64_t>(const std::string& raw, std::string_view attr) const {
  if (auto v = parse_int64(trim(raw))) return *v;
  fail_type(attr, raw, "an integer");
}
template <>
float XmlElement::convert<float>(const std::string& raw, std::string_view attr) const {
  if (auto v = parse_float(trim(raw))) return *v;
  fail_type(attr, raw, "a finite number");
}
template <>
double XmlElement::convert<double>(const std::string& raw, std::string_view attr) const {
  if (auto v = parse_double(trim(raw))) return *v;
  fail_type(attr, raw, "a finite number");
}

}  // namespace ssl::core
