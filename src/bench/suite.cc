#include "bench/suite.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

#include <yaml-cpp/yaml.h>

#include "core/status.h"
#include "policy/episode_setup.h"
#include "sim/gains.h"
#include "sim/scene.h"
#include "sim/yaml_node.h"
#include "tasks/ref_policies.h"

namespace omniumi::bench {

namespace fs = std::filesystem;
using core::UserError;

std::string SuiteRow::key() const {
  return task + "/" + policy + (label.empty() ? "" : "[" + label + "]");
}

nlohmann::json SuiteRow::SweepJson() const { return {{"keys", swept}, {"label", swept_label}}; }

nlohmann::json Suite::ToJson() const {
  nlohmann::json rows_j = nlohmann::json::array();
  for (const auto& r : rows) {
    rows_j.push_back({{"task", r.task},
                      {"policy", r.policy},
                      {"label", r.label},
                      {"params", r.params},
                      {"episodes", r.episodes},
                      {"min_success", r.min_success}});
    // Only where set, so that run.json of suites without it stays as it was (--resume).
    if (r.max_success < 1.0) rows_j.back()["max_success"] = r.max_success;
    if (!r.swept.empty()) rows_j.back()["sweep"] = r.SweepJson();
  }
  nlohmann::json j = {{"name", name}, {"seed", seed}, {"rows", rows_j}};
  if (!gains.empty()) j["gains"] = gains;
  if (!gaps.empty()) {
    j["gaps"] = nlohmann::json::array();
    for (const auto& g : gaps)
      j["gaps"].push_back({{"better", g.better}, {"than", g.than}, {"by", g.by}});
  }
  return j;
}

Suite Suite::FromJson(const nlohmann::json& j) {
  Suite s;
  s.name = j.at("name").get<std::string>();
  s.seed = j.at("seed").get<std::uint64_t>();
  for (const auto& r : j.at("rows")) {
    SuiteRow row;
    row.task = r.at("task").get<std::string>();
    row.policy = r.at("policy").get<std::string>();
    row.label = r.at("label").get<std::string>();
    row.params = r.at("params").get<std::vector<std::string>>();
    row.episodes = r.at("episodes").get<int>();
    row.min_success = r.at("min_success").get<double>();
    if (r.contains("max_success")) row.max_success = r.at("max_success").get<double>();
    if (r.contains("sweep")) {
      row.swept = r.at("sweep").at("keys").get<std::vector<std::string>>();
      row.swept_label = r.at("sweep").at("label").get<std::string>();
    }
    s.rows.push_back(row);
  }
  if (j.contains("gains")) s.gains = j.at("gains").get<std::string>();
  if (j.contains("gaps"))
    for (const auto& g : j.at("gaps"))
      s.gaps.push_back({g.at("better").get<std::string>(), g.at("than").get<std::string>(),
                        g.at("by").get<double>()});
  return s;
}

int Suite::total_episodes() const {
  int n = 0;
  for (const auto& r : rows) n += r.episodes;
  return n;
}

namespace {

// The most episodes a row, and a suite in all, may ask for: far above any study, and small
// enough that the job list and every count stay well inside an int.
constexpr int kMaxEpisodes = 10'000'000;
// The most rows a sweep may make: far above any study (each is checked as a run would make it).
constexpr std::int64_t kMaxSweepRows = 10'000;

fs::path SuiteDir() { return fs::path(sim::DataDir()) / "benchmarks" / "suites"; }

std::string KeyOf(const std::string& assignment) {
  const auto eq = assignment.find('=');
  return eq == std::string::npos ? assignment : assignment.substr(0, eq);
}

// Checks that the row's names and parameters make an episode (the same calls a run makes).
void CheckRow(const SuiteRow& row, const std::string& suite_gains = "") {
  (void)policy::MakeTaskAndPolicy(row.task, row.policy, row.params, IsGainsKey);
  Suite s;
  s.gains = suite_gains;
  (void)RowGains(s, row);
}

// Whether two sets of swept "k=v" words (space-separated) agree on every key they share.
bool Agree(const std::string& a, const std::string& b) {
  const auto words = [](const std::string& t) {
    std::map<std::string, std::string> m;
    std::istringstream in(t);
    for (std::string w; in >> w;) m[KeyOf(w)] = w;
    return m;
  };
  const auto ma = words(a), mb = words(b);
  for (const auto& [k, w] : ma)
    if (mb.count(k) && mb.at(k) != w) return false;
  return true;
}

// The gains a sweep or a param can set (sim/gains.h's fields, twin.* included).
const std::vector<std::string>& GainsFields() {
  static const std::vector<std::string> k = sim::GainsFieldNames();
  return k;
}

// Sets root[path[0]][path[1]]... = value, making the mappings on the way.
void SetAt(YAML::Node node, const std::vector<std::string>& path, std::size_t i,
           const std::string& value) {
  if (i + 1 == path.size()) {
    node[path[i]] = value;
    return;
  }
  SetAt(node[path[i]], path, i + 1, value);
}

template <typename T>
T Scalar(const YAML::Node& n, const std::string& what) {
  try {
    if constexpr (std::is_same_v<T, std::string>) {
      if (n.IsScalar()) return sim::Utf8Scalar(n, what);
    }
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw UserError(what + ": '" + core::PrintableText(YAML::Dump(n)) + "' is not a valid value");
  }
}

}  // namespace

bool IsGainsKey(const std::string& key) { return key.starts_with("gains."); }

std::vector<std::string> GainsKeys() {
  std::vector<std::string> out;
  for (const auto& f : GainsFields()) out.push_back("gains." + f);
  return out;
}

bool RowHasKey(const SuiteRow& row, const std::string& key) {
  if (IsGainsKey(key)) {
    const auto& f = GainsFields();
    return std::find(f.begin(), f.end(), key.substr(6)) != f.end();
  }
  const auto tp = policy::MakeTaskAndPolicy(row.task, row.policy, {});
  return tp.task->params().Has(key) || tp.policy->params().Has(key);
}

std::string RowGains(const Suite& suite, const SuiteRow& row) {
  std::vector<std::string> sets;
  for (const auto& kv : row.params)
    if (IsGainsKey(KeyOf(kv))) sets.push_back(kv);
  if (sets.empty()) return suite.gains;
  YAML::Node root = suite.gains.empty() ? YAML::Node(YAML::NodeType::Map)
                                        : sim::ParseYamlText(suite.gains, "--gains");
  for (const auto& kv : sets) {
    const std::string key = KeyOf(kv);
    const auto& f = GainsFields();
    if (kv.find('=') == std::string::npos ||
        std::find(f.begin(), f.end(), key.substr(6)) == f.end()) {
      std::string known;
      for (const auto& k : GainsKeys()) known += (known.empty() ? "" : ", ") + k;
      throw UserError("--param " + kv + ": not a gains key=value (gains keys: " + known + ")");
    }
    const std::string field = key.substr(6), value = kv.substr(kv.find('=') + 1);
    // section.field, or twin.section.field: one mapping per dotted part.
    std::vector<std::string> path;
    for (std::size_t at = 0;;) {
      const auto dot = field.find('.', at);
      path.push_back(field.substr(at, dot == std::string::npos ? std::string::npos : dot - at));
      if (dot == std::string::npos) break;
      at = dot + 1;
    }
    SetAt(root, path, 0, value);
  }
  YAML::Emitter out;
  out << root;
  const std::string text = std::string(out.c_str()) + "\n";
  try {
    (void)sim::ParseGains(text, "gains");
  } catch (const UserError& e) {
    throw UserError(std::string("--param ") + sets.back() + ": " + e.what());
  }
  return text;
}

SweepAxis ParseSweep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UserError("--sweep " + text + ": expected KEY=v1,v2,... (e.g. p_min_Pa=500,700,900)");
  SweepAxis a;
  a.key = text.substr(0, eq);
  std::set<std::string> seen;
  std::size_t pos = eq + 1;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    const std::string v =
        text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (v.empty()) throw UserError("--sweep " + text + ": an empty value");
    if (!seen.insert(v).second)
      throw UserError("--sweep " + text + ": value " + v + " appears twice");
    a.values.push_back(v);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return a;
}

