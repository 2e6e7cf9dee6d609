// The ray march shared by the fragment path (raycast.frag) and the compute path (raycast.comp):
// single-pass ray casting of a CT with a label map (R1-R5, R7-R9). Every effect is a variant
// define (src/core/ShaderVariant.hpp); what the scene does not call for is not compiled:
//   SEGMENTED, SHADING_BLINN_PHONG | SHADING_TONE, NEEDS_GRADIENT, SILHOUETTE_DARKENING,
//   IMPORTANCE with MEASURE_INTENSITY, MEASURE_GRADIENT, MEASURE_SILHOUETTE, MEASURE_SEGMENT,
//   MEASURE_BACKGROUND, LENS, ID_OUTPUT, EMPTY_SPACE_SKIPPING and SMOOTH_BOUNDARIES.
#include "lib/units.glsl"
#include "lib/compositing.glsl"
#include "lib/shading.glsl"

layout(binding = VES_UNIT_ENTRY) uniform sampler2D u_entry;     // texture-space entry points (a = covered)
layout(binding = VES_UNIT_EXIT) uniform sampler2D u_exit;      // texture-space exit points
layout(binding = VES_UNIT_INTENSITY) uniform sampler3D u_intensity; // CT normalized to [0,1] over the TF domain
// The TF table (core/TfTable.hpp): rows of rgb colour and opacity per step in the layers of an
// array texture, and per segment its entry: rgb its colour (r < 0: the row's colour), a = its row.
layout(binding = VES_UNIT_TF) uniform sampler2DArray u_tf;
layout(binding = VES_UNIT_TF_SEGMENTS) uniform samplerBuffer u_tfSegments;
#ifdef SEGMENTED
layout(binding = VES_UNIT_LABELS) uniform usampler3D u_labels; // dense segment index per voxel
#endif
#ifdef MEASURE_SEGMENT
layout(binding = VES_UNIT_SEGMENT_IMPORTANCE) uniform samplerBuffer u_segmentImportance; // importance per segment
#endif
#ifdef EMPTY_SPACE_SKIPPING
layout(binding = VES_UNIT_OCCUPANCY) uniform sampler3D u_occupancy; // per block: 1 = may hold visible samples
uniform float u_blockVoxels;
#endif
#if defined(EMPTY_SPACE_SKIPPING) && defined(IMPORTANCE)
layout(binding = VES_UNIT_BLOCK_IMPORTANCE) uniform sampler3D u_blockImportance; // per block: bound on any visible sample's measure
#endif

uniform mat4 u_clipToTexture;     // inverse of texture-to-clip, for entry points on the near plane
uniform mat3 u_textureToWorldDir; // texture-space direction to world mm
uniform mat3 u_gradientToWorld;   // texture-space gradient to world-space gradient
uniform ivec3 u_dims;
uniform float u_stepMm;
uniform float u_ertThreshold;
uniform int u_jitter;
uniform int u_tfRowsPerLayer;
uniform int u_tfWidth;
uniform vec3 u_background;
uniform Lighting u_lighting;
uniform ToneParameters u_tone;
uniform float u_gradientScale; // normalized gradient (per mm) that counts as |g| = 1
uniform vec3 u_silhouette;     // s1, s2, p
uniform float u_silhouetteDarkening;
uniform float u_weightGlobal;
uniform vec4 u_weights; // intensity, gradient, silhouette, segment
uniform float u_weightBackground;
uniform float u_importanceBound; // no sample or background of this frame is more important
uniform float u_importanceSlack; // delta of the importance-aware early exit (see marchRay)
uniform vec4 u_lens;             // centre x, y in pixels, radius and soft width in pixels

float jitterOffset(vec2 fragCoord)
{
    if (u_jitter == 0)
        return 0.5;
    // Interleaved gradient noise: stable per pixel, no visible pattern at ray-step scale.
    return fract(52.9829189 * fract(dot(fragCoord, vec2(0.06711056, 0.00583715))));
}

