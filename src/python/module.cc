// `import omniumi`: the twin's tasks as gymnasium-style environments and its reference policies
// behind the policy spec (docs/policy_spec.md), numpy in and out. Observation arrays are handed
// to numpy without a copy (each owns its buffer through a capsule).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>

#include "core/status.h"
#include "policy/observation.h"
#include "policy/remote_policy.h"
#include "sim/mujoco_errors.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"

namespace py = pybind11;
using namespace omniumi;

namespace {

py::dtype NumpyDType(policy::DType t) {
  switch (t) {
    case policy::DType::kU8:
      return py::dtype::of<std::uint8_t>();
    case policy::DType::kF32:
      return py::dtype::of<float>();
    case policy::DType::kF64:
      return py::dtype::of<double>();
  }
  return py::dtype::of<double>();
}

// Moves the array's buffer into numpy (no copy).
py::array ToNumpy(policy::Array&& a) {
  auto* owned = new policy::Array(std::move(a));
  py::capsule owner(owned, [](void* p) { delete static_cast<policy::Array*>(p); });
  std::vector<py::ssize_t> shape(owned->shape.begin(), owned->shape.end());
  return py::array(NumpyDType(owned->dtype), shape, owned->data.data(), owner);
}

py::dict ToDict(policy::ArrayMap&& m) {
  py::dict d;
  for (auto& [k, v] : m) d[py::str(k)] = ToNumpy(std::move(v));
  return d;
}

policy::Array FromNumpy(const std::string& name, const py::handle& value) {
  py::array a = py::array::ensure(value);
  if (!a) throw core::UserError(name + ": not an array");
  policy::Array out;
  if (a.dtype().is(py::dtype::of<std::uint8_t>())) {
    out.dtype = policy::DType::kU8;
  } else if (a.dtype().is(py::dtype::of<float>())) {
    out.dtype = policy::DType::kF32;
  } else if (a.dtype().is(py::dtype::of<double>())) {
    out.dtype = policy::DType::kF64;
  } else {
    throw core::UserError(name + ": dtype " + py::str(a.dtype()).cast<std::string>() +
                          " (expected uint8, float32 or float64)");
  }
  a = py::array::ensure(a, py::array::c_style);
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out.shape.push_back(a.shape(i));
  out.data.resize(static_cast<std::size_t>(a.nbytes()));
  std::memcpy(out.data.data(), a.data(), out.data.size());
  return out;
}

policy::ArrayMap FromDict(const std::string& what, const py::dict& d) {
  policy::ArrayMap m;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    m.emplace(key, FromNumpy(what + "." + key, v));
  }
  return m;
}

py::list KeyDocs(const std::vector<policy::KeyDoc>& keys) {
  py::list out;
  for (const auto& k : keys) {
    py::dict d;
    d["name"] = k.name;
    d["dtype"] = policy::DTypeName(k.dtype);
    d["shape"] = py::tuple(py::cast(k.shape));
    d["doc"] = k.doc;
    out.append(d);
  }
  return out;
}

// What an Env episode needs from a policy: its image wishes and a name.
class EnvPolicy final : public tasks::Policy {
 public:
  explicit EnvPolicy(const policy::ObsSpec& s) : spec_(s) {}
  [[nodiscard]] std::string name() const override { return "python"; }
  void Reset(std::uint64_t) override {}
  tasks::ActionChunk Act(const tasks::TaskObservation&) override { return {}; }
  [[nodiscard]] bool wants_depth() const override { return spec_.depth; }
  [[nodiscard]] bool wants_fisheye() const override { return spec_.rgb; }

 private:
  policy::ObsSpec spec_;
};

const char* kSpecKeys[] = {"obs_horizon", "rgb", "depth", "tactile_z", "tactile_markers"};

bool IsSpecKey(const std::string& k) {
  for (const char* s : kSpecKeys)
    if (k == s) return true;
  return false;
}

