// The ray march shared by the fragment path (raycast.frag) and the compute path (raycast.comp):
// single-pass ray casting of a CT with a label map (R1-R5, R7-R9). marchRay is one loop calling one
// function per effect. Every effect is a variant define (src/core/raycast/ShaderVariant.hpp); when
// its define is off, its function is a stub (an empty body, or one returning what leaves the sample
// unchanged) that the compiler folds away, so what the scene does not call for is not compiled
// (Filament's pattern), and the loop itself holds no preprocessor line:
//   skipEmptyBlock   EMPTY_SPACE_SKIPPING (with IMPORTANCE, also blocks that cannot matter)
//   sampleLabels, boundaryOpacity, surfaceGradient   SMOOTH_BOUNDARIES, SEGMENTED
//   surfaceAt        NEEDS_GRADIENT
//   shade            SHADING_BLINN_PHONG | SHADING_TONE
//   silhouetteOf     MEASURE_SILHOUETTE or SILHOUETTE_DARKENING;  darken  SILHOUETTE_DARKENING
//   recordId, rayId  ID_OUTPUT
//   sampleImportance, composite, importanceScaleAt   IMPORTANCE with MEASURE_INTENSITY,
//                    MEASURE_GRADIENT, MEASURE_SILHOUETTE, MEASURE_SEGMENT; focusWeight  LENS
//   finishRay        MEASURE_BACKGROUND
//   clipRay, capCut  every variant (a loop over no planes when the scene has no cuts)
// An effect's uniforms are declared with it, under its define; those several effects read are at
// the top. The renderer's table of them (src/render/RayCastProgram.cpp) states the variants whose
// code reads each one; linking a variant checks that the two agree, so a misspelt name fails there,
// naming it.
#include "lib/units.glsl"
#include "lib/compositing.glsl"
#include "lib/shading.glsl"

// --- The ray and its samples (every variant) ---

layout(binding = VES_UNIT_ENTRY) uniform sampler2D u_entry;     // texture-space entry points (a = covered)
layout(binding = VES_UNIT_EXIT) uniform sampler2D u_exit;      // texture-space exit points
// Per voxel (RGBA16): in w the CT normalized to [0,1] over the TF domain; in x, y, z its central differences
// v[i+1] - v[i-1] along x, y, z (core/raycast/GradientField.hpp, packCtTexels: snorm16 values stored +
// kCtTexelDifferenceOffset). One filtered fetch gives a sample both.
layout(binding = VES_UNIT_INTENSITY) uniform sampler3D u_intensity;
uniform mat4 u_clipToTexture;     // inverse of texture-to-clip, for entry points on the near plane
uniform mat3 u_textureToWorldDir; // texture-space direction to world mm
uniform ivec3 u_dims;             // voxels per axis (labels, gradients and blocks)
uniform float u_stepMm;
uniform float u_ertThreshold;
uniform int u_jitter;
uniform vec3 u_background;
// The gradient's (NEEDS_GRADIENT): texture-space gradient to world-space gradient, and the
// normalized gradient (per mm) that counts as |g| = 1.
uniform mat3 u_gradientToWorld;
uniform float u_gradientScale;

// The TF table (core/TfTable.hpp): rows of rgb colour and opacity per step in the layers of an
// array texture, and per segment its entry: rgb its colour (r < 0: the row's colour), a = its row.
layout(binding = VES_UNIT_TF) uniform sampler2DArray u_tf;
layout(binding = VES_UNIT_TF_SEGMENTS) uniform samplerBuffer u_tfSegments;
uniform int u_tfRowsPerLayer;
uniform int u_tfWidth;

// The ray through one pixel, in texture space from its entry to its exit.
struct Ray {
    vec3 entry;
    vec3 direction; // exit - entry (not unit length)
    float lengthMm;
    vec3 viewDir;   // world space, unit, towards the eye
};

// What a ray carries from sample to sample. The fields of an effect the variant lacks are never
// read and are compiled out.
struct RayState {
    vec4 accumulated;       // premultiplied colour and opacity
    float importance;       // IMPORTANCE: J, the accumulated importance
    float importanceScale;  // IMPORTANCE: global weight times the lens's focus weight at the pixel
    float bestContribution; // ID_OUTPUT: the largest (1 - A) a so far, its segment and depth in mm
    uint bestSegment;
    float bestDepthMm;
};

