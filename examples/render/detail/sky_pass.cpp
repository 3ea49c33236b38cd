#include "detail/procedural_pass.hpp"
#include "detail/shader_program.hpp"

namespace render::detail {
namespace {

const char* const kVertex = R"glsl(
out vec2 vNdc;
void main() {
  // Vertices (-1,-1), (3,-1), (-1,3): one triangle whose inside covers the whole view.
  vNdc = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(vNdc, 1.0, 1.0);  // On the far plane: drawn last, only where nothing is.
}
)glsl";

const char* const kFragment = R"glsl(
in vec2 vNdc;
out vec4 fragColor;
void main() {
  vec4 nearPoint = uInvViewProj * vec4(vNdc, -1.0, 1.0);
  vec4 farPoint = uInvViewProj * vec4(vNdc, 1.0, 1.0);
  vec3 ray = normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
  fragColor = vec4(SkyColor(ray), 1.0);
}
)glsl";

}  // namespace

ProceduralPass MakeSkyPass() {
  return ProceduralPass(MakeProgram("background", kVertex, kFragment), GL_TRIANGLES, 3);
}

}  // namespace render::detail
