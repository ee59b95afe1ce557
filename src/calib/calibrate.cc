#include "calib/calibrate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numeric>

#include <Eigen/SVD>

#include "calib/covariance.h"
#include "core/parallel.h"
#include "core/status.h"
#include "data/hdf5.h"
#include "sim/model.h"
#include "sim/yaml_node.h"
#include "tune/tuner.h"

namespace omniumi::calib {

namespace fs = std::filesystem;
using core::UserError;

namespace {

constexpr int kLogVersion = 1;

void WriteVec(const data::H5Group& g, const std::string& name, const std::vector<double>& v) {
  g.Write(name, data::H5Type::kF64, {static_cast<std::int64_t>(v.size())}, v.data());
}
void WriteInts(const data::H5Group& g, const std::string& name, const std::vector<int>& v) {
  const std::vector<std::int64_t> w(v.begin(), v.end());
  g.Write(name, data::H5Type::kI64, {static_cast<std::int64_t>(w.size())}, w.data());
}

std::vector<double> ReadVec(const std::string& file, const data::H5Group& g,
                            const std::string& name, std::size_t n, std::size_t cols = 1) {
  std::vector<std::int64_t> shape;
  std::vector<double> v = g.Read(name, &shape);
  std::size_t expect = n * cols;
  if (v.size() != expect || shape.empty() || static_cast<std::size_t>(shape[0]) != n)
    throw UserError(file + ": " + g.path() + "/" + name + ": expected " + std::to_string(n) +
                    " rows of " + std::to_string(cols) + ", got " + std::to_string(v.size()) +
                    " values");
  for (double x : v)
    if (!std::isfinite(x))
      throw UserError(file + ": " + g.path() + "/" + name + ": a value is not finite");
  return v;
}

const double* Value(const sim::TwinParams& p, const std::string& k) {
  const auto it = p.values.find(k);
  return it == p.values.end() ? nullptr : &it->second;
}

// Mean squared difference over the recorded samples.
double Mse(const std::vector<int>& recorded, const std::vector<double>& a,
           const std::vector<double>& b) {
  double s = 0.0;
  long n = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (!recorded[i]) continue;
    const double e = a[i] - b[i];
    s += e * e;
    ++n;
  }
  return n > 0 ? s / static_cast<double>(n) : 0.0;
}

double FtMse(const Log& log, const Streams& sim, const sim::TwinParams& p, bool torque) {
  double s = 0.0;
  long n = 0;
  for (int a = 0; a < 3; ++a) {
    const double* b = Value(p, sim::kFtBiasKeys[torque ? 3 + a : a]);
    const int axis = torque ? 3 + a : a;
    for (std::size_t i = 0; i < log.streams.ft.size() && i < sim.ft.size(); ++i) {
      if (!log.script.recorded[i]) continue;
      const double e = log.streams.ft[i][axis] - sim.ft[i][axis] - (b ? *b : 0.0);
      s += e * e;
      ++n;
    }
  }
  return n > 0 ? s / static_cast<double>(n) : 0.0;
}

sim::TwinParams WithValues(const sim::TwinParams& base, const std::vector<std::string>& names,
                           const std::vector<double>& x) {
  sim::TwinParams p = base;
  for (std::size_t i = 0; i < names.size(); ++i) p.values[names[i]] = x[i];
  return p;
}

// The replay fit as a tuning problem: a log index is a "seed".
class ReplayEvaluator final : public tune::Evaluator {
 public:
  ReplayEvaluator(std::vector<const Log*> logs, std::vector<std::string> names,
                  std::vector<std::string> streams, sim::TwinParams fixed, sim::ModelCache* cache)
      : logs_(std::move(logs)),
        names_(std::move(names)),
        streams_(std::move(streams)),
        fixed_(std::move(fixed)),
        cache_(cache) {}
  [[nodiscard]] std::vector<std::string> param_names() const override { return names_; }
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> terms() const override {
    std::vector<std::pair<std::string, std::string>> t;
    for (const auto& s : streams_) t.emplace_back(s, "mean squared error of " + s);
    return t;
  }
  [[nodiscard]] std::map<std::string, double> default_settings() const override { return {}; }
  [[nodiscard]] tune::Score Evaluate(const tune::ProblemSpec& /*spec*/,
                                     const std::vector<double>& x,
                                     std::uint64_t seed) const override {
    const Log& log = *logs_.at(seed);
    SimOptions so;
    so.models = cache_;
    const Streams sim = Simulate(log.script, WithValues(fixed_, names_, x), so);
    tune::Score score;
    for (const auto& s : streams_) score.terms[s] = 0.0;
    for (const auto& s : FitStreams(log.script.protocol)) {
      if (!score.terms.count(s)) continue;
      const double e = Mse(log.script.recorded, StreamByName(log.streams, s), StreamByName(sim, s));
      score.terms[s] = e;
      if (!std::isfinite(e)) {
        score.failed = true;
        score.reason = "non-finite " + s;
      }
    }
    return score;
  }
  [[nodiscard]] sim::Gains ToGains(const std::vector<double>& x) const override {
    sim::Gains g;
    g.twin = WithValues(fixed_, names_, x);
    return g;
  }

 private:
  std::vector<const Log*> logs_;
  std::vector<std::string> names_, streams_;
  sim::TwinParams fixed_;
  sim::ModelCache* cache_;
};

// The residuals of every training log, weighted so that their sum of squares is the replay
// fit's objective (mean over logs of sum over streams of MSE / scale^2); `groups` gives each
// row's stream (an index into `streams`) and its segment (a run of recorded samples of one
// stream of one log).
struct ResidualRows {
  Eigen::VectorXd r;
  RowGroups groups;
};

ResidualRows Residuals(const std::vector<const Log*>& logs, const std::vector<std::string>& streams,
                       const std::map<std::string, double>& scale, const sim::TwinParams& p,
                       sim::ModelCache* cache) {
  std::vector<double> r;
  ResidualRows out;
  int segment = -1;
  const double L = static_cast<double>(logs.size());
  for (const Log* log : logs) {
    SimOptions so;
    so.models = cache;
    const Streams sim = Simulate(log->script, p, so);
    const long n = std::accumulate(log->script.recorded.begin(), log->script.recorded.end(), 0L);
    for (const auto& s : FitStreams(log->script.protocol)) {
      const auto k = std::find(streams.begin(), streams.end(), s);
      if (k == streams.end() || n == 0) continue;
      const double w = 1.0 / (scale.at(s) * std::sqrt(L * static_cast<double>(n)));
      bool in_segment = false;  // a new segment at each log's stream and after each gap
      const auto& a = StreamByName(log->streams, s);
      const auto& b = StreamByName(sim, s);
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (!log->script.recorded[i]) continue;
        if (!in_segment || !log->script.recorded[i - 1]) ++segment;
        in_segment = true;
        r.push_back(w * (a[i] - b[i]));
        out.groups.stream.push_back(static_cast<int>(k - streams.begin()));
        out.groups.segment.push_back(segment);
      }
    }
  }
  out.r = Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
  return out;
}

