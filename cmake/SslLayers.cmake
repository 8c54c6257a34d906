# The layer map of docs/DESIGN.md, in one place: which folders may include which.
# A folder's rule names the layers whose headers it may include (its own is always allowed).
# learning/nn and learning/policy are the inference part of the learner (dense networks, policy
# files): the agent layers may use them and never the trainer above them (DESIGN.md).
# The include check (check_layering.cmake) and ssl_add_layer's link check both read it.
set(SSL_LAYER_RULES
  "core:"
  "envs/api:core"
  "envs/poc:envs/api,core"
  "envs/kilobots:envs/api,core"
  "learning/nn:core"
  "learning/policy:learning/nn,core"
  "learning:learning/policy,learning/nn,envs/api,core"
  "server_bridge:core"
  "server_bridge/standin:server_bridge,core"
  "agent:server_bridge,learning/policy,learning/nn,core"
  "behaviors:agent,server_bridge,learning/policy,learning/nn,core"
  "ssl_gym:behaviors,agent,server_bridge,learning,learning/policy,learning/nn,envs/api,envs/poc,envs/kilobots,core"
)

# Every layer's library target is named ssl_<folder with / as _>.
function(ssl_layer_target_name folder out)
  string(REPLACE "/" "_" _t "${folder}")
  set(${out} ssl_${_t} PARENT_SCOPE)
endfunction()

# ssl_add_layer(<folder> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Declares the library of a layer folder. Linking another layer's library that the rule does
# not allow is a configure error, so the link graph cannot drift from the include rules.
function(ssl_add_layer folder)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(_allowed "")
  foreach(rule ${SSL_LAYER_RULES})
    string(REPLACE ":" ";" _parts "${rule}")
    list(GET _parts 0 _name)
    if(_name STREQUAL folder)
      list(LENGTH _parts _n)
      if(_n GREATER 1)
        list(GET _parts 1 _deps)
        string(REPLACE "," ";" _allowed "${_deps}")
      endif()
      set(_known TRUE)
    endif()
  endforeach()
  if(NOT _known)
    message(FATAL_ERROR "ssl_add_layer: '${folder}' has no rule in SSL_LAYER_RULES")
  endif()
  foreach(lib ${L_PUBLIC_LIBS} ${L_PRIVATE_LIBS})
    if(lib MATCHES "^ssl_(.*)$" AND NOT lib STREQUAL "ssl_compile_options")
      set(_ok FALSE)
      foreach(dep ${_allowed})
        ssl_layer_target_name(${dep} _dep_target)
        if(lib STREQUAL _dep_target)
          set(_ok TRUE)
        endif()
      endforeach()
      if(NOT _ok)
        message(FATAL_ERROR "Layering: ${folder} may not link ${lib} (allowed: ${_allowed})")
      endif()
    endif()
  endforeach()
  ssl_layer_target_name(${folder} _target)
  add_library(${_target} STATIC ${L_SOURCES})
  target_include_directories(${_target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${_target} PUBLIC ${L_PUBLIC_LIBS} PRIVATE ssl_compile_options ${L_PRIVATE_LIBS})
endfunction()

# The include check runs on every build (it is cheap) and fails it on a violation.
function(ssl_add_layering_check)
  string(REPLACE ";" "|" _rules "${SSL_LAYER_RULES}")
  set(_stamp ${CMAKE_BINARY_DIR}/layering.stamp)
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/core/*.[ch]pp ${PROJECT_SOURCE_DIR}/envs/*.[ch]pp
    ${PROJECT_SOURCE_DIR}/learning/*.[ch]pp ${PROJECT_SOURCE_DIR}/server_bridge/*.[ch]pp
    ${PROJECT_SOURCE_DIR}/agent/*.[ch]pp ${PROJECT_SOURCE_DIR}/behaviors/*.[ch]pp
    ${PROJECT_SOURCE_DIR}/ssl_gym/*.[ch]pp)
  add_custom_command(OUTPUT ${_stamp}
    COMMAND ${CMAKE_COMMAND} "-DROOT=${PROJECT_SOURCE_DIR}" "-DRULES=${_rules}"
            -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
    COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
    DEPENDS ${_sources} ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
            ${PROJECT_SOURCE_DIR}/cmake/SslLayers.cmake
    COMMENT "Checking that layers include only the layers below them" VERBATIM)
  add_custom_target(ssl_layering ALL DEPENDS ${_stamp})
  set(SSL_LAYER_RULES_ARG "${_rules}" PARENT_SCOPE)
endfunction()
