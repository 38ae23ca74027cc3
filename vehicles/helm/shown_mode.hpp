#pragma once
// The mode a helm is shown in (node reports, summary.json's modes, forehand plot's shading): its
// hierarchical mode while it drives, else its state (PARK, MALCONFIG), from one HELM_STATE.

#include <string>

namespace forehand::vehicles {

inline std::string shown_mode(const std::string& state, const std::string& mode) { return state == "DRIVE" ? mode : state; }

}  // namespace forehand::vehicles
