#include "Viewer.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace ib {

namespace {
constexpr double kMinZoom = 0.02;
constexpr double kMaxZoom = 32.0;
constexpr double kZoomStep = 1.25;

QBrush checkerBrush()
{
    static const QBrush brush = [] {
        QImage tile(16, 16, QImage::Format_RGB32);
        QPainter p(&tile);
        p.fillRect(0, 0, 16, 16, QColor(204, 204, 204));
        p.fillRect(0, 0, 8, 8, QColor(255, 255, 255));
        p.fillRect(8, 8, 8, 8, QColor(255, 255, 255));
        return QBrush(tile);
    }();
    return brush;
}
} // namespace

Viewer::Viewer(QWidget *parent) : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(160, 120);
    setAccessibleName(tr("Drawing viewer"));
}

void Viewer::setImage(const QImage &image, QSize fullSize)
{
    if (!fullSize.isValid())
        fullSize = image.size();
    const bool sizeChanged = fullSize != m_fullSize;
    m_image = image;
    m_fullSize = fullSize;
    if (sizeChanged && m_fit)
        zoomToFit();
    update();
}

void Viewer::setCaption(const QString &caption)
{
    if (caption == m_caption)
        return;
    m_caption = caption;
    update();
}

void Viewer::setBackground(Background background, const QColor &paper)
{
    m_background = background;
    m_paper = paper;
    update();
}

double Viewer::fitZoom() const
{
    if (m_fullSize.isEmpty())
        return 1.0;
    const double margin = 16;
    const double zx = (width() - 2 * margin) / double(m_fullSize.width());
    const double zy = (height() - 2 * margin) / double(m_fullSize.height());
    return std::clamp(std::min(zx, zy), kMinZoom, kMaxZoom);
}

QRectF Viewer::imageRect() const
{
    const QSizeF size(m_fullSize.width() * m_zoom, m_fullSize.height() * m_zoom);
    const QPointF centre = QPointF(width() / 2.0, height() / 2.0) + m_pan;
    return QRectF(centre - QPointF(size.width() / 2, size.height() / 2), size);
}

void Viewer::zoomToFit()
{
    m_fit = true;
    m_zoom = fitZoom();
    m_pan = {};
    update();
    Q_EMIT zoomChanged(m_zoom);
}

void Viewer::zoomToActualSize() { setZoom(1.0); }
void Viewer::zoomIn() { setZoom(m_zoom * kZoomStep); }
void Viewer::zoomOut() { setZoom(m_zoom / kZoomStep); }
void Viewer::setZoom(double zoom) { setZoom(zoom, QPointF(width() / 2.0, height() / 2.0)); }

void Viewer::setZoom(double zoom, QPointF anchor)
{
    zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
    // Keep the image point under the anchor where it is.
    const QPointF centre = QPointF(width() / 2.0, height() / 2.0) + m_pan;
    const QPointF imagePoint = (anchor - centre) / m_zoom;
    m_zoom = zoom;
    m_fit = false;
    m_pan = anchor - imagePoint * m_zoom - QPointF(width() / 2.0, height() / 2.0);
    clampPan();
    update();
    Q_EMIT zoomChanged(m_zoom);
}

void Viewer::panBy(QPointF delta)
{
    m_pan += delta;
    m_fit = false;
    clampPan();
    update();
}

void Viewer::clampPan()
{
    // Keep at least a corner of the drawing on screen.
    const double maxX = (m_fullSize.width() * m_zoom + width()) / 2.0 - 32;
    const double maxY = (m_fullSize.height() * m_zoom + height()) / 2.0 - 32;
    m_pan.setX(std::clamp(m_pan.x(), -std::max(0.0, maxX), std::max(0.0, maxX)));
    m_pan.setY(std::clamp(m_pan.y(), -std::max(0.0, maxY), std::max(0.0, maxY)));
}

void Viewer::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Dark));
    if (m_image.isNull() || m_fullSize.isEmpty()) {
        p.setPen(palette().color(QPalette::BrightText));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("Open a cut: File > Open Cut, drop a folder here, or File > Open Sample Cut"));
        return;
    }
    const QRectF target = imageRect();
    if (m_background == Background::Checkerboard)
        p.fillRect(target, checkerBrush());
    else
        p.fillRect(target, m_paper);
    const QPoint topLeft(qRound(target.left()), qRound(target.top()));
    if (m_image.size() == QSize(qRound(m_fullSize.width() * m_zoom), qRound(m_fullSize.height() * m_zoom)) && m_zoom < 1.0) {
        // Made for this zoom (area-averaged): a plain copy.
        p.drawImage(topLeft, m_image);
    } else {
        // Below 100 % smooth filtering keeps thin lines visible; above it
        // show the pixels as they are.
        p.setRenderHint(QPainter::SmoothPixmapTransform, m_zoom < 1.0);
        p.drawImage(target, m_image);
    }
    if (!m_caption.isEmpty()) {
        const QRect box = p.fontMetrics().boundingRect(m_caption).adjusted(-6, -3, 6, 3).translated(12, 12 + p.fontMetrics().ascent());
        p.fillRect(box, QColor(0, 0, 0, 150));
        p.setPen(Qt::white);
        p.drawText(box, Qt::AlignCenter, m_caption);
    }
}

void Viewer::resizeEvent(QResizeEvent *)
{
    if (m_fit) {
        const double z = fitZoom();
        if (z != m_zoom) {
            m_zoom = z;
            Q_EMIT zoomChanged(m_zoom);
        }
    }
    clampPan();
}

void Viewer::wheelEvent(QWheelEvent *event)
{
    const QPoint angle = event->angleDelta();
    if (event->modifiers() & Qt::ShiftModifier) {
        panBy(QPointF(angle.y() / 2.0, 0));
    } else if (event->modifiers() & Qt::AltModifier) {
        panBy(QPointF(0, angle.y() / 2.0));
    } else if (angle.y() != 0) {
        const double factor = std::pow(kZoomStep, angle.y() / 120.0);
        setZoom(m_zoom * factor, event->position());
    }
    event->accept();
}

void Viewer::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
        m_dragging = true;
        m_dragStart = event->position();
        m_panAtDragStart = m_pan;
        setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QWidget::mousePressEvent(event);
}

void Viewer::mouseMoveEvent(QMouseEvent *event)
{
    if (m_dragging) {
        m_pan = m_panAtDragStart + (event->position() - m_dragStart);
        m_fit = false;
        clampPan();
        update();
        event->accept();
        return;
    }
    QWidget::mouseMoveEvent(event);
}

void Viewer::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_dragging) {
        m_dragging = false;
        unsetCursor();
        event->accept();
        return;
    }
    QWidget::mouseReleaseEvent(event);
}

void Viewer::mouseDoubleClickEvent(QMouseEvent *event)
{
    // Double click toggles between fit and 100 % at the clicked point.
    if (m_fit)
        setZoom(1.0, event->position());
    else
        zoomToFit();
    event->accept();
}

void Viewer::keyPressEvent(QKeyEvent *event)
{
    const double step = 64;
    if (event->modifiers() & Qt::ShiftModifier) {
        switch (event->key()) {
        case Qt::Key_Left: panBy({step, 0}); return;
        case Qt::Key_Right: panBy({-step, 0}); return;
        case Qt::Key_Up: panBy({0, step}); return;
        case Qt::Key_Down: panBy({0, -step}); return;
        default: break;
        }
    }
    QWidget::keyPressEvent(event);
}

} // namespace ib
