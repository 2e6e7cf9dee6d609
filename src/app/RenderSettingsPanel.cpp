#include "app/RenderSettingsPanel.hpp"

#include <algorithm>

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace ves {

// ---------------------------------------------------------------------------------------------
// ColorButton

ColorButton::ColorButton(QWidget* parent) : QPushButton(parent)
{
    connect(this, &QPushButton::clicked, this, &ColorButton::chooseColor);
    updateSwatch();
}

void ColorButton::setColor(const QColor& color)
{
    QColor opaque = color.toRgb();
    opaque.setAlphaF(1.0f);
    if (opaque == m_color)
        return;
    m_color = opaque;
    updateSwatch();
    emit colorChanged(m_color);
}

QColor ColorButton::toQColor(const glm::vec3& rgb)
{
    return QColor::fromRgbF(std::clamp(rgb.r, 0.0f, 1.0f), std::clamp(rgb.g, 0.0f, 1.0f),
                            std::clamp(rgb.b, 0.0f, 1.0f));
}

glm::vec3 ColorButton::toRgb(const QColor& color)
{
    const QColor c = color.toRgb();
    return {c.redF(), c.greenF(), c.blueF()};
}

void ColorButton::chooseColor()
{
    const QColor chosen = QColorDialog::getColor(m_color, this, m_dialogTitle);
    if (chosen.isValid())
        setColor(chosen);
}

void ColorButton::updateSwatch()
{
    const int h = fontMetrics().height();
    QPixmap swatch(2 * h, h);
    swatch.fill(m_color);
    QPainter painter(&swatch);
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawRect(0, 0, swatch.width() - 1, swatch.height() - 1);
    painter.end();
    setIcon(QIcon(swatch));
    setIconSize(swatch.size());
    setText(m_color.name(QColor::HexRgb));
}

// ---------------------------------------------------------------------------------------------
// RenderSettingsPanel

namespace {

// Adds the field's label (when the form has one) to the controls that are enabled together.
void track(std::vector<QWidget*>& group, QFormLayout* form, QWidget* field)
{
    group.push_back(field);
    if (QWidget* label = form->labelForField(field))
        group.push_back(label);
}

QFormLayout* makeForm(QGroupBox* box)
{
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::DontWrapRows);
    return form;
}

} // namespace

RenderSettingsPanel::RenderSettingsPanel(Scene& scene, QWidget* parent) : QWidget(parent), m_scene(scene)
{
    // Looks, named by what they look like; each changes only the look (see the header).
    auto* presets = new QVBoxLayout;
    const auto presetButton = [&](const char* name, const QString& text, const QString& tip) {
        auto* b = new QPushButton(text);
        b->setObjectName(name);
        b->setToolTip(tip);
        presets->addWidget(b);
        return b;
    };
    QPushButton* textbook = presetButton(
        "presetTextbook", tr("&Textbook: tone-shaded, outlined"),
        tr("Like a textbook illustration: warm and cool tones instead of light and shadow, and dark outlines "
           "along the edges of structures. Quality settings and the background are kept."));
    QPushButton* plain =
        presetButton("presetPlainDvr", tr("&Photographic: lit, glossy (Blinn-Phong)"),
                     tr("Like a photograph: a lamp at your eye with glossy highlights, nearer structures hiding "
                        "those behind. Quality settings and the background are kept."));
    QPushButton* thesis = presetButton(
        "presetThesisLook", tr("&Importance: organs show through (thesis)"),
        tr("The thesis look: tone shading, and important structures showing through less important ones in "
           "front of them (set a structure's importance by right-clicking it in the tree). Quality settings "
           "and the background are kept."));
    QPushButton* reset = presetButton("resetDefaults", tr("R&eset to defaults"),
                                      tr("Every render setting back to its default, quality and background included."));
    connect(textbook, &QPushButton::clicked, this, &RenderSettingsPanel::applyTextbookLook);
    connect(thesis, &QPushButton::clicked, this, &RenderSettingsPanel::applyThesisLook);
    connect(plain, &QPushButton::clicked, this, &RenderSettingsPanel::applyPlainDvr);
    connect(reset, &QPushButton::clicked, this, &RenderSettingsPanel::resetToDefaults);

    auto* content = new QWidget;
    auto* column = new QVBoxLayout(content);
    column->setContentsMargins(0, 0, 0, 0);
    column->addWidget(buildShadingGroup());
    column->addWidget(buildCompositionGroup());
    column->addWidget(buildSilhouetteGroup());
    column->addWidget(buildQualityGroup());
    column->addWidget(buildBackgroundGroup());
    column->addStretch(1);

    auto* scroll = new QScrollArea;
    scroll->setObjectName("settingsScroll");
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    scroll->setWidget(content);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(presets);
    layout->addWidget(scroll, 1);

    refresh();
}

