#pragma once
/// Off-screen rendering of model cameras: RGB, metric depth and instance segmentation.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "core/types.h"
#include "sim/gl_context.h"

namespace seekbench::sim {

/// What one render returns. `segmentation` holds the model geom id per pixel (-1: none).
struct RenderedFrame {
  RgbImage rgb;
  DepthImage depth;  // metric, along the optical axis
  std::vector<std::int32_t> segmentation;
};

struct RenderRequest {
  bool rgb{true};
  bool depth{true};
  bool segmentation{false};
};

class Renderer {
 public:
  /// Creates the GL context and MuJoCo's render context for `m` at width x height (which must
  /// not exceed the model's <visual><global offwidth/offheight>).
  /// @throws std::runtime_error if the backend is unavailable or the size is too large.
  Renderer(const mjModel* m, GlBackend backend, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders model camera `camera_id` at the state in `d`.
  void Render(const mjData* d, int camera_id, const RenderRequest& what, RenderedFrame* out);
  /// Renders from a free camera orbiting `lookat` (MuJoCo's azimuth and elevation, degrees),
  /// for previews; metric depth is as for model cameras.
  void RenderOrbit(const mjData* d, const Eigen::Vector3d& lookat, double distance_m,
                   double azimuth_deg, double elevation_deg, const RenderRequest& what,
                   RenderedFrame* out);
  int width() const { return width_; }
  int height() const { return height_; }
  GlBackend backend() const { return backend_; }

 private:
  void RenderCurrentCamera(const mjData* d, const RenderRequest& what, RenderedFrame* out);

  const mjModel* m_;
  GlBackend backend_;
  int width_, height_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scn_;
  mjvOption opt_;
  mjvCamera cam_;
  mjrContext con_;
  std::vector<unsigned char> rgb_buf_;
  std::vector<float> depth_buf_;
};

}  // namespace seekbench::sim
