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
    auto* presets = new QHBoxLayout;
    auto* thesis = new QPushButton(tr("&Thesis look"));
    thesis->setObjectName("presetThesisLook");
    thesis->setToolTip(tr("Tone shading with the default warm and cool tones, importance-aware composition with "
                          "the structures' importance. Quality settings and the background are kept."));
    auto* plain = new QPushButton(tr("&Plain DVR"));
    plain->setObjectName("presetPlainDvr");
    plain->setToolTip(tr("Blinn-Phong shading and plain front-to-back composition. Quality settings and the "
                         "background are kept."));
    auto* reset = new QPushButton(tr("R&eset to defaults"));
    reset->setObjectName("resetDefaults");
    reset->setToolTip(tr("Every render setting back to its default, quality and background included."));
    presets->addWidget(thesis);
    presets->addWidget(plain);
    presets->addWidget(reset);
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
                                             const QString& toolTip, double lo, double hi, double step, int decimals,
                                             const QString& suffix, std::function<double&(RenderSettings&)> field)
{
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(name);
    spin->setDecimals(decimals); // before the range: the range is rounded to the decimals
    spin->setRange(lo, hi);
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
    auto* box = new QGroupBox(tr("Shading"));
    QFormLayout* form = makeForm(box);
    m_shadingMode = addCombo(form, "shadingMode", tr("&Shading"),
                             tr("How samples are lit: none (the transfer-function colour only), Blinn-Phong "
                                "(a headlight), or tone shading (Gooch warm and cool tones, as in the thesis)."));
    m_shadingMode->addItem(tr("None"), static_cast<int>(ShadingMode::None));
    m_shadingMode->addItem(tr("Blinn-Phong"), static_cast<int>(ShadingMode::BlinnPhong));
    m_shadingMode->addItem(tr("Tone (Gooch)"), static_cast<int>(ShadingMode::Tone));
    connect(m_shadingMode, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index < 0)
            return;
        m_scene.settings.shading = static_cast<ShadingMode>(m_shadingMode->itemData(index).toInt());
        commit();
    });

    // Ranges: SessionFile.cpp (ambient, diffuse, specular 0..10; shininess 0..1000; factors 0..1).
    track(m_lightingControls, form,
          addSpin(form, "ambient", tr("&Ambient"),
                  tr("Ambient term: the share of the sample colour shown regardless of the light (factor, no unit)."),
                  0.0, 10.0, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.ambient; }));
    track(m_lightingControls, form,
          addSpin(form, "diffuse", tr("&Diffuse"),
                  tr("Diffuse term: the share of the colour lit by the headlight; in tone shading the weight of "
                     "the warm-cool tone (factor, no unit)."),
                  0.0, 10.0, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.diffuse; }));
    track(m_lightingControls, form,
          addSpin(form, "specular", tr("Spec&ular"), tr("Strength of the white specular highlight (factor, no unit)."),
                  0.0, 10.0, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.specular; }));
    track(m_lightingControls, form,
          addSpin(form, "shininess", tr("S&hininess"),
                  tr("Blinn-Phong exponent of the highlight: larger values give a smaller, sharper highlight "
                     "(no unit)."),
                  0.0, 1000.0, 1.0, 1, {}, [](RenderSettings& s) -> double& { return s.shininess; }));
    track(m_toneControls, form,
          addColor(form, "warmColor", tr("&Warm tone"),
                   tr("Gooch warm tone (RGB 0..1) on the side facing the light; the warm factor adds the sample "
                      "colour to it."),
                   [](RenderSettings& s) -> glm::vec3& { return s.warmColor; }));
    track(m_toneControls, form,
          addSpin(form, "warmFactor", tr("Warm &factor (\u03b2)"),
                  tr("Beta: the share of the sample colour added to the warm tone (0..1)."), 0.0, 1.0, 0.05, 2, {},
                  [](RenderSettings& s) -> double& { return s.warmFactor; }));
    track(m_toneControls, form,
          addColor(form, "coolColor", tr("&Cool tone"),
                   tr("Gooch cool tone (RGB 0..1) on the side facing away from the light; the cool factor adds the "
                      "sample colour to it."),
                   [](RenderSettings& s) -> glm::vec3& { return s.coolColor; }));
    track(m_toneControls, form,
          addSpin(form, "coolFactor", tr("C&ool factor (\u03b1)"),
                  tr("Alpha: the share of the sample colour added to the cool tone (0..1)."), 0.0, 1.0, 0.05, 2, {},
                  [](RenderSettings& s) -> double& { return s.coolFactor; }));
    return box;
}

