#pragma once
// Scene lookup. Scenes live in <data dir>/scenes: NAME.xml (MJCF) with a runtime config
// NAME.yaml. The data dir is $OMNIUMI_DATA_DIR if set, else the source tree the binary was built
// from.

#include <string>
#include <vector>

#include "sim/scene_config.h"

namespace omniumi::sim {

std::string DataDir();

struct SceneInfo {
  std::string name;
  std::string yaml_path;
  std::string description;  // the YAML file's first comment line
};

std::vector<SceneInfo> ListScenes();

// A scene name (scenes/NAME.yaml), a path to a scene YAML, or a path to a bare MJCF/URDF file
// (no devices or controllers: raw physics). Throws core::UserError for an unknown name or file.
SceneConfig ResolveScene(const std::string& name_or_path);

}  // namespace omniumi::sim
