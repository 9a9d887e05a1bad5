# Header-only helpers shared by modules that read untrusted text (import, graph). Internal: not
# part of any public header.
find_package(nlohmann_json REQUIRED)
add_library(sinew_json_guard INTERFACE)
target_include_directories(sinew_json_guard INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sinew_json_guard INTERFACE nlohmann_json::nlohmann_json)

# UTF-8 validity and escaping of names from files (import warnings, the CLI's JSON output).
add_library(sinew_text INTERFACE)
target_include_directories(sinew_text INTERFACE ${PROJECT_SOURCE_DIR}/src)

# What a path names (regular file, FIFO, device, directory), asked before any path is opened.
add_library(sinew_files INTERFACE)
target_include_directories(sinew_files INTERFACE ${PROJECT_SOURCE_DIR}/src)
