// omniumi render / perf render / run --video: real images from every camera, clear errors, and
// nothing half-written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "apps/cli_harness.h"

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;

using Result = testing::CliResult;

Result Cli(const std::vector<std::string>& args) { return testing::RunCliCaptured(args); }

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("render_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // Exit 2, one line naming `needle`, and the directory left empty.
  void ExpectUserError(const Result& r, const std::string& needle) {
    testing::ExpectOneLineUserError(r, needle);
    EXPECT_TRUE(fs::is_empty(dir_)) << "output left behind";
  }
  fs::path dir_;
};

TEST_F(RenderCli, EveryCameraWritesANonBlankPng) {
  for (const char* camera : {"fisheye", "third", "tactile"}) {
    SCOPED_TRACE(camera);
    const std::string out = Path(std::string(camera) + ".png");
    const Result r = Cli({"render", "--scene", "handheld_block", "--camera", camera, "--out", out});
    ASSERT_EQ(r.code, 0) << r.err;
    const cv::Mat img = cv::imread(out, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty());
    cv::Scalar mean, sd;
    cv::meanStdDev(img, mean, sd);
    EXPECT_GT(mean[0] + mean[1] + mean[2], 60.0) << "too dark";
    EXPECT_GT(sd[0] + sd[1] + sd[2], 15.0) << "no structure";
  }
  const cv::Mat fisheye = cv::imread(Path("fisheye.png"), cv::IMREAD_COLOR);
  EXPECT_EQ(fisheye.cols, 224);
  EXPECT_EQ(fisheye.rows, 224);
  EXPECT_EQ(fisheye.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));  // outside the image circle
}

TEST_F(RenderCli, DepthIsSixteenBitMillimetresWithAPreview) {
  const std::string out = Path("depth.png");
  const Result r = Cli({"render", "--scene", "handheld_block", "--camera", "depth", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const cv::Mat mm = cv::imread(out, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mm.type(), CV_16UC1);
  EXPECT_EQ(mm.cols, 320);
  EXPECT_EQ(mm.rows, 240);
  const int valid = cv::countNonZero(mm);
  EXPECT_GT(valid, mm.total() / 4);
  double lo = 0, hi = 0;
  cv::minMaxLoc(mm, nullptr, &hi);
  cv::minMaxLoc(mm, &lo, nullptr, nullptr, nullptr, mm > 0);
  // The device is held 1 m above the floor, looking down.
  EXPECT_GE(lo, 100.0);
  EXPECT_LE(hi, 3000.0);
  EXPECT_GT(hi, 800.0);
  EXPECT_TRUE(fs::exists(Path("depth.preview.png")));
}

TEST_F(RenderCli, BadInputsAreOneLineErrors) {
  const std::string out = Path("x.png");
  ExpectUserError(Cli({"render", "--scene", "handheld_block", "--gl", "vulkan", "--out", out}),
                  "vulkan");
  ExpectUserError(Cli({"render", "--scene", "handheld_block", "--camera", "sonar", "--out", out}),
                  "sonar");
  ExpectUserError(Cli({"render", "--scene", "handheld_block", "--out", Path("x.jpg")}), ".png");
  ExpectUserError(Cli({"render", "--scene", "handheld_block", "--width", "2000", "--height", "2000",
                       "--out", out}),
                  "exceeds the offscreen buffer");
  ExpectUserError(Cli({"render", "--scene", "handheld_block", "--quality", "ultra", "--out", out}),
                  "ultra");
  const std::string nocam = ::testing::TempDir() + "/nocam_" + std::to_string(::getpid()) + ".xml";
  std::ofstream(nocam)
      << "<mujoco><worldbody><geom type='plane' size='1 1 1'/></worldbody></mujoco>";
  ExpectUserError(Cli({"render", "--scene", nocam, "--out", out}), "fisheye_mount");
  fs::remove(nocam);
  ExpectUserError(Cli({"render", "--scene", "handheld_block", "--out", "/no/such/dir/x.png"}),
                  "/no/such/dir");
}

TEST_F(RenderCli, RunRecordsAVideoAtItsOwnRate) {
  const std::string out = Path("episode.mp4");
  const Result r = Cli({"run", "--scene", "handheld_free", "--seconds", "1", "--video", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("30 frames at 30 fps"), std::string::npos) << r.out;
  cv::VideoCapture cap(out);
  ASSERT_TRUE(cap.isOpened());
  int frames = 0, width = 0;
  cv::Mat f;
  while (cap.read(f)) ++frames, width = f.cols;
  EXPECT_EQ(frames, 30);
  EXPECT_EQ(width, 640);
  // Only the finished video is left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) ++files, (void)e;
  EXPECT_EQ(files, 1);
}

TEST_F(RenderCli, VideoErrorsLeaveNothing) {
  ExpectUserError(
      Cli({"run", "--scene", "handheld_free", "--seconds", "0.1", "--video", Path("episode.gif")}),
      ".mp4");
  ExpectUserError(
      Cli({"run", "--scene", "handheld_free", "--seconds", "0.1", "--video", "/no/dir/e.mp4"}),
      "/no/dir");
}

TEST_F(RenderCli, PerfRenderReportsEveryCameraAndTheRawBaseline) {
  const std::string out = Path("perf.json");
  const Result r = Cli({"perf", "render", "--frames", "3", "--json", out});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  for (const char* cam : {"fisheye", "depth", "tactile", "raw_pinhole"}) {
    ASSERT_TRUE(j.contains(cam)) << cam;
    EXPECT_GT(j[cam]["fps"].get<double>(), 0.0) << cam;
  }
  for (const char* cam : {"fisheye", "depth"})
    EXPECT_GT(j[cam]["plain_fps"].get<double>(), 0.0) << cam << " on the plain path";
  EXPECT_EQ(j["lean"], true);
  EXPECT_EQ(j["width"], 224);
  EXPECT_EQ(j["height"], 224);
  EXPECT_NEAR(j["fisheye_cost_ratio"].get<double>(),
              j["raw_pinhole"]["fps"].get<double>() / j["fisheye"]["fps"].get<double>(), 1e-9);
}

}  // namespace
}  // namespace omniumi::app
