#include "detail/sphere_pass.hpp"

#include <cstddef>

#include "detail/shader_program.hpp"

namespace render::detail {
namespace {

struct Instance {
  float center[3];
  float radius;
  float color[3];
};

// Corner k of a triangle-strip quad, in [-1, 1]^2.
const char* const kQuadCorner = R"glsl(
vec2 QuadCorner() {
  return vec2((gl_VertexID & 1) == 0 ? -1.0 : 1.0, gl_VertexID < 2 ? -1.0 : 1.0);
}
// Two unit vectors completing unit w to an orthonormal basis.
void Basis(vec3 w, out vec3 u, out vec3 v) {
  u = normalize(cross(abs(w.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0), w));
  v = cross(w, u);
}
)glsl";

// The quad lies in the plane through the centre facing the eye. The eye's tangent cone meets
// that plane in a circle of radius r d / sqrt(d^2 - r^2); 1.5 px more leaves room for the
// anti-aliased edge.
const char* const kVertex = R"glsl(
layout(location = 1) in vec4 aSphere;   // xyz centre, w radius
layout(location = 2) in vec3 aColor;
out vec3 vOnQuad;
flat out vec4 vSphere;
flat out vec3 vColor;
void main() {
  vSphere = aSphere;
  vColor = aColor;
  vec3 toEye = uEye.xyz - aSphere.xyz;
  float d = length(toEye), r = aSphere.w;
  if (d <= 1.001 * r) { gl_Position = vec4(0.0, 0.0, 2.0, 1.0); return; }  // Eye inside.
  vec3 u, v;
  Basis(toEye / d, u, v);
  float halfSize = r * d / sqrt(d * d - r * r) + 1.5 * uViewport.w * d;
  vec2 corner = QuadCorner();
  vOnQuad = aSphere.xyz + halfSize * (corner.x * u + corner.y * v);
  gl_Position = uViewProj * vec4(vOnQuad, 1.0);
}
)glsl";

// Ray-sphere intersection, then Blinn-Phong with hemisphere ambient, a soft highlight and a
// faint Fresnel rim of sky light.
const char* const kFragment = R"glsl(
in vec3 vOnQuad;
flat in vec4 vSphere;
flat in vec3 vColor;
out vec4 fragColor;
void main() {
  vec3 center = vSphere.xyz;
  float r = vSphere.w;
  vec3 ray = normalize(vOnQuad - uEye.xyz);
  vec3 toCenter = center - uEye.xyz;
  float along = dot(toCenter, ray);
  float miss = sqrt(max(dot(toCenter, toCenter) - along * along, 0.0));  // Ray-centre distance.
  // Coverage from the signed distance to the silhouette, in pixels: a one-pixel ramp.
  float coverage = clamp((r - miss) / max(fwidth(miss), 1e-9) + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  // Nearest hit; just outside the silhouette (inside the ramp) the grazing point instead.
  vec3 p = uEye.xyz + (along - sqrt(max(r * r - miss * miss, 0.0))) * ray;
  vec3 n = normalize(p - center);
  vec3 v = -ray;
  vec3 l = uLight.xyz;
  float facing = dot(n, l);
  float visibility = facing > 0.0 ? SunVisibility(p, n) : 0.0;
  float specular = pow(max(dot(n, normalize(l + v)), 0.0), 40.0) * 0.35;
  float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
  vec3 lit = vColor * (Ambient(n) + kSun * visibility * max(facing, 0.0));
  lit += kSun * visibility * specular + 0.25 * fresnel * SkyColor(reflect(ray, n));
  vec4 clip = uViewProj * vec4(p, 1.0);
  gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
  fragColor = vec4(lit, coverage);
}
)glsl";

// In the orthographic light view a sphere is a disc of radius r; 2 % more covers rasterisation.
const char* const kDepthVertex = R"glsl(
layout(location = 1) in vec4 aSphere;
out vec2 vLocal;
flat out vec4 vSphere;
flat out vec3 vU;
flat out vec3 vV;
void main() {
  vSphere = aSphere;
  Basis(uLight.xyz, vU, vV);
  vLocal = 1.02 * QuadCorner();
  vec3 corner = aSphere.xyz + aSphere.w * (vLocal.x * vU + vLocal.y * vV);
  gl_Position = uLightViewProj * vec4(corner, 1.0);
}
)glsl";

// Stores the sphere's far side from the light: well behind its lit side, so a sphere does not
// shadow itself (no acne) without a depth bias that would detach contact shadows.
const char* const kDepthFragment = R"glsl(
in vec2 vLocal;
flat in vec4 vSphere;
flat in vec3 vU;
flat in vec3 vV;
void main() {
  float inside = 1.0 - dot(vLocal, vLocal);
  if (inside < 0.0) discard;
  vec3 p = vSphere.xyz + vSphere.w * (vLocal.x * vU + vLocal.y * vV - sqrt(inside) * uLight.xyz);
  gl_FragDepth = 0.5 + 0.5 * (uLightViewProj * vec4(p, 1.0)).z;
}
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

std::string WithQuadHelpers(const char* body) { return std::string(kQuadCorner) + body; }

}  // namespace

SpherePass::SpherePass()
    : litProgram_(MakeProgram("sphere", WithQuadHelpers(kVertex), kFragment)),
      depthProgram_(MakeProgram("sphere shadow", WithQuadHelpers(kDepthVertex), kDepthFragment)),
      instances_(MakeBuffer()),
      vertexArray_(MakeVertexArray()) {
  gl::BindVertexArray(vertexArray_.Get());
  gl::BindBuffer(GL_ARRAY_BUFFER, instances_.Get());
  SetInstanceAttributes();
  gl::BindVertexArray(0);
  gl::ThrowOnError("creating the sphere pass");
}

void SpherePass::Upload(const std::vector<Sphere>& spheres) {
  std::vector<Instance> instances;
  instances.reserve(spheres.size());
  for (const Sphere& s : spheres) {
    if (!(s.radius > 0.f)) continue;  // Also drops NaN radii.
    instances.push_back({{s.center.x(), s.center.y(), s.center.z()},
                         s.radius,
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
  gl::DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, instanceCount_);
}

}  // namespace render::detail
