#include "apps/tune_cmds.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "core/parallel.h"
#include "core/status.h"
#include "sim/gains.h"
#include "sim/scene.h"
#include "tune/problem.h"
#include "tune/tuner.h"

namespace omniumi::app {

namespace fs = std::filesystem;
using core::UserError;
using nlohmann::json;

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

json Terms(const tune::Evaluation& e) {
  json t = json::object();
  for (const auto& [k, v] : e.terms) t[k] = std::isfinite(v) ? json(v) : json(nullptr);
  return t;
}

json EvalJson(const tune::ProblemSpec& spec, const tune::Evaluation& e) {
  json x = json::object();
  for (std::size_t i = 0; i < spec.params.size(); ++i) x[spec.params[i].name] = e.x[i];
  return {{"params", x},        {"objective", e.objective},       {"terms", Terms(e)},
          {"failed", e.failed}, {"failed_seeds", e.failed_seeds}, {"reason", e.reason}};
}

int ListProblems() {
  std::printf("problems (--problem NAME: benchmarks/tune/NAME.yaml, or a .yaml file):\n");
  for (const auto& name : tune::ListProblems()) {
    const tune::ProblemSpec s = tune::LoadProblem(name);
    std::printf("  %-22s %s\n", name.c_str(), s.description.c_str());
    std::printf("      evaluator %s, %s, budget %d, %zu training + %zu held-out seeds\n",
                s.evaluator.c_str(), s.algorithm.c_str(), s.budget, s.train_seeds.size(),
                s.heldout_seeds.size());
    for (const auto& p : s.params)
      std::printf("      %-16s [%g, %g]%s, initial %g\n", p.name.c_str(), p.lo, p.hi,
                  p.log ? " log" : "", p.initial);
  }
  std::printf("evaluators (the 'evaluator:' of a problem file) and their objective terms:\n");
  for (const auto& e : tune::ListEvaluators()) {
    std::printf("  %-22s %s\n", e.name.c_str(), e.doc.c_str());
    const auto ev = tune::MakeEvaluator(e.name);
    for (const auto& [t, doc] : ev->terms())
      std::printf("      %-16s %s\n", t.c_str(), doc.c_str());
    for (const auto& [k, v] : ev->default_settings())
      std::printf("      setting %-8s %g\n", k.c_str(), v);
  }
  std::printf("algorithms (--algorithm):");
  for (const auto& a : tune::Algorithms()) std::printf(" %s", a.c_str());
  std::printf("\n");
  return 0;
}

}  // namespace

