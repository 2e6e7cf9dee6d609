#pragma once
#include <QColor>
#include <QPushButton>

#include <glm/vec3.hpp>

namespace ves {

// A push button showing a colour swatch and its hex code; clicking it opens a QColorDialog.
// Colours are the scene's RGB values in 0..1 as they are written to the framebuffer (the
// renderer applies no transfer curve), so the swatch shows them unchanged.
class ColorButton : public QPushButton {
    Q_OBJECT
public:
    explicit ColorButton(QWidget* parent = nullptr);

    QColor color() const { return m_color; }
    // Shows `color` (made opaque); emits colorChanged when it differs from the current one.
    void setColor(const QColor& color);
    // Title of the colour dialog.
    void setDialogTitle(const QString& title) { m_dialogTitle = title; }

    static QColor toQColor(const glm::vec3& rgb);
    static glm::vec3 toRgb(const QColor& color);

public slots:
    // Opens the modal colour dialog and applies its choice (nothing when cancelled).
    void chooseColor();

signals:
    void colorChanged(const QColor& color);

private:
    void updateSwatch();

    QColor m_color{Qt::black};
    QString m_dialogTitle;
};

} // namespace ves
