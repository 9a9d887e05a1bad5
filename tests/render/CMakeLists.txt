# sinew::render tests. Headless ones use EGL (no DISPLAY needed); the viewer test needs xvfb-run.
add_library(sinew_render_test_support STATIC test_character.cpp)
target_link_libraries(sinew_render_test_support PUBLIC sinew::render GTest::gtest)
sinew_set_warnings(sinew_render_test_support)

sinew_add_test(render_units_test SOURCES render_units_test.cpp LIBS sinew_render_test_support)
sinew_add_test(renderer_test GL SOURCES renderer_test.cpp LIBS sinew_render_test_support)
sinew_add_test(morph_render_test GL SOURCES morph_render_test.cpp LIBS sinew_render_test_support)
sinew_add_test(dqs_render_test GL SOURCES dqs_render_test.cpp LIBS sinew_render_test_support)

# Tests of the `sinew` program: headless renders of the shared assets, and the viewer under Xvfb.
sinew_add_test(render_command_test GL SOURCES render_command_test.cpp
  LIBS sinew_test_run sinew::render nlohmann_json::nlohmann_json)
sinew_add_test(view_command_test GL SOURCES view_command_test.cpp LIBS sinew_test_run sinew::render)
add_dependencies(render_command_test sinew)
add_dependencies(view_command_test sinew)
sinew_add_test(viewer_driver_test GL SOURCES viewer_driver_test.cpp LIBS sinew_test_run sinew_render_test_support)

# One instanced draw per submesh for a crowd (CrowdRenderer) against separate draws, on the Fox.
sinew_add_test(crowd_render_test GL SOURCES crowd_render_test.cpp LIBS sinew_render_test_support sinew::import)
