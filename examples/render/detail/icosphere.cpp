#include "detail/icosphere.hpp"

#include <array>
#include <map>
#include <utility>

namespace render::detail {
namespace {

using Triangle = std::array<std::uint16_t, 3>;

Mesh Icosahedron() {
  const float t = 1.6180340f;  // Golden ratio: the 12 vertices are (0, +-1, +-t) cycled.
  Mesh mesh;
  const float v[12][3] = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0},
                          {0, -1, t}, {0, 1, t},  {0, -1, -t}, {0, 1, -t},
                          {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : v) mesh.positions.push_back(Eigen::Vector3f(p[0], p[1], p[2]).normalized());
  mesh.indices = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11, 1, 5, 9, 5, 11,
                  4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9,  4, 3, 4,  2,  3, 2, 6, 3, 6,
                  8, 3, 8,  9, 4, 9,  5, 2, 4, 11, 6, 2, 10, 8, 6, 7,  9, 8, 1};
  return mesh;
}

// Splits every triangle into four, sharing each edge's new midpoint between its two triangles.
void Subdivide(Mesh& mesh) {
  std::map<std::pair<std::uint16_t, std::uint16_t>, std::uint16_t> midpoints;
  auto midpoint = [&](std::uint16_t a, std::uint16_t b) {
    const auto key = std::minmax(a, b);
    const auto found = midpoints.find(key);
    if (found != midpoints.end()) return found->second;
    const auto index = static_cast<std::uint16_t>(mesh.positions.size());
    mesh.positions.push_back((mesh.positions[a] + mesh.positions[b]).normalized());
    midpoints.emplace(key, index);
    return index;
  };
  std::vector<std::uint16_t> indices;
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    const std::uint16_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    const std::uint16_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    for (const Triangle& t : {Triangle{a, ab, ca}, Triangle{b, bc, ab}, Triangle{c, ca, bc},
                              Triangle{ab, bc, ca}}) {
      indices.insert(indices.end(), t.begin(), t.end());
    }
  }
  mesh.indices = std::move(indices);
}

}  // namespace

Mesh MakeIcosphere(int levels) {
  Mesh mesh = Icosahedron();
  for (int i = 0; i < levels; ++i) Subdivide(mesh);
  return mesh;
}

}  // namespace render::detail
