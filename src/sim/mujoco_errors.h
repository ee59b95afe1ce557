#pragma once
// MuJoCo error and warning handling. InstallMujocoHandlers() must run before any other MuJoCo
// call (the default error handler waits for Enter on stdin): errors become MujocoError
// exceptions carrying the model file name; warnings are counted per thread and reported by the
// run that caused them.

#include <stdexcept>
#include <string>

namespace omniumi::sim {

class MujocoError : public std::runtime_error {
 public:
  explicit MujocoError(const std::string& what) : std::runtime_error(what) {}
};

// Idempotent and thread-safe.
void InstallMujocoHandlers();

// While alive, MuJoCo errors and warnings on this thread are attributed to `source` (a model
// file name). Nests: the innermost context wins.
class ScopedMujocoContext {
 public:
  explicit ScopedMujocoContext(std::string source);
  ~ScopedMujocoContext();
  ScopedMujocoContext(const ScopedMujocoContext&) = delete;
  ScopedMujocoContext& operator=(const ScopedMujocoContext&) = delete;

 private:
  std::string previous_;
};

// MuJoCo warnings raised through mju_warning on this thread since the last call.
struct WarningReport {
  int count = 0;
  std::string last;  // "source: message" of the last one
};
WarningReport TakeMujocoWarnings();
// The same, left in place (for a check that must not swallow what a later report shows).
const WarningReport& PeekMujocoWarnings();
// Every warning raised on this thread since it started, never reset by TakeMujocoWarnings (the
// tests' fixture compares it before and after each test).
struct WarningTally {
  long total = 0;
  std::string last;  // "source: message" of the last one
};
const WarningTally& MujocoWarningTally();

}  // namespace omniumi::sim
