#include "core/model/RenderSettingsSchema.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/util/Strings.hpp"

namespace ves {

namespace {

// Accessors of one member, as plain function pointers (the table is constant data).
template <auto Member> double getNumber(const RenderSettings& s)
{
    return s.*Member;
}
template <auto Member> void setNumber(RenderSettings& s, double v)
{
    s.*Member = v;
}
template <auto Member> double getWeight(const RenderSettings& s)
{
    return s.weights.*Member;
}
template <auto Member> void setWeight(RenderSettings& s, double v)
{
    s.weights.*Member = v;
}
template <auto Member> double getToggle(const RenderSettings& s)
{
    return (s.*Member) ? 1.0 : 0.0;
}
template <auto Member> void setToggle(RenderSettings& s, double v)
{
    s.*Member = v != 0.0;
}
template <auto Member> double getEnum(const RenderSettings& s)
{
    return static_cast<double>(static_cast<int>(s.*Member));
}
template <auto Member> void setEnum(RenderSettings& s, double v)
{
    using Enum = std::remove_reference_t<decltype(s.*Member)>;
    s.*Member = static_cast<Enum>(static_cast<int>(v));
}
template <auto Member> glm::vec3 getColor(const RenderSettings& s)
{
    return s.*Member;
}
template <auto Member> void setColor(RenderSettings& s, glm::vec3 v)
{
    s.*Member = v;
}

#define VES_NUMBER(member) &getNumber<&RenderSettings::member>, &setNumber<&RenderSettings::member>
#define VES_WEIGHT(member) &getWeight<&ImportanceWeights::member>, &setWeight<&ImportanceWeights::member>
#define VES_TOGGLE(member) &getToggle<&RenderSettings::member>, &setToggle<&RenderSettings::member>
#define VES_ENUM(member) &getEnum<&RenderSettings::member>, &setEnum<&RenderSettings::member>
#define VES_COLOR(member) nullptr, nullptr, &getColor<&RenderSettings::member>, &setColor<&RenderSettings::member>

constexpr std::array kOnOff{SettingChoice{"on", QT_TRANSLATE_NOOP("ves::RenderSettings", "on"), 1},
                            SettingChoice{"off", QT_TRANSLATE_NOOP("ves::RenderSettings", "off"), 0}};
constexpr std::array kBoundaryWords{SettingChoice{"smooth", QT_TRANSLATE_NOOP("ves::RenderSettings", "smooth"), 1},
                                    SettingChoice{"voxel", QT_TRANSLATE_NOOP("ves::RenderSettings", "voxel"), 0}};
constexpr std::array kShadingChoices{
    SettingChoice{"none", QT_TRANSLATE_NOOP("ves::RenderSettings", "None (flat)"), static_cast<int>(ShadingMode::None)},
    SettingChoice{"blinn-phong", QT_TRANSLATE_NOOP("ves::RenderSettings", "Blinn-Phong"),
                  static_cast<int>(ShadingMode::BlinnPhong)},
    SettingChoice{"tone", QT_TRANSLATE_NOOP("ves::RenderSettings", "Tone (textbook)"),
                  static_cast<int>(ShadingMode::Tone)},
};
constexpr std::array kCompositionChoices{
    SettingChoice{"dvr", QT_TRANSLATE_NOOP("ves::RenderSettings", "Front to back"),
                  static_cast<int>(CompositionMode::FrontToBack), "front-to-back"},
    SettingChoice{"importance", QT_TRANSLATE_NOOP("ves::RenderSettings", "Importance-aware"),
                  static_cast<int>(CompositionMode::ImportanceAware)},
};

using K = SettingKind;

const std::array kWeights{
    SettingField{
        "global",
        {},
        "G",
        K::Number,
        ranges::kImportanceWeight,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Overall st&rength"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How strongly importance decides what shows through; 0 looks exactly like front to back "
                          "(global weight)."),
        {},
        VES_WEIGHT(global)},
    SettingField{"intensity",
                 {},
                 "I",
                 K::Number,
                 ranges::kImportanceWeight,
                 QT_TRANSLATE_NOOP("ves::RenderSettings", "By de&nsity"),
                 QT_TRANSLATE_NOOP("ves::RenderSettings",
                                   "Dense tissue (bone, contrast-filled vessels) counts as important and shows through "
                                   "(intensity weight)."),
                 {},
                 VES_WEIGHT(intensity)},
    SettingField{
        "gradient",
        {},
        "GR",
        K::Number,
        ranges::kImportanceWeight,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "By &edges"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Places where the tissue changes abruptly, such as organ boundaries, count as important "
                          "(gradient weight)."),
        {},
        VES_WEIGHT(gradient)},
    SettingField{"silhouette",
                 {},
                 "S",
                 K::Number,
                 ranges::kImportanceWeight,
                 QT_TRANSLATE_NOOP("ves::RenderSettings", "&By outline"),
                 QT_TRANSLATE_NOOP("ves::RenderSettings",
                                   "Outlines, surfaces seen edge-on, count as important, so contours show through "
                                   "(silhouette weight; see Outlines)."),
                 {},
                 VES_WEIGHT(silhouette)},
    SettingField{
        "segment",
        {},
        "SEG",
        K::Number,
        ranges::kImportanceWeight,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "By &structure"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Each structure's own importance counts: right-click a structure in the tree to set it "
                          "(segment weight; needs a label map)."),
        {},
        VES_WEIGHT(segment)},
    SettingField{
        "background",
        {},
        "BG",
        K::Number,
        ranges::kImportanceWeight,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Bac&kground"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How important the background behind the body is: above 0 it shows through unimportant "
                          "tissue (background weight)."),
        {},
        VES_WEIGHT(background)},
};

