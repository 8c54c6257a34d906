ssl_add_layer(core
  SOURCES
    config/config_error.cpp
    config/xml_schema.cpp
    config/xml_document.cpp
    logging/logging.cpp
    logging/log_options.cpp
    text/parse_number.cpp
  PUBLIC_LIBS spdlog::spdlog CLI11::CLI11
  PRIVATE_LIBS LibXml2::LibXml2)
