// Label layout in the real window on the phantom: every layout the window shows,
// while the camera is dragged (reduced-resolution interaction frames) and once it rests (the idle
// frame), keeps its guarantees, checked here by arithmetic of the test's own (not the layout
// code's geometry helpers); labels keep their boxes when only the selection changes; from the
// bottom view labels go to both sides; the lens ring lies beneath the labels.
#include <algorithm>
#include <clocale>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <QAction>
#include <QImage>
#include <QtTest>

#include "WindowTestSupport.hpp"
#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"
#include "core/labels/LabelLayout.hpp"

using namespace ves;

namespace {

// Twice the signed area of the triangle (o, a, b), by explicit arithmetic in long double.
long double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b)
{
    return (static_cast<long double>(a.x) - o.x) * (static_cast<long double>(b.y) - o.y) -
           (static_cast<long double>(a.y) - o.y) * (static_cast<long double>(b.x) - o.x);
}

// r (known collinear with [p, q]) lies within the segment's bounding box.
bool withinBox(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r)
{
    return r.x >= std::min(p.x, q.x) && r.x <= std::max(p.x, q.x) && r.y >= std::min(p.y, q.y) &&
           r.y <= std::max(p.y, q.y);
}

// Closed segments [a0, a1] and [b0, b1] share a point: a proper crossing (the endpoints of each on
// strictly opposite sides of the other) or an endpoint of one on the other.
bool segmentsShareAPoint(const glm::dvec2& a0, const glm::dvec2& a1, const glm::dvec2& b0, const glm::dvec2& b1)
{
    const long double d1 = cross(b0, b1, a0), d2 = cross(b0, b1, a1);
    const long double d3 = cross(a0, a1, b0), d4 = cross(a0, a1, b1);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return true;
    return (d1 == 0 && withinBox(b0, b1, a0)) || (d2 == 0 && withinBox(b0, b1, a1)) ||
           (d3 == 0 && withinBox(a0, a1, b0)) || (d4 == 0 && withinBox(a0, a1, b1));
}

// Distance from p to the segment [a, b], px.
double distanceToSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b)
{
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

// The interiors of two boxes intersect.
bool boxesOverlap(const RectPx& a, const RectPx& b)
{
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

std::string describe(const PlacedLabel& l)
{
    std::ostringstream s;
    s << "\"" << l.caption << "\" (" << toString(l.side) << ", anchor " << l.anchorPx.x << "," << l.anchorPx.y
      << ", box " << l.boxPx.min.x << "," << l.boxPx.min.y << " - " << l.boxPx.max.x << "," << l.boxPx.max.y << ")";
    return s.str();
}

// Everything wrong with a displayed layout, one line each; empty when it is fine. `dotClearancePx`:
// how far a leader must stay from another label's anchor (dot radius plus a margin);
// `viewportPaddingPx`: how far inside the view boxes are kept.
std::vector<std::string> layoutProblems(const LabelLayout& layout, glm::ivec2 frameSizePx, double dotClearancePx,
                                        double viewportPaddingPx)
{
    std::vector<std::string> problems;
    const std::vector<PlacedLabel>& labels = layout.labels;
    double hullMinX = HUGE_VAL, hullMaxX = -HUGE_VAL;
    for (const glm::ivec2& v : layout.hullPx) {
        hullMinX = std::min(hullMinX, double(v.x));
        hullMaxX = std::max(hullMaxX, double(v.x));
    }
    const double hullCentreX = 0.5 * (hullMinX + hullMaxX), hullWidth = hullMaxX - hullMinX;
    // The columns' inner edges (their boxes' edges facing the figure), else just beside the hull.
    double leftColumn = hullMinX, rightColumn = hullMaxX;
    for (const PlacedLabel& l : labels) {
        if (l.side == LabelSide::Left)
            leftColumn = std::max(leftColumn == hullMinX ? -HUGE_VAL : leftColumn, l.boxPx.max.x);
        if (l.side == LabelSide::Right)
            rightColumn = std::min(rightColumn == hullMaxX ? HUGE_VAL : rightColumn, l.boxPx.min.x);
    }
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const PlacedLabel& a = labels[i];
        if (a.boxPx.min.x < 0 || a.boxPx.min.y < 0 || a.boxPx.max.x > frameSizePx.x || a.boxPx.max.y > frameSizePx.y)
            problems.push_back("box outside the view: " + describe(a));
        // A column label's anchor on the other side of the body's centre by more than a tenth of
        // its width, while its box would fit in that side's column: its leader crosses the figure
        // to the far column (the crossed lungs).
        const double across = (a.anchorPx.x - hullCentreX) / std::max(hullWidth, 1.0);
        const bool fitsRight = rightColumn + a.boxPx.width() <= frameSizePx.x - viewportPaddingPx;
        const bool fitsLeft = leftColumn - a.boxPx.width() >= viewportPaddingPx;
        if ((a.side == LabelSide::Left && across > 0.1 && fitsRight) ||
            (a.side == LabelSide::Right && across < -0.1 && fitsLeft))
            problems.push_back("label on the far side of its anchor: " + describe(a));
        for (std::size_t j = 0; j < labels.size(); ++j) {
            if (j == i)
                continue;
            const PlacedLabel& b = labels[j];
            if (j > i && segmentsShareAPoint(a.anchorPx, a.leaderEndPx, b.anchorPx, b.leaderEndPx))
                problems.push_back("leaders cross: " + describe(a) + " and " + describe(b));
            if (j > i && boxesOverlap(a.boxPx, b.boxPx))
                problems.push_back("boxes overlap: " + describe(a) + " and " + describe(b));
            const double d = distanceToSegment(b.anchorPx, a.anchorPx, a.leaderEndPx);
            if (d < dotClearancePx)
                problems.push_back("leader of " + describe(a) + " passes " + std::to_string(d) +
                                   " px from the dot of " + describe(b));
        }
    }
    return problems;
}

} // namespace

class LabelsWindowGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        test::openPhantomWindow(m_window);
        // Every frame the window composes, not only those the test grabs, is checked.
        connect(m_window->canvas(), &QOpenGLWidget::frameSwapped, this, [this] { check("swapped frame"); });
    }

    void theTestsOwnChecksFlagBadLayouts()
    {
        // Two labels as the crossed lungs were: each leader to the other's side.
        LabelLayout layout;
        layout.hullPx = {{200, 100}, {400, 100}, {400, 400}, {200, 400}};
        PlacedLabel left, right;
        left.caption = "Right lung";
        left.side = LabelSide::Left;
        left.anchorPx = {330.5, 200.5};
        left.boxPx = {{100.0, 160.0}, {180.0, 180.0}};
        left.leaderEndPx = {180.0, 170.0};
        right.caption = "Left lung";
        right.side = LabelSide::Right;
        right.anchorPx = {270.5, 195.5};
        right.boxPx = {{420.0, 190.0}, {500.0, 210.0}};
        right.leaderEndPx = {420.0, 200.0};
        layout.labels = {left, right};
        const auto has = [](const std::vector<std::string>& problems, const std::string& what) {
            return std::any_of(problems.begin(), problems.end(),
                               [&](const std::string& p) { return p.rfind(what, 0) == 0; });
        };
        std::vector<std::string> problems = layoutProblems(layout, {600, 500}, 3.5, 8.0);
        QVERIFY(has(problems, "leaders cross"));
        QVERIFY(has(problems, "label on the far side"));
        // Each on its own side, one box over the other, a leader through the other's dot.
        layout.labels[0].anchorPx = {250.5, 190.5};
        layout.labels[1].anchorPx = {350.5, 200.5};
        layout.labels[1].boxPx = {{150.0, 175.0}, {230.0, 195.0}};
        layout.labels[1].leaderEndPx = {230.0, 185.0};
        layout.labels[1].side = LabelSide::Left;
        problems = layoutProblems(layout, {600, 500}, 3.5, 8.0);
        QVERIFY(has(problems, "boxes overlap"));
        QVERIFY(has(problems, "leader of \"Left lung\""));
        // Apart and clear: nothing to report.
        layout.labels[1].boxPx = {{420.0, 190.0}, {500.0, 210.0}};
        layout.labels[1].leaderEndPx = {420.0, 200.0};
        layout.labels[1].side = LabelSide::Right;
        problems = layoutProblems(layout, {600, 500}, 3.5, 8.0);
        QVERIFY2(problems.empty(), problems.empty() ? "" : problems.front().c_str());
        layout.labels[1].boxPx = {{520.0, 190.0}, {610.0, 210.0}};
        QVERIFY(has(layoutProblems(layout, {600, 500}, 3.5, 8.0), "box outside the view"));
    }

    void everyFrameKeepsTheGuaranteesWhileOrbiting()
    {
        m_window->canvas()->setLabelsVisible(true);
        m_problems.clear();
        // Yaw to each side and back, then with some pitch: oblique front views included (at 0.4
        // degrees per pixel, 150 px is 60 degrees).
        const std::vector<QPoint> path{{150, 0}, {-300, 0}, {150, 0}, {120, 50}, {-240, -100}, {120, 50}};
        int frames = 0;
        for (const QPoint& leg : path)
            frames += drag(leg);
        qInfo("%d interaction frames and %d idle frames checked (%d in all, swapped ones included), %d problems",
              frames, int(path.size()), m_checked, int(m_problems.size()));
        for (std::size_t i = 0; i < std::min<std::size_t>(m_problems.size(), 40); ++i)
            qWarning("%s", m_problems[i].c_str());
        QVERIFY2(m_problems.empty(), qPrintable(QString("%1 problems, first: %2")
                                                    .arg(m_problems.size())
                                                    .arg(m_problems.empty() ? "" : m_problems[0].c_str())));
    }

    void selectingAnotherStructureKeepsTheOtherLabelsInPlace()
    {
        // An oblique view just reached by a drag, as a student selects after turning the body.
        showView("&Front");
        SceneCanvas* canvas = m_window->canvas();
        drag({90, 20});
        const LabelLayout idle = *canvas->labelLayout();
        canvas->renderImage();
        const LabelLayout before = *canvas->labelLayout();
        for (const PlacedLabel& l : before.labels)
            if (!find(idle, l.segment))
                qInfo("same frame again: %s newly placed", describe(l).c_str());
        QVERIFY(before.labels.size() >= 10);
        // Select labelled structures one after the other, same camera: every other label keeps
        // its box within a pixel or two.
        // Which labels a frame places depends on the frames before it (labels keep their sides), and
        // the drag's reduced frames depend on the machine's speed: so the five come from what this
        // frame placed, the named ones first.
        std::vector<std::string> captions;
        for (const char* named : {"Liver", "Left lung", "Stomach", "Right kidney", "Heart"})
            for (const PlacedLabel& l : before.labels)
                if (l.caption == named)
                    captions.push_back(l.caption);
        for (const PlacedLabel& l : before.labels)
            if (captions.size() < 5 && std::find(captions.begin(), captions.end(), l.caption) == captions.end())
                captions.push_back(l.caption);
        LabelLayout last = before;
        int compared = 0;
        for (const std::string& name : captions) {
            const char* caption = name.c_str();
            const PlacedLabel* target = nullptr;
            for (const PlacedLabel& l : last.labels)
                if (l.caption == name)
                    target = &l;
            QVERIFY2(target, caption);
            const std::uint32_t previousSelected = selectedOf(last);
            const std::uint32_t segment = target->segment;
            m_window->selectSegment(static_cast<int>(segment));
            QCOMPARE(m_window->scene().selectedSegment, static_cast<int>(segment));
            canvas->renderImage();
            const LabelLayout now = *canvas->labelLayout();
            QCOMPARE(selectedOf(now), segment);
            for (const PlacedLabel& l : last.labels)
                if (!find(now, l.segment))
                    qInfo("selecting %s: %s no longer placed", caption, l.caption.c_str());
            for (const PlacedLabel& l : now.labels)
                if (!find(last, l.segment))
                    qInfo("selecting %s: %s newly placed", caption, describe(l).c_str());
            for (const PlacedLabel& l : last.labels) {
                if (l.segment == segment || l.segment == previousSelected)
                    continue;
                const PlacedLabel* same = find(now, l.segment);
                QVERIFY2(same, qPrintable(
                                   QString("selecting %1 dropped %2").arg(caption, QString::fromStdString(l.caption))));
                const double moved =
                    std::max(glm::length(same->boxPx.min - l.boxPx.min), glm::length(same->boxPx.max - l.boxPx.max));
                QVERIFY2(
                    moved <= 2.0 * canvas->devicePixelRatioF(),
                    qPrintable(QString("selecting %1 moved %2 by %3 px: %4 -> %5")
                                   .arg(caption, QString::fromStdString(l.caption))
                                   .arg(moved)
                                   .arg(QString::fromStdString(describe(l)), QString::fromStdString(describe(*same)))));
                ++compared;
            }
            last = now;
        }
        QVERIFY(compared > 40);
    }

    void bottomViewSpreadsLabelsOverBothSides_data()
    {
        // The view the student comes from: its sides must not carry over.
        QTest::addColumn<QString>("from");
        QTest::newRow("from the front") << "&Front";
        QTest::newRow("from the left side") << "&Left side";
        QTest::newRow("from the right side") << "&Right side";
        QTest::newRow("from the back") << "&Back";
    }

    void bottomViewSpreadsLabelsOverBothSides()
    {
        QFETCH(QString, from);
        showView(qPrintable(from));
        showView("B&ottom");
        SceneCanvas* canvas = m_window->canvas();
        canvas->renderImage();
        const LabelLayout* layout = canvas->labelLayout();
        QVERIFY(layout && layout->labels.size() >= 8);
        // No label on the far side of its anchor (the front view's sides carried over), and so
        // labels on both sides.
        m_problems.clear();
        check("bottom view");
        QVERIFY2(m_problems.empty(), m_problems.empty() ? "" : m_problems.front().c_str());
        int left = 0, right = 0;
        for (const PlacedLabel& l : layout->labels) {
            left += l.side == LabelSide::Left;
            right += l.side == LabelSide::Right;
        }
        const int n = static_cast<int>(layout->labels.size());
        qInfo("bottom view: %d labels, %d left, %d right", n, left, right);
        QVERIFY2(4 * left >= n && 4 * right >= n,
                 qPrintable(QString("%1 left, %2 right of %3").arg(left).arg(right).arg(n)));
        showView("&Front");
    }

    void lensRingLiesBeneathTheLabelText()
    {
        SceneCanvas* canvas = m_window->canvas();
        Scene& scene = m_window->scene();
        canvas->setLensEnabled(true);
        canvas->renderImage();
        const double dpr = canvas->devicePixelRatioF();
        // A left-column label in the middle of the column; the ring's top runs horizontally
        // through its text.
        const LabelLayout first = *canvas->labelLayout();
        const PlacedLabel* label = nullptr;
        for (const PlacedLabel& l : first.labels)
            if (l.side == LabelSide::Left &&
                (!label || std::abs(l.boxPx.centre().y - 0.5 * canvas->height() * dpr) <
                               std::abs(label->boxPx.centre().y - 0.5 * canvas->height() * dpr)))
                label = &l;
        QVERIFY(label);
        const std::uint32_t segment = label->segment;
        const double radiusPx = 0.15 * std::min(canvas->width(), canvas->height()) * dpr;
        QImage image;
        RectPx box;
        glm::dvec2 centre(0.0);
        for (int attempt = 0; attempt < 3; ++attempt) {
            const PlacedLabel* l = find(*canvas->labelLayout(), segment);
            QVERIFY(l);
            box = l->boxPx;
            centre = {box.centre().x, box.centre().y + radiusPx};
            scene.lens.radius = radiusPx / (std::min(canvas->width(), canvas->height()) * dpr);
            scene.lens.centre = {centre.x / (canvas->width() * dpr), 1.0 - centre.y / (canvas->height() * dpr)};
            scene.touch();
            image = canvas->renderImage();
            if (const PlacedLabel* moved = find(*canvas->labelLayout(), segment);
                moved && glm::length(moved->boxPx.min - box.min) < 0.5)
                break;
        }
        QCOMPARE(image.width(), static_cast<int>(std::lround(canvas->width() * dpr)));
        // Along the ring's centre line inside the text area: the ring alone is light there (its
        // core); labels drawn over it darken it wherever a glyph's halo lies.
        int onRing = 0, dark = 0;
        const double padding = 2.0 * dpr;
        for (int y = static_cast<int>(box.min.y + padding); y < static_cast<int>(box.max.y - padding); ++y)
            for (int x = static_cast<int>(box.min.x + padding); x < static_cast<int>(box.max.x - padding); ++x) {
                const double d = std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y);
                if (std::abs(d - radiusPx) > 0.5)
                    continue;
                ++onRing;
                const QColor c = image.pixelColor(x, y);
                dark += c.red() + c.green() + c.blue() < 3 * 120;
            }
        qInfo("ring through the label: %d pixels, %d dark", onRing, dark);
        QVERIFY(onRing >= 20);
        QVERIFY2(dark >= onRing / 8,
                 qPrintable(QString("only %1 of %2 ring pixels in the text are covered by it").arg(dark).arg(onRing)));
        canvas->setLensEnabled(false);
    }

    void cleanupTestCase() { m_window.reset(); }

