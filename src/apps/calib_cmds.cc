#include "apps/calib_cmds.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "calib/calibrate.h"
#include "calib/protocol.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "core/status.h"
#include "sim/gains.h"
#include "sim/sensor_models.h"

namespace omniumi::app {

namespace fs = std::filesystem;
using core::UserError;

namespace {

struct ProtocolArgs {
  std::string name, out, device, device_out;
  int repeats = 1;
  std::uint64_t seed = 0, device_seed = 0, random_device = 0;
  double range = 0.3;
  bool has_random_device = false;
};

struct CalibrateArgs {
  std::vector<std::string> logs, heldout;
  std::string params, out;
  int budget = 0, threads = 0;
  bool no_plot = false;
};

std::string Num(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

int CmdProtocol(const ProtocolArgs& a) {
  calib::CheckProtocol(a.name, "--name");
  RequireParentDirectory("--out", a.out);
  if (a.has_random_device && !a.device.empty())
    throw UserError("--random-device draws the device: drop --device");
  if (a.has_random_device && a.device_out.empty())
    throw UserError("--random-device needs --device-out FILE (where the drawn device is kept)");
  if (!a.device_out.empty()) RequireParentDirectory("--device-out", a.device_out);
  sim::TwinParams device;
  if (!a.device.empty()) device = sim::LoadGains(a.device).twin;
  if (a.has_random_device) device = calib::RandomDevice(a.random_device, a.range);
  std::vector<calib::Log> logs;
  sim::ModelCache cache;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < a.repeats; ++r) {
    calib::Log log;
    const std::uint64_t seed = a.seed + static_cast<std::uint64_t>(r);
    log.script = calib::MakeScript(a.name, seed);
    calib::SimOptions so;
    so.noise = true;
    so.device_seed = a.device_seed + static_cast<std::uint64_t>(r);
    so.models = &cache;
    log.streams = calib::Simulate(log.script, device, so);
    log.source = a.out + "#demo_" + std::to_string(r);
    std::fprintf(stderr, "protocol: %s %d/%d (script seed %llu): %zu samples  [%.1f s]\n",
                 a.name.c_str(), r + 1, a.repeats, static_cast<unsigned long long>(seed),
                 log.script.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    logs.push_back(std::move(log));
  }
  if (!a.device_out.empty()) {
    sim::Gains g;
    g.twin = device;
    WriteFileAtomically(
        "--device-out", a.device_out,
        sim::GainsToYaml(g,
                         "the simulated device the protocol logs come from\n"
                         "(omniumi protocol --random-device " +
                             std::to_string(a.random_device) + " --range " + Num(a.range) + ")"));
  }
  calib::WriteLogs(a.out, logs);
  std::printf("%s: %d run(s) of %s, %.1f s of device time each%s\n", a.out.c_str(), a.repeats,
              a.name.c_str(), static_cast<double>(logs.front().script.size()) * 1e-3,
              a.device_out.empty() ? "" : (", device in " + a.device_out).c_str());
  return 0;
}

std::vector<calib::Log> ReadAll(const std::vector<std::string>& files) {
  std::vector<calib::Log> out;
  for (const auto& f : files) {
    auto logs = calib::ReadLogs(f);
    for (auto& l : logs) out.push_back(std::move(l));
  }
  return out;
}

nlohmann::json ParamJson(const calib::ParamResult& p) {
  return {{"name", p.name},
          {"method", p.method},
          {"nominal", p.nominal},
          {"initial", p.initial},
          {"estimate", p.estimate},
          {"rel_se", std::isfinite(p.rel_se) ? nlohmann::json(p.rel_se) : nlohmann::json()},
          {"gauss_newton_step", p.gn_step},
          {"max_corr", p.max_corr},
          {"corr_with", p.corr_with},
          {"identifiable", p.identifiable}};
}

// A pad_press log's plot input: one row per tactile frame, each pad's marker-field norm ||dm||
// (m), logged, nominal twin, fitted twin.
std::string TactileCsv(const calib::Log& log, const calib::Streams& nom,
                       const calib::Streams& fit) {
  std::ostringstream o;
  o.precision(9);
  o << "t,recorded";
  for (const char* pad : {"left", "right"})
    for (const char* w : {"logged", "nominal", "fitted"}) o << ",tactile_" << pad << "_norm_" << w;
  o << "\n";
  constexpr auto kPad = static_cast<std::size_t>(sensors::kMarkerDims);
  const auto norm = [&](const std::vector<double>& m, std::size_t frame, std::size_t pad) {
    double s2 = 0.0;
    const std::size_t at = (2 * frame + pad) * kPad;
    for (std::size_t i = at; i < at + kPad && i < m.size(); ++i) s2 += m[i] * m[i];
    return std::sqrt(s2);
  };
  for (std::size_t f = 0; f < log.streams.tactile_t.size(); ++f) {
    o << log.streams.tactile_t[f] << ",1";
    for (std::size_t pad = 0; pad < 2; ++pad)
      o << "," << norm(log.streams.tactile_markers, f, pad) << ","
        << norm(nom.tactile_markers, f, pad) << "," << norm(fit.tactile_markers, f, pad);
    o << "\n";
  }
  return o.str();
}

// t, logged, nominal twin, fitted twin for every stream of one log (the plots' input).
std::string StreamsCsv(const calib::Log& log, const calib::Streams& nom, const calib::Streams& fit,
                       const sim::TwinParams& fitted) {
  std::vector<std::string> names = calib::FitStreams(log.script.protocol);
  if (names.empty() && !log.streams.tactile_t.empty()) return TactileCsv(log, nom, fit);
  std::ostringstream o;
  o.precision(9);
  o << "t,recorded";
  if (log.script.protocol == "ft_static") {
    for (const char* ax : {"fx", "fy", "fz", "tx", "ty", "tz"})
      o << ",ft_" << ax << "_logged,ft_" << ax << "_nominal,ft_" << ax << "_fitted";
  }
  for (const auto& s : names) o << "," << s << "_logged," << s << "_nominal," << s << "_fitted";
  o << "\n";
  for (std::size_t i = 0; i < log.script.size(); ++i) {
    o << log.streams.t[i] << "," << log.script.recorded[i];
    if (log.script.protocol == "ft_static") {
      for (int a = 0; a < 6; ++a) {
        const auto it = fitted.values.find(sim::kFtBiasKeys[a]);
        const double b = it == fitted.values.end() ? 0.0 : it->second;
        o << "," << log.streams.ft[i][a] << "," << nom.ft[i][a] << "," << fit.ft[i][a] + b;
      }
    }
    for (const auto& s : names)
      o << "," << calib::StreamByName(log.streams, s)[i] << "," << calib::StreamByName(nom, s)[i]
        << "," << calib::StreamByName(fit, s)[i];
    o << "\n";
  }
  return o.str();
}

int CmdCalibrate(const CalibrateArgs& a) {
  if (a.logs.empty()) throw UserError("--logs FILE.hdf5 is required (omniumi protocol writes one)");
  if (a.params.empty()) throw UserError("--params SPEC.yaml is required (see docs/calibration.md)");
  if (a.out.empty()) throw UserError("--out DIR is required");
  const calib::CalibSpec spec = calib::LoadCalibSpec(a.params);
  const std::vector<calib::Log> train = ReadAll(a.logs);
  const std::vector<calib::Log> heldout = ReadAll(a.heldout);
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out)) throw UserError("--out: cannot create directory " + a.out);

