# The runtime alone: find_package needs GLM and nothing else (no importer, JSON or GL packages).
cmake_minimum_required(VERSION 3.25)
project(sinew_runtime_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(Sinew 0.1 CONFIG REQUIRED COMPONENTS runtime)
if(TARGET Sinew::import OR TARGET Sinew::graph)
  message(FATAL_ERROR "COMPONENTS runtime loaded more than the runtime")
endif()
add_executable(two_joints two_joints.cpp)
target_link_libraries(two_joints PRIVATE Sinew::runtime)
