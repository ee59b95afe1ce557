#pragma once
// How the CLI is put together: each src/apps/*_cmds.cc adds its own subcommands to the CLI11 app
// with an entry that runs the one CLI11 parsed; cli.cc holds only this wiring, the checks every
// numeric flag gets, and the exit codes.

#include <functional>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace omniumi::app {

using Commands = std::vector<std::pair<CLI::App*, std::function<int()>>>;

}  // namespace omniumi::app
