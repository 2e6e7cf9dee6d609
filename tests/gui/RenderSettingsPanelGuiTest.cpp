// The render-settings panel (I6) on a plain scene, no GL: every control writes exactly its field
// of scene.settings (and touches the scene and emits once), refresh() shows the scene without
// emitting, presets set their documented values, modes enable their controls, the widgets clamp
// to the ranges the session file accepts, and the panel fits a 320 px dock.
#include <clocale>
#include <functional>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QtTest>

#include "app/RenderSettingsPanel.hpp"
#include "core/io/SessionFile.hpp"
#include "core/model/RenderSettingsSchema.hpp"

using namespace ves;

using DoubleField = std::function<double&(RenderSettings&)>;
Q_DECLARE_METATYPE(DoubleField)

namespace {

// Every settings field, through the session file's writer (which writes all of them).
QString settingsText(const RenderSettings& settings)
{
    Scene scene;
    scene.settings = settings;
    return QString::fromStdString(writeSessionJson(scene));
}

bool near(const glm::vec3& a, const glm::vec3& b)
{
    return glm::all(glm::lessThan(glm::abs(a - b), glm::vec3(1e-4f)));
}

} // namespace

class RenderSettingsPanelGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { std::setlocale(LC_NUMERIC, "C"); }

    void init()
    {
        m_scene = std::make_unique<Scene>();
        m_panel = std::make_unique<RenderSettingsPanel>(*m_scene);
        m_spy = std::make_unique<QSignalSpy>(m_panel.get(), &RenderSettingsPanel::settingsChanged);
    }

    void cleanup()
    {
        m_spy.reset();
        m_panel.reset();
        m_scene.reset();
    }

    void startsWithTheSceneValues()
    {
        QCOMPARE(m_spy->count(), 0);
        QCOMPARE(m_scene->revision, std::uint64_t{0});
        QCOMPARE(spin("ambient")->value(), RenderSettings{}.ambient);
        QCOMPARE(spin("ertThreshold")->value(), RenderSettings{}.ertThreshold);
        QCOMPARE(combo("shadingMode")->currentData().toInt(), static_cast<int>(ShadingMode::BlinnPhong));
        QCOMPARE(combo("compositionMode")->currentData().toInt(), static_cast<int>(CompositionMode::FrontToBack));
        QVERIFY(check("jitter")->isChecked());
        QVERIFY(check("smoothBoundaries")->isChecked()); // smooth boundaries are the default
        QVERIFY(near(ColorButton::toRgb(color("background")->color()), RenderSettings{}.background));
    }

    void eachSpinBoxWritesExactlyItsField_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<double>("value");
        QTest::addColumn<DoubleField>("field");
        const auto row = [](const char* name, double value, DoubleField field) {
            QTest::newRow(name) << QString(name) << value << field;
        };
        row("ambient", 0.45, [](RenderSettings& s) -> double& { return s.ambient; });
        row("diffuse", 1.25, [](RenderSettings& s) -> double& { return s.diffuse; });
        row("specular", 0.6, [](RenderSettings& s) -> double& { return s.specular; });
        row("shininess", 80.5, [](RenderSettings& s) -> double& { return s.shininess; });
        row("warmFactor", 0.55, [](RenderSettings& s) -> double& { return s.warmFactor; });
        row("coolFactor", 0.65, [](RenderSettings& s) -> double& { return s.coolFactor; });
        row("weightGlobal", 2.5, [](RenderSettings& s) -> double& { return s.weights.global; });
        row("weightIntensity", 1.5, [](RenderSettings& s) -> double& { return s.weights.intensity; });
        row("weightGradient", 3.25, [](RenderSettings& s) -> double& { return s.weights.gradient; });
        row("weightSilhouette", 4.0, [](RenderSettings& s) -> double& { return s.weights.silhouette; });
        row("weightSegment", 7.5, [](RenderSettings& s) -> double& { return s.weights.segment; });
        row("weightBackground", 3.0, [](RenderSettings& s) -> double& { return s.weights.background; });
        row("silhouetteS1", 0.25, [](RenderSettings& s) -> double& { return s.silhouetteS1; });
        row("silhouetteS2", 1.5, [](RenderSettings& s) -> double& { return s.silhouetteS2; });
        row("silhouetteP", 2.0, [](RenderSettings& s) -> double& { return s.silhouetteP; });
        row("silhouetteDarkening", 8.0, [](RenderSettings& s) -> double& { return s.silhouetteDarkening; });
        row("gradientFullScale", 450.0, [](RenderSettings& s) -> double& { return s.gradientFullScaleHuPerMm; });
        row("samplesPerVoxel", 2.5, [](RenderSettings& s) -> double& { return s.samplesPerVoxel; });
        row("ertThreshold", 0.955, [](RenderSettings& s) -> double& { return s.ertThreshold; });
        row("interactionResolution", 0.75, [](RenderSettings& s) -> double& { return s.interactionResolution; });
        row("interactionSamples", 0.35, [](RenderSettings& s) -> double& { return s.interactionSamples; });
    }

    void eachSpinBoxWritesExactlyItsField()
    {
        QFETCH(QString, name);
        QFETCH(double, value);
        QFETCH(DoubleField, field);
        // Enable every control so that none is skipped for being disabled.
        m_scene->settings.shading = ShadingMode::Tone;
        m_scene->settings.composition = CompositionMode::ImportanceAware;
        m_panel->refresh();
        RenderSettings expected = m_scene->settings;
        field(expected) = value;
        const auto revision = m_scene->revision;
        QDoubleSpinBox* s = spin(name);
        QVERIFY(s->isEnabled());
        QVERIFY(field(m_scene->settings) != value);
        s->setValue(value);
        QCOMPARE(field(m_scene->settings), value);
        QCOMPARE(settingsText(m_scene->settings), settingsText(expected));
        QCOMPARE(m_spy->count(), 1);
        QCOMPARE(m_scene->revision, revision + 1);
    }

    void combosAndCheckBoxesWriteExactlyTheirField()
    {
        RenderSettings expected = m_scene->settings;
        const auto expectOne = [&](auto&& change) {
            const int before = m_spy->count();
            change();
            QCOMPARE(settingsText(m_scene->settings), settingsText(expected));
            QCOMPARE(m_spy->count(), before + 1);
        };
        expectOne([&] {
            expected.shading = ShadingMode::Tone;
            combo("shadingMode")->setCurrentIndex(combo("shadingMode")->findData(static_cast<int>(ShadingMode::Tone)));
        });
        expectOne([&] {
            expected.shading = ShadingMode::None;
            combo("shadingMode")->setCurrentIndex(combo("shadingMode")->findData(static_cast<int>(ShadingMode::None)));
        });
        expectOne([&] {
            expected.composition = CompositionMode::ImportanceAware;
            combo("compositionMode")
                ->setCurrentIndex(
                    combo("compositionMode")->findData(static_cast<int>(CompositionMode::ImportanceAware)));
        });
        expectOne([&] {
            expected.jitter = false;
            check("jitter")->setChecked(false);
        });
        expectOne([&] {
            expected.emptySpaceSkipping = false;
            check("emptySpaceSkipping")->setChecked(false);
        });
        expectOne([&] {
            expected.smoothBoundaries = false;
            check("smoothBoundaries")->setChecked(false);
        });
        // A click toggles it back through the same path.
        expectOne([&] {
            expected.smoothBoundaries = true;
            check("smoothBoundaries")->click();
        });
        QCOMPARE(m_scene->revision, std::uint64_t{7});
    }

    void colourButtonsWriteExactlyTheirField_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("warmColor") << "warmColor";
        QTest::newRow("coolColor") << "coolColor";
        QTest::newRow("background") << "background";
    }

    void colourButtonsWriteExactlyTheirField()
    {
        QFETCH(QString, name);
        m_scene->settings.shading = ShadingMode::Tone;
        m_panel->refresh();
        RenderSettings expected = m_scene->settings;
        const glm::vec3 chosen{0.5f, 0.25f, 0.75f};
        glm::vec3& field = name == "warmColor"   ? expected.warmColor
                           : name == "coolColor" ? expected.coolColor
                                                 : expected.background;
        field = chosen;
        ColorButton* button = color(name);
        QVERIFY(button->isEnabled());
        button->setColor(QColor::fromRgbF(chosen.r, chosen.g, chosen.b)); // what the dialog's choice does
        QCOMPARE(m_spy->count(), 1);
        QCOMPARE(m_scene->revision, std::uint64_t{1});
        const RenderSettings& s = m_scene->settings;
        const glm::vec3& got = name == "warmColor" ? s.warmColor : name == "coolColor" ? s.coolColor : s.background;
        QVERIFY(near(got, chosen));
        // Everything else untouched: copy the written colour into the expectation.
        field = got;
        QCOMPARE(settingsText(s), settingsText(expected));
        QCOMPARE(button->text(), QColor::fromRgbF(0.5f, 0.25f, 0.75f).name());
        // The same colour again changes nothing.
        button->setColor(button->color());
        QCOMPARE(m_spy->count(), 1);
    }

    void refreshShowsTheSceneWithoutEmitting()
    {
        RenderSettings& s = m_scene->settings;
        s.shading = ShadingMode::Tone;
        s.composition = CompositionMode::ImportanceAware;
        s.ambient = 0.1;
        s.shininess = 50.0;
        s.warmFactor = 0.4;
        s.weights.gradient = 2.0;
        s.weights.background = 1.5;
        s.silhouetteDarkening = 4.0;
        s.gradientFullScaleHuPerMm = 123.0;
        s.samplesPerVoxel = 3.0;
        s.ertThreshold = 0.925;
        s.jitter = false;
        s.smoothBoundaries = false;
        s.interactionSamples = 0.2;
        s.warmColor = {0.9f, 0.5f, 0.1f};
        s.background = {1.0f, 1.0f, 1.0f};
        const RenderSettings before = s;
        const auto revision = m_scene->revision;
        m_panel->refresh();
        QCOMPARE(m_spy->count(), 0);
        QCOMPARE(m_scene->revision, revision);
        QCOMPARE(settingsText(m_scene->settings), settingsText(before));
        QCOMPARE(combo("shadingMode")->currentData().toInt(), static_cast<int>(ShadingMode::Tone));
        QCOMPARE(combo("compositionMode")->currentData().toInt(), static_cast<int>(CompositionMode::ImportanceAware));
        QCOMPARE(spin("ambient")->value(), 0.1);
        QCOMPARE(spin("shininess")->value(), 50.0);
        QCOMPARE(spin("warmFactor")->value(), 0.4);
        QCOMPARE(spin("weightGradient")->value(), 2.0);
        QCOMPARE(spin("weightBackground")->value(), 1.5);
        QCOMPARE(spin("silhouetteDarkening")->value(), 4.0);
        QCOMPARE(spin("gradientFullScale")->value(), 123.0);
        QCOMPARE(spin("samplesPerVoxel")->value(), 3.0);
        QCOMPARE(spin("ertThreshold")->value(), 0.925);
        QCOMPARE(spin("interactionSamples")->value(), 0.2);
        QVERIFY(!check("jitter")->isChecked());
        QVERIFY(!check("smoothBoundaries")->isChecked());
        QVERIFY(near(ColorButton::toRgb(color("warmColor")->color()), s.warmColor));
        QCOMPARE(color("background")->color(), QColor(Qt::white));
        // Enabled states follow the refreshed modes.
        QVERIFY(spin("warmFactor")->isEnabled());
        QVERIFY(spin("weightGlobal")->isEnabled());
        // Front to back: the importance weights do nothing, unless the lens is on (it composites
        // importance-aware inside itself whatever the setting).
        s.composition = CompositionMode::FrontToBack;
        m_panel->refresh();
        QVERIFY(!spin("weightGlobal")->isEnabled());
        m_scene->lens.enabled = true;
        m_panel->refresh();
        QVERIFY(spin("weightGlobal")->isEnabled());
        m_scene->lens.enabled = false;
        s.composition = CompositionMode::ImportanceAware;
        m_panel->refresh();
        // A scene value the widget cannot show exactly (a session may hold it) is kept as it is.
        s.ertThreshold = 0.0;
        s.ambient = 0.123456;
        m_panel->refresh();
        QCOMPARE(m_spy->count(), 0);
        QCOMPARE(s.ertThreshold, 0.0);
        QCOMPARE(s.ambient, 0.123456);
        QCOMPARE(spin("ertThreshold")->value(), 0.001);
    }

    void thesisLookPreset()
    {
        m_scene->settings.samplesPerVoxel = 2.0; // quality is kept
        m_scene->settings.background = {1.0f, 1.0f, 1.0f};
        m_scene->settings.ambient = 2.0; // the look is reset
        m_scene->settings.warmFactor = 0.1;
        m_scene->settings.weights.gradient = 5.0;
        m_panel->refresh();
        button("presetThesisLook")->click();
        QCOMPARE(m_spy->count(), 1);
        QCOMPARE(m_scene->revision, std::uint64_t{1});
        const RenderSettings& s = m_scene->settings;
        const RenderSettings d;
        QVERIFY(s.shading == ShadingMode::Tone);
        QVERIFY(s.composition == CompositionMode::ImportanceAware);
        QVERIFY(s.warmColor == d.warmColor);
        QVERIFY(s.coolColor == d.coolColor);
        QCOMPARE(s.warmFactor, 0.8);
        QCOMPARE(s.coolFactor, 0.3);
        QCOMPARE(s.ambient, d.ambient);
        QCOMPARE(s.weights.global, 1.0);
        QCOMPARE(s.weights.segment, 1.0);
        QCOMPARE(s.weights.intensity, 0.0);
        QCOMPARE(s.weights.gradient, 0.0);
        QCOMPARE(s.weights.silhouette, 0.0);
        QCOMPARE(s.weights.background, 0.0);
        QCOMPARE(s.samplesPerVoxel, 2.0);
        QVERIFY(s.background == glm::vec3(1.0f));
        // The controls show it.
        QCOMPARE(combo("shadingMode")->currentData().toInt(), static_cast<int>(ShadingMode::Tone));
        QCOMPARE(combo("compositionMode")->currentData().toInt(), static_cast<int>(CompositionMode::ImportanceAware));
        QCOMPARE(spin("warmFactor")->value(), 0.8);
        QCOMPARE(spin("weightGradient")->value(), 0.0);
        QVERIFY(spin("weightSegment")->isEnabled());
        QVERIFY(color("warmColor")->isEnabled());
        QVERIFY(m_panel->findChild<QLabel*>("importanceHint")->isHidden());
        // The static form is the same thing.
        QCOMPARE(settingsText(RenderSettingsPanel::thesisLook(RenderSettings{})), settingsText([] {
                     RenderSettings t;
                     t.shading = ShadingMode::Tone;
                     t.composition = CompositionMode::ImportanceAware;
                     return t;
                 }()));
    }

    void plainDvrPresetAndReset()
    {
        RenderSettings& s = m_scene->settings;
        s = RenderSettingsPanel::thesisLook(s);
        s.silhouetteDarkening = 8.0;
        s.ertThreshold = 0.95;
        s.jitter = false;
        m_panel->refresh();
        button("presetPlainDvr")->click();
        QCOMPARE(m_spy->count(), 1);
        QVERIFY(s.shading == ShadingMode::BlinnPhong);
        QVERIFY(s.composition == CompositionMode::FrontToBack);
        QCOMPARE(s.silhouetteDarkening, 0.0);
        QCOMPARE(s.ertThreshold, 0.95); // quality kept
        QVERIFY(!s.jitter);
        QVERIFY(!spin("weightGlobal")->isEnabled());
        QVERIFY(!spin("coolFactor")->isEnabled());

        button("resetDefaults")->click();
        QCOMPARE(m_spy->count(), 2);
        QCOMPARE(m_scene->revision, std::uint64_t{2});
        QCOMPARE(settingsText(s), settingsText(RenderSettings{}));
        QCOMPARE(spin("ertThreshold")->value(), RenderSettings{}.ertThreshold);
        QVERIFY(check("jitter")->isChecked());
    }

    void modesEnableTheirControls()
    {
        const char* tone[] = {"warmColor", "coolColor", "warmFactor", "coolFactor"};
        const char* lighting[] = {"ambient", "diffuse", "specular", "shininess"};
        const char* importance[] = {"weightGlobal",     "weightIntensity", "weightGradient",
                                    "weightSilhouette", "weightSegment",   "weightBackground"};
        const char* always[] = {"silhouetteS1",    "silhouetteS2", "silhouetteP",       "silhouetteDarkening",
                                "samplesPerVoxel", "ertThreshold", "gradientFullScale", "interactionSamples"};
        const auto enabled = [&](const char* name) { return m_panel->findChild<QWidget*>(name)->isEnabled(); };
        const auto labelEnabled = [&](const char* name) {
            QLabel* label = labelFor(m_panel->findChild<QWidget*>(name));
            return label && label->isEnabled();
        };
        QComboBox* shading = combo("shadingMode");
        QComboBox* composition = combo("compositionMode");
        // Defaults: Blinn-Phong, front to back.
        for (const char* n : tone)
            QVERIFY2(!enabled(n) && !labelEnabled(n), n);
        for (const char* n : lighting)
            QVERIFY2(enabled(n) && labelEnabled(n), n);
        for (const char* n : importance)
            QVERIFY2(!enabled(n) && !labelEnabled(n), n);
        for (const char* n : always)
            QVERIFY2(enabled(n), n);
        shading->setCurrentIndex(shading->findData(static_cast<int>(ShadingMode::Tone)));
        for (const char* n : tone)
            QVERIFY2(enabled(n) && labelEnabled(n), n);
        for (const char* n : lighting)
            QVERIFY2(enabled(n), n);
        shading->setCurrentIndex(shading->findData(static_cast<int>(ShadingMode::None)));
        for (const char* n : tone)
            QVERIFY2(!enabled(n), n);
        for (const char* n : lighting)
            QVERIFY2(!enabled(n), n);
        composition->setCurrentIndex(composition->findData(static_cast<int>(CompositionMode::ImportanceAware)));
        for (const char* n : importance)
            QVERIFY2(enabled(n) && labelEnabled(n), n);
        for (const char* n : always)
            QVERIFY2(enabled(n), n);
        // The hint says when importance-aware composition has no measure to work with.
        QLabel* hint = m_panel->findChild<QLabel*>("importanceHint");
        QVERIFY(hint->isHidden()); // default weights: global 1, segment 1
        spin("weightGlobal")->setValue(0.0);
        QVERIFY(!hint->isHidden());
        spin("weightGlobal")->setValue(1.0);
        spin("weightSegment")->setValue(0.0);
        QVERIFY(!hint->isHidden());
        spin("weightIntensity")->setValue(1.0);
        QVERIFY(hint->isHidden());
        composition->setCurrentIndex(composition->findData(static_cast<int>(CompositionMode::FrontToBack)));
        for (const char* n : importance)
            QVERIFY2(!enabled(n), n);
        QVERIFY(hint->isHidden());
    }

    void outOfRangeValuesAreClamped_data()
    {
        // Name, the declared range (core/SettingRanges.hpp), written out here as an oracle.
        QTest::addColumn<QString>("name");
        QTest::addColumn<double>("lo");
        QTest::addColumn<double>("hi");
        QTest::newRow("ambient") << "ambient" << 0.0 << 10.0;
        QTest::newRow("diffuse") << "diffuse" << 0.0 << 10.0;
        QTest::newRow("specular") << "specular" << 0.0 << 10.0;
        QTest::newRow("shininess") << "shininess" << 0.0 << 1000.0;
        QTest::newRow("warmFactor") << "warmFactor" << 0.0 << 1.0;
        QTest::newRow("coolFactor") << "coolFactor" << 0.0 << 1.0;
        for (const char* w : {"weightGlobal", "weightIntensity", "weightGradient", "weightSilhouette", "weightSegment",
                              "weightBackground"})
            QTest::newRow(w) << w << 0.0 << 1e4;
        for (const char* n : {"silhouetteS1", "silhouetteS2", "silhouetteDarkening"})
            QTest::newRow(n) << n << 0.0 << 100.0;
        QTest::newRow("silhouetteP") << "silhouetteP" << 0.0 << 10.0; // the exponent of |g|
        QTest::newRow("gradientFullScale") << "gradientFullScale" << 1e-3 << 1e5;
        QTest::newRow("samplesPerVoxel") << "samplesPerVoxel" << 0.05 << 64.0;
        QTest::newRow("ertThreshold") << "ertThreshold" << 0.001 << 1.0;
        QTest::newRow("interactionResolution") << "interactionResolution" << 0.05 << 1.0;
        QTest::newRow("interactionSamples") << "interactionSamples" << 0.01 << 1.0;
    }

    void outOfRangeValuesAreClamped()
    {
        QFETCH(QString, name);
        QFETCH(double, lo);
        QFETCH(double, hi);
        m_scene->settings.shading = ShadingMode::Tone;
        m_scene->settings.composition = CompositionMode::ImportanceAware;
        m_panel->refresh();
        QDoubleSpinBox* s = spin(name);
        QCOMPARE(s->minimum(), lo);
        QCOMPARE(s->maximum(), hi);
        // Both ends give a session that loads again: the panel never writes a value it rejects.
        for (const double request : {-1e9, 1e9}) {
            s->setValue(request);
            QCOMPARE(s->value(), request < 0 ? lo : hi);
            Scene reloaded;
            Diagnostics d;
            try {
                applySessionJson(reloaded, writeSessionJson(*m_scene), "panel", d);
            } catch (const std::exception& e) {
                QFAIL(e.what());
            }
            QCOMPARE(QString::fromStdString(writeSessionJson(reloaded)),
                     QString::fromStdString(writeSessionJson(*m_scene)));
        }
    }

    void typedValuesAreLimitedToTheRange()
    {
        QDoubleSpinBox* s = spin("shininess");
        s->setFocus();
        s->selectAll();
        QTest::keyClicks(s, "2000"); // the last digit is rejected: 2000 > 1000
        QCOMPARE(m_spy->count(), 0); // no keyboard tracking: nothing until Enter
        QTest::keyClick(s, Qt::Key_Return);
        QVERIFY(s->value() <= 1000.0);
        QCOMPARE(m_scene->settings.shininess, s->value());
        QCOMPARE(m_scene->settings.shininess, 200.0);
        QCOMPARE(m_spy->count(), 1);
    }

    void wheelOverAnUnfocusedSpinBoxChangesNothing()
    {
        QDoubleSpinBox* s = spin("ambient");
        QVERIFY(!s->hasFocus());
        const double before = s->value();
        QWheelEvent wheel(QPointF(5, 5), s->mapToGlobal(QPointF(5, 5)), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(s, &wheel);
        QCOMPARE(s->value(), before);
        QCOMPARE(m_spy->count(), 0);
    }

    void everyControlIsNamedExplainedAndLabelled()
    {
        QList<QWidget*> controls;
        for (QWidget* w : m_panel->findChildren<QDoubleSpinBox*>())
            controls << w;
        for (QWidget* w : m_panel->findChildren<QComboBox*>())
            controls << w;
        for (QWidget* w : m_panel->findChildren<ColorButton*>())
            controls << w;
        QCOMPARE(controls.size(), 21 + 2 + 3);
        for (QWidget* w : controls) {
            QVERIFY2(!w->objectName().isEmpty(), w->metaObject()->className());
            QVERIFY2(!w->toolTip().isEmpty(), qPrintable(w->objectName()));
            QLabel* label = labelFor(w);
            QVERIFY2(label, qPrintable(w->objectName()));
            QVERIFY2(label->text().contains('&'), qPrintable(label->text())); // a mnemonic
            QVERIFY2(w->focusPolicy() & Qt::TabFocus, qPrintable(w->objectName()));
        }
        const QList<QCheckBox*> checks = m_panel->findChildren<QCheckBox*>();
        QCOMPARE(checks.size(), 3);
        for (QCheckBox* c : checks) {
            QVERIFY(!c->objectName().isEmpty());
            QVERIFY(!c->toolTip().isEmpty());
            QVERIFY2(c->text().contains('&'), qPrintable(c->text()));
        }
        for (const char* name : {"presetTextbook", "presetThesisLook", "presetPlainDvr", "resetDefaults"}) {
            QVERIFY2(button(name)->text().contains('&'), name);
            QVERIFY2(!button(name)->toolTip().isEmpty(), name);
        }
        QVERIFY(spin("gradientFullScale")->suffix().contains("HU/mm"));
    }

    // The panel shows every setting of the schema, each with the schema's tooltip and range: a
    // setting added to the schema but not to the panel, or a control with its own range, fails.
    void everySchemaSettingHasItsControl()
    {
        std::vector<const SettingField*> fields;
        for (const SettingField& f : renderSettingFields())
            fields.push_back(&f);
        for (const SettingGroup& g : renderSettingGroups())
            for (const SettingField& f : g.members)
                fields.push_back(&f);
        const QList<QWidget*> widgets = m_panel->findChildren<QWidget*>();
        for (const SettingField* f : fields) {
            const QString help = QString::fromUtf8(f->help.data(), static_cast<qsizetype>(f->help.size()));
            QList<QWidget*> matches;
            for (QWidget* w : widgets)
                if (w->toolTip() == help)
                    matches << w;
            QVERIFY2(matches.size() == 1, f->key.data());
            if (auto* spinBox = qobject_cast<QDoubleSpinBox*>(matches[0])) {
                QCOMPARE(f->kind, SettingKind::Number);
                QCOMPARE(spinBox->minimum(), f->range.lo);
                QCOMPARE(spinBox->maximum(), f->range.hi);
            } else if (qobject_cast<QCheckBox*>(matches[0])) {
                QCOMPARE(f->kind, SettingKind::Toggle);
            } else if (auto* box = qobject_cast<QComboBox*>(matches[0])) {
                QCOMPARE(f->kind, SettingKind::Choice);
                QCOMPARE(box->count(), static_cast<int>(f->choices.size()));
            } else {
                QVERIFY2(qobject_cast<ColorButton*>(matches[0]), f->key.data());
                QCOMPARE(f->kind, SettingKind::Color);
            }
        }
        QCOMPARE(static_cast<int>(fields.size()), 21 + 2 + 3 + 3); // spins, combos, colours, checks
    }

    void textbookPresetIsToneShadedAndOutlined()
    {
        m_scene->settings.samplesPerVoxel = 2.0; // quality is kept
        m_scene->settings.ambient = 2.0;         // the look is reset
        m_scene->settings = RenderSettingsPanel::thesisLook(m_scene->settings);
        m_panel->refresh();
        button("presetTextbook")->click();
        QCOMPARE(m_spy->count(), 1);
        const RenderSettings& s = m_scene->settings;
        QVERIFY(s.shading == ShadingMode::Tone);
        QVERIFY(s.composition == CompositionMode::FrontToBack);
        QCOMPARE(s.silhouetteDarkening, RenderSettingsPanel::kTextbookOutlineDarkening);
        QCOMPARE(s.silhouetteS1, RenderSettingsPanel::kTextbookOutlineStart);
        QCOMPARE(s.silhouetteS2, RenderSettingsPanel::kTextbookOutlineFull);
        QCOMPARE(s.silhouetteP, RenderSettingsPanel::kTextbookOutlineSharpness);
        QVERIFY(s.silhouetteS2 <= 1.0); // reaches full strength edge-on: outlines, not a faint tint
        QCOMPARE(s.ambient, RenderSettings{}.ambient);
        QCOMPARE(s.samplesPerVoxel, 2.0);
        QCOMPARE(spin("silhouetteDarkening")->value(), RenderSettingsPanel::kTextbookOutlineDarkening);
        QVERIFY(color("warmColor")->isEnabled());
        QVERIFY(!spin("weightSegment")->isEnabled());
    }

    void thePanelSpeaksPlainly()
    {
        // Labels name what a control does to the picture, not a symbol of the formula.
        const QRegularExpression symbol(QStringLiteral("\\((p|s1|s2|\u03b1|\u03b2|\u03c1)\\)|[\u03b1\u03b2\u03c1]|"
                                                       "Exponent|\\|g\\||DVR"));
        for (QLabel* label : m_panel->findChildren<QLabel*>()) {
            if (!label->buddy())
                continue;
            const QString text = QString(label->text()).remove('&');
            QVERIFY2(!symbol.match(text).hasMatch(), qPrintable(text));
        }
        for (QAbstractButton* b : m_panel->findChildren<QAbstractButton*>())
            QVERIFY2(!symbol.match(QString(b->text()).remove('&')).hasMatch(), qPrintable(b->text()));
        // Every knob explains itself in a sentence or more, in words before any formula term.
        QList<QWidget*> knobs;
        for (QWidget* w : m_panel->findChildren<QDoubleSpinBox*>())
            knobs << w;
        for (QWidget* w : m_panel->findChildren<QComboBox*>())
            knobs << w;
        for (QWidget* w : m_panel->findChildren<QCheckBox*>())
            knobs << w;
        for (QWidget* w : m_panel->findChildren<ColorButton*>())
            knobs << w;
        for (QWidget* w : knobs) {
            const QString tip = w->toolTip();
            QVERIFY2(tip.size() >= 25, qPrintable(w->objectName() + ": " + tip));
            QVERIFY2(tip.at(0).isLetter(), qPrintable(w->objectName() + ": " + tip));
            QVERIFY2(!tip.startsWith("Beta") && !tip.startsWith("Alpha") && !tip.contains("exp(") &&
                         !tip.contains("smoothstep"),
                     qPrintable(w->objectName() + ": " + tip));
        }
        QCOMPARE(labelFor(spin("silhouetteP"))->text().remove('&'), QString("Edge selectivity"));
    }

    void mnemonicFocusesItsControl()
    {
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
        m_panel->activateWindow();
#if QT_VERSION < QT_VERSION_CHECK(6, 5, 0)
        QApplication::setActiveWindow(m_panel.get()); // no window manager under xvfb
#endif
        QVERIFY(QTest::qWaitForWindowActive(m_panel.get()));
        QTest::keyClick(m_panel.get(), Qt::Key_V, Qt::AltModifier); // "Samples per &voxel"
        QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(spin("samplesPerVoxel")));
    }

    void fitsADockOf320Pixels()
    {
        m_panel->resize(320, 700);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
        QVERIFY2(m_panel->minimumSizeHint().width() <= 320,
                 qPrintable(QString::number(m_panel->minimumSizeHint().width())));
        auto* scroll = m_panel->findChild<QScrollArea*>("settingsScroll");
        QVERIFY(scroll);
        QTRY_VERIFY(!scroll->horizontalScrollBar()->isVisible());
        if (qEnvironmentVariableIsSet("VES_PANEL_SHOT")) {
            m_panel->resize(320, 1200);
            QTest::qWait(50);
            m_panel->grab().save(qEnvironmentVariable("VES_PANEL_SHOT"));
        }
    }

