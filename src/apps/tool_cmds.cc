#include "apps/tool_cmds.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "control/kinematics.h"
#include "control/robot_model.h"
#include "core/status.h"
#include "sim/ft_calibration.h"
#include "sim/tactile_fit.h"

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;

struct KinematicsArgs {
  std::string urdf, base, tip;
  std::vector<double> q;
  bool json = false;
};

int CmdKinematics(const KinematicsArgs& a) {
  const auto model = control::RobotModel::FromUrdfFile(a.urdf, a.base, a.tip);
  if (static_cast<int>(a.q.size()) != model.nq()) {
    std::string names;
    for (const auto& n : model.q_names()) names += (names.empty() ? "" : ", ") + n;
    throw core::UserError("--q: expected " + std::to_string(model.nq()) + " values for the chain " +
                          a.base + " -> " + a.tip + " (" + names + "), got " +
                          std::to_string(a.q.size()));
  }
  for (double v : a.q) {
    if (!std::isfinite(v)) throw core::UserError("--q: values must be finite");
  }
  control::KinematicsData data(model);
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(a.q.data(), model.nq());
  control::ForwardKinematics(model, data, q);
  const Eigen::Matrix4d T = data.tip_pose.matrix();
  const control::Matrix6Xd J = control::TipJacobian(model, data);
  const Eigen::VectorXd g = control::GravityTorques(model, data, q);
  if (a.json) {
    nlohmann::json j;
    j["urdf"] = a.urdf;
    j["base"] = a.base;
    j["tip"] = a.tip;
    j["joints"] = model.q_names();
    j["q"] = a.q;
    j["pose"] = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) j["pose"].push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
    j["jacobian"] = nlohmann::json::array();
    for (int r = 0; r < 6; ++r) {
      std::vector<double> row(static_cast<size_t>(J.cols()));
      for (Eigen::Index c = 0; c < J.cols(); ++c) row[static_cast<size_t>(c)] = J(r, c);
      j["jacobian"].push_back(row);
    }
    j["gravity_torques"] = std::vector<double>(g.data(), g.data() + g.size());
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("chain %s -> %s: %d joints (", a.base.c_str(), a.tip.c_str(), model.nq());
  for (size_t i = 0; i < model.q_names().size(); ++i) {
    std::printf("%s%s", i ? ", " : "", model.q_names()[i].c_str());
  }
  std::printf(")\ntip pose in the base frame (4x4, m):\n");
  for (int r = 0; r < 4; ++r) {
    std::printf("  % .9f % .9f % .9f % .9f\n", T(r, 0), T(r, 1), T(r, 2), T(r, 3));
  }
  std::printf("geometric Jacobian (6x%d; rows vx vy vz wx wy wz, base frame):\n", model.nq());
  for (int r = 0; r < 6; ++r) {
    std::printf(" ");
    for (Eigen::Index c = 0; c < J.cols(); ++c) std::printf(" % .6f", J(r, c));
    std::printf("\n");
  }
  std::printf("gravity torques g(q) (N m or N; gravity -9.81 m/s^2 along base z):\n ");
  for (Eigen::Index i = 0; i < g.size(); ++i) std::printf(" % .6f", g[i]);
  std::printf("\n");
  return 0;
}

struct CalibrateFtArgs {
  int poses = 10;
  double seconds_per_pose = 1.0;
  std::uint64_t seed = 0;
  std::string out, profile;
};

nlohmann::json Vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

int CmdCalibrateFt(const CalibrateFtArgs& a) {
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out))
    throw core::UserError("--out: cannot create directory " + a.out);
  sim::FtCalibrationOptions o;
  o.poses = a.poses;
  o.seconds_per_pose = a.seconds_per_pose;
  o.seed = a.seed;
  o.profile_path = a.profile;
  const auto res = sim::RunFtCalibration(
      o, [](int k, int n) { std::fprintf(stderr, "calibrate-ft: pose %d/%d\n", k + 1, n); });
  nlohmann::json j;
  j["poses"] = a.poses;
  j["seconds_per_pose"] = a.seconds_per_pose;
  j["seed"] = a.seed;
  j["frame"] = "sensor (ft_site): force load on the sensor, N";
  j["raw_spread_N"] = Vec3(res.raw_spread);
  j["compensated_spread_N"] = Vec3(res.compensated_spread);
  j["mass_true_kg"] = res.truth.mass;
  j["mass_identified_kg"] = res.identified.mass;
  j["com_true_m"] = Vec3(res.truth.com);
  j["com_identified_m"] = Vec3(res.identified.com);
  j["force_bias_true_N"] = Vec3(res.truth.force_bias);
  j["force_bias_identified_N"] = Vec3(res.identified.force_bias);
  j["torque_bias_true_Nm"] = Vec3(res.truth.torque_bias);
  j["torque_bias_identified_Nm"] = Vec3(res.identified.torque_bias);
  j["fit_rms_residual"] = res.rms_residual;
  j["contacts_while_recording"] = res.contacts;
  std::ostringstream csv;
  csv.precision(9);
  csv << "pose,time,raw_fx,raw_fy,raw_fz,raw_tx,raw_ty,raw_tz,comp_fx,comp_fy,comp_fz,comp_tx,comp_"
         "ty,comp_tz\n";
  for (const auto& s : res.samples) {
    csv << s.pose << ',' << s.t;
    for (int i = 0; i < 6; ++i) csv << ',' << s.raw[i];
    for (int i = 0; i < 6; ++i) csv << ',' << s.compensated[i];
    csv << '\n';
  }
  const fs::path dir(a.out);
  WriteFileAtomically("--out", dir / "samples.csv", csv.str());
  WriteFileAtomically("--out", dir / "summary.json", j.dump(2) + "\n");
  const int plot_rc = RunPlotScript("plot_ft_calibration.py", a.out);
  std::printf("raw force spread over %d poses (sensor frame): [%.3f, %.3f, %.3f] N\n", a.poses,
              res.raw_spread.x(), res.raw_spread.y(), res.raw_spread.z());
  std::printf("compensated spread:                         [%.3f, %.3f, %.3f] N\n",
              res.compensated_spread.x(), res.compensated_spread.y(), res.compensated_spread.z());
  std::printf("payload mass: true %.4f kg, identified %.4f kg (%+.2f %%)\n", res.truth.mass,
              res.identified.mass, 100.0 * (res.identified.mass / res.truth.mass - 1.0));
  std::printf("payload com:  true [%.4f, %.4f, %.4f] m, identified [%.4f, %.4f, %.4f] m\n",
              res.truth.com.x(), res.truth.com.y(), res.truth.com.z(), res.identified.com.x(),
              res.identified.com.y(), res.identified.com.z());
  std::printf("results: %s/summary.json, %s/samples.csv%s\n", a.out.c_str(), a.out.c_str(),
              plot_rc == 0 ? (", " + a.out + "/forces.png").c_str() : "");
  if (plot_rc != 0) return 1;
  return 0;
}

