sinew_add_test(graph_tests
  SOURCES player_test.cpp expression_test.cpp machine_test.cpp load_errors_test.cpp
  LIBS sinew::graph)

# Replaces global operator new to count allocations: its own binary.
sinew_add_test(graph_alloc_tests SOURCES alloc_test.cpp LIBS sinew::graph)

# Runs the sinew program on examples/robot-locomotion.json (needs the importer and the CLI).
find_package(nlohmann_json REQUIRED)
if(TARGET sinew AND TARGET sinew::import)
  sinew_add_test(graph_cli_tests SOURCES graph_cli_test.cpp LIBS sinew::import sinew::runtime nlohmann_json::nlohmann_json)
  target_compile_definitions(graph_cli_tests PRIVATE SINEW_CLI="$<TARGET_FILE:sinew>")
  add_dependencies(graph_cli_tests sinew)
endif()
