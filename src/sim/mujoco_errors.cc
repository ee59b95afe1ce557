#include "sim/mujoco_errors.h"

#include <mutex>

#include <mujoco/mujoco.h>

namespace omniumi::sim {
namespace {

thread_local std::string tls_source = "mujoco";
thread_local WarningReport tls_warnings;
thread_local WarningTally tls_tally;

void OnError(const char* msg) {
  // MuJoCo is C compiled with unwind tables on Debian's x86-64/arm64 toolchains, so throwing
  // through it reaches our caller; mju_error must not return.
  throw MujocoError(tls_source + ": MuJoCo error: " + msg);
}

void OnWarning(const char* msg) {
  ++tls_warnings.count;
  tls_warnings.last = tls_source + ": " + msg;
  ++tls_tally.total;
  tls_tally.last = tls_warnings.last;
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnError;
    mju_user_warning = OnWarning;
  });
}

ScopedMujocoContext::ScopedMujocoContext(std::string source) : previous_(std::move(tls_source)) {
  tls_source = std::move(source);
}

ScopedMujocoContext::~ScopedMujocoContext() { tls_source = std::move(previous_); }

const WarningReport& PeekMujocoWarnings() { return tls_warnings; }

const WarningTally& MujocoWarningTally() { return tls_tally; }

WarningReport TakeMujocoWarnings() {
  WarningReport r = std::move(tls_warnings);
  tls_warnings = {};
  return r;
}

}  // namespace omniumi::sim
