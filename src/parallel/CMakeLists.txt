# sinew::parallel: a loop over many characters on several threads, for the scene and the bench
# (oneTBB, Debian's libtbb-dev). The runtime never links it.
find_package(TBB REQUIRED)
add_library(sinew_parallel STATIC pool.cpp)
add_library(sinew::parallel ALIAS sinew_parallel)
target_include_directories(sinew_parallel PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_parallel PRIVATE TBB::tbb)
sinew_set_warnings(sinew_parallel)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sinew/parallel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)