QDoubleSpinBox* RenderSettingsPanel::addSpin(QFormLayout* form, const char* name, const QString& label,
                                             const QString& toolTip, const NumericRange& range, double step,
                                             int decimals, const QString& suffix,
                                             std::function<double&(RenderSettings&)> field)
{
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(name);
    spin->setDecimals(decimals); // before the range: the range is rounded to the decimals
    spin->setRange(range.lo, range.hi);
    spin->setSingleStep(step);
    spin->setSuffix(suffix);
    spin->setToolTip(toolTip);
    spin->setAccelerated(true);
    // Typing "300" renders once, on Enter or when focus leaves, not for 3, 30 and 300.
    spin->setKeyboardTracking(false);
    spin->setAlignment(Qt::AlignRight);
    // Qt sizes a spin box for its longest possible text (e.g. "100000.000 HU/mm"); the values in use
    // are much shorter, and the panel must fit a narrow dock.
    const QFontMetrics metrics = spin->fontMetrics();
    spin->setMinimumWidth(
        std::min(spin->minimumSizeHint().width(), metrics.horizontalAdvance(QStringLiteral("0000.00") + suffix) + 32));
    watchWheel(spin);
    form->addRow(label, spin);
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, field](double value) {
        field(m_scene.settings) = value;
        commit();
    });
    m_doubles.push_back({spin, std::move(field)});
    return spin;
}

QCheckBox* RenderSettingsPanel::addCheck(QFormLayout* form, const char* name, const QString& text,
                                         const QString& toolTip, std::function<bool&(RenderSettings&)> field)
{
    auto* box = new QCheckBox(text);
    box->setObjectName(name);
    box->setToolTip(toolTip);
    form->addRow(box);
    connect(box, &QCheckBox::toggled, this, [this, field](bool on) {
        field(m_scene.settings) = on;
        commit();
    });
    m_bools.push_back({box, std::move(field)});
    return box;
}

ColorButton* RenderSettingsPanel::addColor(QFormLayout* form, const char* name, const QString& label,
                                           const QString& toolTip, std::function<glm::vec3&(RenderSettings&)> field)
{
    auto* button = new ColorButton;
    button->setObjectName(name);
    button->setToolTip(toolTip);
    QString title = label;
    button->setDialogTitle(title.remove(QLatin1Char('&')));
    form->addRow(label, button);
    connect(button, &ColorButton::colorChanged, this, [this, field](const QColor& color) {
        field(m_scene.settings) = ColorButton::toRgb(color);
        commit();
    });
    m_colors.push_back({button, std::move(field)});
    return button;
}

QComboBox* RenderSettingsPanel::addCombo(QFormLayout* form, const char* name, const QString& label,
                                         const QString& toolTip)
{
    auto* combo = new QComboBox;
    combo->setObjectName(name);
    combo->setToolTip(toolTip);
    watchWheel(combo);
    form->addRow(label, combo);
    return combo;
}

void RenderSettingsPanel::watchWheel(QWidget* widget)
{
    widget->setFocusPolicy(Qt::StrongFocus); // not Qt::WheelFocus: the wheel alone never focuses it
    widget->installEventFilter(this);
}

