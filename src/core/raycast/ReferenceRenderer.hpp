#pragma once
// A CPU reference of the GPU ray caster (shaders/raycast.frag driven by
// src/render/VolumeRenderer.cpp), in double precision, for image tests: same rays, same samples,
// same texture filtering (GL's linear filter with clamp-to-edge on the uint16-quantized CT), same
// transfer-function table, shading, measures, composition and early ray termination. It models
// the colour output only (no ID map) and neither jitter nor downsampling (see renderReference).
//
// It shares with the GPU renderer, rather than re-deriving, what decides the image: the effect set
// (ShaderVariant::forScene), the TF table (buildTfTable, the very floats the GPU samples, read by classifySample), the
// importance bound, the composition and shading formulas (Composition.hpp) and the cuts
// (cutFrame: the clip half-spaces and the cap, core/raycast/CutClipping.hpp). Smooth boundaries
// (R9) are modelled from their definition (the label shares of core/LabelSmoothing), without the
// shader's one-fetch interior path and shared gradient fetches, so tests see those shortcuts.
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Scene.hpp"
#include "core/model/Volume.hpp"
#include "core/raycast/ShaderVariant.hpp"

namespace ves {

// Premultiplied result per pixel, bottom row first (like GL), not clamped to [0, 1]: index
// y * width + x for the pixel whose centre is at window coordinates (x + 0.5, y + 0.5).
struct ReferenceImage {
    int width = 0, height = 0;
    std::vector<glm::dvec3> rgb;

    const glm::dvec3& at(int x, int y) const { return rgb[static_cast<std::size_t>(y) * width + x]; }
};

// Ray step in mm the GPU uses for this volume and scene: min spacing / samples per voxel.
double referenceStepMm(const Volume& ct, const Scene& scene);

// Renders `scene` as VolumeRenderer::render does into a width x height target (the camera's
// projection with aspect width / height and the radius of the volume's texture box).
// Preconditions, checked (std::invalid_argument): a non-empty CT, labels (if any) on the CT's
// grid, width and height > 0, and scene.settings.jitter == false (the jittered start offset is not
// modelled; the reference starts every ray at half a step, as the GPU does without jitter).
// Not modelled: the downsampling VolumeRenderer::setData applies to volumes beyond the GPU limits
// (the reference always uses full resolution, so compare only volumes the GPU takes whole), and
// empty-space skipping, which by its contract changes no pixel (the image tests check that).
ReferenceImage renderReference(const Volume& ct, const LabelMap* labels, const Scene& scene, int width, int height);

// As above with the effects given explicitly (e.g. the variant the GPU reports it used).
ReferenceImage renderReference(const Volume& ct, const LabelMap* labels, const Scene& scene, int width, int height,
                               const ShaderVariant& effects);

} // namespace ves
