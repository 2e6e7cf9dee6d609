#pragma once
// The render-settings panel (I6): every field of `Scene::settings` as a control, for a dock about
// 320 px wide. Shading (mode, Blinn-Phong terms, Gooch tones), composition (mode, importance
// weights), silhouettes and gradients, quality (sampling, ERT, jitter, empty-space skipping, smooth
// boundaries, interaction quality) and the background, plus presets. The labels speak of what a
// control does to the picture ("Outline darkness", not "rho"); each tooltip says it in plain words
// and names the technical term last, in parentheses.
//
// Invariants:
// - Each control writes exactly its own field of `scene.settings`, then bumps `scene.touch()` and
//   emits `settingsChanged()` once. Presets and reset also emit once.
// - `refresh()` shows the scene's values without writing them back and without emitting.
// - Labels, tooltips, ranges and units come from the settings schema
//   (core/model/RenderSettingsSchema.hpp) that the session files and the CLI use too, so the panel
//   never produces a scene whose session would be rejected on loading.
#include <functional>
#include <vector>

#include <QColor>
#include <QPushButton>
#include <QWidget>

#include "app/ColorButton.hpp"
#include "core/model/RenderSettingsSchema.hpp"
#include "core/model/Scene.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;

namespace ves {

class RenderSettingsPanel : public QWidget {
    Q_OBJECT
public:
    explicit RenderSettingsPanel(Scene& scene, QWidget* parent = nullptr);

    // The look presets, named in the panel by what they look like, change only the look (shading,
    // its terms and tones, composition, weights, silhouette and gradient parameters); quality settings
    // and the background are kept. Each starts from the plain look's defaults for the look fields.
    // Textbook ("tone-shaded, outlined"): tone shading, front-to-back composition, silhouette
    // darkening with the outline parameters below.
    static RenderSettings textbookLook(const RenderSettings& current);
    // Thesis look ("Importance: organs show through"): tone shading with the default warm and cool
    // colours and factors, importance-aware composition with the segment measure (global 1, segment
    // 1, the other measures 0).
    static RenderSettings thesisLook(const RenderSettings& current);
    // Photographic ("lit, glossy (Blinn-Phong)"): Blinn-Phong shading and front-to-back composition,
    // every look field at its RenderSettings{} value.
    static RenderSettings plainDvr(const RenderSettings& current);
    // Textbook outlines: silhouetteness from 1 - |V.N| = 0.5 to full edge-on (1.0), only at sharp
    // boundaries (|g|^2: the CT noise inside organs draws none), darkening rho = 8 (nearly black).
    static constexpr double kTextbookOutlineStart = 0.5, kTextbookOutlineFull = 1.0, kTextbookOutlineSharpness = 2.0,
                            kTextbookOutlineDarkening = 8.0;

public slots:
    // Re-reads every value from the scene (after it changed elsewhere, e.g. a session load);
    // writes nothing and emits nothing.
    void refresh();
    void applyTextbookLook();
    void applyThesisLook();
    void applyPlainDvr();
    // Every setting back to RenderSettings{}.
    void resetToDefaults();

signals:
    // A control, a preset or reset changed scene.settings (already touched): re-render.
    void settingsChanged();

protected:
    // Keeps the mouse wheel from changing an unfocused spin box or combo box while the panel is
    // scrolled: the wheel then scrolls the panel instead.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    // Each control shows one setting of the schema (core/model/RenderSettingsSchema.hpp).
    struct DoubleBinding {
        QDoubleSpinBox* spin;
        const SettingField* field;
    };
    struct BoolBinding {
        QCheckBox* box;
        const SettingField* field;
    };
    struct ColorBinding {
        ColorButton* button;
        const SettingField* field;
    };
    struct ChoiceBinding {
        QComboBox* combo;
        const SettingField* field;
    };

    QWidget* buildShadingGroup();
    QWidget* buildCompositionGroup();
    QWidget* buildSilhouetteGroup();
    QWidget* buildQualityGroup();
    QWidget* buildBackgroundGroup();

    // Controls bound to a setting of the schema: its label (with the mnemonic), tooltip, range and
    // unit, as the session files and the CLI accept it; `step` and `decimals` are the panel's own.
    QDoubleSpinBox* addSpin(QFormLayout* form, const char* name, const SettingField& field, double step, int decimals);
    QCheckBox* addCheck(QFormLayout* form, const char* name, const SettingField& field);
    ColorButton* addColor(QFormLayout* form, const char* name, const SettingField& field);
    QComboBox* addChoice(QFormLayout* form, const char* name, const SettingField& field);
    void watchWheel(QWidget* widget);

    // After a control changed the scene: touch, update the enabled states, emit.
    void commit();
    void replaceSettings(const RenderSettings& settings);
    // Enables the tone, lighting and importance controls according to the modes; shows the hint
    // when importance-aware composition has nothing to work with.
    void updateEnabledStates();

    Scene& m_scene;
    std::vector<DoubleBinding> m_doubles;
    std::vector<BoolBinding> m_bools;
    std::vector<ColorBinding> m_colors;
    std::vector<ChoiceBinding> m_choices;
    QComboBox* m_shadingMode = nullptr;
    QComboBox* m_compositionMode = nullptr;
    std::vector<QWidget*> m_lightingControls;   // used by Blinn-Phong and tone shading
    std::vector<QWidget*> m_toneControls;       // used by tone shading only
    std::vector<QWidget*> m_importanceControls; // used by importance-aware composition only
    QLabel* m_importanceHint = nullptr;
};

} // namespace ves
