// SliceView: the slice image (rendered when what it shows changed), its overlays (letters,
// position, window, scale bar, crosshair lines, frame) and the mapping between widget points and
// the world. Input is in SliceViewInput.cpp.
#include "app/SliceView.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <vector>

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include "app/SegmentCaption.hpp"
#include "render/LabelOverlay.hpp"

namespace ves {

namespace {

// A "nice" scale-bar length: 1, 2 or 5 times a power of ten, at most `maxMm`.
double niceLengthMm(double maxMm)
{
    if (!(maxMm > 0.0))
        return 0.0;
    const double power = std::pow(10.0, std::floor(std::log10(maxMm)));
    for (const double m : {5.0, 2.0, 1.0})
        if (m * power <= maxMm)
            return m * power;
    return power;
}

// The world axis (0..2) a unit axis direction runs along.
int axisOf(const glm::dvec3& direction)
{
    return std::abs(direction.x) > 0.5 ? 0 : std::abs(direction.y) > 0.5 ? 1 : 2;
}

// Text with a dark outline, readable over any grey value.
void outlinedText(QPainter& painter, QPointF baseline, const QString& text, const QColor& color)
{
    QPainterPath path;
    path.addText(baseline, painter.font(), text);
    painter.setPen(QPen(QColor(0, 0, 0, 200), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(path);
    painter.setPen(Qt::NoPen);
    painter.setBrush(color);
    painter.drawPath(path);
}

} // namespace

SliceView::SliceView(SliceOrientation orientation, Scene& scene, SliceViewState& state, QWidget* parent)
    : QWidget(parent), m_orientation(orientation), m_scene(scene), m_state(state)
{
    setObjectName(QString::fromStdString(toString(orientation)) + "SliceView");
    setMinimumSize(160, 120);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true); // hover names
    setAttribute(Qt::WA_OpaquePaintEvent);
}

QColor SliceView::orientationColor(SliceOrientation orientation)
{
    const glm::vec3 c = sliceColor(orientation);
    return QColor::fromRgbF(c.r, c.g, c.b);
}

void SliceView::setData(const Dataset* dataset)
{
    m_data = dataset;
    m_zoom = 1.0;
    m_panMm = glm::dvec2(0.0);
    m_image = {};
    m_imageKey = {};
    update();
}

void SliceView::resetZoom()
{
    m_zoom = 1.0;
    m_panMm = glm::dvec2(0.0);
    update();
}

void SliceView::zoomBy(double factor, QPointF anchorLogical)
{
    const std::optional<SliceGeometry> before = viewGeometry();
    if (!before || !(factor > 0.0))
        return;
    const double zoom = std::clamp(m_zoom * factor, 0.5, 32.0);
    // The point under the anchor stays: pan' = pan + (anchor - centre) * (old - new pixel size).
    const double dpr = devicePixelRatioF();
    const glm::dvec2 anchorPx(anchorLogical.x() * dpr, anchorLogical.y() * dpr);
    const glm::dvec2 centrePx(0.5 * before->widthPx(), 0.5 * before->heightPx());
    const double newPixelMm = before->pixelSizeMm() * m_zoom / zoom;
    m_panMm += (anchorPx - centrePx) * (before->pixelSizeMm() - newPixelMm);
    m_zoom = zoom;
    update();
}

SliceGeometry SliceView::geometryAt(QSize sizePx) const
{
    // With labels the slice is fitted smaller, so that they find room beside the body.
    const double fit = leaderLabelsShown(m_state, m_orientation) ? kLabelledFit : 1.0;
    return sliceThroughCrosshair(m_state, m_data->ct.grid, m_orientation)
        .viewed(std::max(1, sizePx.width()), std::max(1, sizePx.height()), m_zoom * fit, m_panMm);
}

std::optional<SliceGeometry> SliceView::viewGeometry() const
{
    if (!m_data)
        return std::nullopt;
    const double dpr = devicePixelRatioF();
    return geometryAt(
        QSize(static_cast<int>(std::lround(width() * dpr)), static_cast<int>(std::lround(height() * dpr))));
}

std::optional<glm::dvec3> SliceView::worldAt(QPointF p) const
{
    const std::optional<SliceGeometry> g = viewGeometry();
    if (!g)
        return std::nullopt;
    const double dpr = devicePixelRatioF();
    return g->pixelToWorldMm({p.x() * dpr, p.y() * dpr});
}

std::optional<QPointF> SliceView::widgetPointOf(const glm::dvec3& worldMm) const
{
    const std::optional<SliceGeometry> g = viewGeometry();
    if (!g)
        return std::nullopt;
    const double dpr = devicePixelRatioF();
    const glm::dvec2 px = g->worldToPixel(worldMm);
    return QPointF(px.x / dpr, px.y / dpr);
}

int SliceView::segmentAt(QPointF p) const
{
    const std::optional<SliceGeometry> g = viewGeometry();
    if (!g || !m_data->labels)
        return -1;
    // The centre of the device pixel under the point: the sample the image shows there.
    const double dpr = devicePixelRatioF();
    const glm::dvec2 px(std::floor(p.x() * dpr) + 0.5, std::floor(p.y() * dpr) + 0.5);
    if (px.x < 0 || px.y < 0 || px.x >= g->widthPx() || px.y >= g->heightPx())
        return -1;
    if (const int labelled = labelSegmentAt(p); labelled >= 0)
        return labelled;
    const int s = sampleSegment(*m_data->labels, g->pixelToWorldMm(px));
    if (s <= 0 || static_cast<std::size_t>(s) >= m_scene.segments.size() ||
        m_scene.segments[static_cast<std::size_t>(s)].visibility == SegmentVisibility::Hidden)
        return -1;
    return s;
}

int SliceView::labelSegmentAt(QPointF p) const
{
    const std::optional<SliceGeometry> g = viewGeometry();
    if (!g || m_labels.labels.empty() || !(keyFor(*g) == m_imageKey))
        return -1; // no labels, or not those of the image shown
    const double dpr = devicePixelRatioF();
    const PlacedLabel* label = m_labels.labelAt(glm::dvec2(p.x() * dpr, p.y() * dpr));
    return label ? static_cast<int>(label->segment) : -1;
}

QString SliceView::segmentName(int segment) const
{
    return segmentCaption(m_data, m_scene, segment, m_language);
}

std::uint64_t SliceView::segmentsHash() const
{
    // FNV-1a over what renderSlice reads from the scene.
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&h](const void* bytesPtr, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(bytesPtr);
        for (std::size_t i = 0; i < bytes; ++i)
            h = (h ^ p[i]) * 1099511628211ull;
    };
    for (const SegmentState& s : m_scene.segments) {
        const int visibility = static_cast<int>(s.visibility);
        mix(&visibility, sizeof visibility);
        mix(&s.color, sizeof s.color);
        mix(&s.importance, sizeof s.importance); // the labels' priorities
    }
    mix(&m_scene.selectedSegment, sizeof m_scene.selectedSegment);
    for (const int s : m_scene.highlightedSegments)
        mix(&s, sizeof s);
    return h;
}

SliceView::ImageKey SliceView::keyFor(const SliceGeometry& g) const
{
    return {g.widthPx(),
            g.heightPx(),
            m_zoom,
            m_panMm.x,
            m_panMm.y,
            g.positionMm(),
            m_state.window.widthHu,
            m_state.window.levelHu,
            m_state.labels,
            leaderLabelsShown(m_state, m_orientation) && m_data && m_data->labels,
            m_language,
            segmentsHash(),
            m_data};
}

QImage SliceView::sliceImage(const SliceGeometry& geometry, bool cacheImage, double dpr, LabelLayout& labels)
{
    const ImageKey key = keyFor(geometry);
    if (cacheImage && !m_image.isNull() && key == m_imageKey) {
        labels = m_labels;
        return m_image;
    }
    SliceStyle style;
    style.window = m_state.window;
    style.labels = m_state.labels;
    const SliceImage slice =
        renderSlice(geometry, m_data->ct, m_data->labels ? &*m_data->labels : nullptr, m_scene, style);
    QImage image(slice.width, slice.height, QImage::Format_RGBA8888);
    for (int row = 0; row < slice.height; ++row)
        std::memcpy(image.scanLine(row), slice.rgba.data() + 4 * static_cast<std::size_t>(row) * slice.width,
                    4 * static_cast<std::size_t>(slice.width));
    ++m_renders;
    // An export (not cached) keeps to the labels on screen where it can: same sides and order.
    labels = key.leaderLabels ? layoutLabels(slice, dpr, &m_labels) : LabelLayout{};
    if (cacheImage) {
        m_image = image;
        m_imageKey = key;
        m_labels = labels;
    }
    return image;
}

void SliceView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    const double dpr = devicePixelRatioF();
    paintView(painter,
              QSize(static_cast<int>(std::lround(width() * dpr)), static_cast<int>(std::lround(height() * dpr))), dpr,
              true);
}

