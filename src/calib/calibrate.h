#pragma once
// Fitting the twin to a device from its protocol logs (`omniumi calibrate`, docs/calibration.md).
//
// Two kinds of parameter, named as in sim/twin_params.h:
// - dynamic (gripper.*, pad.*): each training log's inputs (width script, block motion) are
//   replayed through the twin on scenes/calib_bench, and the simulated streams are compared with
//   the logged ones; NLopt (the tuner's driver, tune/tuner.h) minimises the sum over streams of
//   mean squared error / scale^2, the logs as its "seeds"; Levenberg-Marquardt steps on the
//   same objective then polish NLopt's best (derivative-free search finds the basin, Gauss-Newton
//   reaches its floor).
// - statistical (ft.*, motor_current.noise_A): from the residual between the logged stream and
//   the fitted twin's ideal one: the F/T zero offset is its mean, the white noise comes from
//   first differences, the drift from the growth of the variance of lagged differences; the
//   current noise from the logged reading against the driver's command (minus quantisation).
//
// Identifiability: the Jacobian of the weighted residuals with respect to log(parameter) at the
// optimum and the residuals' correlation in time give the covariance of the estimates (the
// sandwich form of calib/covariance.h), hence each one's relative standard error and its
// correlation with the others. A parameter is identifiable by these logs when its relative
// standard error is at most `identifiable_rel_se`.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "calib/protocol.h"
#include "sim/twin_params.h"

namespace omniumi::calib {

// One run of a protocol as a device logged it.
struct Log {
  std::string source;  // "FILE#demo_i"
  Script script;
  Streams streams;
};

// data/demo_<i>/{inputs,raw} (docs/calibration.md). Written to a temporary beside `path` and
// renamed; core::UserError naming the file for unreadable or malformed logs.
void WriteLogs(const std::string& path, const std::vector<Log>& logs);
std::vector<Log> ReadLogs(const std::string& path);

// The streams a protocol's logs carry for the replay fit (ft_static: none).
const std::vector<std::string>& FitStreams(const std::string& protocol);
// A stream of a log by name (gripper_width, motor_velocity, motor_current, block_force,
// block_shear); core::UserError for another name.
const std::vector<double>& StreamByName(const Streams& s, const std::string& name);
bool IsStatistical(const std::string& param);  // ft.* and motor_current.*

struct ParamSpec {
  std::string name;
  double lo = 0.0, hi = 0.0, initial = 0.0;  // initial: the nominal unless the spec sets it
  bool log = true;
};

// The spec file (`--params SPEC.yaml`):
//   params:                                    # what to fit; dynamic ones need bounds
//     gripper.k_tau: {lo: 0.1, hi: 0.4}        #   initial: the nominal (or `initial:`),
//     ft.noise_force_N: {}                     #   log: true (searched on a log scale)
//   streams: {gripper_width: 2.0e-5, ...}      # the scale of each stream's error (its
//                                              #   resolution or noise, in its unit)
//   algorithm: bobyqa   budget: 150   refine_iterations: 10   identifiable_rel_se: 0.01
//   starts: 1   screen: 0   fit_check: 3                 # multi-start and the self-check
struct CalibSpec {
  std::string source;
  std::vector<ParamSpec> params;
  std::map<std::string, double> stream_scale;
  std::string algorithm = "bobyqa";
  int budget = 150;
  double identifiable_rel_se = 0.01;
  int refine_iterations = 10;  // Levenberg-Marquardt iterations after NLopt (0: none)
  int starts = 1;  // Levenberg-Marquardt runs: NLopt's best and the best starts - 1 screened
  int screen = 0;  // points screened over the bounds when starts > 1
  double fit_check = 3.0;  // the self-check's limit on training RMS / scale
};
CalibSpec LoadCalibSpec(const std::string& path);
CalibSpec ParseCalibSpec(const std::string& yaml_text, const std::string& where);

struct ParamResult {
  std::string name, method;  // method: "replay fit" or "residual statistics"
  double nominal = 0.0, initial = 0.0, estimate = 0.0;
  double rel_se = 0.0;  // relative standard error (1 = unknown)
  // Replay fit: the relative change one more undamped Gauss-Newton step from the optimum would
  // make (log space), 0 for the statistical ones.
  double gn_step = 0.0;
  double max_corr = 0.0;
  std::string corr_with;  // the parameter it correlates most with ("" when none)
  bool identifiable = false;
};

struct StreamError {
  std::string stream;
  int logs_train = 0, logs_heldout = 0;
  double train_before = 0.0, train_after = 0.0;      // RMS, nominal vs fitted twin
  double heldout_before = 0.0, heldout_after = 0.0;  // on the held-out logs
  // The stream's own sensor noise (the fitted or known std; 0 for the ideal encoder), which no
  // twin can remove, and the model error above it: sqrt(max(RMS^2 - noise^2, 0)).
  double noise = 0.0;
  [[nodiscard]] double ModelError(double rms) const;
};

enum class Stage { kNlopt, kScreen, kLevenbergMarquardt };
const char* StageName(Stage s);  // "nlopt", "screen", "levenberg_marquardt"

struct Convergence {
  int evaluation = 0;
  Stage stage = Stage::kNlopt;
  double objective = 0.0;
  double best = 0.0;  // the stage's best so far (a Levenberg-Marquardt run's: its own)
  std::vector<double> x;
  int start = -1;  // the Levenberg-Marquardt run's start (0: NLopt's best), else -1
};

// The fit's self-check: a twin that explains the logs leaves each training stream's RMS near its
// noise, which the spec's scale is at least; a stream left above fit_check x its scale means a
// local minimum or a model that cannot explain the logs, and no replay-fitted estimate is called
// identifiable.
struct FitCheck {
  std::string stream;
  double rms = 0.0, scale = 0.0;
  [[nodiscard]] double ratio() const { return rms / scale; }
};

struct CalibResult {
  std::vector<ParamResult> params;
  std::vector<std::vector<double>> correlation;  // dynamic params, in spec order
  std::vector<std::string> dynamic;              // their names
  std::vector<StreamError> streams;
  std::vector<Convergence> history;
  std::string algorithm, stop;
  int refine_iterations = 0;        // over every start
  std::vector<double> start_costs;  // each Levenberg-Marquardt run's final objective
  int best_start = 0;
  // The self-check (FitCheck): every training stream of the replay fit, and whether all passed.
  std::vector<FitCheck> fit_check;
  bool fit_ok = true;
  double objective_initial = 0.0, objective_best = 0.0;
  sim::TwinParams fitted;  // every fitted parameter
  // Each replay-fit stream's integrated autocorrelation time (samples) of its training residual
  // at the optimum, which the covariance counts (calib/covariance.h).
  std::map<std::string, double> autocorrelation_time;
};

struct CalibOptions {
  int threads = 1;
  int budget = 0;  // 0: the spec's
  std::function<void(const Convergence&)> progress;
};

// core::UserError when there is nothing to fit from (no log carries what a parameter needs).
CalibResult Calibrate(const CalibSpec& spec, const std::vector<Log>& train,
                      const std::vector<Log>& heldout, const CalibOptions& options);

// RMS of logged - simulated over the recorded samples of a log (stream by name; "ft_force" and
// "ft_torque" pool the three axes, with the F/T bias of `params` added to the simulation;
// "tactile_markers" pools every marker coordinate of the tactile frames, of the pads that
// `loaded_by`'s replay loads when given: the unloaded ones read the markers' noise alone).
double StreamRms(const Log& log, const Streams& sim, const std::string& stream,
                 const sim::TwinParams& params, const Streams* loaded_by = nullptr);

}  // namespace omniumi::calib
