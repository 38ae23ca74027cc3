#pragma once

#include <vector>

#include "app/app.hpp"

namespace forehand::shoreside {

/// The apps of the shoreside process group, in the in-process host's iteration order.
const std::vector<const app::AppInfo*>& shoreside_apps();

/// The shoreside apps both hosts run for `m`: shoreside_apps(), the script app when the
/// mission has a script: list, the AIS replay when it has a traffic: block (the same on both hosts, so a scripted mission runs alike).
std::vector<const app::AppInfo*> mission_shoreside_apps(const mission::Mission& m);

/// The shoreside apps `forehand launch` starts for `m`: mission_shoreside_apps(), and the viewer when
/// the mission has a shoreside.viewer block (a page to watch is a launch's business; batches and
/// the in-process host run without it).
std::vector<const app::AppInfo*> launched_shoreside_apps(const mission::Mission& m);

/// Reads the mission's shoreside: block (unknown keys are errors) and builds every shoreside app once.
void validate_shoreside(const mission::Mission& m);

}  // namespace forehand::shoreside