float jitterOffset(vec2 fragCoord)
{
    if (u_jitter == 0)
        return 0.5;
    // Interleaved gradient noise: stable per pixel, no visible pattern at ray-step scale.
    return fract(52.9829189 * fract(dot(fragCoord, vec2(0.06711056, 0.00583715))));
}

// The ray of the pixel whose centre is at window position `fragCoord`; false when it misses the
// volume.
bool rayThrough(vec2 fragCoord, out Ray ray)
{
    vec2 size = vec2(textureSize(u_exit, 0));
    vec2 uv = fragCoord / size;
    vec2 ndc = uv * 2.0 - 1.0;
    vec4 exitPoint = texture(u_exit, uv);
    if (exitPoint.a == 0.0)
        return false;
    vec4 entryPoint = texture(u_entry, uv);
    ray.entry = entryPoint.xyz;
    if (entryPoint.a == 0.0) {
        // Camera inside the volume: the ray starts on the near plane.
        vec4 nearPoint = u_clipToTexture * vec4(ndc, -1.0, 1.0);
        ray.entry = nearPoint.xyz / nearPoint.w;
    }
    ray.direction = exitPoint.xyz - ray.entry;
    ray.lengthMm = length(u_textureToWorldDir * ray.direction);
    ray.viewDir = normalize(-(u_textureToWorldDir * ray.direction));
    return true;
}

// The classified sample of `segment` at normalized intensity: its row at the intensity, with the
// segment's own colour where its entry has one. C++ twin: classifySample in core/TfTable.cpp.
vec4 classify(float intensity, int segment)
{
    vec4 entry = texelFetch(u_tfSegments, clamp(segment, 0, textureSize(u_tfSegments) - 1));
    // The row's layer and place in it in float: exact for rows far beyond the table's (a float holds integers to 2^24),
    // and on a software rasterizer an integer division costs a scalar divide per lane, a tenth of the sample's time.
    float rowsPerLayer = float(u_tfRowsPerLayer);
    float layer = floor((entry.a + 0.5) / rowsPerLayer);
    float tfX = (intensity * float(u_tfWidth - 1) + 0.5) / float(u_tfWidth);
    float tfY = (entry.a - layer * rowsPerLayer + 0.5) / rowsPerLayer;
    vec4 classified = texture(u_tf, vec3(tfX, tfY, layer));
    if (entry.r >= 0.0)
        classified.rgb = entry.rgb;
    return classified;
}

// The central difference of the trilinear CT one voxel either side of p, (T(p + e) - T(p - e)) / 2h
// per axis: the trilinear blend of the voxels' own central differences is the same sum, so one
// filtered fetch of those gives it (six fetches of the CT did before; docs/RENDERING.md).
// C++ twin: worldGradient in core/raycast/ReferenceRenderer.cpp.
vec3 worldGradient(vec3 p)
{
    // The stored differences back to snorm16 (an affine map, so it commutes with the filter); 32768 is
    // kCtTexelDifferenceOffset.
    vec3 differences = texture(u_intensity, p).xyz * (65535.0 / 32767.0) - 32768.0 / 32767.0;
    return u_gradientToWorld * (differences * (0.5 * vec3(u_dims)));
}

// --- The label field: SMOOTH_BOUNDARIES (R9: a trilinear membership with its own gradient),
// SEGMENTED (the nearest voxel's label) or neither (segment 0 everywhere). Each gives the same
// three functions: sampleLabels (the segment at a point and its membership), boundaryOpacity (the
// factor on the sample's opacity) and surfaceGradient (the world-space gradient whose direction is
// the surface normal) ---

