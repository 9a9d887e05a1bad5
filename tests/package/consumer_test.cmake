# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX_COMPILER=... -DCXX_FLAGS=...
#   -P consumer_test.cmake
# The consumer is compiled with the compiler and flags of the build it installs (a sanitizer
# build's libraries need the sanitizer runtime at link time).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/sinew/runtime/pose_ops.hpp include/sinew/graph/instance.hpp lib/cmake/Sinew/SinewConfig.cmake
          lib/cmake/Sinew/SinewConfigVersion.cmake bin/sinew)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# Internal headers stay internal.
file(GLOB_RECURSE internal ${prefix}/include/*json_guard* ${prefix}/include/common/*)
if(internal)
  message(FATAL_ERROR "internal headers installed: ${internal}")
endif()

# The runtime alone: "tip: 0.0 2.0 0.0" is the tip's model position worked out by hand.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer/runtime_only -B ${WORK_DIR}/runtime -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/runtime)
run(${WORK_DIR}/runtime/two_joints)
if(NOT out STREQUAL "tip: 0.0 2.0 0.0\n")
  message(FATAL_ERROR "two_joints printed '${out}'")
endif()

# Graph + import: the robot's graph plays for a second and one joint is printed.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/graph -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/graph)
run(${WORK_DIR}/graph/play_graph ${SOURCE_DIR}/examples/robot-locomotion.json Head)
if(NOT out MATCHES "^Head after 1 s: -?[0-9]+\\.[0-9]+ -?[0-9]+\\.[0-9]+ -?[0-9]+\\.[0-9]+\n$")
  message(FATAL_ERROR "play_graph printed '${out}'")
endif()
# An asked-for component that is not there is an error that says so.
file(WRITE ${WORK_DIR}/bad/CMakeLists.txt
  "cmake_minimum_required(VERSION 3.25)\nproject(bad LANGUAGES CXX)\nfind_package(Sinew CONFIG REQUIRED COMPONENTS telepathy)\n")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/bad -B ${WORK_DIR}/bad/build -G ${GENERATOR}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "telepathy")
  message(FATAL_ERROR "a missing component was not reported: ${out}${err}")
endif()
message(STATUS "package consumer test passed")
