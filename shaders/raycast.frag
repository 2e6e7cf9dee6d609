#version 450 core
// Single-pass front-to-back ray casting of a CT with a label map (R1, R2, R5).
// Variant defines: SEGMENTED (label texture + per-segment TF rows), SHADING_BLINN_PHONG or SHADING_TONE.
#include "lib/shading.glsl"
#include "lib/compositing.glsl"

in vec2 v_ndc;
layout(location = 0) out vec4 o_color;

layout(binding = 0) uniform sampler2D u_entry;        // texture-space entry points (a = covered)
layout(binding = 1) uniform sampler2D u_exit;         // texture-space exit points
layout(binding = 2) uniform sampler3D u_intensity;    // CT normalized to [0,1] over the TF domain
layout(binding = 3) uniform sampler2D u_tf;           // row per segment; rgb colour, a = opacity per step
#ifdef SEGMENTED
layout(binding = 4) uniform usampler3D u_labels;      // dense segment index per voxel
#endif

uniform mat4 u_clipToTexture;      // inverse of texture-to-clip, for entry points on the near plane
uniform mat3 u_textureToWorldDir;  // texture-space direction to world mm
uniform mat3 u_gradientToWorld;    // texture-space gradient to world-space gradient
uniform vec3 u_cameraTexture;      // camera position in texture space
uniform ivec3 u_dims;
uniform float u_stepMm;
uniform float u_ertThreshold;
uniform int u_jitter;
uniform int u_tfRows;
uniform int u_tfWidth;
uniform vec3 u_background;
uniform Lighting u_lighting;
uniform ToneParameters u_tone;

float jitterOffset()
{
    if (u_jitter == 0)
        return 0.5;
    // Interleaved gradient noise: stable per pixel, no visible pattern at ray-step scale.
    return fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
}

vec3 worldGradient(vec3 p)
{
    vec3 h = 1.0 / vec3(u_dims);
    vec3 g = vec3(texture(u_intensity, p + vec3(h.x, 0, 0)).r - texture(u_intensity, p - vec3(h.x, 0, 0)).r,
                  texture(u_intensity, p + vec3(0, h.y, 0)).r - texture(u_intensity, p - vec3(0, h.y, 0)).r,
                  texture(u_intensity, p + vec3(0, 0, h.z)).r - texture(u_intensity, p - vec3(0, 0, h.z)).r) / (2.0 * h);
    return u_gradientToWorld * g;
}

void main()
{
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(u_exit, 0));
    vec4 exitPoint = texture(u_exit, uv);
    if (exitPoint.a == 0.0) {
        o_color = vec4(u_background, 1.0);
        return;
    }
    vec4 entryPoint = texture(u_entry, uv);
    vec3 entry = entryPoint.xyz;
    if (entryPoint.a == 0.0) {
        // Camera inside the volume: the ray starts on the near plane.
        vec4 nearPoint = u_clipToTexture * vec4(v_ndc, -1.0, 1.0);
        entry = nearPoint.xyz / nearPoint.w;
    }
    vec3 rayTexture = exitPoint.xyz - entry;
    float lengthMm = length(u_textureToWorldDir * rayTexture);
    vec4 accumulated = vec4(0.0);
    if (lengthMm > 0.0) {
        vec3 viewDir = normalize(-(u_textureToWorldDir * rayTexture));
        for (float tMm = jitterOffset() * u_stepMm; tMm < lengthMm; tMm += u_stepMm) {
            vec3 p = entry + rayTexture * (tMm / lengthMm);
            float intensity = texture(u_intensity, p).r;
#ifdef SEGMENTED
            ivec3 voxel = clamp(ivec3(floor(p * vec3(u_dims))), ivec3(0), u_dims - 1);
            int segment = int(texelFetch(u_labels, voxel, 0).r);
#else
            int segment = 0;
#endif
            float tfX = (intensity * float(u_tfWidth - 1) + 0.5) / float(u_tfWidth);
            vec4 classified = texture(u_tf, vec2(tfX, (float(segment) + 0.5) / float(u_tfRows)));
            if (classified.a <= 0.0)
                continue;
            vec3 color = classified.rgb;
#if defined(SHADING_BLINN_PHONG) || defined(SHADING_TONE)
            vec3 g = worldGradient(p);
            float gLength = length(g);
            if (gLength > 1e-4) {
#ifdef SHADING_TONE
                color = shadeTone(color, -g / gLength, viewDir, u_lighting, u_tone);
#else
                color = shadeBlinnPhong(color, -g / gLength, viewDir, u_lighting);
#endif
            } else {
                color *= u_lighting.ambient + u_lighting.diffuse;
            }
#endif
            compositeFrontToBack(accumulated, color, classified.a);
            if (accumulated.a >= u_ertThreshold)
                break;
        }
    }
    o_color = vec4(accumulated.rgb + (1.0 - accumulated.a) * u_background, 1.0);
}
