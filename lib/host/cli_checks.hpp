#pragma once
// Checks for the numeric options of every command line (forehand and the app executables):
// the whole text must be a finite number within the allowed range, and the message says which
// of those it is not in plain words ("'abc' is not a number", "'nan' is not a finite number",
// "2000 is out of range; allowed: a number in [0.01, 1000]"), never a 309-digit bound.

#include <CLI/CLI.hpp>

#include "mission/fields.hpp"

namespace forehand::host {

/// A real-valued option within `lim`.
CLI::Validator number_in(mission::Limits lim);
/// A whole-number option within `lim` (give a `lim` inside the option's integer type).
CLI::Validator whole_number_in(mission::Limits lim);

}  // namespace forehand::host
