#include "sim/scene.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/status.h"

namespace omniumi::sim {
namespace fs = std::filesystem;

std::string DataDir() {
  if (const char* env = std::getenv("OMNIUMI_DATA_DIR"); env && *env) return env;
  return OMNIUMI_SOURCE_DIR;
}

std::vector<SceneInfo> ListScenes() {
  std::vector<SceneInfo> out;
  const fs::path dir = fs::path(DataDir()) / "scenes";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".yaml") continue;
    SceneInfo info{e.path().stem().string(), e.path().string(), ""};
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("# ", 0) == 0) {
        info.description = line.substr(2);
        break;
      }
    }
    out.push_back(info);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

SceneConfig ResolveScene(const std::string& name_or_path) {
  const fs::path p(name_or_path);
  const std::string ext = p.extension().string();
  if (ext == ".yaml" || ext == ".yml") return LoadSceneConfig(name_or_path);
  if (ext == ".xml" || ext == ".urdf" || ext == ".mjcf") {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) throw core::UserError(name_or_path + ": model file not found");
    SceneConfig c;
    c.name = p.stem().string();
    c.mjcf_path = fs::absolute(p).lexically_normal().string();
    return c;
  }
  if (name_or_path.find('/') != std::string::npos) {
    throw core::UserError(name_or_path +
                          ": not a scene file (expected a .yaml scene config or an .xml MJCF)");
  }
  for (const auto& s : ListScenes()) {
    if (s.name == name_or_path) return LoadSceneConfig(s.yaml_path);
  }
  std::string names;
  for (const auto& s : ListScenes()) names += (names.empty() ? "" : ", ") + s.name;
  throw core::UserError("unknown scene '" + name_or_path + "' (available: " + names +
                        "; or pass a path to a .yaml or .xml file)");
}

}  // namespace omniumi::sim
