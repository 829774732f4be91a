#pragma once
// The status bar's message line: as much of the last message as the bar
// has room for, cut in the middle ("Generated ×4: 97 frames in /home/…/cut
// 12/result") so that both what happened and where it went stay in view,
// with the whole message as its tooltip. QStatusBar's own message is cut
// off at the right, at the permanent frame counter, and shows no more.
// GUI thread only.

#include <QLabel>
#include <QTimer>

namespace ib {

class StatusLine : public QLabel {
    Q_OBJECT
public:
    explicit StatusLine(QWidget *parent = nullptr);

    // Shows `text`; clears it after `timeoutMs` milliseconds unless another
    // message came first (0: until the next one).
    void showText(const QString &text, int timeoutMs = 0);
    QString fullText() const { return m_text; }

    QSize minimumSizeHint() const override;

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void elide();

    QString m_text;
    QTimer m_clearTimer;
};

} // namespace ib
