# sinew::scene: a world of actors made of components (scene transform, input, animation graph,
# skeletal mesh) ticking in a defined order. Depends on runtime, graph and render (for the
# RenderModel a mesh component carries and draw_world), and on sinew::parallel (oneTBB) for the
# animation phases on several threads; never on import: apps wire assets in.
add_library(sinew_scene STATIC
  world.cpp
  scene_component.cpp
  input_component.cpp
  animation_component.cpp
  ground.cpp
  ground_follower.cpp
  terrain_ground.cpp
  skeletal_mesh_component.cpp
  character.cpp
  draw.cpp)
add_library(sinew::scene ALIAS sinew_scene)
target_include_directories(sinew_scene PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_scene PUBLIC sinew::runtime sinew::graph sinew::render PRIVATE sinew::parallel)
sinew_set_warnings(sinew_scene)
sinew_install_module(sinew_scene scene EXTRA_TARGETS sinew_parallel)
