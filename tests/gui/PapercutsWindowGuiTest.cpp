// In the real window on the phantom: render settings remembered across
// restarts (a session overrides them, reset returns to RenderSettings{}), the look presets, a
// session from another data set matched by name, the quiz's stop and review, the search's best
// match and the expansion it keeps, the caption language and the info box, the Open dialog's
// labels, absent structures, and a selected system highlighted in the view.
#include <clocale>
#include <functional>
#include <map>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTimer>
#include <QTreeView>
#include <QtTest>

#include "WindowTestSupport.hpp"
#include "app/AnatomyTree.hpp"
#include "app/MainWindow.hpp"
#include "app/QuizPanel.hpp"
#include "app/RenderSettingsPanel.hpp"
#include "app/SceneCanvas.hpp"
#include "core/io/SessionFile.hpp"

using namespace ves;

namespace {

Dataset phantom()
{
    DatasetSpec spec;
    spec.phantom = true;
    spec.phantomVoxelMm = 4.0;
    Diagnostics d;
    return loadDataset(spec, d);
}

// Every render setting, through the session writer (which writes all of them).
QString settingsText(const RenderSettings& settings)
{
    Scene scene;
    scene.settings = settings;
    return QString::fromStdString(writeSessionJson(scene));
}

// The phantom with its label values shuffled (reversed: the structure with the smallest value gets
// the largest), and the heart's voxels made unlabelled, so the description still names the heart
// but this scan has none of it: another data set of the same body, as a session meets it.
Dataset shuffledPhantomWithoutHeart(std::int64_t& heartValue)
{
    Dataset data = phantom();
    std::vector<std::int64_t> ids;
    data.anatomy.forEachLabel([&](const AnatomyLabel& l) { ids.push_back(l.id); });
    std::sort(ids.begin(), ids.end());
    std::map<std::int64_t, std::int64_t> renumbered;
    for (std::size_t i = 0; i < ids.size(); ++i)
        renumbered[ids[i]] = ids[ids.size() - 1 - i];
    std::int64_t oldHeart = -1;
    data.anatomy.forEachLabel([&](const AnatomyLabel& l) {
        if (l.defaultCaption() == "Heart")
            oldHeart = l.id;
    });
    const LabelMap& old = *data.labels;
    std::vector<std::int64_t> raw(old.segmentIndex.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const std::int64_t value = old.labelValues[old.segmentIndex[i]];
        raw[i] = value == 0 || value == oldHeart ? 0 : renumbered.at(value);
    }
    data.labels = makeLabelMap(old.grid, ScalarType::UInt16, raw, "shuffled");
    data.anatomy.forEachLabel([&](AnatomyLabel& l) { l.id = renumbered.at(l.id); });
    reconcileAnatomyWithLabels(data.anatomy, *data.labels);
    heartValue = renumbered.at(oldHeart);
    data.name = "shuffled phantom";
    return data;
}

} // namespace

class PapercutsWindowGuiTest : public QObject {
    Q_OBJECT
private slots:
    void init() { test::openPhantomWindow(m_window); }
    void cleanup() { m_window.reset(); }

