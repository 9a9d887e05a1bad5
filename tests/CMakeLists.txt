find_package(GTest REQUIRED)
include(GoogleTest)

# sinew_add_test(name SOURCES... LIBS...): one gtest executable, each test registered with ctest.
function(sinew_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SINEW_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  sinew_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(dir runtime import graph render scene apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
