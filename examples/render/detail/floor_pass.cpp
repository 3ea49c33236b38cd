#include "detail/procedural_pass.hpp"
#include "detail/shader_program.hpp"

namespace render::detail {
namespace {

const char* const kVertex = R"glsl(
out vec3 vWorld;
void main() {
  vec2 corner = vec2((gl_VertexID & 1) == 0 ? -1.0 : 1.0, gl_VertexID < 2 ? -1.0 : 1.0);
  vWorld = vec3(uFloor.z + corner.x * uFloorExtent.x, uFloor.x,
                uFloor.w + corner.y * uFloorExtent.x);
  gl_Position = uViewProj * vec4(vWorld, 1.0);
}
)glsl";

const char* const kFragment = R"glsl(
in vec3 vWorld;
out vec4 fragColor;
const vec3 kLightTile = vec3(0.66, 0.66, 0.67);
const vec3 kDarkTile = vec3(0.52, 0.53, 0.56);

// Checker averaged over the pixel's footprint (the box-filtered checker of I. Quilez), so far
// tiles blend to grey instead of breaking into moire.
float Checker(vec2 p) {
  vec2 w = max(fwidth(p), vec2(1e-4));
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) -
                  abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  return 0.5 - 0.5 * i.x * i.y;
}

void main() {
  vec3 albedo = mix(kLightTile, kDarkTile, Checker(vWorld.xz / uFloor.y));
  vec3 up = vec3(0.0, 1.0, 0.0);
  float sun = SunVisibility(vWorld, up) * max(uLight.y, 0.0);
  vec3 lit = albedo * (Ambient(up) + kSun * sun);
  vec3 toFloor = vWorld - uEye.xyz;
  float fade = smoothstep(uFloorExtent.y, uFloorExtent.z, length(toFloor));
  fragColor = vec4(mix(lit, kHorizon, fade), 1.0);  // kHorizon: the sky at the horizon.
}
)glsl";

}  // namespace

ProceduralPass MakeFloorPass() {
  return ProceduralPass(MakeProgram("floor", kVertex, kFragment), GL_TRIANGLE_STRIP, 4);
}

}  // namespace render::detail
