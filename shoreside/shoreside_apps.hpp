#pragma once

#include <vector>

#include "app/app.hpp"

namespace forehand::shoreside {

/// The apps of the shoreside process group, in the in-process host's iteration order.
const std::vector<const app::AppInfo*>& shoreside_apps();

/// Reads the mission's shoreside: block (unknown keys are errors) and builds every shoreside app once.
void validate_shoreside(const mission::Mission& m);

}  // namespace forehand::shoreside