bool RenderSettingsPanel::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Wheel) {
        auto* widget = qobject_cast<QWidget*>(watched);
        if (widget && !widget->hasFocus()) {
            event->ignore(); // propagates to the scroll area
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

QWidget* RenderSettingsPanel::buildShadingGroup()
{
    auto* box = new QGroupBox(tr("Lighting"));
    QFormLayout* form = makeForm(box);
    m_shadingMode = addCombo(form, "shadingMode", tr("&Lighting"),
                             tr("How surfaces are lit. None: flat colours, no light or shadow. Blinn-Phong: lit "
                                "by a lamp at your eye, with glossy highlights, like a photograph. Tone shading: "
                                "warm colours where the light falls and cool ones where it does not, like a "
                                "textbook illustration."));
    m_shadingMode->addItem(tr("None (flat)"), static_cast<int>(ShadingMode::None));
    m_shadingMode->addItem(tr("Blinn-Phong"), static_cast<int>(ShadingMode::BlinnPhong));
    m_shadingMode->addItem(tr("Tone (textbook)"), static_cast<int>(ShadingMode::Tone));
    connect(m_shadingMode, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index < 0)
            return;
        m_scene.settings.shading = static_cast<ShadingMode>(m_shadingMode->itemData(index).toInt());
        commit();
    });

    // Every range: core/SettingRanges.hpp, shared with the session files and the CLI.
    track(m_lightingControls, form,
          addSpin(form, "ambient", tr("&Ambient light"),
                  tr("Light that reaches every surface, even those facing away from the lamp: higher values "
                     "flatten the image, lower ones deepen the shadows (ambient term, a factor)."),
                  ranges::kLightFactor, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.ambient; }));
    track(m_lightingControls, form,
          addSpin(form, "diffuse", tr("&Direct light"),
                  tr("How much brighter surfaces facing the lamp are than those turned away; with tone shading, "
                     "how strongly the warm and cool tones show (diffuse term, a factor)."),
                  ranges::kLightFactor, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.diffuse; }));
    track(m_lightingControls, form,
          addSpin(form, "specular", tr("&Highlights"),
                  tr("Brightness of the white glossy highlights that make surfaces look wet; 0 gives matt "
                     "surfaces (specular term, a factor)."),
                  ranges::kLightFactor, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.specular; }));
    track(m_lightingControls, form,
          addSpin(form, "shininess", tr("Highlight &focus"),
                  tr("Small values spread the highlights into broad soft sheens, large values shrink them to "
                     "small sharp spots (shininess, the Blinn-Phong exponent)."),
                  ranges::kShininess, 1.0, 1, {}, [](RenderSettings& s) -> double& { return s.shininess; }));
    track(m_toneControls, form,
          addColor(form, "warmColor", tr("&Warm tone"),
                   tr("Tone shading: the colour mixed into surfaces facing the light (an orange by default)."),
                   [](RenderSettings& s) -> glm::vec3& { return s.warmColor; }));
    track(m_toneControls, form,
          addSpin(form, "warmFactor", tr("Warm: own &colour"),
                  tr("Tone shading: how much of the structure's own colour shows on the side facing the light; "
                     "0 shows only the warm tone there (beta, 0..1)."),
                  ranges::kToneFactor, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.warmFactor; }));
    track(m_toneControls, form,
          addColor(form, "coolColor", tr("C&ool tone"),
                   tr("Tone shading: the colour mixed into surfaces turned away from the light (a blue by "
                      "default)."),
                   [](RenderSettings& s) -> glm::vec3& { return s.coolColor; }));
    track(m_toneControls, form,
          addSpin(form, "coolFactor", tr("Cool: own colo&ur"),
                  tr("Tone shading: how much of the structure's own colour shows on the side turned away from "
                     "the light; 0 shows only the cool tone there (alpha, 0..1)."),
                  ranges::kToneFactor, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.coolFactor; }));
    return box;
}

