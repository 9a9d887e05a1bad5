add_library(sinew_test_cli STATIC pose_compare.cpp)
target_link_libraries(sinew_test_cli PUBLIC nlohmann_json::nlohmann_json sinew_test_run)
target_include_directories(sinew_test_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
sinew_set_warnings(sinew_test_cli)

sinew_add_test(golden_pose_test SOURCES golden_pose_test.cpp LIBS sinew_test_cli)
sinew_add_test(cli_errors_test SOURCES cli_errors_test.cpp LIBS sinew_test_cli)
add_dependencies(golden_pose_test sinew)
add_dependencies(cli_errors_test sinew)

# `sinew view GRAPH.json` under Xvfb and `sinew graph run --render` (tests/support/run_program).
if(TARGET sinew::render AND TARGET sinew::graph AND TARGET sinew::scene )
  sinew_add_test(view_graph_test GL SOURCES view_graph_test.cpp LIBS sinew_test_run sinew::render)
  add_dependencies(view_graph_test sinew)
  # The view command's driver (apps/sinew/view_graph_driver.cpp) compiled in, allocations counted.
  sinew_add_test(view_graph_alloc_test GL
    SOURCES view_graph_alloc_test.cpp ${PROJECT_SOURCE_DIR}/apps/sinew/view_graph_driver.cpp
    LIBS sinew_imgui sinew::scene sinew::import)
  target_include_directories(view_graph_alloc_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/sinew)
endif()

# `sinew convert` and the .sinew files it writes, read back by the other commands.
sinew_add_test(convert_test SOURCES convert_test.cpp LIBS sinew_test_run)
add_dependencies(convert_test sinew)
