#include "scenes/texture.h"

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/rng.h"

namespace seekbench::scenes {
namespace {

constexpr int kMainWidth = 96;  // the pattern region; swatches fill the rest

cv::Scalar Bgr(const Eigen::Vector3f& c) {
  const auto b = [](float x) { return 255.0 * std::clamp(x, 0.0f, 1.0f); };
  return cv::Scalar(b(c.z()), b(c.y()), b(c.x()));
}

Eigen::Vector3f Mix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float t) {
  return (1 - t) * a + t * b;
}

const Eigen::Vector3f kDark(0.07f, 0.07f, 0.08f), kLight(0.93f, 0.92f, 0.89f),
    kMetal(0.68f, 0.69f, 0.71f);

void DrawPattern(const TextureSpec& s, cv::Mat* img, Rng* rng) {
  cv::Mat& m = *img;
  const int w = m.cols, h = m.rows;
  const cv::Scalar body = Bgr(s.body_rgb), accent = Bgr(s.accent_rgb);
  m.setTo(body);
  if (s.pattern == "plain") {
    // A faint mottling, so even plain surfaces are not perfectly flat.
    for (int k = 0; k < 40; ++k) {
      const cv::Point p(rng->UniformInt(0, w - 1), rng->UniformInt(0, h - 1));
      cv::circle(m, p, rng->UniformInt(2, 6), Bgr(Mix(s.body_rgb, kDark, 0.06f)), cv::FILLED);
    }
  } else if (s.pattern == "stripes") {
    const int n = rng->UniformInt(2, 5);
    const int band = std::max(2, h / (2 * n + 1));
    for (int k = 0; k < n; ++k) {
      const int y = (2 * k + 1) * h / (2 * n + 1);
      cv::rectangle(m, cv::Rect(0, y, w, band), accent, cv::FILLED);
    }
  } else if (s.pattern == "label") {
    const int y0 = h / 4 + rng->UniformInt(-4, 4), y1 = 3 * h / 4 + rng->UniformInt(-4, 4);
    cv::rectangle(m, cv::Rect(0, y0, w, y1 - y0), Bgr(kLight), cv::FILLED);
    cv::rectangle(m, cv::Rect(0, y0, w, 3), accent, cv::FILLED);
    cv::rectangle(m, cv::Rect(0, y1 - 3, w, 3), accent, cv::FILLED);
    std::string word = s.label.empty() ? "seek" : s.label;
    std::transform(word.begin(), word.end(), word.begin(), ::toupper);
    const double scale = std::min(0.6, 1.7 * w / (20.0 * std::max<std::size_t>(word.size(), 1)));
    int base = 0;
    const cv::Size ts = cv::getTextSize(word, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
    cv::putText(m, word, cv::Point(std::max(1, (w - ts.width) / 2), (y0 + y1 + ts.height) / 2),
                cv::FONT_HERSHEY_SIMPLEX, scale, accent, 1, cv::LINE_AA);
  } else if (s.pattern == "logo") {
    const cv::Point c(w / 2 + rng->UniformInt(-10, 10), h / 2 + rng->UniformInt(-6, 6));
    const int r = rng->UniformInt(h / 6, h / 3);
    if (rng->Uniform(0, 1) < 0.5) {
      cv::circle(m, c, r, accent, cv::FILLED);
      cv::circle(m, c, r / 2, body, cv::FILLED);
    } else {
      std::vector<cv::Point> tri = {{c.x, c.y - r}, {c.x - r, c.y + r}, {c.x + r, c.y + r}};
      cv::fillConvexPoly(m, tri, accent);
    }
  } else if (s.pattern == "dots") {
    const int step = rng->UniformInt(10, 16);
    for (int y = step / 2; y < h; y += step) {
      for (int x = (y / step) % 2 ? step : step / 2; x < w; x += step) {
        cv::circle(m, cv::Point(x, y), step / 4 + 1, accent, cv::FILLED);
      }
    }
  } else if (s.pattern == "checker") {
    const int step = rng->UniformInt(8, 16);
    for (int y = 0; y < h; y += step) {
      for (int x = 0; x < w; x += step) {
        if (((x + y) / step) % 2) cv::rectangle(m, cv::Rect(x, y, step, step), accent, cv::FILLED);
      }
    }
  } else if (s.pattern == "grain") {
    for (int k = 0; k < 14; ++k) {
      const int y = rng->UniformInt(0, h - 1);
      const float t = static_cast<float>(rng->Uniform(0.08, 0.25));
      cv::line(m, cv::Point(0, y), cv::Point(w - 1, y + rng->UniformInt(-6, 6)),
               Bgr(Mix(s.body_rgb, kDark, t)), rng->UniformInt(1, 2), cv::LINE_AA);
    }
  } else {
    throw std::invalid_argument("unknown texture pattern '" + s.pattern + "'");
  }
}

}  // namespace

Paint PaintFromName(const std::string& name) {
  if (name == "main") return Paint::kMain;
  if (name == "accent") return Paint::kAccent;
  if (name == "dark") return Paint::kDark;
  if (name == "light") return Paint::kLight;
  if (name == "metal") return Paint::kMetal;
  throw std::invalid_argument("unknown paint '" + name + "'");
}

void PaintRect(Paint p, Eigen::Vector2f* uv0, Eigen::Vector2f* uv1) {
  const float u_main = static_cast<float>(kMainWidth) / kTextureWidth;
  if (p == Paint::kMain) {
    *uv0 = {0.0f, 0.0f};
    *uv1 = {u_main, 1.0f};
    return;
  }
  // Swatch k of 4 in the right column; map the whole part to its centre.
  const int k = static_cast<int>(p) - 1;
  // Rows are stored bottom-up (MuJoCo's first row is v = 0), so swatch k, drawn k-th from
  // the top, sits at v = 1 - (k + 0.5) / 4.
  const Eigen::Vector2f c(0.5f * (u_main + 1.0f), 1.0f - (k + 0.5f) / 4.0f);
  *uv0 = *uv1 = c;
}

const std::vector<std::string>& PatternNames() {
  static const std::vector<std::string> kNames = {"plain", "stripes", "label", "logo",
                                                  "dots",  "checker", "grain"};
  return kNames;
}

std::vector<std::uint8_t> DrawTexture(const TextureSpec& spec) {
  Rng rng(spec.seed);
  cv::Mat img(kTextureHeight, kTextureWidth, CV_8UC3);
  cv::Mat main = img(cv::Rect(0, 0, kMainWidth, kTextureHeight));
  DrawPattern(spec, &main, &rng);
  const Eigen::Vector3f swatch[4] = {spec.accent_rgb, kDark, kLight, kMetal};
  const int sw = kTextureWidth - kMainWidth, sh = kTextureHeight / 4;
  for (int k = 0; k < 4; ++k) {
    img(cv::Rect(kMainWidth, k * sh, sw, sh)).setTo(Bgr(swatch[k]));
  }
  cv::Mat rgb, upright;
  cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
  cv::flip(rgb, upright, 0);  // bottom row first
  rgb = upright;
  return std::vector<std::uint8_t>(rgb.data, rgb.data + rgb.total() * 3);
}

std::string ToMujocoTexture(const std::vector<std::uint8_t>& rgb, int width, int height) {
  std::string out(8 + rgb.size(), '\0');
  std::memcpy(out.data(), &width, 4);
  std::memcpy(out.data() + 4, &height, 4);
  std::memcpy(out.data() + 8, rgb.data(), rgb.size());
  return out;
}

}  // namespace seekbench::scenes
