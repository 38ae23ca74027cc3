#pragma once

#include <vector>

#include "app/app.hpp"

namespace forehand::vehicles {

/// The apps of one vessel's process group, in the in-process host's fixed iteration order.
const std::vector<const app::AppInfo*>& vessel_apps();

/// Builds every app of every vessel once, so a bad block anywhere is reported before a run starts.
void validate_vessels(const mission::Mission& m);

}  // namespace forehand::vehicles