int CmdTune(const TuneArgs& a) {
  if (a.list) return ListProblems();
  if (a.problem.empty()) throw UserError("--problem is required (see 'omniumi tune --list')");
  if (a.out.empty()) throw UserError("--out DIR is required");
  const tune::ProblemSpec spec = tune::LoadProblem(a.problem);
  const auto ev = tune::MakeEvaluator(spec.evaluator);
  if (!a.device.empty()) {
    const sim::Gains device = sim::LoadGains(a.device);
    if (device.twin.empty())
      throw UserError("--device " + a.device +
                      ": no twin: section (a fitted device: fitted.yaml of 'omniumi calibrate')");
    ev->set_device(device.twin);
  }
  if (!a.algorithm.empty()) tune::CheckAlgorithm(a.algorithm, "--algorithm");
  tune::TuneOptions opt;
  opt.algorithm = a.algorithm;
  opt.budget = a.budget;
  opt.seed = a.seed;
  opt.threads = core::DefaultThreads(a.threads);
  const int budget = a.budget > 0 ? a.budget : spec.budget;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out)) throw UserError("--out: cannot create directory " + a.out);

  const auto wall0 = std::chrono::steady_clock::now();
  std::fprintf(stderr, "tune: %s (%s)%s%s, %s, budget %d, %zu training seeds on %d threads\n",
               spec.name.c_str(), spec.evaluator.c_str(), a.device.empty() ? "" : " for device ",
               a.device.c_str(), (a.algorithm.empty() ? spec.algorithm : a.algorithm).c_str(),
               budget, spec.train_seeds.size(), opt.threads);
  opt.progress = [&](int i, const tune::Evaluation& e, const tune::Evaluation& best) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::string x;
    for (std::size_t k = 0; k < spec.params.size(); ++k)
      x += " " + spec.params[k].name + "=" + Num(e.x[k]);
    std::fprintf(stderr, "tune: %3d/%d objective %.5g%s (best %.5g)%s  [%.0f s]\n", i + 1, budget,
                 e.objective, e.failed ? " FAILED" : "", best.objective, x.c_str(), s);
    if (e.failed) std::fprintf(stderr, "tune:        failed: %s\n", e.reason.c_str());
  };
  const tune::TuneResult r = tune::Tune(spec, *ev, opt);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // convergence.csv: one row per evaluation; only what the evaluations computed (no timing),
  // so that two runs with the same seed write the same file.
  std::vector<std::string> term_names;
  for (const auto& [t, doc] : ev->terms()) term_names.push_back(t);
  std::ostringstream csv;
  csv << "evaluation";
  for (const auto& p : spec.params) csv << ',' << p.name;
  csv << ",objective,best_objective,failed,failed_seeds";
  for (const auto& t : term_names) csv << ',' << t;
  csv << ",reason\n";
  double best = INFINITY;
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    const auto& e = r.history[i];
    best = std::min(best, e.objective);
    csv << i;
    for (double v : e.x) csv << ',' << Num(v);
    csv << ',' << Num(e.objective) << ',' << Num(best) << ',' << (e.failed ? 1 : 0) << ','
        << e.failed_seeds;
    for (const auto& t : term_names) {
      const auto it = e.terms.find(t);
      csv << ',' << (it == e.terms.end() ? std::string("nan") : Num(it->second));
    }
    csv << ',' << Quote(e.reason) << '\n';
  }

  json j;
  j["problem"] = spec.name;
  j["problem_file"] = spec.source;
  j["evaluator"] = spec.evaluator;
  j["device"] = a.device.empty() ? json(nullptr) : json(a.device);
  j["algorithm"] = r.algorithm;
  j["seed"] = a.seed;
  j["budget"] = budget;
  j["evaluations"] = r.history.size();
  int failed = 0;
  for (const auto& e : r.history) failed += e.failed ? 1 : 0;
  j["failed_evaluations"] = failed;
  j["stop"] = r.stop;
  j["train_seeds"] = spec.train_seeds;
  j["heldout_seeds"] = spec.heldout_seeds;
  j["weights"] = spec.weights;
  j["settings"] = spec.settings;
  j["objective_initial"] = r.initial.objective;
  j["objective_best"] = r.best.objective;
  j["heldout_initial"] = r.heldout_initial.objective;
  j["heldout_best"] = r.heldout_best.objective;
  j["initial"] = EvalJson(spec, r.initial);
  j["best"] = EvalJson(spec, r.best);
  j["heldout_initial_detail"] = EvalJson(spec, r.heldout_initial);
  j["heldout_best_detail"] = EvalJson(spec, r.heldout_best);
  j["wall_seconds"] = wall;
  j["threads"] = opt.threads;

  std::string comment = "omniumi tune --problem " + spec.name + " --algorithm " + r.algorithm +
                        " --budget " + std::to_string(budget) + " --seed " +
                        std::to_string(a.seed) +
                        (a.device.empty() ? std::string() : " --device " + a.device) + "\n";
  comment += "objective " + Num(r.initial.objective) + " -> " + Num(r.best.objective) +
             " (training seeds), " + Num(r.heldout_initial.objective) + " -> " +
             Num(r.heldout_best.objective) + " (held-out seeds)\n";
  comment += "load with: omniumi run --gains FILE, omniumi bench --gains FILE";
  // Every output is made before the first is written, so that none fails after another landed;
  // a problem file's path that is not UTF-8 is escaped (U+FFFD) rather than refused by the JSON.
  const std::string summary =
      j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  const std::string best_yaml = sim::GainsToYaml(ev->ToGains(r.best.x), comment);
  const fs::path dir(a.out);
  WriteFileAtomically("--out", dir / "best.yaml", best_yaml);
  WriteFileAtomically("--out", dir / "convergence.csv", csv.str());
  WriteFileAtomically("--out", dir / "summary.json", summary);

  std::printf("problem %s (%s), %s: %zu evaluations (%d failed), %s, %.0f s wall\n",
              spec.name.c_str(), spec.evaluator.c_str(), r.algorithm.c_str(), r.history.size(),
              failed, r.stop.c_str(), wall);
  std::printf("  %-16s %12s %12s\n", "", "initial", "best");
  for (std::size_t k = 0; k < spec.params.size(); ++k)
    std::printf("  %-16s %12.5g %12.5g\n", spec.params[k].name.c_str(), r.initial.x[k],
                r.best.x[k]);
  std::printf("  %-16s %12.5g %12.5g   (training seeds)\n", "objective", r.initial.objective,
              r.best.objective);
  std::printf("  %-16s %12.5g %12.5g   (held-out seeds)\n", "held-out", r.heldout_initial.objective,
              r.heldout_best.objective);
  for (const auto& t : term_names)
    std::printf("    %-14s %12.5g %12.5g\n", t.c_str(),
                r.heldout_initial.terms.count(t) ? r.heldout_initial.terms.at(t) : NAN,
                r.heldout_best.terms.count(t) ? r.heldout_best.terms.at(t) : NAN);
  int plot_rc = 0;
  if (!a.no_plot) plot_rc = RunPlotScript("plot_tune.py", a.out);
  std::printf("results: %s/best.yaml, convergence.csv, summary.json%s\n", a.out.c_str(),
              a.no_plot || plot_rc != 0 ? "" : ", convergence.png");
  return plot_rc == 0 ? 0 : 1;
}

