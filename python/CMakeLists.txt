# The `sinew` Python module (pybind11 from Debian's pybind11-dev): python/src/*.cpp, one file per
# concept, built as build/<preset>/python/sinew/_sinew*.so next to a copy of python/sinew/*.py,
# so that PYTHONPATH=build/<preset>/python imports it. `pip install .` builds the same module
# through pyproject.toml (scikit-build-core), with only the `python` install component.
#
# SINEW_BUILD_PYTHON: AUTO (default) builds it when Python 3 and pybind11 are found and the build
# is not a sanitizer build (an ASan module cannot be loaded by a plain interpreter); ON requires
# them; OFF skips it.
set(SINEW_BUILD_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when pybind11 is found, not with -fsanitize), ON or OFF")
set_property(CACHE SINEW_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(SINEW_BUILD_PYTHON STREQUAL "OFF")
  return()
endif()
set(_sinew_python_required "")
if(SINEW_BUILD_PYTHON STREQUAL "ON")
  set(_sinew_python_required REQUIRED)
elseif(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "Python module: off in a sanitizer build (SINEW_BUILD_PYTHON=AUTO)")
  return()
endif()
if(NOT TARGET sinew::graph OR NOT TARGET sinew::render)
  if(_sinew_python_required)
    message(FATAL_ERROR "SINEW_BUILD_PYTHON=ON needs the graph and render modules")
  endif()
  message(STATUS "Python module: off (needs the graph and render modules)")
  return()
endif()

# The interpreter: the one given (pip passes its own), else the first of `python3` on PATH and
# /usr/bin/python3 that imports numpy and pytest (Debian's python3-numpy and python3-pytest serve
# /usr/bin/python3; a pyenv or venv python3 earlier on PATH may lack them), else FindPython's.
if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED Python_EXECUTABLE)
  find_program(_sinew_path_python3 NAMES python3 NO_CACHE)
  foreach(candidate ${_sinew_path_python3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy, pytest"
        RESULT_VARIABLE _sinew_probe OUTPUT_QUIET ERROR_QUIET)
      if(_sinew_probe EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "Python interpreter for the module and its tests")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module ${_sinew_python_required})
if(Python3_FOUND)
  # Debian's pybind11-dev, else the pybind11 of that interpreter (pip's build environment).
  find_package(pybind11 2.10 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -m pybind11 --cmakedir
      OUTPUT_VARIABLE _sinew_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    find_package(pybind11 2.10 CONFIG ${_sinew_python_required} HINTS "${_sinew_pybind11_dir}")
  endif()
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module: off (Python 3 development files or pybind11 not found; apt-get install python3-dev pybind11-dev)")
  return()
endif()
message(STATUS "Python module: on (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")

# The static libraries the module links must be position-independent code to go into a shared
# object (Debian's GCC builds PIE by default, which a shared object cannot take). Set on the
# libraries themselves so that the CLI, tests and benchmarks keep using one copy of each;
# -fno-semantic-interposition keeps GCC inlining across their global functions as it does for
# PIE (bench/README.md's instruction counts are unchanged by it).
function(sinew_make_pic target)
  if(TARGET ${target})
    get_target_property(aliased ${target} ALIASED_TARGET)
    if(aliased)
      set(target ${aliased})
    endif()
    get_target_property(type ${target} TYPE)
    get_target_property(imported ${target} IMPORTED)
    if(type STREQUAL "STATIC_LIBRARY" AND NOT imported)
      set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
      target_compile_options(${target} PRIVATE -fno-semantic-interposition)
    endif()
  endif()
endfunction()
foreach(lib sinew::runtime sinew::offline sinew::import sinew::graph sinew::render sinew_clip_loading)
  sinew_make_pic(${lib})
endforeach()

pybind11_add_module(_sinew MODULE
  src/module.cpp
  src/common.cpp
  src/asset.cpp
  src/pose.cpp
  src/graph.cpp
  src/render.cpp
  src/motion.cpp
  src/motion_matcher.cpp
  src/retarget.cpp)
target_link_libraries(_sinew PRIVATE sinew::offline sinew::import sinew::graph sinew::render sinew_clip_loading)
target_compile_definitions(_sinew PRIVATE SINEW_VERSION="${PROJECT_VERSION}")
sinew_set_warnings(_sinew)
# pybind11's templates make the bindings the slowest translation units of the build; line tables
# (-g1) instead of full debug info compile python/src/graph.cpp in 21% less time (16.5 s against
# 20.8 s of CPU here), and a traceback still has file:line.
target_compile_options(_sinew PRIVATE $<$<CONFIG:RelWithDebInfo>:-g1>)
set(SINEW_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/sinew)
set_target_properties(_sinew PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SINEW_PYTHON_PACKAGE_DIR})

# The pure-Python part of the package, copied next to the module at build time.
file(GLOB _sinew_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sinew/*.py)
set(_sinew_python_copies "")
foreach(source ${_sinew_python_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${SINEW_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${SINEW_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${source} VERBATIM)
  list(APPEND _sinew_python_copies ${SINEW_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(sinew_python_package ALL DEPENDS ${_sinew_python_copies})
add_dependencies(_sinew sinew_python_package)

# pip install . (scikit-build-core): the package only, not the C++ install.
install(TARGETS _sinew LIBRARY DESTINATION sinew COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${_sinew_python_sources} DESTINATION sinew COMPONENT python EXCLUDE_FROM_ALL)

# pytest in ctest: needs numpy and pytest in the interpreter the module was built for.
if(SINEW_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy, pytest"
    RESULT_VARIABLE _sinew_probe OUTPUT_QUIET ERROR_QUIET)
  if(_sinew_probe EQUAL 0)
    add_test(NAME Python.Pytest
      COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(Python.Pytest PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SINEW_CLI=$<TARGET_FILE:sinew>;SINEW_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg"
      TIMEOUT 600)
  else()
    message(STATUS "Python tests: off (${Python3_EXECUTABLE} cannot import numpy and pytest; apt-get install python3-numpy python3-pytest)")
  endif()
endif()
