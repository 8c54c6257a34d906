#include "behaviors/team/trained_decision_clock.hpp"

#include <algorithm>

#include "core/config/config_error.hpp"
#include "core/config/xml_document.hpp"
#include "core/config/xml_schema.hpp"

namespace ssl::behaviors {

namespace {

// Only the env's parameters are read here; the trainer validated the whole file against its
// own schema when it wrote it, and this layer does not know the rest of it.
constexpr std::string_view kExperimentOutline = R"(<?xml version="1.0" encoding="UTF-8"?>
<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">
  <xs:element name="experiment">
    <xs:complexType>
      <xs:sequence>
        <xs:any processContents="skip" minOccurs="0" maxOccurs="unbounded"/>
      </xs:sequence>
      <xs:anyAttribute processContents="skip"/>
    </xs:complexType>
  </xs:element>
</xs:schema>
)";

const core::XmlSchema& experiment_outline() {
  static const core::XmlSchema schema = core::XmlSchema::from_text(kExperimentOutline, "experiment outline");
  return schema;
}

}  // namespace

core::Expected<DecisionClock, std::string> decision_clock_of_experiment(std::string_view experiment_xml,
                                                                        const std::string& source) {
  DecisionClock clock;
  try {
    const core::XmlDocument doc = core::XmlDocument::parse(experiment_xml, source, experiment_outline());
    if (const auto env = doc.root().find_child("env")) {
      for (const core::XmlElement& p : env->children("param")) {
        const std::string name = p.attribute("name");
        if (name == "min_decision_cycles") clock.min_cycles = p.get<int>("value");
        if (name == "max_decision_cycles") clock.max_cycles = p.get<int>("value");
      }
    }
  } catch (const core::ConfigError& e) {
    return core::Unexpected(std::string(e.what()));
  }
  clock.max_cycles = std::max(clock.min_cycles, clock.max_cycles);  // as the scenarios read them
  if (auto why = clock.invalid()) return core::Unexpected(source + ": decision cycles: " + *why);
  return clock;
}

core::Expected<DecisionClock, std::string> trained_decision_clock(const learning::PolicyFile& file,
                                                                  const std::string& source) {
  if (file.experiment_xml.empty()) return DecisionClock{};
  return decision_clock_of_experiment(file.experiment_xml, source + " (embedded experiment)");
}

}  // namespace ssl::behaviors
