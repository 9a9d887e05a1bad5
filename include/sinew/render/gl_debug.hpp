// KHR_debug: GL errors reported by the driver as they happen, counted so tests can assert none.
#pragma once

#include <cstddef>

namespace sinew::render {

// Installs a synchronous KHR_debug callback on the current context that prints errors and
// warnings to stderr (notifications are dropped) and counts GL errors. Returns false when the
// context has neither KHR_debug nor GL 4.3.
bool install_gl_debug_output();

// GL errors reported through KHR_debug since the process started (all contexts), plus errors
// found by check_gl_errors.
std::size_t gl_error_count();

// Drains glGetError(), printing each error with `where`; returns how many there were. Works
// without KHR_debug.
std::size_t check_gl_errors(const char* where);

}  // namespace sinew::render
