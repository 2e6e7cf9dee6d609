#pragma once
// The scene state: the one model shared by the UI, the renderer, the CLI and the tests.
// Per-segment state, selection, render settings, focus lens and camera. Plain data; whoever
// changes it bumps `revision` (or a finer counter) so observers know what to redo.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Anatomy.hpp"
#include "core/model/Camera.hpp"
#include "core/model/Cuts.hpp"
#include "core/model/Pins.hpp"
#include "core/model/TransferFunction.hpp"
#include "core/model/Volume.hpp"

namespace ves {

enum class SegmentVisibility { Visible, Ghosted, Hidden };
std::string toString(SegmentVisibility visibility);
std::optional<SegmentVisibility> segmentVisibilityFromString(const std::string& name);

// A ghosted segment keeps this fraction of its opacity per mm: with 0.5 per mm it lets through
// about half the light over 30 cm of body, enough to read as context without hiding organs.
inline constexpr double kGhostOpacityFactor = 0.005;
// Highlight of the selected structure in the view and of its label (linear RGB).
inline constexpr glm::vec3 kSelectionColor{1.0f, 0.80f, 0.25f};
// The selected structure keeps its own hue, brightened by mixing this much white into its colour
// (mixing with white leaves the hue unchanged); the outline in kSelectionColor marks it.
inline constexpr float kSelectionBrightening = 0.25f;
// Default segment importances (importance-aware composition, the focus lens) by anatomical role
// (AnatomyRole): context (skin, fat, muscle, bone, unlabelled tissue) low, focus (organs, vessels)
// high, so that inside the lens the organs show through what covers them. With the segment weight
// 1 a focus sample behind saturated context keeps 1 - exp(-3.5), about 97 %, of its visibility.
inline constexpr double kContextImportance = 0.5;
inline constexpr double kFocusImportance = 4.0;
// The selected structure counts this much above the most important other visible structure.
inline constexpr double kSelectedImportanceMargin = 4.0;

struct SegmentState {
    std::int64_t labelValue = 0; // value in the label map (0 = unlabelled tissue)
    SegmentVisibility visibility = SegmentVisibility::Visible;
    double importance = 1.0;   // >= 0, used by importance-aware composition
    glm::vec3 color{0.8f};     // linear RGB 0..1
    double opacityPerMm = 0.5; // TF opacity scale, per mm of path

    // Opacity scale actually used: 0 when hidden, a faint fraction when ghosted.
    double effectiveOpacityPerMm() const;
};

enum class ShadingMode { None, BlinnPhong, Tone };
std::string toString(ShadingMode mode);
std::optional<ShadingMode> shadingModeFromString(const std::string& name);

enum class CompositionMode { FrontToBack, ImportanceAware };
std::string toString(CompositionMode mode); // "dvr" or "importance"
std::optional<CompositionMode> compositionModeFromString(const std::string& name);

// Weights of the importance measures (docs/RENDERING.md, "Importance-aware composition"): sample importance is
// global * focus * (intensity * s + gradient * |g| + silhouette * sil + segment * importance(seg)),
// and the background sample at the end of each ray has importance global * focus * background.
struct ImportanceWeights {
    double global = 1.0;
    double intensity = 0.0;
    double gradient = 0.0;
    double silhouette = 0.0;
    double segment = 1.0;
    double background = 0.0;
    bool anyMeasure() const { return intensity > 0 || gradient > 0 || silhouette > 0 || segment > 0 || background > 0; }
};

struct RenderSettings {
    ShadingMode shading = ShadingMode::BlinnPhong;
    CompositionMode composition = CompositionMode::FrontToBack;
    ImportanceWeights weights;
    // Silhouetteness |g|^p * smoothstep(s1, s2, 1 - |V.N|) and its darkening exp(-rho * sil).
    double silhouetteS1 = 0.4, silhouetteS2 = 3.0, silhouetteP = 0.5;
    double silhouetteDarkening = 0.0; // rho; 0 = off
    // Gradient magnitude (HU per mm) that counts as |g| = 1 in the measures.
    double gradientFullScaleHuPerMm = 300.0;
    double samplesPerVoxel = 1.0;   // ray steps per voxel of the smallest spacing
    double ertThreshold = 0.99;     // stop a ray once its accumulated opacity reaches this
    bool jitter = true;             // jittered ray starts against wood-grain artefacts
    bool emptySpaceSkipping = true; // jump over blocks with no visible sample (changes no pixel)
    bool smoothBoundaries = true;   // R9: trilinear label membership instead of voxel staircases
    // While the user drags (R10): fraction of the resolution and of the samples per voxel.
    double interactionResolution = 0.5, interactionSamples = 0.5;
    glm::vec3 background{0.12f, 0.13f, 0.16f};
    double ambient = 0.3, diffuse = 0.7, specular = 0.25, shininess = 24.0;
    // Gooch tones: orange warm and blue cool base colours, the TF colour blended in by the factors.
    glm::vec3 warmColor{0.3f, 0.15f, 0.0f}, coolColor{0.0f, 0.0f, 0.35f};
    double warmFactor = 0.8, coolFactor = 0.3;
};

struct FocusLens {
    bool enabled = false;
    glm::dvec2 centre{0.5, 0.5}; // normalized viewport coordinates, (0, 0) bottom left
    double radius = 0.2;         // relative to min(width, height)
    double softWidth = 0.02;     // soft edge, relative to min(width, height)
};

struct Scene {
    // Indexed by dense segment index of the label map; [0] is unlabelled tissue. A scene without a
    // label map has one entry and uses `globalTf`.
    std::vector<SegmentState> segments;
    bool segmented = false;
    TransferFunction globalTf = defaultCtTransferFunction();
    int selectedSegment = -1;
    // Segments highlighted like the selected one: the members of a body system selected in the tree.
    std::vector<int> highlightedSegments;
    RenderSettings settings;
    FocusLens lens;
    Cuts cuts;             // cut planes, crop box and what their faces show (core/model/Cuts.hpp)
    std::vector<Pin> pins; // numbered marks with notes, at most kMaxPins (core/model/Pins.hpp)
    Camera camera;
    // Counters observers compare to decide what to recompute.
    std::uint64_t revision = 0;

    void touch() { ++revision; }
    // Default state for a data set: colours and opacities from the description.
    static Scene forData(const LabelMap* labels, const Anatomy& anatomy);
    int segmentOfLabel(std::int64_t labelValue) const;
    // TF of a segment with its state applied (hidden: all zero opacity).
    TransferFunction segmentTf(std::size_t segment) const;
    // The importance the renderers use per segment: 0 when hidden; the selected structure (when
    // shown) at least kSelectedImportanceMargin above every other one, so the lens reveals it.
    std::vector<double> effectiveImportances() const;
    // Whether frames use importance-aware composition: when the setting asks for it, and always
    // while the focus lens is on (inside the lens it acts, outside it the composition is the
    // plain one by definition), so turning the lens on always does something and the setting
    // keeps what the user chose. Used by the shader variant, and so by every front end.
    bool importanceCompositionActive() const
    {
        return settings.composition == CompositionMode::ImportanceAware || lens.enabled;
    }
};

// Segments a name or id refers to: a label id, a caption, synonym or localized caption of a
// structure (case-insensitive), or the name of a group (all structures in it). Throws
// LoadError naming the query when nothing matches.
std::vector<std::size_t> segmentsMatching(const Anatomy& anatomy, const Scene& scene, const std::string& query);

} // namespace ves
