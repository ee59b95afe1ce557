#pragma once
// Output files of the CLI: checked before a run starts, written through a temporary sibling
// renamed into place, so that a failed run leaves no partial output.

#include <filesystem>
#include <string>
#include <string_view>

namespace omniumi::app {

// "omniumi 0.1.0 (MuJoCo 2.2.2)": --version, and the build recorded with results.
std::string VersionString();

// core::UserError when `path` cannot name an output file: it names a directory (or ends in '/'),
// or its parent directory does not exist.
void RequireParentDirectory(const std::string& flag, const std::string& path);

// Writes bytes to path via path.tmp.<pid> and a rename; on failure removes the temporary and
// throws core::UserError "<flag>: cannot write <path>".
void WriteFileAtomically(const std::string& flag, const std::filesystem::path& path,
                         std::string_view bytes);

// Runs scripts/NAME (a matplotlib script under the data dir) on an output directory with
// Debian's python3; 0 or, after a one-line stderr note on what to install, its exit status.
int RunPlotScript(const std::string& script_name, const std::string& dir);

}  // namespace omniumi::app
