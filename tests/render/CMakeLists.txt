# sinew::render tests. Headless ones use EGL (no DISPLAY needed); the viewer test needs xvfb-run.
add_library(sinew_render_test_support STATIC test_character.cpp)
target_link_libraries(sinew_render_test_support PUBLIC sinew::render GTest::gtest)
sinew_set_warnings(sinew_render_test_support)

sinew_add_test(render_units_test SOURCES render_units_test.cpp LIBS sinew_render_test_support)
sinew_add_test(renderer_test SOURCES renderer_test.cpp LIBS sinew_render_test_support)
