#include "sim/video.h"

#include <unistd.h>

#include <filesystem>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/atomic_file.h"
#include "core/status.h"

namespace omniumi::sim {

using core::UserError;

VideoRecorder::VideoRecorder(const std::string& path, double fps, int width, int height)
    : path_(path), w_(width), h_(height) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string ext = p.extension().string();
  int fourcc = 0;
  if (ext == ".webm") {
    fourcc = cv::VideoWriter::fourcc('V', 'P', '8', '0');  // plays in every browser
  } else if (ext == ".mp4") {
    fourcc = cv::VideoWriter::fourcc('a', 'v', 'c', '1');  // H.264: browsers play it
  } else if (ext == ".avi") {
    fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  } else {
    throw UserError("--video " + path + ": expected a .webm, .mp4 or .avi file name");
  }
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UserError("--video " + path + ": directory " + dir.string() + " does not exist");
  // (Appended piecewise: GCC 12 at -O3 warns falsely on "." + std::string, -Wrestrict.)
  std::string name = ".";
  name.append(p.stem().string()).append(".partial-").append(std::to_string(getpid())).append(ext);
  tmp_ = (dir / name).string();
  writer_ = std::make_unique<cv::VideoWriter>();
  bool open = writer_->open(tmp_, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height), true);
  if (!open && ext == ".mp4")  // an FFmpeg without an H.264 encoder: MPEG-4 part 2
    open = writer_->open(tmp_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
                         cv::Size(width, height), true);
  if (!open)
    throw UserError("--video " + path + ": OpenCV's FFmpeg writer cannot open " + tmp_ +
                    " (run scripts/install-deps; is the directory writable?)");
}

VideoRecorder::~VideoRecorder() {
  if (committed_) return;
  writer_->release();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void VideoRecorder::Write(const unsigned char* rgb) {
  const cv::Mat in(h_, w_, CV_8UC3, const_cast<unsigned char*>(rgb));
  cv::Mat bgr;
  cv::cvtColor(in, bgr, cv::COLOR_RGB2BGR);
  writer_->write(bgr);
  ++frames_;
}

void VideoRecorder::Commit() {
  writer_->release();
  std::error_code ec;
  if (frames_ == 0) {
    std::filesystem::remove(tmp_, ec);
    throw UserError("--video " + path_ + ": no frames were recorded");
  }
  std::string why;
  committed_ = true;  // a failed commit has removed the temporary
  if (!core::CommitTemporary(tmp_, path_, &why))
    throw UserError("--video " + path_ + ": cannot move the video into place: " + why);
}

}  // namespace omniumi::sim
