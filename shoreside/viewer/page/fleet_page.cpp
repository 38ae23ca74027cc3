#include "shoreside/viewer/page/fleet_page.hpp"

#include <stdexcept>

namespace forehand::shoreside {

// The template, built into the binary from fleet_page.html (embed_page.cmake).
extern const char* const kFleetPageTemplate;

namespace {
constexpr const char* kPlaceholder = "__FLEET_DATA__";
}

std::string script_safe_json(const nlohmann::json& j) {
  const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string safe;
  safe.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  return safe;
}

std::string fleet_page(const nlohmann::json& boot) {
  std::string page = kFleetPageTemplate;
  const size_t at = page.find(kPlaceholder);
  if (at == std::string::npos) throw std::logic_error("fleet page template has no data placeholder");
  page.replace(at, std::char_traits<char>::length(kPlaceholder), script_safe_json(boot));
  return page;
}

}  // namespace forehand::shoreside
