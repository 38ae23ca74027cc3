#pragma once
// Writes a ReplayData as one self-contained HTML page: inline CSS and JavaScript, the data as
// inline JSON, no request to anything outside the file (no CDN, no web fonts, no images).

#include <nlohmann/json.hpp>

#include <string>

#include "tools/replay/replay_data.hpp"

namespace forehand::replay {

/// The colour of the i-th track ("#rrggbb"); distinct from the lane and the encounter colours,
/// repeating after the palette's end.
std::string track_colour(size_t i);

/// The colour of an encounter class ("encounter", "near_miss", "collision"; grey for anything else).
std::string encounter_colour(const std::string& event_class);

/// The data the page draws, as the JSON embedded in it: positions rounded to centimetres, times to
/// hundredths of a second, headings to tenths of a degree, so a long run stays small. The density
/// layer's cells are exact (aistools::grid_json, with its colour scale as "palette").
nlohmann::json to_page_json(const ReplayData& data);

/// The whole page.
std::string render_html(const ReplayData& data);

}  // namespace forehand::replay
