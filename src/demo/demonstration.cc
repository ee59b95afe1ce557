#include "demo/demonstration.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Geometry>

#include "control/bilateral_gripper.h"
#include "core/interpolation.h"
#include "core/rng.h"
#include "sim/bilateral_rig.h"
#include "sim/contacts.h"
#include "sim/loop.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/mujoco_hal.h"
#include "sim/pose.h"
#include "sim/scene.h"
#include "sim/scene_config.h"
#include "sim/sensing.h"
#include "sim/sensor_models.h"

namespace omniumi::demo {

OperatorModel DirectHuman() {
  OperatorModel o;
  o.name = "human";
  o.grasp = GraspFeel::kDirect;
  o.wrench = WrenchFeel::kDirect;
  return o;
}

OperatorModel Teleoperator() {
  OperatorModel o;
  o.name = "teleop";
  o.grasp = GraspFeel::kVisual;
  o.wrench = WrenchFeel::kVisual;
  o.remote = true;
  return o;
}

OperatorModel OmniumiOperator() {
  OperatorModel o;
  o.name = "omniumi";
  o.grasp = GraspFeel::kBilateral;
  o.wrench = WrenchFeel::kHandheld;
  return o;
}

namespace {

// A signal seen `delay` ticks late (1 kHz ticks).
class DelayLine {
 public:
  explicit DelayLine(std::size_t ticks) : buf_(ticks + 1, 0.0) {}
  void Push(double v) {
    buf_[head_] = v;
    head_ = (head_ + 1) % buf_.size();
  }
  // The value pushed `ticks` pushes ago (the oldest in the buffer).
  [[nodiscard]] double Get() const { return buf_[head_]; }

 private:
  std::vector<double> buf_;
  std::size_t head_ = 0;
};

using core::MinJerk;

Eigen::Vector3d Lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t0, double t1,
                     double t) {
  return a + MinJerk((t - t0) / (t1 - t0)) * (b - a);
}

// The timeline (s after the start; the device settles for the first 0.5 s).
constexpr double kDescend = 0.5, kGrasp = 2.5, kLift = 4.0, kCarry = 5.0, kPress = 7.0;
constexpr double kStrokes = 9.0, kStrokesEnd = 14.0, kLiftOff = 14.5, kBack = 15.5;
constexpr double kLower = 17.5, kRelease = 18.7, kLeave = 19.5, kEnd = 20.5;

}  // namespace

