#pragma once
// The acknowledgement a vessel app sends for a command it answers (the helm most verbs, the sim
// RESET): the command's identity echoed, for the sender to match; accepted, mode and detail are
// the answering app's to fill.
#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/command_t.hpp>

#include <string>

#include "clock/clock.hpp"

namespace forehand::vehicles {

inline fhmsg::command_ack_t ack_of(const fhmsg::command_t& c, const std::string& vessel, const std::string& app, double now) {
  fhmsg::command_ack_t ack;
  ack.utime = clock::to_utime(now);
  ack.mission_id = c.mission_id;
  ack.vessel = vessel;
  ack.verb = c.verb;
  ack.sequence = c.sequence;
  ack.sender = c.sender;
  ack.app = app;
  ack.accepted = false;
  return ack;
}

}  // namespace forehand::vehicles