void SetSpec(policy::ObsSpec* s, const std::string& k, const py::handle& v) {
  if (k == "obs_horizon") {
    s->horizon = v.cast<int>();
  } else {
    const bool on = v.cast<bool>();
    if (k == "rgb") s->rgb = on;
    if (k == "depth") s->depth = on;
    if (k == "tactile_z") s->tactile_z = on;
    if (k == "tactile_markers") s->tactile_markers = on;
  }
}

class Env {
 public:
  Env(const std::string& task, std::uint64_t seed, const std::string& gl, const py::kwargs& kw)
      : task_(tasks::MakeTask(task)), seed_(seed) {
    for (const auto& [k, v] : kw) {
      const std::string key = py::str(k);
      if (IsSpecKey(key)) {
        SetSpec(&spec_, key, v);
      } else {
        task_->params().Set(key, v.cast<double>());
      }
    }
    history_ = std::make_unique<policy::ObsHistory>(spec_);
    policy_ = std::make_unique<EnvPolicy>(spec_);
    options_.gl = sim::ParseGlBackend(gl);
  }

  py::tuple Reset(std::optional<std::uint64_t> seed) {
    if (seed) seed_ = *seed;
    episode_.reset();
    episode_ = std::make_unique<tasks::Episode>(*task_, seed_, *policy_, options_);
    history_->Reset();
    result_.reset();
    const tasks::TaskObservation& o = episode_->Observe();
    history_->Push(o);
    py::dict info;
    info["t"] = o.t;
    info["seed"] = seed_;
    context_ = policy::ObsHistory::Context(o);
    info["context"] = Context();
    return py::make_tuple(ToDict(history_->Build()), info);
  }

  py::tuple Step(const py::array& action) {
    if (!episode_) throw std::logic_error("Env.step before Env.reset");
    if (result_) throw std::logic_error("Env.step after the episode ended: call reset");
    tasks::ActionChunk chunk;
    policy::Array a = FromNumpy("action", action);
    if (a.dtype == policy::DType::kU8) throw core::UserError("action: dtype uint8");
    if (a.shape.size() == 1) a.shape.insert(a.shape.begin(), 1);
    const std::string why = policy::ActionsFromArray(a, &chunk);
    if (!why.empty()) throw core::UserError(why);
    for (const auto& x : chunk)
      if (const std::string bad = tasks::CheckAction(x); !bad.empty())
        throw core::UserError("action: " + bad);
    for (std::size_t i = 0; i < chunk.size() && !episode_->done(); ++i) {
      (void)episode_->Step(chunk[i]);
      history_->Push(episode_->Observe());
    }
    const bool done = episode_->done();
    py::dict info;
    info["t"] = episode_->time();
    double reward = 0.0;
    bool terminated = false, truncated = false;
    if (done) {
      result_ = episode_->Finish();
      reward = result_->success ? 1.0 : 0.0;
      truncated = episode_->timed_out();
      terminated = !truncated;
      info["success"] = result_->success;
      info["outcome"] = result_->outcome;
      info["reason"] = result_->reason;
      info["metrics"] = result_->metrics;
    }
    return py::make_tuple(ToDict(history_->Build()), reward, terminated, truncated, info);
  }

  void Close() {
    episode_.reset();
    result_.reset();
  }
  [[nodiscard]] std::string task() const { return task_->name(); }
  [[nodiscard]] double max_seconds() const { return task_->max_seconds(); }
  [[nodiscard]] py::list observation_keys() const {
    return KeyDocs(policy::ObservationKeys(spec_));
  }
  [[nodiscard]] int horizon() const { return spec_.horizon; }
  [[nodiscard]] py::dict Context() const {
    if (!episode_) throw std::logic_error("Env.context before Env.reset");
    policy::ArrayMap copy = context_;
    return ToDict(std::move(copy));
  }

 private:
  std::unique_ptr<tasks::Task> task_;
  std::uint64_t seed_;
  policy::ObsSpec spec_;
  std::unique_ptr<policy::ObsHistory> history_;
  std::unique_ptr<EnvPolicy> policy_;
  tasks::RunOptions options_;
  std::unique_ptr<tasks::Episode> episode_;
  std::optional<tasks::EpisodeResult> result_;
  policy::ArrayMap context_;
};

