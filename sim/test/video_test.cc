#include "sim/video.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

namespace seekbench::sim {
namespace {

std::vector<char> ReadFile(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>()};
}

// The top-level atom types of an MP4 file, in order.
std::vector<std::string> TopLevelAtoms(const std::vector<char>& b) {
  std::vector<std::string> types;
  for (std::size_t at = 0; at + 8 <= b.size();) {
    std::uint64_t size = 0;
    for (int i = 0; i < 4; ++i) size = (size << 8) | static_cast<std::uint8_t>(b[at + i]);
    if (size == 1) {
      size = 0;
      for (int i = 0; i < 8; ++i) size = (size << 8) | static_cast<std::uint8_t>(b[at + 8 + i]);
    }
    types.emplace_back(&b[at + 4], 4);
    if (size < 8) break;
    at += size;
  }
  return types;
}

RgbImage Frame(int width, int height, int k) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.data.resize(static_cast<std::size_t>(width) * height * 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &image.data[(static_cast<std::size_t>(y) * width + x) * 3];
      p[0] = static_cast<std::uint8_t>((x + 4 * k) * 3);
      p[1] = static_cast<std::uint8_t>(y * 4);
      p[2] = static_cast<std::uint8_t>(k * 10);
    }
  }
  return image;
}

TEST(VideoWriterTest, WritesH264WithTheIndexFirstThatDecodes) {
  const std::string path = ::testing::TempDir() + "/video_test.mp4";
  std::filesystem::remove(path);
  {
    VideoWriter video(path, 10.0, 96, 64);
    for (int k = 0; k < 25; ++k) video.Add(Frame(96, 64, k));
    EXPECT_EQ(video.frames(), 25);
    video.Close();
  }
  const std::vector<char> bytes = ReadFile(path);
  const std::vector<std::string> atoms = TopLevelAtoms(bytes);
  ASSERT_FALSE(atoms.empty());
  EXPECT_EQ(atoms.front(), "ftyp");
  const auto moov = std::find(atoms.begin(), atoms.end(), "moov");
  const auto mdat = std::find(atoms.begin(), atoms.end(), "mdat");
  ASSERT_NE(moov, atoms.end());
  ASSERT_NE(mdat, atoms.end());
  EXPECT_LT(moov - atoms.begin(), mdat - atoms.begin()) << "moov must precede mdat";
  // The sample entry's codec tag is avc1 (H.264), not mp4v.
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_NE(text.find("avc1"), std::string::npos);
  EXPECT_EQ(text.find("mp4v"), std::string::npos);
  // It decodes: every frame, at its size (the chunk offsets were moved with the index).
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  int decoded = 0;
  cv::Mat frame;
  while (capture.read(frame)) {
    EXPECT_EQ(frame.cols, 96);
    EXPECT_EQ(frame.rows, 64);
    ++decoded;
  }
  EXPECT_EQ(decoded, 25);
  // Moving the index again leaves the file as it is.
  MoveMoovFirst(path);
  EXPECT_EQ(ReadFile(path), bytes);
}

TEST(VideoWriterTest, OddSizesAndNonMp4FilesAreErrors) {
  const std::string path = ::testing::TempDir() + "/video_odd.mp4";
  EXPECT_THROW(VideoWriter(path, 10.0, 95, 64), std::invalid_argument);
  const std::string junk = ::testing::TempDir() + "/not_a_video.mp4";
  std::ofstream(junk) << "not a video at all";
  EXPECT_THROW(MoveMoovFirst(junk), std::runtime_error);
}

}  // namespace
}  // namespace seekbench::sim
