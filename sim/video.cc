#include "sim/video.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"

namespace seekbench::sim {
namespace {
cv::Mat ToBgr(const RgbImage& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}
std::uint64_t ReadBe(const std::vector<char>& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<std::uint8_t>(b[at + i]);
  return v;
}

void WriteBe(std::vector<char>* b, std::size_t at, int bytes, std::uint64_t v) {
  for (int i = bytes - 1; i >= 0; --i, v >>= 8) (*b)[at + i] = static_cast<char>(v & 0xff);
}

struct Atom {
  std::size_t at, size, header;
  std::string type;
};

// The atoms in b[from, to), or throws if they do not tile it.
std::vector<Atom> Atoms(const std::vector<char>& b, std::size_t from, std::size_t to,
                        const std::string& path) {
  std::vector<Atom> out;
  for (std::size_t at = from; at < to;) {
    if (to - at < 8) throw std::runtime_error(path + ": truncated MP4 atom");
    std::uint64_t size = ReadBe(b, at, 4);
    std::size_t header = 8;
    if (size == 1) {
      if (to - at < 16) throw std::runtime_error(path + ": truncated MP4 atom");
      size = ReadBe(b, at + 8, 8);
      header = 16;
    } else if (size == 0) {
      size = to - at;
    }
    if (size < header || size > to - at) throw std::runtime_error(path + ": malformed MP4 atom");
    out.push_back({at, static_cast<std::size_t>(size), header, std::string(&b[at + 4], 4)});
    at += size;
  }
  return out;
}

// Adds `shift` to every chunk offset (stco, co64) inside the container b[from, to).
void ShiftChunkOffsets(std::vector<char>* b, std::size_t from, std::size_t to, std::uint64_t shift,
                       const std::string& path) {
  for (const Atom& a : Atoms(*b, from, to, path)) {
    const std::size_t body = a.at + a.header;
    if (a.type == "trak" || a.type == "mdia" || a.type == "minf" || a.type == "stbl") {
      ShiftChunkOffsets(b, body, a.at + a.size, shift, path);
    } else if (a.type == "stco" || a.type == "co64") {
      const int bytes = a.type == "stco" ? 4 : 8;
      const std::uint64_t n = ReadBe(*b, body + 4, 4);
      if (8 + n * bytes > a.size - a.header)
        throw std::runtime_error(path + ": malformed " + a.type);
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::size_t e = body + 8 + i * bytes;
        const std::uint64_t v = ReadBe(*b, e, bytes) + shift;
        if (bytes == 4 && v > 0xffffffffull)
          throw std::runtime_error(path + ": chunk offset past 4 GiB");
        WriteBe(b, e, bytes, v);
      }
    }
  }
}

}  // namespace

void MoveMoovFirst(const std::string& path) {
  std::vector<char> b;
  {
    std::ifstream is(path, std::ios::binary);
    if (!is) throw std::runtime_error("cannot read video " + path);
    b.assign(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
  }
  const std::vector<Atom> top = Atoms(b, 0, b.size(), path);
  int moov = -1, mdat = -1;
  for (int i = 0; i < static_cast<int>(top.size()); ++i) {
    if (top[i].type == "moov" && moov < 0) moov = i;
    if (top[i].type == "mdat" && mdat < 0) mdat = i;
  }
  if (moov < 0 || mdat < 0) throw std::runtime_error(path + ": no moov or mdat atom");
  if (moov < mdat) return;
  // Everything from the first mdat on moves back by the moov's size.
  std::vector<char> moov_bytes(b.begin() + top[moov].at, b.begin() + top[moov].at + top[moov].size);
  ShiftChunkOffsets(&moov_bytes, top[moov].header, moov_bytes.size(), top[moov].size, path);
  const std::string tmp = path + ".faststart";
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    for (int i = 0; i < static_cast<int>(top.size()); ++i) {
      if (i == mdat) os.write(moov_bytes.data(), moov_bytes.size());
      if (i != moov) os.write(&b[top[i].at], top[i].size);
    }
    if (!os) throw std::runtime_error("cannot write video " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

void WritePng(const std::string& path, const RgbImage& image) {
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path(), ToBgr(image))) {
    throw std::runtime_error("cannot write image " + path);
  }
  file.Commit();
}

struct VideoWriter::Impl {
  explicit Impl(const std::string& path) : file(path) {}
  AtomicFile file;
  cv::VideoWriter writer;
};

VideoWriter::VideoWriter(const std::string& path, double fps, int width, int height)
    : impl_(std::make_unique<Impl>(path)),
      path_(impl_->file.temp_path()),
      width_(width),
      height_(height) {
  // H.264 (FFmpeg's libx264 behind OpenCV; yuv420p): what browsers play. Its macroblocks
  // need even sides.
  if (width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("video " + path + ": H.264 needs an even width and height, not " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  impl_->writer.open(path_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps,
                     cv::Size(width, height));
  if (!impl_->writer.isOpened()) {
    throw std::runtime_error("cannot open video " + path +
                             " for writing (H.264: OpenCV's FFmpeg backend with libx264)");
  }
}

VideoWriter::~VideoWriter() {
  if (impl_->writer.isOpened()) impl_->writer.release();  // the AtomicFile removes it
}

void VideoWriter::Close() {
  if (!impl_->writer.isOpened()) return;
  impl_->writer.release();
  MoveMoovFirst(path_);
  impl_->file.Commit();
}

void VideoWriter::Add(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("video frame size differs from the video's");
  }
  impl_->writer.write(ToBgr(frame));
  ++frames_;
}

}  // namespace seekbench::sim
