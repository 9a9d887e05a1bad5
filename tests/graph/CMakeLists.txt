sinew_add_test(graph_tests
  SOURCES player_test.cpp expression_test.cpp machine_test.cpp load_errors_test.cpp builder_bind_test.cpp trace_script_test.cpp
          hostile_input_test.cpp root_motion_test.cpp blend_space_test.cpp inertialization_test.cpp events_test.cpp sync_group_test.cpp
          layer_test.cpp additive_test.cpp layer_errors_test.cpp contacts_test.cpp
          ik_test.cpp
  LIBS sinew::graph)

# Replaces global operator new to count allocations: its own binary.
sinew_add_test(graph_alloc_tests SOURCES alloc_test.cpp LIBS sinew::graph)

# Runs the sinew program on examples/robot-locomotion.json (needs the importer and the CLI).
find_package(nlohmann_json REQUIRED)
if(TARGET sinew AND TARGET sinew::import)
  sinew_add_test(graph_cli_tests GL SOURCES graph_cli_test.cpp ik_cli_test.cpp feet_cli_test.cpp
                 LIBS sinew::import sinew::runtime nlohmann_json::nlohmann_json sinew_test_run)
  add_dependencies(graph_cli_tests sinew)
  sinew_add_test(graph_layers_cli_tests GL SOURCES graph_layers_cli_test.cpp
                 LIBS sinew::import sinew::runtime nlohmann_json::nlohmann_json sinew_test_run)
  add_dependencies(graph_layers_cli_tests sinew)
endif()

# docs/graph.schema.json accepts the examples and rejects shape errors (needs python3-jsonschema).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import jsonschema"
                  RESULT_VARIABLE sinew_no_jsonschema OUTPUT_QUIET ERROR_QUIET)
  if(sinew_no_jsonschema EQUAL 0)
    add_test(NAME graph_schema_accepts_examples
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
                     ${PROJECT_SOURCE_DIR}/docs/graph.schema.json ${PROJECT_SOURCE_DIR}/examples/robot-locomotion.json
                     ${PROJECT_SOURCE_DIR}/examples/robot-nested.json
                     ${PROJECT_SOURCE_DIR}/examples/pab-locomotion.json ${PROJECT_SOURCE_DIR}/examples/robot-blendspace-2d.json
                     ${PROJECT_SOURCE_DIR}/examples/robot-inertialize.json
                     ${PROJECT_SOURCE_DIR}/examples/robot-layers.json
                     ${PROJECT_SOURCE_DIR}/examples/robot-ik.json ${PROJECT_SOURCE_DIR}/examples/pab-feet.json
                     ${PROJECT_SOURCE_DIR}/examples/robot-mirror.json ${PROJECT_SOURCE_DIR}/examples/pab-mirror.json
                     ${PROJECT_SOURCE_DIR}/examples/robot-pab-clips.json
                     ${PROJECT_SOURCE_DIR}/examples/pab-foot-locks.json
                     ${PROJECT_SOURCE_DIR}/examples/pab-locomotion-warped.json
                     ${PROJECT_SOURCE_DIR}/examples/motion-matching-locked.json)
  endif()
endif()

# The mirror node against an independent reflection on the robot and the PAB biped (needs the
# importer).
if(TARGET sinew::import)
  sinew_add_test(graph_mirror_tests SOURCES mirror_test.cpp LIBS sinew::graph sinew::import)
endif()

# One hour of graph time on the robot (needs the importer); counts allocations: its own binary.
if(TARGET sinew::import)
  sinew_add_test(graph_soak_tests SOURCES soak_test.cpp LIBS sinew::graph sinew::import)
endif()

# Curves through every node, AnimatedMorphCube's morph weights (needs the importer).
if(TARGET sinew::import)
  sinew_add_test(graph_curves_tests SOURCES curves_test.cpp LIBS sinew::graph sinew::import)
  # Counts allocations: its own binary.
  sinew_add_test(graph_curves_alloc_tests SOURCES curves_alloc_test.cpp LIBS sinew::graph sinew::import)
endif()

# The foot lock node on the PAB biped (needs the importer).
if(TARGET sinew::import)
  sinew_add_test(graph_foot_locks_tests SOURCES foot_locks_test.cpp LIBS sinew::graph sinew::import)
  # The motion-matching node on the O3DE clips against the runtime controller (builds their database).
  sinew_add_test(graph_motion_matchers_tests SOURCES motion_matchers_test.cpp motion_matchers_contacts_test.cpp LIBS sinew::graph sinew::import sinew::offline)
  # Counts allocations: its own binary.
  sinew_add_test(graph_motion_matchers_alloc_tests SOURCES motion_matchers_alloc_test.cpp LIBS sinew::graph sinew::import sinew::offline)
endif()

# Stride and orientation warps on the PAB biped (needs the importer).
if(TARGET sinew::import)
  sinew_add_test(graph_warps_tests SOURCES warps_test.cpp warped_chain_poses_test.cpp LIBS sinew::graph sinew::import)
endif()
