#pragma once
// Internal: not for users of the renderer. The unit-sphere mesh every sphere is an instance of.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace render::detail {

struct Mesh {
  std::vector<Eigen::Vector3f> positions;  ///< On the unit sphere, so also the normals.
  std::vector<std::uint16_t> indices;      ///< Counter-clockwise triangles seen from outside.
};

/// An icosahedron subdivided `levels` times (20 * 4^levels triangles). Its faces are near
/// equal, unlike a UV sphere's, so the silhouette stays round from every direction.
Mesh MakeIcosphere(int levels);

}  // namespace render::detail
