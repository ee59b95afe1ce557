// The built-in gain-tuning evaluators (tune/problem.h). Each runs the twin with the candidate's
// gains loaded through sim::Gains, as a user's --gains file would be, and scores what it
// measured; nothing is scored from the gains themselves.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "core/interpolation.h"
#include "core/rng.h"
#include "core/status.h"
#include "sim/bilateral_rig.h"
#include "sim/contacts.h"
#include "sim/model.h"
#include "sim/scene.h"
#include "sim/scene_config.h"
#include "sim/twin.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"
#include "tune/problem.h"

namespace omniumi::tune {
namespace {

using core::UserError;

bool AllFinite(const std::map<std::string, double>& terms) {
  return std::all_of(terms.begin(), terms.end(),
                     [](const auto& kv) { return std::isfinite(kv.second); });
}

// Fails the seed with the reason of the first check that holds, or when a term is not finite.
void FailOn(Score* s, std::initializer_list<std::pair<bool, std::string>> checks) {
  for (const auto& [bad, why] : checks) {
    if (!bad) continue;
    s->failed = true;
    s->reason = why;
    return;
  }
  if (!AllFinite(s->terms)) {
    s->failed = true;
    s->reason = "non-finite metric";
  }
}

using core::MinJerk;

// (1) Whiteboard erasing: the virtual target's (exponential) stiffness schedule and the hybrid
// law's damping ratio, scored on full episodes of the task with the reference policy ref-wrench.
class WhiteboardSchedule final : public Evaluator {
 public:
  std::vector<std::string> param_names() const override {
    return {"k_min", "k_max", "f_scale", "damping_ratio"};
  }
  std::vector<std::pair<std::string, std::string>> terms() const override {
    return {
        {"residual", "ink left on the board (fraction of what was drawn)"},
        {"force_error", "RMS of the 0.1 s normal-force means about press_force_N, / it"},
        {"oscillation", "RMS of the 1 kHz normal force about its 0.1 s means, / press_force_N"}};
  }
  std::map<std::string, double> default_settings() const override {
    return {{"press_force_N", 10.0}, {"max_saturation_s", 0.5}};
  }
  Score Evaluate(const ProblemSpec& spec, const std::vector<double>& x,
                 std::uint64_t seed) const override {
    auto task = tasks::MakeTask("whiteboard_erase");
    auto policy = tasks::MakeReferencePolicy("ref-wrench");
    const double target = spec.Setting("press_force_N");
    policy->params().Set("press_force_N", target);
    const sim::Gains gains = ToGains(x);
    tasks::RunOptions opt;
    opt.models = &models_;
    opt.gains = &gains;
    Score s;
    const tasks::EpisodeResult r = task->Run(*policy, seed, opt);  // throws: the seed fails
    const auto& m = r.metrics;
    const double mean = m.at("mean_normal_force_N"), sd = m.at("normal_force_sd_N");
    s.terms["residual"] = m.at("residual_fraction");
    s.terms["force_error"] = std::sqrt((mean - target) * (mean - target) + sd * sd) / target;
    s.terms["oscillation"] = m.at("normal_force_osc_N") / target;
    const double saturated = m.at("torque_saturation_max_s");
    FailOn(&s, {{r.outcome == "policy_error" || r.outcome == "error", r.outcome + ": " + r.reason},
                {m.at("mujoco_warnings") > 0, "MuJoCo instability warnings"},
                {m.at("controller_faults") > 0, "controller fault"},
                {saturated > spec.Setting("max_saturation_s"),
                 "arm torque saturated for " + std::to_string(saturated) + " s"}});
    return s;
  }
  sim::Gains ToGains(const std::vector<double>& x) const override {
    sim::Gains g;
    g.twin = device();
    g.k_min = std::min(x[0], x[1]);  // a schedule is never stiffer at large force
    g.k_max = x[1];
    g.f_scale = x[2];
    g.shape = control::StiffnessSchedule::Shape::kExponential;
    g.damping_ratio = x[3];
    return g;
  }

