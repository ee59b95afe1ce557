#include "tune/tuner.h"

#include <stdlib.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include <nlopt.hpp>

#include "core/parallel.h"
#include "core/status.h"

namespace omniumi::tune {

using core::UserError;

Evaluation EvaluateOnSeeds(const ProblemSpec& spec, const Evaluator& ev,
                           const std::vector<double>& x, const std::vector<std::uint64_t>& seeds,
                           int threads) {
  std::vector<Score> scores(seeds.size());
  // A seed whose evaluation throws scores as failed; the others still run.
  core::ParallelFor(static_cast<int>(seeds.size()), threads, [&](int j) {
    const auto i = static_cast<std::size_t>(j);
    try {
      scores[i] = ev.Evaluate(spec, x, seeds[i]);
    } catch (const std::exception& e) {
      scores[i].failed = true;
      scores[i].reason = e.what();
    }
  });
  Evaluation e;
  e.x = x;
  for (const Score& s : scores) {
    for (const auto& [k, v] : s.terms) e.terms[k] += v / static_cast<double>(scores.size());
    if (s.failed) {
      if (!e.failed) e.reason = s.reason;
      e.failed = true;
      ++e.failed_seeds;
    }
  }
  double sum = 0.0;
  for (const Score& s : scores) sum += Objective(spec, s.terms);
  e.objective = sum / static_cast<double>(scores.size());
  // A failed candidate scores failed_objective plus what its terms measured (when finite), so
  // that it is worse than every candidate that did not fail, and a search that starts in an
  // unstable region still sees which way the instability lessens.
  if (e.failed || !std::isfinite(e.objective)) {
    if (!e.failed) e.reason = "non-finite objective";
    e.failed = true;
    e.objective = spec.failed_objective +
                  (std::isfinite(e.objective) ? std::clamp(e.objective, 0.0, 1e6) : 1e6);
  }
  return e;
}

std::vector<std::string> Algorithms() {
  return {"bobyqa", "neldermead", "sbplx", "cobyla", "praxis", "crs2", "isres", "direct"};
}

namespace {

nlopt::algorithm ParseAlgorithm(const std::string& name, const std::string& where = "--algorithm") {
  if (name == "bobyqa") return nlopt::LN_BOBYQA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "praxis") return nlopt::LN_PRAXIS;
  if (name == "crs2") return nlopt::GN_CRS2_LM;
  if (name == "isres") return nlopt::GN_ISRES;
  if (name == "direct") return nlopt::GN_DIRECT_L;
  std::string list;
  for (const auto& a : Algorithms()) list += (list.empty() ? "" : ", ") + a;
  throw UserError(where + " " + name + ": unknown (choose one of " + list + ")");
}

double ToUnit(const Param& p, double x) {
  if (p.log) return (std::log(x) - std::log(p.lo)) / (std::log(p.hi) - std::log(p.lo));
  return (x - p.lo) / (p.hi - p.lo);
}

double FromUnit(const Param& p, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (p.log) return std::exp(std::log(p.lo) + u * (std::log(p.hi) - std::log(p.lo)));
  return p.lo + u * (p.hi - p.lo);
}

const char* ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached";
    case nlopt::XTOL_REACHED:
      return "xtol reached";
    case nlopt::MAXEVAL_REACHED:
      return "budget spent";
    case nlopt::MAXTIME_REACHED:
      return "time limit";
    default:
      return "stopped";
  }
}

struct Context {
  const ProblemSpec* spec;
  const Evaluator* ev;
  const TuneOptions* options;
  TuneResult* result;
  int budget;
};

void Record(Context& c, const Evaluation& e) {
  TuneResult& r = *c.result;
  r.history.push_back(e);
  if (r.history.size() == 1 || e.objective < r.best.objective) r.best = e;
  if (c.options->progress) c.options->progress(static_cast<int>(r.history.size()) - 1, e, r.best);
}

double NloptObjective(unsigned n, const double* u, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  Context& c = *static_cast<Context*>(data);
  if (static_cast<int>(c.result->history.size()) >= c.budget) throw nlopt::forced_stop();
  std::vector<double> x(n);
  for (unsigned i = 0; i < n; ++i) x[i] = FromUnit(c.spec->params[i], u[i]);
  const std::vector<std::uint64_t>& seeds = c.spec->train_seeds;
  const Evaluation e = EvaluateOnSeeds(*c.spec, *c.ev, x, seeds, c.options->threads);
  Record(c, e);
  return e.objective;
}

}  // namespace

void CheckAlgorithm(const std::string& name, const std::string& where) {
  (void)ParseAlgorithm(name, where);
}

TuneResult Tune(const ProblemSpec& spec, const Evaluator& ev, const TuneOptions& options) {
  TuneResult r;
  r.algorithm = options.algorithm.empty() ? spec.algorithm : options.algorithm;
  const nlopt::algorithm alg = ParseAlgorithm(r.algorithm);
  const int budget = options.budget > 0 ? options.budget : spec.budget;
  const unsigned n = static_cast<unsigned>(spec.params.size());
  if (r.algorithm == "bobyqa" && n < 2)
    throw UserError("--algorithm bobyqa needs at least 2 parameters");
  // Software GL renders on the calling thread, not a pool shared by the workers (as the
  // benchmark runner); a user's own setting wins.
  ::setenv("LP_NUM_THREADS", "0", 0);
  Context c{&spec, &ev, &options, &r, budget};
  std::vector<double> x0, u0;
  for (const Param& p : spec.params) {
    x0.push_back(p.initial);
    u0.push_back(ToUnit(p, p.initial));
  }
  Record(c, EvaluateOnSeeds(spec, ev, x0, spec.train_seeds, options.threads));
  r.initial = r.history.front();
  r.stop = "budget spent";
  if (budget > 1) {
    nlopt::srand(options.seed);
    nlopt::opt opt(alg, n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(NloptObjective, &c);
    opt.set_maxeval(budget - 1);
    opt.set_xtol_abs(1e-4);
    opt.set_initial_step(std::vector<double>(n, 0.25));
    if (alg == nlopt::GN_CRS2_LM)
      opt.set_population(std::max(10u, std::min(static_cast<unsigned>(budget / 3), 10 * (n + 1))));
    double f = 0.0;
    std::vector<double> u = u0;
    for (auto& v : u) v = std::clamp(v, 0.0, 1.0);
    try {
      r.stop = ResultName(opt.optimize(u, f));
    } catch (const nlopt::forced_stop&) {
      r.stop = "budget spent";
    } catch (const nlopt::roundoff_limited&) {
      r.stop = "roundoff limited";
    } catch (const std::runtime_error& e) {
      r.stop = std::string("optimiser stopped: ") + e.what();
    }
  }
  r.heldout_initial = EvaluateOnSeeds(spec, ev, r.initial.x, spec.heldout_seeds, options.threads);
  r.heldout_best = EvaluateOnSeeds(spec, ev, r.best.x, spec.heldout_seeds, options.threads);
  return r;
}

}  // namespace omniumi::tune
