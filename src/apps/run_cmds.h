#pragma once
// `omniumi list` (scenes, tasks and their --param keys, policies, sweep keys) and `omniumi run`
// (a scene headless for a time, sim/scene_run.h, or one task episode, task_cmds.h).

#include "apps/command.h"

namespace omniumi::app {

void RegisterListCommand(CLI::App* app, Commands* commands);
void RegisterRunCommand(CLI::App* app, Commands* commands);

}  // namespace omniumi::app
