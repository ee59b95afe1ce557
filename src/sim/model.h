#pragma once
// RAII owners for mjModel/mjData and checked name lookups. A model is constant and may be shared
// by threads; each thread steps its own mjData.

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <mujoco/mujoco.h>

namespace omniumi::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF (or URDF) file. Throws core::UserError "<path>: <problem>" when the file is
// missing or does not compile, with MuJoCo's message in one line.
ModelPtr LoadModel(const std::string& path);
// Compiles MJCF text through a virtual file system (tests use small inline models). `name` is
// used in messages.
ModelPtr LoadModelFromString(const std::string& xml, const std::string& name = "inline.xml");

DataPtr MakeData(const mjModel* m);

// The linked MuJoCo library's version ("2.2.2").
std::string MujocoVersion();

// Compiled models shared by the threads of a process (the benchmark runner): each file is
// compiled once, on first use; a user copies it (CopyModel) before changing it.
class ModelCache {
 public:
  // Throws as LoadModel does.
  std::shared_ptr<const mjModel> Get(const std::string& path);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const mjModel>> models_;
};
ModelPtr CopyModel(const mjModel& m);

// Id of a named object or a core::UserError naming the model, the kind and the name.
int RequireId(const mjModel* m, mjtObj type, const std::string& name,
              const std::string& model_name);

// Sum of mjData's warning counters (instability, contact buffer full, bad qacc, ...).
int DataWarningCount(const mjData* d);
// "kind xN, ..." summary of non-zero mjData warning counters ("" if none).
std::string DataWarningSummary(const mjData* d);

}  // namespace omniumi::sim
