#include "app/ViewArea.hpp"

#include <cmath>

#include <QGridLayout>
#include <QPainter>

#include "app/SceneCanvas.hpp"
#include "app/SliceView.hpp"

namespace ves {

ViewArea::ViewArea(SceneCanvas* canvas, Scene& scene, SliceViewState& state, QWidget* parent)
    : QWidget(parent), m_canvas(canvas), m_state(state)
{
    setObjectName("viewArea");
    m_grid = new QGridLayout(this);
    m_grid->setContentsMargins(0, 0, 0, 0);
    m_grid->setSpacing(2);
    for (std::size_t i = 0; i < m_slices.size(); ++i)
        m_slices[i] = new SliceView(kSliceOrientations[i], scene, state, this);
    // Four-up: 3D top left, axial top right, coronal bottom left, sagittal bottom right. Hidden
    // widgets take no room, so the same grid holds the other layouts.
    m_grid->addWidget(m_canvas, 0, 0);
    m_grid->addWidget(m_slices[0], 0, 1);
    m_grid->addWidget(m_slices[1], 1, 0);
    m_grid->addWidget(m_slices[2], 1, 1);
    QPalette dark = palette();
    dark.setColor(QPalette::Window, QColor(20, 20, 24));
    setPalette(dark);
    setAutoFillBackground(true);
    applyLayout();
}

SliceView* ViewArea::sliceView(SliceOrientation orientation) const
{
    for (SliceView* v : m_slices)
        if (v->orientation() == orientation)
            return v;
    return nullptr;
}

void ViewArea::setData(const Dataset* dataset)
{
    for (SliceView* v : m_slices)
        v->setData(dataset);
}

void ViewArea::applyLayout()
{
    const ViewLayout layout = m_state.layout;
    m_canvas->setVisible(layout != ViewLayout::OneSlice);
    for (SliceView* v : m_slices)
        v->setVisible(layout == ViewLayout::FourUp ||
                      (layout == ViewLayout::OneSlice && v->orientation() == m_state.largeSlice));
    // Equal rows and columns in four-up; otherwise only the row and column of the one view shown
    // stretch (a stretching row or column takes room even when its widgets are hidden).
    for (int i = 0; i < 2; ++i) {
        bool rowUsed = false, columnUsed = false;
        for (int j = 0; j < 2; ++j) {
            rowUsed =
                rowUsed || (m_grid->itemAtPosition(i, j) && m_grid->itemAtPosition(i, j)->widget()->isVisibleTo(this));
            columnUsed = columnUsed ||
                         (m_grid->itemAtPosition(j, i) && m_grid->itemAtPosition(j, i)->widget()->isVisibleTo(this));
        }
        m_grid->setRowStretch(i, rowUsed ? 1 : 0);
        m_grid->setColumnStretch(i, columnUsed ? 1 : 0);
    }
    m_canvas->update();
    updateSlices();
}

void ViewArea::updateSlices()
{
    for (SliceView* v : m_slices)
        if (v->isVisible())
            v->update();
}

QImage ViewArea::renderImage(QSize sizePx)
{
    const double dpr = devicePixelRatioF();
    if (sizePx.isEmpty())
        sizePx = QSize(static_cast<int>(std::lround(width() * dpr)), static_cast<int>(std::lround(height() * dpr)));
    const double sx = sizePx.width() / std::max(1.0, double(width()));
    const double sy = sizePx.height() / std::max(1.0, double(height()));
    // A view's rectangle in the output, device pixels.
    const auto target = [&](const QWidget* w) {
        const QRect g = w->geometry();
        const int x0 = static_cast<int>(std::lround(g.left() * sx)), y0 = static_cast<int>(std::lround(g.top() * sy));
        const int x1 = static_cast<int>(std::lround((g.left() + g.width()) * sx));
        const int y1 = static_cast<int>(std::lround((g.top() + g.height()) * sy));
        return QRect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
    };
    QImage out(sizePx, QImage::Format_ARGB32_Premultiplied);
    out.fill(QColor(20, 20, 24));
    QPainter painter(&out);
    if (m_canvas->isVisible()) {
        const QRect r = target(m_canvas);
        const QSize ownPx(static_cast<int>(std::lround(m_canvas->width() * dpr)),
                          static_cast<int>(std::lround(m_canvas->height() * dpr)));
        const QImage view = m_canvas->renderImage(r.size() == ownPx ? QSize() : r.size());
        if (view.isNull())
            return {};
        painter.drawImage(r, view);
    }
    for (SliceView* v : m_slices)
        if (v->isVisible()) {
            const QRect r = target(v);
            painter.drawImage(r, v->renderImage(r.size()));
        }
    return out;
}

} // namespace ves
