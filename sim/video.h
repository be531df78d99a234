#pragma once
/// Writing rendered frames: PNG stills and MP4 videos (H.264 through OpenCV's FFmpeg backend,
/// the index first so that browsers play them as they load).

#include <memory>
#include <string>

#include "core/types.h"

namespace seekbench::sim {

/// @throws std::runtime_error if the file cannot be written.
void WritePng(const std::string& path, const RgbImage& image);

/// Rewrites an MP4 file so that its moov atom (the index) comes before its mdat atom (the
/// media data), shifting the chunk offsets (qt-faststart); a file already so is left as it is.
/// @throws std::runtime_error for a file that is not an MP4 or cannot be rewritten.
void MoveMoovFirst(const std::string& path);

class VideoWriter {
 public:
  /// Opens `path` (.mp4, H.264 `avc1`, yuv420p), written at its AtomicFile's temporary name
  /// until Close(). @throws std::invalid_argument for an odd width or height,
  /// std::runtime_error if it cannot be opened.
  VideoWriter(const std::string& path, double fps, int width, int height);
  /// Without Close(), the unfinished video is removed and `path` keeps what it held.
  ~VideoWriter();
  /// @throws std::invalid_argument if the frame size differs from the video's.
  void Add(const RgbImage& frame);
  /// Finishes the file, its moov atom moved before the media data, and puts it at `path`
  /// whole. @throws std::runtime_error if the file cannot be rewritten.
  void Close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;  // the temporary name while writing
  int width_, height_, frames_{0};
};

}  // namespace seekbench::sim
