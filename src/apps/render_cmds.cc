#include "apps/render_cmds.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/files.h"
#include "core/status.h"
#include "sensors/tactile_image.h"
#include "sim/cameras.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_models.h"
#include "sim/twin.h"

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;
using core::UserError;

void WritePng(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("PNG encoding failed");
  WriteFileAtomically("--out", path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

sim::SensorProfile Profile(const std::string& path) {
  return sim::LoadSensorProfile(path.empty() ? sim::DefaultSensorProfilePath() : path);
}

// Applies --width/--height to the profile's cameras. Depth keeps its horizontal field of view.
void Resize(sim::SensorProfile* p, int width, int height, const std::string& camera) {
  if ((width > 0) != (height > 0)) throw UserError("--width and --height go together");
  if (width <= 0) return;
  if (camera == "fisheye") {
    p->fisheye.width = width, p->fisheye.height = height;
  } else if (camera == "depth") {
    auto& in = p->depth.intrinsics;
    const double s = static_cast<double>(width) / in.width;
    in.f *= s;
    in.cx = (in.cx + 0.5) * s - 0.5;
    in.cy = (in.cy + 0.5) * height / in.height - 0.5;
    in.width = width, in.height = height;
  }
}

cv::Mat RgbToBgr(const std::vector<unsigned char>& rgb, int w, int h) {
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(h, w, CV_8UC3, const_cast<unsigned char*>(rgb.data())), bgr,
               cv::COLOR_RGB2BGR);
  return bgr;
}

std::string PreviewPath(const std::string& out) {
  fs::path p(out);
  return (p.parent_path() / (p.stem().string() + ".preview.png")).string();
}

}  // namespace

