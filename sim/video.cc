#include "sim/video.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace seekbench::sim {
namespace {
cv::Mat ToBgr(const RgbImage& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}
}  // namespace

void WritePng(const std::string& path, const RgbImage& image) {
  if (!cv::imwrite(path, ToBgr(image))) throw std::runtime_error("cannot write image " + path);
}

struct VideoWriter::Impl {
  cv::VideoWriter writer;
};

VideoWriter::VideoWriter(const std::string& path, double fps, int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  impl_->writer.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
                     cv::Size(width, height));
  if (!impl_->writer.isOpened())
    throw std::runtime_error("cannot open video " + path + " for writing");
}

VideoWriter::~VideoWriter() { Close(); }

void VideoWriter::Close() {
  if (impl_->writer.isOpened()) impl_->writer.release();
}

void VideoWriter::Add(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("video frame size differs from the video's");
  }
  impl_->writer.write(ToBgr(frame));
  ++frames_;
}

}  // namespace seekbench::sim