// d residual / d log(parameter) by central differences (step h in log space).
Eigen::MatrixXd Jacobian(const std::vector<const Log*>& logs,
                         const std::vector<std::string>& streams,
                         const std::map<std::string, double>& scale, const sim::TwinParams& at,
                         const std::vector<std::string>& names, int threads, sim::ModelCache* cache,
                         Eigen::Index rows) {
  constexpr double h = 0.02;
  Eigen::MatrixXd J(rows, static_cast<Eigen::Index>(names.size()));
  core::ParallelFor(static_cast<int>(names.size()), threads, [&](int j) {
    const auto name = names[static_cast<std::size_t>(j)];
    sim::TwinParams up = at, dn = at;
    up.values[name] *= std::exp(h);
    dn.values[name] *= std::exp(-h);
    const ResidualRows ru = Residuals(logs, streams, scale, up, cache);
    const ResidualRows rd = Residuals(logs, streams, scale, dn, cache);
    J.col(j) = (ru.r - rd.r) / (2.0 * h);
  });
  return J;
}

// Why a statistical parameter cannot be estimated from the training logs.
std::string MissingLog(const std::string& name) {
  return std::string("no training log carries it (") +
         (name.rfind("ft.", 0) == 0        ? "an ft_static log"
          : name.rfind("tactile.", 0) == 0 ? "a pad_press log, with tactile frames of loaded pads,"
                                           : "a gripper_free or gripper_block log") +
         " is needed)";
}

// The i-th point (i >= 1) of the Halton sequence in [0, 1), coordinate `dim` (base: its prime).
double Halton(int i, int dim) {
  static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  const int base = kPrimes[static_cast<std::size_t>(dim) % std::size(kPrimes)];
  double f = 1.0, r = 0.0;
  for (int n = i; n > 0; n /= base) {
    f /= base;
    r += f * (n % base);
  }
  return r;
}

struct Stat {
  double value = 0.0, rel_se = 1.0;
};

// White noise and random-walk drift of a residual, pooled over axes and recorded segments.
void NoiseAndDrift(const std::vector<std::vector<double>>& axes, const std::vector<int>& rec,
                   double dt, Stat* noise, Stat* drift) {
  constexpr std::size_t kLag = 200;
  double v1 = 0.0, vl = 0.0;
  long n1 = 0, nl = 0;
  for (const auto& r : axes) {
    for (std::size_t i = 0; i + 1 < r.size(); ++i) {
      if (rec[i] && rec[i + 1]) {
        v1 += (r[i + 1] - r[i]) * (r[i + 1] - r[i]);
        ++n1;
      }
      if (i + kLag < r.size() && rec[i] && rec[i + kLag]) {
        bool same = true;  // within one recorded segment
        for (std::size_t j = i; j <= i + kLag && same; j += 10) same = rec[j] != 0;
        if (same) {
          vl += (r[i + kLag] - r[i]) * (r[i + kLag] - r[i]);
          ++nl;
        }
      }
    }
  }
  if (n1 == 0) return;
  v1 /= static_cast<double>(n1);
  const double q2 = nl > 0 ? (vl / static_cast<double>(nl) - v1) / ((kLag - 1) * dt) : 0.0;
  noise->value = std::sqrt(std::max(0.0, (v1 - std::max(q2, 0.0) * dt) / 2.0));
  noise->rel_se = 1.0 / std::sqrt(static_cast<double>(n1));  // differences overlap: n1 / 2 free
  if (nl > 0) {
    vl /= static_cast<double>(nl);
    const double n_eff = std::max(1.0, static_cast<double>(nl) / kLag);
    const double se_q2 = std::sqrt(2.0 / n_eff) * vl / ((kLag - 1) * dt);
    drift->value = std::sqrt(std::max(q2, 0.0));
    drift->rel_se = q2 > 0.0 ? se_q2 / (2.0 * q2) : INFINITY;
  }
}

}  // namespace

void WriteLogs(const std::string& path, const std::vector<Log>& logs) {
  data::WriteHdf5Atomically(path, [&](data::H5File& file) {
    const data::H5Group root = file.Root();
    root.Attr("omniumi_protocol_log_version", static_cast<std::int64_t>(kLogVersion));
    const data::H5Group d = root.Create("data");
    for (std::size_t k = 0; k < logs.size(); ++k) {
      const Log& log = logs[k];
      const Script& s = log.script;
      const data::H5Group demo = d.Create("demo_" + std::to_string(k));
      demo.Attr("protocol", s.protocol);
      demo.Attr("num_samples", static_cast<std::int64_t>(s.size()));
      const data::H5Group in = demo.Create("inputs");
      WriteVec(in, "width_command", s.width_command);
      WriteVec(in, "block_z", s.block_z);
      WriteInts(in, "block_in", s.block_in);
      WriteInts(in, "recorded", s.recorded);
      std::vector<double> q;
      for (const auto& h : s.hand) q.insert(q.end(), {h.w(), h.x(), h.y(), h.z()});
      in.Write("hand_quat", data::H5Type::kF64, {static_cast<std::int64_t>(s.size()), 4}, q.data());
      const Streams& st = log.streams;
      const data::H5Group raw = demo.Create("raw");
      WriteVec(raw, "gripper_stamp", st.t);
      WriteVec(raw, "gripper_width", st.gripper_width);
      WriteVec(raw, "motor_velocity", st.motor_velocity);
      WriteVec(raw, "motor_current", st.motor_current);
      WriteVec(raw, "current_command", st.current_command);
      WriteVec(raw, "block_force", st.block_force);
      WriteVec(raw, "block_shear", st.block_shear);
      WriteVec(raw, "ft_stamp", st.t);
      std::vector<double> ft, pose;
      for (const auto& w : st.ft) ft.insert(ft.end(), w.data(), w.data() + 6);
      for (const auto& T : st.ft_pose) {
        const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> M = T.matrix();
        pose.insert(pose.end(), M.data(), M.data() + 16);
      }
      const auto n = static_cast<std::int64_t>(st.t.size());
      raw.Write("ft", data::H5Type::kF64, {n, 6}, ft.data());
      raw.Write("ft_pose", data::H5Type::kF64, {n, 4, 4}, pose.data());
      if (!st.tactile_t.empty()) {
        WriteVec(raw, "tactile_stamp", st.tactile_t);
        raw.Write("tactile_markers", data::H5Type::kF64,
                  {static_cast<std::int64_t>(st.tactile_t.size()), kTactileFrame},
                  st.tactile_markers.data());
      }
    }
  });
}

