find_package(GTest REQUIRED)
include(GoogleTest)

# ssl_add_test(<name> [SERIAL] SOURCES ... LIBS ...): one GoogleTest binary, its cases registered
# in CTest. SERIAL: a test that plays whole games in sync mode and should not share the cores.
function(ssl_add_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock ssl_compile_options)
  target_compile_definitions(${name} PRIVATE SSL_TEST_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures")
  if(T_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()

# ssl_add_fuzzer(<name> SOURCES ... LIBS ... SEEDS <dir> [SECONDS n]): a libFuzzer target (clang,
# SSL_BUILD_FUZZERS=ON), run by CTest for a bounded time over its seed corpus.
set(SSL_FUZZ_SECONDS 20 CACHE STRING "How long CTest runs each fuzzer")
if(SSL_BUILD_FUZZERS)
  add_custom_target(ssl_fuzzers)  # every fuzzer, so the fuzz preset builds only those
endif()
function(ssl_add_fuzzer name)
  if(NOT SSL_BUILD_FUZZERS)
    return()
  endif()
  cmake_parse_arguments(F "" "SEEDS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  add_dependencies(ssl_fuzzers ${name})
  target_link_libraries(${name} PRIVATE ${F_LIBS} ssl_compile_options)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus/${name})
  file(MAKE_DIRECTORY ${_corpus})
  add_test(NAME fuzz.${name}
    COMMAND ${name} -max_total_time=${SSL_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10 ${_corpus} ${F_SEEDS})
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 600 LABELS fuzz)
endfunction()

# One folder of suites per layer; a layer's tests arrive with the layer.
foreach(layer core envs learning server_bridge agent behaviors ssl_gym)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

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