#if defined(SMOOTH_BOUNDARIES)
// Per voxel (core/raycast/LabelSmoothing.hpp): the dense label, its blurred share of its own label, the interior flag
// (the 5x5x5 neighbourhood is one label) and the central differences of the own share along x, y, z, in one of two
// formats. Compact (the default; dense labels below 512): one word per voxel, and a texel holds the voxel's word and
// its +x neighbour's, so that 4 fetches give the 8 corners. SMOOTH_WIDE_WORDS (more labels): a texel holds the
// voxel's two words, 8 fetches for the 8 corners. SmoothWord is one voxel's words; smoothLabel, smoothOwnShare,
// smoothInterior and smoothDifferences read them.
// A buffer texture, not a 3D texture: on a software rasterizer a 3D texel fetch costs several
// times a buffer fetch at a computed index. The voxels lie in bricks of 8^3 (x fastest inside a
// brick, then the bricks x fastest; core/raycast/LabelSmoothing.hpp, smoothBrickedIndex), so that a
// sample's 8 corners mostly share one brick; an index is a sum of one term per axis, and the 8
// corners' indices share their x terms and their (y, z) sums (docs/BENCHMARKS.md, "Smooth boundaries").
layout(binding = VES_UNIT_LABEL_SHARE) uniform usamplerBuffer u_labelShare;
const int kBrickShift = 3; // kSmoothBrickShift
const int kBrickMask = (1 << kBrickShift) - 1;

#if defined(SMOOTH_WIDE_WORDS)
#define SmoothWord uvec2
const uint kLabelMask = 0xffffu;   // kSmoothLabelMask
const uint kInteriorBit = 1u << 24; // kSmoothInteriorBit

uint smoothLabel(uvec2 word)
{
    return word.x & kLabelMask;
}

float smoothOwnShare(uvec2 word)
{
    return float((word.x >> 16u) & 0xffu) / 255.0;
}

bool smoothInterior(uvec2 word)
{
    return (word.x & kInteriorBit) != 0u;
}

// In 1/255 units: 9 bits per axis, stored + 255.
vec3 smoothDifferences(uvec2 word)
{
    return vec3(uvec3(word.y, word.y >> 9u, word.y >> 18u) & uvec3(0x1ffu)) - 255.0;
}
#else
#define SmoothWord uint
const uint kLabelMask = 0x1ffu;  // kCompactLabelMask
const uint kInteriorCode = 31u;  // kCompactInteriorCode

uint smoothLabel(uint word)
{
    return word & kLabelMask;
}

// The share code (bits 9-13) back to the share: round((code + 35) * 255 / 64), within 140..255 (compactShare).
float smoothOwnShare(uint word)
{
    int code = int((word >> 9u) & 31u);
    return float(clamp(((code + 35) * 255 + 32) >> 6, 140, 255)) / 255.0;
}

bool smoothInterior(uint word)
{
    return ((word >> 9u) & 31u) == kInteriorCode;
}

// In 1/255 units: 6 bits per axis from bit 14, two's complement, in steps of 255/31 (each field shifted to the top,
// then arithmetically down).
vec3 smoothDifferences(uint word)
{
    return vec3(ivec3(int(word << 12u), int(word << 6u), int(word)) >> 26) * (255.0 / 31.0);
}
#endif

// The terms of voxel coordinates lo and hi (per axis) in the bricked index: per axis the
// brick's stride times the brick, plus the in-brick stride times the voxel in the brick.
void brickTerms(ivec3 lo, ivec3 hi, out ivec2 xs, out ivec2 ys, out ivec2 zs)
{
    ivec3 bricks = (u_dims + kBrickMask) >> kBrickShift;
    int brickVoxels = 1 << (3 * kBrickShift);
    ivec3 brickStride = brickVoxels * ivec3(1, bricks.x, bricks.x * bricks.y);
    ivec3 voxelStride = ivec3(1, 1 << kBrickShift, 1 << (2 * kBrickShift));
    ivec3 tLo = (lo >> kBrickShift) * brickStride + (lo & kBrickMask) * voxelStride;
    ivec3 tHi = (hi >> kBrickShift) * brickStride + (hi & kBrickMask) * voxelStride;
    xs = ivec2(tLo.x, tHi.x);
    ys = ivec2(tLo.y, tHi.y);
    zs = ivec2(tLo.z, tHi.z);
}

// The two corners of row `row` (0..3: y then z low or high) around a sample, low x then high x. Compact: one texel
// holds both, except left of the volume (base x -1), where both corners are voxel 0 (clamped, as a 3D texture's edge).
void fetchCornerRow(ivec2 xs, int row, bool leftOfVolume, out SmoothWord low, out SmoothWord high)
{
#if defined(SMOOTH_WIDE_WORDS)
    low = texelFetch(u_labelShare, xs.x + row).rg;
    high = texelFetch(u_labelShare, xs.y + row).rg;
#else
    uvec2 pair = texelFetch(u_labelShare, xs.x + row).rg;
    low = pair.x;
    high = leftOfVolume ? pair.x : pair.y;
#endif
}

