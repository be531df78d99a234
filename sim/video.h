#pragma once
/// Writing rendered frames: PNG stills and MP4 videos (OpenCV's FFmpeg backend).

#include <memory>
#include <string>

#include "core/types.h"

namespace seekbench::sim {

/// @throws std::runtime_error if the file cannot be written.
void WritePng(const std::string& path, const RgbImage& image);

class VideoWriter {
 public:
  /// Opens `path` (.mp4, MPEG-4 part 2). @throws std::runtime_error if it cannot be opened.
  VideoWriter(const std::string& path, double fps, int width, int height);
  ~VideoWriter();
  /// @throws std::invalid_argument if the frame size differs from the video's.
  void Add(const RgbImage& frame);
  /// Finishes the file (also done by the destructor).
  void Close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_, frames_{0};
};

}  // namespace seekbench::sim
