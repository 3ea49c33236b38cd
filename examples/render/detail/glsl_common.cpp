#include "detail/glsl_common.hpp"

namespace render::detail {

const char* const kGlslCommon = R"glsl(#version 330 core
// Mirrors FrameUniforms in frame_uniforms.hpp, member for member; the meanings are there.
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
const vec3 kSun = 0.78 * vec3(1.00, 0.96, 0.90);
const vec3 kSkyAmbient = vec3(0.44, 0.48, 0.56);
const vec3 kGroundAmbient = vec3(0.22, 0.21, 0.20);

vec3 SkyColor(vec3 direction) {
  float y = direction.y;
  if (y >= 0.0) return mix(kHorizon, kZenith, pow(y, 0.55));
  return mix(kHorizon, kNadir, pow(-y, 0.45));
}

// Hemisphere ambient: sky light from above, light bounced off the floor from below.
vec3 Ambient(vec3 normal) {
  return mix(kGroundAmbient, kSkyAmbient, 0.5 + 0.5 * normal.y);
}
)glsl";

const char* const kGlslFragmentCommon = R"glsl(
uniform sampler2DShadow uShadowMap;  // The shadow map, compared in hardware (2x2 filtered).
uniform sampler2D uShadowDepth;      // The same map, read as raw depths.

// Vogel disc: tap i of n sits at radius sqrt((i + 0.5) / n), turned by the golden angle from
// the last, which covers the disc evenly for any n. The first tap's angle is spun per pixel so
// that too few taps give fine grain rather than bands.
const mat2 kGoldenTurn = mat2(-0.73736888, 0.67549029, -0.67549029, -0.73736888);
// Tangent of the light's angular radius: a soft studio light, not the sun's 0.005, so shadows
// harden at contact and blur with height above the floor.
const float kLightTan = 0.03;
const float kMinPenumbraTexels = 1.5;
const float kMaxPenumbraTexels = 24.0;

// Interleaved gradient noise (Jimenez 2014): a per-pixel value in [0, 1).
float PixelNoise() {
  return fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
}

// Occluders within radius of uv that are nearer the light than depth: x = their mean depth,
// y = the fraction of taps that found one.
vec2 SearchBlockers(vec2 uv, float depth, float radius, vec2 direction) {
  const int kTaps = 16;
  float sum = 0.0, count = 0.0;
  for (int i = 0; i < kTaps; ++i) {
    float r = radius * sqrt((float(i) + 0.5) / float(kTaps));
    float blocker = texture(uShadowDepth, uv + r * direction).r;
    if (blocker < depth) { sum += blocker; count += 1.0; }
    direction = kGoldenTurn * direction;
  }
  return vec2(count > 0.0 ? sum / count : 1.0, count / float(kTaps));
}

// Fraction of the 2x2-filtered map lookups within radius of uv that see past depth.
float FilteredVisibility(vec2 uv, float depth, float radius, vec2 direction) {
  const int kTaps = 32;
  float sum = 0.0;
  for (int i = 0; i < kTaps; ++i) {
    float r = radius * sqrt((float(i) + 0.5) / float(kTaps));
    sum += texture(uShadowMap, vec3(uv + r * direction, depth));
    direction = kGoldenTurn * direction;
  }
  return sum / float(kTaps);
}

// Fraction of the light seen from point p with normal n: percentage-closer soft shadows
// (Fernando 2005), penumbra = light size x (receiver - blocker distance). The normal offset
// (rather than a depth bias) keeps contact shadows attached and curved surfaces free of acne.
float SunVisibility(vec3 p, vec3 n) {
  if (uShadow.z < 0.5) return 1.0;
  vec3 s = (uLightViewProj * vec4(p + n * uShadow.y, 1.0)).xyz * 0.5 + 0.5;
  if (any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
  float angle = 6.2831853 * PixelNoise();
  vec2 direction = vec2(cos(angle), sin(angle));
  float texel = uShadow.x, uvPerDepth = uShadow.w * kLightTan;
  float minRadius = kMinPenumbraTexels * texel, maxRadius = kMaxPenumbraTexels * texel;
  float search = clamp(s.z * uvPerDepth, minRadius, maxRadius);
  vec2 blockers = SearchBlockers(s.xy, s.z, search, direction);
  // No occluder: lit. Occluded all over the search disc, which is never smaller than the
  // penumbra: in the umbra. Either way the costly filter below is not needed.
  if (blockers.y == 0.0) return 1.0;
  if (blockers.y == 1.0) return 0.0;
  float radius = clamp((s.z - blockers.x) * uvPerDepth, minRadius, maxRadius);
  return FilteredVisibility(s.xy, s.z, radius, direction);
}
)glsl";

}  // namespace render::detail