// The label field around a sample: the segment with the largest trilinear weight among the 8
// voxels around p, its membership there (0..1, the trilinear blend of the corner voxels' shares of
// it: smooth across voxel faces, so the 0.5 surface has neither staircase nor terraces), and the
// membership's texture-space gradient (the blend of the corners' share differences, negated at
// corners of another label: smooth across cell faces, where the analytic in-cell gradient of the
// trilinear field jumps and would show as terraces).
struct LabelSample {
    int segment;
    float membership;
    vec3 gradient; // texture space; only where membership < 1
};

LabelSample sampleLabels(vec3 p)
{
    LabelSample s;
    vec3 c = p * vec3(u_dims) - 0.5;
    ivec3 base = ivec3(floor(c));
    vec3 f = c - vec3(base);
    // The 8 corners' buffer indices: the x terms of the low and high corners (compact: the low
    // corner's texel holds both) plus the 4 rows' (y, z) terms, clamped to the volume as a 3D
    // texture's edge would be.
    ivec3 lo = clamp(base, ivec3(0), u_dims - 1);
    ivec3 hi = clamp(base + 1, ivec3(0), u_dims - 1);
    ivec2 xs, ys, zs;
    brickTerms(lo, hi, xs, ys, zs);
    ivec4 rows = ivec4(ys.x, ys.y, ys.x, ys.y) + ivec4(zs.x, zs.x, zs.y, zs.y);
    bool leftOfVolume = base.x < 0;
    SmoothWord word[8];
    fetchCornerRow(xs, rows.x, leftOfVolume, word[0], word[1]);
    // Inside a structure (the interior flag of the low corner: its 5x5x5 neighbourhood, which holds
    // the 3x3x3 neighbourhood of every corner, is one label) the 8 corners all have its label with
    // share 1 and share differences 0: the first row gives what the 4 would.
    if (smoothInterior(word[0])) {
        s.segment = int(smoothLabel(word[0]));
        s.membership = 1.0;
        s.gradient = vec3(0.0);
        return s;
    }
    for (int r = 1; r < 4; ++r)
        fetchCornerRow(xs, rows[r], leftOfVolume, word[2 * r], word[2 * r + 1]);
    float weights[8];
    for (int i = 0; i < 8; ++i) {
        ivec3 o = ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        vec3 w = mix(1.0 - f, f, vec3(o));
        weights[i] = w.x * w.y * w.z;
    }
    float bestWeight = -1.0;
    uint best = 0u;
    for (int i = 0; i < 8; ++i) {
        float weight = 0.0;
        for (int j = 0; j < 8; ++j)
            weight += smoothLabel(word[j]) == smoothLabel(word[i]) ? weights[j] : 0.0;
        if (weight > bestWeight) {
            bestWeight = weight;
            best = smoothLabel(word[i]);
        }
    }
    s.segment = int(best);
    // A corner's share of `best` is 0.5 + (own - 0.5) at a corner of that label, 0.5 - (own - 0.5) elsewhere; its
    // difference is negated likewise: one signed weight per corner serves both.
    float excess = 0.0;
    vec3 g = vec3(0.0);
    for (int i = 0; i < 8; ++i) {
        float signedWeight = smoothLabel(word[i]) == best ? weights[i] : -weights[i];
        excess += signedWeight * (smoothOwnShare(word[i]) - 0.5);
        g += signedWeight * smoothDifferences(word[i]);
    }
    s.membership = 0.5 + excess;
    s.gradient = g * (0.5 / 255.0) * vec3(u_dims);
    return s;
}

// The surface sits where the membership crosses 0.5, on the trilinear field, not on voxel faces;
// a narrow ramp keeps the opacity smooth across it.
float boundaryOpacity(LabelSample s)
{
    return smoothstep(0.3, 0.7, s.membership);
}

// On a segment boundary the membership gradient gives the surface normal; inside (membership 1)
// the CT gradient does. Membership is scaled to read like intensity.
vec3 surfaceGradient(vec3 p, LabelSample s)
{
    return s.membership < 0.999 ? (u_gradientToWorld * s.gradient) * (u_gradientScale * 4.0) : worldGradient(p);
}

