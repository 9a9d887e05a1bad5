find_package(GTest REQUIRED)
include(GoogleTest)
find_package(nlohmann_json REQUIRED)

# Test code (the gtest files and their support libraries; never the modules they test) in an
# optimised build: -O1 and line tables (-g1) instead of -O2 -g. The test files are about 70% of
# the dev build's compile time (googletest and nlohmann-json templates in ~100 translation units:
# .ninja_log of a fresh build), and GCC compiles them about 45% faster so; the code under test
# keeps its own flags (-O2/-O3, full debug info), and -g1 still gives file:line in backtraces.
function(sinew_test_code_flags target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O1 -g1>)
endfunction()

# sinew_add_test(name SOURCES... LIBS...): one gtest executable, each test registered with ctest.
# GL: the test draws through Mesa (directly or through the `sinew` program). Mesa unloads its
# driver at eglTerminate while the driver's globals still point at a few small blocks, which
# LeakSanitizer then reports as an indirect leak from an unknown module (112 bytes; a ten-line C
# program that draws one triangle shows the same). Leak detection is off for these tests only;
# the other sanitizer checks stay on.
function(sinew_add_test name)
  cmake_parse_arguments(ARG "GL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SINEW_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
  sinew_set_warnings(${name})
  # Tests mix float results with double references on purpose.
  target_compile_options(${name} PRIVATE -Wno-double-promotion -Wno-conversion)
  sinew_test_code_flags(${name})
  if(ARG_GL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Runs the `sinew` program built alongside (tests of the command line, any module).
add_library(sinew_test_run STATIC support/run_program.cpp)
target_compile_definitions(sinew_test_run PUBLIC SINEW_CLI="$<TARGET_FILE:sinew>")
target_include_directories(sinew_test_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
sinew_set_warnings(sinew_test_run)
sinew_test_code_flags(sinew_test_run)

# Each test folder is added when its module is part of this build.
foreach(dir runtime offline import graph editor render scene apps hostile modules)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND
     (dir MATCHES "^(runtime|offline|import|apps|hostile|modules)$" OR TARGET sinew::${dir}))
    add_subdirectory(${dir})
  endif()
endforeach()

# The installed CMake package, used by a project outside the tree (tests/package).
add_subdirectory(package)
