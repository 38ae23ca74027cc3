#pragma once

#include <vector>

#include "app/app.hpp"

namespace forehand::vehicles {

/// The apps of one vessel's process group, in the in-process host's fixed iteration order.
const std::vector<const app::AppInfo*>& vessel_apps();

/// The apps that run on vessel `v`, in the same order: all of them, or the ones its `apps:` list
/// names (the thesis's contacts ran no pTrafficDensity). Throws mission::ConfigError for a list
/// that is not a list of app kinds, names one twice, or leaves out sim.
std::vector<const app::AppInfo*> vessel_apps(const mission::Mission& m, const mission::VesselSpec& v);

/// Builds every app of every vessel once, so a bad block anywhere is reported before a run starts.
void validate_vessels(const mission::Mission& m);

}  // namespace forehand::vehicles
