#include "sim/model.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/status.h"
#include "sim/mujoco_errors.h"

namespace omniumi::sim {
namespace {

std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  std::string out;
  for (char c : s) {
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    out += c;
  }
  return out;
}

// What MuJoCo compiles with at most a warning but cannot simulate: a timestep that is not a
// finite positive number ran "0 steps"; a NaN anywhere in the XML (MuJoCo warns "XML contains a
// 'NaN'" and goes on), a NaN mass or gravity poisons every state. `warnings_before`: the
// thread's MuJoCo warning count before the load. Throws core::UserError.
void CheckModelValues(const mjModel* m, const std::string& name, int warnings_before) {
  std::string why;
  char buf[160];
  const WarningReport& w = PeekMujocoWarnings();
  if (w.count > warnings_before && w.last.find("'NaN'") != std::string::npos)
    why = "the XML contains a NaN (a number attribute reads 'nan')";
  if (why.empty() && (!std::isfinite(m->opt.timestep) || m->opt.timestep <= 0.0)) {
    std::snprintf(buf, sizeof buf, "option timestep %g (expected a finite value > 0)",
                  m->opt.timestep);
    why = buf;
  }
  for (int k = 0; why.empty() && k < 3; ++k)
    if (!std::isfinite(m->opt.gravity[k])) why = "option gravity is not finite";
  for (int b = 0; why.empty() && b < m->nbody; ++b) {
    bool ok = std::isfinite(m->body_mass[b]) && m->body_mass[b] >= 0.0;
    for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(m->body_inertia[3 * b + k]);
    if (!ok) {
      const char* body = mj_id2name(m, mjOBJ_BODY, b);
      why = std::string("body '") + (body != nullptr ? body : std::to_string(b).c_str()) +
            "': mass or inertia is not a finite value >= 0";
    }
  }
  if (why.empty()) return;
  throw core::UserError(name + ": " + why);
}

}  // namespace

ModelPtr LoadModel(const std::string& path) {
  InstallMujocoHandlers();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw core::UserError(path + ": model file not found");
  }
  ScopedMujocoContext ctx(path);
  const int warnings = PeekMujocoWarnings().count;
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  if (!m) throw core::UserError(path + ": " + OneLine(err.data()));
  ModelPtr model(m);
  CheckModelValues(model.get(), path, warnings);
  return model;
}

ModelPtr LoadModelFromString(const std::string& xml, const std::string& name) {
  InstallMujocoHandlers();
  ScopedMujocoContext ctx(name);
  const int warnings = PeekMujocoWarnings().count;
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw core::UserError(name + ": cannot create a virtual file for the model");
  }
  const int i = mj_findFileVFS(&vfs, name.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[i]));
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(name.c_str(), &vfs, err.data(), static_cast<int>(err.size()));
  mj_deleteVFS(&vfs);
  if (!m) throw core::UserError(name + ": " + OneLine(err.data()));
  ModelPtr model(m);
  CheckModelValues(model.get(), name, warnings);
  return model;
}

std::shared_ptr<const mjModel> ModelCache::Get(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = models_[path];
  if (!slot) {
    try {
      slot = std::shared_ptr<const mjModel>(LoadModel(path).release(), ModelDeleter());
    } catch (...) {
      models_.erase(path);
      throw;
    }
  }
  return slot;
}

ModelPtr CopyModel(const mjModel& m) {
  mjModel* copy = mj_copyModel(nullptr, &m);
  if (!copy) throw MujocoError("mj_copyModel failed (out of memory?)");
  return ModelPtr(copy);
}

std::string MujocoVersion() { return mj_versionString(); }

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw MujocoError("mj_makeData failed (out of memory?)");
  return DataPtr(d);
}

int RequireId(const mjModel* m, mjtObj type, const std::string& name,
              const std::string& model_name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    const char* kind = mju_type2Str(type);
    throw core::UserError(model_name + ": no " + std::string(kind ? kind : "object") + " named '" +
                          name + "'");
  }
  return id;
}

int DataWarningCount(const mjData* d) {
  int n = 0;
  for (const auto& w : d->warning) n += w.number;
  return n;
}

std::string DataWarningSummary(const mjData* d) {
  static constexpr std::array<const char*, mjNWARNING> kNames = {"near-singular inertia",
                                                                 "contact buffer full",
                                                                 "constraint buffer full",
                                                                 "visual geom buffer full",
                                                                 "bad qpos",
                                                                 "bad qvel",
                                                                 "bad qacc",
                                                                 "bad ctrl"};
  std::ostringstream os;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) {
      if (os.tellp() > 0) os << ", ";
      os << kNames[static_cast<size_t>(i)] << " x" << d->warning[i].number;
    }
  }
  return os.str();
}

}  // namespace omniumi::sim
