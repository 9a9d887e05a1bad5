# sinew::tools: offline processing of runtime data (key reduction, retarget profiles and the
# humanoid auto map). It allocates freely, so it stays out of the runtime core; it needs nothing
# but the runtime (and GLM), and nlohmann-json for profile files.
find_package(nlohmann_json REQUIRED)
add_library(sinew_tools STATIC
  key_reduction.cpp
  humanoid_map.cpp
  retarget_profile.cpp
  retarget_reference.cpp
  retarget_clip.cpp)
add_library(sinew::tools ALIAS sinew_tools)
target_include_directories(sinew_tools PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_tools PUBLIC sinew::runtime nlohmann_json::nlohmann_json)
sinew_set_warnings(sinew_tools)
sinew_install_module(sinew_tools tools)
