ssl_add_test(standin_conformance_tests
  SOURCES physics_conformance_test.cpp
  LIBS ssl_server_bridge_standin)
