add_library(sinew_test_cli STATIC pose_compare.cpp)
target_link_libraries(sinew_test_cli PUBLIC nlohmann_json::nlohmann_json sinew_test_run)
target_include_directories(sinew_test_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
sinew_set_warnings(sinew_test_cli)

sinew_add_test(golden_pose_test SOURCES golden_pose_test.cpp LIBS sinew_test_cli)
sinew_add_test(cli_errors_test SOURCES cli_errors_test.cpp LIBS sinew_test_cli)
add_dependencies(golden_pose_test sinew)
add_dependencies(cli_errors_test sinew)
sinew_add_test(cli_hostile_test SOURCES cli_hostile_test.cpp LIBS sinew_test_cli)
add_dependencies(cli_hostile_test sinew)

# `sinew view GRAPH.json` under Xvfb and `sinew graph run --render` (tests/support/run_program).
if(TARGET sinew::render)
  # The render progress line on a pseudo-terminal, silent through a pipe.
  sinew_add_test(render_progress_test GL SOURCES render_progress_test.cpp LIBS sinew_test_run)
  add_dependencies(render_progress_test sinew)
endif()
if(TARGET sinew_graph_view)
  sinew_add_test(view_graph_test GL SOURCES view_graph_test.cpp LIBS sinew_test_run sinew::render)
  add_dependencies(view_graph_test sinew)
  # The view command's driver (apps/sinew/graph_view/view_graph_driver.hpp), allocations counted.
  sinew_add_test(view_graph_alloc_test GL SOURCES view_graph_alloc_test.cpp LIBS sinew_graph_view sinew::import)
  # The graph debugger without a window: the diagram's layout, the condition text, the event log
  # and the rewind ring (apps/sinew/graph_view/: graph_diagram_layout.cpp, event_log.cpp, rewind.cpp).
  sinew_add_test(graph_debugger_test SOURCES graph_debugger_test.cpp LIBS sinew_graph_view sinew::import)
endif()

# --clips-from and "clips_from" (docs/clips-from-files.md) through the command line.
if(TARGET sinew::graph)
  sinew_add_test(clips_from_cli_test SOURCES clips_from_cli_test.cpp LIBS sinew_test_run)
  add_dependencies(clips_from_cli_test sinew)
endif()

# --version, --help examples, render --out forms, folders, the progress line (compiled in).
sinew_add_test(cli_basics_test SOURCES cli_basics_test.cpp ${PROJECT_SOURCE_DIR}/apps/sinew/progress.cpp LIBS sinew_test_run)
target_include_directories(cli_basics_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/sinew)
target_compile_definitions(cli_basics_test PRIVATE SINEW_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_basics_test sinew)

# `sinew convert` and the .sinew files it writes, read back by the other commands.
sinew_add_test(convert_test SOURCES convert_test.cpp LIBS sinew_test_run)
add_dependencies(convert_test sinew)

# load_compressed_clips on the files `sinew convert --keys compressed` writes.
sinew_add_test(compressed_clips_file_test SOURCES compressed_clips_file_test.cpp LIBS sinew::runtime sinew::offline sinew::import sinew_test_run)
add_dependencies(compressed_clips_file_test sinew)

# `sinew bench`'s crowd on several threads (apps/sinew/blend_character.hpp compiled in).
sinew_add_test(crowd_bench_test SOURCES crowd_bench_test.cpp LIBS sinew::runtime sinew::import sinew::parallel sinew::offline sinew_test_run)
target_include_directories(crowd_bench_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/sinew)
add_dependencies(crowd_bench_test sinew)
# sinew mm build / info / features (docs/motion-matching.md).
sinew_add_test(mm_cli_test SOURCES mm_cli_test.cpp LIBS sinew_test_run)
add_dependencies(mm_cli_test sinew)

# sinew retarget and inspect --humanoid (docs/retargeting.md): the written file read back.
sinew_add_test(retarget_cli_test SOURCES retarget_cli_test.cpp LIBS sinew_test_run sinew::offline sinew::import)
add_dependencies(retarget_cli_test sinew)

# `sinew edit` driven by real mouse and keyboard events (xdotool under Xvfb): a two-state machine
# built, saved, run and seen in the screenshot (editor_real_input.sh; 77 = skipped without xdotool).
if(TARGET sinew_graph_edit)
  add_test(NAME editor_real_input
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/editor_real_input.sh $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR}/assets
            ${CMAKE_CURRENT_BINARY_DIR}/editor_real_input)
  # Leak checks off as for the GL gtests (tests/CMakeLists.txt): Mesa's driver is unloaded at exit and
  # its allocations show as leaks from "<unknown module>", which no suppression can name.
  set_tests_properties(editor_real_input PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 180
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
# The motion-matching demo in `sinew view` driven by real key events (xdotool under Xvfb): W, Shift,
# D move the actor by root motion; the trajectory is drawn (motion_matching_real_input.sh; 77 = skipped).
if(TARGET sinew_graph_view)
  add_test(NAME motion_matching_real_input
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/motion_matching_real_input.sh $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/motion_matching_real_input)
  set_tests_properties(motion_matching_real_input PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
if(TARGET sinew_graph_edit)
  sinew_add_test(edit_session_test SOURCES edit_session_test.cpp LIBS sinew_graph_edit)
  sinew_add_test(edit_canvas_test SOURCES edit_canvas_test.cpp LIBS sinew_graph_edit)
endif()