#elif defined(SEGMENTED)
layout(binding = VES_UNIT_LABELS) uniform usampler3D u_labels; // dense segment index per voxel

struct LabelSample {
    int segment;
    float membership; // always 1: a voxel belongs to its label entirely
};

LabelSample sampleLabels(vec3 p)
{
    ivec3 voxel = clamp(ivec3(floor(p * vec3(u_dims))), ivec3(0), u_dims - 1);
    return LabelSample(int(texelFetch(u_labels, voxel, 0).r), 1.0);
}

float boundaryOpacity(LabelSample s)
{
    return 1.0;
}

vec3 surfaceGradient(vec3 p, LabelSample s)
{
    return worldGradient(p);
}

#else
struct LabelSample {
    int segment; // always 0: the one TF of an unsegmented CT
    float membership;
};

LabelSample sampleLabels(vec3 p)
{
    return LabelSample(0, 1.0);
}

float boundaryOpacity(LabelSample s)
{
    return 1.0;
}

vec3 surfaceGradient(vec3 p, LabelSample s)
{
    return worldGradient(p);
}
#endif

// One sample on the ray: the CT, the label field and the classified colour and opacity of this
// step (the boundary's opacity ramp applied).
struct Sample {
    float intensity;
    LabelSample labels;
    vec4 classified;
};

Sample sampleAt(vec3 p)
{
    Sample s;
    s.intensity = texture(u_intensity, p).w;
    s.labels = sampleLabels(p);
    s.classified = classify(s.intensity, s.labels.segment);
    s.classified.a *= boundaryOpacity(s.labels);
    return s;
}

// --- The surface at a visible sample: NEEDS_GRADIENT ---

struct Surface {
    float gradientLength;    // |g| of the world-space gradient (normalized intensity per mm)
    vec3 normal;             // -g / |g|, the view direction where |g| vanishes
    float gradientMagnitude; // |g| / u_gradientScale, at most 1
};

#ifdef NEEDS_GRADIENT
Surface surfaceAt(vec3 p, LabelSample labels, vec3 viewDir)
{
    Surface surface;
    vec3 g = surfaceGradient(p, labels);
    surface.gradientLength = length(g);
    surface.normal = surface.gradientLength > 1e-6 ? -g / surface.gradientLength : viewDir;
    surface.gradientMagnitude = min(surface.gradientLength / u_gradientScale, 1.0);
    return surface;
}
#else
Surface surfaceAt(vec3 p, LabelSample labels, vec3 viewDir)
{
    return Surface(0.0, viewDir, 0.0);
}
#endif

// --- Shading: SHADING_BLINN_PHONG or SHADING_TONE ---

#if defined(SHADING_BLINN_PHONG) || defined(SHADING_TONE)
uniform Lighting u_lighting;
#ifdef SHADING_TONE
uniform ToneParameters u_tone;
#endif

vec3 shade(vec3 color, Surface surface, vec3 viewDir)
{
    if (surface.gradientLength > 1e-6) {
#ifdef SHADING_TONE
        return shadeTone(color, surface.normal, viewDir, u_lighting, u_tone);
#else
        return shadeBlinnPhong(color, surface.normal, viewDir, u_lighting);
#endif
    }
    color *= u_lighting.ambient + u_lighting.diffuse; // homogeneous region: unlit
    return color;
}
#else
vec3 shade(vec3 color, Surface surface, vec3 viewDir)
{
    return color;
}
#endif

// --- Silhouettes: MEASURE_SILHOUETTE or SILHOUETTE_DARKENING; darkening: SILHOUETTE_DARKENING ---

#if defined(MEASURE_SILHOUETTE) || defined(SILHOUETTE_DARKENING)
uniform vec3 u_silhouette; // s1, s2, p

float silhouetteOf(Surface surface, vec3 viewDir)
{
    return silhouetteness(surface.gradientMagnitude, dot(viewDir, surface.normal), u_silhouette.x, u_silhouette.y,
                          u_silhouette.z);
}
#else
float silhouetteOf(Surface surface, vec3 viewDir)
{
    return 0.0;
}
#endif

#ifdef SILHOUETTE_DARKENING
uniform float u_silhouetteDarkening;

vec3 darken(vec3 color, float sil)
{
    return color * exp(-u_silhouetteDarkening * sil);
}
#else
vec3 darken(vec3 color, float sil)
{
    return color;
}
#endif