void ApplySweeps(Suite* suite, const std::vector<SweepAxis>& axes, const std::string& where) {
  if (axes.empty()) return;
  std::set<std::string> keys;
  for (const auto& a : axes) {
    if (!keys.insert(a.key).second) throw UserError(where + " " + a.key + ": swept twice");
    if (a.values.empty()) throw UserError(where + " " + a.key + ": no values");
    bool any = false;
    for (const auto& r : suite->rows) any = any || RowHasKey(r, a.key);
    if (!any)
      throw UserError(where + " " + a.key +
                      ": no task, policy or gains of the suite's rows has this key (see "
                      "'omniumi list')");
  }
  // The rows and episodes the grid will make, counted before any is made (a huge grid is an
  // error, not minutes of row checks).
  std::int64_t rows_made = 0, episodes_made = 0;
  for (const auto& r : suite->rows) {
    std::int64_t n = 1;
    for (const auto& a : axes)
      if (RowHasKey(r, a.key))
        n = std::min<std::int64_t>(n * static_cast<std::int64_t>(a.values.size()),
                                   kMaxSweepRows + 1);
    rows_made = std::min<std::int64_t>(rows_made + n, kMaxSweepRows + 1);
    episodes_made = std::min<std::int64_t>(episodes_made + n * r.episodes, kMaxEpisodes + 1LL);
  }
  if (rows_made > kMaxSweepRows)
    throw UserError(where + ": the sweep makes more than " + std::to_string(kMaxSweepRows) +
                    " rows");
  if (episodes_made > kMaxEpisodes)
    throw UserError(where + ": the sweep makes more than " + std::to_string(kMaxEpisodes) +
                    " episodes");
  std::vector<SuiteRow> out;
  // Old row key -> (the label part the sweep added, the new row key); unswept rows: ("", key).
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> made;
  std::set<std::string> row_keys;
  std::int64_t total = 0;
  for (const auto& r : suite->rows) {
    std::vector<const SweepAxis*> mine;
    for (const auto& a : axes)
      if (RowHasKey(r, a.key)) mine.push_back(&a);
    std::vector<std::size_t> idx(mine.size(), 0);
    while (true) {
      SuiteRow x = r;
      std::string added;
      for (std::size_t i = 0; i < mine.size(); ++i) {
        const std::string kv = mine[i]->key + "=" + mine[i]->values[idx[i]];
        // The swept value replaces the row's own setting of the key.
        std::erase_if(x.params, [&](const std::string& p) { return KeyOf(p) == mine[i]->key; });
        x.params.push_back(kv);
        added += (added.empty() ? "" : " ") + kv;
        if (std::find(x.swept.begin(), x.swept.end(), mine[i]->key) == x.swept.end())
          x.swept.push_back(mine[i]->key);
      }
      if (r.swept.empty() && !mine.empty()) x.swept_label = r.label;  // a second sweep keeps it
      if (!added.empty()) x.label = r.label.empty() ? added : r.label + " " + added;
      try {
        CheckRow(x, suite->gains);
      } catch (const UserError& e) {
        throw UserError(where + ": " + r.key() + ": " + e.what());
      }
      if (!row_keys.insert(x.key()).second)
        throw UserError(where + ": row " + x.key() + " appears twice");
      total += x.episodes;
      if (total > kMaxEpisodes)
        throw UserError(where + ": the sweep makes more than " + std::to_string(kMaxEpisodes) +
                        " episodes");
      made[r.key()].push_back({added, x.key()});
      out.push_back(std::move(x));
      int k = static_cast<int>(mine.size()) - 1;
      while (k >= 0 && ++idx[static_cast<std::size_t>(k)] ==
                           mine[static_cast<std::size_t>(k)]->values.size()) {
        idx[static_cast<std::size_t>(k)] = 0;
        --k;
      }
      if (k < 0) break;
    }
  }
  suite->rows = std::move(out);
  // A gap holds at every point of the sweep: pairs of rows with the same swept values, or every
  // swept row against an unswept one.
  std::vector<SuiteGap> gaps;
  for (const auto& g : suite->gaps) {
    const auto& a = made.at(g.better);
    const auto& b = made.at(g.than);
    for (const auto& [la, ka] : a)
      for (const auto& [lb, kb] : b)
        if (Agree(la, lb)) gaps.push_back({ka, kb, g.by});
  }
  suite->gaps = std::move(gaps);
}

