find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(sinew
  main.cpp
  inspect_command.cpp
  pose_command.cpp
  bench_command.cpp
  cli_util.cpp)
target_link_libraries(sinew PRIVATE sinew::runtime sinew::import CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET sinew::render)
  target_sources(sinew PRIVATE render_command.cpp view_command.cpp)
  target_link_libraries(sinew PRIVATE sinew::render)
  target_compile_definitions(sinew PRIVATE SINEW_HAVE_RENDER)
endif()
if(TARGET sinew::graph)
  target_sources(sinew PRIVATE graph_command.cpp)
  target_link_libraries(sinew PRIVATE sinew::graph)
  target_compile_definitions(sinew PRIVATE SINEW_HAVE_GRAPH)
endif()
if(TARGET sinew::scene)
  target_link_libraries(sinew PRIVATE sinew::scene)
  target_compile_definitions(sinew PRIVATE SINEW_HAVE_SCENE)
endif()
sinew_set_warnings(sinew)