int CmdRender(const RenderArgs& a) {
  if (fs::path(a.out).extension() != ".png") throw UserError("--out: expected a .png file name");
  RequireParentDirectory("--out", a.out);
  const sim::GlBackend backend = sim::ParseGlBackend(a.gl);
  const sim::RenderSettings settings = sim::RenderSettings::Preset(a.quality);
  sim::SensorProfile profile = Profile(a.profile);
  Resize(&profile, a.width, a.height, a.camera);
  const sim::SceneConfig cfg = sim::ResolveScene(a.scene);
  sim::Twin twin(cfg, sim::Twin::Options::WithSeed(a.seed));
  if (a.camera == "tactile") {
    if (a.width > 0) throw UserError("--width/--height: the tactile image is 320 x 240");
    const sensors::ElasticMarkerModel gel{sensors::ElasticMarkerModel::Spec{}};
    sim::SimTactileSensor pad(twin.model(), twin.data(), "pad_left_geom", "pad_left", gel,
                              cfg.mjcf_path);
    twin.Run(a.at);
    sensors::MarkerField dm;
    const auto st = pad.Read(twin.data()->time, dm.data());
    if (!st.ok()) throw std::runtime_error(std::string("tactile: ") + st.message());
    cv::Mat img;
    sensors::RenderTactileImage(gel, dm, pad.depth(), sensors::TactileImageSpec{}, &img);
    WritePng(a.out, img);
    std::printf("tactile (left pad, %.2f N pressing, ||dm|| %.2f mm) at t = %.3f s: %s (%d x %d)\n",
                pad.normal_force(), 1e3 * dm.norm(), twin.data()->time, a.out.c_str(), img.cols,
                img.rows);
    return 0;
  }
  sim::Renderer renderer(twin.model(), backend, settings);
  twin.Run(a.at);
  mjData* d = twin.data();
  if (a.camera == "fisheye") {
    sim::SimFisheyeCamera cam(&renderer, d, "fisheye_mount", profile.fisheye, cfg.mjcf_path);
    std::vector<unsigned char> rgb(static_cast<size_t>(cam.width() * cam.height() * 3));
    hal::ImageView v{cam.width(), cam.height(), 3, rgb.data(), nullptr};
    const auto st = cam.Grab(d->time, &v);
    if (!st.ok()) throw std::runtime_error(st.message());
    WritePng(a.out, RgbToBgr(rgb, cam.width(), cam.height()));
    const auto& kb = cam.intrinsics();
    std::printf(
        "fisheye %d x %d (Kannala-Brandt f %.2f px, c (%.2f, %.2f), %zu cube faces, atlas %d x "
        "%d) at t = %.3f s: %s\n",
        kb.width, kb.height, kb.fx, kb.cx, kb.cy, cam.remap().faces.size(), cam.remap().atlas_width,
        cam.remap().atlas_height, d->time, a.out.c_str());
  } else if (a.camera == "depth") {
    sim::SimDepthCamera cam(&renderer, d, "depth_mount", profile.depth, a.seed, 0, cfg.mjcf_path);
    cv::Mat depth(cam.height(), cam.width(), CV_32F);
    hal::ImageView v{cam.width(), cam.height(), 1, nullptr, depth.ptr<float>()};
    const auto st = cam.Grab(d->time, &v);
    if (!st.ok()) throw std::runtime_error(st.message());
    cv::Mat mm;
    depth.convertTo(mm, CV_16U, 1000.0);  // saturates at 65.535 m; 0 stays invalid
    const auto& n = profile.depth.noise;
    cv::Mat scaled, preview;
    depth.convertTo(scaled, CV_8U, 255.0 / (n.max_range - n.min_range),
                    -255.0 * n.min_range / (n.max_range - n.min_range));
    cv::applyColorMap(scaled, preview, cv::COLORMAP_TURBO);
    preview.setTo(cv::Scalar(0, 0, 0), depth == 0.0f);
    const std::string prev = PreviewPath(a.out);
    WritePng(a.out, mm);
    WritePng(prev, preview);
    const int valid = cv::countNonZero(depth);
    double lo = 0, hi = 0;
    cv::minMaxLoc(depth, nullptr, &hi);
    cv::minMaxLoc(depth, &lo, nullptr, nullptr, nullptr, depth > 0.0f);
    std::printf(
        "depth %d x %d (f %.1f px, range %.2f-%.2f m, noise %s) at t = %.3f s: %s (16-bit mm), %s "
        "(preview); valid %.1f %%, %.3f-%.3f m\n",
        cam.width(), cam.height(), profile.depth.intrinsics.f, n.min_range, n.max_range,
        n.enabled ? "on" : "off", d->time, a.out.c_str(), prev.c_str(),
        100.0 * valid / (cam.width() * cam.height()), lo, hi);
  } else if (a.camera == "third") {
    const int w = a.width > 0 ? a.width : 640, h = a.height > 0 ? a.height : 480;
    sim::ThirdPersonCamera cam(&renderer, d, w, h);
    std::vector<unsigned char> rgb(static_cast<size_t>(w * h * 3));
    hal::ImageView v{w, h, 3, rgb.data(), nullptr};
    const auto st = cam.Grab(d->time, &v);
    if (!st.ok()) throw std::runtime_error(st.message());
    WritePng(a.out, RgbToBgr(rgb, w, h));
    std::printf("third-person %d x %d at t = %.3f s: %s\n", w, h, d->time, a.out.c_str());
  } else {
    throw UserError("--camera: unknown camera '" + a.camera +
                    "' (expected fisheye, depth, tactile or third)");
  }
  return 0;
}

