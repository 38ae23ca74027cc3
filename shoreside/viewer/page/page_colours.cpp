#include "shoreside/viewer/page/page_colours.hpp"

#include <array>

namespace forehand::shoreside {

namespace {
// Blues, purples, greens and browns: none close to the encounter classes' yellow, orange and
// red, nor to the grey lane, so a track pixel is never mistaken for either.
constexpr std::array<const char*, 10> kTrackPalette = {"#1f5fd6", "#8e24aa", "#00897b", "#d81b8c", "#6d4c41",
                                                       "#283593", "#0097c4", "#558b2f", "#7e57c2", "#37474f"};
}  // namespace

std::string track_colour(size_t i) { return kTrackPalette[i % kTrackPalette.size()]; }

std::string encounter_colour(const std::string& event_class) {
  if (event_class == "encounter") return "#f2c200";
  if (event_class == "near_miss") return "#f57c00";
  if (event_class == "collision") return "#e0001b";
  return "#9e9e9e";
}

}  // namespace forehand::shoreside