QImage SliceView::renderImage(QSize sizePx)
{
    const double widgetDpr = devicePixelRatioF();
    if (sizePx.isEmpty())
        sizePx = QSize(static_cast<int>(std::lround(width() * widgetDpr)),
                       static_cast<int>(std::lround(height() * widgetDpr)));
    // Overlays scale with the image: an export twice the view's height gets text twice as large.
    const double dpr = std::max(0.1, sizePx.height() / std::max(1.0, double(height())));
    QImage out(sizePx, QImage::Format_ARGB32_Premultiplied);
    out.setDevicePixelRatio(dpr);
    out.fill(Qt::black);
    QPainter painter(&out);
    paintView(painter, sizePx, dpr, false);
    return out;
}

void SliceView::paintView(QPainter& painter, QSize sizePx, double dpr, bool cacheImage)
{
    const QSizeF logical(sizePx.width() / dpr, sizePx.height() / dpr);
    painter.fillRect(QRectF(QPointF(0, 0), logical), Qt::black);
    painter.setRenderHint(QPainter::Antialiasing);
    if (!m_data) {
        painter.setPen(QColor(200, 200, 200));
        painter.drawText(QRectF(QPointF(0, 0), logical), Qt::AlignCenter, tr("No data"));
        return;
    }
    const SliceGeometry geometry = geometryAt(sizePx);
    LabelLayout labels;
    const QImage image = sliceImage(geometry, cacheImage, dpr, labels);
    painter.drawImage(QRectF(QPointF(0, 0), logical), image);
    paintOverlays(painter, geometry, dpr, logical);
    paintLabels(painter, labels, dpr);
}

