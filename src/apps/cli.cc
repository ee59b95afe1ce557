#include "apps/cli.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>

#include "apps/bench_cmds.h"
#include "apps/calib_cmds.h"
#include "apps/command.h"
#include "apps/data_cmds.h"
#include "apps/demo_cmds.h"
#include "apps/files.h"
#include "apps/render_cmds.h"
#include "apps/run_cmds.h"
#include "apps/task_cmds.h"
#include "apps/tool_cmds.h"
#include "apps/tune_cmds.h"
#include "core/status.h"
#include "sim/mujoco_errors.h"

namespace omniumi::app {
namespace {

// Every numeric flag of every subcommand, checked where CLI11's own conversion is lenient:
// floating-point values must be finite (CLI11 takes "nan" and "inf", and NaN passes its range
// checks), integers must be written out and fit their type (strtoll saturates silently). Added
// as transforms, which run before a flag's own range check, so the message says what is wrong.
void RequireNumbersInRange(CLI::App* app) {
  const CLI::Validator finite(
      [](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end != v.c_str() && *end == '\0' && !std::isfinite(x))
          return "'" + v + "' is not a finite number";
        return "";
      },
      "", "FINITE");
  const auto whole = [](bool is_unsigned) {
    return CLI::Validator(
        [is_unsigned](std::string& v) -> std::string {
          if (v.empty()) return "an empty value is not an integer";
          std::string digits = v[0] == '+' ? v.substr(1) : v;
          std::from_chars_result r{};
          if (is_unsigned) {
            if (!digits.empty() && digits[0] == '-') return "'" + v + "' is negative";
            std::uint64_t u = 0;
            r = std::from_chars(digits.data(), digits.data() + digits.size(), u);
          } else {
            std::int64_t i = 0;
            r = std::from_chars(digits.data(), digits.data() + digits.size(), i);
          }
          if (r.ec == std::errc::result_out_of_range) return "'" + v + "' is out of range";
          return "";
        },
        "", is_unsigned ? "WHOLE_UNSIGNED" : "WHOLE");
  };
  for (CLI::Option* opt : app->get_options()) {
    const std::string type = opt->get_type_name().substr(0, opt->get_type_name().find(':'));
    if (type == "FLOAT") opt->transform(finite);
    if (type == "INT") opt->transform(whole(false));
    if (type == "UINT") opt->transform(whole(true));
  }
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; }))
    RequireNumbersInRange(sub);
}

}  // namespace

int RunCli(int argc, const char* const* argv) {
  CLI::App app{
      "omniumi: a MuJoCo digital twin and benchmark suite of the OmniUMI handheld "
      "multimodal interface",
      "omniumi"};
  app.set_version_flag("--version", VersionString());
  app.require_subcommand(1);
  app.footer("Run 'omniumi SUBCOMMAND --help' for the options of each subcommand.");

  // In the order --help lists them.
  Commands commands;
  RegisterListCommand(&app, &commands);
  RegisterRunCommand(&app, &commands);
  RegisterRenderCommand(&app, &commands);
  auto* perf = app.add_subcommand("perf", "Performance measurements");
  perf->require_subcommand(1);
  RegisterPerfRenderCommand(perf, &commands);
  RegisterPerfStepCommand(perf, &commands);
  RegisterPerfEpisodeCommand(perf, &commands);
  RegisterBenchCommand(&app, &commands);
  RegisterMergeCommand(&app, &commands);
  RegisterReportCommand(&app, &commands);
  RegisterTuneCommand(&app, &commands);
  RegisterDemoQualityCommand(&app, &commands);
  RegisterKinematicsCommand(&app, &commands);
  RegisterCalibrateFtCommand(&app, &commands);
  RegisterFitTactileCommand(&app, &commands);
  RegisterRecordCommand(&app, &commands);
  RegisterReplayCommand(&app, &commands);
  RegisterCalibCommands(&app, &commands);
  RegisterDemoStatsCommand(&app, &commands);

  RequireNumbersInRange(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::string names;
      for (const CLI::App* sc : app.get_subcommands([](CLI::App*) { return true; }))
        names += (names.empty() ? "" : ", ") + sc->get_name();
      msg = std::string("unknown subcommand '") + argv[1] + "' (expected: " + names + ")";
    }
    for (char& c : msg) {
      if (c == '\n') c = ' ';
    }
    std::fprintf(stderr, "omniumi: error: %s (see --help)\n", msg.c_str());
    return 2;
  }

  try {
    sim::InstallMujocoHandlers();
    for (const auto& [cmd, run_cmd] : commands)
      if (*cmd) return run_cmd();
  } catch (const core::UserError& e) {
    std::fprintf(stderr, "omniumi: error: %s\n", e.what());
    return 2;
  } catch (const sim::MujocoError& e) {
    std::fprintf(stderr, "omniumi: simulation failed: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omniumi: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace omniumi::app
