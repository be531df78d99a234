#pragma once
/// An MJCF document together with the asset files it names (generated meshes in MuJoCo's
/// binary .msh format, procedural textures in its custom binary texture format). The simulator
/// compiles it from memory (a MuJoCo VFS); `scene preview` writes the files beside scene.xml,
/// so MuJoCo's own viewers open it too.

#include <map>
#include <string>

namespace seekbench {

struct MjcfModel {
  std::string xml;
  std::map<std::string, std::string> assets;  // file name -> bytes
  bool operator==(const MjcfModel&) const = default;
};

}  // namespace seekbench