// The classified sample of `segment` at normalized intensity: its row at the intensity, with the
// segment's own colour where its entry has one. C++ twin: classifySample in core/TfTable.cpp.
vec4 classify(float intensity, int segment)
{
    vec4 entry = texelFetch(u_tfSegments, clamp(segment, 0, textureSize(u_tfSegments) - 1));
    int row = int(entry.a);
    int layer = row / u_tfRowsPerLayer;
    float tfX = (intensity * float(u_tfWidth - 1) + 0.5) / float(u_tfWidth);
    float tfY = (float(row - layer * u_tfRowsPerLayer) + 0.5) / float(u_tfRowsPerLayer);
    vec4 classified = texture(u_tf, vec3(tfX, tfY, float(layer)));
    if (entry.r >= 0.0)
        classified.rgb = entry.rgb;
    return classified;
}

vec3 worldGradient(vec3 p)
{
    vec3 h = 1.0 / vec3(u_dims);
    vec3 g = vec3(texture(u_intensity, p + vec3(h.x, 0, 0)).r - texture(u_intensity, p - vec3(h.x, 0, 0)).r,
                  texture(u_intensity, p + vec3(0, h.y, 0)).r - texture(u_intensity, p - vec3(0, h.y, 0)).r,
                  texture(u_intensity, p + vec3(0, 0, h.z)).r - texture(u_intensity, p - vec3(0, 0, h.z)).r) /
             (2.0 * h);
    return u_gradientToWorld * g;
}

#ifdef SMOOTH_BOUNDARIES
// Per voxel (core/LabelSmoothing.hpp): dense label in bits 0-15, its blurred share of its own label
// (0..255) in bits 16-23, and in bit 24 the interior flag (the 5x5x5 neighbourhood is one label),
// packed so that one fetch gives all three.
layout(binding = VES_UNIT_LABEL_SHARE) uniform usampler3D u_labelShare;
const uint kLabelMask = 0xffffu;
const uint kInteriorBit = 1u << 24;

// A voxel's share of `segment`: its own share when it has that label, else 1 - its own share
// (exact where two labels meet).
float shareOf(uint labelWord, uint segment)
{
    float own = float((labelWord >> 16u) & 0xffu) / 255.0;
    return (labelWord & kLabelMask) == segment ? own : 1.0 - own;
}

float shareAt(ivec3 voxel, uint segment)
{
    return shareOf(texelFetch(u_labelShare, clamp(voxel, ivec3(0), u_dims - 1), 0).r, segment);
}

// The label field around a sample: the segment with the largest trilinear weight among the 8
// voxels around p, its membership there (0..1, the trilinear blend of the corner voxels' shares of
// it: smooth across voxel faces, so the 0.5 surface has neither staircase nor terraces), and what
// its gradient needs.
struct LabelSample {
    int segment;
    float membership;
    ivec3 base;         // lowest of the 8 corner voxels; 8 corners unknown when interior
    vec3 f;             // trilinear weights towards base + 1
    float corner[8];    // the corners' shares of `segment`, corner i at base + (i & 1, i >> 1 & 1, i >> 2)
};