QWidget* RenderSettingsPanel::buildCompositionGroup()
{
    auto* box = new QGroupBox(tr("Seeing through"));
    QFormLayout* form = makeForm(box);
    m_compositionMode =
        addCombo(form, "compositionMode", tr("La&yering"),
                 tr("Front to back: what is nearer hides what lies behind it, as in a photograph. "
                    "Importance-aware: important structures show through less important ones in front of "
                    "them (inside the focus lens when it is on), as in the thesis; the weights below say what "
                    "counts as important."));
    m_compositionMode->addItem(tr("Front to back"), static_cast<int>(CompositionMode::FrontToBack));
    m_compositionMode->addItem(tr("Importance-aware"), static_cast<int>(CompositionMode::ImportanceAware));
    connect(m_compositionMode, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index < 0)
            return;
        m_scene.settings.composition = static_cast<CompositionMode>(m_compositionMode->itemData(index).toInt());
        commit();
    });

    // Sample importance is
    // global * focus * (intensity * s + gradient * |g| + silhouette * sil + segment * importance(segment)).
    const auto weight = [&](const char* name, const QString& label, const QString& toolTip,
                            double ImportanceWeights::*member) {
        track(m_importanceControls, form,
              addSpin(form, name, label, toolTip, ranges::kImportanceWeight, 0.1, 2, {},
                      [member](RenderSettings& s) -> double& { return s.weights.*member; }));
    };
    weight("weightGlobal", tr("Overall st&rength"),
           tr("How strongly importance decides what shows through; 0 looks exactly like front to back "
              "(global weight)."),
           &ImportanceWeights::global);
    weight("weightIntensity", tr("By de&nsity"),
           tr("Dense tissue (bone, contrast-filled vessels) counts as important and shows through "
              "(intensity weight)."),
           &ImportanceWeights::intensity);
    weight("weightGradient", tr("By &edges"),
           tr("Places where the tissue changes abruptly, such as organ boundaries, count as important "
              "(gradient weight)."),
           &ImportanceWeights::gradient);
    weight("weightSilhouette", tr("&By outline"),
           tr("Outlines, surfaces seen edge-on, count as important, so contours show through (silhouette "
              "weight; see Outlines)."),
           &ImportanceWeights::silhouette);
    weight("weightSegment", tr("By &structure"),
           tr("Each structure's own importance counts: right-click a structure in the tree to set it "
              "(segment weight; needs a label map)."),
           &ImportanceWeights::segment);
    weight("weightBackground", tr("Bac&kground"),
           tr("How important the background behind the body is: above 0 it shows through unimportant "
              "tissue (background weight)."),
           &ImportanceWeights::background);

    m_importanceHint = new QLabel(tr("Nothing counts as important (overall strength 0 or every weight 0): "
                                     "this looks like front to back."));
    m_importanceHint->setObjectName("importanceHint");
    m_importanceHint->setWordWrap(true);
    form->addRow(m_importanceHint);
    return box;
}

QWidget* RenderSettingsPanel::buildSilhouetteGroup()
{
    auto* box = new QGroupBox(tr("Outlines"));
    QFormLayout* form = makeForm(box);
    // Silhouetteness |g|^p * smoothstep(s1, s2, 1 - |V.N|), darkening exp(-rho * sil).
    // Used by the outline measure and by darkening (in either layering).
    addSpin(form, "silhouetteS1", tr("Outline s&tarts at"),
            tr("How far a surface must turn away from you before it counts as outline: 0 counts every "
               "surface, 1 only those seen exactly edge-on (s1, of 1 - |V.N|)."),
            ranges::kSilhouetteEdge, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.silhouetteS1; });
    addSpin(form, "silhouetteS2", tr("Outline &full at"),
            tr("How far a surface must turn away before its outline is at full strength; above 1 it never "
               "is, which keeps outlines faint (s2, of 1 - |V.N|)."),
            ranges::kSilhouetteEdge, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.silhouetteS2; });
    addSpin(form, "silhouetteP", tr("Edge &selectivity"),
            tr("How much weaker boundaries count in outlines: near 0 soft boundaries are outlined as "
               "strongly as sharp ones, higher values outline only sharp ones such as bone "
               "(p, the exponent of the gradient)."),
            ranges::kSilhouetteExponent, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.silhouetteP; });
    addSpin(form, "silhouetteDarkening", tr("Outline &darkness"),
            tr("How dark outlines are drawn, with either layering; 0 draws none, about 8 draws them "
               "nearly black (rho)."),
            ranges::kSilhouetteDarkening, 0.5, 2, {},
            [](RenderSettings& s) -> double& { return s.silhouetteDarkening; });
    // Three decimals keep the minimum above 0.
    addSpin(form, "gradientFullScale", tr("S&harp edge at"),
            tr("How abrupt a change of CT value counts as a fully sharp edge, in HU per millimetre: lower "
               "values make more boundaries count as sharp, for outlines and for importance by edges "
               "density."),
            ranges::kGradientFullScaleHuPerMm, 10.0, 3, tr(" HU/mm"),
            [](RenderSettings& s) -> double& { return s.gradientFullScaleHuPerMm; });
    return box;
}