QWidget* RenderSettingsPanel::buildCompositionGroup()
{
    auto* box = new QGroupBox(tr("Composition"));
    QFormLayout* form = makeForm(box);
    m_compositionMode =
        addCombo(form, "compositionMode", tr("Co&mposition"),
                 tr("Front to back: standard direct volume rendering. Importance-aware: important samples show "
                    "through less important ones in front of them (Pinto and Freitas 2010), inside the focus "
                    "lens when it is on."));
    m_compositionMode->addItem(tr("Front to back"), static_cast<int>(CompositionMode::FrontToBack));
    m_compositionMode->addItem(tr("Importance-aware"), static_cast<int>(CompositionMode::ImportanceAware));
    connect(m_compositionMode, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index < 0)
            return;
        m_scene.settings.composition = static_cast<CompositionMode>(m_compositionMode->itemData(index).toInt());
        commit();
    });

    // Weights: 0..1e4 as in SessionFile.cpp. Sample importance is
    // global * focus * (intensity * s + gradient * |g| + silhouette * sil + segment * importance(segment)).
    const auto weight = [&](const char* name, const QString& label, const QString& toolTip,
                            double ImportanceWeights::*member) {
        track(m_importanceControls, form,
              addSpin(form, name, label, toolTip, 0.0, 1e4, 0.1, 2, {},
                      [member](RenderSettings& s) -> double& { return s.weights.*member; }));
    };
    weight("weightGlobal", tr("&Global weight"),
           tr("Scales every importance, the background's included; 0 renders exactly like front to back "
              "(factor, no unit)."),
           &ImportanceWeights::global);
    weight("weightIntensity", tr("&Intensity"),
           tr("Weight of the sample's CT intensity (0..1 over -1024..3071 HU) in its importance."),
           &ImportanceWeights::intensity);
    weight("weightGradient", tr("Gradie&nt"),
           tr("Weight of the sample's gradient magnitude |g| (0..1, 1 at the gradient full scale) in its importance."),
           &ImportanceWeights::gradient);
    weight("weightSilhouette", tr("Si&lhouette"),
           tr("Weight of the sample's silhouetteness (0..1, see Silhouettes) in its importance."),
           &ImportanceWeights::silhouette);
    weight("weightSegment", tr("St&ructure"),
           tr("Weight of the importance of the sample's structure (set per structure; needs a label map)."),
           &ImportanceWeights::segment);
    weight("weightBackground", tr("Bac&kground"),
           tr("Importance of the background behind every ray; above 0 the background shows through "
              "unimportant tissue."),
           &ImportanceWeights::background);

    m_importanceHint = new QLabel(tr("No importance measure is active (global weight 0 or every weight 0): "
                                     "this renders like front to back."));
    m_importanceHint->setObjectName("importanceHint");
    m_importanceHint->setWordWrap(true);
    form->addRow(m_importanceHint);
    return box;
}

QWidget* RenderSettingsPanel::buildSilhouetteGroup()
{
    auto* box = new QGroupBox(tr("Silhouettes and gradients"));
    QFormLayout* form = makeForm(box);
    // Silhouetteness |g|^p * smoothstep(s1, s2, 1 - |V.N|), darkening exp(-rho * sil); 0..100 as in
    // SessionFile.cpp. Used by the silhouette measure and by darkening (in either composition).
    addSpin(form, "silhouetteS1", tr("Edge &start (s1)"),
            tr("Silhouetteness starts where 1 - |V.N| (0 facing the viewer, 1 edge-on) exceeds s1 (no unit)."), 0.0,
            100.0, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.silhouetteS1; });
    addSpin(form, "silhouetteS2", tr("Edge &end (s2)"),
            tr("Silhouetteness is full where 1 - |V.N| reaches s2; above 1 it never is (no unit)."), 0.0, 100.0, 0.05,
            2, {}, [](RenderSettings& s) -> double& { return s.silhouetteS2; });
    addSpin(form, "silhouetteP", tr("E&xponent (p)"),
            tr("Exponent of |g| in the silhouetteness: small values let weak edges count like strong ones "
               "(no unit)."),
            0.0, 100.0, 0.05, 2, {}, [](RenderSettings& s) -> double& { return s.silhouetteP; });
    addSpin(form, "silhouetteDarkening", tr("&Darkening (\u03c1)"),
            tr("Darkens silhouettes by exp(-rho * silhouetteness), in either composition; 0 is off (no unit)."), 0.0,
            100.0, 0.5, 2, {}, [](RenderSettings& s) -> double& { return s.silhouetteDarkening; });
    // 1e-3..1e5 HU/mm as in SessionFile.cpp; three decimals keep the minimum above 0.
    addSpin(form, "gradientFullScale", tr("&Full scale |g|"),
            tr("Gradient magnitude, in HU per mm, that counts as |g| = 1 in the gradient and silhouette measures "
               "and in darkening."),
            1e-3, 1e5, 10.0, 3, tr(" HU/mm"), [](RenderSettings& s) -> double& { return s.gradientFullScaleHuPerMm; });
    return box;
}

