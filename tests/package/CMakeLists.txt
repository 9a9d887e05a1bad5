# The installed package, used from outside: `cmake --install` this build into a scratch prefix,
# then configure, build and run examples/consumer (graph + import) and
# examples/consumer/runtime_only (the runtime alone) against it. A broken export, a missing
# header or an undeclared dependency fails here.
add_test(NAME Package.ConsumerBuildsAndRunsAgainstTheInstalledTree
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(Package.ConsumerBuildsAndRunsAgainstTheInstalledTree PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
