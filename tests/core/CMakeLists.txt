ssl_add_test(core_tests
  SOURCES
    parse_number_test.cpp
    xml_document_test.cpp
    logging_test.cpp
  LIBS ssl_core)

ssl_add_fuzzer(xml_document_fuzz
  SOURCES xml_document_fuzz.cpp
  LIBS ssl_core
  SEEDS ${PROJECT_SOURCE_DIR}/tests/fixtures/config)