private:
    template <typename T> T* find(const QString& name) const
    {
        T* w = m_panel->findChild<T*>(name);
        if (!w)
            qFatal("no control named %s", qPrintable(name));
        return w;
    }
    QDoubleSpinBox* spin(const QString& name) const
    {
        return find<QDoubleSpinBox>(name);
    }
    QComboBox* combo(const QString& name) const
    {
        return find<QComboBox>(name);
    }
    QCheckBox* check(const QString& name) const
    {
        return find<QCheckBox>(name);
    }
    ColorButton* color(const QString& name) const
    {
        return find<ColorButton>(name);
    }
    QPushButton* button(const QString& name) const
    {
        return find<QPushButton>(name);
    }
    QLabel* labelFor(QWidget* w) const
    {
        for (QLabel* label : m_panel->findChildren<QLabel*>())
            if (label->buddy() == w)
                return label;
        return nullptr;
    }

    std::unique_ptr<Scene> m_scene;
    std::unique_ptr<RenderSettingsPanel> m_panel;
    std::unique_ptr<QSignalSpy> m_spy;
};

int main(int argc, char** argv)
{
    QApplication app(argc, argv); // no GL: the panel is plain widgets
    RenderSettingsPanelGuiTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "RenderSettingsPanelGuiTest.moc"
