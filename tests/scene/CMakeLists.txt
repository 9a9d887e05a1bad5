# sinew::scene tests: no GL needed (the world never touches the renderer).

# Every public header compiles on its own: one generated translation unit per header.
file(GLOB sinew_scene_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/sinew/scene/*.hpp)
set(sinew_scene_header_units)
foreach(header ${sinew_scene_headers})
  get_filename_component(stem ${header} NAME_WE)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_alone_${stem}.cpp)
  file(CONFIGURE OUTPUT ${unit} CONTENT "#include \"sinew/scene/${stem}.hpp\"\n")
  list(APPEND sinew_scene_header_units ${unit})
endforeach()

sinew_add_test(scene_tests
  SOURCES world_test.cpp input_test.cpp character_test.cpp ground_test.cpp terrain_test.cpp ${sinew_scene_header_units}
  LIBS sinew::scene)

# The same suites with the world on two threads (World's default from SINEW_WORLD_THREADS).
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60 TEST_SUFFIX .threads2 PROPERTIES ENVIRONMENT "SINEW_WORLD_THREADS=2")

# The thesis's robot through the world (imports the asset: sinew::import in the test only).
sinew_add_test(scene_robot_tests SOURCES robot_test.cpp LIBS sinew::scene sinew::import)
gtest_discover_tests(scene_robot_tests DISCOVERY_TIMEOUT 60 TEST_SUFFIX .threads2 PROPERTIES ENVIRONMENT "SINEW_WORLD_THREADS=2")

# A crowd of robots at 1, 2 and 3 threads, palettes compared bit for bit.
sinew_add_test(scene_threads_tests SOURCES world_threads_test.cpp LIBS sinew::scene sinew::parallel sinew::import)

# Replaces global operator new to count allocations: its own binary.
sinew_add_test(scene_alloc_tests SOURCES alloc_test.cpp LIBS sinew::scene sinew::import)
gtest_discover_tests(scene_alloc_tests DISCOVERY_TIMEOUT 60 TEST_SUFFIX .threads2 PROPERTIES ENVIRONMENT "SINEW_WORLD_THREADS=2")

# draw_world on a headless EGL context (skipped where none can be made).
sinew_add_test(scene_draw_tests GL SOURCES draw_test.cpp LIBS sinew::scene sinew::import)
