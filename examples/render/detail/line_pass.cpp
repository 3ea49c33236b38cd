#include "detail/line_pass.hpp"

#include "detail/shader_program.hpp"

namespace render::detail {
namespace {

struct Instance {
  float a[3], b[3], colorA[3], colorB[3];
};

// Vertices 0..3 of a triangle strip: end a left and right, then end b left and right.
const char* const kVertex = R"glsl(
layout(location = 0) in vec3 aA;
layout(location = 1) in vec3 aB;
layout(location = 2) in vec3 aColorA;
layout(location = 3) in vec3 aColorB;
out vec3 vColor;
const float kMinW = 1e-4;
void main() {
  bool atB = gl_VertexID >= 2;
  float side = (gl_VertexID & 1) == 0 ? -1.0 : 1.0;
  vec4 ca = uViewProj * vec4(aA, 1.0);
  vec4 cb = uViewProj * vec4(aB, 1.0);
  // Cut the part behind the eye away, or its end would project mirrored through the centre.
  if (ca.w < kMinW && cb.w < kMinW) { gl_Position = vec4(0.0, 0.0, 2.0, 1.0); return; }
  if (ca.w < kMinW) ca = mix(ca, cb, (kMinW - ca.w) / (cb.w - ca.w));
  if (cb.w < kMinW) cb = mix(cb, ca, (kMinW - cb.w) / (ca.w - cb.w));
  vec2 halfSize = 0.5 * uViewport.xy;
  vec2 along = (cb.xy / cb.w - ca.xy / ca.w) * halfSize;
  along = dot(along, along) > 1e-12 ? normalize(along) : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x);
  // Half a width of cap past each end keeps joints between segments closed.
  vec2 offset = 0.5 * uViewport.z * (side * across + (atB ? along : -along));
  vec4 c = atB ? cb : ca;
  c.xy += offset / halfSize * c.w;
  gl_Position = c;
  vColor = atB ? aColorB : aColorA;
}
)glsl";

const char* const kFragment = R"glsl(
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
)glsl";

void SetInstanceAttributes() {
  const auto stride = static_cast<GLsizei>(sizeof(Instance));
  for (GLuint i = 0; i < 4; ++i) {
    gl::EnableVertexAttribArray(i);
    gl::VertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(std::size_t{i} * 3 * sizeof(float)));
    gl::VertexAttribDivisor(i, 1);
  }
}

void Copy(const Eigen::Vector3f& from, float (&to)[3]) {
  to[0] = from.x();
  to[1] = from.y();
  to[2] = from.z();
}

}  // namespace

LinePass::LinePass()
    : program_(MakeProgram("line", kVertex, kFragment)),
      instances_(MakeBuffer()),
      vertexArray_(MakeVertexArray()) {
  gl::BindVertexArray(vertexArray_.Get());
  gl::BindBuffer(GL_ARRAY_BUFFER, instances_.Get());
  SetInstanceAttributes();
  gl::BindVertexArray(0);
  gl::ThrowOnError("creating the line pass");
}

void LinePass::Upload(const std::vector<Line>& lines) {
  std::vector<Instance> instances(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Copy(lines[i].a, instances[i].a);
    Copy(lines[i].b, instances[i].b);
    Copy(lines[i].colorA, instances[i].colorA);
    Copy(lines[i].colorB, instances[i].colorB);
  }
  instanceCount_ = static_cast<GLsizei>(instances.size());
  gl::BindBuffer(GL_ARRAY_BUFFER, instances_.Get());
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)),
                 instances.data(), GL_STREAM_DRAW);
}

void LinePass::Draw() const {
  if (instanceCount_ == 0) return;
  gl::UseProgram(program_.Get());
  gl::BindVertexArray(vertexArray_.Get());
  gl::DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, instanceCount_);
}

}  // namespace render::detail
