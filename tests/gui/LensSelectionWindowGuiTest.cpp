// In the real window: the lens shows what lies beneath at the default settings and keeps
// the view outside it; double-click and frameSegment frame a structure; quiz highlights are shown
// large enough (at least revealPixelTarget, and never under 400 pixels of the ID map).
#include <algorithm>
#include <cmath>

#include <QAction>
#include <QComboBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>

#include <QSortFilterProxyModel>
#include <QTreeView>

#include "WindowTestSupport.hpp"
#include "app/AnatomyTree.hpp"
#include "app/QuizPanel.hpp"
#include "core/model/SegmentFraming.hpp"

using namespace ves;

namespace {

// PSNR (dB) of the RGB channels of two images over the pixels where `where(x, y)` holds.
template <typename Where> double psnr(const QImage& a, const QImage& b, Where where)
{
    double error = 0.0, n = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (!where(x, y))
                continue;
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            for (const int d : {qRed(p) - qRed(q), qGreen(p) - qGreen(q), qBlue(p) - qBlue(q)}) {
                error += double(d) * d;
                n += 1.0;
            }
        }
    return error > 0.0 ? 10.0 * std::log10(255.0 * 255.0 * n / error) : INFINITY;
}

} // namespace

class LensSelectionWindowGuiTest : public QObject {
    Q_OBJECT
    std::unique_ptr<MainWindow> m_window;

