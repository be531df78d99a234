#include "sim/renderer.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace seekbench::sim {

Renderer::Renderer(const mjModel* m, GlBackend backend, int width, int height)
    : m_(m), backend_(backend), width_(width), height_(height) {
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight) {
    throw std::runtime_error("render size " + std::to_string(width) + "x" + std::to_string(height) +
                             " exceeds the model's offscreen buffer " +
                             std::to_string(m->vis.global.offwidth) + "x" +
                             std::to_string(m->vis.global.offheight));
  }
  gl_ = GlContext::Create(backend, width, height);
  mjv_defaultScene(&scn_);
  mjv_defaultOption(&opt_);
  mjv_defaultCamera(&cam_);
  mjr_defaultContext(&con_);
  mjv_makeScene(m_, &scn_, 4000);
  mjr_makeContext(m_, &con_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    throw std::runtime_error("MuJoCo offscreen framebuffer unavailable");
  }
  rgb_buf_.resize(static_cast<std::size_t>(3) * width * height);
  depth_buf_.resize(static_cast<std::size_t>(width) * height);
}

Renderer::~Renderer() {
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void Renderer::Render(const mjData* d, int camera_id, const RenderRequest& what,
                      RenderedFrame* out) {
  cam_.type = mjCAMERA_FIXED;
  cam_.fixedcamid = camera_id;
  RenderCurrentCamera(d, what, out);
}

void Renderer::RenderOrbit(const mjData* d, const Eigen::Vector3d& lookat, double distance_m,
                           double azimuth_deg, double elevation_deg, const RenderRequest& what,
                           RenderedFrame* out) {
  cam_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam_.lookat[i] = lookat[i];
  cam_.distance = distance_m;
  cam_.azimuth = azimuth_deg;
  cam_.elevation = elevation_deg;
  RenderCurrentCamera(d, what, out);
}

void Renderer::RenderCurrentCamera(const mjData* d, const RenderRequest& what, RenderedFrame* out) {
  gl_->MakeCurrent();
  const mjrRect viewport{0, 0, width_, height_};
  // mjv_updateScene takes a non-const mjData but only reads it.
  mjv_updateScene(m_, const_cast<mjData*>(d), &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  const int w = width_, h = height_;
  if (what.rgb || what.depth) {
    scn_.flags[mjRND_SEGMENT] = 0;
    scn_.flags[mjRND_IDCOLOR] = 0;
    mjr_render(viewport, &scn_, &con_);
    mjr_readPixels(what.rgb ? rgb_buf_.data() : nullptr, what.depth ? depth_buf_.data() : nullptr,
                   viewport, &con_);
    // OpenGL rows start at the bottom; ours start at the top.
    if (what.rgb) {
      out->rgb.width = w;
      out->rgb.height = h;
      out->rgb.data.resize(rgb_buf_.size());
      for (int v = 0; v < h; ++v) {
        std::memcpy(&out->rgb.data[3 * v * w], &rgb_buf_[3 * (h - 1 - v) * w], 3 * w);
      }
    }
    if (what.depth) {
      const double extent = m_->stat.extent;
      const double znear = m_->vis.map.znear * extent, zfar = m_->vis.map.zfar * extent;
      out->depth.width = w;
      out->depth.height = h;
      out->depth.depth_m.resize(depth_buf_.size());
      for (int v = 0; v < h; ++v) {
        const float* src = &depth_buf_[(h - 1 - v) * w];
        float* dst = &out->depth.depth_m[v * w];
        for (int u = 0; u < w; ++u) {
          const double z = src[u];
          dst[u] = z >= 1.0 ? 0.0f : static_cast<float>(znear * zfar / (zfar - z * (zfar - znear)));
        }
      }
    }
  }
  if (what.segmentation) {
    scn_.flags[mjRND_SEGMENT] = 1;
    scn_.flags[mjRND_IDCOLOR] = 1;
    mjr_render(viewport, &scn_, &con_);
    mjr_readPixels(rgb_buf_.data(), nullptr, viewport, &con_);
    scn_.flags[mjRND_SEGMENT] = 0;
    scn_.flags[mjRND_IDCOLOR] = 0;
    out->segmentation.assign(static_cast<std::size_t>(w) * h, -1);
    for (int v = 0; v < h; ++v) {
      const unsigned char* src = &rgb_buf_[3 * (h - 1 - v) * w];
      for (int u = 0; u < w; ++u) {
        const int id = src[3 * u] + (src[3 * u + 1] << 8) + (src[3 * u + 2] << 16) - 1;
        if (id >= 0 && id < scn_.ngeom && scn_.geoms[id].objtype == mjOBJ_GEOM) {
          out->segmentation[v * w + u] = scn_.geoms[id].objid;
        }
      }
    }
  }
}

}  // namespace seekbench::sim
