# `cmake --install`: headers, static libraries, the `sinew` program and a CMake package, so that
# another project says find_package(Sinew CONFIG REQUIRED [COMPONENTS runtime graph ...]) and links
# Sinew::runtime, Sinew::graph, Sinew::import, Sinew::render or Sinew::scene. Each module is a
# component with its own export file and its own dependencies (cmake/SinewConfig.cmake.in), so a
# project that asks for the runtime alone needs GLM alone.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SINEW_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Sinew)

# sinew_install_module(TARGET COMPONENT [EXTRA_TARGETS ...]): installs the library (and helper
# targets its link interface names) in the export set Sinew<Component>Targets.
function(sinew_install_module target component)
  cmake_parse_arguments(ARG "" "" "EXTRA_TARGETS" ${ARGN})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  install(TARGETS ${target} ${ARG_EXTRA_TARGETS} EXPORT Sinew${component}Targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT Sinew${component}Targets NAMESPACE Sinew:: DESTINATION ${SINEW_INSTALL_CMAKEDIR}
    FILE Sinew_${component}Targets.cmake)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sinew/${component}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)
  set_property(GLOBAL APPEND PROPERTY SINEW_INSTALLED_COMPONENTS ${component})
endfunction()

# Called once at the end of the top-level CMakeLists.txt, when every module has been added.
function(sinew_install_package)
  get_property(components GLOBAL PROPERTY SINEW_INSTALLED_COMPONENTS)
  set(SINEW_COMPONENTS ${components})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SinewConfig.cmake.in
    ${PROJECT_BINARY_DIR}/SinewConfig.cmake INSTALL_DESTINATION ${SINEW_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/SinewConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/SinewConfig.cmake ${PROJECT_BINARY_DIR}/SinewConfigVersion.cmake
    DESTINATION ${SINEW_INSTALL_CMAKEDIR})
endfunction()
