find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(sinew
  main.cpp
  inspect_command.cpp
  pose_command.cpp
  bench_command.cpp
  convert_command.cpp
  retarget_command.cpp
  cli_util.cpp
  progress.cpp)
# `sinew --version` and inspect --json's "version": the CMake project version.
target_compile_definitions(sinew PRIVATE SINEW_VERSION="${PROJECT_VERSION}")
target_link_libraries(sinew PRIVATE sinew::runtime sinew::parallel sinew::tools sinew::import sinew_text CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET sinew::render)
  target_sources(sinew PRIVATE render_command.cpp view_command.cpp bench_draw.cpp)
  target_link_libraries(sinew PRIVATE sinew::render)
  target_compile_definitions(sinew PRIVATE SINEW_HAVE_RENDER)
endif()
if(TARGET sinew::graph)
  target_sources(sinew PRIVATE graph_command.cpp graph_loading.cpp foot_skate.cpp)
  if(TARGET sinew::render)
    target_sources(sinew PRIVATE graph_render.cpp)
  endif()
  target_link_libraries(sinew PRIVATE sinew::graph)
  target_compile_definitions(sinew PRIVATE SINEW_HAVE_GRAPH)
endif()
if(TARGET sinew::scene)
  target_link_libraries(sinew PRIVATE sinew::scene)
  target_compile_definitions(sinew PRIVATE SINEW_HAVE_SCENE)
  if(TARGET sinew::render AND TARGET sinew::graph)
    # `sinew view GRAPH.json`: the viewer driven by a scene actor; its panel uses Dear ImGui
    # (the viewer's copy, src/render) and GLFW key codes.
    target_sources(sinew PRIVATE view_graph.cpp view_graph_driver.cpp graph_debugger.cpp graph_diagram.cpp
      graph_diagram_layout.cpp event_log.cpp rewind.cpp)
    target_link_libraries(sinew PRIVATE sinew_imgui)
    target_compile_definitions(sinew PRIVATE SINEW_HAVE_GRAPH_VIEW)
  endif()
endif()
sinew_set_warnings(sinew)
install(TARGETS sinew RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
