#pragma once
// Gain-tuning problems (`omniumi tune`): which gains are tuned within which bounds, from which
// starting point, on which seeds, and how a candidate is scored. A problem file
// (benchmarks/tune/NAME.yaml, or any .yaml) names a built-in evaluator and sets the rest:
//
//   evaluator: whiteboard_schedule   # whiteboard_schedule | bilateral_gripper | joint_impedance
//   description: ...
//   params:                          # every parameter of the evaluator, in its order
//     k_min: {lo: 100, hi: 3000, initial: 4000, log: true}
//   weights: {residual: 1.0, ...}    # objective = sum of weight x term (mean over the seeds)
//   settings: {press_force_N: 10}    # evaluator settings (numbers)
//   train_seeds: [100, 101]          # common random numbers: every candidate sees these
//   heldout_seeds: [200, 201]        # only the initial and the best candidate see these
//   algorithm: bobyqa
//   budget: 30                       # evaluations, the initial point included
//   failed_objective: 10             # added to a failed (unstable, diverging) candidate's score
//
// A candidate fails when any seed fails: NaN, a MuJoCo instability warning, a controller fault,
// arm torque saturation for longer than `settings.max_saturation_s`, or the evaluator's own
// divergence check. It scores failed_objective plus its measured objective (worse than any
// candidate that did not fail, still graded) and the tuner goes on.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/gains.h"

namespace omniumi::tune {

struct Param {
  std::string name;
  double lo = 0.0, hi = 1.0, initial = 0.5;
  bool log = false;  // searched on a log scale (lo > 0)
};

// What one seed of one candidate scored.
struct Score {
  std::map<std::string, double> terms;  // the evaluator's objective terms
  bool failed = false;
  std::string reason;  // why it failed
};

struct ProblemSpec {
  std::string name, evaluator, description, source;
  std::vector<Param> params;
  std::map<std::string, double> weights, settings;
  std::vector<std::uint64_t> train_seeds, heldout_seeds;
  std::string algorithm = "bobyqa";
  int budget = 30;
  double failed_objective = 10.0;
  [[nodiscard]] double Setting(const std::string& key) const;  // throws if missing
};

// A built-in evaluator: thread-safe, deterministic in (x, seed).
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  [[nodiscard]] virtual std::vector<std::string> param_names() const = 0;
  // Objective terms with their meaning (documented by `omniumi tune --list`).
  [[nodiscard]] virtual std::vector<std::pair<std::string, std::string>> terms() const = 0;
  // Settings with their defaults.
  [[nodiscard]] virtual std::map<std::string, double> default_settings() const = 0;
  [[nodiscard]] virtual Score Evaluate(const ProblemSpec& spec, const std::vector<double>& x,
                                       std::uint64_t seed) const = 0;
  // The gains file for x (best.yaml): the candidate's gains, and the device's `twin:` section.
  [[nodiscard]] virtual sim::Gains ToGains(const std::vector<double>& x) const = 0;

  // The device the gains are tuned for (`omniumi tune --device`: a fitted device, the twin:
  // section of `omniumi calibrate`'s fitted.yaml); empty: the nominal twin. Every episode of
  // Evaluate runs on it, and ToGains carries it into best.yaml.
  void set_device(const sim::TwinParams& device) { device_ = device; }
  [[nodiscard]] const sim::TwinParams& device() const { return device_; }

 private:
  sim::TwinParams device_;
};

struct EvaluatorInfo {
  std::string name, doc;
};
const std::vector<EvaluatorInfo>& ListEvaluators();
// core::UserError for an unknown name.
std::unique_ptr<Evaluator> MakeEvaluator(const std::string& name);

// NAME (benchmarks/tune/NAME.yaml under the data dir) or a .yaml path; checked against the
// evaluator (every parameter given, lo < initial bounds, weights name its terms, settings its
// settings). core::UserError "<file>: <field>: <problem>".
ProblemSpec LoadProblem(const std::string& name_or_file);
std::vector<std::string> ListProblems();

// sum of weight x term; terms the weights do not name count 0.
double Objective(const ProblemSpec& spec, const std::map<std::string, double>& terms);

}  // namespace omniumi::tune
