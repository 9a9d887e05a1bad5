# sinew::tools: offline processing of runtime data (key reduction, motion-matching database builds
# and their JSON schema). It allocates freely, so it
# stays out of the runtime core; it needs nothing but the runtime (and GLM).
add_library(sinew_tools STATIC
  key_reduction.cpp
  motion_schema.cpp
  motion_database_build.cpp)
add_library(sinew::tools ALIAS sinew_tools)
target_include_directories(sinew_tools PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_tools PUBLIC sinew::runtime PRIVATE $<BUILD_INTERFACE:sinew_json_guard>)
sinew_set_warnings(sinew_tools)
sinew_install_module(sinew_tools tools)
