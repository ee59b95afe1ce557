#pragma once
// The omniumi command-line interface. RunCli is main() without the process: tests call it
// in-process. Exit codes: 0 success, 1 simulation failure, 2 user error (bad flag, file, config).

namespace omniumi::app {

int RunCli(int argc, const char* const* argv);

}  // namespace omniumi::app
