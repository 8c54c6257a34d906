#include "core/config/xml_document.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace ssl::core {
namespace {

namespace fs = std::filesystem;

const XmlSchema& sample_schema() {
  static const XmlSchema schema = XmlSchema::from_file(fs::path(SSL_TEST_FIXTURES) / "config/sample_experiment.xsd");
  return schema;
}

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("ssl_config_test_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path write(const std::string& name, const std::string& content) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }

 private:
  fs::path path_;
};

constexpr const char* kValid = R"(<?xml version="1.0" encoding="UTF-8"?>
<experiment seed="42">
  <env name="poc/traffic" agents="4"/>
  <learning rate="0.0001" workers="2"/>
  <layer>40</layer>
  <layer>80</layer>
</experiment>
)";

TEST(XmlDocument, ValidFileGivesTypedValues) {
  TempDir dir;
  const auto doc = XmlDocument::load(dir.write("valid.xml", kValid), sample_schema());
  const auto root = doc.root();
  EXPECT_EQ(root.name(), "experiment");
  EXPECT_EQ(root.get<std::int64_t>("seed"), 42);
  EXPECT_EQ(root.child("env").get<std::string>("name"), "poc/traffic");
  EXPECT_EQ(root.child("env").get<int>("agents"), 4);
  EXPECT_DOUBLE_EQ(root.child("learning").get<double>("rate"), 1e-4);
  EXPECT_EQ(root.child("learning").get_in<int>("workers", 1, 8), 2);
  EXPECT_EQ(root.child("learning").get_in_or<int>("workers", 1, 8, 5), 2);
  EXPECT_EQ(root.child("learning").get_in_or<int>("absent", 1, 8, 5), 5);
  // Defaults declared in the schema are filled in by validation.
  EXPECT_TRUE(root.child("learning").get<bool>("communication"));
  const auto layers = root.children("layer");
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0].text_as<int>(), 40);
  EXPECT_EQ(layers[1].text_as<int>(), 80);
  EXPECT_EQ(layers[1].line(), 6);
  EXPECT_FALSE(root.find_child("missing").has_value());
}

TEST(XmlDocument, AccessorErrorsNameFileAndLine) {
  const auto doc = XmlDocument::parse(kValid, "inline.xml", sample_schema());
  const auto env = doc.root().child("env");
  try {
    (void)env.get_in<int>("agents", 1, 3);
    FAIL() << "expected a range error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "inline.xml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("inline.xml:3: attribute 'agents' of <env>: 4 is out of range [1, 3]"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)env.get_in_or<int>("agents", 1, 3, 2), ConfigError);
  EXPECT_THROW((void)env.get<double>("name"), ConfigError);
  EXPECT_THROW((void)env.attribute("nope"), ConfigError);
  EXPECT_THROW((void)doc.root().child("nope"), ConfigError);
}

struct BadCase {
  const char* label;
  std::string content;
  int line;              // expected line of the first diagnostic
  const char* contains;  // expected text in the message
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

std::string huge_file() {
  std::string s = "<?xml version=\"1.0\"?>\n<experiment seed=\"1\">\n";
  while (s.size() < (9u << 20)) s += "  <!-- padding padding padding padding padding padding -->\n";
  return s + "</experiment>\n";
}

// The line at which reading stops: the one holding the first byte past the limit.
int huge_file_limit_line() {
  const std::string s = huge_file();
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + (8 << 20), '\n'));
}