LabelSample sampleLabels(vec3 p)
{
    LabelSample s;
    // Inside a structure (the interior bit of the nearest voxel) the 8 corners all have its label
    // with share 1: one fetch gives what the 8 would.
    uint nearest = texelFetch(u_labelShare, clamp(ivec3(floor(p * vec3(u_dims))), ivec3(0), u_dims - 1), 0).r;
    if ((nearest & kInteriorBit) != 0u) {
        s.segment = int(nearest & kLabelMask);
        s.membership = 1.0;
        return s;
    }
    vec3 c = p * vec3(u_dims) - 0.5;
    s.base = ivec3(floor(c));
    s.f = c - vec3(s.base);
    uint labelWord[8];
    float weights[8];
    for (int i = 0; i < 8; ++i) {
        ivec3 o = ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        labelWord[i] = texelFetch(u_labelShare, clamp(s.base + o, ivec3(0), u_dims - 1), 0).r;
        vec3 w = mix(1.0 - s.f, s.f, vec3(o));
        weights[i] = w.x * w.y * w.z;
    }
    float bestWeight = -1.0;
    uint best = 0u;
    for (int i = 0; i < 8; ++i) {
        float weight = 0.0;
        for (int j = 0; j < 8; ++j)
            weight += (labelWord[j] & kLabelMask) == (labelWord[i] & kLabelMask) ? weights[j] : 0.0;
        if (weight > bestWeight) {
            bestWeight = weight;
            best = labelWord[i] & kLabelMask;
        }
    }
    s.segment = int(best);
    s.membership = 0.0;
    for (int i = 0; i < 8; ++i) {
        s.corner[i] = shareOf(labelWord[i], best);
        s.membership += weights[i] * s.corner[i];
    }
    return s;
}

// Central differences of the membership over one voxel (texture-space gradient): smooth across
// cell faces, where the analytic in-cell gradient of the trilinear field jumps and would show as
// terraces. The membership one voxel further along an axis blends the same weights over the next
// corners, so with the 8 corners known only the 8 voxels beyond them per axis are fetched
// (24 instead of 48). Only for samples that are not interior.
vec3 membershipGradient(LabelSample s)
{
    uint segment = uint(s.segment);
    vec3 g = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        // The 4 lines of 4 voxels along each axis through the corners: before, the two corners, after.
        ivec2 o = ivec2(i & 1, i >> 1);
        vec2 fx = mix(1.0 - s.f.yz, s.f.yz, vec2(o)), fy = mix(1.0 - s.f.xz, s.f.xz, vec2(o)),
             fz = mix(1.0 - s.f.xy, s.f.xy, vec2(o));
        float x0 = s.corner[0 + 2 * o.x + 4 * o.y], x1 = s.corner[1 + 2 * o.x + 4 * o.y];
        float xb = shareAt(s.base + ivec3(-1, o.x, o.y), segment), xa = shareAt(s.base + ivec3(2, o.x, o.y), segment);
        g.x += fx.x * fx.y * ((1.0 - s.f.x) * (x1 - xb) + s.f.x * (xa - x0));
        float y0 = s.corner[o.x + 0 + 4 * o.y], y1 = s.corner[o.x + 2 + 4 * o.y];
        float yb = shareAt(s.base + ivec3(o.x, -1, o.y), segment), ya = shareAt(s.base + ivec3(o.x, 2, o.y), segment);
        g.y += fy.x * fy.y * ((1.0 - s.f.y) * (y1 - yb) + s.f.y * (ya - y0));
        float z0 = s.corner[o.x + 2 * o.y + 0], z1 = s.corner[o.x + 2 * o.y + 4];
        float zb = shareAt(s.base + ivec3(o.x, o.y, -1), segment), za = shareAt(s.base + ivec3(o.x, o.y, 2), segment);
        g.z += fz.x * fz.y * ((1.0 - s.f.z) * (z1 - zb) + s.f.z * (za - z0));
    }
    return g * 0.5 * vec3(u_dims);
}
#endif

float focusWeight(vec2 fragCoord)
{
#ifdef LENS
    // 1 inside, 0 outside, a smooth edge at least one pixel wide.
    float d = length(fragCoord - u_lens.xy);
    float soft = max(u_lens.w, 1.0);
    return 1.0 - smoothstep(u_lens.z - 0.5 * soft, u_lens.z + 0.5 * soft, d);
#else
    return 1.0;
#endif
}

// The whole ray for the pixel whose centre is at window position `fragCoord`: its colour and, with
// ID_OUTPUT, the segment of the largest contribution and its depth (mm along the ray, float bits).
struct RayResult {
    vec4 color;
    uvec2 id;
};