private:
    static const PlacedLabel* find(const LabelLayout& layout, std::uint32_t segment)
    {
        for (const PlacedLabel& l : layout.labels)
            if (l.segment == segment)
                return &l;
        return nullptr;
    }

    static std::uint32_t selectedOf(const LabelLayout& layout)
    {
        for (const PlacedLabel& l : layout.labels)
            if (l.selected)
                return l.segment;
        return 0;
    }

    // Drags the camera by `leg` (logical px) in 10 px steps, checking each interaction frame, then
    // releases and checks the idle frame. Returns the number of interaction frames.
    int drag(QPoint leg)
    {
        SceneCanvas* canvas = m_window->canvas();
        const QPoint centre = canvas->rect().center();
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, centre);
        const int steps = std::max(std::abs(leg.x()), std::abs(leg.y())) / 10;
        QPoint at = centre;
        for (int s = 1; s <= steps; ++s) {
            at = centre + leg * s / steps;
            QMouseEvent move(QEvent::MouseMove, at, canvas->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                             Qt::NoModifier);
            QApplication::sendEvent(canvas, &move);
            if (!canvas->interacting())
                m_problems.push_back("a drag did not start an interaction");
            canvas->grabFramebuffer(); // an interaction frame (reduced resolution)
            check("interaction frame");
        }
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, at);
        if (!QTest::qWaitFor([canvas] { return !canvas->interacting(); }, 5000))
            m_problems.push_back("the interaction did not end");
        canvas->renderImage(); // the idle frame at full resolution (rendered whole, not refined in bands)
        check("idle frame");
        return steps;
    }

    // Triggers a standard view (by its menu text) and waits until the camera rests.
    void showView(const char* text)
    {
        QAction* action = nullptr;
        for (QAction* a : m_window->findChildren<QAction*>())
            if (a->text() == QString(text))
                action = a;
        QVERIFY2(action, text);
        action->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->canvas()->animating() && !m_window->canvas()->interacting(), 10000);
    }

    // Checks the layout the canvas shows now; problems are collected with `when`.
    void check(const char* when)
    {
        SceneCanvas* canvas = m_window->canvas();
        const LabelLayout* layout = canvas->labelLayout();
        if (!layout)
            return;
        ++m_checked;
        const double dpr = canvas->devicePixelRatioF();
        const glm::ivec2 frame(static_cast<int>(std::lround(canvas->width() * dpr)),
                               static_cast<int>(std::lround(canvas->height() * dpr)));
        // The dot's radius (2.5 device px at a ratio of 1) and one pixel.
        for (const std::string& p : layoutProblems(*layout, frame, 3.5 * dpr, 8.0 * dpr))
            m_problems.push_back(std::string(when) + ": " + p);
    }

    std::unique_ptr<MainWindow> m_window;
    std::vector<std::string> m_problems;
    int m_checked = 0;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<LabelsWindowGuiTest>(argc, argv, "ves_gui_labels_tests");
}
#include "LabelsWindowGuiTest.moc"