const std::array kSilhouette{
    SettingField{
        "s1",
        {},
        "S1",
        K::Number,
        ranges::kSilhouetteEdge,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Outline s&tarts at"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How far a surface must turn away from you before it counts as outline: 0 counts every "
                          "surface, 1 only those seen exactly edge-on (s1, of 1 - |V.N|)."),
        {},
        VES_NUMBER(silhouetteS1)},
    SettingField{
        "s2",
        {},
        "S2",
        K::Number,
        ranges::kSilhouetteEdge,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Outline &full at"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How far a surface must turn away before its outline is at full strength; above 1 it "
                          "never is, which keeps outlines faint (s2, of 1 - |V.N|)."),
        {},
        VES_NUMBER(silhouetteS2)},
    SettingField{
        "p",
        {},
        "P",
        K::Number,
        ranges::kSilhouetteExponent,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Edge &selectivity"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How much weaker boundaries count in outlines: near 0 soft boundaries are outlined as "
                          "strongly as sharp ones, higher values outline only sharp ones such as bone "
                          "(p, the exponent of the gradient)."),
        {},
        VES_NUMBER(silhouetteP)},
};

const std::array kFields{
    // Lighting
    SettingField{
        "shading",
        "shading",
        "MODE",
        K::Choice,
        {},
        QT_TRANSLATE_NOOP("ves::RenderSettings", "&Lighting"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How surfaces are lit. None: flat colours, no light or shadow. Blinn-Phong: lit by a "
                          "lamp at your eye, with glossy highlights, like a photograph. Tone shading: warm colours "
                          "where the light falls and cool ones where it does not, like a textbook illustration."),
        kShadingChoices,
        VES_ENUM(shading)},
    SettingField{
        "ambient",
        "ambient",
        "X",
        K::Number,
        ranges::kLightFactor,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "&Ambient light"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Light that reaches every surface, even those facing away from the lamp: higher values "
                          "flatten the image, lower ones deepen the shadows (ambient term, a factor)."),
        {},
        VES_NUMBER(ambient)},
    SettingField{"diffuse",
                 "diffuse",
                 "X",
                 K::Number,
                 ranges::kLightFactor,
                 QT_TRANSLATE_NOOP("ves::RenderSettings", "&Direct light"),
                 QT_TRANSLATE_NOOP("ves::RenderSettings",
                                   "How much brighter surfaces facing the lamp are than those turned away; with tone "
                                   "shading, how strongly the warm and cool tones show (diffuse term, a factor)."),
                 {},
                 VES_NUMBER(diffuse)},
    SettingField{
        "specular",
        "specular",
        "X",
        K::Number,
        ranges::kLightFactor,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "&Highlights"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Brightness of the white glossy highlights that make surfaces look wet; 0 gives matt "
                          "surfaces (specular term, a factor)."),
        {},
        VES_NUMBER(specular)},
    SettingField{
        "shininess",
        "shininess",
        "X",
        K::Number,
        ranges::kShininess,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Highlight &focus"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Small values spread the highlights into broad soft sheens, large values shrink them to "
                          "small sharp spots (shininess, the Blinn-Phong exponent)."),
        {},
        VES_NUMBER(shininess)},
    SettingField{
        "warm_color",
        "warm-color",
        "R,G,B",
        K::Color,
        ranges::kColorComponent,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "&Warm tone"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Tone shading: the colour mixed into surfaces facing the light (an orange by default)."),
        {},
        VES_COLOR(warmColor)},
    SettingField{"warm_factor",
                 "warm-factor",
                 "X",
                 K::Number,
                 ranges::kToneFactor,
                 QT_TRANSLATE_NOOP("ves::RenderSettings", "Warm: own &colour"),
                 QT_TRANSLATE_NOOP("ves::RenderSettings",
                                   "Tone shading: how much of the structure's own colour shows on the side facing the "
                                   "light; 0 shows only the warm tone there (beta)."),
                 {},
                 VES_NUMBER(warmFactor)},
    SettingField{"cool_color",
                 "cool-color",
                 "R,G,B",
                 K::Color,
                 ranges::kColorComponent,
                 QT_TRANSLATE_NOOP("ves::RenderSettings", "C&ool tone"),
                 QT_TRANSLATE_NOOP("ves::RenderSettings",
                                   "Tone shading: the colour mixed into surfaces turned away from the light (a blue by "
                                   "default)."),
                 {},
                 VES_COLOR(coolColor)},
    SettingField{
        "cool_factor",
        "cool-factor",
        "X",
        K::Number,
        ranges::kToneFactor,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Cool: own colo&ur"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Tone shading: how much of the structure's own colour shows on the side turned away from "
                          "the light; 0 shows only the cool tone there (alpha)."),
        {},
        VES_NUMBER(coolFactor)},
    // Seeing through
    SettingField{
        "composition",
        "composition",
        "MODE",
        K::Choice,
        {},
        QT_TRANSLATE_NOOP("ves::RenderSettings", "La&yering"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Front to back (dvr): what is nearer hides what lies behind it, as in a photograph. "
                          "Importance-aware: important structures show through less important ones in front of "
                          "them (inside the focus lens when it is on), as in the thesis; the weights say what "
                          "counts as important."),
        kCompositionChoices,
        VES_ENUM(composition)},
    // Outlines
    SettingField{
        "silhouette_darkening",
        "darkening",
        "RHO",
        K::Number,
        ranges::kSilhouetteDarkening,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Outline &darkness"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How dark outlines are drawn, with either layering; 0 draws none, about 8 draws them "
                          "nearly black (rho)."),
        {},
        VES_NUMBER(silhouetteDarkening)},
    SettingField{
        "gradient_full_scale_hu_per_mm",
        "gradient-full-scale",
        "X",
        K::Number,
        ranges::kGradientFullScaleHuPerMm,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "S&harp edge at"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How abrupt a change of CT value counts as a fully sharp edge, in HU per millimetre: "
                          "lower values make more boundaries count as sharp, for outlines and for importance by "
                          "edges."),
        {},
        VES_NUMBER(gradientFullScaleHuPerMm)},
    // Quality and speed
    SettingField{
        "samples_per_voxel",
        "samples-per-voxel",
        "X",
        K::Number,
        ranges::kSamplesPerVoxel,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Samples per &voxel"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "How finely each ray samples the scan: more gives smoother surfaces without rings or "
                          "banding, fewer is faster."),
        {},
        VES_NUMBER(samplesPerVoxel)},
    SettingField{
        "ert_threshold",
        "ert",
        "X",
        K::Number,
        ranges::kErtThreshold,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Stop rays at &opacity"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "A ray stops once what it passed is this opaque (1: only when it lets nothing through). "
                          "Lower is faster, but may lose faint detail behind (early ray termination)."),
        {},
        VES_NUMBER(ertThreshold)},
    SettingField{
        "jitter",
        "jitter",
        "on|off",
        K::Toggle,
        {},
        QT_TRANSLATE_NOOP("ves::RenderSettings", "&Jitter ray starts"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Starts each pixel's ray at a slightly different depth, which turns wood-grain rings on "
                          "surfaces into fine, barely visible noise."),
        kOnOff,
        VES_TOGGLE(jitter)},
    SettingField{
        "empty_space_skipping",
        "empty-space-skipping",
        "on|off",
        K::Toggle,
        {},
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Skip empty s&pace"),
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Jumps over empty or hidden regions: faster, and changes no pixel."),
        kOnOff,
        VES_TOGGLE(emptySpaceSkipping)},
    SettingField{"smooth_boundaries",
                 "boundaries",
                 "MODE",
                 K::Toggle,
                 {},
                 QT_TRANSLATE_NOOP("ves::RenderSettings", "Smooth structure &boundaries"),
                 QT_TRANSLATE_NOOP("ves::RenderSettings",
                                   "Rounds off the blocky voxel steps on the surfaces of structures (smooth), which "
                                   "otherwise look terraced (voxel); needs a label map."),
                 kBoundaryWords,
                 VES_TOGGLE(smoothBoundaries)},
    SettingField{
        "interaction_resolution",
        "interaction-resolution",
        "X",
        K::Number,
        ranges::kInteractionResolution,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Drag resol&ution"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Share of the window's resolution drawn while you rotate, pan or zoom: lower keeps the "
                          "view moving smoothly, the full image follows when you stop."),
        {},
        VES_NUMBER(interactionResolution)},
    SettingField{
        "interaction_samples",
        "interaction-samples",
        "X",
        K::Number,
        ranges::kInteractionSamples,
        QT_TRANSLATE_NOOP("ves::RenderSettings", "Drag sa&mples"),
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Share of the samples per voxel used while you rotate, pan or zoom: lower is faster and "
                          "coarser."),
        {},
        VES_NUMBER(interactionSamples)},
    // View
    SettingField{"background",
                 "background",
                 "R,G,B",
                 K::Color,
                 ranges::kColorComponent,
                 QT_TRANSLATE_NOOP("ves::RenderSettings", "Back&ground"),
                 QT_TRANSLATE_NOOP("ves::RenderSettings", "The colour behind the body."),
                 {},
                 VES_COLOR(background)},
};

