// Pins in the real window (issue 17, item 4): Shift + click on the liver places pin 1 on it and
// opens its note in the Pins dock; the note becomes the pin's label in the view's layout, a click
// on that label selects the pin; seen from behind the pin is hidden; a click on the background
// places none; pins travel with sessions, show in exported images and are removed again.
#include <QDockWidget>
#include <QLineEdit>
#include <QStatusBar>
#include <QTableWidget>

#include "WindowTestSupport.hpp"
#include "app/PinPanel.hpp"
#include "core/labels/PinLabels.hpp"
#include "core/lesson/LessonPlayback.hpp"

using namespace ves;

class PinsWindowGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() { ves::test::openPhantomWindow(m_window); }
    void cleanup() { m_window.reset(); }

    void aPinIsPlacedNotedLabelledAndSaved()
    {
        SceneCanvas* canvas = m_window->canvas();
        const int liver = segment("Liver");
        const QPoint onLiver = pixelOf(liver);
        QVERIFY(onLiver.x() >= 0);
        // The background: no pin, and the status bar says why.
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::ShiftModifier, QPoint(2, 2));
        QVERIFY(m_window->scene().pins.empty());
        QVERIFY(m_window->statusBar()->currentMessage().contains("No surface there"));

        QTest::qWait(QApplication::doubleClickInterval() + 50); // two clicks, not a double-click
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::ShiftModifier, onLiver);
        QVERIFY2(m_window->scene().pins.size() == 1, qPrintable(m_window->statusBar()->currentMessage()));
        const Pin& pin = m_window->scene().pins[0];
        QCOMPARE(pin.labelValue, m_window->scene().segments[static_cast<std::size_t>(liver)].labelValue);
        QVERIFY(m_window->findChild<QDockWidget*>("pinDock")->isVisible());
        QTableWidget* table = m_window->pinPanel()->table();
        QCOMPARE(table->rowCount(), 1);
        QCOMPARE(table->item(0, 1)->text(), QString("Liver"));
        // The note's editor is open: the student types and presses Enter.
        auto* editor = table->findChild<QLineEdit*>();
        QVERIFY(editor && editor->isVisible());
        QTest::keyClicks(editor, "Flexure");
        QTest::keyClick(editor, Qt::Key_Return); // the delegate commits in a queued call
        QTRY_COMPARE(m_window->scene().pins[0].note, std::string("Flexure"));
        QVERIFY(m_window->statusBar()->currentMessage().contains("Pin 1 placed on the Liver"));
        // The click did not select anything: it placed a pin.
        QCOMPARE(m_window->scene().selectedSegment, -1);

        table->item(0, 2)->setText("  Hepatic\nflexure  ");
        QCOMPARE(m_window->scene().pins[0].note, std::string("Hepatic flexure")); // one line, trimmed
        // The pin's label, in the structures' layout, on the point clicked.
        const std::optional<QPointF> label = waitForLabel(pinLabelId(0));
        QVERIFY(label);
        const PlacedLabel* placed = placedLabel(pinLabelId(0));
        QVERIFY(placed);
        QCOMPARE(placed->caption, std::string("1: Hepatic flexure"));
        // Its anchor shows the surface where the pin is (the dock opened, so the view moved).
        const double dpr = canvas->devicePixelRatioF();
        const std::optional<glm::dvec3> anchored =
            canvas->surfacePointAt(QPointF(placed->anchorPx.x / dpr, placed->anchorPx.y / dpr));
        QVERIFY(anchored);
        QVERIFY2(glm::distance(*anchored, m_window->scene().pins[0].positionMm) < 8.0,
                 qPrintable(QString::number(glm::distance(*anchored, m_window->scene().pins[0].positionMm))));
        // A click on the label selects the pin in the dock.
        table->clearSelection();
        QTest::qWait(QApplication::doubleClickInterval() + 50);
        QTest::mouseClick(canvas, Qt::LeftButton, {}, label->toPoint());
        QCOMPARE(table->selectionModel()->selectedRows().size(), 1);
        QCOMPARE(table->selectionModel()->selectedRows().front().row(), 0);

        // Exported images show it: the export without the pin differs.
        const QImage with = m_window->exportImage();
        const std::string session = QDir::temp().filePath("vesalius-gui-pins.json").toStdString();
        QVERIFY(m_window->saveSession(QString::fromStdString(session)));
        m_window->pinPanel()->removeAll();
        QVERIFY(m_window->scene().pins.empty());
        QCOMPARE(table->rowCount(), 0);
        const QImage without = m_window->exportImage();
        QVERIFY(ves::test::changedPixels(with, without) > 50);
        // The session brings it back, note and structure.
        QVERIFY(m_window->openSession(QString::fromStdString(session)));
        QCOMPARE(m_window->scene().pins.size(), std::size_t(1));
        QCOMPARE(m_window->scene().pins[0].note, std::string("Hepatic flexure"));
        QCOMPARE(table->rowCount(), 1);
        std::remove(session.c_str());

        // From behind, the liver's front is out of sight: no label for the pin.
        m_window->scene().camera.orbit({0, 0, 1}, 180.0);
        m_window->scene().touch();
        m_window->updateViews();
        waitForFrame();
        QVERIFY(!placedLabel(pinLabelId(0)));
        // Hiding the liver hides its pin too; Remove takes the selected pin away.
        m_window->scene().camera.orbit({0, 0, 1}, 180.0);
        m_window->scene().segments[static_cast<std::size_t>(liver)].visibility = SegmentVisibility::Hidden;
        m_window->scene().touch();
        m_window->updateViews();
        waitForFrame();
        QVERIFY(!placedLabel(pinLabelId(0)));
        m_window->pinPanel()->selectPin(0);
        m_window->pinPanel()->removeSelected();
        QVERIFY(m_window->scene().pins.empty());
    }

