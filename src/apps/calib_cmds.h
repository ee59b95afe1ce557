#pragma once
// `omniumi protocol` (run an excitation protocol on a simulated device, write its log) and
// `omniumi calibrate` (fit the twin to a device's protocol logs): calib/. Each registers its own
// subcommand.

#include <functional>
#include <utility>
#include <vector>

#include "apps/command.h"

namespace omniumi::app {

// Adds the subcommands to `app`; each entry of *commands runs one when CLI11 parsed it.
void RegisterCalibCommands(CLI::App* app, Commands* commands);

}  // namespace omniumi::app