  calib::CalibOptions opt;
  opt.threads = core::DefaultThreads(a.threads);
  opt.budget = a.budget;
  const int budget = a.budget > 0 ? a.budget : spec.budget;
  const auto wall0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  std::fprintf(
      stderr,
      "calibrate: %zu parameters, %zu training and %zu held-out logs, %s, budget %d, %d threads\n",
      spec.params.size(), train.size(), heldout.size(), spec.algorithm.c_str(), budget,
      opt.threads);
  int refine_steps = 0, screened = 0;
  opt.progress = [&](const calib::Convergence& c) {
    if (c.stage == calib::Stage::kLevenbergMarquardt)
      std::fprintf(stderr,
                   "calibrate: Levenberg-Marquardt start %d/%d step %d: objective %.6g (best "
                   "%.6g)  [%.0f s]\n",
                   c.start + 1, spec.starts, ++refine_steps, c.objective, c.best, elapsed());
    else if (c.stage == calib::Stage::kScreen)
      std::fprintf(stderr, "calibrate: screen %d/%d objective %.6g (best %.6g)  [%.0f s]\n",
                   ++screened, spec.screen, c.objective, c.best, elapsed());
    else
      std::fprintf(stderr, "calibrate: %3d/%d objective %.6g (best %.6g)  [%.0f s]\n",
                   c.evaluation + 1, budget, c.objective, c.best, elapsed());
  };
  const calib::CalibResult r = calib::Calibrate(spec, train, heldout, opt);
  const double wall = elapsed();

