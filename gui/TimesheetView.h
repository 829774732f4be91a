#pragma once
// The timesheet dock's sheet: one row per frame (24 fps), a heavy line
// below the last frame of every second, seconds+frames labels, a column per
// cel with the drawing number where it changes and a hold line below it,
// ○/● marks, × for an empty cel, generated inbetweens in their own colour
// (hatched while not generated yet), and the current frame highlighted.
// Click or drag on the sheet to scrub; a right-click picks the cell and
// opens the actions added to the view. GUI thread only.

#include "timing/Timesheet.h"

#include <QAbstractScrollArea>
#include <QColor>

#include <functional>

namespace ib {

class TimesheetView : public QAbstractScrollArea {
    Q_OBJECT
public:
    explicit TimesheetView(QWidget *parent = nullptr);

    void setSheet(const Timesheet &sheet);
    const Timesheet &sheet() const { return m_sheet; }
    // Whether a generated cell's image exists yet (hatched when not).
    void setAvailability(std::function<bool(const Cell &)> available);
    void setGeneratedColor(const QColor &color);
    QColor generatedColor() const { return m_generatedColor; }

    int currentFrame() const { return m_current; }
    int activeColumn() const { return m_activeColumn; }

    // Geometry, in viewport coordinates (tests click cells with these).
    QRect cellRect(int column, int frame) const;
    int frameAt(int y) const;    // −1 outside the rows
    int columnAt(int x) const;   // −1 for the label gutter
    int rowHeight() const { return m_rowHeight; }
    QSize sizeHint() const override;

public Q_SLOTS:
    void setCurrentFrame(int frame);
    void setActiveColumn(int column);
    void ensureFrameVisible(int frame);

Q_SIGNALS:
    // The user clicked or dragged to a frame (and column, −1 for the gutter).
    void frameRequested(int frame);
    void columnActivated(int column);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void scrollContentsBy(int dx, int dy) override;

private:
    void updateScrollRange();
    int gutterWidth() const { return m_frameWidth + m_timeWidth; }
    void paintCell(QPainter &p, const Column &column, int frame, const QRect &r);

    Timesheet m_sheet;
    std::function<bool(const Cell &)> m_available;
    QColor m_generatedColor = QColor(230, 120, 0);
    int m_current = 0;
    int m_activeColumn = 0;
    int m_rowHeight = 18;
    int m_headerHeight = 24;
    int m_frameWidth = 34;
    int m_timeWidth = 40;
    int m_columnWidth = 52;
    bool m_dragging = false;
};

} // namespace ib