int CmdPerfRender(const PerfRenderArgs& a) {
  if (!a.json.empty()) RequireParentDirectory("--json", a.json);
  const sim::GlBackend backend = sim::ParseGlBackend(a.gl);
  const sim::RenderSettings settings = sim::RenderSettings::Preset(a.quality);
  sim::SensorProfile profile = Profile(a.profile);
  Resize(&profile, a.width, a.height, "fisheye");
  const int w = profile.fisheye.width, h = profile.fisheye.height;
  const sim::SceneConfig cfg = sim::ResolveScene(a.scene);
  sim::Twin twin(cfg, sim::Twin::Options::WithSeed(0));
  twin.Run(0.1);
  mjData* d = twin.data();
  sim::Renderer renderer(twin.model(), backend, settings);
  sim::SimFisheyeCamera fisheye(&renderer, d, "fisheye_mount", profile.fisheye, cfg.mjcf_path);
  sim::DepthProfile depth_profile = profile.depth;
  sim::SimDepthCamera depth(&renderer, d, "depth_mount", depth_profile, 0, 0, cfg.mjcf_path);
  // The same cameras on the plain path (every geom in every view, lit), and the raw baseline.
  sim::RenderSettings plain_settings = settings;
  plain_settings.lean = false;
  sim::Renderer plain(twin.model(), backend, plain_settings);
  sim::SimFisheyeCamera plain_fisheye(&plain, d, "fisheye_mount", profile.fisheye, cfg.mjcf_path);
  sim::SimDepthCamera plain_depth(&plain, d, "depth_mount", depth_profile, 0, 0, cfg.mjcf_path);
  const sensors::ElasticMarkerModel gel{sensors::ElasticMarkerModel::Spec{}};
  sim::SimTactileSensor pad(twin.model(), d, "pad_left_geom", "pad_left", gel, cfg.mjcf_path);
  std::vector<unsigned char> rgb(static_cast<size_t>(w * h * 3));
  std::vector<float> z(static_cast<size_t>(depth.width() * depth.height()));
  hal::ImageView rgb_view{w, h, 3, rgb.data(), nullptr};
  hal::ImageView depth_view{depth.width(), depth.height(), 1, nullptr, z.data()};
  cv::Mat tactile;
  sensors::MarkerField dm;

  // Raw baseline: one plain pinhole view of the same output size (MuJoCo's mjr_render as is).
  sim::PinholeView raw;
  sim::OpenCvCameraPose(d, mj_name2id(twin.model(), mjOBJ_CAMERA, "fisheye_mount"),
                        &raw.R_world_cam, &raw.p_world);
  raw.w = w, raw.h = h;
  raw.u1 = static_cast<double>(w) / h;
  raw.u0 = -raw.u1;
  plain.CheckFits(w, h, "raw pinhole");
  const auto raw_frame = [&] {
    plain.UpdateScene(d, true);
    plain.Draw(raw, h);
    plain.Read(w, h, rgb.data(), nullptr);
  };
  const auto time_fps = [&](const char* name, const std::function<void()>& frame) {
    for (int i = 0; i < 5; ++i) frame();  // warm-up (shader compilation, caches)
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < a.frames; ++i) frame();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double fps = a.frames / s;
    std::fprintf(stderr, "perf render: %-16s %8.1f fps (%d frames)\n", name, fps, a.frames);
    return fps;
  };
  const double raw_fps = time_fps("raw", raw_frame);
  const double fish_fps = time_fps("fisheye", [&] { (void)fisheye.Grab(d->time, &rgb_view); });
  const double depth_fps = time_fps("depth", [&] { (void)depth.Grab(d->time, &depth_view); });
  const double plain_fish_fps =
      time_fps("fisheye (plain)", [&] { (void)plain_fisheye.Grab(d->time, &rgb_view); });
  const double plain_depth_fps =
      time_fps("depth (plain)", [&] { (void)plain_depth.Grab(d->time, &depth_view); });
  const double tactile_fps = time_fps("tactile", [&] {
    (void)pad.Read(d->time, dm.data());
    sensors::RenderTactileImage(gel, dm, pad.depth(), sensors::TactileImageSpec{}, &tactile);
  });
  nlohmann::json j;
  j["scene"] = cfg.name;
  j["gl"] = sim::GlBackendName(backend);
  j["gl_renderer"] = renderer.gl_description();
  j["quality"] = a.quality;
  j["width"] = w;
  j["height"] = h;
  j["frames"] = a.frames;
  j["lean"] = settings.Lean();
  j["fisheye"] = {{"fps", fish_fps},
                  {"plain_fps", plain_fish_fps},
                  {"faces", fisheye.remap().faces.size()},
                  {"atlas", {fisheye.remap().atlas_width, fisheye.remap().atlas_height}}};
  j["depth"] = {{"fps", depth_fps},
                {"plain_fps", plain_depth_fps},
                {"width", depth.width()},
                {"height", depth.height()}};
  j["tactile"] = {{"fps", tactile_fps}, {"width", tactile.cols}, {"height", tactile.rows}};
  j["raw_pinhole"] = {{"fps", raw_fps}};
  j["fisheye_cost_ratio"] = raw_fps / fish_fps;
  const std::string text = j.dump(2) + "\n";
  if (!a.json.empty()) WriteFileAtomically("--json", a.json, text);
  std::printf(
      "render %d x %d (%s, %s): fisheye %.1f fps (plain %.1f), depth %.1f fps (plain %.1f; %d x "
      "%d), tactile %.1f fps, raw pinhole %.1f fps; fisheye costs %.2fx a raw render\n",
      w, h, sim::GlBackendName(backend), a.quality.c_str(), fish_fps, plain_fish_fps, depth_fps,
      plain_depth_fps, depth.width(), depth.height(), tactile_fps, raw_fps, raw_fps / fish_fps);
  if (!a.json.empty()) std::printf("written: %s\n", a.json.c_str());
  return 0;
}

