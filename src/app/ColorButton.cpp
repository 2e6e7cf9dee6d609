#include "app/ColorButton.hpp"

#include <algorithm>

#include <QColorDialog>
#include <QPainter>
#include <QPixmap>

namespace ves {

ColorButton::ColorButton(QWidget* parent) : QPushButton(parent)
{
    connect(this, &QPushButton::clicked, this, &ColorButton::chooseColor);
    updateSwatch();
}

void ColorButton::setColor(const QColor& color)
{
    QColor opaque = color.toRgb();
    opaque.setAlphaF(1.0f);
    if (opaque == m_color)
        return;
    m_color = opaque;
    updateSwatch();
    emit colorChanged(m_color);
}

QColor ColorButton::toQColor(const glm::vec3& rgb)
{
    return QColor::fromRgbF(std::clamp(rgb.r, 0.0f, 1.0f), std::clamp(rgb.g, 0.0f, 1.0f),
                            std::clamp(rgb.b, 0.0f, 1.0f));
}

glm::vec3 ColorButton::toRgb(const QColor& color)
{
    const QColor c = color.toRgb();
    return {c.redF(), c.greenF(), c.blueF()};
}

void ColorButton::chooseColor()
{
    const QColor chosen = QColorDialog::getColor(m_color, this, m_dialogTitle);
    if (chosen.isValid())
        setColor(chosen);
}

void ColorButton::updateSwatch()
{
    const int h = fontMetrics().height();
    QPixmap swatch(2 * h, h);
    swatch.fill(m_color);
    QPainter painter(&swatch);
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawRect(0, 0, swatch.width() - 1, swatch.height() - 1);
    painter.end();
    setIcon(QIcon(swatch));
    setIconSize(swatch.size());
    setText(m_color.name(QColor::HexRgb));
}

} // namespace ves
