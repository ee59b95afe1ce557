#pragma once
// The demonstration-quality study (omniumi demo-quality): the three settings of
// demo/demonstration.h over N seeds, each compared with the direct human's demonstration of the
// same seed (same person, same scene) by DTW and RMSE on the 20 Hz grasp force, F_z and tactile
// ||dm||_2, plus force-oscillation measures; and the ablations: the reflected-torque scale a,
// the teleoperator's visual delay, handheld vs remote embodiment.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "demo/demonstration.h"

namespace omniumi::demo {

struct StudyOptions {
  int seeds = 20;
  std::uint64_t first_seed = 0;
  int threads = 1;
  bool ablations = true;
  int ablation_seeds = 5;  // the first seeds of the study
};

struct StudyResult {
  nlohmann::json summary;          // summary.json
  std::vector<DemoTrace> example;  // the first seed's human, teleop and omniumi traces
  std::string per_seed_csv;        // one row per (setting, seed): distances and oscillation
};

// Channels compared.
inline const std::vector<std::string>& Channels() {
  static const std::vector<std::string> c = {"grasp_force", "fz", "tactile"};
  return c;
}
const std::vector<double>& Channel(const DemoTrace& t, const std::string& name);

// `progress(done, total)` after each demonstration (calling thread).
StudyResult RunStudy(const StudyOptions& options,
                     const std::function<void(int, int)>& progress = {});

}  // namespace omniumi::demo