    void renderSettingsAreRememberedAcrossRestarts()
    {
        RenderSettingsPanel* panel = m_window->settingsPanel();
        QComboBox* shading = panel->findChild<QComboBox*>("shadingMode");
        const ShadingMode other = RenderSettings{}.shading == ShadingMode::Tone ? ShadingMode::None : ShadingMode::Tone;
        shading->setCurrentIndex(shading->findData(static_cast<int>(other)));
        panel->findChild<QComboBox*>("compositionMode")
            ->setCurrentIndex(1 - panel->findChild<QComboBox*>("compositionMode")->currentIndex());
        panel->findChild<QDoubleSpinBox*>("silhouetteDarkening")->setValue(3.5);
        panel->findChild<QDoubleSpinBox*>("samplesPerVoxel")->setValue(1.75);
        QCheckBox* smooth = panel->findChild<QCheckBox*>("smoothBoundaries");
        smooth->setChecked(!smooth->isChecked());
        const RenderSettings chosen = m_window->scene().settings;
        QVERIFY(settingsText(chosen) != settingsText(RenderSettings{}));

        // Quit and start again: the same settings, in the scene and in the panel.
        m_window->close();
        m_window = restart(phantom());
        QCOMPARE(settingsText(m_window->scene().settings), settingsText(chosen));
        panel = m_window->settingsPanel();
        QCOMPARE(panel->findChild<QDoubleSpinBox*>("silhouetteDarkening")->value(), 3.5);
        QCOMPARE(panel->findChild<QCheckBox*>("smoothBoundaries")->isChecked(), chosen.smoothBoundaries);
        QCOMPARE(panel->findChild<QComboBox*>("shadingMode")->currentData().toInt(), static_cast<int>(other));

        // A session overrides them for this run only: it is not remembered.
        QTemporaryDir dir;
        const QString path = dir.filePath("defaults.json");
        {
            Scene plain = m_window->scene();
            plain.settings = RenderSettings{};
            plain.settings.samplesPerVoxel = 0.5;
            saveSessionFile(plain, path.toStdString(), &m_window->dataset()->anatomy);
        }
        QVERIFY(m_window->openSession(path));
        QCOMPARE(m_window->scene().settings.samplesPerVoxel, 0.5);
        m_window = restart(phantom());
        QCOMPARE(settingsText(m_window->scene().settings), settingsText(chosen));

        // Reset to defaults: RenderSettings{}, whatever the defaults are, and remembered as such.
        m_window->settingsPanel()->findChild<QPushButton*>("resetDefaults")->click();
        QCOMPARE(settingsText(m_window->scene().settings), settingsText(RenderSettings{}));
        m_window = restart(phantom());
        QCOMPARE(settingsText(m_window->scene().settings), settingsText(RenderSettings{}));
        QCOMPARE(m_window->settingsPanel()->findChild<QCheckBox*>("smoothBoundaries")->isChecked(),
                 RenderSettings{}.smoothBoundaries);

        // A damaged entry: the defaults, and the window opens.
        QSettings().setValue(MainWindow::kRenderSettingsKey, "{\"ert_threshold\": \"high\"");
        m_window = restart(phantom());
        QCOMPARE(settingsText(m_window->scene().settings), settingsText(RenderSettings{}));
    }

    void theLookPresetsAreNamedByTheirLookAndChangeThePicture()
    {
        RenderSettingsPanel* panel = m_window->settingsPanel();
        const QStringList presets{"presetTextbook", "presetPlainDvr", "presetThesisLook"};
        std::vector<QImage> images;
        for (const QString& name : presets) {
            QPushButton* b = panel->findChild<QPushButton*>(name);
            QVERIFY2(b, qPrintable(name));
            QVERIFY2(!b->text().contains("DVR") && b->text().contains(':'), qPrintable(b->text()));
            b->click();
            images.push_back(render());
        }
        const RenderSettings& s = m_window->scene().settings;
        QVERIFY(s.shading == ShadingMode::Tone && s.composition == CompositionMode::ImportanceAware); // thesis last
        panel->findChild<QPushButton*>("presetTextbook")->click();
        QVERIFY(s.shading == ShadingMode::Tone && s.composition == CompositionMode::FrontToBack);
        QVERIFY(s.silhouetteDarkening > 0.0);
        // Textbook against photographic: tone colours and dark outlines change much of the body.
        QVERIFY2(test::changedPixels(images[0], images[1]) > 2000,
                 qPrintable(QString::number(test::changedPixels(images[0], images[1]))));
        // The outlines darken: the textbook image is darker than the plain tone-shaded one somewhere.
        panel->findChild<QDoubleSpinBox*>("silhouetteDarkening")->setValue(0.0);
        const QImage noOutlines = render();
        int darker = 0;
        for (int y = 0; y < noOutlines.height(); ++y)
            for (int x = 0; x < noOutlines.width(); ++x)
                darker += qGray(images[0].pixel(x, y)) + 40 < qGray(noOutlines.pixel(x, y));
        QVERIFY2(darker > 300, qPrintable(QString("%1 pixels darkened by the outlines").arg(darker)));
    }

