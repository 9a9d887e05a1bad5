# sinew::render: OpenGL 3.3 core drawing of runtime meshes (GPU and CPU skinning), debug draw,
# camera, EGL headless and GLFW window contexts, image output and the viewer. Depends on the
# runtime, never on import: apps hand it runtime types.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glfw3 REQUIRED)

# Dear ImGui from Debian's libimgui-dev: a static library with the GLFW and OpenGL 3 backends
# compiled in (headers under /usr/include/imgui).
find_library(SINEW_IMGUI_LIBRARY NAMES imgui REQUIRED)
find_path(SINEW_IMGUI_INCLUDE_DIR NAMES imgui.h PATH_SUFFIXES imgui REQUIRED)
add_library(sinew_imgui INTERFACE)
target_link_libraries(sinew_imgui INTERFACE ${SINEW_IMGUI_LIBRARY} PkgConfig::STB glfw ${CMAKE_DL_LIBS})
target_include_directories(sinew_imgui SYSTEM INTERFACE ${SINEW_IMGUI_INCLUDE_DIR})

add_library(sinew_render STATIC
  gl_object.cpp
  gl_debug.cpp
  headless_context.cpp
  window_context.cpp
  shader_program.cpp
  shader_sources.cpp
  texture_upload.cpp
  palette_buffer.cpp
  mesh_upload.cpp
  morph_buffer.cpp
  renderer.cpp
  crowd_renderer.cpp
  bounds.cpp
  camera.cpp
  debug_draw.cpp
  offscreen_target.cpp
  image_file.cpp
  frame_writer.cpp
  pose_evaluator.cpp
  framing.cpp
  offline_render.cpp
  viewer/playback.cpp
  viewer/viewer_panel.cpp
  viewer/viewer.cpp)
add_library(sinew::render ALIAS sinew_render)
target_include_directories(sinew_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_render
  PUBLIC sinew::runtime
  PRIVATE sinew_imgui PkgConfig::EPOXY PkgConfig::STB glfw)
sinew_set_warnings(sinew_render)
sinew_install_module(sinew_render render EXTRA_TARGETS sinew_imgui)
