#include "tasks/episode_perf.h"

#include <chrono>
#include <vector>

#include "sim/model.h"
#include "sim/physics_state.h"

namespace omniumi::tasks {

namespace {

// A policy that reads both images of every control period before the wrapped one acts.
class ImageReader final : public Policy {
 public:
  explicit ImageReader(Policy& inner) : inner_(inner) {}
  [[nodiscard]] std::string name() const override { return inner_.name(); }
  void Reset(std::uint64_t seed) override { inner_.Reset(seed); }
  ActionChunk Act(const TaskObservation& obs) override {
    Read(obs);
    return inner_.Act(obs);
  }
  void See(const TaskObservation& obs) override {
    Read(obs);
    if (inner_.observes_every_step()) inner_.See(obs);
  }
  [[nodiscard]] bool wants_depth() const override { return true; }
  [[nodiscard]] bool wants_fisheye() const override { return true; }
  [[nodiscard]] bool observes_every_step() const override { return true; }
  [[nodiscard]] std::string failure() const override { return inner_.failure(); }
  void End() override { inner_.End(); }
  [[nodiscard]] double control_hz() const override { return inner_.control_hz(); }
  [[nodiscard]] long checksum() const { return checksum_; }

 private:
  void Read(const TaskObservation& obs) {
    if (obs.fisheye != nullptr && !obs.fisheye->rgb().empty()) checksum_ += obs.fisheye->rgb()[0];
    if (obs.depth != nullptr && !obs.depth->depth().empty())
      checksum_ += static_cast<long>(obs.depth->depth()[0] > 0.0f);
  }
  Policy& inner_;
  long checksum_ = 0;
};

}  // namespace

EpisodePerf MeasureEpisode(Task& task, Policy& inner, std::uint64_t seed, const RunOptions& options,
                           bool reads_images, bool warm) {
  ImageReader reader(inner);
  Policy& policy = reads_images ? static_cast<Policy&>(reader) : inner;
  EpisodePerf perf;
  sim::RendererPool pool;
  RunOptions timed = options;
  timed.stages = &perf.stages;
  timed.before_physics_step = nullptr;
  if (warm && timed.renderers == nullptr) timed.renderers = &pool;

  // The same episode again, recording what each mj_step started from (not timed): after the
  // timed run when cold, before it when warm.
  std::vector<sim::PhysicsState> states;
  sim::ModelPtr model;
  RunOptions rec = options;
  rec.renderers = timed.renderers;
  rec.stages = nullptr;
  rec.film_cameras.clear();
  rec.video.clear();
  rec.before_physics_step = [&](const mjModel* m, const mjData* d) {
    if (!model) model = sim::CopyModel(*m);
    states.push_back(sim::PhysicsState::Take(m, d));
  };
  if (!warm) perf.result = task.Run(policy, seed, timed);
  task.Run(policy, seed, rec);
  if (warm) perf.result = task.Run(policy, seed, timed);
  perf.ticks = static_cast<long>(states.size());
  if (!model) return perf;

  const sim::DataPtr d = sim::MakeData(model.get());
  using Clock = std::chrono::steady_clock;
  Clock::duration stepping{};
  for (const auto& s : states) {
    s.Restore(model.get(), d.get());
    const auto t0 = Clock::now();
    mj_step(model.get(), d.get());
    stepping += Clock::now() - t0;
  }
  perf.bare_physics_s = std::chrono::duration<double>(stepping).count();
  return perf;
}

}  // namespace omniumi::tasks
