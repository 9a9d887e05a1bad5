#include "view_graph_driver.hpp"

#include <cctype>
#include <cstdlib>

namespace sinew::cli {

// "0.5:W,2:SHIFT,4:-SHIFT" -> events in time order (stable for equal times).
Result<std::vector<KeyEvent>> parse_keys(std::string_view text) {
  std::vector<KeyEvent> events;
  std::size_t begin = 0;
  while (begin <= text.size() && !text.empty()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item(text.substr(begin, comma - begin));
    begin = comma + 1;
    const std::size_t colon = item.find(':');
    const std::string why = "--keys: '" + item + "': ";
    if (colon == std::string::npos) return Error{why + "want TIME:KEY or TIME:-KEY"};
    char* end = nullptr;
    const std::string time_text = item.substr(0, colon);
    const double t_s = std::strtod(time_text.c_str(), &end);
    if (time_text.empty() || end != time_text.c_str() + time_text.size() || !std::isfinite(t_s) || t_s < 0.0) {
      return Error{why + "the time must be a number of seconds >= 0"};
    }
    std::string_view key = std::string_view(item).substr(colon + 1);
    KeyEvent event;
    event.t_s = t_s;
    if (!key.empty() && key.front() == '-') {
      event.down = false;
      key.remove_prefix(1);
    }
    std::string upper(key);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const auto found = std::find_if(kNamedKeys.begin(), kNamedKeys.end(), [&](const NamedKey& k) { return k.name == upper; });
    if (found == kNamedKeys.end()) return Error{why + "unknown key (W A S D UP DOWN LEFT RIGHT SHIFT SPACE 1 2 P [ ])"};
    event.key = static_cast<std::size_t>(found - kNamedKeys.begin());
    events.push_back(event);
    if (comma == text.size()) break;
  }
  std::stable_sort(events.begin(), events.end(), [](const KeyEvent& a, const KeyEvent& b) { return a.t_s < b.t_s; });
  return events;
}

}  // namespace sinew::cli
