#include "TimesheetView.h"

#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>

#include <algorithm>

namespace ib {

TimesheetView::TimesheetView(QWidget *parent) : QAbstractScrollArea(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOn);
    const QFontMetrics fm(font());
    m_rowHeight = std::max(16, fm.height() + 2);
    m_headerHeight = m_rowHeight + 6;
    m_frameWidth = fm.horizontalAdvance(QStringLiteral("0000")) + 8;
    m_timeWidth = fm.horizontalAdvance(QStringLiteral("00+00")) + 10;
    m_columnWidth = std::max(48, fm.horizontalAdvance(QStringLiteral("000c ○")) + 8);
    viewport()->setMouseTracking(false);
    setAccessibleName(tr("Timesheet"));
}

QSize TimesheetView::sizeHint() const
{
    const int columns = std::max<int>(1, int(m_sheet.columns.size()));
    return {gutterWidth() + columns * m_columnWidth + verticalScrollBar()->sizeHint().width() + 4, 480};
}

void TimesheetView::setSheet(const Timesheet &sheet)
{
    m_sheet = sheet;
    m_current = std::clamp(m_current, 0, std::max(0, m_sheet.duration - 1));
    m_activeColumn = std::clamp(m_activeColumn, 0, std::max(0, int(m_sheet.columns.size()) - 1));
    updateScrollRange();
    updateGeometry();
    viewport()->update();
}

void TimesheetView::setAvailability(std::function<bool(const Cell &)> available)
{
    m_available = std::move(available);
    viewport()->update();
}

void TimesheetView::setGeneratedColor(const QColor &color)
{
    m_generatedColor = color;
    viewport()->update();
}

void TimesheetView::setCurrentFrame(int frame)
{
    frame = std::clamp(frame, 0, std::max(0, m_sheet.duration - 1));
    if (frame == m_current)
        return;
    m_current = frame;
    ensureFrameVisible(frame);
    viewport()->update();
}

void TimesheetView::setActiveColumn(int column)
{
    column = std::clamp(column, 0, std::max(0, int(m_sheet.columns.size()) - 1));
    if (column == m_activeColumn)
        return;
    m_activeColumn = column;
    viewport()->update();
}

void TimesheetView::ensureFrameVisible(int frame)
{
    const int top = frame * m_rowHeight;
    const int visible = viewport()->height() - m_headerHeight;
    QScrollBar *bar = verticalScrollBar();
    if (top < bar->value())
        bar->setValue(top);
    else if (top + m_rowHeight > bar->value() + visible)
        bar->setValue(top + m_rowHeight - visible);
}

void TimesheetView::updateScrollRange()
{
    const int contentHeight = m_sheet.duration * m_rowHeight;
    const int visible = std::max(0, viewport()->height() - m_headerHeight);
    verticalScrollBar()->setRange(0, std::max(0, contentHeight - visible));
    verticalScrollBar()->setPageStep(visible);
    verticalScrollBar()->setSingleStep(m_rowHeight);
    const int contentWidth = gutterWidth() + int(m_sheet.columns.size()) * m_columnWidth;
    horizontalScrollBar()->setRange(0, std::max(0, contentWidth - viewport()->width()));
    horizontalScrollBar()->setPageStep(viewport()->width());
}

void TimesheetView::resizeEvent(QResizeEvent *event)
{
    QAbstractScrollArea::resizeEvent(event);
    updateScrollRange();
}

void TimesheetView::scrollContentsBy(int, int) { viewport()->update(); }

QRect TimesheetView::cellRect(int column, int frame) const
{
    const int x = column < 0 ? 0 : gutterWidth() + column * m_columnWidth - horizontalScrollBar()->value();
    const int y = m_headerHeight + frame * m_rowHeight - verticalScrollBar()->value();
    return QRect(x, y, column < 0 ? gutterWidth() : m_columnWidth, m_rowHeight);
}

int TimesheetView::frameAt(int y) const
{
    if (y < m_headerHeight)
        return -1;
    const int frame = (y - m_headerHeight + verticalScrollBar()->value()) / m_rowHeight;
    return frame < m_sheet.duration ? frame : -1;
}

