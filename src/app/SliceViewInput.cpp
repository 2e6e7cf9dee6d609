// SliceView: mouse, wheel and keyboard input (select, crosshair, stepping, zoom, pan, window,
// the view's menu) and the hover text.
#include "app/SliceView.hpp"

#include <algorithm>
#include <cmath>

#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QToolTip>
#include <QWheelEvent>

namespace ves {

namespace {

constexpr double kClickTolerancePx = 4.0; // a press that moves less is a click, not a drag
constexpr double kZoomPerNotch = 1.15;

} // namespace

void SliceView::moveCrosshairTo(QPointF p)
{
    const std::optional<glm::dvec3> world = worldAt(p);
    if (!world)
        return;
    // The in-plane coordinates come from the point; this view's own slice stays (the world
    // point lies on it).
    m_state.crosshairMm = *world;
    update();
    emit crosshairMoved();
}

void SliceView::step(int slices)
{
    if (!m_data || slices == 0)
        return;
    stepSlice(m_state, m_data->ct.grid, m_orientation, slices);
    update();
    emit crosshairMoved();
}

void SliceView::mousePressEvent(QMouseEvent* event)
{
    setFocus(Qt::MouseFocusReason);
    m_pressMouse = m_lastMouse = event->position();
    m_dragged = false;
    m_windowAtPress = m_state.window;
    if (event->button() == Qt::LeftButton)
        m_drag = (event->modifiers() & Qt::ShiftModifier) ? Drag::Pan : Drag::Crosshair;
    else if (event->button() == Qt::MiddleButton)
        m_drag = Drag::Pan;
    else if (event->button() == Qt::RightButton)
        m_drag = Drag::Window;
    else
        m_drag = Drag::None;
}

void SliceView::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF p = event->position();
    if (event->buttons() == Qt::NoButton || m_drag == Drag::None) {
        updateHover(p);
        return;
    }
    if (!m_dragged && (p - m_pressMouse).manhattanLength() < kClickTolerancePx)
        return;
    m_dragged = true;
    const QPointF delta = p - m_lastMouse;
    m_lastMouse = p;
    switch (m_drag) {
    case Drag::Crosshair:
        moveCrosshairTo(p);
        break;
    case Drag::Pan:
        if (const std::optional<SliceGeometry> g = viewGeometry()) {
            // The image follows the mouse: the centre moves against it.
            m_panMm -= glm::dvec2(delta.x(), delta.y()) * (g->pixelSizeMm() * devicePixelRatioF());
            update();
        }
        break;
    case Drag::Window: {
        const QPointF total = p - m_pressMouse;
        m_state.window = draggedWindow(m_windowAtPress, total.x(), total.y());
        update();
        emit windowChanged();
        break;
    }
    case Drag::None:
        break;
    }
}

void SliceView::mouseReleaseEvent(QMouseEvent* event)
{
    const Drag drag = m_drag;
    m_drag = Drag::None;
    if (m_dragged)
        return;
    if (event->button() == Qt::LeftButton && drag == Drag::Crosshair) {
        // A label names its structure; the crosshair stays, since the label lies beside the body.
        const int labelled = labelSegmentAt(event->position());
        const int segment = labelled >= 0 ? labelled : segmentAt(event->position());
        if (event->modifiers() & Qt::AltModifier) {
            emit segmentAltClicked(segment);
            return;
        }
        if (labelled < 0)
            moveCrosshairTo(event->position());
        emit segmentClicked(segment);
    } else if (event->button() == Qt::RightButton) {
        showMenu(event->globalPosition().toPoint());
    }
}

void SliceView::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton)
        resetZoom();
}

void SliceView::wheelEvent(QWheelEvent* event)
{
    // Some platforms turn Shift + wheel into a horizontal wheel: take whichever axis moved.
    const QPoint angle = event->angleDelta();
    const int delta = angle.y() != 0 ? angle.y() : angle.x();
    if (event->modifiers() & Qt::ControlModifier) {
        zoomBy(std::pow(kZoomPerNotch, delta / 120.0), event->position());
        event->accept();
        return;
    }
    // Whole steps of 120 (one notch); touchpads send smaller deltas that add up.
    m_wheelRemainder += delta;
    const int notches = m_wheelRemainder / 120;
    m_wheelRemainder -= notches * 120;
    step(notches * ((event->modifiers() & Qt::ShiftModifier) ? 10 : 1));
    event->accept();
}

void SliceView::keyPressEvent(QKeyEvent* event)
{
    const int amount = (event->modifiers() & Qt::ShiftModifier) ? 10 : 1;
    switch (event->key()) {
    case Qt::Key_PageUp:
    case Qt::Key_Up:
        step(amount);
        break;
    case Qt::Key_PageDown:
    case Qt::Key_Down:
        step(-amount);
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

void SliceView::leaveEvent(QEvent* event)
{
    emit hoverTextChanged({});
    QWidget::leaveEvent(event);
}

void SliceView::focusInEvent(QFocusEvent* event)
{
    update();
    QWidget::focusInEvent(event);
}

void SliceView::focusOutEvent(QFocusEvent* event)
{
    update();
    QWidget::focusOutEvent(event);
}

void SliceView::updateHover(QPointF p)
{
    const std::optional<glm::dvec3> world = worldAt(p);
    if (!world) {
        emit hoverTextChanged({});
        return;
    }
    const std::optional<double> hu = sampleCtHu(m_data->ct, *world);
    QString text = tr("%1, %2, %3 mm").arg(world->x, 0, 'f', 1).arg(world->y, 0, 'f', 1).arg(world->z, 0, 'f', 1);
    if (hu)
        text += tr("   %1 HU").arg(*hu, 0, 'f', 0);
    const int segment = m_hoverCaptions ? segmentAt(p) : -1;
    if (segment > 0) {
        const QString name = segmentName(segment);
        text = name + "   " + text;
        QToolTip::showText(mapToGlobal(p.toPoint()), name, this);
    } else {
        QToolTip::hideText();
    }
    emit hoverTextChanged(text);
}

void SliceView::setLeaderLabels(bool shown)
{
    m_state.leaderLabels[static_cast<std::size_t>(m_orientation)] = shown;
    update();
    emit leaderLabelsToggled();
}

void SliceView::showMenu(QPoint globalPosition)
{
    QMenu menu(this);
    menu.addAction(tr("Reset zoom (double-click)"), this, &SliceView::resetZoom);
    QAction* labels = menu.addAction(tr("&Labels with leader lines here"));
    labels->setObjectName("viewLeaderLabelsAction");
    labels->setCheckable(true);
    labels->setChecked(leaderLabelsShown(m_state, m_orientation));
    labels->setEnabled(m_hoverCaptions); // off during a quiz, where names would give it away
    connect(labels, &QAction::toggled, this, &SliceView::setLeaderLabels);
    if (!m_menuActions.isEmpty())
        menu.addSeparator();
    for (QAction* a : m_menuActions)
        if (a)
            menu.addAction(a);
        else
            menu.addSeparator();
    menu.exec(globalPosition);
}

} // namespace ves
