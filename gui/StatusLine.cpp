#include "StatusLine.h"

#include <QFontMetrics>
#include <QResizeEvent>

namespace ib {

StatusLine::StatusLine(QWidget *parent) : QLabel(parent)
{
    // Takes what the bar can spare and never widens the window.
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    setTextFormat(Qt::PlainText);
    m_clearTimer.setSingleShot(true);
    connect(&m_clearTimer, &QTimer::timeout, this, [this] { showText(QString()); });
}

void StatusLine::showText(const QString &text, int timeoutMs)
{
    m_text = text;
    setToolTip(text);
    elide();
    if (timeoutMs > 0)
        m_clearTimer.start(timeoutMs);
    else
        m_clearTimer.stop();
}

QSize StatusLine::minimumSizeHint() const
{
    return QSize(0, QLabel::minimumSizeHint().height());
}

void StatusLine::resizeEvent(QResizeEvent *event)
{
    QLabel::resizeEvent(event);
    elide();
}

void StatusLine::elide()
{
    const int room = contentsRect().width();
    setText(room > 0 ? fontMetrics().elidedText(m_text, Qt::ElideMiddle, room) : m_text);
}

} // namespace ib
