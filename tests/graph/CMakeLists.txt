sinew_add_test(graph_tests
  SOURCES player_test.cpp expression_test.cpp machine_test.cpp load_errors_test.cpp
  LIBS sinew::graph)

# Replaces global operator new to count allocations: its own binary.
sinew_add_test(graph_alloc_tests SOURCES alloc_test.cpp LIBS sinew::graph)
