// Drives the real main window on the phantom: the tree is built from the description, and
// unchecking an organ hides it in the scene and changes the rendered pixels.
#include <clocale>

#include <QImage>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QToolTip>
#include <QTreeView>
#include <QtTest>

#include "WindowTestSupport.hpp"
#include "app/AnatomyTree.hpp"
#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"

using namespace ves;

class MainWindowGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::openPhantomWindow(m_window); }

    void treeShowsSystemsAndOrgans()
    {
        AnatomyTreeModel* model = m_window->treeModel();
        QVERIFY(model->invisibleRootItem()->rowCount() >= 6);
        QVERIFY(findLabelItem("Liver") != nullptr);
    }

    void uncheckingAnOrganHidesItAndChangesThePixels()
    {
        QStandardItem* liver = findLabelItem("Liver");
        QVERIFY(liver);
        const auto labelValue = liver->data(AnatomyTreeModel::kLabelRole).toLongLong();
        const int segment = m_window->scene().segmentOfLabel(labelValue);
        QVERIFY(segment > 0);
        // Hide what covers the liver from the front so that it is visible before we hide it.
        hideByCaption({"Skin", "Subcutaneous fat", "Abdominal wall muscles", "Chest wall muscles", "Right ribs",
                       "Left ribs", "Costal cartilages", "Diaphragm"});
        const QImage before = renderNow();
        liver->setCheckState(Qt::Unchecked);
        QVERIFY(m_window->scene().segments[static_cast<std::size_t>(segment)].visibility == SegmentVisibility::Hidden);
        const QImage after = renderNow();
        QCOMPARE(before.size(), after.size());
        int changed = 0;
        for (int y = 0; y < before.height(); ++y)
            for (int x = 0; x < before.width(); ++x) {
                const QColor a = before.pixelColor(x, y), b = after.pixelColor(x, y);
                changed +=
                    std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) > 30;
            }
        QVERIFY2(changed > 200, qPrintable(QString("only %1 pixels changed").arg(changed)));
        liver->setCheckState(Qt::Checked);
        QVERIFY(m_window->scene().segments[static_cast<std::size_t>(segment)].visibility == SegmentVisibility::Visible);
    }

    void draggingRendersAtInteractionQualityThenFullQuality()
    {
        SceneCanvas* canvas = m_window->canvas();
        const glm::dquat before = m_window->scene().camera.orientation;
        const QPoint centre = canvas->rect().center();
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, centre);
        QMouseEvent move(QEvent::MouseMove, centre + QPoint(40, 10), canvas->mapToGlobal(centre + QPoint(40, 10)),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(canvas, &move);
        QVERIFY(canvas->interacting());
        QVERIFY(m_window->scene().camera.orientation != before);
        // The frame painted while dragging is a reduced one: at most the interaction resolution.
        const int frames = canvas->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(canvas->frameCount() > frames, 20000);
        // The drag goes on (a frame under a sanitizer on a busy machine can outlast the pause after
        // which a still mouse counts as released).
        QMouseEvent stillDragging(QEvent::MouseMove, centre + QPoint(41, 10),
                                  canvas->mapToGlobal(centre + QPoint(41, 10)), Qt::NoButton, Qt::LeftButton,
                                  Qt::NoModifier);
        QApplication::sendEvent(canvas, &stillDragging);
        QVERIFY(canvas->interacting());
        QVERIFY2(canvas->lastResolutionScale() <= m_window->scene().settings.interactionResolution &&
                     canvas->lastResolutionScale() < 1.0,
                 qPrintable(QString::number(canvas->lastResolutionScale())));
        const int framesWhileDragging = canvas->frameCount();
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, centre + QPoint(40, 10));
        QTRY_VERIFY_WITH_TIMEOUT(!canvas->interacting(), 3000);
        // Then the full-quality frame follows by itself (built over several paints when it does
        // not fit the frame budget; gui.responsive_window checks that it equals the whole frame).
        QTRY_VERIFY_WITH_TIMEOUT(!canvas->refining() && canvas->frameCount() > framesWhileDragging, 60000);
    }

    void clickingALabelSelectsItsOrganInTheTree()
    {
        SceneCanvas* canvas = m_window->canvas();
        renderNow();
        const LabelLayout* layout = canvas->labelLayout();
        QVERIFY(layout && layout->labels.size() >= 10);
        // A label far down the list, so that the tree must scroll to it.
        const PlacedLabel label = layout->labels[layout->labels.size() - 2];
        const std::optional<QPointF> centre = canvas->labelCentre(static_cast<int>(label.segment));
        QVERIFY(centre);
        QCOMPARE(canvas->segmentAt(QPointF(centre->toPoint())), static_cast<int>(label.segment));
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, centre->toPoint());
        expectSelected(static_cast<int>(label.segment));
        // The next frame highlights it: its label is drawn as the selected one.
        renderNow();
        bool selectedPlaced = false;
        for (const PlacedLabel& l : canvas->labelLayout()->labels)
            selectedPlaced |= l.selected && l.segment == label.segment;
        QVERIFY(selectedPlaced);
    }

    void clickingAnOrganSelectsIt()
    {
        SceneCanvas* canvas = m_window->canvas();
        renderNow();
        const LabelLayout* layout = canvas->labelLayout();
        QVERIFY(layout && !layout->labels.empty());
        // The anchor dot lies inside its organ; click the organ there (device px -> logical, at a
        // whole logical pixel of that organ next to the anchor).
        const PlacedLabel label = layout->labels.front();
        const double dpr = canvas->devicePixelRatioF();
        qInfo("device pixel ratio %.2f", dpr);
        QPoint organ(-1, -1);
        for (int dy = -2; dy <= 2 && organ.x() < 0; ++dy)
            for (int dx = -2; dx <= 2 && organ.x() < 0; ++dx) {
                const QPoint p(static_cast<int>(label.anchorPx.x / dpr) + dx,
                               static_cast<int>(label.anchorPx.y / dpr) + dy);
                if (canvas->segmentAt(QPointF(p)) == static_cast<int>(label.segment))
                    organ = p;
            }
        QVERIFY2(organ.x() >= 0, "no pixel of the organ next to its anchor");
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, organ);
        expectSelected(static_cast<int>(label.segment));
        // Background selects nothing and keeps the selection.
        QCOMPARE(canvas->segmentAt(QPointF(2, 2)), -1);
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
        expectSelected(static_cast<int>(label.segment));
    }

    void hoveringAnOrganShowsItsCaption()
    {
        SceneCanvas* canvas = m_window->canvas();
        renderNow();
        const LabelLayout* layout = canvas->labelLayout();
        QVERIFY(layout && !layout->labels.empty());
        const PlacedLabel label = layout->labels.front();
        const std::optional<QPointF> centre = canvas->labelCentre(static_cast<int>(label.segment));
        QVERIFY(centre);
        const QPoint at = centre->toPoint();
        QMouseEvent move(QEvent::MouseMove, at, canvas->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(canvas, &move);
        QTRY_COMPARE_WITH_TIMEOUT(QToolTip::text(), QString::fromStdString(label.caption), 2000);
    }

    void pickingFollowsAResize()
    {
        SceneCanvas* canvas = m_window->canvas();
        m_window->resize(1100, 700);
        QTRY_VERIFY_WITH_TIMEOUT(canvas->width() > 700, 5000);
        renderNow();
        const LabelLayout* layout = canvas->labelLayout();
        QVERIFY(layout && !layout->labels.empty());
        for (const PlacedLabel& label : layout->labels) {
            const std::optional<QPointF> centre = canvas->labelCentre(static_cast<int>(label.segment));
            QVERIFY(centre);
            QCOMPARE(canvas->segmentAt(*centre), static_cast<int>(label.segment));
        }
        m_window->resize(900, 600);
    }

    void cleanupTestCase() { m_window.reset(); }

private:
    void expectSelected(int segment)
    {
        QCOMPARE(m_window->scene().selectedSegment, segment);
        const QModelIndex current = m_window->treeView()->currentIndex();
        QVERIFY(current.isValid());
        QCOMPARE(current.data(AnatomyTreeModel::kLabelRole).toLongLong(),
                 m_window->scene().segments[static_cast<std::size_t>(segment)].labelValue);
        // Scrolled into view.
        const QRect row = m_window->treeView()->visualRect(current);
        QVERIFY(m_window->treeView()->viewport()->rect().intersects(row));
    }

    QStandardItem* findLabelItem(const QString& caption) const
    {
        const QModelIndexList hits = m_window->treeModel()->match(m_window->treeModel()->index(0, 0), Qt::DisplayRole,
                                                                  caption, 1, Qt::MatchExactly | Qt::MatchRecursive);
        return hits.isEmpty() ? nullptr : m_window->treeModel()->itemFromIndex(hits.first());
    }

    void hideByCaption(const QStringList& captions)
    {
        for (const QString& c : captions)
            if (QStandardItem* item = findLabelItem(c))
                item->setCheckState(Qt::Unchecked);
    }

    // The view at full quality now (one paint of the window may show a preview while a frame refines).
    QImage renderNow() { return m_window->canvas()->renderImage(); }

    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<MainWindowGuiTest>(argc, argv, "ves_gui_tests");
}
#include "MainWindowGuiTest.moc"