void SliceView::paintOverlays(QPainter& painter, const SliceGeometry& g, double dpr, QSizeF size) const
{
    // Crosshair: the lines where the other two slices cut this one, in their colours, with a gap
    // around the point so that what lies there stays visible.
    const glm::dvec3 point = crosshairPointMm(m_state, m_data->ct.grid);
    const glm::dvec2 c = g.worldToPixel(point) / dpr;
    const double gap = 10.0;
    const int columnAxis = axisOf(g.columnDirection());
    for (const SliceOrientation other : kSliceOrientations) {
        if (other == m_orientation)
            continue;
        QColor color = orientationColor(other);
        color.setAlphaF(0.75f);
        painter.setPen(QPen(color, 1.0));
        if (normalWorldAxis(other) == columnAxis) { // a vertical line at the point's column
            painter.drawLine(QPointF(c.x, 0), QPointF(c.x, c.y - gap));
            painter.drawLine(QPointF(c.x, c.y + gap), QPointF(c.x, size.height()));
        } else {
            painter.drawLine(QPointF(0, c.y), QPointF(c.x - gap, c.y));
            painter.drawLine(QPointF(c.x + gap, c.y), QPointF(size.width(), c.y));
        }
    }

    // Orientation letters at the middle of each edge.
    QFont font = painter.font();
    font.setPointSizeF(11.0);
    font.setBold(true);
    painter.setFont(font);
    const QFontMetricsF metrics(font);
    const SliceEdgeLetters letters = g.edgeLetters();
    const QColor letterColor(255, 230, 120);
    const double m = 6.0; // margin, logical px
    const auto letterAt = [&](char letter, double x, double y) {
        const QString text(QChar::fromLatin1(letter));
        outlinedText(painter, QPointF(x - 0.5 * metrics.horizontalAdvance(text), y), text, letterColor);
    };
    letterAt(letters.left, m + 0.5 * metrics.horizontalAdvance("W"), 0.5 * size.height() + 0.35 * metrics.height());
    letterAt(letters.right, size.width() - m - 0.5 * metrics.horizontalAdvance("W"),
             0.5 * size.height() + 0.35 * metrics.height());
    letterAt(letters.top, 0.5 * size.width(), m + metrics.ascent());
    letterAt(letters.bottom, 0.5 * size.width(), size.height() - m - metrics.descent());

    // Name and position (top left), window (bottom left).
    font.setPointSizeF(9.5);
    painter.setFont(font);
    const QFontMetricsF small(font);
    static const char* kAxisNames = "xyz";
    const QString name = m_orientation == SliceOrientation::Axial     ? tr("Axial")
                         : m_orientation == SliceOrientation::Coronal ? tr("Coronal")
                                                                      : tr("Sagittal");
    outlinedText(painter, QPointF(m, m + small.ascent()), name, orientationColor(m_orientation));
    font.setBold(false);
    painter.setFont(font);
    const QString position = tr("%1 = %2 mm   slice %3 / %4")
                                 .arg(QChar::fromLatin1(kAxisNames[normalWorldAxis(m_orientation)]))
                                 .arg(g.positionMm(), 0, 'f', 1)
                                 .arg(g.sliceIndex() + 1)
                                 .arg(g.sliceCount());
    outlinedText(painter, QPointF(m, m + small.ascent() + small.height()), position, Qt::white);
    const QString windowText =
        tr("W %1  L %2").arg(m_state.window.widthHu, 0, 'f', 0).arg(m_state.window.levelHu, 0, 'f', 0);
    outlinedText(painter, QPointF(m, size.height() - m - small.descent()), windowText, Qt::white);

    // Scale bar (bottom right): a nice length of about a fifth of the width.
    const double mmPerLogicalPx = g.pixelSizeMm() * dpr;
    const double lengthMm = niceLengthMm(0.2 * size.width() * mmPerLogicalPx);
    if (lengthMm > 0.0) {
        const double lengthPx = lengthMm / mmPerLogicalPx;
        const double y = size.height() - m - small.height() - 4.0;
        const double x1 = size.width() - 3.0 * m, x0 = x1 - lengthPx;
        QPainterPath bar;
        bar.moveTo(x0, y - 4);
        bar.lineTo(x0, y);
        bar.lineTo(x1, y);
        bar.lineTo(x1, y - 4);
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(QColor(0, 0, 0, 200), 4.0, Qt::SolidLine, Qt::FlatCap, Qt::MiterJoin));
        painter.drawPath(bar);
        painter.setPen(QPen(Qt::white, 1.6, Qt::SolidLine, Qt::FlatCap, Qt::MiterJoin));
        painter.drawPath(bar);
        const QString text = tr("%1 mm").arg(lengthMm, 0, 'g', 4);
        outlinedText(
            painter,
            QPointF(0.5 * (x0 + x1) - 0.5 * small.horizontalAdvance(text), size.height() - m - small.descent()), text,
            Qt::white);
    }

    // Frame in the orientation's colour; brighter while the view has the keyboard focus.
    QColor frame = orientationColor(m_orientation);
    frame.setAlphaF(hasFocus() ? 1.0f : 0.55f);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(frame, 2.0));
    painter.drawRect(QRectF(1.0, 1.0, size.width() - 2.0, size.height() - 2.0));
}

