#include "app/GuideTour.hpp"

#include <functional>
#include <memory>
#include <vector>

#include <QAbstractProxyModel>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStandardItem>
#include <QTimer>
#include <QTreeView>

#include "app/AnatomyTree.hpp"
#include "app/LessonPanel.hpp"
#include "app/MainWindow.hpp"
#include "app/PinPanel.hpp"
#include "app/QuizPanel.hpp"
#include "app/SceneCanvas.hpp"

namespace ves {

namespace {

struct Step {
    QString file;                 // saved after the action, "" for an action only
    std::function<void()> action; // what the student does
};

QModelIndex proxyIndexOf(MainWindow& w, const QString& caption)
{
    const QModelIndexList hits = w.treeModel()->match(w.treeModel()->index(0, 0), Qt::DisplayRole, caption, 1,
                                                      Qt::MatchExactly | Qt::MatchRecursive);
    if (hits.isEmpty())
        return {};
    const auto* proxy = qobject_cast<const QAbstractProxyModel*>(w.treeView()->model());
    return proxy->mapFromSource(hits.first());
}

void select(MainWindow& w, const QString& caption)
{
    const QModelIndex index = proxyIndexOf(w, caption);
    w.treeView()->setCurrentIndex(index);
    w.treeView()->scrollTo(index);
}

int segmentOf(MainWindow& w, const QString& caption)
{
    const QModelIndexList hits = w.treeModel()->match(w.treeModel()->index(0, 0), Qt::DisplayRole, caption, 1,
                                                      Qt::MatchExactly | Qt::MatchRecursive);
    return hits.isEmpty() ? -1 : w.scene().segmentOfLabel(hits.first().data(AnatomyTreeModel::kLabelRole).toLongLong());
}

// A pixel of the 3D view inside a patch of the segment's surface (not a label box), or (-1, -1).
QPoint surfacePixel(MainWindow& w, int segment)
{
    SceneCanvas* canvas = w.canvas();
    const auto on = [&](int x, int y) {
        int s = -1;
        return canvas->surfacePointAt(QPointF(x, y), &s) && s == segment;
    };
    for (int y = 8; y < canvas->height() - 8; y += 4)
        for (int x = 8; x < canvas->width() - 8; x += 4)
            if (on(x, y) && on(x - 6, y) && on(x + 6, y) && on(x, y - 6) && on(x, y + 6))
                return {x, y};
    return {-1, -1};
}

QDockWidget* dock(MainWindow& w, const char* name)
{
    return w.findChild<QDockWidget*>(name);
}

} // namespace

void runGuideTour(MainWindow& window, const QString& directory)
{
    QDir().mkpath(directory);
    MainWindow* w = &window;
    auto steps = std::make_shared<std::vector<Step>>(std::vector<Step>{
        {"guide-start.png", [] {}},
        {"guide-search.png", [w] { w->searchField()->setText("hepar"); }},
        {"guide-hide-skeleton.png",
         [w] {
             w->searchField()->clear();
             select(*w, "Skeletal system");
             w->hideCurrent();
         }},
        {"guide-hide-others.png",
         [w] {
             w->showAll();
             select(*w, "Digestive system");
             w->hideOthers();
         }},
        {"guide-peel.png",
         [w] {
             w->showAll();
             w->findChild<QSlider*>("peelSlider")->setValue(6); // skin, fat and muscles gone
         }},
        {"guide-selected.png",
         [w] {
             w->findChild<QSlider*>("peelSlider")->setValue(0);
             w->showAll();
             w->selectSegment(segmentOf(*w, "Stomach"));
         }},
        {"guide-lens.png",
         [w] {
             w->treeView()->setCurrentIndex({});
             w->findChild<QAction*>("lensAction")->setChecked(true);
             w->scene().lens.centre = {0.52, 0.45};
             w->scene().lens.radius = 0.22;
             const int heart = segmentOf(*w, "Heart");
             if (heart > 0)
                 w->scene().segments[static_cast<std::size_t>(heart)].importance = 10.0;
             w->scene().touch();
         }},
        {"guide-settings.png",
         [w] {
             w->findChild<QAction*>("lensAction")->setChecked(false);
             dock(*w, "renderSettingsDock")->show();
         }},
        {"guide-side-view.png",
         [w] {
             dock(*w, "renderSettingsDock")->hide();
             for (QAction* a : w->findChildren<QAction*>())
                 if (a->shortcut() == QKeySequence(QString("Ctrl+3")))
                     a->trigger();
         }},
        {"guide-latin.png", [w] { w->setLanguage("la"); }},
        {"guide-quiz.png",
         [w] {
             w->setLanguage("");
             for (QAction* a : w->findChildren<QAction*>())
                 if (a->shortcut() == QKeySequence(QString("Home")))
                     a->trigger();
             dock(*w, "quizDock")->show();
             QuizPanel* quiz = w->quizPanel();
             quiz->setSeed(3);
             quiz->findChild<QSpinBox*>("quizQuestionCount")->setValue(5);
             QComboBox* mode = quiz->findChild<QComboBox*>("quizMode");
             mode->setCurrentIndex(mode->findData(static_cast<int>(QuizMode::Names)));
             QComboBox* where = quiz->findChild<QComboBox*>("quizWhere");
             where->setCurrentIndex(where->findData(static_cast<int>(QuizPanel::Where::View3d)));
             quiz->findChild<QPushButton*>("quizStart")->click();
         }},
        {"guide-quiz-slice.png",
         [w] {
             // The same quiz asked on slices: the slice through the structure, it outlined.
             QuizPanel* quiz = w->quizPanel();
             quiz->findChild<QPushButton*>("quizStop")->click();
             QComboBox* where = quiz->findChild<QComboBox*>("quizWhere");
             where->setCurrentIndex(where->findData(static_cast<int>(QuizPanel::Where::Slices)));
             quiz->findChild<QPushButton*>("quizStart")->click();
         }},
        {"guide-slice-labels.png",
         [w] {
             w->quizPanel()->findChild<QPushButton*>("quizStop")->click();
             dock(*w, "quizDock")->hide();
             select(*w, "Liver");
             w->showMe();
             w->showLargeSlice(SliceOrientation::Axial);
             for (QAction* a : w->findChildren<QAction*>("sliceLeaderLabelsAction"))
                 a->setChecked(true);
         }},
        {"guide-cross-sections.png",
         [w] {
             for (QAction* a : w->findChildren<QAction*>("sliceLeaderLabelsAction"))
                 a->setChecked(false);
             dock(*w, "quizDock")->hide();
             select(*w, "Liver");
             w->showMe(); // the camera frames it and the slices go through it
             w->setViewLayout(ViewLayout::FourUp);
         }},
        {"guide-lessons.png",
         [w] {
             // A built-in lesson at its third step (the stomach), the dock beside the view.
             dock(*w, "lessonDock")->show();
             w->lessonPanel()->showLesson("upper-abdomen", 2);
         }},
        {"guide-pins.png",
         [w] {
             // Two pins placed as Shift + click does, on the stomach and the liver of that step.
             dock(*w, "lessonDock")->hide();
             const char* notes[] = {"Cardia: the oesophagus enters", "Falciform ligament here"};
             int placed = 0;
             for (const char* name : {"Stomach", "Liver"}) {
                 const QPoint p = surfacePixel(*w, segmentOf(*w, name));
                 if (p.x() >= 0 && w->placePinAt(p))
                     w->scene().pins.back().note = notes[placed++];
             }
             w->pinPanel()->refresh();
             w->scene().touch();
         }},
    });
    auto index = std::make_shared<std::size_t>(0);
    auto* timer = new QTimer(&window);
    auto framesAtStep = std::make_shared<int>(window.canvas()->frameCount());
    auto ok = std::make_shared<bool>(true);
    auto waited = std::make_shared<int>(0);
    (*steps)[0].action();
    QObject::connect(timer, &QTimer::timeout, &window, [=] {
        SceneCanvas* canvas = w->canvas();
        // A picture once a new full-quality frame has been painted after the step's action.
        ++*waited;
        // (A layout of one slice hides the 3D view; the slice paints at once.)
        if (canvas->isVisible() &&
            (canvas->frameCount() < *framesAtStep + 2 || canvas->interacting() || canvas->animating()) &&
            *waited < 100) {
            canvas->update();
            return;
        }
        const Step& step = (*steps)[*index];
        if (!step.file.isEmpty())
            *ok = w->grab().save(QDir(directory).filePath(step.file)) && *ok;
        ++*index;
        if (*index == steps->size()) {
            timer->stop();
            QApplication::exit(*ok ? 0 : 1);
            return;
        }
        (*steps)[*index].action();
        *framesAtStep = canvas->frameCount();
        *waited = 0;
        canvas->update();
    });
    timer->start(150);
}

} // namespace ves