    void aSessionFromAnotherDataSetMatchesStructuresByName()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("lesson.json");
        Scene& scene = m_window->scene();
        const int liver = segmentOf("Liver"), heart = segmentOf("Heart");
        const std::int64_t liverValue = scene.segments[static_cast<std::size_t>(liver)].labelValue;
        scene.segments[static_cast<std::size_t>(liver)].visibility = SegmentVisibility::Ghosted;
        scene.segments[static_cast<std::size_t>(liver)].importance = 7.0;
        scene.segments[static_cast<std::size_t>(heart)].importance = 9.0;
        m_window->selectSegment(segmentOf("Spleen"));
        QVERIFY(m_window->saveSession(path));

        std::int64_t heartValue = -1;
        m_window->showDataset(shuffledPhantomWithoutHeart(heartValue));
        QVERIFY(m_window->scene().segmentOfLabel(heartValue) < 0);
        QVERIFY(m_window->openSession(path));
        const Scene& other = m_window->scene();
        const int otherLiver = segmentOf("Liver");
        QVERIFY(other.segments[static_cast<std::size_t>(otherLiver)].labelValue != liverValue); // really shuffled
        QVERIFY(other.segments[static_cast<std::size_t>(otherLiver)].visibility == SegmentVisibility::Ghosted);
        QCOMPARE(other.segments[static_cast<std::size_t>(otherLiver)].importance, 7.0);
        // The structure that has the liver's old value here is another one, and is untouched.
        const int sameValue = other.segmentOfLabel(liverValue);
        QVERIFY(sameValue > 0);
        QVERIFY(other.segments[static_cast<std::size_t>(sameValue)].importance != 7.0);
        QCOMPARE(other.selectedSegment, segmentOf("Spleen"));
        QCOMPARE(currentCaption(), QString("Spleen"));
        // The warning names the structure it could not match.
        QVERIFY2(m_window->lastMessage().contains("Warnings in the session") &&
                     m_window->lastMessage().contains("Heart"),
                 qPrintable(m_window->lastMessage()));
    }

    void afterStopTheQuizTextGoesAndTheReviewSelectsTheStructure()
    {
        QuizPanel* quiz = m_window->quizPanel();
        quiz->setSeed(3);
        quiz->findChild<QSpinBox*>("quizQuestionCount")->setValue(3);
        QComboBox* mode = quiz->findChild<QComboBox*>("quizMode");
        mode->setCurrentIndex(mode->findData(static_cast<int>(QuizMode::Names)));
        QComboBox* where = quiz->findChild<QComboBox*>("quizWhere"); // the 3D view's questions
        where->setCurrentIndex(where->findData(static_cast<int>(QuizPanel::Where::View3d)));
        render();
        quiz->findChild<QPushButton*>("quizStart")->click();
        QVERIFY(quiz->active());
        QVERIFY(m_window->infoView()->toPlainText().contains("Quiz running"));
        const QuizQuestion asked = *quiz->quiz()->current();
        quiz->findChild<QPushButton*>("quizSkip")->click(); // a mistake: the answer is shown
        quiz->findChild<QPushButton*>("quizStop")->click();
        QVERIFY(!quiz->active());
        QVERIFY2(!m_window->infoView()->toPlainText().contains("Quiz running"),
                 qPrintable(m_window->infoView()->toPlainText()));
        QVERIFY(m_window->findChild<QWidget*>("anatomyTree")->isEnabled());

        auto* review = quiz->findChild<QListWidget*>("quizReview");
        QCOMPARE(review->count(), 1);
        review->setCurrentRow(0);
        const QString caption = QString::fromStdString(asked.caption);
        QCOMPARE(currentCaption(), caption);
        QCOMPARE(m_window->scene().selectedSegment, asked.segment);
        const QString info = m_window->infoView()->toPlainText();
        QVERIFY2(info.contains(caption), qPrintable(info));
        const AnatomyLabel* label = m_window->dataset()->anatomy.findLabel(
            m_window->scene().segments[static_cast<std::size_t>(asked.segment)].labelValue);
        QVERIFY(label);
        QVERIFY2(info.contains(QString::fromStdString(localized(label->info, "")).left(40)), qPrintable(info));
    }

    void searchingSelectsTheExactCaptionAndClearingKeepsTheExpansion()
    {
        QTreeView* tree = m_window->treeView();
        tree->collapseAll();
        tree->expand(proxyIndex("Digestive system"));
        tree->expand(proxyIndex("Skeletal system"));
        tree->expand(proxyIndex("Vertebral column"));
        const QStringList before = expandedCaptions();
        QCOMPARE(before.size(), 3);

        QLineEdit* search = m_window->searchField();
        search->setText("heart"); // "Circulatory system" and "Pericardium" are shown too
        QCOMPARE(currentCaption(), QString("Heart"));
        QCOMPARE(m_window->scene().selectedSegment, segmentOf("Heart"));
        QVERIFY(m_window->infoView()->toPlainText().contains("Heart"));
        search->setText("hepar"); // the liver's Latin caption, exactly
        QCOMPARE(currentCaption(), QString("Liver"));
        search->setText("respiratory"); // only a system matches
        QCOMPARE(currentCaption(), QString("Respiratory system"));
        search->setText("lung"); // no exact match: the first caption with a word starting so
        QCOMPARE(currentCaption(), QString("Right lung"));
        search->setText("heart");
        search->clear();
        // As it was, and the structure found stays selected, in view (its system opened for it).
        QStringList after = expandedCaptions();
        after.removeAll("Circulatory system");
        QCOMPARE(after, before);
        QCOMPARE(currentCaption(), QString("Heart"));
        QVERIFY(tree->visualRect(tree->currentIndex()).isValid());
    }

    void theCaptionLanguageBackToEnglishUpdatesTheInfoBox()
    {
        m_window->selectSegment(segmentOf("Liver"));
        QVERIFY(m_window->infoView()->toPlainText().startsWith("Liver"));
        m_window->setLanguage("la");
        QVERIFY2(m_window->infoView()->toPlainText().startsWith("Hepar"),
                 qPrintable(m_window->infoView()->toPlainText()));
        m_window->setLanguage("");
        QVERIFY2(m_window->infoView()->toPlainText().startsWith("Liver"),
                 qPrintable(m_window->infoView()->toPlainText()));
        QCOMPARE(currentCaption(), QString("Liver"));
        // A system too.
        QTreeView* tree = m_window->treeView();
        tree->setCurrentIndex(proxyIndex("Circulatory system"));
        m_window->setLanguage("la");
        QVERIFY(m_window->infoView()->toPlainText().startsWith("Systema cardiovasculare"));
        m_window->setLanguage("");
        QVERIFY(m_window->infoView()->toPlainText().startsWith("Circulatory system"));
    }

    void theOpenDialogShowsItsLabelsWithoutAmpersands()
    {
        QAction* open = nullptr;
        for (QAction* a : m_window->menuBar()->findChildren<QAction*>())
            if (a->objectName() == "openDatasetAction")
                open = a;
        QVERIFY(open);
        QStringList shown;
        bool buddies = true;
        QTimer::singleShot(0, this, [&] {
            auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            if (!dialog)
                return;
            for (QLabel* label : dialog->findChildren<QLabel*>()) {
                // A mnemonic shows as an underline only for a label with a buddy; else "&" is literal.
                if (label->text().contains('&') && !label->buddy())
                    buddies = false;
                shown << QString(label->text()).remove('&');
            }
            dialog->reject();
        });
        open->trigger();
        QVERIFY(buddies);
        QVERIFY2(shown.contains("CT:") && shown.contains("Label map:") && shown.contains("Names:"),
                 qPrintable(shown.join(" | ")));
    }

    void absentStructuresAreListedOnlyWhenAskedGreyedOut()
    {
        // The phantom with a brain in its description, in a system of its own, and no brain voxel.
        Dataset data = phantom();
        AnatomyGroup nervous;
        nervous.name[""] = "Head and neck";
        AnatomyLabel brain;
        brain.id = 900;
        brain.caption[""] = "Brain";
        nervous.labels.push_back(brain);
        data.anatomy.root.groups.push_back(nervous);
        reconcileAnatomyWithLabels(data.anatomy, *data.labels);
        m_window->showDataset(std::move(data));
        QVERIFY(!m_window->showAbsentStructures());
        QVERIFY(!findItem("Brain"));
        QVERIFY(!findItem("Head and neck"));
        QVERIFY(findItem("Liver") && findItem("Liver")->isCheckable());
        m_window->searchField()->setText("brain");
        QCOMPARE(m_window->treeView()->model()->rowCount(), 0);
        m_window->searchField()->clear();

        QAction* toggle = m_window->findChild<QAction*>("showAbsentAction");
        QVERIFY(toggle && toggle->isCheckable());
        toggle->trigger();
        QVERIFY(m_window->showAbsentStructures());
        QStandardItem* item = findItem("Brain");
        QVERIFY(item);
        QVERIFY(!item->isEnabled());   // greyed out
        QVERIFY(!item->isCheckable()); // nothing to show or hide
        QVERIFY(!item->toolTip().isEmpty());
        QVERIFY(findItem("Head and neck") && !findItem("Head and neck")->isEnabled());
        // The other systems keep their state: every present structure shown is still ticked.
        QCOMPARE(findItem("Digestive system")->checkState(), Qt::Checked);
        toggle->trigger();
        QVERIFY(!findItem("Brain"));
    }

    void selectingASystemHighlightsItsMembersInTheView()
    {
        const QImage before = render();
        QTreeView* tree = m_window->treeView();
        tree->setCurrentIndex(proxyIndex("Digestive system"));
        const Scene& scene = m_window->scene();
        QCOMPARE(scene.selectedSegment, -1);
        for (const char* member : {"Liver", "Stomach"})
            QVERIFY2(
                std::count(scene.highlightedSegments.begin(), scene.highlightedSegments.end(), segmentOf(member)) == 1,
                member);
        QVERIFY(std::count(scene.highlightedSegments.begin(), scene.highlightedSegments.end(), segmentOf("Heart")) ==
                0);
        const QImage highlighted = render();
        // Each member's pixels change: those where the ID map shows the liver.
        const int changed = test::changedPixels(before, highlighted);
        QVERIFY2(changed > 1000, qPrintable(QString::number(changed)));
        // A structure: only it.
        m_window->selectSegment(segmentOf("Liver"));
        QVERIFY(scene.highlightedSegments.empty());
        QCOMPARE(scene.selectedSegment, segmentOf("Liver"));
    }