std::vector<std::string> ListSuites() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(SuiteDir(), ec)) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// A suite file read and checked as far as its text goes; with `check_rows` also each row's
// names and parameters (the calls an episode makes, which build the policy: a checkpoint row
// loads its checkpoint), its sweeps expanded, and its row keys and gaps matched.
Suite ParseSuite(const fs::path& path, bool check_rows) {
  const std::string where = path.string();
  const YAML::Node root = sim::ParseYamlFile(where);
  if (!root.IsMap()) throw UserError(where + ": expected a mapping with name, seed and rows");
  static const std::set<std::string> kTop = {"name",     "description", "seed",
                                             "episodes", "rows",        "gaps"};
  for (const auto& kv : root) {
    const auto k = sim::KeyText(kv.first, where);
    if (!kTop.count(k))
      throw UserError(where + ": unknown key '" + k + "' (known: name, description, seed, " +
                      "episodes, rows, gaps)");
  }
  Suite s;
  s.source = where;
  // A name from the file's own name: escaped where it is not UTF-8 (run.json carries it).
  s.name = root["name"] ? Scalar<std::string>(root["name"], where + ": name")
                        : core::PrintableText(path.stem().string());
  if (root["description"])
    s.description = Scalar<std::string>(root["description"], where + ": description");
  if (root["seed"]) s.seed = Scalar<std::uint64_t>(root["seed"], where + ": seed");
  const int default_episodes =
      root["episodes"] ? Scalar<int>(root["episodes"], where + ": episodes") : 0;
  const YAML::Node rows = root["rows"];
  if (!rows || !rows.IsSequence() || rows.size() == 0)
    throw UserError(where + ": rows: expected a non-empty list of {task, policy or policies}");
  static const std::set<std::string> kRow = {"task",  "policy",      "policies",
                                             "label", "params",      "episodes",
                                             "sweep", "min_success", "max_success"};
  std::set<std::string> keys;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string at = where + ": rows[" + std::to_string(i) + "]";
    const YAML::Node r = rows[i];
    if (!r.IsMap()) throw UserError(at + ": expected a mapping");
    for (const auto& kv : r) {
      const auto k = sim::KeyText(kv.first, at);
      if (!kRow.count(k))
        throw UserError(at + ": unknown key '" + k +
                        "' (known: task, policy, policies, label, params, episodes, sweep, " +
                        "min_success, max_success)");
    }
    if (!r["task"]) throw UserError(at + ": task is missing");
    std::vector<std::string> policies;
    if (r["policy"]) policies.push_back(Scalar<std::string>(r["policy"], at + ": policy"));
    if (r["policies"]) {
      if (!r["policies"].IsSequence()) throw UserError(at + ": policies: expected a list");
      for (const auto& p : r["policies"]) policies.push_back(Scalar<std::string>(p, at));
    }
    if (policies.empty()) throw UserError(at + ": give policy or policies");
    SuiteRow base;
    base.task = Scalar<std::string>(r["task"], at + ": task");
    if (r["label"]) base.label = Scalar<std::string>(r["label"], at + ": label");
    if (r["params"]) {
      if (!r["params"].IsMap()) throw UserError(at + ": params: expected a mapping key: value");
      for (const auto& kv : r["params"])
        base.params.push_back(sim::KeyText(kv.first, at + ": params") + "=" +
                              Scalar<std::string>(kv.second, at + ": params"));
    }
    base.episodes =
        r["episodes"] ? Scalar<int>(r["episodes"], at + ": episodes") : default_episodes;
    if (base.episodes <= 0 || base.episodes > kMaxEpisodes)
      throw UserError(at + ": episodes must be in [1, " + std::to_string(kMaxEpisodes) +
                      "] (per row or at the top level)");
    if (r["min_success"]) {
      base.min_success = Scalar<double>(r["min_success"], at + ": min_success");
      if (!(base.min_success >= 0.0 && base.min_success <= 1.0))
        throw UserError(at + ": min_success must be in [0, 1]");
    }
    if (r["max_success"]) {
      base.max_success = Scalar<double>(r["max_success"], at + ": max_success");
      if (!(base.max_success >= base.min_success && base.max_success <= 1.0))
        throw UserError(at + ": max_success must be in [min_success, 1]");
    }
    std::vector<SweepAxis> axes;
    if (r["sweep"]) {
      if (!r["sweep"].IsMap() || r["sweep"].size() == 0)
        throw UserError(at + ": sweep: expected a mapping KEY: [v1, v2, ...]");
      for (const auto& kv : r["sweep"]) {
        SweepAxis a;
        a.key = sim::KeyText(kv.first, at + ": sweep");
        if (!kv.second.IsSequence() || kv.second.size() == 0)
          throw UserError(at + ": sweep: " + a.key + ": expected a non-empty list of values");
        std::set<std::string> seen;
        for (const auto& v : kv.second) {
          a.values.push_back(Scalar<std::string>(v, at + ": sweep: " + a.key));
          if (!seen.insert(a.values.back()).second)
            throw UserError(at + ": sweep: " + a.key + ": value " + a.values.back() +
                            " appears twice");
        }
        axes.push_back(std::move(a));
      }
    }
    Suite expanded;
    for (const auto& p : policies) {
      if (s.total_episodes() > kMaxEpisodes - base.episodes)
        throw UserError(at + ": the suite has more than " + std::to_string(kMaxEpisodes) +
                        " episodes in all");
      SuiteRow row = base;
      row.policy = p;
      if (check_rows) {
        try {
          CheckRow(row);
        } catch (const UserError& e) {
          throw UserError(at + ": " + e.what());
        }
      }
      expanded.rows.push_back(row);
    }
    if (check_rows) ApplySweeps(&expanded, axes, at + ": sweep");
    for (auto& row : expanded.rows) {
      if (s.total_episodes() > kMaxEpisodes - row.episodes)
        throw UserError(at + ": the suite has more than " + std::to_string(kMaxEpisodes) +
                        " episodes in all");
      // Row keys are the sweep's (it labels the rows it makes): checked with the rows.
      if (check_rows && !keys.insert(row.key()).second)
        throw UserError(at + ": row " + row.key() + " appears twice (give one a label)");
      s.rows.push_back(std::move(row));
    }
  }
  if (const YAML::Node gaps = root["gaps"]) {
    if (!gaps.IsSequence())
      throw UserError(where + ": gaps: expected a list of {better, than, by}");
    for (std::size_t i = 0; i < gaps.size(); ++i) {
      const std::string at = where + ": gaps[" + std::to_string(i) + "]";
      const YAML::Node g = gaps[i];
      if (!g.IsMap()) throw UserError(at + ": expected a mapping {better, than, by}");
      for (const auto& kv : g) {
        const auto k = sim::KeyText(kv.first, at);
        if (k != "better" && k != "than" && k != "by")
          throw UserError(at + ": unknown key '" + k + "' (known: better, than, by)");
      }
      SuiteGap gap;
      for (const char* k : {"better", "than"})
        if (!g[k]) throw UserError(at + ": " + k + " is missing (a row key task/policy[label])");
      gap.better = Scalar<std::string>(g["better"], at + ": better");
      gap.than = Scalar<std::string>(g["than"], at + ": than");
      if (g["by"]) gap.by = Scalar<double>(g["by"], at + ": by");
      if (!(gap.by >= 0.0 && gap.by < 1.0)) throw UserError(at + ": by must be in [0, 1)");
      for (const std::string* k : {&gap.better, &gap.than})
        if (check_rows && !keys.count(*k))
          throw UserError(at + ": no row " + *k + " in this suite");
      if (gap.better == gap.than) throw UserError(at + ": better and than are the same row");
      s.gaps.push_back(gap);
    }
  }
  return s;
}

}  // namespace

