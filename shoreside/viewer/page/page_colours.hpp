#pragma once
// Colours shared by every page that draws the fleet (the live viewer and the replay file), so a
// vessel and an encounter class look the same in both.

#include <cstddef>
#include <string>

namespace forehand::shoreside {

/// The colour of the i-th vessel in mission order ("#rrggbb"); distinct from the lane and the
/// encounter colours, repeating after the palette's end.
std::string track_colour(size_t i);

/// The colour of an encounter class ("encounter", "near_miss", "collision"; grey for anything else).
std::string encounter_colour(const std::string& event_class);

}  // namespace forehand::shoreside