struct FitTactileArgs {
  double seconds = 60.0;
  int dims = 16;
  std::uint64_t seed = 0;
  std::string out;
};

int CmdFitTactile(const FitTactileArgs& a) {
  RequireParentDirectory("--out", a.out);
  const auto r = sim::FitTactileEmbedding(a.seconds, a.dims, a.seed);
  r.pca.Save(a.out);
  std::printf(
      "tactile embedding: %d components fitted on %d marker fields (%.0f s at 30 Hz, both pads)\n",
      a.dims, r.samples, a.seconds);
  std::printf("largest ||dm|| recorded: %.2f mm\n", 1e3 * r.max_norm);
  std::printf("explained variance: %.2f %%; first components:", 100.0 * r.explained);
  for (int i = 0; i < std::min(4, a.dims); ++i) std::printf(" %.3g", r.pca.explained_variance()[i]);
  std::printf(" m^2\nwritten: %s\n", a.out.c_str());
  return 0;
}

}  // namespace

void RegisterKinematicsCommand(CLI::App* app, Commands* commands) {
  auto ka = std::make_shared<KinematicsArgs>();
  auto* kin = app->add_subcommand(
      "kinematics", "Tip pose, geometric Jacobian and gravity torques of a URDF chain");
  kin->add_option("--urdf", ka->urdf, "URDF file (meshes are not needed)")->required();
  kin->add_option("--base", ka->base, "Base link of the chain")->required();
  kin->add_option("--tip", ka->tip, "Tip link of the chain (must be below the base)")->required();
  kin->add_option("--q", ka->q, "Joint values q1,q2,... (rad or m), in chain order")
      ->required()
      ->delimiter(',');
  kin->add_flag("--json", ka->json, "Print JSON instead of text");
  commands->emplace_back(kin, [ka] { return CmdKinematics(*ka); });
}

void RegisterCalibrateFtCommand(CLI::App* app, Commands* commands) {
  auto ca = std::make_shared<CalibrateFtArgs>();
  auto* cal = app->add_subcommand(
      "calibrate-ft",
      "Paper Sec. 4.1 in the twin: F/T payload identification over static poses, raw vs "
      "compensated forces");
  cal->add_option("--poses", ca->poses, "Number of static orientations (>= 6)")
      ->default_val(10)
      ->check(CLI::Range(6, 100));
  cal->add_option("--seconds-per-pose", ca->seconds_per_pose, "Recording time at each pose (s)")
      ->default_val(1.0)
      ->check(CLI::PositiveNumber);
  cal->add_option("--seed", ca->seed, "Seed of the sensor's bias and noise")->default_val(0);
  cal->add_option("--profile", ca->profile,
                  "Sensor profile YAML (default models/sensors/default.yaml)");
  cal->add_option("--out", ca->out, "Output directory (summary.json, samples.csv, forces.png)")
      ->required();
  commands->emplace_back(cal, [ca] { return CmdCalibrateFt(*ca); });
}

void RegisterFitTactileCommand(CLI::App* app, Commands* commands) {
  auto fa = std::make_shared<FitTactileArgs>();
  auto* fit = app->add_subcommand(
      "fit-tactile",
      "Fit the tactile embedding (PCA of marker fields) on data recorded in the twin");
  fit->add_option("--seconds", fa->seconds, "Recording time (s)")
      ->default_val(60.0)
      ->check(CLI::PositiveNumber);
  fit->add_option("--dims", fa->dims, "Embedding size")->default_val(16)->check(CLI::Range(1, 126));
  fit->add_option("--seed", fa->seed, "Seed of the recording")->default_val(0);
  fit->add_option("--out", fa->out, "Output file (e.g. models/sensors/tactile_pca.txt)")
      ->required();
  commands->emplace_back(fit, [fa] { return CmdFitTactile(*fa); });
}

}  // namespace omniumi::app
