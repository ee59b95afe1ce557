#pragma once
// Episode videos through OpenCV's VideoWriter (FFmpeg backend): frames go to a temporary sibling
// file that Commit() renames into place, so a failed run never leaves a truncated video.

#include <memory>
#include <string>

namespace cv {
class VideoWriter;
}

namespace omniumi::sim {

class VideoRecorder {
 public:
  // path must end in .mp4 (H.264, which browsers play; MPEG-4 part 2 where FFmpeg has no H.264
  // encoder), .webm (VP8, twice as slow to encode) or .avi (Motion JPEG); core::UserError if it
  // does not
  // or if the writer cannot open.
  VideoRecorder(const std::string& path, double fps, int width, int height);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // rgb: width x height x 3, top-down rows.
  void Write(const unsigned char* rgb);
  // Closes the file and renames it to the final path; core::UserError if that fails.
  void Commit();
  [[nodiscard]] long frames() const { return frames_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  int w_, h_;
  long frames_ = 0;
  bool committed_ = false;
  std::unique_ptr<cv::VideoWriter> writer_;
};

}  // namespace omniumi::sim
