# The README's module table checked against the code (module_rules.cmake): includes read from the
# sources, link libraries from the targets as configured here.
set(links_file ${CMAKE_CURRENT_BINARY_DIR}/module_links.txt)
set(links "")
foreach(m common runtime parallel offline import graph editor render scene)
  set(targets sinew_${m})
  if(m STREQUAL "common")
    set(targets sinew_json_guard sinew_text)
  endif()
  set(libs "")
  foreach(t ${targets})
    if(TARGET ${t})
      get_target_property(direct ${t} LINK_LIBRARIES)
      get_target_property(interface ${t} INTERFACE_LINK_LIBRARIES)
      foreach(l ${direct} ${interface})
        if(l)
          list(APPEND libs "${l}")
        endif()
      endforeach()
    endif()
  endforeach()
  string(APPEND links "${m}=${libs}\n")
endforeach()
file(WRITE ${links_file} "${links}")

set(rules ${CMAKE_CURRENT_SOURCE_DIR}/module_rules.cmake)
add_test(NAME module_rules
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DLINKS=${links_file} -DREQUIRE_FILES=ON -P ${rules})
# The check fails where it should: a runtime file including an importer header, and a render
# target linking the importer (tests/modules/broken/).
add_test(NAME module_rules_catches_an_include
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/broken -DREADME=${PROJECT_SOURCE_DIR}/README.md -P ${rules})
set_tests_properties(module_rules_catches_an_include PROPERTIES
  PASS_REGULAR_EXPRESSION "src/runtime/uses_import.cpp: #include \"sinew/import/asset.hpp\" \\(runtime never uses import\\)")
add_test(NAME module_rules_catches_a_link
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/broken -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DLINKS=${CMAKE_CURRENT_SOURCE_DIR}/broken/links.txt -P ${rules})
set_tests_properties(module_rules_catches_a_link PROPERTIES
  PASS_REGULAR_EXPRESSION "render links sinew::import \\(render never uses import\\)")