int TimesheetView::columnAt(int x) const
{
    const int cx = x + horizontalScrollBar()->value() - gutterWidth();
    if (cx < 0)
        return -1;
    const int c = cx / m_columnWidth;
    return c < int(m_sheet.columns.size()) ? c : -1;
}

void TimesheetView::paintCell(QPainter &p, const Column &column, int frame, const QRect &r)
{
    const Cell &cell = column.at(frame);
    const bool generated = cell.isGenerated();
    if (generated) {
        QColor fill = m_generatedColor;
        fill.setAlpha(56);
        p.fillRect(r, fill);
        if (m_available && !m_available(cell)) {
            QColor hatch = m_generatedColor;
            hatch.setAlpha(140);
            p.fillRect(r, QBrush(hatch, Qt::BDiagPattern));
        }
    }
    const QColor ink = generated ? m_generatedColor.darker(130) : palette().color(QPalette::Text);
    p.setPen(ink);
    const int markSpace = m_rowHeight - 4;
    const QRect textRect = r.adjusted(2, 0, -markSpace - 2, 0);
    if (column.changesAt(frame) || (frame == 0 && cell.isEmpty())) {
        QFont f = p.font();
        f.setBold(!generated);
        p.setFont(f);
        p.drawText(textRect, Qt::AlignCenter, cell.isEmpty() ? QStringLiteral("×") : QString::fromStdString(cell.drawing));
        f.setBold(false);
        p.setFont(f);
    } else if (column.isHeld(frame)) {
        const int x = textRect.center().x();
        p.setPen(QPen(ink, generated ? 1.5 : 1.2));
        p.drawLine(x, r.top(), x, r.bottom() + 1);
    }
    if (cell.mark != CellMark::None) {
        const QRect mark(r.right() - markSpace, r.top() + 2, markSpace - 4, markSpace - 4);
        p.setRenderHint(QPainter::Antialiasing, true);
        p.setPen(QPen(palette().color(QPalette::Text), 1.2));
        p.setBrush(cell.mark == CellMark::Tick2 ? QBrush(palette().color(QPalette::Text)) : Qt::NoBrush);
        p.drawEllipse(mark);
        p.setBrush(Qt::NoBrush);
        p.setRenderHint(QPainter::Antialiasing, false);
    }
}

