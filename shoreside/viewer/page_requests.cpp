#include "shoreside/viewer/page_requests.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace forehand::shoreside {

namespace {

using nlohmann::json;

ParsedRequest refuse(std::string category, std::string reason, std::optional<int64_t> id = std::nullopt) {
  return {std::nullopt, Refusal{std::move(category), std::move(reason), id}};
}

const std::set<std::string>& verbs() {
  static const std::set<std::string> v{"DEPLOY", "RETURN", "STATION", "ALLSTOP"};
  return v;
}

// Compares without stopping at the first difference, so response time says nothing of the token.
bool same_token(const std::string& a, const std::string& b) {
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

bool is_string(const json& j, const char* key) { return j.contains(key) && j[key].is_string(); }

}  // namespace

ParsedRequest parse_page_request(std::string_view text, const std::string& token, const std::set<std::string>& vessels,
                                 const std::map<std::string, std::string>& uncommandable) {
  constexpr size_t kMaxFrame = 4096;  // a request is a few dozen bytes
  if (text.size() > kMaxFrame) return refuse("malformed", "frame of " + std::to_string(text.size()) + " bytes; at most 4096");
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return refuse("malformed", "not JSON");
  if (!j.is_object()) return refuse("malformed", "not a JSON object");
  std::optional<int64_t> id;
  if (j.contains("id")) {
    if (!j["id"].is_number_integer()) return refuse("malformed", "'id' must be an integer");
    id = j["id"].get<int64_t>();
  }
  if (!is_string(j, "type")) return refuse("malformed", "no 'type' (command or point)", id);
  const std::string type = j["type"];
  if (type != "command" && type != "point") return refuse("unknown command", "unknown type '" + type + "'; allowed: command, point", id);
  if (!is_string(j, "token")) return refuse("bad token", "no 'token': commands need the launch's token (the viewer printed it)", id);
  if (!same_token(j["token"].get<std::string>(), token)) return refuse("bad token", "wrong token", id);
  PageRequest r;
  r.id = id.value_or(0);
  if (type == "command") {
    if (!is_string(j, "verb")) return refuse("malformed", "no 'verb'", id);
    r.verb = j["verb"];
    if (!verbs().count(r.verb)) return refuse("unknown command", "unknown verb '" + r.verb + "'; allowed: DEPLOY, RETURN, STATION, ALLSTOP", id);
    if (!is_string(j, "vessel")) return refuse("malformed", "no 'vessel'", id);
    r.vessel = j["vessel"];
    if (const auto it = uncommandable.find(r.vessel); it != uncommandable.end() && !vessels.count(r.vessel)) {
      return refuse("not commandable", "'" + r.vessel + "' " + it->second, id);
    }
    if (r.vessel != "all" && !vessels.count(r.vessel)) return refuse("unknown vessel", "no vessel named '" + r.vessel + "'", id);
    return {r, std::nullopt};
  }
  r.kind = PageRequest::Kind::point;
  if (!is_string(j, "name") || j["name"].get<std::string>().empty()) return refuse("malformed", "no 'name' for the point", id);
  r.name = j["name"];
  if (r.name.size() > 64) return refuse("bad value", "'name' longer than 64 characters", id);
  for (const char* key : {"x", "y"}) {
    if (!j.contains(key) || !j[key].is_number()) return refuse("malformed", std::string("'") + key + "' must be a number", id);
    const double v = j[key].get<double>();
    if (!std::isfinite(v) || std::abs(v) > 1e7) return refuse("bad value", std::string("'") + key + "' out of range", id);
  }
  r.x = j["x"];
  r.y = j["y"];
  return {r, std::nullopt};
}

}  // namespace forehand::shoreside
