#pragma once
/// Procedural object textures. Each object has one texture atlas: the left part carries its
/// pattern (a printed label with a word, stripes, a logo, dots, checks, wood grain) over the
/// body colour; a column on the right holds solid swatches (accent, dark, light, metal) that
/// single-colour parts of the mesh map to.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace seekbench::scenes {

inline constexpr int kTextureWidth = 128;
inline constexpr int kTextureHeight = 64;

enum class Paint { kMain, kAccent, kDark, kLight, kMetal };
/// @throws std::invalid_argument for an unknown name (main, accent, dark, light, metal).
Paint PaintFromName(const std::string& name);
/// The atlas rectangle a part painted `p` maps its texture coordinates into.
void PaintRect(Paint p, Eigen::Vector2f* uv0, Eigen::Vector2f* uv1);

/// Pattern names, in a fixed order.
const std::vector<std::string>& PatternNames();

struct TextureSpec {
  std::string pattern{"plain"};
  Eigen::Vector3f body_rgb{0.5f, 0.5f, 0.5f};
  Eigen::Vector3f accent_rgb{0.1f, 0.1f, 0.1f};
  std::string label;  // the word a "label" pattern prints
  std::uint64_t seed{0};
};

/// RGB bytes, kTextureWidth x kTextureHeight, bottom row first (as MuJoCo reads them);
/// deterministic in the spec.
/// @throws std::invalid_argument for an unknown pattern.
std::vector<std::uint8_t> DrawTexture(const TextureSpec& spec);
/// MuJoCo's custom texture file: int32 width, int32 height, then the RGB bytes.
std::string ToMujocoTexture(const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace seekbench::scenes
