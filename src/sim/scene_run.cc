#include "sim/scene_run.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "core/status.h"
#include "sim/cameras.h"
#include "sim/renderer.h"
#include "sim/sensor_models.h"
#include "sim/twin.h"
#include "sim/video.h"

namespace omniumi::sim {

SceneRunResult RunScene(const SceneConfig& cfg, const SceneRunOptions& o) {
  if (!o.controller.empty() && !cfg.arm)
    throw core::UserError("--controller: scene '" + cfg.name + "' has no arm");
  if (o.video_camera != "third" && o.video_camera != "fisheye")
    throw core::UserError("--video-camera: '" + o.video_camera + "' is not third or fisheye");
  Twin::Options twin_options = Twin::Options::WithSeed(o.seed);
  twin_options.controller = o.controller;
  twin_options.gains = o.gains;
  Twin twin(cfg, twin_options);
  const mjModel* m = twin.model();
  mjData* d = twin.data();

  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<hal::Camera> camera;
  std::unique_ptr<VideoRecorder> video;
  std::vector<unsigned char> frame;
  if (!o.video.empty()) {
    renderer =
        std::make_unique<Renderer>(m, ParseGlBackend(o.gl), RenderSettings::Preset(o.quality));
    if (o.video_camera == "fisheye") {
      camera = std::make_unique<SimFisheyeCamera>(
          renderer.get(), d, "fisheye_mount", LoadSensorProfile(DefaultSensorProfilePath()).fisheye,
          cfg.mjcf_path);
    } else {
      camera = std::make_unique<ThirdPersonCamera>(renderer.get(), d, 640, 480);
    }
    video =
        std::make_unique<VideoRecorder>(o.video, o.video_fps, camera->width(), camera->height());
    frame.resize(static_cast<std::size_t>(camera->width() * camera->height() * 3));
    twin.loop().Add("camera.video", Stage::kRead, o.video_fps, [&](double t, double) {
      hal::ImageView v{camera->width(), camera->height(), 3, frame.data(), nullptr};
      const core::Status st = camera->Grab(t, &v);
      if (st.ok()) video->Write(frame.data());
      return st;
    });
  }

  if (o.log != nullptr) {
    std::ostream& os = *o.log;
    os << "time";
    for (int i = 0; i < m->nq; ++i) os << ",qpos" << i;
    if (twin.FlangePose()) os << ",flange_x,flange_y,flange_z";
    os << "\n";
    os.precision(9);
  }
  const auto write_row = [&](const std::optional<Eigen::Isometry3d>& f) {
    std::ostream& os = *o.log;
    os << d->time;
    for (int i = 0; i < m->nq; ++i) os << ',' << d->qpos[i];
    if (f) {
      os << ',' << f->translation().x() << ',' << f->translation().y() << ','
         << f->translation().z();
    }
    os << '\n';
  };
  SceneRunResult r;
  const auto flange0 = twin.FlangePose();
  if (o.log != nullptr) write_row(flange0);
  double max_drift = 0.0;
  const long total = std::lround(o.seconds / m->opt.timestep);
  long next_report = total / 10;
  const auto wall0 = std::chrono::steady_clock::now();
  twin.Run(o.seconds, [&] {
    const auto flange = twin.FlangePose();  // once a tick, for the log and the drift
    if (o.log != nullptr) write_row(flange);
    if (flange)
      max_drift = std::max(max_drift, (flange->translation() - flange0->translation()).norm());
    if (o.progress && twin.loop().ticks() >= next_report && total >= 10) {
      o.progress(static_cast<double>(twin.loop().ticks()) / static_cast<double>(total), d->time);
      next_report += total / 10;
    }
  });
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (video) {
    video->Commit();
    r.video_frames = video->frames();
  }
  if (cfg.arm) r.controller = o.controller.empty() ? cfg.arm->controller : o.controller;
  r.simulated_s = d->time;
  r.timestep = m->opt.timestep;
  r.ticks = twin.loop().ticks();
  if (flange0) {
    r.max_drift_m = max_drift;
    r.final_drift_m = (twin.FlangePose()->translation() - flange0->translation()).norm();
  }
  r.warnings = twin.warning_count();
  r.warning_summary = twin.warning_summary();
  r.faults = twin.loop().faults();
  r.first_fault = twin.loop().first_fault();
  return r;
}

}  // namespace omniumi::sim