const std::array kGroups{
    SettingGroup{"weights", false, "weights",
                 QT_TRANSLATE_NOOP("ves::RenderSettings",
                                   "Importance weights for importance-aware composition: what counts as important."),
                 kWeights},
    SettingGroup{
        "silhouette", true, "silhouette",
        QT_TRANSLATE_NOOP("ves::RenderSettings",
                          "Silhouetteness |g|^p * smoothstep(s1, s2, 1 - |V.N|): where outlines start, where they "
                          "are full, and how selective they are for sharp edges."),
        kSilhouette},
};

#undef VES_NUMBER
#undef VES_WEIGHT
#undef VES_TOGGLE
#undef VES_ENUM
#undef VES_COLOR

// Shortest text that reads back to the same double, in the C locale ("0.3", "300", "1e-06").
std::string numberText(double v)
{
    for (int precision = 6; precision <= 17; ++precision) {
        std::ostringstream out;
        out.imbue(std::locale::classic());
        out << std::setprecision(precision) << v;
        if (parseNumber(out.str()) == v)
            return out.str();
    }
    return std::to_string(v);
}

// The same for a float (colours are stored as floats: 0.12f is "0.12", not "0.119999997").
std::string floatText(float v)
{
    for (int precision = 6; precision <= 9; ++precision) {
        std::ostringstream out;
        out.imbue(std::locale::classic());
        out << std::setprecision(precision) << v;
        if (const std::optional<double> back = parseNumber(out.str()); back && static_cast<float>(*back) == v)
            return out.str();
    }
    return numberText(v);
}

} // namespace

