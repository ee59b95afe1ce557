#include "apps/files.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "core/atomic_file.h"
#include "core/status.h"
#include "sim/model.h"
#include "sim/scene.h"

namespace omniumi::app {

namespace fs = std::filesystem;

std::string VersionString() {
  return std::string("omniumi ") + OMNIUMI_VERSION + " (MuJoCo " + sim::MujocoVersion() + ")";
}

void RequireParentDirectory(const std::string& flag, const std::string& path) {
  std::error_code ec;
  if (path.empty() || path.back() == '/' || fs::is_directory(path, ec))
    throw core::UserError(flag + ": '" + path + "' names a directory; give a file name");
  const fs::path parent = fs::absolute(fs::path(path)).parent_path();
  if (!fs::is_directory(parent, ec))
    throw core::UserError(flag + ": directory " + parent.string() + " does not exist");
}

void WriteFileAtomically(const std::string& flag, const fs::path& path, std::string_view bytes) {
  core::WriteFileAtomically(path.string(), flag, bytes);
}

int RunPlotScript(const std::string& script_name, const std::string& dir) {
  const std::string script = sim::DataDir() + "/scripts/" + script_name;
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + dir + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0)
    std::fprintf(stderr,
                 "omniumi: plot failed (%s); run scripts/install-deps for python3-matplotlib\n",
                 cmd.c_str());
  return rc;
}

}  // namespace omniumi::app