private:
    int segment(const char* name) const
    {
        const std::vector<std::size_t> s = lessonSegments(m_window->dataset()->anatomy, m_window->scene(), name);
        return s.size() == 1 ? static_cast<int>(s.front()) : -1;
    }
    void waitForFrame()
    {
        const auto frames = m_window->canvas()->frameCount();
        m_window->canvas()->update(); // a frame comes even when the last one already showed the view
        QTRY_VERIFY_WITH_TIMEOUT(m_window->canvas()->frameCount() > frames, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->canvas()->interacting(), 20000);
    }
    const PlacedLabel* placedLabel(std::uint32_t id) const
    {
        const LabelLayout* layout = m_window->canvas()->labelLayout();
        if (!layout)
            return nullptr;
        for (const PlacedLabel& l : layout->labels)
            if (l.segment == id)
                return &l;
        return nullptr;
    }
    std::optional<QPointF> waitForLabel(std::uint32_t id)
    {
        for (int i = 0; i < 200 && !placedLabel(id); ++i)
            QTest::qWait(100);
        for (int i = 0; i < 200 && m_window->canvas()->interacting(); ++i)
            QTest::qWait(100);
        return m_window->canvas()->labelCentre(static_cast<int>(id));
    }
    // A pixel in the middle of a patch of the segment's surface (its 9 x 9 cross all of it), from
    // the ID map alone (not a label box over the background).
    QPoint pixelOf(int wanted) const
    {
        SceneCanvas* canvas = m_window->canvas();
        const auto on = [&](int x, int y) {
            int s = -1;
            return canvas->surfacePointAt(QPointF(x, y), &s) && s == wanted;
        };
        for (int y = 6; y < canvas->height() - 6; y += 3)
            for (int x = 6; x < canvas->width() - 6; x += 3) {
                bool all = true;
                for (int d = -4; d <= 4 && all; d += 2)
                    all = on(x + d, y) && on(x, y + d);
                if (all)
                    return {x, y};
            }
        return {-1, -1};
    }

    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<PinsWindowGuiTest>(argc, argv, "ves_gui_pins_tests");
}

#include "PinsWindowGuiTest.moc"
