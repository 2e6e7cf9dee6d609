#include "app/RenderSettingsPanel.hpp"

#include <algorithm>

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QCoreApplication>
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

namespace {

// Adds the field's label (when the form has one) to the controls that are enabled together.
void track(std::vector<QWidget*>& group, QFormLayout* form, QWidget* field)
{
    group.push_back(field);
    if (QWidget* label = form->labelForField(field))
        group.push_back(label);
}

// A text of the settings schema in the user's language (the schema marks them for lupdate).
QString settingText(std::string_view text)
{
    return QCoreApplication::translate(kSettingsTranslationContext, std::string(text).c_str());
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

QDoubleSpinBox* RenderSettingsPanel::addSpin(QFormLayout* form, const char* name, const SettingField& field,
                                             double step, int decimals)
{
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(name);
    spin->setDecimals(decimals); // before the range: the range is rounded to the decimals
    spin->setRange(field.range.lo, field.range.hi);
    spin->setSingleStep(step);
    const QString suffix = field.range.unit.empty() ? QString() : QStringLiteral(" ") + settingText(field.range.unit);
    spin->setSuffix(suffix);
    spin->setToolTip(settingText(field.help));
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
    form->addRow(settingText(field.label), spin);
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, &field](double value) {
        field.set(m_scene.settings, value);
        commit();
    });
    m_doubles.push_back({spin, &field});
    return spin;
}

QCheckBox* RenderSettingsPanel::addCheck(QFormLayout* form, const char* name, const SettingField& field)
{
    auto* box = new QCheckBox(settingText(field.label));
    box->setObjectName(name);
    box->setToolTip(settingText(field.help));
    form->addRow(box);
    connect(box, &QCheckBox::toggled, this, [this, &field](bool on) {
        field.set(m_scene.settings, on ? 1.0 : 0.0);
        commit();
    });
    m_bools.push_back({box, &field});
    return box;
}

ColorButton* RenderSettingsPanel::addColor(QFormLayout* form, const char* name, const SettingField& field)
{
    auto* button = new ColorButton;
    button->setObjectName(name);
    button->setToolTip(settingText(field.help));
    const QString label = settingText(field.label);
    QString title = label;
    button->setDialogTitle(title.remove(QLatin1Char('&')));
    form->addRow(label, button);
    connect(button, &ColorButton::colorChanged, this, [this, &field](const QColor& color) {
        field.setColor(m_scene.settings, ColorButton::toRgb(color));
        commit();
    });
    m_colors.push_back({button, &field});
    return button;
}

