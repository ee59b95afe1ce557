#include "apps/cli.h"

int main(int argc, char** argv) { return omniumi::app::RunCli(argc, argv); }
