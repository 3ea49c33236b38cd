#include "detail/glsl_common.hpp"

namespace render::detail {

const char* const kGlslCommon = R"glsl(#version 330 core
layout(std140) uniform Frame {
  mat4 uViewProj;
  mat4 uInvViewProj;
  mat4 uLightViewProj;
  vec4 uEye;
  vec4 uLight;
  vec4 uFloor;
  vec4 uFloorExtent;
  vec4 uViewport;
  vec4 uShadow;
};

// Palette, linear RGB. The sky is what the floor fades into, so the horizon has no seam.
const vec3 kZenith = vec3(0.26, 0.38, 0.60);
const vec3 kHorizon = vec3(0.78, 0.81, 0.86);
const vec3 kNadir = vec3(0.42, 0.43, 0.46);
const vec3 kSun = vec3(1.00, 0.96, 0.90);
const vec3 kSkyAmbient = vec3(0.36, 0.40, 0.48);
const vec3 kGroundAmbient = vec3(0.20, 0.19, 0.18);

vec3 SkyColor(vec3 direction) {
  float y = direction.y;
  if (y >= 0.0) return mix(kHorizon, kZenith, pow(y, 0.55));
  return mix(kHorizon, kNadir, pow(-y, 0.45));
}

// Hemisphere ambient: sky light from above, light bounced off the floor from below.
vec3 Ambient(vec3 normal) {
  return mix(kGroundAmbient, kSkyAmbient, 0.5 + 0.5 * normal.y);
}

uniform sampler2DShadow uShadowMap;

// Poisson disc (unit radius): 16 taps, each filtered 2x2 by the hardware comparison, give a
// soft penumbra without the banding of a regular grid.
const vec2 kDisc[16] = vec2[](
  vec2(-0.942, -0.399), vec2(0.946, -0.769), vec2(-0.094, -0.929), vec2(0.345, 0.294),
  vec2(-0.916, 0.458), vec2(-0.815, -0.879), vec2(-0.383, 0.277), vec2(0.975, 0.756),
  vec2(0.443, -0.975), vec2(0.537, -0.474), vec2(-0.265, -0.419), vec2(0.792, 0.191),
  vec2(-0.242, 0.997), vec2(-0.814, 0.914), vec2(0.200, 0.786), vec2(0.144, -0.141));
const float kPenumbraTexels = 3.0;

// Fraction of the sun seen from point p with normal n. The normal offset (rather than a large
// depth bias) keeps contact shadows attached while avoiding acne on curved surfaces.
float SunVisibility(vec3 p, vec3 n) {
  if (uShadow.z < 0.5) return 1.0;
  vec3 s = (uLightViewProj * vec4(p + n * uShadow.y, 1.0)).xyz * 0.5 + 0.5;
  if (any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
  float sum = 0.0;
  for (int i = 0; i < 16; ++i) {
    sum += texture(uShadowMap, vec3(s.xy + kDisc[i] * (kPenumbraTexels * uShadow.x), s.z));
  }
  return sum / 16.0;
}
)glsl";

}  // namespace render::detail