QWidget* RenderSettingsPanel::buildQualityGroup()
{
    auto* box = new QGroupBox(tr("Quality"));
    QFormLayout* form = makeForm(box);
    addSpin(form, "samplesPerVoxel", tr("Samples per &voxel"),
            tr("Ray steps per voxel of the smallest voxel spacing: more is smoother and slower (0.05..64)."), 0.05,
            64.0, 0.25, 2, {}, [](RenderSettings& s) -> double& { return s.samplesPerVoxel; });
    // The session file accepts 0..1; 0 would stop every ray at once, so the panel keeps it in (0, 1].
    addSpin(form, "ertThreshold", tr("Early &ray termination"),
            tr("A ray stops once its accumulated opacity reaches this value, 0..1 (1: only when fully opaque). "
               "Lower is faster; the error per pixel is about 1 minus this value."),
            0.001, 1.0, 0.005, 3, {}, [](RenderSettings& s) -> double& { return s.ertThreshold; });
    addCheck(form, "jitter", tr("&Jitter ray starts"),
             tr("Offsets each ray's first sample by a per-pixel fraction of a step, against wood-grain rings."),
             [](RenderSettings& s) -> bool& { return s.jitter; });
    addCheck(form, "emptySpaceSkipping", tr("Skip empty s&pace"),
             tr("Jumps over blocks with no visible sample: faster, and changes no pixel."),
             [](RenderSettings& s) -> bool& { return s.emptySpaceSkipping; });
    addCheck(form, "smoothBoundaries", tr("Smooth structure &boundaries"),
             tr("Structure surfaces from a smoothed label field instead of voxel staircases; needs a label map, "
                "about 3 times slower."),
             [](RenderSettings& s) -> bool& { return s.smoothBoundaries; });
    // Fractions while the view is dragged or zoomed (R10): 0.05..1 and 0.01..1 as in SessionFile.cpp.
    addSpin(form, "interactionResolution", tr("Drag resol&ution"),
            tr("Fraction of the window resolution rendered while the view is dragged or zoomed (0.05..1)."), 0.05, 1.0,
            0.05, 2, {}, [](RenderSettings& s) -> double& { return s.interactionResolution; });
    addSpin(form, "interactionSamples", tr("Drag sa&mples"),
            tr("Fraction of the samples per voxel used while the view is dragged or zoomed (0.01..1)."), 0.01, 1.0,
            0.05, 2, {}, [](RenderSettings& s) -> double& { return s.interactionSamples; });
    return box;
}

QWidget* RenderSettingsPanel::buildBackgroundGroup()
{
    auto* box = new QGroupBox(tr("View"));
    QFormLayout* form = makeForm(box);
    addColor(form, "background", tr("Back&ground"), tr("Colour behind the volume (RGB 0..1)."),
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
    const bool importance = s.composition == CompositionMode::ImportanceAware;
    for (QWidget* w : m_lightingControls)
        w->setEnabled(lit);
    for (QWidget* w : m_toneControls)
        w->setEnabled(tone);
    for (QWidget* w : m_importanceControls)
        w->setEnabled(importance);
    m_importanceHint->setVisible(importance && !(s.weights.global > 0.0 && s.weights.anyMeasure()));
}

} // namespace ves
