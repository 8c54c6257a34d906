// libFuzzer target: any bytes given to the configuration loader give a document or a
// ConfigError, never a crash, a hang or a leak.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/config/xml_document.hpp"

namespace {

constexpr std::string_view kSchema = R"(<?xml version="1.0"?>
<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">
  <xs:element name="experiment">
    <xs:complexType>
      <xs:sequence>
        <xs:element name="env" minOccurs="0">
          <xs:complexType><xs:attribute name="name" type="xs:string" use="required"/></xs:complexType>
        </xs:element>
        <xs:element name="layer" type="xs:int" minOccurs="0" maxOccurs="unbounded"/>
      </xs:sequence>
      <xs:attribute name="seed" type="xs:long"/>
      <xs:attribute name="rate" type="xs:double"/>
    </xs:complexType>
  </xs:element>
</xs:schema>)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto schema = ssl::core::XmlSchema::from_text(kSchema, "fuzz.xsd");
  try {
    const auto doc = ssl::core::XmlDocument::parse(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.xml", schema, {1u << 16});
    const auto root = doc.root();
    (void)root.get_or<std::int64_t>("seed", 0);
    (void)root.get_or<double>("rate", 0.0);
    for (const auto& layer : root.children("layer")) (void)layer.text_as<int>();
  } catch (const ssl::core::ConfigError&) {
  }
  return 0;
}