QComboBox* RenderSettingsPanel::addChoice(QFormLayout* form, const char* name, const SettingField& field)
{
    auto* combo = new QComboBox;
    combo->setObjectName(name);
    combo->setToolTip(settingText(field.help));
    for (const SettingChoice& choice : field.choices)
        combo->addItem(settingText(choice.label), choice.value);
    watchWheel(combo);
    form->addRow(settingText(field.label), combo);
    connect(combo, &QComboBox::currentIndexChanged, this, [this, combo, &field](int index) {
        if (index < 0)
            return;
        field.set(m_scene.settings, combo->itemData(index).toInt());
        commit();
    });
    m_choices.push_back({combo, &field});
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

// The controls below show the settings of the schema (core/model/RenderSettingsSchema.hpp): its
// labels, tooltips, ranges and units; the panel chooses only the grouping, steps and decimals.
QWidget* RenderSettingsPanel::buildShadingGroup()
{
    auto* box = new QGroupBox(tr("Lighting"));
    QFormLayout* form = makeForm(box);
    m_shadingMode = addChoice(form, "shadingMode", renderSetting("shading"));
    track(m_lightingControls, form, addSpin(form, "ambient", renderSetting("ambient"), 0.05, 2));
    track(m_lightingControls, form, addSpin(form, "diffuse", renderSetting("diffuse"), 0.05, 2));
    track(m_lightingControls, form, addSpin(form, "specular", renderSetting("specular"), 0.05, 2));
    track(m_lightingControls, form, addSpin(form, "shininess", renderSetting("shininess"), 1.0, 1));
    track(m_toneControls, form, addColor(form, "warmColor", renderSetting("warm_color")));
    track(m_toneControls, form, addSpin(form, "warmFactor", renderSetting("warm_factor"), 0.05, 2));
    track(m_toneControls, form, addColor(form, "coolColor", renderSetting("cool_color")));
    track(m_toneControls, form, addSpin(form, "coolFactor", renderSetting("cool_factor"), 0.05, 2));
    return box;
}

QWidget* RenderSettingsPanel::buildCompositionGroup()
{
    auto* box = new QGroupBox(tr("Seeing through"));
    QFormLayout* form = makeForm(box);
    m_compositionMode = addChoice(form, "compositionMode", renderSetting("composition"));
    // Sample importance is
    // global * focus * (intensity * s + gradient * |g| + silhouette * sil + segment * importance(segment)).
    const std::pair<const char*, const char*> weights[] = {
        {"weightGlobal", "weights.global"},     {"weightIntensity", "weights.intensity"},
        {"weightGradient", "weights.gradient"}, {"weightSilhouette", "weights.silhouette"},
        {"weightSegment", "weights.segment"},   {"weightBackground", "weights.background"},
    };
    for (const auto& [name, key] : weights)
        track(m_importanceControls, form, addSpin(form, name, renderSetting(key), 0.1, 2));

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
    addSpin(form, "silhouetteS1", renderSetting("silhouette.s1"), 0.05, 2);
    addSpin(form, "silhouetteS2", renderSetting("silhouette.s2"), 0.05, 2);
    addSpin(form, "silhouetteP", renderSetting("silhouette.p"), 0.05, 2);
    addSpin(form, "silhouetteDarkening", renderSetting("silhouette_darkening"), 0.5, 2);
    // Three decimals keep the minimum above 0.
    addSpin(form, "gradientFullScale", renderSetting("gradient_full_scale_hu_per_mm"), 10.0, 3);
    return box;
}

QWidget* RenderSettingsPanel::buildQualityGroup()
{
    auto* box = new QGroupBox(tr("Quality and speed"));
    QFormLayout* form = makeForm(box);
    addSpin(form, "samplesPerVoxel", renderSetting("samples_per_voxel"), 0.25, 2);
    addSpin(form, "ertThreshold", renderSetting("ert_threshold"), 0.005, 3);
    addCheck(form, "jitter", renderSetting("jitter"));
    addCheck(form, "emptySpaceSkipping", renderSetting("empty_space_skipping"));
    addCheck(form, "smoothBoundaries", renderSetting("smooth_boundaries"));
    // Fractions while the view is dragged or zoomed (R10).
    addSpin(form, "interactionResolution", renderSetting("interaction_resolution"), 0.05, 2);
    addSpin(form, "interactionSamples", renderSetting("interaction_samples"), 0.05, 2);
    return box;
}

QWidget* RenderSettingsPanel::buildBackgroundGroup()
{
    auto* box = new QGroupBox(tr("View"));
    QFormLayout* form = makeForm(box);
    addColor(form, "background", renderSetting("background"));
    return box;
}

void RenderSettingsPanel::refresh()
{
    const RenderSettings& s = m_scene.settings;
    for (const ChoiceBinding& b : m_choices) {
        const QSignalBlocker block(b.combo);
        b.combo->setCurrentIndex(b.combo->findData(static_cast<int>(b.field->get(s))));
    }
    for (const DoubleBinding& b : m_doubles) {
        const QSignalBlocker block(b.spin);
        b.spin->setValue(b.field->get(s)); // shown rounded and clamped; the scene keeps its value
    }
    for (const BoolBinding& b : m_bools) {
        const QSignalBlocker block(b.box);
        b.box->setChecked(b.field->get(s) != 0.0);
    }
    for (const ColorBinding& b : m_colors) {
        const QSignalBlocker block(b.button);
        b.button->setColor(ColorButton::toQColor(b.field->getColor(s)));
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
