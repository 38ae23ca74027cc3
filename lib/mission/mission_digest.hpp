#pragma once
// A mission's identity beyond its id: the document as loaded, re-emitted, and a short digest of
// it. Two launches of one mission file agree on it on any machine; a copy of the mission with
// other ports but the same id does not, which is how the launch and the apps tell them apart.

#include <string>

#include "mission/mission.hpp"

namespace forehand::mission {

/// The mission document as loaded (the root, before any --duration/--warp/--seed override),
/// emitted as YAML: what the shore bridge sends on the MISSION lane.
std::string mission_text(const Mission& m);

/// 16 hex digits identifying `text` (FNV-1a, 64 bit). Written by hand: it must be stable across
/// compilers and machines (std::hash is not) and needs no cryptographic strength - it tells
/// honest copies of a mission apart, it does not defend against forgery.
std::string text_digest(const std::string& text);

/// text_digest(mission_text(m)), computed once per loaded mission (a cache keyed by m.root).
std::string mission_digest(const Mission& m);

}  // namespace forehand::mission
