# ssl_embed_text(TARGET <target> NAME <symbol> FILE <path> NAMESPACE <ns>)
# Compiles a text file (an XSD schema, a data file) into the target as a
# `std::string_view <ns>::<symbol>()`, so binaries do not depend on where they are run from.
function(ssl_embed_text)
  cmake_parse_arguments(E "" "TARGET;NAME;FILE;NAMESPACE" "" ${ARGN})
  get_filename_component(_abs ${E_FILE} ABSOLUTE)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/embedded/${E_NAME}.cpp)
  add_custom_command(OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -DIN=${_abs} -DOUT=${_out} -DNAME=${E_NAME} -DNS=${E_NAMESPACE}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${_abs} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${E_FILE}" VERBATIM)
  target_sources(${E_TARGET} PRIVATE ${_out})
endfunction()
