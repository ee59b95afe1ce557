#pragma once
// The tuner: NLopt's derivative-free optimisers over a problem's bounded parameters (searched
// in [0, 1] per parameter, log-scaled where the problem says so). A candidate is scored as the
// mean objective over the problem's training seeds (common random numbers), evaluated in
// parallel; its record depends only on the candidate, so the trajectory is the same for the
// same --seed whatever the thread count. The initial point is evaluation 0.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tune/problem.h"

namespace omniumi::tune {

// A candidate over a set of seeds.
struct Evaluation {
  std::vector<double> x;
  double objective = 0.0;               // mean over the seeds (failed: + failed_objective)
  std::map<std::string, double> terms;  // means over the seeds
  bool failed = false;
  std::string reason;  // the first failed seed's reason
  int failed_seeds = 0;
};

// Evaluates x on `seeds` with `threads` workers (results combined in seed order).
Evaluation EvaluateOnSeeds(const ProblemSpec& spec, const Evaluator& ev,
                           const std::vector<double>& x, const std::vector<std::uint64_t>& seeds,
                           int threads);

struct TuneOptions {
  std::string algorithm;  // "" = the problem's
  int budget = 0;         // 0 = the problem's
  int threads = 1;
  std::uint64_t seed = 0;
  // Called after each evaluation (index from 0, the best so far).
  std::function<void(int index, const Evaluation& e, const Evaluation& best)> progress;
};

struct TuneResult {
  std::string algorithm;
  std::vector<Evaluation> history;
  Evaluation initial, best;                  // on the training seeds
  Evaluation heldout_initial, heldout_best;  // on the held-out seeds
  std::string stop;                          // why the optimiser stopped
};

// Algorithm names: bobyqa, neldermead, sbplx, cobyla, praxis (local), crs2, isres, direct
// (global). core::UserError for any other.
std::vector<std::string> Algorithms();
// core::UserError naming the choices unless `name` is one of Algorithms().
void CheckAlgorithm(const std::string& name, const std::string& where);
TuneResult Tune(const ProblemSpec& spec, const Evaluator& ev, const TuneOptions& options);

}  // namespace omniumi::tune
