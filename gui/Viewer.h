#pragma once
// The drawing viewer: one image on a checkerboard or on paper, fit to the
// window or at a zoom, panned by dragging, the wheel or Shift+arrow keys.
// GUI thread only.

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QWidget>

namespace ib {

class Viewer : public QWidget {
    Q_OBJECT
public:
    enum class Background { Checkerboard, Paper };

    explicit Viewer(QWidget *parent = nullptr);

    // The image to show (kept by value; QImage is implicitly shared).
    // `fullSize` is the drawing's size when `image` is a copy made smaller
    // for the current zoom (see FrameRequest::scale); geometry follows it.
    void setImage(const QImage &image, QSize fullSize = {});
    QImage image() const { return m_image; }
    QSize imageSize() const { return m_fullSize; }
    // The scale an image should be made at for the current zoom (≤ 1).
    double displayScale() const { return m_zoom < 1.0 ? m_zoom : 1.0; }
    void setCaption(const QString &caption);
    QString caption() const { return m_caption; }

    void setBackground(Background background, const QColor &paper);
    Background background() const { return m_background; }
    QColor paperColor() const { return m_paper; }

    double zoom() const { return m_zoom; }
    bool fitting() const { return m_fit; }
    QPointF panOffset() const { return m_pan; }
    // The image's rectangle in widget coordinates.
    QRectF imageRect() const;

    QSize sizeHint() const override { return {800, 600}; }

public Q_SLOTS:
    void zoomToFit();
    void zoomToActualSize();
    void zoomIn();
    void zoomOut();
    // Zooms keeping the image point under `anchor` (widget coordinates) still.
    void setZoom(double zoom, QPointF anchor);
    void setZoom(double zoom);
    void panBy(QPointF delta);

Q_SIGNALS:
    void zoomChanged(double zoom);

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    double fitZoom() const;
    void clampPan();

    QImage m_image;
    QSize m_fullSize;
    QString m_caption;
    Background m_background = Background::Paper;
    QColor m_paper = Qt::white;
    double m_zoom = 1.0;
    bool m_fit = true;
    QPointF m_pan; // offset of the image centre from the widget centre
    bool m_dragging = false;
    QPointF m_dragStart;
    QPointF m_panAtDragStart;
};

} // namespace ib