QWidget* RenderSettingsPanel::buildQualityGroup()
{
    auto* box = new QGroupBox(tr("Quality and speed"));
    QFormLayout* form = makeForm(box);
    addSpin(form, "samplesPerVoxel", tr("Samples per &voxel"),
            tr("How finely each ray samples the scan: more gives smoother surfaces without rings or "
               "banding, fewer is faster (0.05..64)."),
            ranges::kSamplesPerVoxel, 0.25, 2, {}, [](RenderSettings& s) -> double& { return s.samplesPerVoxel; });
    addSpin(form, "ertThreshold", tr("Stop rays at &opacity"),
            tr("A ray stops once what it passed is this opaque (0..1; 1: only when it lets nothing through). "
               "Lower is faster, but may lose faint detail behind (early ray termination)."),
            ranges::kErtThreshold, 0.005, 3, {}, [](RenderSettings& s) -> double& { return s.ertThreshold; });
    addCheck(form, "jitter", tr("&Jitter ray starts"),
             tr("Starts each pixel's ray at a slightly different depth, which turns wood-grain rings on "
                "surfaces into fine, barely visible noise."),
             [](RenderSettings& s) -> bool& { return s.jitter; });
    addCheck(form, "emptySpaceSkipping", tr("Skip empty s&pace"),
             tr("Jumps over empty or hidden regions: faster, and changes no pixel."),
             [](RenderSettings& s) -> bool& { return s.emptySpaceSkipping; });
    addCheck(form, "smoothBoundaries", tr("Smooth structure &boundaries"),
             tr("Rounds off the blocky voxel steps on the surfaces of structures, which otherwise look "
                "terraced; needs a label map, and costs some speed."),
             [](RenderSettings& s) -> bool& { return s.smoothBoundaries; });
    // Fractions while the view is dragged or zoomed (R10).
    addSpin(form, "interactionResolution", tr("Drag resol&ution"),
            tr("Share of the window's resolution drawn while you rotate, pan or zoom: lower keeps the view "
               "moving smoothly, the full image follows when you stop (0.05..1)."),
            ranges::kInteractionResolution, 0.05, 2, {},
            [](RenderSettings& s) -> double& { return s.interactionResolution; });
    addSpin(form, "interactionSamples", tr("Drag sa&mples"),
            tr("Share of the samples per voxel used while you rotate, pan or zoom: lower is faster and "
               "coarser (0.01..1)."),
            ranges::kInteractionSamples, 0.05, 2, {},
            [](RenderSettings& s) -> double& { return s.interactionSamples; });
    return box;
}

QWidget* RenderSettingsPanel::buildBackgroundGroup()
{
    auto* box = new QGroupBox(tr("View"));
    QFormLayout* form = makeForm(box);
    addColor(form, "background", tr("Back&ground"), tr("The colour behind the body."),
             [](RenderSettings& s) -> glm::vec3& { return s.background; });
    return box;
}

void RenderSettingsPanel::refresh()
{
    const RenderSettings& s = m_scene.settings;
    {
        const QSignalBlocker block(m_shadingMode);
        m_shadingMode->setCurrentIndex(m_shadingMode->findData(static_cast<int>(s.shading)));
    }
    {
        const QSignalBlocker block(m_compositionMode);
        m_compositionMode->setCurrentIndex(m_compositionMode->findData(static_cast<int>(s.composition)));
    }
    // The field accessors take a mutable RenderSettings; they are only read here.
    RenderSettings copy = s;
    for (const DoubleBinding& b : m_doubles) {
        const QSignalBlocker block(b.spin);
        b.spin->setValue(b.field(copy)); // shown rounded and clamped; the scene keeps its value
    }
    for (const BoolBinding& b : m_bools) {
        const QSignalBlocker block(b.box);
        b.box->setChecked(b.field(copy));
    }
    for (const ColorBinding& b : m_colors) {
        const QSignalBlocker block(b.button);
        b.button->setColor(ColorButton::toQColor(b.field(copy)));
    }
    updateEnabledStates();
}

