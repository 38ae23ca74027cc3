#pragma once
// Payload bits -> Message for types 1, 2, 3, 5, 18, 19, 24 and 27.

#include <string>

#include "ais/message.hpp"
#include "ais/payload.hpp"

namespace forehand::ais {

/// Decodes one assembled payload. Throws std::invalid_argument naming the problem when the
/// payload is too short for its type (other types: only type, repeat and MMSI).
Message decode(const Payload& p);

}  // namespace forehand::ais
