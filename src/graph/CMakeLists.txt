# sinew::graph: animation player, graph definition (JSON + builder), per-character instance.
# Depends on the runtime and nlohmann-json only.
find_package(nlohmann_json REQUIRED)

# The shared machinery here; each node kind in its folder under nodes/ (nodes/kinds.cpp: the
# table), whose sources are taken whole: adding a kind's folder needs no line here.
file(GLOB node_kind_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*/*.cpp)
add_library(sinew_graph STATIC
  player.cpp
  desc.cpp
  ik_desc.cpp
  expression.cpp
  compile.cpp
  compile_clips.cpp
  compile_events.cpp
  compile_inputs.cpp
  compile_masks.cpp
  load_json.cpp
  load_inputs.cpp
  load_masks.cpp
  binding.cpp
  bind_events.cpp
  contacts.cpp
  contact_setup.cpp
  curves.cpp
  curve_setup.cpp
  bind_curves.cpp
  bind_joints.cpp
  bind_root_motion.cpp
  events.cpp
  sync_groups.cpp
  root_motion.cpp
  instance.cpp
  script.cpp
  trace.cpp
  inspect.cpp
  leg_reach.cpp
  nodes/kinds.cpp
  ${node_kind_sources})
add_library(sinew::graph ALIAS sinew_graph)
target_include_directories(sinew_graph PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(sinew_graph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_graph PUBLIC sinew::runtime nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:sinew_json_guard> $<BUILD_INTERFACE:sinew_files>)
sinew_set_warnings(sinew_graph)
sinew_install_module(sinew_graph graph)

# graph_bench (optional): ns per character-frame of the demo graph. Needs Google Benchmark and
# the importer (for the RobotExpressive asset); never run by ctest.
if(SINEW_BUILD_BENCH AND TARGET sinew::import)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(graph_bench ${PROJECT_SOURCE_DIR}/bench/graph_bench.cpp)
    target_link_libraries(graph_bench PRIVATE sinew::graph sinew::import benchmark::benchmark)
    target_compile_definitions(graph_bench PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    sinew_set_warnings(graph_bench)
    add_executable(locomotion_bench ${PROJECT_SOURCE_DIR}/bench/locomotion_bench.cpp)
    target_link_libraries(locomotion_bench PRIVATE sinew::graph sinew::import benchmark::benchmark)
    target_compile_definitions(locomotion_bench PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    sinew_set_warnings(locomotion_bench)
    add_executable(layers_bench ${PROJECT_SOURCE_DIR}/bench/layers_bench.cpp)
    target_link_libraries(layers_bench PRIVATE sinew::graph sinew::import benchmark::benchmark)
    target_compile_definitions(layers_bench PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    sinew_set_warnings(layers_bench)
  endif()
endif()
