#include "sim/twin_params.h"

#include <cmath>
#include <sstream>

#include "core/status.h"
#include "sim/model.h"
#include "sim/yaml_node.h"

namespace omniumi::sim {

namespace {

constexpr const char* kFingers[] = {"finger_left", "finger_right"};
constexpr const char* kPads[] = {"pad_left_geom", "pad_right_geom"};

std::vector<TwinParamInfo> MakeList() {
  std::vector<TwinParamInfo> v = {
      {"gripper.k_tau", "N m/A", "the motor's true torque constant", 1e-6},
      {"gripper.coulomb_N", "N", "Coulomb friction of each finger slide (frictionloss)", 0.0},
      {"gripper.load_friction", "",
       "gearbox friction as a fraction of the motor's force (1 - efficiency; < 1): grows with the "
       "load, so the grasp force at one current depends on the last direction moved",
       0.0, 0.95, /*fittable=*/false},
      {"gripper.viscous_Ns_per_m", "N s/m", "viscous friction of each finger slide (damping)", 0.0},
      {"gripper.inertia_kg", "kg", "reflected motor inertia on each finger slide (armature)", 0.0},
      {"pad.timeconst_s", "s", "contact time constant of the gel pads (solref): softness", 1e-5},
      {"pad.friction", "", "sliding friction of the gel pads", 0.0},
      {"ft.noise_force_N", "N", "F/T white noise per force axis (std)", 0.0},
      {"ft.noise_torque_Nm", "N m", "F/T white noise per torque axis (std)", 0.0},
      {"ft.drift_force_N_per_sqrt_s", "N/sqrt(s)", "F/T force drift (random walk)", 0.0},
      {"ft.drift_torque_Nm_per_sqrt_s", "N m/sqrt(s)", "F/T torque drift (random walk)", 0.0},
  };
  for (int i = 0; i < 6; ++i)
    v.push_back({kFtBiasKeys[i], i < 3 ? "N" : "N m", "the F/T device's zero offset", -INFINITY});
  v.push_back({"motor_current.noise_A", "A", "motor-current reading white noise (std)", 0.0});
  v.push_back(
      {"tactile.youngs_modulus_Pa", "Pa", "the pads' gel stiffness (elastic marker model)", 1e3});
  v.push_back({"tactile.marker_noise_m", "m", "tracked marker coordinate white noise (std)", 0.0});
  v.push_back({"tactile.marker_quantization_m", "m",
               "step of a tracked marker coordinate (the tracker's output resolution)", 0.0,
               INFINITY, /*fittable=*/false});
  return v;
}

int Require(const mjModel* m, mjtObj type, const char* name, const std::string& model_name,
            const std::string& why) {
  const int id = mj_name2id(m, type, name);
  if (id < 0)
    throw core::UserError(model_name + ": has no '" + name + "', which the twin parameter " + why +
                          " sets");
  return id;
}

}  // namespace

const std::vector<TwinParamInfo>& TwinParamList() {
  static const std::vector<TwinParamInfo> list = MakeList();
  return list;
}

const TwinParamInfo& TwinParam(const std::string& name, const std::string& where) {
  for (const auto& p : TwinParamList())
    if (p.name == name) return p;
  std::string names;
  for (const auto& p : TwinParamList()) names += (names.empty() ? "" : ", ") + p.name;
  throw core::UserError(where + ": unknown twin parameter '" + name + "' (expected one of " +
                        names + ")");
}

TwinParams ParseTwinParams(YamlNode& twin) {
  TwinParams p;
  // Sections in TwinParamList() order, each a mapping of its keys.
  std::vector<std::string> sections;
  for (const auto& info : TwinParamList()) {
    const std::string sec = info.name.substr(0, info.name.find('.'));
    if (sections.empty() || sections.back() != sec) sections.push_back(sec);
  }
  for (const auto& sec : sections) {
    if (!twin.Has(sec)) continue;
    YamlNode s = twin.Child(sec);
    for (const auto& info : TwinParamList()) {
      if (info.name.compare(0, sec.size() + 1, sec + ".") != 0) continue;
      const std::string key = info.name.substr(sec.size() + 1);
      if (s.Has(key)) p.values[info.name] = s.Number(key, std::nullopt, info.lo, info.hi);
    }
    s.Finish();
  }
  twin.Finish();
  if (p.empty())
    twin.Fail("", "sets no parameter (expected gripper, pad, ft, motor_current or tactile)");
  return p;
}

std::string TwinParamsToYaml(const TwinParams& p, int indent) {
  if (p.empty()) return "";
  std::ostringstream o;
  o.precision(10);
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::string section;
  for (const auto& info : TwinParamList()) {
    const auto it = p.values.find(info.name);
    if (it == p.values.end()) continue;
    const std::string sec = info.name.substr(0, info.name.find('.'));
    if (sec != section) o << pad << sec << ":\n";
    section = sec;
    o << pad << "  " << info.name.substr(sec.size() + 1) << ": " << it->second << "\n";
  }
  return o.str();
}

std::map<std::string, double> NominalTwinParams(const mjModel* m, const GripperParams& gripper,
                                                const SensorProfile& profile,
                                                const std::string& model_name) {
  const int j = Require(m, mjOBJ_JOINT, kFingers[0], model_name, "gripper.*");
  const int dof = m->jnt_dofadr[j];
  const int g = Require(m, mjOBJ_GEOM, kPads[0], model_name, "pad.*");
  std::map<std::string, double> v = {
      {"gripper.k_tau", gripper.k_tau},
      {"gripper.coulomb_N", m->dof_frictionloss[dof]},
      {"gripper.load_friction", 0.0},  // the model's gearbox is ideal
      {"gripper.viscous_Ns_per_m", m->dof_damping[dof]},
      {"gripper.inertia_kg", m->dof_armature[dof]},
      {"pad.timeconst_s", m->geom_solref[mjNREF * g]},
      {"pad.friction", m->geom_friction[3 * g]},
      {"ft.noise_force_N", profile.ft.noise_force},
      {"ft.noise_torque_Nm", profile.ft.noise_torque},
      {"ft.drift_force_N_per_sqrt_s", profile.ft.drift_force},
      {"ft.drift_torque_Nm_per_sqrt_s", profile.ft.drift_torque},
      {"motor_current.noise_A", profile.motor_current.noise},
      {"tactile.youngs_modulus_Pa", profile.tactile.youngs_modulus},
      {"tactile.marker_noise_m", profile.tactile.marker_noise},
      {"tactile.marker_quantization_m", profile.tactile.marker_quantization},
  };
  for (std::size_t i = 0; i < 6; ++i)
    v[kFtBiasKeys[i]] = profile.ft.device_bias_set ? profile.ft.device_bias[i] : 0.0;
  return v;
}

void ApplyTwinParams(const TwinParams& p, mjModel* m, const std::string& model_name) {
  const auto get = [&](const char* k) -> const double* {
    const auto it = p.values.find(k);
    return it == p.values.end() ? nullptr : &it->second;
  };
  const double* coulomb = get("gripper.coulomb_N");
  const double* viscous = get("gripper.viscous_Ns_per_m");
  const double* inertia = get("gripper.inertia_kg");
  if (coulomb || viscous || inertia) {
    for (const char* f : kFingers) {
      const int dof = m->jnt_dofadr[Require(m, mjOBJ_JOINT, f, model_name, "gripper.*")];
      if (coulomb) m->dof_frictionloss[dof] = *coulomb;
      if (viscous) m->dof_damping[dof] = *viscous;
      if (inertia) m->dof_armature[dof] = *inertia;
    }
  }
  const double* tc = get("pad.timeconst_s");
  const double* mu = get("pad.friction");
  if (tc || mu) {
    for (const char* pad : kPads) {
      const int g = Require(m, mjOBJ_GEOM, pad, model_name, "pad.*");
      if (tc) m->geom_solref[mjNREF * g] = *tc;
      if (mu) m->geom_friction[3 * g] = *mu;
    }
  }
}

double LoadFriction(const TwinParams& p) {
  const auto it = p.values.find("gripper.load_friction");
  return it == p.values.end() ? 0.0 : it->second;
}

double MotorConstant(const TwinParams& p, double driver_k_tau) {
  const auto it = p.values.find("gripper.k_tau");
  return it == p.values.end() ? driver_k_tau : it->second;
}

void ScaleTorqueRange(mjModel* m, int actuator, double driver_k_tau, double plant_k_tau) {
  m->actuator_ctrlrange[2 * actuator] *= plant_k_tau / driver_k_tau;
  m->actuator_ctrlrange[2 * actuator + 1] *= plant_k_tau / driver_k_tau;
}

void ApplyTwinParams(const TwinParams& p, SensorProfile* profile) {
  const auto set = [&](const char* k, double* field) {
    const auto it = p.values.find(k);
    if (it != p.values.end()) *field = it->second;
  };
  set("ft.noise_force_N", &profile->ft.noise_force);
  set("ft.noise_torque_Nm", &profile->ft.noise_torque);
  set("ft.drift_force_N_per_sqrt_s", &profile->ft.drift_force);
  set("ft.drift_torque_Nm_per_sqrt_s", &profile->ft.drift_torque);
  set("motor_current.noise_A", &profile->motor_current.noise);
  set("tactile.youngs_modulus_Pa", &profile->tactile.youngs_modulus);
  set("tactile.marker_noise_m", &profile->tactile.marker_noise);
  set("tactile.marker_quantization_m", &profile->tactile.marker_quantization);
  for (std::size_t i = 0; i < 6; ++i) {
    if (p.Has(kFtBiasKeys[i])) {
      // One bias key fixes the device's offset; the others are zero unless given.
      if (!profile->ft.device_bias_set) profile->ft.device_bias.fill(0.0);
      profile->ft.device_bias_set = true;
      profile->ft.device_bias[i] = p.values.at(kFtBiasKeys[i]);
    }
  }
}

}  // namespace omniumi::sim