  // Every output is made before the first is written.
  nlohmann::json j;
  j["spec"] = spec.source;
  j["logs"] = a.logs;
  j["heldout_logs"] = a.heldout;
  j["algorithm"] = r.algorithm;
  j["stop"] = r.stop;
  j["evaluations"] = r.history.size();
  j["objective_initial"] = r.objective_initial;
  j["objective_best"] = r.objective_best;
  j["identifiable_rel_se"] = spec.identifiable_rel_se;
  j["starts"] = {
      {"count", r.start_costs.size()}, {"final_objective", r.start_costs}, {"best", r.best_start}};
  j["fit_check"] = {
      {"passed", r.fit_ok}, {"limit", spec.fit_check}, {"streams", nlohmann::json::array()}};
  for (const auto& c : r.fit_check)
    j["fit_check"]["streams"].push_back(
        {{"stream", c.stream}, {"train_rms", c.rms}, {"scale", c.scale}, {"ratio", c.ratio()}});
  j["params"] = nlohmann::json::array();
  for (const auto& p : r.params) j["params"].push_back(ParamJson(p));
  j["correlation"] = {{"params", r.dynamic}, {"matrix", r.correlation}};
  j["streams"] = nlohmann::json::array();
  const auto ratio = [](double num, double den) {
    return den > 0.0 ? nlohmann::json(num / den) : nlohmann::json();
  };
  for (const auto& s : r.streams) {
    const auto tau = r.autocorrelation_time.find(s.stream);
    j["streams"].push_back(
        {{"stream", s.stream},
         {"logs_train", s.logs_train},
         {"logs_heldout", s.logs_heldout},
         {"noise", s.noise},
         {"train_rms_nominal", s.train_before},
         {"train_rms_fitted", s.train_after},
         {"heldout_rms_nominal", s.heldout_before},
         {"heldout_rms_fitted", s.heldout_after},
         {"heldout_model_error_nominal", s.ModelError(s.heldout_before)},
         {"heldout_model_error_fitted", s.ModelError(s.heldout_after)},
         {"heldout_model_error_reduction",
          ratio(s.ModelError(s.heldout_before), s.ModelError(s.heldout_after))},
         {"train_autocorrelation_samples",
          tau != r.autocorrelation_time.end() ? nlohmann::json(tau->second) : nlohmann::json()}});
  }
  j["wall_seconds"] = wall;
  j["threads"] = opt.threads;
  const std::string summary =
      j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";