void TimesheetView::paintEvent(QPaintEvent *)
{
    QPainter p(viewport());
    const QPalette pal = palette();
    const QColor paper = pal.color(QPalette::Base);
    const QColor grid = pal.color(QPalette::Mid);
    const QColor text = pal.color(QPalette::Text);
    p.fillRect(viewport()->rect(), paper);

    const int scrollY = verticalScrollBar()->value();
    const int scrollX = horizontalScrollBar()->value();
    const int firstFrame = std::max(0, scrollY / m_rowHeight);
    const int lastFrame = std::min(m_sheet.duration - 1, (scrollY + viewport()->height()) / m_rowHeight + 1);
    const int columns = int(m_sheet.columns.size());
    const int right = gutterWidth() + columns * m_columnWidth - scrollX;

    p.setClipRect(QRect(0, m_headerHeight, viewport()->width(), viewport()->height() - m_headerHeight));
    for (int f = firstFrame; f <= lastFrame; ++f) {
        const QRect row(0, m_headerHeight + f * m_rowHeight - scrollY, right, m_rowHeight);
        if (f == m_current) {
            QColor hl = pal.color(QPalette::Highlight);
            hl.setAlpha(90);
            p.fillRect(row, hl);
        }
        // Gutter: paper row number and seconds+frames every 6 frames.
        QFont small = font();
        small.setPointSizeF(std::max(6.0, font().pointSizeF() * 0.85));
        p.setFont(small);
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(QRect(row.left() - scrollX + 2, row.top(), m_frameWidth - 6, m_rowHeight), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(sheetRowNumber(f)));
        const bool second = endsSecond(f, m_sheet.fps);
        if (second || (f + 1) % 6 == 0) {
            QFont label = font();
            label.setBold(second);
            p.setFont(label);
            p.setPen(text);
            p.drawText(QRect(row.left() - scrollX + m_frameWidth, row.top(), m_timeWidth - 4, m_rowHeight),
                       Qt::AlignRight | Qt::AlignVCenter, QString::fromStdString(frameLabel(f, m_sheet.fps)));
        }
        p.setFont(font());
        for (int c = 0; c < columns; ++c)
            paintCell(p, m_sheet.columns[size_t(c)], f, cellRect(c, f));
        // Lines: light between rows, heavy under the last frame of a second.
        if (second) {
            p.setPen(QPen(text, 2));
            p.drawLine(row.left(), row.bottom(), row.right(), row.bottom());
        } else {
            p.setPen(QPen((f + 1) % 6 == 0 ? grid.darker(115) : grid.lighter(115), 1));
            p.drawLine(row.left(), row.bottom(), row.right(), row.bottom());
        }
    }
    // Vertical lines between columns.
    const int contentBottom = std::min(viewport()->height(), m_headerHeight + m_sheet.duration * m_rowHeight - scrollY);
    p.setPen(QPen(grid, 1));
    for (int c = 0; c <= columns; ++c) {
        const int x = gutterWidth() + c * m_columnWidth - scrollX;
        p.drawLine(x, m_headerHeight, x, contentBottom);
    }
    p.drawLine(m_frameWidth - scrollX, m_headerHeight, m_frameWidth - scrollX, contentBottom);

    // Header: column names, the active column marked.
    p.setClipping(false);
    p.fillRect(QRect(0, 0, viewport()->width(), m_headerHeight), pal.color(QPalette::Button));
    p.setPen(pal.color(QPalette::ButtonText));
    p.drawText(QRect(-scrollX, 0, gutterWidth() - 4, m_headerHeight), Qt::AlignRight | Qt::AlignVCenter, tr("s+f"));
    for (int c = 0; c < columns; ++c) {
        const QRect h(gutterWidth() + c * m_columnWidth - scrollX, 0, m_columnWidth, m_headerHeight);
        if (c == m_activeColumn) {
            QColor hl = pal.color(QPalette::Highlight);
            hl.setAlpha(120);
            p.fillRect(h, hl);
        }
        QFont bold = font();
        bold.setBold(true);
        p.setFont(bold);
        p.setPen(pal.color(QPalette::ButtonText));
        p.drawText(h, Qt::AlignCenter, QString::fromStdString(m_sheet.columns[size_t(c)].name));
        p.setFont(font());
        p.setPen(grid);
        p.drawLine(h.right(), 0, h.right(), m_headerHeight);
    }
    p.setPen(QPen(text, 1));
    p.drawLine(0, m_headerHeight - 1, viewport()->width(), m_headerHeight - 1);
    if (m_sheet.duration == 0) {
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(viewport()->rect().adjusted(8, m_headerHeight, -8, 0), Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
                   tr("No timing yet"));
    }
}

void TimesheetView::mousePressEvent(QMouseEvent *event)
{
    // The right button picks the cell too, so that its context menu acts
    // on the cell under the pointer.
    if (event->button() != Qt::LeftButton && event->button() != Qt::RightButton)
        return QAbstractScrollArea::mousePressEvent(event);
    const QPoint pos = event->position().toPoint();
    const int frame = frameAt(pos.y());
    if (frame < 0)
        return;
    m_dragging = event->button() == Qt::LeftButton;
    const int column = columnAt(pos.x());
    if (column >= 0 && column != m_activeColumn) {
        setActiveColumn(column);
        Q_EMIT columnActivated(column);
    }
    Q_EMIT frameRequested(frame);
}

void TimesheetView::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_dragging)
        return QAbstractScrollArea::mouseMoveEvent(event);
    const int y = std::clamp(int(event->position().y()), m_headerHeight, viewport()->height() - 1);
    // Dragging past the edges scrolls the sheet.
    if (event->position().y() < m_headerHeight)
        verticalScrollBar()->setValue(verticalScrollBar()->value() - m_rowHeight);
    else if (event->position().y() >= viewport()->height())
        verticalScrollBar()->setValue(verticalScrollBar()->value() + m_rowHeight);
    const int frame = frameAt(y);
    if (frame >= 0)
        Q_EMIT frameRequested(frame);
}

void TimesheetView::mouseReleaseEvent(QMouseEvent *event)
{
    m_dragging = false;
    QAbstractScrollArea::mouseReleaseEvent(event);
}

} // namespace ib
