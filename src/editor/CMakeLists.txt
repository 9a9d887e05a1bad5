# sinew::editor: the graph editor's model (docs/editor.md). Uses the graph module (the kind list
# and the loader, for validation) and nlohmann-json; no GL, no ImGui, no files.
find_package(nlohmann_json REQUIRED)
add_library(sinew_editor STATIC
  canonical_json.cpp
  kind_schema.cpp
  document.cpp
  edit.cpp
  references.cpp
  node_operations.cpp
  list_operations.cpp
  positions.cpp
  validation.cpp)
add_library(sinew::editor ALIAS sinew_editor)
target_include_directories(sinew_editor PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(sinew_editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_editor PUBLIC sinew::graph nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:sinew_json_guard>)
sinew_set_warnings(sinew_editor)