  std::ostringstream csv;
  csv.precision(10);
  csv << "evaluation,stage,start,objective,best";
  for (const auto& n : r.dynamic) csv << "," << n;
  csv << "\n";
  for (const auto& c : r.history) {
    csv << c.evaluation << "," << calib::StageName(c.stage) << "," << c.start << "," << c.objective
        << "," << c.best;
    for (double x : c.x) csv << "," << x;
    csv << "\n";
  }
  sim::Gains g;
  g.twin = r.fitted;
  const std::string fitted = sim::GainsToYaml(
      g, "omniumi calibrate --params " + a.params + " (" + std::to_string(train.size()) +
             " training logs)\nload with: omniumi run/bench/record --gains FILE");
  // One log per protocol for the plots: the first held-out one, else the first training one.
  std::map<std::string, std::string> stream_csvs;
  for (const auto* set : {&heldout, &train}) {
    for (const auto& l : *set) {
      if (stream_csvs.count(l.script.protocol)) continue;
      calib::SimOptions so;
      const calib::Streams nom = calib::Simulate(l.script, {}, so);
      const calib::Streams fit = calib::Simulate(l.script, r.fitted, so);
      stream_csvs[l.script.protocol] = StreamsCsv(l, nom, fit, r.fitted);
    }
  }
  const fs::path dir(a.out);
  WriteFileAtomically("--out", dir / "fitted.yaml", fitted);
  WriteFileAtomically("--out", dir / "convergence.csv", csv.str());
  for (const auto& [p, text] : stream_csvs)
    WriteFileAtomically("--out", dir / ("streams_" + p + ".csv"), text);
  WriteFileAtomically("--out", dir / "summary.json", summary);

  std::printf("calibrate: %zu evaluations, %s, objective %.6g -> %.6g, %.0f s wall\n",
              r.history.size(), r.stop.c_str(), r.objective_initial, r.objective_best, wall);
  std::printf("  %-30s %12s %12s %9s %9s  %s\n", "parameter", "nominal", "estimate", "rel. SE",
              "GN step", "identifiable");
  for (const auto& p : r.params) {
    std::string note = p.identifiable ? "yes" : "no";
    if (!p.corr_with.empty() && std::abs(p.max_corr) > 0.9)
      note += " (corr " + Num(p.max_corr) + " with " + p.corr_with + ")";
    std::printf("  %-30s %12.5g %12.5g %8.2g%% %8.2g%%  %s\n", p.name.c_str(), p.nominal,
                p.estimate, 100.0 * p.rel_se, 100.0 * p.gn_step, note.c_str());
  }
  std::printf("  %-15s %11s %11s %11s %11s %11s  %s\n", "stream RMS", "noise", "train nom.",
              "train fit.", "held nom.", "held fit.", "held-out model error: nominal -> fitted");
  for (const auto& s : r.streams) {
    const double b = s.ModelError(s.heldout_before), f = s.ModelError(s.heldout_after);
    std::printf("  %-15s %11.4g %11.4g %11.4g %11.4g %11.4g  ", s.stream.c_str(), s.noise,
                s.train_before, s.train_after, s.heldout_before, s.heldout_after);
    if (s.logs_heldout == 0)
      std::printf("(no held-out log)\n");
    else
      std::printf("%.4g -> %.4g (%s)\n", b, f,
                  f > 0.0 ? (Num(b / f) + "x").c_str() : "at the noise floor");
  }
  if (!r.fit_ok) {
    std::string worst;
    double ratio_max = 0.0;
    for (const auto& c : r.fit_check)
      if (c.ratio() > ratio_max) {
        ratio_max = c.ratio();
        worst = c.stream;
      }
    std::printf(
        "calibrate: FIT CHECK FAILED: the fitted twin leaves %s at %sx its scale on the training "
        "logs (limit %sx): a local minimum, or a model that cannot explain these logs. No "
        "replay-fitted estimate is called identifiable; try more starts (spec 'starts:') or "
        "check the logs\n",
        worst.c_str(), Num(ratio_max).c_str(), Num(spec.fit_check).c_str());
  }
  int plot_rc = 0;
  if (!a.no_plot) plot_rc = RunPlotScript("plot_calibration.py", a.out);
  std::printf("results: %s/fitted.yaml, summary.json, convergence.csv, streams_*.csv%s\n",
              a.out.c_str(), a.no_plot || plot_rc != 0 ? "" : ", convergence.png, streams_*.png");
  return plot_rc == 0 && r.fit_ok ? 0 : 1;
}

}  // namespace