// --- The focus lens: LENS (only with IMPORTANCE) ---

#ifdef LENS
uniform vec4 u_lens; // centre x, y in pixels, radius and soft width in pixels

// 1 inside, 0 outside, a smooth edge at least one pixel wide.
float focusWeight(vec2 fragCoord)
{
    float d = length(fragCoord - u_lens.xy);
    float soft = max(u_lens.w, 1.0);
    return 1.0 - smoothstep(u_lens.z - 0.5 * soft, u_lens.z + 0.5 * soft, d);
}
#else
float focusWeight(vec2 fragCoord)
{
    return 1.0;
}
#endif

// --- Composition: importance-aware with IMPORTANCE, else front-to-back ---

#ifdef IMPORTANCE
uniform float u_weightGlobal;
uniform vec4 u_weights;          // intensity, gradient, silhouette, segment
uniform float u_importanceBound; // no sample or background of this frame is more important
uniform float u_importanceSlack; // delta of the importance-aware early exit (see composite)
#ifdef MEASURE_SEGMENT
layout(binding = VES_UNIT_SEGMENT_IMPORTANCE) uniform samplerBuffer u_segmentImportance; // importance per segment
#endif

float importanceScaleAt(vec2 fragCoord)
{
    return u_weightGlobal * focusWeight(fragCoord);
}

// The importance of a visible sample before the pixel's scale: the variant's measures, weighted.
float sampleImportance(Sample s, Surface surface, float sil)
{
    float measure = 0.0;
#ifdef MEASURE_INTENSITY
    measure += u_weights.x * s.intensity;
#endif
#ifdef MEASURE_GRADIENT
    measure += u_weights.y * surface.gradientMagnitude;
#endif
#ifdef MEASURE_SILHOUETTE
    measure += u_weights.z * sil;
#endif
#ifdef MEASURE_SEGMENT
    measure += u_weights.w * texelFetch(u_segmentImportance, s.labels.segment).r;
#endif
    return measure;
}

// Composites a visible sample; true when the ray may stop.
bool composite(inout RayState state, vec3 color, float alpha, float measure)
{
    compositeImportanceAware(state.accumulated, state.importance, color, alpha, state.importanceScale * measure);
    // Early exit with a proven error bound. A sample of importance I <= J + delta (J the
    // accumulated importance) raises J by at most delta and, while 1 - A >= 1 - exp(-delta),
    // composites like front-to-back: all such samples together add at most 1 - A. Leaving
    // them out therefore changes the colour by at most (1 - A) + O(delta): the plain ERT
    // tolerance when delta = 1 - threshold. Without the slack J, which stays strictly below
    // the importance of the samples it came from, would never reach the bound.
    return state.accumulated.a >= u_ertThreshold &&
           state.importance + u_importanceSlack >= state.importanceScale * u_importanceBound;
}
#else
float importanceScaleAt(vec2 fragCoord)
{
    return 0.0;
}

float sampleImportance(Sample s, Surface surface, float sil)
{
    return 0.0;
}

// Composites a visible sample front to back; true when the ray may stop (early ray termination).
bool composite(inout RayState state, vec3 color, float alpha, float measure)
{
    compositeFrontToBack(state.accumulated, color, alpha);
    return state.accumulated.a >= u_ertThreshold;
}
#endif

// The pixel's colour once the ray has ended: the background behind what was accumulated, or, with
// MEASURE_BACKGROUND, the background as the ray's last sample: opaque, with its own importance.
#ifdef MEASURE_BACKGROUND
uniform float u_weightBackground;

vec4 finishRay(RayState state)
{
    compositeImportanceAware(state.accumulated, state.importance, u_background, 1.0,
                             state.importanceScale * u_weightBackground);
    return vec4(state.accumulated.rgb, 1.0);
}
#else
vec4 finishRay(RayState state)
{
    return vec4(state.accumulated.rgb + (1.0 - state.accumulated.a) * u_background, 1.0);
}
#endif

// --- Empty-space skipping: EMPTY_SPACE_SKIPPING ---