std::vector<BadCase> bad_cases() {
  return {
      {"not_xml", "seed = 42\nworkers = 2\n", 1, "not well-formed XML"},
      {"empty", "", 1, "file is empty; expected an XML document with root <experiment>"},
      {"whitespace_only", "  \n\n  ", 1, "file is empty"},
      {"wrong_root", "<?xml version=\"1.0\"?>\n\n<config seed=\"1\"/>\n", 3,
       "wrong root element <config>; expected an XML document with root <experiment>"},
      {"unknown_element",
       "<experiment seed=\"1\">\n<env name=\"a\"/>\n<learning rate=\"0.1\" workers=\"1\"/>\n<optimizer/>\n</experiment>", 4,
       "Element 'optimizer': This element is not expected"},
      {"unknown_attribute",
       "<experiment seed=\"1\">\n<env name=\"a\" colour=\"red\"/>\n<learning rate=\"0.1\" workers=\"1\"/>\n</experiment>", 2,
       "attribute 'colour' is not allowed"},
      {"missing_element", "<experiment seed=\"1\">\n<env name=\"a\"/>\n</experiment>", 1,
       "Missing child element(s). Expected is ( learning )"},
      {"missing_attribute", "<experiment seed=\"1\">\n<env name=\"a\"/>\n<learning rate=\"0.1\"/>\n</experiment>", 3,
       "The attribute 'workers' is required but missing"},
      {"bad_number",
       "<experiment seed=\"1\">\n<env name=\"a\"/>\n<learning rate=\"fast\" workers=\"1\"/>\n</experiment>", 3,
       "'fast' is not a valid value of the atomic type"},
      {"out_of_range",
       "<experiment seed=\"1\">\n<env name=\"a\"/>\n<learning rate=\"0.1\" workers=\"500\"/>\n</experiment>", 3,
       "The value '500' is greater than the maximum value allowed ('64')"},
      {"zero_rate", "<experiment seed=\"1\">\n<env name=\"a\"/>\n<learning rate=\"0\" workers=\"1\"/>\n</experiment>",
       3, "The value '0' must be greater than '0'"},
      {"duplicate_element",
       "<experiment seed=\"1\">\n<env name=\"a\"/>\n<env name=\"b\"/>\n<learning rate=\"0.1\" workers=\"1\"/>\n</experiment>",
       3, "duplicate element <env>: already given at line 2"},
      {"duplicate_attribute",
       "<experiment seed=\"1\">\n<env name=\"a\" name=\"b\"/>\n<learning rate=\"0.1\" workers=\"1\"/>\n</experiment>", 2,
       "Attribute name redefined"},
      {"wrong_encoding",
       "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<experiment seed=\"1\">\n<env name=\"caf\xE9\"/>\n"
       "<learning rate=\"0.1\" workers=\"1\"/>\n</experiment>",
       3, "not proper UTF-8"},
      {"truncated", "<experiment seed=\"1\">\n<env name=\"a\"/>\n<learning rate=\"0.1\" wor", 3, "not well-formed XML"},
      {"unbalanced", "<experiment seed=\"1\">\n<env name=\"a\">\n</experiment>\n", 3,
       "not well-formed XML: Opening and ending tag mismatch: env line 2 and experiment"},
      {"doctype_entities",
       "<?xml version=\"1.0\"?>\n<!DOCTYPE experiment [<!ENTITY a \"aaaaaaaaaa\">]>\n<experiment seed=\"1\"/>", 2,
       "a DOCTYPE is not allowed"},
      {"nan_rate",
       "<experiment seed=\"1\">\n<env name=\"a\"/>\n<learning rate=\"NaN\" workers=\"1\"/>\n</experiment>", 3,
       "rate"},
      {"binary_garbage", std::string("\x00\x01\x02\xff\xfe garbage", 14), 1, "not well-formed XML"},
      {"huge", huge_file(), huge_file_limit_line(), "larger than the 8388608-byte limit"},
  };
}

class XmlDocumentBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(XmlDocumentBadInput, GivesClearErrorWithFileAndLine) {
  const BadCase& c = GetParam();
  TempDir dir;
  const std::string name = std::string(c.label) + ".xml";
  const auto path = dir.write(name, c.content);
  try {
    (void)XmlDocument::load(path, sample_schema());
    FAIL() << c.label << " was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path.string()) << what;
    EXPECT_EQ(e.line(), c.line) << what;
    EXPECT_NE(what.find(path.string() + ":" + std::to_string(c.line) + ": "), std::string::npos) << what;
    EXPECT_NE(what.find(c.contains), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, XmlDocumentBadInput, ::testing::ValuesIn(bad_cases()),
                         [](const auto& test_info) { return std::string(test_info.param.label); });

TEST(XmlDocument, MissingFileIsAnError) {
  try {
    (void)XmlDocument::load("/nonexistent/dir/x.xml", sample_schema());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.xml:0: cannot open file"), std::string::npos);
  }
}

TEST(XmlSchema, InvalidSchemaIsAnError) {
  EXPECT_THROW(XmlSchema::from_text("<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\"><xs:element/></xs:schema>",
                                    "broken.xsd"),
               ConfigError);
  EXPECT_THROW(XmlSchema::from_text("not a schema", "garbage.xsd"), ConfigError);
}

TEST(XmlSchema, KnowsItsRootElements) {
  EXPECT_EQ(sample_schema().root_elements(), std::vector<std::string>{"experiment"});
}

}  // namespace
}  // namespace ssl::core