void RegisterCalibCommands(CLI::App* app, Commands* commands) {
  auto pa = std::make_shared<ProtocolArgs>();
  auto* protocol =
      app->add_subcommand("protocol",
                          "Run an excitation protocol (gripper_free, gripper_block, pad_press, "
                          "ft_static) on a simulated device and write its log for 'calibrate' "
                          "(docs/calibration.md)");
  protocol->add_option("--name", pa->name, "gripper_free | gripper_block | pad_press | ft_static")
      ->required();
  protocol->add_option("--out", pa->out, "Output log .hdf5 (written whole at the end)")->required();
  protocol->add_option("--repeats", pa->repeats, "Runs, each with its own script and noise")
      ->default_val(1)
      ->check(CLI::Range(1, 1000));
  protocol->add_option("--seed", pa->seed, "Seed of the first run's script (then +1 each)")
      ->default_val(0);
  protocol->add_option("--device", pa->device,
                       "The device's parameters: a gains file with a twin: section (default: the "
                       "nominal twin)");
  auto* rd = protocol->add_option("--random-device", pa->random_device,
                                  "Draw the device: every parameter of the twin times "
                                  "U(1 - range, 1 + range), the F/T bias from the profile");
  protocol->add_option("--range", pa->range, "Relative range of --random-device")
      ->default_val(0.3)
      ->check(CLI::Range(0.0, 0.9));
  protocol->add_option("--device-out", pa->device_out,
                       "Write the device's parameters here (a gains file; keep it from calibrate)");
  protocol
      ->add_option("--device-seed", pa->device_seed,
                   "Seed of the device's sensor noise (and its F/T bias unless set); +1 per run")
      ->default_val(0);
  commands->emplace_back(protocol, [pa, rd] {
    pa->has_random_device = rd->count() > 0;
    return CmdProtocol(*pa);
  });

  auto ca = std::make_shared<CalibrateArgs>();
  auto* cal = app->add_subcommand(
      "calibrate",
      "Fit the twin's gripper, pad, F/T, current and tactile parameters to a device's protocol "
      "logs (NLopt replay fit, residual statistics): fitted.yaml for --gains and tune --device, "
      "summary.json, plots. Exit 1 when the fit's self-check fails (a training stream left "
      "above fit_check x its scale: no replayed estimate is then called identifiable)");
  cal->add_option("--logs", ca->logs, "Training logs .hdf5 (repeatable; omniumi protocol)")
      ->required();
  cal->add_option("--heldout", ca->heldout, "Held-out logs .hdf5 (repeatable): errors only");
  cal->add_option("--params", ca->params,
                  "Calibration spec YAML: the parameters to fit, their bounds, the stream scales "
                  "(benchmarks/calibrate/*.yaml)")
      ->required();
  cal->add_option("--out", ca->out, "Results directory")->required();
  cal->add_option("--budget", ca->budget, "Replay-fit evaluations (default: the spec's)")
      ->check(CLI::Range(1, 100000));
  cal->add_option("--threads", ca->threads, "Logs replayed in parallel (default: one per core)")
      ->check(CLI::Range(1, 1024));
  cal->add_flag("--no-plot", ca->no_plot, "Skip the PNG plots (no matplotlib needed)");
  commands->emplace_back(cal, [ca] { return CmdCalibrate(*ca); });
}

}  // namespace omniumi::app