void RegisterTuneCommand(CLI::App* app, Commands* commands) {
  auto tu = std::make_shared<TuneArgs>();
  auto* tune = app->add_subcommand(
      "tune",
      "Tune controller gains in simulation with NLopt: best.yaml (for --gains), "
      "convergence.csv/.png, summary.json with held-out seeds");
  tune->add_option("--problem", tu->problem,
                   "Problem name (benchmarks/tune/NAME.yaml; see --list) or a .yaml file");
  tune->add_option("--algorithm", tu->algorithm,
                   "NLopt algorithm: bobyqa, neldermead, sbplx, cobyla, praxis (local), crs2, "
                   "isres, direct (global); default: the problem's");
  tune->add_option("--budget", tu->budget,
                   "Evaluations, the initial point included (default: the "
                   "problem's)")
      ->check(CLI::Range(1, 100000));
  tune->add_option("--threads", tu->threads, "Seeds evaluated in parallel (default: one per core)")
      ->check(CLI::Range(1, 1024));
  tune->add_option("--seed", tu->seed, "Seed of the optimiser (global algorithms)")->default_val(0);
  tune->add_option("--out", tu->out, "Results directory");
  tune->add_option("--device", tu->device,
                   "Tune for this device: a gains file's twin: section (fitted.yaml of 'omniumi "
                   "calibrate'); best.yaml carries it. Default: the nominal twin");
  tune->add_flag("--list", tu->list, "List the problems, evaluators, terms and algorithms");
  tune->add_flag("--no-plot", tu->no_plot, "Skip convergence.png (no matplotlib needed)");
  commands->emplace_back(tune, [tu] { return CmdTune(*tu); });
}

}  // namespace omniumi::app