RenderSettings RenderSettingsPanel::plainDvr(const RenderSettings& current)
{
    const RenderSettings defaults;
    RenderSettings s = current;
    s.shading = ShadingMode::BlinnPhong;
    s.composition = CompositionMode::FrontToBack;
    s.weights = defaults.weights;
    s.silhouetteS1 = defaults.silhouetteS1;
    s.silhouetteS2 = defaults.silhouetteS2;
    s.silhouetteP = defaults.silhouetteP;
    s.silhouetteDarkening = defaults.silhouetteDarkening;
    s.gradientFullScaleHuPerMm = defaults.gradientFullScaleHuPerMm;
    s.ambient = defaults.ambient;
    s.diffuse = defaults.diffuse;
    s.specular = defaults.specular;
    s.shininess = defaults.shininess;
    s.warmColor = defaults.warmColor;
    s.coolColor = defaults.coolColor;
    s.warmFactor = defaults.warmFactor;
    s.coolFactor = defaults.coolFactor;
    return s;
}

RenderSettings RenderSettingsPanel::thesisLook(const RenderSettings& current)
{
    RenderSettings s = plainDvr(current);
    s.shading = ShadingMode::Tone;
    s.composition = CompositionMode::ImportanceAware;
    s.weights.global = 1.0;
    s.weights.intensity = 0.0;
    s.weights.gradient = 0.0;
    s.weights.silhouette = 0.0;
    s.weights.segment = 1.0;
    s.weights.background = 0.0;
    return s;
}

RenderSettings RenderSettingsPanel::textbookLook(const RenderSettings& current)
{
    RenderSettings s = plainDvr(current);
    s.shading = ShadingMode::Tone;
    // Outlines: dark lines where a surface turns edge-on to the viewer, at sharp boundaries only.
    s.silhouetteS1 = kTextbookOutlineStart;
    s.silhouetteS2 = kTextbookOutlineFull;
    s.silhouetteP = kTextbookOutlineSharpness;
    s.silhouetteDarkening = kTextbookOutlineDarkening;
    return s;
}

void RenderSettingsPanel::applyTextbookLook()
{
    replaceSettings(textbookLook(m_scene.settings));
}

void RenderSettingsPanel::applyThesisLook()
{
    replaceSettings(thesisLook(m_scene.settings));
}

void RenderSettingsPanel::applyPlainDvr()
{
    replaceSettings(plainDvr(m_scene.settings));
}

void RenderSettingsPanel::resetToDefaults()
{
    replaceSettings(RenderSettings{});
}

void RenderSettingsPanel::replaceSettings(const RenderSettings& settings)
{
    m_scene.settings = settings;
    refresh();
    m_scene.touch();
    emit settingsChanged();
}

void RenderSettingsPanel::commit()
{
    m_scene.touch();
    updateEnabledStates();
    emit settingsChanged();
}

void RenderSettingsPanel::updateEnabledStates()
{
    const RenderSettings& s = m_scene.settings;
    const bool lit = s.shading != ShadingMode::None;
    const bool tone = s.shading == ShadingMode::Tone;
    // The lens makes frames importance-aware inside it whatever the composition setting: its
    // weights then matter too.
    const bool importance = m_scene.importanceCompositionActive();
    for (QWidget* w : m_lightingControls)
        w->setEnabled(lit);
    for (QWidget* w : m_toneControls)
        w->setEnabled(tone);
    for (QWidget* w : m_importanceControls)
        w->setEnabled(importance);
    m_importanceHint->setVisible(importance && !(s.weights.global > 0.0 && s.weights.anyMeasure()));
}

} // namespace ves