std::span<const SettingField> renderSettingFields()
{
    return kFields;
}

std::span<const SettingGroup> renderSettingGroups()
{
    return kGroups;
}

const SettingField& renderSetting(std::string_view path)
{
    const std::size_t dot = path.find('.');
    if (dot == std::string_view::npos) {
        for (const SettingField& f : kFields)
            if (f.key == path)
                return f;
    } else {
        for (const SettingGroup& g : kGroups)
            if (g.key == path.substr(0, dot))
                for (const SettingField& f : g.members)
                    if (f.key == path.substr(dot + 1))
                        return f;
    }
    throw std::out_of_range("no render setting '" + std::string(path) + "'");
}

std::string SettingField::valueText(const RenderSettings& settings) const
{
    switch (kind) {
    case SettingKind::Number:
        return numberText(get(settings));
    case SettingKind::Toggle:
    case SettingKind::Choice: {
        const SettingChoice* c = choiceByValue(static_cast<int>(get(settings)));
        return c ? std::string(c->word) : std::string();
    }
    case SettingKind::Color: {
        const glm::vec3 c = getColor(settings);
        return floatText(c.r) + "," + floatText(c.g) + "," + floatText(c.b);
    }
    }
    return {};
}

const SettingChoice* SettingField::choiceByWord(std::string_view word) const
{
    for (const SettingChoice& c : choices)
        if (c.word == word || (!c.alias.empty() && c.alias == word))
            return &c;
    return nullptr;
}

const SettingChoice* SettingField::choiceByValue(int value) const
{
    for (const SettingChoice& c : choices)
        if (c.value == value)
            return &c;
    return nullptr;
}

std::string SettingField::choiceWords() const
{
    std::string out;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i > 0)
            out += i + 1 == choices.size() ? " or " : ", ";
        out += choices[i].word;
    }
    return out;
}

} // namespace ves
