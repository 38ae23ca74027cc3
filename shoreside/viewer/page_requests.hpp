#pragma once
// What a page may ask of the viewer, read from one WebSocket text frame. Everything is checked
// here: the JSON, the fields and their types, the token, the verb and the vessel; a frame that
// fails gets a reason for the page and a category for the viewer's appcast.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace forehand::shoreside {

/// A fleet command (the CLI's deploy / return / station / allstop) or a clicked point to publish.
struct PageRequest {
  enum class Kind { command, point };
  Kind kind = Kind::command;
  int64_t id = 0;           // the page's own number for the request, echoed in the reply
  std::string verb;         // DEPLOY | RETURN | STATION | ALLSTOP
  std::string vessel;       // a vessel name or "all"
  std::string name;         // the point's name
  double x = 0, y = 0;      // the point, metres
};

/// Why a frame was refused: the category is what the appcast counts.
struct Refusal {
  std::string category;  // "malformed" | "bad token" | "unknown command" | "unknown vessel" | "not commandable" | "bad value"
  std::string reason;    // for the page, naming the field
  std::optional<int64_t> id;
};

struct ParsedRequest {
  std::optional<PageRequest> request;
  std::optional<Refusal> refusal;
};

/// Reads `{"type":"command","id":N,"token":"...","verb":"ALLSTOP","vessel":"henry"}` or
/// `{"type":"point","id":N,"token":"...","name":"p1","x":12.5,"y":-40}`. `vessels` are the ones a
/// command may name; `uncommandable` the vessels shown that take none, each with why (e.g. "is a
/// recorded AIS contact (MMSI 219000873): it takes no commands"), refused as "not commandable".
ParsedRequest parse_page_request(std::string_view text, const std::string& token, const std::set<std::string>& vessels,
                                 const std::map<std::string, std::string>& uncommandable = {});

}  // namespace forehand::shoreside