 private:
  mutable sim::ModelCache models_;
};

// (2) Bilateral gripper: slave tracking in free motion (handheld_free) and the grasp force the
// operator feels on a rigid block (handheld_block), with a randomised operator finger.
class BilateralGripperProblem final : public Evaluator {
 public:
  std::vector<std::string> param_names() const override { return {"kp", "kd", "a", "b_l"}; }
  std::vector<std::pair<std::string, std::string>> terms() const override {
    return {{"tracking_mm", "RMS slave width error vs the master's command in free motion (mm)"},
            {"reflection",
             "RMS of (felt torque - grasp force x r_g / reflection_scale), / its "
             "mean, while grasping"},
            {"oscillation", "RMS trigger velocity while the operator holds still (rad/s)"}};
  }
  std::map<std::string, double> default_settings() const override {
    return {{"reflection_scale", 5.0}, {"unstable_velocity", 1.0}};
  }
  Score Evaluate(const ProblemSpec& spec, const std::vector<double>& x,
                 std::uint64_t seed) const override {
    control::BilateralGripper::Spec bs =
        sim::LoadBilateralSpec(sim::DataDir() + "/models/gripper/bilateral.yaml");
    const sim::Gains gains = ToGains(x);
    sim::ApplyGains(gains, &bs);
    core::Rng rng(seed, 0, "tune.bilateral");
    sim::BilateralRig::Operator op;
    op.stiffness = rng.Uniform(0.35, 0.65);
    op.damping = rng.Uniform(0.007, 0.013);
    const double f = rng.Uniform(0.25, 0.6), amp = rng.Uniform(0.06, 0.12);
    const double phase = rng.Uniform(0.0, 2.0 * std::numbers::pi);
    const double hold = rng.Uniform(0.3, 0.45), ramp = rng.Uniform(0.8, 1.6);
    Score s;
    // An exception thrown here fails the seed (EvaluateOnSeeds).
    // Free motion: a sinusoidal squeeze that never closes the fingers on anything.
    op.theta = [=](double t) {
      return 0.15 + amp * std::sin(2.0 * std::numbers::pi * f * t + phase) * std::min(1.0, t / 0.5);
    };
    double sq = 0.0;
    long n = 0;
    bool diverged = false;
    {
      sim::BilateralRig rig("handheld_free", bs, op, &gains.twin);
      rig.Run(5.0, [&] {
        const double t = rig.data()->time;
        if (!std::isfinite(rig.master().motor_velocity) ||
            std::abs(rig.master().motor_velocity) > 50.0)
          diverged = true;
        if (t < 1.0) return;
        const double e = rig.slave().width - rig.commanded_width();
        sq += e * e;
        ++n;
      });
      if (sim::DataWarningCount(rig.data()) > 0 || rig.bilateral().faulted()) diverged = true;
    }
    s.terms["tracking_mm"] = 1e3 * std::sqrt(sq / static_cast<double>(std::max(1L, n)));
    // Grasp: close onto the block, hold, then squeeze and relax slowly.
    op.theta = [=](double t) {
      const double base = 0.1 + (hold - 0.1) * MinJerk((t - 0.3) / ramp);
      const double t2 = t - (0.3 + ramp + 1.5);
      return base + (t2 > 0.0 ? 0.04 * std::sin(2.0 * std::numbers::pi * 0.5 * t2) : 0.0);
    };
    const double a_ref = spec.Setting("reflection_scale");
    double err = 0.0, ref_sum = 0.0, vel_sq = 0.0;
    long m = 0, k = 0;
    {
      sim::BilateralRig rig("handheld_block", bs, op, &gains.twin);
      const double r_g = rig.params().r_g;
      const double hold_from = 0.3 + ramp + 0.5, hold_to = 0.3 + ramp + 1.5;
      rig.Run(0.3 + ramp + 3.5, [&] {
        const double t = rig.data()->time;
        const double v = rig.master().motor_velocity;
        if (!std::isfinite(v) || std::abs(v) > 50.0) diverged = true;
        if (t > hold_from && t < hold_to) {
          vel_sq += v * v;
          ++k;
        }
        const double fg = rig.grasp_force();
        if (fg < 0.5) return;
        const double ref = fg * r_g / a_ref, felt = -rig.rendered_torque();
        err += (felt - ref) * (felt - ref);
        ref_sum += ref;
        ++m;
      });
      if (sim::DataWarningCount(rig.data()) > 0 || rig.bilateral().faulted()) diverged = true;
    }
    s.terms["reflection"] =
        m > 0 ? std::sqrt(err / static_cast<double>(m)) / (ref_sum / static_cast<double>(m)) : 1.0;
    s.terms["oscillation"] = std::sqrt(vel_sq / static_cast<double>(std::max(1L, k)));
    FailOn(&s, {{m == 0, "the slave never grasped the block"},
                {diverged, "unstable: trigger diverged, MuJoCo warnings or a controller fault"},
                {s.terms["oscillation"] > spec.Setting("unstable_velocity"),
                 "unstable: the trigger oscillates while held still"}});
    return s;
  }
  sim::Gains ToGains(const std::vector<double>& x) const override {
    sim::Gains g;
    g.twin = device();
    g.bilateral_kp = x[0];
    g.bilateral_kd = x[1];
    g.bilateral_a = x[2];
    g.bilateral_b_l = x[3];
    return g;
  }
};

// (3) Joint impedance K_q of the hybrid execution path (arm_home, the table under the TCP):
// free-space tracking of a minimum-jerk reach, then a virtual-target push onto the table.
class JointImpedanceProblem final : public Evaluator {
 public:
  std::vector<std::string> param_names() const override {
    return {"k_q_shoulder", "k_q_wrist", "d_q"};
  }
  std::vector<std::pair<std::string, std::string>> terms() const override {
    return {{"tracking_mm", "RMS TCP position error during the free-space reach (mm)"},
            {"overshoot", "peak table force (10 ms means) above the commanded force, / it"},
            {"force_error", "|mean table force over the last 0.5 s - commanded|, / it"}};
  }
  std::map<std::string, double> default_settings() const override {
    return {{"force_N", 10.0},
            {"stiffness", 2000.0},
            {"contact_stiffness", 1000.0},
            {"surface_z", 0.047},
            {"max_saturation_s", 0.5}};
  }
  Score Evaluate(const ProblemSpec& spec, const std::vector<double>& x,
                 std::uint64_t seed) const override {
    Score s;
    // An exception thrown here fails the seed (EvaluateOnSeeds).
    const sim::SceneConfig cfg = sim::ResolveScene("arm_home");
    const sim::Gains gains = ToGains(x);
    sim::Twin::Options o = sim::Twin::Options::WithSeed(seed);
    o.controller = "hybrid";
    o.gains = &gains;
    o.models = &models_;
    sim::Twin twin(cfg, o);
    core::Rng rng(seed, 0, "tune.joint_impedance");
    const Eigen::Vector3d offset(rng.Uniform(-0.12, 0.12), rng.Uniform(-0.12, 0.12),
                                 rng.Uniform(0.0, 0.1));
    const double reach_s = rng.Uniform(0.8, 1.4), speed = rng.Uniform(0.04, 0.1);
    const double force = spec.Setting("force_N") * rng.Uniform(0.8, 1.2);
    const Eigen::Vector3d k = Eigen::Vector3d::Constant(spec.Setting("stiffness"));
    twin.Run(0.5);
    const Eigen::Isometry3d start = *twin.TcpPose();
    const mjModel* m = twin.model();
    const mjData* d = twin.data();
    const int table = sim::RequireId(m, mjOBJ_GEOM, "table", cfg.mjcf_path);
    bool diverged = false;
    // Free-space reach there and back.
    double sq = 0.0;
    long n = 0;
    Eigen::Isometry3d target = start;
    const double t0 = d->time;
    twin.Run(2.0 * reach_s + 0.6, [&] {
      const double t = d->time - t0;
      const double s_go = MinJerk(t / reach_s), s_back = MinJerk((t - reach_s - 0.3) / reach_s);
      const Eigen::Isometry3d now = *twin.TcpPose();
      const double e = (now.translation() - target.translation()).norm();
      if (!std::isfinite(e) || e > 0.2) diverged = true;
      sq += e * e;
      ++n;
      target.translation() = start.translation() + (s_go - s_back) * offset;
      (void)twin.SetArmTarget(target, k);
    });
    s.terms["tracking_mm"] = 1e3 * std::sqrt(sq / static_cast<double>(std::max(1L, n)));
    // Push: the reference descends onto the table at `speed` with the predicted force on.
    const double kz = spec.Setting("contact_stiffness");
    const double z_touch = spec.Setting("surface_z");
    const double z0 = start.translation().z();
    const double descend_s = (z0 - z_touch) / speed;
    double peak = 0.0, tail = 0.0, window = 0.0;
    long tail_n = 0, window_n = 0;
    const double t1 = d->time;
    twin.Run(descend_s + 2.0, [&] {
      const double t = d->time - t1;
      Eigen::Isometry3d ref = start;
      ref.translation().z() = std::max(z_touch, z0 - speed * t);
      ref.translation().z() -= force / kz;  // virtual target: dp = K^-1 f
      (void)twin.SetArmTarget(ref, Eigen::Vector3d(k.x(), k.y(), kz));
      const double f = sim::NormalForceOnGeoms(m, d, table);
      if (!std::isfinite(f)) diverged = true;
      // Peak of 10 ms means (an F/T sensor's bandwidth), not of single 1 ms contact impulses.
      window += f;
      if (++window_n == 10) {
        peak = std::max(peak, window / 10.0);
        window = 0.0;
        window_n = 0;
      }
      if (t > descend_s + 1.5) {
        tail += f;
        ++tail_n;
      }
    });
    const double mean = tail / static_cast<double>(std::max(1L, tail_n));
    s.terms["overshoot"] = std::max(0.0, peak - force) / force;
    s.terms["force_error"] = std::abs(mean - force) / force;
    const double saturated = twin.longest_saturation_s();
    FailOn(&s,
           {{diverged, "diverged (TCP error > 0.2 m or a non-finite force)"},
            {twin.warning_count() > 0, "MuJoCo instability warnings: " + twin.warning_summary()},
            {twin.loop().faults() > 0, "controller fault"},
            {saturated > spec.Setting("max_saturation_s"),
             "arm torque saturated for " + std::to_string(saturated) + " s"}});
    return s;
  }
  sim::Gains ToGains(const std::vector<double>& x) const override {
    sim::Gains g;
    g.twin = device();
    g.joint_stiffness = {x[0], x[0], x[0], x[0], x[1], x[1], x[1]};
    g.joint_damping = std::vector<double>(7, x[2]);
    return g;
  }