#ifdef EMPTY_SPACE_SKIPPING
// Per block: 0 where it may hold visible samples, else the chessboard distance in blocks to the nearest such block
// (at most 255; OccupancyGrid::emptyReach): every block closer than that is empty.
layout(binding = VES_UNIT_OCCUPANCY) uniform usampler3D u_occupancy;
uniform float u_blockVoxels;
#ifdef IMPORTANCE
layout(binding = VES_UNIT_BLOCK_IMPORTANCE) uniform sampler3D u_blockImportance; // per block: bound on any visible sample's measure
#endif

// How far the ray may leap from `block`: 0 not at all; k >= 1 over the cube of 2k - 1 blocks per axis around it. The
// occupancy's reach, or 1 with importance-aware composition where the block's samples are all at most delta more
// important than what is accumulated, so that it can only add what plain ERT would leave out (see composite).
int skippableReach(ivec3 block, RayState state)
{
    int reach = int(texelFetch(u_occupancy, block, 0).r);
#ifdef IMPORTANCE
    if (reach == 0 && state.accumulated.a >= u_ertThreshold &&
        state.importance + u_importanceSlack >= state.importanceScale * texelFetch(u_blockImportance, block, 0).r)
        reach = 1;
#endif
    return reach;
}

// At the sample tMm (position p) in a skippable block: moves tMm to the last sample position still inside the cube of
// blocks it may leap over, so that the loop's step lands on the first sample past it, on the same lattice as without
// skipping, and returns true.
bool skipEmptyBlock(Ray ray, vec3 p, RayState state, inout float tMm)
{
    vec3 pVoxel = p * vec3(u_dims);
    ivec3 block = ivec3(floor(pVoxel / u_blockVoxels));
    // On the volume's faces (p exactly 0 or 1, where a block index can fall outside the grid) the sample is taken.
    // Inside the grid the exit face along an axis the ray does not move along lies strictly above p, so its distance
    // below is +infinity, never 0 / 0.
    if (any(lessThan(block, ivec3(0))) || any(greaterThanEqual(block, textureSize(u_occupancy, 0))))
        return false;
    int reach = skippableReach(block, state);
    if (reach == 0)
        return false;
    vec3 voxelsPerMm = ray.direction * vec3(u_dims) / ray.lengthMm;
    vec3 exitFace = (vec3(block) + mix(vec3(float(1 - reach)), vec3(float(reach)), step(0.0, voxelsPerMm))) * u_blockVoxels;
    vec3 tFace = (exitFace - pVoxel) / voxelsPerMm;
    float dt = min(min(tFace.x, tFace.y), tFace.z);
    tMm += max(ceil(dt / u_stepMm) - 1.0, 0.0) * u_stepMm;
    return true;
}
#else
bool skipEmptyBlock(Ray ray, vec3 p, RayState state, inout float tMm)
{
    return false;
}
#endif

// --- The ID map: ID_OUTPUT ---

// Segment 0 (none) at depth -1 (mm, float bits): what a ray without a visible sample has.
uvec2 noId()
{
    return uvec2(0u, floatBitsToUint(-1.0));
}

#ifdef ID_OUTPUT
// Keeps the segment and depth of the sample contributing most, (1 - A) a, before it is composited.
void recordId(inout RayState state, Sample s, float tMm)
{
    float contribution = (1.0 - state.accumulated.a) * s.classified.a;
    if (contribution > state.bestContribution) {
        state.bestContribution = contribution;
        state.bestSegment = uint(s.labels.segment);
        state.bestDepthMm = tMm;
    }
}

uvec2 rayId(RayState state)
{
    return uvec2(state.bestSegment, floatBitsToUint(state.bestDepthMm));
}
#else
void recordId(inout RayState state, Sample s, float tMm)
{
}

uvec2 rayId(RayState state)
{
    return noId();
}
#endif

// --- Cuts (every variant): the ray's interval clipped by the removed half-spaces, and the cap ---

// Texture space: p is removed where dot(xyz, p) > w (core/raycast/CutClipping.hpp). The renderer
// checks at link time that the array holds kMaxClipHalfSpaces (core/model/Cuts.hpp).
uniform vec4 u_clipPlanes[9];
uniform int u_clipPlaneCount;
// Normalized intensity: the cap window's low end and width, the threshold below which there is no
// cap (air); w: 1 for label colours, 0 for CT grey.
uniform vec4 u_cap;