LabelLayout SliceView::layoutLabels(const SliceImage& slice, double dpr, const LabelLayout* previous) const
{
    std::vector<LabelRequest> requests = labelRequests(m_scene, m_data->anatomy, m_language);
    const QFontMetricsF metrics(labelFont(dpr));
    for (LabelRequest& r : requests)
        r.textSizePx = {static_cast<float>(metrics.horizontalAdvance(QString::fromStdString(r.caption))),
                        static_cast<float>(metrics.height())};
    // A previous layout of another size (the view was resized) still gives the sides.
    LabelLayoutSettings settings = screenLabelSettings(dpr);
    settings.viewportPaddingPx = 20.0 * dpr; // clear of the orientation letters at the edges
    LabelLayout layout = ves::layoutLabels(sliceIdImage(slice, m_scene), requests, settings, previous);
    // Labels over the view's texts (name and position top left, window bottom left, scale bar
    // bottom right) are dropped: fewer labels keep every guarantee of the layout.
    const double w = slice.width / dpr, h = slice.height / dpr;
    QFont small;
    small.setPointSizeF(9.5);
    const double line = QFontMetricsF(small).height() * 1.0;
    const QRectF texts[] = {
        QRectF(0.0, 0.0, 230.0, 6.0 + 2.0 * line + 4.0), QRectF(0.0, h - 6.0 - line - 4.0, 130.0, line + 10.0),
        QRectF(w - 0.2 * w - 3.0 * 6.0 - 30.0, h - 6.0 - 2.0 * line - 10.0, 0.2 * w + 48.0, 2.0 * line + 10.0)};
    std::vector<PlacedLabel> kept;
    for (PlacedLabel& l : layout.labels) {
        const QRectF box(l.boxPx.min.x / dpr, l.boxPx.min.y / dpr, l.boxPx.width() / dpr, l.boxPx.height() / dpr);
        if (std::none_of(std::begin(texts), std::end(texts), [&](const QRectF& t) { return t.intersects(box); }))
            kept.push_back(std::move(l));
        else
            layout.dropped.push_back({l.segment, DropReason::NoRoom});
    }
    layout.labels = std::move(kept);
    return layout;
}

