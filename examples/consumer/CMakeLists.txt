# A project outside Sinew's tree that uses an installed Sinew:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=/where/sinew/is/installed
cmake_minimum_required(VERSION 3.25)
project(sinew_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(Sinew 0.1 CONFIG REQUIRED COMPONENTS graph import)
add_executable(play_graph play_graph.cpp)
target_link_libraries(play_graph PRIVATE Sinew::graph Sinew::import)