class ReferencePolicy {
 public:
  ReferencePolicy(const std::string& name, const py::kwargs& kw)
      : policy_(tasks::MakeReferencePolicy(name)) {
    for (const auto& [k, v] : kw) policy_->params().Set(py::str(k), v.cast<double>());
  }
  void Reset(std::uint64_t seed) { policy_->Reset(seed); }
  py::array Act(const py::dict& obs, const py::dict& context) {
    view_.Set(FromDict("obs", obs), FromDict("context", context));
    return ToNumpy(policy::ActionsToArray(policy_->Act(view_.obs())));
  }
  [[nodiscard]] std::string name() const { return policy_->name(); }
  [[nodiscard]] bool wants_depth() const { return policy_->wants_depth(); }

 private:
  std::unique_ptr<tasks::Policy> policy_;
  policy::ObservationView view_;
};

}  // namespace

PYBIND11_MODULE(omniumi, m) {
  m.doc() = "omniumi: the OmniUMI digital twin's tasks and reference policies (numpy in/out)";
  py::register_exception<core::UserError>(m, "UserError", PyExc_ValueError);
  py::register_exception<sim::MujocoError>(m, "MujocoError", PyExc_RuntimeError);
  m.attr("SPEC_VERSION") = policy::kSpecVersion;
  m.attr("ACTION_DIM") = tasks::kActionDim;
  m.def(
      "tasks",
      [] {
        py::list out;
        for (const auto& t : tasks::ListTasks()) out.append(py::make_tuple(t.name, t.doc));
        return out;
      },
      "Task names and descriptions.");
  m.def(
      "policies",
      [] {
        py::list out;
        for (const auto& p : tasks::ReferencePolicies())
          out.append(py::make_tuple(p.name, p.task, p.doc));
        return out;
      },
      "Reference policies: (name, task, description).");
  m.def(
      "observation_keys",
      [](const py::kwargs& kw) {
        policy::ObsSpec s;
        for (const auto& [k, v] : kw) {
          const std::string key = py::str(k);
          if (!IsSpecKey(key)) throw core::UserError("observation_keys: unknown option " + key);
          SetSpec(&s, key, v);
        }
        return KeyDocs(policy::ObservationKeys(s));
      },
      "Observation keys of one step (name, dtype, shape, doc) for spec options "
      "(obs_horizon, rgb, depth, tactile_z, tactile_markers).");
  m.def("context_keys", [] { return KeyDocs(policy::ContextKeys()); });

  py::class_<Env>(m, "Env",
                  "A task episode, gymnasium style: reset(seed) -> (obs, info); "
                  "step(action[13] or chunk[N,13]) -> (obs, reward, terminated, truncated, "
                  "info). kwargs: task parameters and spec options (obs_horizon, rgb, depth, "
                  "tactile_z, tactile_markers).")
      .def(py::init<const std::string&, std::uint64_t, const std::string&, const py::kwargs&>(),
           py::arg("task"), py::arg("seed") = 0, py::arg("gl") = "osmesa")
      .def("reset", &Env::Reset, py::arg("seed") = py::none())
      .def("step", &Env::Step, py::arg("action"))
      .def("close", &Env::Close)
      .def_property_readonly("task", &Env::task)
      .def_property_readonly("max_seconds", &Env::max_seconds)
      .def_property_readonly("horizon", &Env::horizon)
      .def_property_readonly("context", &Env::Context,
                             "The episode's calibration (T_base_start, T_tcp_depth, ...)")
      .def("observation_keys", &Env::observation_keys);

  py::class_<ReferencePolicy>(m, "ReferencePolicy",
                              "A built-in reference policy acting on spec observations: "
                              "act(obs, context) -> actions [N, 13] float64.")
      .def(py::init<const std::string&, const py::kwargs&>(), py::arg("name"))
      .def("reset", &ReferencePolicy::Reset, py::arg("seed"))
      .def("act", &ReferencePolicy::Act, py::arg("obs"), py::arg("context"))
      .def_property_readonly("name", &ReferencePolicy::name)
      .def_property_readonly("wants_depth", &ReferencePolicy::wants_depth);
}