 private:
  mutable sim::ModelCache models_;
};

}  // namespace

const std::vector<EvaluatorInfo>& ListEvaluators() {
  static const std::vector<EvaluatorInfo> list = {
      {"whiteboard_schedule",
       "virtual-target stiffness schedule (k_min, k_max, f_scale) and damping ratio; "
       "whiteboard_erase episodes with ref-wrench"},
      {"bilateral_gripper",
       "bilateral gripper K_p, K_d, a, B_l; slave tracking and felt grasp force, stable"},
      {"joint_impedance",
       "hybrid execution's joint impedance K_q (shoulder, wrist) and K_qd; reach tracking and "
       "contact-force overshoot on arm_home"}};
  return list;
}

std::unique_ptr<Evaluator> MakeEvaluator(const std::string& name) {
  if (name == "whiteboard_schedule") return std::make_unique<WhiteboardSchedule>();
  if (name == "bilateral_gripper") return std::make_unique<BilateralGripperProblem>();
  if (name == "joint_impedance") return std::make_unique<JointImpedanceProblem>();
  std::string list;
  for (const auto& e : ListEvaluators()) list += (list.empty() ? "" : ", ") + e.name;
  throw UserError("unknown evaluator '" + name + "' (built in: " + list + ")");
}

}  // namespace omniumi::tune