SeedRange SuiteSeeds(const std::string& name) {
  const Suite s = ParseSuite(SuiteDir() / (name + ".yaml"), false);
  SeedRange r;
  r.first = s.seed;
  for (const auto& row : s.rows)
    r.count = std::max(r.count, static_cast<std::uint64_t>(row.episodes));
  return r;
}

Suite LoadSuite(const std::string& name_or_file) {
  fs::path path = name_or_file;
  const bool is_file = name_or_file.find('/') != std::string::npos || path.extension() == ".yaml" ||
                       path.extension() == ".yml";
  if (!is_file) path = SuiteDir() / (name_or_file + ".yaml");
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    if (is_file) throw UserError("--suite " + name_or_file + ": file not found");
    std::string known;
    for (const auto& n : ListSuites()) known += (known.empty() ? "" : ", ") + n;
    throw UserError("--suite " + name_or_file + ": no such suite (known: " + known + ")");
  }
  return ParseSuite(path, true);
}

void ApplyOverrides(Suite* suite, const SuiteOverrides& o, std::vector<std::string>* notes) {
  if (!o.only.empty()) {
    std::vector<SuiteRow> kept;
    std::set<std::string> kept_keys;
    for (const auto& r : suite->rows)
      if (r.key().find(o.only) != std::string::npos) {
        kept.push_back(r);
        kept_keys.insert(r.key());
      }
    if (kept.empty()) throw UserError("--only " + o.only + ": matches no row of " + suite->name);
    suite->rows = kept;
    std::vector<SuiteGap> gaps;
    for (const auto& g : suite->gaps) {
      if (kept_keys.count(g.better) && kept_keys.count(g.than))
        gaps.push_back(g);
      else if (notes != nullptr)
        notes->push_back("--only " + o.only + " leaves out the gap " + g.better + " > " + g.than +
                         " (one of its rows is not run)");
    }
    suite->gaps = gaps;
  }
  if (o.episodes > 0) {
    if (static_cast<std::int64_t>(o.episodes) * static_cast<std::int64_t>(suite->rows.size()) >
        kMaxEpisodes)
      throw UserError("--episodes " + std::to_string(o.episodes) + ": " +
                      std::to_string(suite->rows.size()) + " rows would make more than " +
                      std::to_string(kMaxEpisodes) + " episodes");
    for (auto& r : suite->rows) r.episodes = o.episodes;
  }
  if (o.has_seed) suite->seed = o.seed;
  if (!o.gains_file.empty()) {
    (void)sim::LoadGains(o.gains_file);  // checked here, once
    std::ifstream in(o.gains_file);
    std::ostringstream text;
    text << in.rdbuf();
    suite->gains = text.str();
    for (const auto& r : suite->rows) (void)RowGains(*suite, r);  // rows' gains.* on top of it
  }
  for (const auto& kv : o.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UserError("--param " + kv + ": expected key=value");
    const std::string key = kv.substr(0, eq);
    bool used = false;
    for (auto& r : suite->rows) {
      if (!RowHasKey(r, key)) continue;
      SuiteRow x = r;
      x.params.push_back(kv);
      CheckRow(x, suite->gains);  // range check
      r = std::move(x);
      used = true;
    }
    if (!used)
      throw UserError("--param " + key + ": no task, policy or gains of the suite has this key");
  }
  std::vector<SweepAxis> axes;
  for (const auto& text : o.sweeps) axes.push_back(ParseSweep(text));
  ApplySweeps(suite, axes);
}

std::vector<EpisodeJob> AllJobs(const Suite& suite) {
  std::vector<EpisodeJob> jobs;
  int ordinal = 0;
  for (int r = 0; r < static_cast<int>(suite.rows.size()); ++r) {
    for (int k = 0; k < suite.rows[static_cast<std::size_t>(r)].episodes; ++k) {
      jobs.push_back({r, k, suite.seed + static_cast<std::uint64_t>(k), ordinal++});
    }
  }
  return jobs;
}

}  // namespace omniumi::bench