std::vector<Log> ReadLogs(const std::string& path) {
  const data::H5File file = data::H5File::OpenReadOnly(path);
  const data::H5Group root = file.Root();
  if (!root.Has("data")) throw UserError(path + ": no group 'data' (not a protocol log)");
  const data::H5Group d = root.Open("data");
  std::vector<Log> logs;
  std::vector<std::string> demos = d.Children();
  // demo_<i> in numeric order
  std::sort(demos.begin(), demos.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  for (const auto& name : demos) {
    const data::H5Group demo = d.Open(name);
    if (!demo.Has("inputs") || !demo.Has("raw"))
      throw UserError(path + ": " + name + ": needs inputs/ and raw/ (a protocol log, " +
                      "written by omniumi protocol or in its layout)");
    Log log;
    log.source = path + "#" + name;
    Script& s = log.script;
    s.protocol = demo.AttrString("protocol");
    CheckProtocol(s.protocol, path + ": " + name + ": protocol");
    const data::H5Group in = demo.Open("inputs");
    std::vector<std::int64_t> shape;
    const std::size_t n = in.Read("width_command", &shape).size();
    if (n == 0) throw UserError(path + ": " + name + ": empty log");
    s.width_command = ReadVec(path, in, "width_command", n);
    s.block_z = ReadVec(path, in, "block_z", n);
    for (double v : ReadVec(path, in, "block_in", n)) s.block_in.push_back(v != 0.0 ? 1 : 0);
    for (double v : ReadVec(path, in, "recorded", n)) s.recorded.push_back(v != 0.0 ? 1 : 0);
    const std::vector<double> q = ReadVec(path, in, "hand_quat", n, 4);
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Quaterniond h(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
      if (std::abs(h.norm() - 1.0) > 1e-3)
        throw UserError(path + ": " + name + "/inputs/hand_quat: row " + std::to_string(i) +
                        " is not a unit quaternion");
      s.hand.push_back(h.normalized());
    }
    const data::H5Group raw = demo.Open("raw");
    Streams& st = log.streams;
    st.t = ReadVec(path, raw, "gripper_stamp", n);
    st.gripper_width = ReadVec(path, raw, "gripper_width", n);
    st.motor_velocity = ReadVec(path, raw, "motor_velocity", n);
    st.motor_current = ReadVec(path, raw, "motor_current", n);
    st.current_command = ReadVec(path, raw, "current_command", n);
    st.block_force = ReadVec(path, raw, "block_force", n);
    st.block_shear = ReadVec(path, raw, "block_shear", n);
    const std::vector<double> ft = ReadVec(path, raw, "ft", n, 6);
    for (std::size_t i = 0; i < n; ++i) {
      core::Vector6d w;
      for (int a = 0; a < 6; ++a) w[a] = ft[6 * i + static_cast<std::size_t>(a)];
      st.ft.push_back(w);
    }
    // Tactile frames (optional: a log without them fits no tactile parameter).
    if (raw.Has("tactile_stamp")) {
      std::vector<std::int64_t> tshape;
      const std::size_t nt = raw.Read("tactile_stamp", &tshape).size();
      st.tactile_t = ReadVec(path, raw, "tactile_stamp", nt);
      st.tactile_markers = ReadVec(path, raw, "tactile_markers", nt, kTactileFrame);
    }
    logs.push_back(std::move(log));
  }
  if (logs.empty()) throw UserError(path + ": no demo_<i> group in data/");
  return logs;
}

const std::vector<std::string>& FitStreams(const std::string& protocol) {
  static const std::vector<std::string> free = {"gripper_width", "motor_velocity", "motor_current"};
  static const std::vector<std::string> block = {"gripper_width", "motor_current", "block_force",
                                                 "block_shear"};
  static const std::vector<std::string> none;
  if (protocol == "gripper_free") return free;
  if (protocol == "gripper_block") return block;
  return none;  // ft_static, pad_press: their parameters come from residual statistics
}

const std::vector<double>& StreamByName(const Streams& s, const std::string& name) {
  if (name == "gripper_width") return s.gripper_width;
  if (name == "motor_velocity") return s.motor_velocity;
  if (name == "motor_current") return s.motor_current;
  if (name == "block_force") return s.block_force;
  if (name == "block_shear") return s.block_shear;
  throw UserError("stream '" + name +
                  "': unknown (gripper_width, motor_velocity, motor_current, block_force, "
                  "block_shear)");
}

bool IsStatistical(const std::string& p) {
  return p.rfind("ft.", 0) == 0 || p.rfind("motor_current.", 0) == 0 || p.rfind("tactile.", 0) == 0;
}

namespace {

CalibSpec SpecFromNode(const YAML::Node& node, const std::string& where) {
  if (!node || node.IsNull()) throw UserError(where + ": empty calibration spec");
  sim::YamlNode root(node, where, "");
  CalibSpec spec;
  spec.source = where;
  const std::map<std::string, double> nominal = BenchNominal();
  const YAML::Node params = root.Get("params", true);
  if (!params.IsMap() || params.size() == 0)
    root.Fail("params", "expected a mapping of parameter names to {lo, hi, initial, log}");
  for (const auto& kv : params) {
    const std::string name = sim::Utf8Scalar(kv.first, where + ": params");
    const sim::TwinParamInfo& info = sim::TwinParam(name, where + ": params");
    if (!info.fittable)
      root.Fail("params." + name,
                "is not fitted by calibrate yet (no protocol separates it); set it in a gains "
                "file's twin: section");
    if (kv.second.IsNull() || (kv.second.IsMap() && kv.second.size() == 0)) {
      if (!IsStatistical(name))
        root.Fail("params." + name, "a replay-fitted parameter needs lo and hi");
      spec.params.push_back({name, 0.0, 0.0, nominal.at(name), false});
      continue;
    }
    sim::YamlNode p(kv.second, where, "params." + name);
    ParamSpec ps;
    ps.name = name;
    ps.initial = p.Number("initial", nominal.at(name), info.lo);
    if (!IsStatistical(name)) {
      ps.log = p.Bool("log", true);
      ps.lo = p.Number("lo", std::nullopt, info.lo);
      ps.hi = p.Number("hi", std::nullopt, info.lo);
      if (!(ps.lo < ps.hi)) p.Fail("lo", "must be below hi");
      // Levenberg-Marquardt steps in log(parameter) whatever NLopt's scale.
      if (!(ps.lo > 0.0)) p.Fail("lo", "must be > 0 (the fit steps in log(parameter))");
      if (ps.initial < ps.lo || ps.initial > ps.hi)
        p.Fail("initial",
               "the initial value " + std::to_string(ps.initial) + " is outside [lo, hi]");
    }
    p.Finish();
    spec.params.push_back(ps);
  }
  if (root.Has("streams")) {
    const YAML::Node streams = root.Get("streams", true);
    if (!streams.IsMap()) root.Fail("streams", "expected a mapping of stream names to scales");
    for (const auto& kv : streams) {
      const std::string name = sim::Utf8Scalar(kv.first, where + ": streams");
      (void)StreamByName(Streams{}, name);
      double x = 0.0;
      if (!kv.second.IsScalar() || !YAML::convert<double>::decode(kv.second, x) ||
          !std::isfinite(x) || !(x > 0.0))
        root.Fail("streams." + name, "expected a positive number (the stream's error scale)");
      spec.stream_scale[name] = x;
    }
  } else {
    spec.stream_scale = {{"gripper_width", 2e-5},
                         {"motor_velocity", 0.05},
                         {"motor_current", 0.01},
                         {"block_force", 0.02},
                         {"block_shear", 0.02}};
  }
  spec.algorithm = root.String("algorithm", "bobyqa");
  tune::CheckAlgorithm(spec.algorithm, where + ": algorithm");
  spec.budget = static_cast<int>(root.Number("budget", 150.0, 1.0, 100000.0));
  spec.identifiable_rel_se = root.Number("identifiable_rel_se", 0.01, 1e-9, 1.0);
  spec.refine_iterations = static_cast<int>(root.Number("refine_iterations", 10.0, 0.0, 1000.0));
  spec.starts = static_cast<int>(root.Number("starts", 1.0, 1.0, 100.0));
  spec.screen = static_cast<int>(root.Number("screen", 8.0 * spec.starts, 0.0, 100000.0));
  if (spec.starts > 1 && spec.screen < spec.starts - 1)
    root.Fail("screen", "must be at least starts - 1 (the points the extra starts come from)");
  spec.fit_check = root.Number("fit_check", 3.0, 1.0, 1e6);
  root.Finish();
  return spec;
}

}  // namespace

CalibSpec ParseCalibSpec(const std::string& yaml_text, const std::string& where) {
  return SpecFromNode(sim::ParseYamlText(yaml_text, where), where);
}

CalibSpec LoadCalibSpec(const std::string& path) {
  return SpecFromNode(sim::ParseYamlFile(path), path);
}

const char* StageName(Stage s) {
  switch (s) {
    case Stage::kNlopt:
      return "nlopt";
    case Stage::kScreen:
      return "screen";
    case Stage::kLevenbergMarquardt:
      return "levenberg_marquardt";
  }
  return "?";
}

double StreamError::ModelError(double rms) const {
  return std::sqrt(std::max(0.0, rms * rms - noise * noise));
}

double StreamRms(const Log& log, const Streams& sim, const std::string& stream,
                 const sim::TwinParams& params, const Streams* loaded_by) {
  if (stream == "ft_force") return std::sqrt(FtMse(log, sim, params, false));
  if (stream == "ft_torque") return std::sqrt(FtMse(log, sim, params, true));
  if (stream == "tactile_markers") {
    const auto& a = log.streams.tactile_markers;
    const auto& b = sim.tactile_markers;
    if (a.size() != b.size())
      throw UserError(log.source + ": " + std::to_string(log.streams.tactile_t.size()) +
                      " tactile frames, where the replay takes " +
                      std::to_string(sim.tactile_t.size()));
    const std::vector<double>* mask = loaded_by ? &loaded_by->tactile_markers : nullptr;
    if (mask && mask->size() != a.size()) mask = nullptr;
    constexpr auto kPad = static_cast<std::size_t>(sensors::kMarkerDims);
    double e2 = 0.0;
    long n = 0;
    for (std::size_t f = 0; f + kPad <= a.size(); f += kPad) {
      bool loaded = mask == nullptr;
      for (std::size_t i = f; i < f + kPad && !loaded; ++i) loaded = (*mask)[i] != 0.0;
      if (!loaded) continue;
      for (std::size_t i = f; i < f + kPad; ++i) e2 += (a[i] - b[i]) * (a[i] - b[i]);
      n += static_cast<long>(kPad);
    }
    return n == 0 ? 0.0 : std::sqrt(e2 / static_cast<double>(n));
  }
  return std::sqrt(
      Mse(log.script.recorded, StreamByName(log.streams, stream), StreamByName(sim, stream)));
}

CalibResult Calibrate(const CalibSpec& spec, const std::vector<Log>& train,
                      const std::vector<Log>& heldout, const CalibOptions& options) {
  CalibResult res;
  sim::ModelCache cache;
  const std::map<std::string, double> nominal = BenchNominal();
  std::vector<std::string> dyn;
  std::vector<const ParamSpec*> dyn_spec;
  for (const auto& p : spec.params)
    if (!IsStatistical(p.name)) {
      dyn.push_back(p.name);
      dyn_spec.push_back(&p);
    }
  std::vector<const Log*> fit_logs;
  std::vector<std::string> streams;
  for (const Log& l : train) {
    if (FitStreams(l.script.protocol).empty()) continue;
    fit_logs.push_back(&l);
    for (const auto& s : FitStreams(l.script.protocol))
      if (spec.stream_scale.count(s) &&
          std::find(streams.begin(), streams.end(), s) == streams.end())
        streams.push_back(s);
  }
  if (!dyn.empty() && fit_logs.empty())
    throw UserError("the spec fits " + dyn.front() +
                    " by replay, but no training log is of gripper_free or gripper_block");
  // The statistical parameters' logs, checked before the fit spends its budget.
  for (const auto& p : spec.params) {
    if (!IsStatistical(p.name)) continue;
    bool carried = false;
    for (const Log& l : train) {
      if (p.name.rfind("ft.", 0) == 0) carried = carried || l.script.protocol == "ft_static";
      if (p.name.rfind("motor_current.", 0) == 0)
        carried = carried || !FitStreams(l.script.protocol).empty();
      if (p.name.rfind("tactile.", 0) == 0) carried = carried || !l.streams.tactile_t.empty();
    }
    if (!carried) throw UserError(spec.source + ": params." + p.name + ": " + MissingLog(p.name));
  }

  // 1. The replay fit.
  sim::TwinParams fitted;
  Eigen::MatrixXd dyn_cov;  // the covariance of log(replayed parameter), in `dyn` order
  if (!dyn.empty()) {
    tune::ProblemSpec ps;
    ps.name = "calibrate";
    ps.evaluator = "replay";
    for (const ParamSpec* p : dyn_spec)
      ps.params.push_back({p->name, p->lo, p->hi, p->initial, p->log});
    for (const auto& s : streams)
      ps.weights[s] = 1.0 / (spec.stream_scale.at(s) * spec.stream_scale.at(s));
    for (std::size_t i = 0; i < fit_logs.size(); ++i) ps.train_seeds.push_back(i);
    ps.algorithm = spec.algorithm;
    ps.budget = options.budget > 0 ? options.budget : spec.budget;
    ps.failed_objective = 1e6;
    const ReplayEvaluator ev(fit_logs, dyn, streams, {}, &cache);
    tune::TuneOptions to;
    to.threads = options.threads;
    to.budget = ps.budget;
    to.progress = [&](int index, const tune::Evaluation& e, const tune::Evaluation& best) {
      Convergence c{index, Stage::kNlopt, e.objective, best.objective, e.x, -1};
      res.history.push_back(c);
      if (options.progress) options.progress(c);
    };
    if (ps.params.size() < 2 && ps.algorithm == "bobyqa") ps.algorithm = "neldermead";
    const tune::TuneResult tr = tune::Tune(ps, ev, to);
    res.algorithm = tr.algorithm;
    res.stop = tr.stop;
    res.objective_initial = tr.initial.objective;
    res.objective_best = tr.best.objective;
    fitted = WithValues({}, dyn, tr.best.x);

    // 2. Levenberg-Marquardt on the same objective (as a sum of squared residuals) from
    // NLopt's best: derivative-free search finds the basin, Gauss-Newton steps reach its floor.
    // With `starts` > 1 the objective is also screened on `screen` points spread over the bounds
    // (a Halton sequence in log space) and LM runs from the best starts - 1 of them too: a
    // protocol's logs can hold more than one basin (device 1 of docs/calibration.md), and the
    // lowest floor wins.
    std::vector<double> lo, hi;
    for (const ParamSpec* ps_ : dyn_spec) {
      lo.push_back(std::log(ps_->lo));
      hi.push_back(std::log(ps_->hi));
    }
    const std::size_t p = dyn.size();
    const auto to_params = [&](const Eigen::VectorXd& u) {
      sim::TwinParams t;
      for (std::size_t k = 0; k < p; ++k)
        t.values[dyn[k]] = std::exp(u[static_cast<Eigen::Index>(k)]);
      return t;
    };
    const auto to_x = [&](const Eigen::VectorXd& u) {
      std::vector<double> x;
      for (std::size_t k = 0; k < p; ++k) x.push_back(std::exp(u[static_cast<Eigen::Index>(k)]));
      return x;
    };
    int evaluation = static_cast<int>(res.history.size());
    const auto record = [&](Convergence c) {
      res.history.push_back(c);
      if (options.progress) options.progress(c);
    };
    struct Run {
      Eigen::VectorXd u;
      ResidualRows rows;
      double cost = 0.0;
      int iterations = 0;
    };
    const auto levenberg_marquardt = [&](const Eigen::VectorXd& u0, int start) {
      Run run{u0, Residuals(fit_logs, streams, spec.stream_scale, to_params(u0), &cache), 0.0, 0};
      run.cost = run.rows.r.squaredNorm();
      double lambda = 1e-3;
      for (int it = 0; it < spec.refine_iterations; ++it) {
        const Eigen::MatrixXd J = Jacobian(fit_logs, streams, spec.stream_scale, to_params(run.u),
                                           dyn, options.threads, &cache, run.rows.r.size());
        const Eigen::MatrixXd A = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * run.rows.r;
        bool accepted = false;
        double gain = 0.0;
        for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
          Eigen::MatrixXd M = A;
          M.diagonal() += lambda * A.diagonal().cwiseMax(1e-12);
          // r = logged - sim(u): r(u + d) ~ r + J d, so d = -(J'J + lambda D)^-1 J' r.
          Eigen::VectorXd un = run.u - M.ldlt().solve(g);
          for (std::size_t k = 0; k < p; ++k) {
            const auto kk = static_cast<Eigen::Index>(k);
            un[kk] = std::clamp(un[kk], lo[k], hi[k]);
          }
          const ResidualRows rn =
              Residuals(fit_logs, streams, spec.stream_scale, to_params(un), &cache);
          const double cn = rn.r.squaredNorm();
          record({evaluation++, Stage::kLevenbergMarquardt, cn, std::min(cn, run.cost), to_x(un),
                  start});
          if (std::isfinite(cn) && cn < run.cost) {
            gain = (run.cost - cn) / run.cost;
            run.u = un;
            run.rows = rn;
            run.cost = cn;
            lambda = std::max(lambda / 3.0, 1e-9);
            accepted = true;
          } else {
            lambda *= 4.0;
          }
        }
        ++run.iterations;
        if (!accepted || gain < 1e-6) break;
      }
      return run;
    };
    Eigen::VectorXd u(static_cast<Eigen::Index>(p));
    for (std::size_t k = 0; k < p; ++k)
      u[static_cast<Eigen::Index>(k)] = std::log(fitted.values.at(dyn[k]));
    std::vector<Eigen::VectorXd> starts = {u};
    if (spec.starts > 1) {
      std::vector<Eigen::VectorXd> screen(static_cast<std::size_t>(spec.screen));
      std::vector<double> cost(screen.size());
      for (std::size_t i = 0; i < screen.size(); ++i) {
        screen[i].resize(static_cast<Eigen::Index>(p));
        for (std::size_t k = 0; k < p; ++k)
          screen[i][static_cast<Eigen::Index>(k)] =
              lo[k] + (hi[k] - lo[k]) * Halton(static_cast<int>(i) + 1, static_cast<int>(k));
      }
      core::ParallelFor(static_cast<int>(screen.size()), options.threads, [&](int i) {
        const auto ii = static_cast<std::size_t>(i);
        cost[ii] = Residuals(fit_logs, streams, spec.stream_scale, to_params(screen[ii]), &cache)
                       .r.squaredNorm();
      });
      std::vector<std::size_t> order(screen.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return (std::isfinite(cost[a]) ? cost[a] : INFINITY) <
               (std::isfinite(cost[b]) ? cost[b] : INFINITY);
      });
      double best_screen = INFINITY;
      for (std::size_t i = 0; i < screen.size(); ++i) {
        best_screen = std::min(best_screen, cost[i]);
        record({evaluation++, Stage::kScreen, cost[i], best_screen, to_x(screen[i]), -1});
      }
      for (std::size_t i = 0;
           i < order.size() && starts.size() < static_cast<std::size_t>(spec.starts); ++i)
        if (std::isfinite(cost[order[i]])) starts.push_back(screen[order[i]]);
    }
    res.refine_iterations = 0;
    Run best;
    for (std::size_t k = 0; k < starts.size(); ++k) {
      Run run = levenberg_marquardt(starts[k], static_cast<int>(k));
      res.refine_iterations += run.iterations;
      res.start_costs.push_back(run.cost);
      if (k == 0 || run.cost < best.cost) {
        best = std::move(run);
        res.best_start = static_cast<int>(k);
      }
    }
    u = best.u;
    ResidualRows rows = best.rows;
    const double cost = best.cost;
    fitted = to_params(u);
    res.objective_best = std::min(res.objective_best, cost);
    if (res.refine_iterations > 0)
      res.stop +=
          ", then " + std::to_string(res.refine_iterations) + " Levenberg-Marquardt iterations" +
          (starts.size() > 1 ? " from " + std::to_string(starts.size()) + " starts (best: start " +
                                   std::to_string(res.best_start) + ")"
                             : std::string());

    // 3. Identifiability: the covariance of log(parameters) at the optimum, in the sandwich form
    // that counts each stream's residual correlation in time (calib/covariance.h).
    const Eigen::MatrixXd J = Jacobian(fit_logs, streams, spec.stream_scale, fitted, dyn,
                                       options.threads, &cache, rows.r.size());
    const Covariance sandwich =
        SandwichCovariance(J, rows.r, rows.groups, static_cast<int>(streams.size()));
    const Eigen::MatrixXd& cov = sandwich.cov;
    dyn_cov = cov;
    for (std::size_t k = 0; k < streams.size(); ++k)
      res.autocorrelation_time[streams[k]] = sandwich.tau[k];
    // The undamped Gauss-Newton step left at the optimum (r + J d = min): how far the estimates
    // would still move, against their standard errors.
    const Eigen::VectorXd step =
        -Eigen::JacobiSVD<Eigen::MatrixXd>(J, Eigen::ComputeThinU | Eigen::ComputeThinV)
             .solve(rows.r);
    res.dynamic = dyn;
    res.correlation.assign(p, std::vector<double>(p, 0.0));
    for (std::size_t i = 0; i < p; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      for (std::size_t j = 0; j < p; ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        res.correlation[i][j] = cov(ii, jj) / std::sqrt(cov(ii, ii) * cov(jj, jj));
      }
      ParamResult r;
      r.name = dyn[i];
      r.method = "replay fit";
      r.nominal = nominal.at(dyn[i]);
      r.initial = dyn_spec[i]->initial;
      r.estimate = fitted.values.at(dyn[i]);
      r.rel_se = std::sqrt(cov(ii, ii));
      r.gn_step = step[ii];
      for (std::size_t j = 0; j < p; ++j) {
        if (j == i || std::abs(res.correlation[i][j]) <= std::abs(r.max_corr)) continue;
        r.max_corr = res.correlation[i][j];
        r.corr_with = dyn[j];
      }
      r.identifiable = r.rel_se <= spec.identifiable_rel_se;
      res.params.push_back(r);
    }
  }

  // 4. Statistical parameters from the residuals of the fitted twin.
  const sim::SensorProfile profile = sim::LoadSensorProfile(sim::DefaultSensorProfilePath());
  std::map<std::string, Stat> stats;
  {
    double s2 = 0.0;
    long n = 0;
    for (const Log& l : train) {
      if (FitStreams(l.script.protocol).empty()) continue;
      for (std::size_t i = 0; i < l.streams.motor_current.size(); ++i) {
        const double e = l.streams.motor_current[i] - l.streams.current_command[i];
        s2 += e * e;
        ++n;
      }
    }
    if (n > 0) {
      const double q = profile.motor_current.quantization;
      stats["motor_current.noise_A"] = {
          std::sqrt(std::max(0.0, s2 / static_cast<double>(n) - q * q / 12.0)),
          1.0 / std::sqrt(2.0 * static_cast<double>(n))};
    }
  }
  {
    std::vector<std::vector<double>> force_res, torque_res;
    std::vector<int> rec;
    double sum[6] = {0, 0, 0, 0, 0, 0};
    long n = 0;
    for (const Log& l : train) {
      if (l.script.protocol != "ft_static") continue;
      SimOptions so;
      so.models = &cache;
      const Streams sim = Simulate(l.script, fitted, so);
      std::vector<std::vector<double>> r(6, std::vector<double>(l.script.size()));
      for (std::size_t i = 0; i < l.script.size(); ++i) {
        for (int a = 0; a < 6; ++a) {
          r[static_cast<std::size_t>(a)][i] = l.streams.ft[i][a] - sim.ft[i][a];
          if (l.script.recorded[i]) sum[a] += r[static_cast<std::size_t>(a)][i];
        }
        n += l.script.recorded[i];
      }
      // One long series per axis, a break (0) between logs.
      for (int a = 0; a < 3; ++a) {
        if (force_res.size() < 3) force_res.emplace_back();
        if (torque_res.size() < 3) torque_res.emplace_back();
        auto& f = force_res[static_cast<std::size_t>(a)];
        auto& t = torque_res[static_cast<std::size_t>(a)];
        f.insert(f.end(), r[static_cast<std::size_t>(a)].begin(),
                 r[static_cast<std::size_t>(a)].end());
        t.insert(t.end(), r[static_cast<std::size_t>(a) + 3].begin(),
                 r[static_cast<std::size_t>(a) + 3].end());
        f.push_back(0.0);
        t.push_back(0.0);
      }
      rec.insert(rec.end(), l.script.recorded.begin(), l.script.recorded.end());
      rec.push_back(0);
    }
    if (n > 0) {
      Stat nf, nt, df, dtq;
      NoiseAndDrift(force_res, rec, 0.001, &nf, &df);
      NoiseAndDrift(torque_res, rec, 0.001, &nt, &dtq);
      stats["ft.noise_force_N"] = nf;
      stats["ft.noise_torque_Nm"] = nt;
      stats["ft.drift_force_N_per_sqrt_s"] = df;
      stats["ft.drift_torque_Nm_per_sqrt_s"] = dtq;
      // The bias: the mean residual; its error against the device-to-device spread of the
      // profile (a bias near zero has no meaningful relative error).
      // Its standard error: the white noise averaged over n samples, and the drift's random
      // walk over the recording (the estimate's, else the profile's: a short log cannot tell).
      const double T = static_cast<double>(n) * 0.001;
      for (int a = 0; a < 6; ++a) {
        const double mean = sum[a] / static_cast<double>(n);
        const double sd = a < 3 ? nf.value : nt.value;
        const double q = std::max(a < 3 ? df.value : dtq.value,
                                  a < 3 ? profile.ft.drift_force : profile.ft.drift_torque);
        const double se = std::sqrt(sd * sd / static_cast<double>(n) + q * q * T / 3.0);
        const double spread = a < 3 ? profile.ft.bias_force : profile.ft.bias_torque;
        stats[sim::kFtBiasKeys[a]] = {mean, se / std::max(spread, 1e-12)};
      }
    }
  }
  {
    // The gel's modulus scales every marker offset by 1/E (the elastic model is linear and does
    // not act back on the contacts): the logged frames against the fitted twin's at the nominal
    // modulus give the scale a by least squares, E = E_nominal / a. The markers' noise comes from
    // the pads the replay leaves unloaded (its markers exactly at rest: what is logged there is
    // the noise alone), else from what the scale leaves.
    double lg_sim = 0.0, sim_sim = 0.0;
    std::vector<std::pair<const Log*, Streams>> sims;
    for (const Log& l : train) {
      if (l.streams.tactile_t.empty()) continue;
      SimOptions so;
      so.models = &cache;
      sims.emplace_back(&l, Simulate(l.script, fitted, so));
      const Streams& sim = sims.back().second;
      if (sim.tactile_markers.size() != l.streams.tactile_markers.size())
        throw UserError(l.source + ": " + std::to_string(l.streams.tactile_t.size()) +
                        " tactile frames, where the protocol's replay takes " +
                        std::to_string(sim.tactile_t.size()) + " (one every 1/rate_hz)");
      for (std::size_t i = 0; i < sim.tactile_markers.size(); ++i) {
        lg_sim += l.streams.tactile_markers[i] * sim.tactile_markers[i];
        sim_sim += sim.tactile_markers[i] * sim.tactile_markers[i];
      }
    }
    if (!sims.empty() && sim_sim > 0.0) {
      const double a = lg_sim / sim_sim;
      double e2 = 0.0, rest2 = 0.0;
      long n = 0, n_rest = 0;
      constexpr auto kPad = static_cast<std::size_t>(sensors::kMarkerDims);
      for (const auto& [l, sim] : sims)
        for (std::size_t f = 0; f < sim.tactile_markers.size(); f += kPad) {
          bool unloaded = true;
          for (std::size_t i = f; i < f + kPad; ++i)
            unloaded = unloaded && sim.tactile_markers[i] == 0.0;
          for (std::size_t i = f; i < f + kPad; ++i) {
            const double e = l->streams.tactile_markers[i] - a * sim.tactile_markers[i];
            e2 += e * e;
            ++n;
            if (unloaded) {
              rest2 += e * e;
              ++n_rest;
            }
          }
        }
      const double sd = std::sqrt(e2 / static_cast<double>(n));
      // Its error: the markers' noise, and the replayed parameters' own (a force the fitted
      // twin has 1 % off scales its marker fields by 1 %), propagated through d log a / d u by
      // central differences (the replay fit's step).
      double var_replay = 0.0;
      if (a > 0.0 && dyn_cov.size() > 0) {
        constexpr double h = 0.02;
        const auto scale_at = [&](const sim::TwinParams& at) {
          double ls = 0.0, ss = 0.0;
          for (const auto& [l, sim0] : sims) {
            SimOptions so;
            so.models = &cache;
            const Streams sim = Simulate(l->script, at, so);
            for (std::size_t i = 0; i < sim.tactile_markers.size(); ++i) {
              ls += l->streams.tactile_markers[i] * sim.tactile_markers[i];
              ss += sim.tactile_markers[i] * sim.tactile_markers[i];
            }
          }
          return ss > 0.0 && ls > 0.0 ? std::log(ls / ss) : NAN;
        };
        Eigen::VectorXd g(static_cast<Eigen::Index>(dyn.size()));
        core::ParallelFor(static_cast<int>(dyn.size()), options.threads, [&](int j) {
          sim::TwinParams up = fitted, dn = fitted;
          up.values[dyn[static_cast<std::size_t>(j)]] *= std::exp(h);
          dn.values[dyn[static_cast<std::size_t>(j)]] *= std::exp(-h);
          g[j] = (scale_at(up) - scale_at(dn)) / (2.0 * h);
        });
        var_replay = g.allFinite() ? g.dot(dyn_cov * g) : INFINITY;
      }
      if (a > 0.0) {
        const double se_noise = sd / std::sqrt(sim_sim) / a;
        stats["tactile.youngs_modulus_Pa"] = {nominal.at("tactile.youngs_modulus_Pa") / a,
                                              std::sqrt(se_noise * se_noise + var_replay)};
      }
      if (n_rest > 0)
        stats["tactile.marker_noise_m"] = {std::sqrt(rest2 / static_cast<double>(n_rest)),
                                           1.0 / std::sqrt(2.0 * static_cast<double>(n_rest))};
      else
        stats["tactile.marker_noise_m"] = {sd, 1.0 / std::sqrt(2.0 * static_cast<double>(n))};
    }
  }
  for (const auto& p : spec.params) {
    if (!IsStatistical(p.name)) continue;
    const auto it = stats.find(p.name);
    if (it == stats.end())
      throw UserError(spec.source + ": params." + p.name + ": " + MissingLog(p.name));
    ParamResult r;
    r.name = p.name;
    r.method = p.name == "tactile.youngs_modulus_Pa" ? "replay scale" : "residual statistics";
    r.nominal = nominal.at(p.name);
    r.initial = p.initial;
    r.estimate = it->second.value;
    r.rel_se = it->second.rel_se;
    r.identifiable = r.rel_se <= spec.identifiable_rel_se;
    fitted.values[p.name] = r.estimate;
    res.params.push_back(r);
  }
  res.fitted = fitted;

  // 5. Stream errors, nominal against fitted twin, on the training and the held-out logs.
  std::vector<std::string> all = streams;
  bool any_ft = false;
  for (const auto* set : {&train, &heldout})
    for (const Log& l : *set) any_ft = any_ft || l.script.protocol == "ft_static";
  if (any_ft) {
    all.push_back("ft_force");
    all.push_back("ft_torque");
  }
  bool any_tactile = false;
  for (const auto* set : {&train, &heldout})
    for (const Log& l : *set) any_tactile = any_tactile || !l.streams.tactile_t.empty();
  if (any_tactile) all.push_back("tactile_markers");
  std::map<std::string, StreamError> errs;
  for (const auto& s : all) errs[s].stream = s;
  const auto accumulate = [&](const std::vector<Log>& logs, bool held) {
    std::map<std::string, double> before, after;
    std::map<std::string, int> count;
    for (const Log& l : logs) {
      SimOptions so;
      so.models = &cache;
      const Streams nom = Simulate(l.script, {}, so);
      const Streams fit = Simulate(l.script, fitted, so);
      std::vector<std::string> ss = FitStreams(l.script.protocol);
      if (l.script.protocol == "ft_static") ss = {"ft_force", "ft_torque"};
      if (!l.streams.tactile_t.empty()) ss.push_back("tactile_markers");
      for (const auto& s : ss) {
        if (!errs.count(s)) continue;
        // Tactile: over the pads the nominal replay loads (both twins on the same frames).
        const double b = StreamRms(l, nom, s, {}, &nom), a = StreamRms(l, fit, s, fitted, &nom);
        before[s] += b * b;
        after[s] += a * a;
        ++count[s];
      }
    }
    for (auto& [s, e] : errs) {
      const int c = count[s];
      if (c == 0) continue;
      const double b = std::sqrt(before[s] / c), a = std::sqrt(after[s] / c);
      if (held) {
        e.logs_heldout = c;
        e.heldout_before = b;
        e.heldout_after = a;
      } else {
        e.logs_train = c;
        e.train_before = b;
        e.train_after = a;
      }
    }
  };
  accumulate(train, false);
  accumulate(heldout, true);
  // Each stream's noise floor: the fitted sensor noise (else the profile's), the load cell's.
  const auto fitted_or = [&](const char* k, double fallback) {
    const double* v = Value(fitted, k);
    return v ? *v : fallback;
  };
  const double q = profile.motor_current.quantization;
  const double current_noise = fitted_or("motor_current.noise_A", profile.motor_current.noise);
  for (auto& [s, e] : errs) {
    if (s == "motor_current") e.noise = std::sqrt(current_noise * current_noise + q * q / 12.0);
    if (s == "block_force" || s == "block_shear") e.noise = kLoadCellNoiseN;
    if (s == "ft_force") e.noise = fitted_or("ft.noise_force_N", profile.ft.noise_force);
    if (s == "ft_torque") e.noise = fitted_or("ft.noise_torque_Nm", profile.ft.noise_torque);
    if (s == "tactile_markers")
      e.noise = fitted_or("tactile.marker_noise_m", profile.tactile.marker_noise);
  }
  for (const auto& s : all) res.streams.push_back(errs[s]);

  // 6. The self-check on the replay fit's training streams (none without a replay fit).
  for (const auto& s : dyn.empty() ? std::vector<std::string>{} : streams) {
    const StreamError& e = errs[s];
    if (e.logs_train == 0) continue;
    res.fit_check.push_back({s, e.train_after, spec.stream_scale.at(s)});
    if (!(res.fit_check.back().ratio() <= spec.fit_check)) res.fit_ok = false;
  }
  // The gel's modulus is a scale on the replay's loads: it inherits a failed fit's force error.
  if (!res.fit_ok)
    for (auto& r : res.params)
      if (!IsStatistical(r.name) || r.method == "replay scale") r.identifiable = false;
  return res;
}

}  // namespace omniumi::calib
