#pragma once
// The observation/action spec a learned policy sees (docs/policy_spec.md, protocol version
// kSpecVersion): named arrays with dtype and shape, stacked over an observation horizon, built
// from a task episode's observations once per control period; and the way back (arrays ->
// TaskObservation) for running a built-in policy behind the protocol.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "policy/wire.h"
#include "sensors/tactile.h"
#include "tasks/task.h"

namespace omniumi::policy {

constexpr int kSpecVersion = 1;

// What is observed and how the chunks are executed. The optional modalities cost rendering
// (rgb, depth) or bandwidth (tactile_markers) when on.
struct ObsSpec {
  int horizon = 2;              // observations per request, oldest first, one control period apart
  bool rgb = true;              // wrist fisheye RGB, the sensor profile's size (224 x 224)
  bool depth = true;            // wrist depth, metres, the sensor profile's size (320 x 240)
  bool tactile_z = true;        // PCA tactile embedding per pad (models/sensors/tactile_pca.txt)
  bool tactile_markers = true;  // raw marker displacement field per pad
  int execute_steps = 0;        // actions executed of each chunk before asking again; 0 = all
  double timeout_s = 5.0;       // a policy call without a reply by then ends the episode
  double control_hz = 0.0;      // actions per second; 0 = the task's
  int latency_steps = 0;        // simulated inference latency, control periods

  [[nodiscard]] nlohmann::json ToJson() const;
};

// The arrays of one observation step (no horizon axis), in spec order: name, dtype, shape, doc.
struct KeyDoc {
  std::string name;
  DType dtype;
  std::vector<std::int64_t> shape;
  std::string doc;
};
// Image sizes come from the default sensor profile.
std::vector<KeyDoc> ObservationKeys(const ObsSpec& spec);
// Episode constants sent once with the reset (calibration a deployment knows).
std::vector<KeyDoc> ContextKeys();

// The tactile embedding used for `tactile_z` (loaded once per process).
const sensors::TactilePca& DefaultTactilePca();

// Observation history of one episode: Push once per control period, Build stacks the last
// `horizon` (repeating the first while fewer have arrived, as UMI pads at episode start).
class ObsHistory {
 public:
  explicit ObsHistory(const ObsSpec& spec);
  void Reset();
  void Push(const tasks::TaskObservation& o);
  // [horizon, ...] per key; empty before the first Push.
  [[nodiscard]] ArrayMap Build() const;
  // One step (no horizon axis): the newest observation.
  [[nodiscard]] ArrayMap Latest() const;
  // Context arrays (ContextKeys) from an observation of the episode.
  static ArrayMap Context(const tasks::TaskObservation& o);

 private:
  ObsSpec spec_;
  std::vector<KeyDoc> keys_;
  std::vector<ArrayMap> steps_;  // ring of the last `horizon` steps
  std::size_t next_ = 0, count_ = 0;
  Eigen::VectorXd z_;
};

// TaskObservation rebuilt from protocol arrays (the newest step of each key) and the context,
// for a built-in policy behind the protocol. Owns the camera frames it points to.
class ObservationView {
 public:
  // core::UserError naming a missing key or a wrong shape/dtype.
  void Set(const ArrayMap& obs, const ArrayMap& context);
  [[nodiscard]] const tasks::TaskObservation& obs() const { return obs_; }

 private:
  tasks::TaskObservation obs_;
  sim::CameraFrame depth_, rgb_;
};

}  // namespace omniumi::policy