    SceneCanvas* canvas() const { return m_window->canvas(); }
    int segmentOf(const char* name) const
    {
        return static_cast<int>(segmentsMatching(m_window->dataset()->anatomy, m_window->scene(), name).at(0));
    }
    // Waits until any camera animation is over and a full-quality frame of the result was painted.
    void settle()
    {
        QTRY_VERIFY_WITH_TIMEOUT(!canvas()->animating(), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(!canvas()->interacting(), 10000);
        const int frames = canvas()->frameCount();
        canvas()->update();
        QTRY_VERIFY_WITH_TIMEOUT(canvas()->frameCount() > frames, 20000);
    }
    int pixelsOf(int segment) const
    {
        const std::map<int, int> counts = canvas()->visiblePixelCounts();
        const auto it = counts.find(segment);
        return it == counts.end() ? 0 : it->second;
    }
    QPoint pointOnSegment(int segment) const
    {
        for (int y = 2; y < canvas()->height(); y += 3)
            for (int x = 2; x < canvas()->width(); x += 3)
                if (canvas()->segmentAt(QPointF(x, y)) == segment)
                    return {x, y};
        return {-1, -1};
    }

private slots:
    void init()
    {
        ves::test::openPhantomWindow(m_window);
        canvas()->setLabelsVisible(false); // labels would move between images; these tests look at the volume
    }
    void cleanup() { m_window.reset(); }

    void theLensChangesTheViewInsideAndKeepsItOutside()
    {
        const QImage without = canvas()->renderImage();
        m_window->findChild<QAction*>("lensAction")->trigger();
        QVERIFY(m_window->scene().lens.enabled);
        QVERIFY(m_window->scene().settings.composition == CompositionMode::FrontToBack); // the setting is kept
        const QImage with = canvas()->renderImage();
        QCOMPARE(with.size(), without.size());
        // Widget (logical) coordinates of the lens, scaled to the image's pixels; the ring drawn on
        // the rim (a few pixels each side) is left out of both regions.
        const double s = double(with.width()) / canvas()->width();
        const QPointF c = canvas()->lensCentre() * s;
        const double r = canvas()->lensRadius() * s, ring = 8.0 * s;
        const auto d = [&](int x, int y) { return std::hypot(x + 0.5 - c.x(), y + 0.5 - c.y()); };
        const double inside = psnr(without, with, [&](int x, int y) { return d(x, y) < r - ring; });
        const double outside = psnr(without, with, [&](int x, int y) { return d(x, y) > r + ring; });
        qInfo("window lens: PSNR inside %.2f dB, outside %.2f dB", inside, outside);
        QVERIFY2(inside < 25.0, qPrintable(QString("inside the lens: %1 dB").arg(inside)));
        QVERIFY2(outside >= 35.0, qPrintable(QString("outside the lens: %1 dB").arg(outside)));
        // Off again: the plain image comes back exactly (no composition setting was left behind).
        m_window->findChild<QAction*>("lensAction")->trigger();
        QCOMPARE(canvas()->renderImage(), without);
    }

    // Turned on from the toolbar the lens says what it shows: without a selection, how to see a
    // structure through the organs in front; with one, that this structure shows through.
    void turningTheLensOnSaysWhatItShows()
    {
        QAction* lens = m_window->findChild<QAction*>("lensAction");
        lens->trigger();
        QVERIFY2(m_window->statusBar()->currentMessage().contains("Select a structure"),
                 qPrintable(m_window->statusBar()->currentMessage()));
        lens->trigger();
        QVERIFY(!m_window->scene().lens.enabled);
        m_window->selectSegment(segmentOf("Liver"));
        lens->trigger();
        const QString message = m_window->statusBar()->currentMessage();
        QVERIFY2(message.startsWith("Focus lens: Liver shows through"), qPrintable(message));
    }

    void doubleClickSelectsAndFramesTheOrgan()
    {
        const int liver = segmentOf("Liver");
        const QPoint at = pointOnSegment(liver);
        QVERIFY(at.x() >= 0);
        const int before = pixelsOf(liver);
        const Camera start = m_window->scene().camera;
        QTest::mouseDClick(canvas(), Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(m_window->scene().selectedSegment, liver);
        QVERIFY(canvas()->animating());
        settle();
        const Camera& now = m_window->scene().camera;
        QCOMPARE(now.orientation, start.orientation); // framed from the same direction
        QVERIFY(now.distanceMm < start.distanceMm);
        const WorldBox box = segmentWorldBounds(*m_window->dataset()->labels)[static_cast<std::size_t>(liver)];
        QVERIFY(glm::length(now.targetMm - box.centre()) < 1e-6);
        QVERIFY2(pixelsOf(liver) > 2 * before, qPrintable(QString("%1 -> %2").arg(before).arg(pixelsOf(liver))));
    }

    void frameSegmentIsPublicAndRefusesWhatItCannotFrame()
    {
        QVERIFY(!canvas()->frameSegment(0));
        QVERIFY(!canvas()->frameSegment(100000));
        const int kidney = segmentOf("Left kidney");
        const int before = pixelsOf(kidney);
        QVERIFY(canvas()->frameSegment(kidney));
        settle();
        QVERIFY(pixelsOf(kidney) > 2 * before);
    }

    // The tree's "Show me" (F, the context menu, a double-click on a structure): a structure is
    // framed on its own box, a system on the box around all its members.
    void showMeInTheTreeFramesAStructureOrASystem()
    {
        const auto item = [&](const QString& caption) {
            const QAbstractItemModel* shown = m_window->treeView()->model(); // the view's (filter) model
            const QModelIndexList hits =
                shown->match(shown->index(0, 0), Qt::DisplayRole, caption, 1, Qt::MatchExactly | Qt::MatchRecursive);
            return hits.isEmpty() ? QModelIndex() : hits.first();
        };
        // The tree's F action (shortcuts need an active window, which Xvfb without a window manager
        // does not give reliably: the action bound to F is triggered).
        QAction* showMe = nullptr;
        for (QAction* a : m_window->treeView()->actions())
            if (a->shortcut() == QKeySequence(Qt::Key_F))
                showMe = a;
        QVERIFY(showMe);
        const std::vector<WorldBox> bounds = segmentWorldBounds(*m_window->dataset()->labels);
        const QModelIndex spleen = item("Spleen");
        QVERIFY(spleen.isValid());
        m_window->treeView()->setCurrentIndex(spleen);
        showMe->trigger();
        QVERIFY(canvas()->animating());
        settle();
        const WorldBox spleenBox = bounds[static_cast<std::size_t>(segmentOf("Spleen"))];
        QVERIFY(glm::length(m_window->scene().camera.targetMm - spleenBox.centre()) < 1e-6);

        // A system: the union of its members' boxes, through a double-click on a member first.
        const QModelIndex kidney = item("Left kidney");
        QVERIFY(kidney.isValid());
        m_window->treeView()->expand(kidney.parent());
        m_window->treeView()->scrollTo(kidney);
        QCoreApplication::processEvents();
        const QPoint onRow = m_window->treeView()->visualRect(kidney).center();
        QVERIFY(m_window->treeView()->viewport()->rect().contains(onRow));
        // A double-click as Qt delivers one: press, release, double-click press, release.
        QTest::mouseClick(m_window->treeView()->viewport(), Qt::LeftButton, Qt::NoModifier, onRow);
        QTest::mouseDClick(m_window->treeView()->viewport(), Qt::LeftButton, Qt::NoModifier, onRow);
        QVERIFY(canvas()->animating());
        settle();
        const WorldBox kidneyBox = bounds[static_cast<std::size_t>(segmentOf("Left kidney"))];
        QVERIFY(glm::length(m_window->scene().camera.targetMm - kidneyBox.centre()) < 1e-6);
        const QModelIndex system = kidney.parent();
        QVERIFY(system.isValid());
        m_window->treeView()->setCurrentIndex(system);
        showMe->trigger();
        settle();
        WorldBox members;
        const auto* proxy = qobject_cast<const QSortFilterProxyModel*>(m_window->treeView()->model());
        QVERIFY(proxy);
        for (const std::size_t s :
             m_window->treeModel()->segmentsUnder(m_window->treeModel()->itemFromIndex(proxy->mapToSource(system))))
            if (s < bounds.size() && !bounds[s].empty()) {
                members.extend(bounds[s].min);
                members.extend(bounds[s].max);
            }
        QVERIFY(!members.empty());
        QVERIFY(glm::length(m_window->scene().camera.targetMm - members.centre()) < 1e-6);
        QVERIFY(glm::length(members.centre() - kidneyBox.centre()) > 1.0); // the system is more than the kidney
    }

    void revealedStructuresCoverAtLeastTheTarget()
    {
        // The smallest structures in view and a shown one that is hidden behind others.
        const Scene& scene = m_window->scene();
        std::vector<SegmentVisibility> states;
        for (const SegmentState& state : scene.segments)
            states.push_back(state.visibility);
        std::vector<std::pair<int, int>> bySize;
        for (std::size_t s = 1; s < scene.segments.size(); ++s)
            if (scene.segments[s].visibility != SegmentVisibility::Hidden)
                bySize.emplace_back(pixelsOf(static_cast<int>(s)), static_cast<int>(s));
        std::sort(bySize.begin(), bySize.end());
        const int target = canvas()->revealPixelTarget();
        QVERIFY(target >= 400);
        int tried = 0;
        for (const auto& [pixels, segment] : bySize) {
            if (pixels >= target || tried >= 4)
                continue;
            ++tried;
            m_window->scene().selectedSegment = segment;
            canvas()->revealSegment(segment);
            settle();
            QVERIFY2(pixelsOf(segment) >= target, qPrintable(QString("segment %1: %2 -> %3 pixels, want %4")
                                                                 .arg(segment)
                                                                 .arg(pixels)
                                                                 .arg(pixelsOf(segment))
                                                                 .arg(target)));
        }
        QVERIFY2(tried >= 2, "the phantom's view has no small structure to reveal");
        // The reveal ghosts in the view only: the scene's states (and so the tree) are kept.
        for (std::size_t s = 0; s < scene.segments.size(); ++s)
            QVERIFY(scene.segments[s].visibility == states[s]);
        canvas()->revealSegment(-1);
        QVERIFY(canvas()->revealGhosted().empty());
    }

    void quizHighlightsCoverAtLeast400Pixels()
    {
        QuizPanel* quiz = m_window->quizPanel();
        quiz->setSeed(3);
        quiz->findChild<QSpinBox*>("quizQuestionCount")->setValue(5);
        QComboBox* mode = quiz->findChild<QComboBox*>("quizMode");
        mode->setCurrentIndex(mode->findData(static_cast<int>(QuizMode::Names)));
        QComboBox* where = quiz->findChild<QComboBox*>("quizWhere"); // the 3D view's questions
        where->setCurrentIndex(where->findData(static_cast<int>(QuizPanel::Where::View3d)));
        quiz->findChild<QPushButton*>("quizStart")->click();
        QVERIFY(quiz->active());
        int asked = 0;
        while (quiz->active()) {
            const QuizQuestion* q = quiz->quiz()->current();
            QVERIFY(q);
            if (q->kind == QuestionKind::NameTheHighlighted) {
                ++asked;
                QCOMPARE(canvas()->revealedSegment(), q->segment);
                settle();
                QVERIFY2(
                    pixelsOf(q->segment) >= 400,
                    qPrintable(
                        QString("%1: %2 pixels").arg(QString::fromStdString(q->caption)).arg(pixelsOf(q->segment))));
                quiz->findChild<QPushButton*>("quizChoice0")->click();
            } else {
                quiz->findChild<QPushButton*>("quizSkip")->click();
            }
            if (quiz->active())
                quiz->findChild<QPushButton*>("quizNext")->click();
        }
        QVERIFY(asked >= 3);
        QCOMPARE(canvas()->revealedSegment(), -1); // the quiz is over: nothing revealed
        QVERIFY(canvas()->revealGhosted().empty());
    }
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<LensSelectionWindowGuiTest>(argc, argv, "ves_gui_lens_selection_tests");
}

#include "LensSelectionWindowGuiTest.moc"
