#pragma once
// `omniumi kinematics` (a URDF chain's tip pose, Jacobian and gravity torques), `omniumi
// calibrate-ft` (paper Sec. 4.1: F/T payload identification in the twin) and `omniumi
// fit-tactile` (the tactile embedding's PCA).

#include "apps/command.h"

namespace omniumi::app {

void RegisterKinematicsCommand(CLI::App* app, Commands* commands);
void RegisterCalibrateFtCommand(CLI::App* app, Commands* commands);
void RegisterFitTactileCommand(CLI::App* app, Commands* commands);

}  // namespace omniumi::app