private:
    std::unique_ptr<MainWindow> restart(Dataset data)
    {
        m_window.reset(); // the old window is gone before the new one reads the settings
        auto window = std::make_unique<MainWindow>();
        window->setDialogsEnabled(false);
        window->showDataset(std::move(data));
        window->resize(900, 600);
        return window;
    }

    QImage render() { return m_window->canvas()->renderImage(); } // the full frame, never a preview

    QStandardItem* findItem(const QString& caption) const
    {
        const QModelIndexList hits = m_window->treeModel()->match(m_window->treeModel()->index(0, 0), Qt::DisplayRole,
                                                                  caption, 1, Qt::MatchExactly | Qt::MatchRecursive);
        return hits.isEmpty() ? nullptr : m_window->treeModel()->itemFromIndex(hits.first());
    }

    QModelIndex proxyIndex(const QString& caption) const
    {
        QStandardItem* item = findItem(caption);
        const auto* proxy = qobject_cast<const QAbstractProxyModel*>(m_window->treeView()->model());
        return item ? proxy->mapFromSource(item->index()) : QModelIndex();
    }

    int segmentOf(const QString& caption) const
    {
        QStandardItem* item = findItem(caption);
        return item ? m_window->scene().segmentOfLabel(item->data(AnatomyTreeModel::kLabelRole).toLongLong()) : -1;
    }

    QString currentCaption() const { return m_window->treeView()->currentIndex().data().toString(); }

    QStringList expandedCaptions() const
    {
        QStringList out;
        QTreeView* tree = m_window->treeView();
        const QAbstractItemModel* model = tree->model();
        const std::function<void(const QModelIndex&)> visit = [&](const QModelIndex& parent) {
            for (int r = 0; r < model->rowCount(parent); ++r) {
                const QModelIndex i = model->index(r, 0, parent);
                if (tree->isExpanded(i))
                    out << i.data().toString();
                visit(i);
            }
        };
        visit({});
        return out;
    }

    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<PapercutsWindowGuiTest>(argc, argv, "ves_gui_papercut_tests");
}

#include "PapercutsWindowGuiTest.moc"
