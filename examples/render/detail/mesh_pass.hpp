#pragma once
// Internal: not for users of the renderer. Triangle meshes (Scene::meshes), lit and shadowed.

#include <vector>

#include "detail/gl_object.hpp"
#include "renderer.hpp"

namespace render::detail {

/// Every mesh of a frame in one vertex and one index buffer: opaque meshes first, translucent
/// after, so that each group is one draw call.
class MeshPass {
 public:
  MeshPass();  ///< Compiles the programs; throws std::runtime_error.

  /// Copies positions, normals (computed where a mesh has none) and colours for this frame.
  void Upload(const std::vector<Mesh>& meshes);
  /// The opaque meshes, lit and shadowed, both sides (no culling), writing depth.
  void DrawOpaque() const;
  /// The translucent meshes, blended over what is drawn: far side (back faces), then near side.
  /// Leaves blending and culling off.
  void DrawTranslucent() const;
  /// Every mesh into the bound shadow map.
  void DrawDepth() const;
  bool Any() const { return opaqueCount_ + translucentCount_ > 0; }

 private:
  void Draw(GLuint program, GLsizei first, GLsizei count) const;

  GlObject litProgram_, depthProgram_;
  GlObject vertices_, indices_, vertexArray_;
  GLsizei opaqueCount_ = 0, translucentCount_ = 0;  // indices of each group
};

/// Smooth normals of a mesh: at each position, the area-weighted mean of its triangles' normals
/// (counter-clockwise winding gives the side); a position of no triangle gets +y.
std::vector<Eigen::Vector3f> SmoothNormals(const Mesh& mesh);

}  // namespace render::detail
