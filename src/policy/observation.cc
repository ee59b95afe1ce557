#include "policy/observation.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

#include <nlohmann/json.hpp>

#include "core/rotation.h"
#include "core/status.h"
#include "sim/scene.h"
#include "sim/sensor_models.h"

namespace omniumi::policy {

using core::UserError;

nlohmann::json ObsSpec::ToJson() const {
  return {{"version", kSpecVersion},
          {"horizon", horizon},
          {"rgb", rgb},
          {"depth", depth},
          {"tactile_z", tactile_z},
          {"tactile_markers", tactile_markers},
          {"execute_steps", execute_steps},
          {"timeout_s", timeout_s},
          {"control_hz", control_hz},
          {"latency_steps", latency_steps}};
}

namespace {

struct Sizes {
  int rgb_w = 224, rgb_h = 224, depth_w = 320, depth_h = 240, z_dims = 16;
};

const Sizes& DefaultSizes() {
  static const Sizes s = [] {
    Sizes out;
    const sim::SensorProfile p = sim::LoadSensorProfile(sim::DefaultSensorProfilePath());
    out.rgb_w = p.fisheye.width;
    out.rgb_h = p.fisheye.height;
    out.depth_w = p.depth.intrinsics.width;
    out.depth_h = p.depth.intrinsics.height;
    out.z_dims = DefaultTactilePca().dims();
    return out;
  }();
  return s;
}

template <typename T>
void Fill(Array* a, const T* src, std::size_t n) {
  std::memcpy(a->data.data(), src, n * sizeof(T));
}

Array Mat4(const Eigen::Isometry3d& T) {
  Array a(DType::kF64, {4, 4});
  const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m = T.matrix();
  Fill(&a, m.data(), 16);
  return a;
}

Eigen::Isometry3d ToIsometry(const Array& a) {
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m;
  std::memcpy(m.data(), a.data.data(), 16 * sizeof(double));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = m;
  return T;
}

}  // namespace

const sensors::TactilePca& DefaultTactilePca() {
  static const sensors::TactilePca pca =
      sensors::TactilePca::Load(sim::DataDir() + "/models/sensors/tactile_pca.txt");
  return pca;
}

std::vector<KeyDoc> ObservationKeys(const ObsSpec& spec) {
  const Sizes& s = DefaultSizes();
  std::vector<KeyDoc> k = {
      {"t", DType::kF64, {}, "s since the episode started"},
      {"tcp_pos", DType::kF64, {3}, "m, TCP position w.r.t. the episode start (start TCP frame)"},
      {"tcp_rot6d", DType::kF64, {6}, "TCP rotation w.r.t. the start, first two columns of R"},
      {"gripper_width", DType::kF64, {1}, "m, finger opening (motor encoder)"},
      {"gripper_command", DType::kF64, {1}, "m, the width commanded now"},
      {"f_int", DType::kF64, {1}, "N, internal grasp force estimated from the motor current"},
      {"f_ext", DType::kF64, {6}, "N, N m: compensated external wrench, TCP frame"}};
  if (spec.rgb) {
    k.push_back({"rgb", DType::kU8, {s.rgb_h, s.rgb_w, 3}, "wrist fisheye RGB, top row first"});
    k.push_back({"rgb_stamp",
                 DType::kF64,
                 {},
                 "s (episode time) the image was taken (< 0: while settling); NaN: none yet"});
  }
  if (spec.depth) {
    k.push_back({"depth", DType::kF32, {s.depth_h, s.depth_w}, "m along the axis, 0 = invalid"});
    k.push_back({"depth_stamp",
                 DType::kF64,
                 {},
                 "s (episode time) the image was taken (< 0: while settling); NaN: none yet"});
  }
  if (spec.tactile_z)
    k.push_back({"tactile_z", DType::kF32, {2, s.z_dims}, "PCA tactile embedding, left/right pad"});
  if (spec.tactile_markers)
    k.push_back({"tactile_markers",
                 DType::kF64,
                 {2, sensors::kMarkers, 2},
                 "m, marker displacement (dx, dy) per marker, left/right pad"});
  return k;
}

std::vector<KeyDoc> ContextKeys() {
  return {{"T_base_start", DType::kF64, {4, 4}, "start TCP pose in the robot base frame"},
          {"T_tcp_depth", DType::kF64, {4, 4}, "depth camera (OpenCV axes) in the TCP frame"},
          {"depth_intrinsics", DType::kF64, {5}, "f (px), cx, cy, width, height"},
          {"control_hz", DType::kF64, {}, "actions per second (one per control period)"}};
}

ObsHistory::ObsHistory(const ObsSpec& spec) : spec_(spec), keys_(ObservationKeys(spec)) {
  if (spec.horizon < 1 || spec.horizon > 64)
    throw UserError("observation horizon " + std::to_string(spec.horizon) + " outside [1, 64]");
  steps_.resize(static_cast<std::size_t>(spec.horizon));
}

void ObsHistory::Reset() {
  next_ = 0;
  count_ = 0;
}

void ObsHistory::Push(const tasks::TaskObservation& o) {
  ArrayMap& m = steps_[next_];
  next_ = (next_ + 1) % steps_.size();
  count_ = std::min(count_ + 1, steps_.size());
  const double t0 = o.frame.t - o.t;  // loop time of the episode start (camera stamps)
  for (const KeyDoc& k : keys_) {
    Array& a = m[k.name];
    if (a.shape != k.shape || a.dtype != k.dtype || a.data.empty()) a = Array(k.dtype, k.shape);
    if (k.name == "t") {
      a.as<double>()[0] = o.t;
    } else if (k.name == "tcp_pos") {
      Fill(&a, o.T_start_tcp.translation().data(), 3);
    } else if (k.name == "tcp_rot6d") {
      const core::Vector6d r = core::ToRot6d(o.T_start_tcp.linear());
      Fill(&a, r.data(), 6);
    } else if (k.name == "gripper_width") {
      a.as<double>()[0] = o.gripper_width;
    } else if (k.name == "gripper_command") {
      a.as<double>()[0] = o.gripper_command;
    } else if (k.name == "f_int") {
      a.as<double>()[0] = o.frame.gripper.grasp_force;
    } else if (k.name == "f_ext") {
      Fill(&a, o.frame.wrench.data(), 6);
    } else if (k.name == "rgb" || k.name == "depth") {
      // The latest image, or zeros before the first (or at a size the spec does not expect).
      const sim::CameraFrame* f = k.name == "rgb" ? o.fisheye : o.depth;
      const bool have = f != nullptr && f->count > 0;
      if (have && k.name == "rgb" && f->rgb().size() == a.data.size()) {
        std::memcpy(a.data.data(), f->rgb().data(), a.data.size());
      } else if (have && k.name == "depth" &&
                 f->depth().size() == static_cast<std::size_t>(a.count())) {
        Fill(&a, f->depth().data(), f->depth().size());
      } else {
        std::fill(a.data.begin(), a.data.end(), 0);
      }
    } else if (k.name == "rgb_stamp" || k.name == "depth_stamp") {
      const sim::CameraFrame* f = k.name == "rgb_stamp" ? o.fisheye : o.depth;
      a.as<double>()[0] =
          f != nullptr && f->count > 0 ? f->stamp - t0 : std::numeric_limits<double>::quiet_NaN();
    } else if (k.name == "tactile_z") {
      const sensors::TactilePca& pca = DefaultTactilePca();
      const int n = pca.dims();
      for (int pad = 0; pad < 2; ++pad) {
        pca.Encode(pad == 0 ? o.frame.tactile_left : o.frame.tactile_right, &z_);
        for (int i = 0; i < n; ++i) a.as<float>()[pad * n + i] = static_cast<float>(z_[i]);
      }
    } else if (k.name == "tactile_markers") {
      Fill(&a, o.frame.tactile_left.data(), sensors::kMarkerDims);
      std::memcpy(a.as<double>() + sensors::kMarkerDims, o.frame.tactile_right.data(),
                  sensors::kMarkerDims * sizeof(double));
    }
  }
}

ArrayMap ObsHistory::Build() const {
  ArrayMap out;
  if (count_ == 0) return out;
  const std::size_t h = steps_.size();
  const std::size_t newest = (next_ + h - 1) % h;
  for (const KeyDoc& k : keys_) {
    std::vector<std::int64_t> shape = {static_cast<std::int64_t>(h)};
    shape.insert(shape.end(), k.shape.begin(), k.shape.end());
    Array a(k.dtype, shape);
    const std::size_t bytes = a.data.size() / h;
    for (std::size_t i = 0; i < h; ++i) {
      // Slot i of the stack holds the (h-1-i)-th newest step, or the oldest one there is.
      const std::size_t back = std::min(h - 1 - i, count_ - 1);
      const ArrayMap& step = steps_[(newest + h - back) % h];
      std::memcpy(a.data.data() + i * bytes, step.at(k.name).data.data(), bytes);
    }
    out.emplace(k.name, std::move(a));
  }
  return out;
}

ArrayMap ObsHistory::Latest() const {
  if (count_ == 0) return {};
  return steps_[(next_ + steps_.size() - 1) % steps_.size()];
}

ArrayMap ObsHistory::Context(const tasks::TaskObservation& o) {
  ArrayMap c;
  c["T_base_start"] = Mat4(o.T_base_start);
  c["T_tcp_depth"] = Mat4(o.T_tcp_depth);
  Array in(DType::kF64, {5});
  const double v[5] = {o.depth_intrinsics.f, o.depth_intrinsics.cx, o.depth_intrinsics.cy,
                       static_cast<double>(o.depth_intrinsics.width),
                       static_cast<double>(o.depth_intrinsics.height)};
  Fill(&in, v, 5);
  c["depth_intrinsics"] = std::move(in);
  Array hz(DType::kF64, {});
  hz.as<double>()[0] = o.control_hz;
  c["control_hz"] = std::move(hz);
  return c;
}

void ObservationView::Set(const ArrayMap& obs, const ArrayMap& context) {
  // The newest step of each key: the last slice along the horizon axis (if any).
  auto newest = [&](const std::string& key, DType dtype, const std::vector<std::int64_t>& shape,
                    bool required) -> const unsigned char* {
    const auto it = obs.find(key);
    if (it == obs.end()) {
      if (required) throw UserError("observation: missing key '" + key + "'");
      return nullptr;
    }
    const Array& a = it->second;
    std::string why = CheckArray(key, a, dtype, shape, 1);
    if (!why.empty()) why = CheckArray(key, a, dtype, shape, 0);
    if (!why.empty()) throw UserError("observation: " + why);
    const std::size_t step =
        a.data.size() / static_cast<std::size_t>(a.shape.size() > shape.size() ? a.shape[0] : 1);
    return a.data.data() + a.data.size() - step;
  };
  auto ctx = [&](const std::string& key, const std::vector<std::int64_t>& shape) -> const Array& {
    const auto it = context.find(key);
    if (it == context.end()) throw UserError("context: missing key '" + key + "'");
    const std::string why = CheckArray(key, it->second, DType::kF64, shape, 0);
    if (!why.empty()) throw UserError("context: " + why);
    return it->second;
  };
  auto f64 = [](const unsigned char* p, int i) {
    double v;
    std::memcpy(&v, p + static_cast<std::size_t>(i) * sizeof(double), sizeof v);
    return v;
  };
  obs_.T_base_start = ToIsometry(ctx("T_base_start", {4, 4}));
  obs_.T_tcp_depth = ToIsometry(ctx("T_tcp_depth", {4, 4}));
  const Array& in = ctx("depth_intrinsics", {5});
  obs_.depth_intrinsics.f = in.as<double>()[0];
  obs_.depth_intrinsics.cx = in.as<double>()[1];
  obs_.depth_intrinsics.cy = in.as<double>()[2];
  obs_.depth_intrinsics.width = static_cast<int>(in.as<double>()[3]);
  obs_.depth_intrinsics.height = static_cast<int>(in.as<double>()[4]);
  obs_.control_hz = ctx("control_hz", {}).as<double>()[0];

  obs_.t = f64(newest("t", DType::kF64, {}, true), 0);
  obs_.frame.t = obs_.t;
  const unsigned char* p = newest("tcp_pos", DType::kF64, {3}, true);
  const unsigned char* r = newest("tcp_rot6d", DType::kF64, {6}, true);
  core::Vector6d r6;
  for (int i = 0; i < 6; ++i) r6[i] = f64(r, i);
  obs_.T_start_tcp = Eigen::Isometry3d::Identity();
  obs_.T_start_tcp.linear() = core::FromRot6d(r6);
  obs_.T_start_tcp.translation() = Eigen::Vector3d(f64(p, 0), f64(p, 1), f64(p, 2));
  obs_.gripper_width = f64(newest("gripper_width", DType::kF64, {1}, true), 0);
  obs_.gripper_command = f64(newest("gripper_command", DType::kF64, {1}, true), 0);
  obs_.frame.gripper.grasp_force = f64(newest("f_int", DType::kF64, {1}, true), 0);
  obs_.frame.gripper.width = obs_.gripper_width;
  const unsigned char* w = newest("f_ext", DType::kF64, {6}, true);
  for (int i = 0; i < 6; ++i) obs_.frame.wrench[i] = f64(w, i);
  if (const unsigned char* m =
          newest("tactile_markers", DType::kF64, {2, sensors::kMarkers, 2}, false)) {
    for (int i = 0; i < sensors::kMarkerDims; ++i) {
      obs_.frame.tactile_left[i] = f64(m, i);
      obs_.frame.tactile_right[i] = f64(m, sensors::kMarkerDims + i);
    }
  } else {
    obs_.frame.tactile_left.setZero();
    obs_.frame.tactile_right.setZero();
  }

  const Sizes& s = DefaultSizes();
  obs_.depth = nullptr;
  if (const unsigned char* d = newest("depth", DType::kF32, {s.depth_h, s.depth_w}, false)) {
    depth_.width = s.depth_w;
    depth_.height = s.depth_h;
    std::vector<float>& px = depth_.mutable_depth();
    px.resize(static_cast<std::size_t>(s.depth_w * s.depth_h));
    std::memcpy(px.data(), d, px.size() * sizeof(float));
    depth_.stamp = f64(newest("depth_stamp", DType::kF64, {}, true), 0);
    depth_.count = std::isfinite(depth_.stamp) ? 1 : 0;
    obs_.depth = &depth_;
  }
  obs_.fisheye = nullptr;
  if (const unsigned char* c = newest("rgb", DType::kU8, {s.rgb_h, s.rgb_w, 3}, false)) {
    rgb_.width = s.rgb_w;
    rgb_.height = s.rgb_h;
    rgb_.mutable_rgb().assign(c, c + static_cast<std::size_t>(s.rgb_w * s.rgb_h * 3));
    rgb_.stamp = f64(newest("rgb_stamp", DType::kF64, {}, true), 0);
    rgb_.count = std::isfinite(rgb_.stamp) ? 1 : 0;
    obs_.fisheye = &rgb_;
  }
}

}  // namespace omniumi::policy