void RegisterRenderCommand(CLI::App* app, Commands* commands) {
  auto rn = std::make_shared<RenderArgs>();
  auto* render = app->add_subcommand(
      "render", "Render one camera image of a scene offscreen (PNG; depth as 16-bit millimetres)");
  render->add_option("--scene", rn->scene, "Scene name (see 'omniumi list') or .yaml/.xml path")
      ->required();
  render->add_option("--camera", rn->camera, "fisheye | depth | tactile | third")
      ->check(CLI::IsMember({"fisheye", "depth", "tactile", "third"}))
      ->default_val("fisheye");
  render->add_option("--out", rn->out, "Output .png (depth also writes NAME.preview.png)")
      ->required();
  render->add_option("--width", rn->width, "Image width (default: the sensor profile's)")
      ->check(CLI::PositiveNumber);
  render->add_option("--height", rn->height, "Image height (with --width)")
      ->check(CLI::PositiveNumber);
  render->add_option("--at", rn->at, "Simulated time before the frame (s)")
      ->default_val(0.5)
      ->check(CLI::NonNegativeNumber);
  render->add_option("--seed", rn->seed, "Random seed (hand motion, depth noise)")->default_val(0);
  render->add_option("--gl", rn->gl, "OpenGL backend: osmesa (software) or egl")
      ->default_val("osmesa");
  render->add_option("--quality", rn->quality, "fast (default) or quality (shadows, 4x MSAA)")
      ->default_val("fast");
  render->add_option("--profile", rn->profile,
                     "Sensor profile YAML (default models/sensors/default.yaml)");
  commands->emplace_back(render, [rn] { return CmdRender(*rn); });
}

void RegisterPerfRenderCommand(CLI::App* app, Commands* commands) {
  auto pr = std::make_shared<PerfRenderArgs>();
  auto* perf_render = app->add_subcommand(
      "render",
      "Frames per second of the fisheye, depth and tactile images vs a raw MuJoCo render");
  perf_render->add_option("--scene", pr->scene, "Scene with the handheld device's cameras")
      ->default_val("handheld_block");
  perf_render->add_option("--json", pr->json, "Write the results as JSON");
  perf_render->add_option("--frames", pr->frames, "Frames timed per camera (after 5 warm-up)")
      ->default_val(200)
      ->check(CLI::Range(1, 100000));
  perf_render->add_option("--width", pr->width, "Fisheye width (default: the profile's)")
      ->check(CLI::PositiveNumber);
  perf_render->add_option("--height", pr->height, "Fisheye height (with --width)")
      ->check(CLI::PositiveNumber);
  perf_render->add_option("--gl", pr->gl, "osmesa or egl")->default_val("osmesa");
  perf_render->add_option("--quality", pr->quality, "fast or quality")->default_val("fast");
  perf_render->add_option("--profile", pr->profile, "Sensor profile YAML");
  commands->emplace_back(perf_render, [pr] { return CmdPerfRender(*pr); });
}

}  // namespace omniumi::app
