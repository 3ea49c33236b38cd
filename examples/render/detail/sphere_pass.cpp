#include "detail/sphere_pass.hpp"

#include "detail/icosphere.hpp"
#include "detail/shader_program.hpp"

#include <cstdint>

namespace render::detail {
namespace {

// Three subdivisions (1280 triangles) keep the silhouette round at a radius of ~100 px.
constexpr int kSubdivisions = 3;

struct Instance {
  float center[3];
  float radius;
  float color[3];
};

const char* const kVertex = R"glsl(
layout(location = 0) in vec3 aUnit;
layout(location = 1) in vec4 aSphere;   // xyz centre, w radius
layout(location = 2) in vec3 aColor;
out vec3 vWorld;
out vec3 vColor;
flat out vec3 vCenter;
void main() {
  vWorld = aSphere.xyz + aSphere.w * aUnit;
  vColor = aColor;
  vCenter = aSphere.xyz;
  gl_Position = uViewProj * vec4(vWorld, 1.0);
}
)glsl";

// Blinn-Phong with hemisphere ambient, a soft highlight and a faint Fresnel rim of sky light.
const char* const kFragment = R"glsl(
in vec3 vWorld;
in vec3 vColor;
flat in vec3 vCenter;
out vec4 fragColor;
void main() {
  // The exact sphere normal, smoother than the mesh's interpolated one.
  vec3 n = normalize(vWorld - vCenter);
  vec3 v = normalize(uEye.xyz - vWorld);
  vec3 l = uLight.xyz;
  float sun = SunVisibility(vWorld, n) * max(dot(n, l), 0.0);
  float specular = pow(max(dot(n, normalize(l + v)), 0.0), 40.0) * 0.35 * step(0.0, dot(n, l));
  float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
  vec3 lit = vColor * (Ambient(n) + 0.9 * kSun * sun);
  lit += kSun * specular * SunVisibility(vWorld, n) + 0.25 * fresnel * SkyColor(reflect(-v, n));
  fragColor = vec4(lit, 1.0);
}
)glsl";

const char* const kDepthVertex = R"glsl(
layout(location = 0) in vec3 aUnit;
layout(location = 1) in vec4 aSphere;
void main() {
  gl_Position = uLightViewProj * vec4(aSphere.xyz + aSphere.w * aUnit, 1.0);
}
)glsl";

const char* const kDepthFragment = R"glsl(
void main() {}
)glsl";

void SetInstanceAttributes() {
  const auto stride = static_cast<GLsizei>(sizeof(Instance));
  gl::EnableVertexAttribArray(1);
  gl::VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, nullptr);
  gl::VertexAttribDivisor(1, 1);
  gl::EnableVertexAttribArray(2);
  gl::VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Instance, color)));
  gl::VertexAttribDivisor(2, 1);
}

}  // namespace

SpherePass::SpherePass()
    : litProgram_(MakeProgram("sphere", kVertex, kFragment)),
      depthProgram_(MakeProgram("sphere shadow", kDepthVertex, kDepthFragment)),
      meshVertices_(MakeBuffer()), meshIndices_(MakeBuffer()), instances_(MakeBuffer()),
      vertexArray_(MakeVertexArray()) {
  const Mesh mesh = MakeIcosphere(kSubdivisions);
  indexCount_ = static_cast<GLsizei>(mesh.indices.size());
  gl::BindVertexArray(vertexArray_.Get());
  gl::BindBuffer(GL_ARRAY_BUFFER, meshVertices_.Get());
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.positions.size() * 12),
                 mesh.positions.data(), GL_STATIC_DRAW);
  gl::EnableVertexAttribArray(0);
  gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, meshIndices_.Get());
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * 2),
                 mesh.indices.data(), GL_STATIC_DRAW);
  gl::BindBuffer(GL_ARRAY_BUFFER, instances_.Get());
  SetInstanceAttributes();
  gl::BindVertexArray(0);
  gl::ThrowOnError("creating the sphere mesh");
}

void SpherePass::Upload(const std::vector<Sphere>& spheres) {
  std::vector<Instance> instances;
  instances.reserve(spheres.size());
  for (const Sphere& s : spheres) {
    if (!(s.radius > 0.f)) continue;  // Also drops NaN radii.
    instances.push_back({{s.center.x(), s.center.y(), s.center.z()}, s.radius,
                         {s.color.x(), s.color.y(), s.color.z()}});
  }
  instanceCount_ = static_cast<GLsizei>(instances.size());
  gl::BindBuffer(GL_ARRAY_BUFFER, instances_.Get());
  // Re-specifying the whole store lets the driver drop the previous frame's copy at once.
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)),
                 instances.data(), GL_STREAM_DRAW);
}

void SpherePass::DrawLit() const { Draw(litProgram_.Get()); }

void SpherePass::DrawDepth() const { Draw(depthProgram_.Get()); }

void SpherePass::Draw(GLuint program) const {
  if (instanceCount_ == 0) return;
  gl::UseProgram(program);
  gl::BindVertexArray(vertexArray_.Get());
  gl::DrawElementsInstanced(GL_TRIANGLES, indexCount_, GL_UNSIGNED_SHORT, nullptr,
                            instanceCount_);
}

}  // namespace render::detail