DemoTrace RunDemonstration(const OperatorModel& op, std::uint64_t seed,
                           const DemoOptions& options) {
  const sim::SceneConfig cfg = sim::ResolveScene("whiteboard_erase_handheld");
  const std::string& src = cfg.mjcf_path;
  sim::ModelPtr model = sim::LoadModel(src);
  mjModel* m = model.get();
  sim::DataPtr data = sim::MakeData(m);
  mjData* d = data.get();
  sim::ScopedMujocoContext ctx(src);

  // Randomisation (the same person and scene for every setting of a seed).
  core::Rng rng(seed, 0, "demo.whiteboard");
  DemoTrace tr;
  tr.setting = op.name;
  tr.seed = seed;
  tr.grasp_target = rng.Uniform(8.0, 12.0);  // enough to hold the eraser while pressing
  tr.press_target = rng.Uniform(5.0, 8.0);
  const double reflex = op.reflex_delay_s * rng.Uniform(0.85, 1.15);
  const double board_dz = rng.Uniform(-0.004, 0.004);
  const double mass_scale = rng.Uniform(0.85, 1.15);
  const int board = sim::RequireId(m, mjOBJ_BODY, "board", src);
  const int eraser = sim::RequireId(m, mjOBJ_BODY, "eraser", src);
  m->body_pos[3 * board + 2] += board_dz;
  for (int b : {eraser}) {
    m->body_mass[b] *= mass_scale;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] *= mass_scale;
  }
  const int weld = sim::RequireId(m, mjOBJ_EQUALITY, "hand_grip", src);
  if (op.remote) m->eq_solref[2 * weld] = 0.005;  // a stiff arm, not a hand, holds the device
  mj_setConst(m, d);  // derived constants of the changed masses (works at qpos0: before the reset)
  mj_resetDataKeyframe(m, d, sim::RequireId(m, mjOBJ_KEY, "start", src));
  // Fingers across the eraser's 45 mm side: the device turned 90 deg about the vertical.
  const int hand = m->body_mocapid[sim::RequireId(m, mjOBJ_BODY, "hand", src)];
  const int handle_q = m->jnt_qposadr[sim::RequireId(m, mjOBJ_JOINT, "handle_free", src)];
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond q0(d->mocap_quat[4 * hand], d->mocap_quat[4 * hand + 1],
                              d->mocap_quat[4 * hand + 2], d->mocap_quat[4 * hand + 3]);
  const Eigen::Quaterniond q = (turn * q0).normalized();
  const double qa[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 4; ++i) d->mocap_quat[4 * hand + i] = d->qpos[handle_q + 3 + i] = qa[i];
  mj_forward(m, d);

  const int tcp_site = sim::RequireId(m, mjOBJ_SITE, "tcp", src);
  const int felt_geom = sim::RequireId(m, mjOBJ_GEOM, "eraser_felt", src);
  const int board_geom = sim::RequireId(m, mjOBJ_GEOM, "board", src);
  const int pad_l = sim::RequireId(m, mjOBJ_GEOM, "pad_left_geom", src);
  const int pad_r = sim::RequireId(m, mjOBJ_GEOM, "pad_right_geom", src);
  const int finger = sim::RequireId(m, mjOBJ_ACTUATOR, "operator_finger", src);
  const Eigen::Vector3d hand0(d->mocap_pos[3 * hand], d->mocap_pos[3 * hand + 1],
                              d->mocap_pos[3 * hand + 2]);
  const Eigen::Vector3d p_world_tcp0(d->site_xpos[3 * tcp_site], d->site_xpos[3 * tcp_site + 1],
                                     d->site_xpos[3 * tcp_site + 2]);
  const Eigen::Vector3d hand_to_tcp = p_world_tcp0 - hand0;  // constant: the hand never turns
  const Eigen::Vector3d ex(d->xpos[3 * eraser], d->xpos[3 * eraser + 1], 0.0);
  const double board_top = d->xpos[3 * board + 2];
  const Eigen::Vector3d grasp(ex.x(), ex.y(), 0.06), lifted(ex.x(), ex.y(), 0.16);
  const Eigen::Vector3d wipe0(0.40, d->xpos[3 * board + 1], 0.10);
  const Eigen::Vector3d place(ex.x(), ex.y(), 0.062);

  // Devices: the slave gripper and the master trigger, the bilateral law, the sensing stack.
  const sim::GripperParams gp =
      sim::LoadGripperParams(sim::DataDir() + "/models/gripper/gripper.yaml");
  control::BilateralGripper::Spec bs =
      sim::LoadBilateralSpec(sim::DataDir() + "/models/gripper/bilateral.yaml");
  const double kp_nominal = bs.kp, b_nominal = bs.b;
  bs.a = op.grasp == GraspFeel::kBilateral ? options.a : 1e6;  // no feedback: nothing rendered
  control::BilateralGripper bilateral(bs);
  sim::MujocoGripper slave(
      m, d, {"gripper_travel", true, "gripper_motor", gp.k_tau, gp.r_g, gp.width_open, gp.r_g},
      src);
  sim::MujocoGripper master(
      m, d, {"master_trigger", false, "master_motor", bs.k_tau_master, 1.0, 0.0, 0.0}, src);
  const int master_act = sim::RequireId(m, mjOBJ_ACTUATOR, "master_motor", src);
  sim::MujocoForceTorque ft(m, d, "ft_force", "ft_torque", src);
  const int ft_site = m->sensor_objid[sim::RequireId(m, mjOBJ_SENSOR, "ft_force", src)];
  sim::Loop loop(m, d);
  sim::SensingStack::Spec ss;
  ss.profile = sim::LoadSensorProfile(sim::DefaultSensorProfilePath());
  ss.gripper = gp;
  ss.payload.mass = 0.646;  // as calibrate-ft identifies the gripper payload
  ss.payload.com << 0, 0, 0.0434;
  ss.seed = seed;
  ss.tare_seconds = 0.4;
  sim::SensingStack sensing(m, d, &loop, ss, src);

  hal::GripperState ms, sls;
  hal::GripperCommand mc, sc;
  hal::WrenchSample w;
  const auto ticks = [](double s) { return static_cast<std::size_t>(std::lround(s * 1000.0)); };
  DelayLine felt_grasp(ticks(reflex)), felt_torque(ticks(reflex)), felt_press(ticks(reflex));
  DelayLine seen_width(ticks(op.visual_delay_s)), seen_gap(ticks(op.visual_delay_s)),
      seen_tcp_z(ticks(op.visual_delay_s));
  const long frame_ticks = std::max(1L, std::lround(1000.0 / op.visual_rate_hz));
  double frame_width = gp.width_open, frame_gap = 1.0, frame_tcp_z = p_world_tcp0.z();
  double prev_seen_width = gp.width_open;
  // Operator state.
  double f_cmd = -1.0;  // N, the direct human's finger force (closing > 0)
  double theta = 0.0;   // rad, where the operator's finger takes the trigger
  bool gripping = false, stopped = false, contact = false, on_board = false;
  double z_cmd = wipe0.z(), z_goal = 0.0, ft0 = 0.0;
  long lost_frames = 0;
  const double tau_star = tr.grasp_target * gp.r_g / options.a_operator;
  const double k_theta = op.grip_gain * options.a_operator / (kp_nominal * b_nominal);
  long tick = 0;

  loop.Add("demo.read", sim::Stage::kRead, 1000.0, [&](double t, double) {
    (void)master.Read(t, &ms);
    (void)ft.Read(t, &w);
    return slave.Read(t, &sls);
  });
  loop.Add("demo.operator", sim::Stage::kUpdate, 1000.0, [&](double t, double) {
    // What there is to perceive.
    const double grasp_f = sim::PadGraspForce(m, d, pad_l, pad_r);
    const double press_f = sim::ContactBetween(m, d, felt_geom, board_geom, false).force;
    if (press_f > 0.5) on_board = true;
    const Eigen::Vector3d ft_world = sim::SitePose(d, ft_site).linear() * w.w.head<3>();
    felt_grasp.Push(grasp_f);
    felt_torque.Push(-d->actuator_force[master_act]);
    const double handle_f = ft0 - ft_world.z();  // load change felt through the handle
    felt_press.Push(op.wrench == WrenchFeel::kDirect ? press_f : handle_f);
    const double felt_bottom = d->geom_xpos[3 * felt_geom + 2] - 0.003;
    if (tick % frame_ticks == 0) {  // a camera frame
      frame_width = sls.width;
      frame_gap = felt_bottom - board_top;
      frame_tcp_z = d->site_xpos[3 * tcp_site + 2];
    }
    seen_width.Push(frame_width);
    seen_gap.Push(frame_gap);
    seen_tcp_z.Push(frame_tcp_z);
    ++tick;

    // Grasp.
    if (t >= kGrasp && t < kRelease) {
      if (op.grasp == GraspFeel::kDirect) {
        if (!gripping) {
          f_cmd = 3.0;
          gripping = felt_grasp.Get() > 0.5;
        } else {
          f_cmd += op.grip_gain * (tr.grasp_target - felt_grasp.Get()) * 0.001;
        }
      } else if (op.grasp == GraspFeel::kBilateral) {
        const double felt = felt_torque.Get();
        if (!gripping) {
          theta += op.close_speed * 0.001;
          gripping = felt > 2.0 * op.torque_jnd;
        } else if (std::abs(tau_star - felt) > op.torque_jnd) {
          theta += k_theta * (tau_star - felt) * 0.001;
        }
      } else if (!stopped) {
        theta += op.close_speed * 0.001;
        // A new frame that shows the fingers no longer closing.
        const double seen = seen_width.Get();
        if (seen != prev_seen_width) {
          stopped = seen < gp.width_open - 0.002 && prev_seen_width - seen < 1e-4;
          prev_seen_width = seen;
        }
      }
    } else if (t >= kRelease) {
      f_cmd = -2.0;
      theta = std::max(0.0, theta - 0.6 * 0.001);
    }
    theta = std::clamp(theta, 0.0, 0.6);

    // The hand: TCP waypoints; the press phase regulated by what the operator perceives.
    Eigen::Vector3d p = p_world_tcp0;
    if (t < kDescend) {
      p = p_world_tcp0;
    } else if (t < kGrasp) {
      p = Lerp(p_world_tcp0, grasp, kDescend, kGrasp, t);
    } else if (t < kLift) {
      p = grasp;
    } else if (t < kCarry) {
      p = Lerp(grasp, lifted, kLift, kCarry, t);
    } else if (t < kPress) {
      p = Lerp(lifted, wipe0, kCarry, kPress, t);
      ft0 = ft_world.z();  // the carried load, felt as the baseline
    } else if (t < kLiftOff) {
      double x = wipe0.x();
      const double seg = (kStrokesEnd - kStrokes) / 3.0;
      for (int k = 0; k < 3; ++k) {
        const double a = k % 2 == 0 ? 0.40 : 0.60, b = k % 2 == 0 ? 0.60 : 0.40;
        const double t0 = kStrokes + k * seg;
        if (t >= t0) x = a + MinJerk((t - t0) / seg) * (b - a);
      }
      if (op.wrench == WrenchFeel::kVisual) {
        if (!contact) {
          z_cmd -= op.approach_speed * 0.001;
          if (seen_gap.Get() <= 5e-4) {
            contact = true;
            lost_frames = 0;
            z_goal = seen_tcp_z.Get() - tr.press_target / op.learned_stiffness;
          }
        } else if (seen_gap.Get() > 0.002 && ++lost_frames > 3 * frame_ticks) {
          contact = false;  // the eraser is seen off the board for 3 frames: approach again
        } else {
          if (seen_gap.Get() <= 0.002) lost_frames = 0;
          z_cmd += op.visual_gain * (z_goal - seen_tcp_z.Get()) * 0.001;
        }
      } else {
        const double felt = felt_press.Get();
        if (!contact) {
          z_cmd -= op.approach_speed * 0.001;
          contact = felt > 1.0;
        } else {
          z_cmd -= op.press_gain * (tr.press_target - felt) * 0.001;
        }
      }
      p = Eigen::Vector3d(x, wipe0.y(), z_cmd);
    } else if (t < kBack) {
      const Eigen::Vector3d off(0.40, wipe0.y(), z_cmd);
      p = Lerp(off, Eigen::Vector3d(0.40, wipe0.y(), 0.16), kLiftOff, kBack, t);
    } else if (t < kLower) {
      p = Lerp(Eigen::Vector3d(0.40, wipe0.y(), 0.16), lifted, kBack, kLower, t);
    } else if (t < kRelease) {
      p = Lerp(lifted, place, kLower, kRelease, t);
    } else if (t < kLeave) {
      p = place;
    } else {
      p = Lerp(place, lifted, kLeave, kEnd, t);
    }
    const Eigen::Vector3d hp = p - hand_to_tcp;
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * hand + i] = hp[i];

    // The gripper: the human's own fingers, or the bilateral pair driven through the trigger.
    if (op.grasp == GraspFeel::kDirect) {
      sc.motor_current = std::clamp(f_cmd * gp.r_g / gp.k_tau, -gp.max_current, gp.max_current);
      mc.motor_current = 0.0;
      d->ctrl[finger] = 0.0;
      return core::Status::Ok();
    }
    d->ctrl[finger] = 0.5 * (theta - ms.motor_angle) - 0.01 * ms.motor_velocity;
    return bilateral.Update(t, ms, sls, &mc, &sc);
  });
  loop.Add("demo.write", sim::Stage::kWrite, 1000.0, [&](double t, double) {
    (void)master.Write(t, mc);
    return slave.Write(t, sc);
  });
  loop.Add("demo.record", sim::Stage::kUpdate, 100.0, [&](double t, double) {
    sensors::ObservationFrame f;
    sensing.Assemble(t, &f);
    tr.grasp_force.push_back(f.gripper.grasp_force);
    tr.fz.push_back(-f.wrench[2]);
    tr.tactile.push_back(0.5e6 * (f.tactile_left.norm() + f.tactile_right.norm()));
    if (std::abs(t - kCarry) < 1e-9) tr.eraser_lifted = d->xpos[3 * eraser + 2] > 0.03;
    return core::Status::Ok();
  });
  loop.Run(kEnd);
  tr.mujoco_warnings = sim::DataWarningCount(d);
  tr.eraser_on_board = on_board;
  tr.wipe_from = static_cast<std::size_t>(kStrokes * 100);
  tr.wipe_to = static_cast<std::size_t>(kStrokesEnd * 100);
  tr.hold_from = static_cast<std::size_t>(kCarry * 100);
  tr.hold_to = static_cast<std::size_t>(kLower * 100);
  return tr;
}

}  // namespace omniumi::demo