RayResult marchRay(vec2 fragCoord)
{
    RayResult result;
    result.id = uvec2(0u, floatBitsToUint(-1.0));
    vec2 size = vec2(textureSize(u_exit, 0));
    vec2 uv = fragCoord / size;
    vec2 ndc = uv * 2.0 - 1.0;
    vec4 exitPoint = texture(u_exit, uv);
    if (exitPoint.a == 0.0) {
        result.color = vec4(u_background, 1.0);
        return result;
    }
    vec4 entryPoint = texture(u_entry, uv);
    vec3 entry = entryPoint.xyz;
    if (entryPoint.a == 0.0) {
        // Camera inside the volume: the ray starts on the near plane.
        vec4 nearPoint = u_clipToTexture * vec4(ndc, -1.0, 1.0);
        entry = nearPoint.xyz / nearPoint.w;
    }
    vec3 rayTexture = exitPoint.xyz - entry;
    float lengthMm = length(u_textureToWorldDir * rayTexture);
    vec4 accumulated = vec4(0.0);
#ifdef IMPORTANCE
    float accumulatedImportance = 0.0;
    float importanceScale = u_weightGlobal * focusWeight(fragCoord);
#endif
#ifdef ID_OUTPUT
    float bestContribution = 0.0;
    uint bestSegment = 0u;
    float bestDepthMm = -1.0;
#endif
    if (lengthMm > 0.0) {
        vec3 viewDir = normalize(-(u_textureToWorldDir * rayTexture));
#ifdef EMPTY_SPACE_SKIPPING
        vec3 voxelsPerMm = rayTexture * vec3(u_dims) / lengthMm;
#endif
        for (float tMm = jitterOffset(fragCoord) * u_stepMm; tMm < lengthMm; tMm += u_stepMm) {
            vec3 p = entry + rayTexture * (tMm / lengthMm);
#ifdef EMPTY_SPACE_SKIPPING
            vec3 pVoxel = p * vec3(u_dims);
            ivec3 block = ivec3(floor(pVoxel / u_blockVoxels));
            bool skipBlock = texelFetch(u_occupancy, block, 0).r == 0.0;
#ifdef IMPORTANCE
            // A block whose samples are all at most delta more important than what is accumulated
            // can only add what plain ERT would leave out (see the early exit below).
            skipBlock = skipBlock || (accumulated.a >= u_ertThreshold &&
                                      accumulatedImportance + u_importanceSlack >=
                                          importanceScale * texelFetch(u_blockImportance, block, 0).r);
#endif
            if (skipBlock) {
                // Jump to the last sample position still inside this empty block; the loop step
                // then lands on the first sample past it, on the same lattice as without skipping.
                vec3 exitFace = (vec3(block) + step(0.0, voxelsPerMm)) * u_blockVoxels;
                vec3 tFace = (exitFace - pVoxel) / voxelsPerMm;
                float dt = min(min(tFace.x, tFace.y), tFace.z);
                tMm += max(ceil(dt / u_stepMm) - 1.0, 0.0) * u_stepMm;
                continue;
            }
#endif
            float intensity = texture(u_intensity, p).r;
#if defined(SEGMENTED) && defined(SMOOTH_BOUNDARIES)
            LabelSample labelSample = sampleLabels(p);
            int segment = labelSample.segment;
            float membership = labelSample.membership;
#elif defined(SEGMENTED)
            ivec3 voxel = clamp(ivec3(floor(p * vec3(u_dims))), ivec3(0), u_dims - 1);
            int segment = int(texelFetch(u_labels, voxel, 0).r);
#else
            int segment = 0;
#endif
            vec4 classified = classify(intensity, segment);
#ifdef SMOOTH_BOUNDARIES
            // The surface sits where the membership crosses 0.5, on the trilinear field, not on
            // voxel faces; a narrow ramp keeps the opacity smooth across it.
            classified.a *= smoothstep(0.3, 0.7, membership);
#endif
            if (classified.a <= 0.0)
                continue; // only visible samples are shaded and composited
            vec3 color = classified.rgb;
#ifdef NEEDS_GRADIENT
#ifdef SMOOTH_BOUNDARIES
            // On a segment boundary the membership gradient gives the surface normal; inside
            // (membership 1) the CT gradient does. Membership is scaled to read like intensity.
            vec3 g = membership < 0.999
                         ? (u_gradientToWorld * membershipGradient(labelSample)) * (u_gradientScale * 4.0)
                         : worldGradient(p);
#else
            vec3 g = worldGradient(p);
#endif
            float gLength = length(g);
            vec3 normal = gLength > 1e-6 ? -g / gLength : viewDir;
            float gradientMagnitude = min(gLength / u_gradientScale, 1.0);
#endif
#if defined(SHADING_BLINN_PHONG) || defined(SHADING_TONE)
            if (gLength > 1e-6) {
#ifdef SHADING_TONE
                color = shadeTone(color, normal, viewDir, u_lighting, u_tone);
#else
                color = shadeBlinnPhong(color, normal, viewDir, u_lighting);
#endif
            } else {
                color *= u_lighting.ambient + u_lighting.diffuse; // homogeneous region: unlit
            }
#endif
#if defined(MEASURE_SILHOUETTE) || defined(SILHOUETTE_DARKENING)
            float sil =
                silhouetteness(gradientMagnitude, dot(viewDir, normal), u_silhouette.x, u_silhouette.y, u_silhouette.z);
#endif
#ifdef SILHOUETTE_DARKENING
            color *= exp(-u_silhouetteDarkening * sil);
#endif
#ifdef ID_OUTPUT
            float contribution = (1.0 - accumulated.a) * classified.a;
            if (contribution > bestContribution) {
                bestContribution = contribution;
                bestSegment = uint(segment);
                bestDepthMm = tMm;
            }
#endif
#ifdef IMPORTANCE
            float measure = 0.0;
#ifdef MEASURE_INTENSITY
            measure += u_weights.x * intensity;
#endif
#ifdef MEASURE_GRADIENT
            measure += u_weights.y * gradientMagnitude;
#endif
#ifdef MEASURE_SILHOUETTE
            measure += u_weights.z * sil;
#endif
#ifdef MEASURE_SEGMENT
            measure += u_weights.w * texelFetch(u_segmentImportance, segment).r;
#endif
            compositeImportanceAware(accumulated, accumulatedImportance, color, classified.a,
                                     importanceScale * measure);
            // Early exit with a proven error bound. A sample of importance I <= J + delta (J the
            // accumulated importance) raises J by at most delta and, while 1 - A >= 1 - exp(-delta),
            // composites like front-to-back: all such samples together add at most 1 - A. Leaving
            // them out therefore changes the colour by at most (1 - A) + O(delta): the plain ERT
            // tolerance when delta = 1 - threshold. Without the slack J, which stays strictly below
            // the importance of the samples it came from, would never reach the bound.
            if (accumulated.a >= u_ertThreshold &&
                accumulatedImportance + u_importanceSlack >= importanceScale * u_importanceBound)
                break;
#else
            compositeFrontToBack(accumulated, color, classified.a);
            if (accumulated.a >= u_ertThreshold)
                break;
#endif
        }
    }
#ifdef ID_OUTPUT
    result.id = uvec2(bestSegment, floatBitsToUint(bestDepthMm));
#endif
#ifdef MEASURE_BACKGROUND
    // The background is the ray's last sample: opaque, with its own importance.
    compositeImportanceAware(accumulated, accumulatedImportance, u_background, 1.0,
                             importanceScale * u_weightBackground);
    result.color = vec4(accumulated.rgb, 1.0);
#else
    result.color = vec4(accumulated.rgb + (1.0 - accumulated.a) * u_background, 1.0);
#endif
    return result;
}