QFont SliceView::labelFont(double dpr)
{
    QFont font;
    font.setPixelSize(std::max(1, static_cast<int>(std::lround(13.0 * dpr)))); // as the 3D view's captions
    return font;
}

void SliceView::paintLabels(QPainter& painter, const LabelLayout& layout, double dpr)
{
    // The 3D view's style (LabelStyle): light text, a dark halo, the selected one in the selection
    // colour; the layout is in device px, the painter in logical px.
    if (layout.labels.empty())
        return;
    const LabelStyle style;
    const auto colour = [](const glm::vec4& c) { return QColor::fromRgbF(c.r, c.g, c.b, c.a); };
    const double scale = 1.0 / dpr;
    const QColor halo = colour(style.halo);
    painter.save();
    for (const PlacedLabel& l : layout.labels) {
        const QColor ink = colour(l.selected ? style.selected : style.text);
        const QPointF anchor(l.anchorPx.x * scale, l.anchorPx.y * scale);
        const QPointF end(l.leaderEndPx.x * scale, l.leaderEndPx.y * scale);
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(halo, style.lineWidthPx + 2.0 * style.haloWidthPx, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(anchor, end);
        painter.setPen(QPen(ink, style.lineWidthPx, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(anchor, end);
        painter.setPen(Qt::NoPen);
        painter.setBrush(halo);
        painter.drawEllipse(anchor, style.dotRadiusPx + style.haloWidthPx, style.dotRadiusPx + style.haloWidthPx);
        painter.setBrush(ink);
        painter.drawEllipse(anchor, style.dotRadiusPx, style.dotRadiusPx);
    }
    QFont font = labelFont(1.0);
    painter.setFont(font);
    const QFontMetricsF metrics(font);
    for (const PlacedLabel& l : layout.labels) {
        // The text fills the box less its padding; the box was measured at this font size times dpr.
        const double padding = screenLabelSettings(1.0).boxPaddingPx;
        const QPointF baseline(l.boxPx.min.x * scale + padding, l.boxPx.min.y * scale + padding + metrics.ascent());
        outlinedText(painter, baseline, QString::fromStdString(l.caption),
                     colour(l.selected ? style.selected : style.text));
    }
    painter.restore();
}

} // namespace ves
