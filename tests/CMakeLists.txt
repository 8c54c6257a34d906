find_package(GTest REQUIRED)
include(GoogleTest)

# ssl_add_test(<name> SOURCES ... LIBS ...): one GoogleTest binary, its cases registered in CTest.
function(ssl_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock ssl_compile_options)
  target_compile_definitions(${name} PRIVATE SSL_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

ssl_add_test(core_tests
  SOURCES
    core/parse_number_test.cpp
    core/xml_document_test.cpp
    core/logging_test.cpp
  LIBS ssl_core)

# The layering rules hold for the project's own tree...
add_test(NAME layering.project_tree
  COMMAND ${CMAKE_COMMAND} "-DROOT=${PROJECT_SOURCE_DIR}" "-DRULES=${SSL_LAYER_RULES_ARG}"
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
# ...and a tree with deliberate violations is caught, each named with its file and line,
# while the allowed includes in the same tree are not reported.
add_test(NAME layering.catches_violations
  COMMAND ${CMAKE_COMMAND} "-DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/layering_violation"
          "-DRULES=${SSL_LAYER_RULES_ARG}" -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering.catches_violations PROPERTIES WILL_FAIL TRUE)
add_test(NAME layering.names_each_violation
  COMMAND ${CMAKE_COMMAND} "-DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/layering_violation"
          "-DRULES=${SSL_LAYER_RULES_ARG}" -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering.names_each_violation PROPERTIES
  PASS_REGULAR_EXPRESSION "envs/api/uses_bridge.hpp:4: layering violation: envs/api must not include server_bridge.*server_bridge/uses_learning.cpp:2: layering violation: server_bridge must not include learning.*agent/uses_standin.cpp:3: layering violation: agent must not include server_bridge/standin.*3 layering violation")
