#include "tune/problem.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/status.h"
#include "sim/scene.h"
#include "sim/yaml_node.h"
#include "tune/tuner.h"

namespace omniumi::tune {

namespace fs = std::filesystem;
using core::UserError;

double ProblemSpec::Setting(const std::string& key) const {
  const auto it = settings.find(key);
  if (it == settings.end()) throw std::logic_error("tune setting '" + key + "' is not declared");
  return it->second;
}

double Objective(const ProblemSpec& spec, const std::map<std::string, double>& terms) {
  double j = 0.0;
  for (const auto& [k, w] : spec.weights) {
    const auto it = terms.find(k);
    if (it != terms.end()) j += w * it->second;
  }
  return j;
}

std::vector<std::string> ListProblems() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(sim::DataDir() + "/benchmarks/tune", ec))
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

std::vector<std::uint64_t> Seeds(sim::YamlNode& n, const std::string& key) {
  const std::vector<double> v = n.Numbers(key, std::nullopt, 0.0);
  if (v.empty()) n.Fail(key, "expected at least one seed");
  std::vector<std::uint64_t> out;
  // Seeds are read as doubles: whole numbers up to 2^53 are exact (and convert to uint64).
  constexpr double kMaxSeed = 9007199254740992.0;
  for (double s : v) {
    if (s != std::floor(s) || s > kMaxSeed)
      n.Fail(key, "seeds are whole numbers from 0 to 2^53 (9007199254740992)");
    out.push_back(static_cast<std::uint64_t>(s));
  }
  return out;
}

std::map<std::string, double> NumberMap(sim::YamlNode& parent, const std::string& key,
                                        const std::vector<std::string>& known) {
  std::map<std::string, double> out;
  if (!parent.Has(key)) return out;
  const YAML::Node node = parent.Get(key, true);
  if (!node.IsMap()) parent.Fail(key, "expected a mapping of names to numbers");
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      parent.Fail(key, "a key that is a list or a mapping (keys are names)");
    const std::string k = sim::Utf8Scalar(kv.first, parent.Where(key));
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
      parent.Fail(key + "." + k, "unknown name (this evaluator has: " + list + ")");
    }
    double x = 0.0;
    if (!kv.second.IsScalar() || !YAML::convert<double>::decode(kv.second, x) || !std::isfinite(x))
      parent.Fail(key + "." + k, "expected a finite number");
    out[k] = x;
  }
  return out;
}

}  // namespace

ProblemSpec LoadProblem(const std::string& name_or_file) {
  std::string path = name_or_file;
  const bool is_file =
      name_or_file.find('/') != std::string::npos || fs::path(name_or_file).extension() == ".yaml";
  if (!is_file) {
    path = sim::DataDir() + "/benchmarks/tune/" + name_or_file + ".yaml";
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      std::string list;
      for (const auto& p : ListProblems()) list += (list.empty() ? "" : ", ") + p;
      throw UserError("--problem " + name_or_file + ": no such problem (built in: " + list +
                      "; or give a .yaml file)");
    }
  }
  sim::YamlNode root(sim::ParseYamlFile(path), path, "");
  ProblemSpec s;
  s.source = path;
  s.name = fs::path(path).stem().string();
  s.evaluator = root.String("evaluator", std::nullopt);
  std::unique_ptr<Evaluator> ev;
  try {
    ev = MakeEvaluator(s.evaluator);
  } catch (const UserError& e) {
    root.Fail("evaluator", e.what());
  }
  s.description = root.String("description", std::string());
  sim::YamlNode params = root.Child("params");
  for (const auto& name : ev->param_names()) {
    if (!params.Has(name))
      params.Fail(name, "missing (this evaluator tunes every one of its parameters)");
    sim::YamlNode p = params.Child(name);
    Param q;
    q.name = name;
    q.lo = p.Number("lo", std::nullopt);
    q.hi = p.Number("hi", std::nullopt);
    q.initial = p.Number("initial", std::nullopt);
    q.log = p.Bool("log", false);
    p.Finish();
    if (!(q.lo < q.hi)) p.Fail("lo", "must be below hi");
    if (q.initial < q.lo || q.initial > q.hi) p.Fail("initial", "must lie within [lo, hi]");
    if (q.log && q.lo <= 0.0) p.Fail("log", "a log-scaled parameter needs lo > 0");
    s.params.push_back(q);
  }
  params.Finish();
  std::vector<std::string> term_names;
  for (const auto& [t, doc] : ev->terms()) term_names.push_back(t);
  s.weights = NumberMap(root, "weights", term_names);
  if (s.weights.empty()) root.Fail("weights", "missing: weigh at least one term");
  s.settings = ev->default_settings();
  std::vector<std::string> setting_names;
  for (const auto& [k, v] : s.settings) setting_names.push_back(k);
  for (const auto& [k, v] : NumberMap(root, "settings", setting_names)) s.settings[k] = v;
  s.train_seeds = Seeds(root, "train_seeds");
  s.heldout_seeds = Seeds(root, "heldout_seeds");
  const std::set<std::uint64_t> train(s.train_seeds.begin(), s.train_seeds.end());
  for (auto h : s.heldout_seeds)
    if (train.count(h) != 0)
      root.Fail("heldout_seeds", "seed " + std::to_string(h) + " is also a training seed");
  s.algorithm = root.String("algorithm", std::string("bobyqa"));
  CheckAlgorithm(s.algorithm, path + ": algorithm:");
  s.budget = static_cast<int>(root.Number("budget", 30.0, 1.0, 100000.0));
  s.failed_objective = root.Number("failed_objective", 10.0);
  root.Finish();
  return s;
}

}  // namespace omniumi::tune
