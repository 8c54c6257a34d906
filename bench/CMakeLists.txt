find_package(benchmark REQUIRED)

# One folder of benchmarks per layer; each prints its figures when run.
foreach(layer core envs learning server_bridge agent behaviors ssl_gym)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