// What is left of the ray, in mm from its entry into the volume's box: [startMm, endMm) (empty
// when endMm <= startMm); onCut when the start was moved onto a cut plane or crop face.
struct Clip {
    float startMm;
    float endMm;
    bool onCut;
};

Clip clipRay(Ray ray)
{
    Clip c = Clip(0.0, ray.lengthMm, false);
    for (int i = 0; i < u_clipPlaneCount; ++i) {
        vec4 plane = u_clipPlanes[i];
        float removedAtEntry = dot(plane.xyz, ray.entry) - plane.w; // > 0: removed at t = 0
        float perMm = dot(plane.xyz, ray.direction) / ray.lengthMm;
        if (perMm == 0.0) {
            if (removedAtEntry > 0.0)
                c.endMm = -1.0; // parallel to the plane, on its removed side
            continue;
        }
        float tMm = -removedAtEntry / perMm;
        if (perMm > 0.0) {
            c.endMm = min(c.endMm, tMm);
        } else if (tMm > c.startMm) {
            c.startMm = tMm;
            c.onCut = true;
        }
    }
    return c;
}

// The cap where the ray enters the kept part through a cut at tMm (docs/RENDERING.md, "Cuts"):
// over tissue (intensity at least the threshold) an opaque, unshaded sample of the CT's grey
// under the cap window, or of the visible structure's colour; over air nothing. Composited as the
// ray's first sample, with the importance of the sample there, so that importance-aware
// composition and the lens still show what matters behind it. True when the ray may stop.
bool capCut(Ray ray, float tMm, inout RayState state)
{
    Sample s = sampleAt(ray.entry + ray.direction * (tMm / ray.lengthMm));
    if (s.intensity < u_cap.z)
        return false;
    vec3 color = vec3(clamp((s.intensity - u_cap.x) / u_cap.y, 0.0, 1.0));
    if (u_cap.w > 0.5 && s.labels.segment > 0 && s.classified.a > 0.0)
        color = s.classified.rgb;
    s.classified.a = 1.0;
    recordId(state, s, tMm);
    return composite(state, color, 1.0, sampleImportance(s, Surface(0.0, ray.viewDir, 0.0), 0.0));
}

// The first sample position at or after startMm on the ray's lattice (offset + k * step), so that
// a cut leaves the samples it does not remove where they were.
float firstSampleMm(float offsetMm, float startMm)
{
    return startMm > offsetMm ? offsetMm + ceil((startMm - offsetMm) / u_stepMm) * u_stepMm : offsetMm;
}

// --- The march ---

RayState startRay(vec2 fragCoord)
{
    return RayState(vec4(0.0), 0.0, importanceScaleAt(fragCoord), 0.0, 0u, -1.0);
}

// The whole ray for the pixel whose centre is at window position `fragCoord`: its colour and, with
// ID_OUTPUT, the segment of the largest contribution and its depth (mm along the ray, float bits;
// segment 0 and depth -1 where there is none).
struct RayResult {
    vec4 color;
    uvec2 id;
};

RayResult marchRay(vec2 fragCoord)
{
    Ray ray;
    if (!rayThrough(fragCoord, ray))
        return RayResult(vec4(u_background, 1.0), noId());
    RayState state = startRay(fragCoord);
    if (ray.lengthMm > 0.0) {
        Clip clip = clipRay(ray);
        bool stopped = clip.onCut && clip.startMm < clip.endMm && capCut(ray, clip.startMm, state);
        float firstMm = firstSampleMm(jitterOffset(fragCoord) * u_stepMm, clip.startMm);
        for (float tMm = firstMm; !stopped && tMm < clip.endMm; tMm += u_stepMm) {
            vec3 p = ray.entry + ray.direction * (tMm / ray.lengthMm);
            if (skipEmptyBlock(ray, p, state, tMm))
                continue;
            Sample s = sampleAt(p);
            if (s.classified.a <= 0.0)
                continue; // only visible samples are shaded and composited
            Surface surface = surfaceAt(p, s.labels, ray.viewDir);
            float sil = silhouetteOf(surface, ray.viewDir);
            vec3 color = darken(shade(s.classified.rgb, surface, ray.viewDir), sil);
            recordId(state, s, tMm);
            if (composite(state, color, s.classified.a, sampleImportance(s, surface, sil)))
                break;
        }
    }
    return RayResult(finishRay(state), rayId(state));
}
