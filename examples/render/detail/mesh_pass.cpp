#include "detail/mesh_pass.hpp"

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>

#include "detail/shader_program.hpp"

namespace render::detail {
namespace {

struct Vertex {
  float position[3];
  float normal[3];
  float color[4];  // albedo and opacity
};

const char* const kVertex = R"glsl(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
out vec3 vPosition;
out vec3 vNormal;
out vec4 vColor;
void main() {
  vPosition = aPosition;
  vNormal = aNormal;
  vColor = aColor;
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
)glsl";

// The spheres' shading (sphere_pass.cpp) on the side facing the eye; a translucent surface turns
// opaque towards grazing views (Fresnel), as a jelly's edges do.
const char* const kFragment = R"glsl(
in vec3 vPosition;
in vec3 vNormal;
in vec4 vColor;
out vec4 fragColor;
void main() {
  vec3 v = normalize(uEye.xyz - vPosition);
  vec3 n = normalize(vNormal);
  if (dot(n, v) < 0.0) n = -n;  // seen from the other side
  vec3 l = uLight.xyz;
  float facing = dot(n, l);
  float visibility = facing > 0.0 ? SunVisibility(vPosition, n) : 0.0;
  float specular = pow(max(dot(n, normalize(l + v)), 0.0), 60.0) * 0.5;
  float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
  vec3 lit = vColor.rgb * (Ambient(n) + kSun * visibility * max(facing, 0.0));
  lit += kSun * visibility * specular + 0.25 * fresnel * SkyColor(reflect(-v, n));
  fragColor = vec4(lit, mix(vColor.a, 1.0, fresnel));
}
)glsl";

const char* const kDepthVertex = R"glsl(
layout(location = 0) in vec3 aPosition;
void main() { gl_Position = uLightViewProj * vec4(aPosition, 1.0); }
)glsl";

const char* const kDepthFragment = R"glsl(
void main() {}
)glsl";

void SetVertexAttributes() {
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  gl::EnableVertexAttribArray(0);
  gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  gl::EnableVertexAttribArray(1);
  gl::VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  gl::EnableVertexAttribArray(2);
  gl::VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, color)));
}

// Appends the mesh's vertices and its triangles' indices, offset to where its vertices start.
void Append(const Mesh& mesh, std::vector<Vertex>& vertices, std::vector<std::uint32_t>& indices) {
  const std::vector<Eigen::Vector3f> computed =
      mesh.normals.empty() ? SmoothNormals(mesh) : std::vector<Eigen::Vector3f>();
  const std::vector<Eigen::Vector3f>& normals = mesh.normals.empty() ? computed : mesh.normals;
  const auto base = static_cast<std::uint32_t>(vertices.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3f& p = mesh.positions[i];
    const Eigen::Vector3f& n = normals[i];
    vertices.push_back({{p.x(), p.y(), p.z()},
                        {n.x(), n.y(), n.z()},
                        {mesh.color.x(), mesh.color.y(), mesh.color.z(), mesh.opacity}});
  }
  for (std::uint32_t index : mesh.triangles) indices.push_back(base + index);
}

}  // namespace

std::vector<Eigen::Vector3f> SmoothNormals(const Mesh& mesh) {
  std::vector<Eigen::Vector3f> normals(mesh.positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
    const std::uint32_t a = mesh.triangles[t], b = mesh.triangles[t + 1], c = mesh.triangles[t + 2];
    // Twice the area times the unit normal: larger triangles weigh more.
    const Eigen::Vector3f n =
        (mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]);
    normals[a] += n, normals[b] += n, normals[c] += n;
  }
  for (Eigen::Vector3f& n : normals) n = n.norm() > 0.f ? n.normalized() : Eigen::Vector3f::UnitY();
  return normals;
}

MeshPass::MeshPass()
    : litProgram_(MakeProgram("mesh", kVertex, kFragment)),
      depthProgram_(MakeProgram("mesh shadow", kDepthVertex, kDepthFragment)),
      vertices_(MakeBuffer()),
      indices_(MakeBuffer()),
      vertexArray_(MakeVertexArray()) {
  gl::BindVertexArray(vertexArray_.Get());
  gl::BindBuffer(GL_ARRAY_BUFFER, vertices_.Get());
  SetVertexAttributes();
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.Get());  // kept by the vertex array
  gl::BindVertexArray(0);
  gl::ThrowOnError("creating the mesh pass");
}

void MeshPass::Upload(const std::vector<Mesh>& meshes) {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  for (const Mesh& mesh : meshes)
    if (mesh.opacity >= 1.f) Append(mesh, vertices, indices);
  opaqueCount_ = static_cast<GLsizei>(indices.size());
  for (const Mesh& mesh : meshes)
    if (mesh.opacity < 1.f) Append(mesh, vertices, indices);
  translucentCount_ = static_cast<GLsizei>(indices.size()) - opaqueCount_;
  gl::BindVertexArray(vertexArray_.Get());
  gl::BindBuffer(GL_ARRAY_BUFFER, vertices_.Get());
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STREAM_DRAW);
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STREAM_DRAW);
  gl::BindVertexArray(0);
}

void MeshPass::DrawOpaque() const { Draw(litProgram_.Get(), 0, opaqueCount_); }

void MeshPass::DrawTranslucent() const {
  if (translucentCount_ == 0) return;
  gl::Enable(GL_BLEND);
  gl::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl::Enable(GL_CULL_FACE);
  for (GLenum culled : {GL_FRONT, GL_BACK}) {  // the far side, then the near side over it
    gl::CullFace(culled);
    Draw(litProgram_.Get(), opaqueCount_, translucentCount_);
  }
  gl::Disable(GL_CULL_FACE);
  gl::Disable(GL_BLEND);
}

void MeshPass::DrawDepth() const { Draw(depthProgram_.Get(), 0, opaqueCount_ + translucentCount_); }

void MeshPass::Draw(GLuint program, GLsizei first, GLsizei count) const {
  if (count == 0) return;
  gl::UseProgram(program);
  gl::BindVertexArray(vertexArray_.Get());
  gl::DrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::size_t(first) * sizeof(std::uint32_t)));
}

}  // namespace render::detail
