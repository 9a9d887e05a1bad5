find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# The graph viewer's debugger (graph_view/): the machine diagram and its layout, the condition
# text, the event log, the rewind ring and the `sinew view GRAPH.json` driver. A library that the
# app and its tests link (tests/apps), compiled once.
if(TARGET sinew::render AND TARGET sinew::graph AND TARGET sinew::scene)
  add_library(sinew_graph_view STATIC
    graph_view/graph_debugger.cpp
    graph_view/graph_diagram.cpp
    graph_view/graph_diagram_layout.cpp
    graph_view/event_log.cpp
    graph_view/rewind.cpp
    graph_view/motion_matcher_panel.cpp
    graph_view/view_graph_driver.cpp)
  # Dear ImGui's headers; its archive comes through sinew::render's link line (in the order the
  # archive needs: imgui, then stb and glfw).
  target_include_directories(sinew_graph_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/graph_view)
  target_include_directories(sinew_graph_view SYSTEM PUBLIC ${SINEW_IMGUI_INCLUDE_DIR})
  target_link_libraries(sinew_graph_view PUBLIC sinew::scene sinew::graph sinew::render)
  sinew_set_warnings(sinew_graph_view)
endif()

# The asset a graph file plays, with its clips_from entries (by joint name or retargeted), and the
# retargeting of --clips-from files: one copy for the CLI and the Python module.
add_library(sinew_clip_loading STATIC retarget_clips.cpp)
target_include_directories(sinew_clip_loading PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_clip_loading PUBLIC sinew::import PRIVATE sinew::offline)
if(TARGET sinew::graph)
  target_sources(sinew_clip_loading PRIVATE graph_asset.cpp)
  target_link_libraries(sinew_clip_loading PUBLIC sinew::graph)
endif()
sinew_set_warnings(sinew_clip_loading)

# `sinew edit`'s UI (graph_edit/): the editor model's session, canvas and panels in the viewer.
if(TARGET sinew::render AND TARGET sinew::editor)
  add_library(sinew_graph_edit STATIC
    graph_edit/edit_session.cpp
    graph_edit/edit_canvas.cpp
    graph_edit/edit_panels.cpp
    graph_edit/edit_properties.cpp
    graph_edit/blend_space_plot.cpp
    graph_edit/mask_editor.cpp
    graph_edit/edit_app.cpp)
  target_include_directories(sinew_graph_edit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/graph_edit)
  target_include_directories(sinew_graph_edit SYSTEM PUBLIC ${SINEW_IMGUI_INCLUDE_DIR})
  target_link_libraries(sinew_graph_edit PUBLIC sinew::editor sinew::graph sinew::import sinew::render sinew_clip_loading)
  sinew_set_warnings(sinew_graph_edit)
endif()

add_executable(sinew
  main.cpp
  commands/inspect_command.cpp
  commands/pose_command.cpp
  commands/bench_command.cpp
  commands/convert_command.cpp
  commands/mm_command.cpp
  commands/mm_run_command.cpp
  commands/retarget_command.cpp
  cli_util.cpp
  progress.cpp)
# The commands (commands/) include the app's shared headers (cli_util.hpp, commands.hpp, ...).
target_include_directories(sinew PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# `sinew --version` and inspect --json's "version": the CMake project version.
target_compile_definitions(sinew PRIVATE SINEW_VERSION="${PROJECT_VERSION}")
target_link_libraries(sinew PRIVATE sinew_clip_loading sinew::runtime sinew::parallel sinew::offline sinew::import sinew_text sinew_files CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET sinew::render)
  target_sources(sinew PRIVATE commands/render_command.cpp commands/view_command.cpp bench_draw.cpp)
  target_link_libraries(sinew PRIVATE sinew::render)
  target_compile_definitions(sinew PRIVATE SINEW_HAVE_RENDER)
endif()
if(TARGET sinew::graph)
  target_sources(sinew PRIVATE commands/graph_command.cpp commands/edit_command.cpp graph_loading.cpp foot_skate.cpp)
  target_link_libraries(sinew PRIVATE sinew::editor)
  if(TARGET sinew_graph_edit)
    target_link_libraries(sinew PRIVATE sinew_graph_edit)
    target_compile_definitions(sinew PRIVATE SINEW_HAVE_GRAPH_EDIT)
  endif()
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
    # --ground FILE for graph run and view: the scene's TerrainGround and a mesh of it.
    target_sources(sinew PRIVATE terrain.cpp)
    target_compile_definitions(sinew PRIVATE SINEW_HAVE_TERRAIN)
  endif()
  if(TARGET sinew_graph_view)
    # `sinew view GRAPH.json`: the viewer driven by a scene actor; its panel uses Dear ImGui
    # (the viewer's copy, src/render) and GLFW key codes.
    target_sources(sinew PRIVATE view_graph.cpp)
    target_link_libraries(sinew PRIVATE sinew_graph_view)
    target_compile_definitions(sinew PRIVATE SINEW_HAVE_GRAPH_VIEW)
  endif()
endif()
sinew_set_warnings(sinew)
install(TARGETS sinew RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
