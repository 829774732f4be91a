#pragma once
// The onion skin's controls: on/off, previous and next counts and
// toggles, their tints, opacity of the nearest and farthest drawing and
// tint strength. Edits an OnionSkinOptions value. GUI thread only.

#include "OnionSkin.h"

#include <QWidget>

class QCheckBox;
class QSpinBox;
class QSlider;
class QToolButton;

namespace ib {

class OnionSkinPanel : public QWidget {
    Q_OBJECT
public:
    explicit OnionSkinPanel(QWidget *parent = nullptr);

    OnionSkinOptions options() const { return m_options; }
    void setOptions(const OnionSkinOptions &options);

Q_SIGNALS:
    void optionsChanged(const ib::OnionSkinOptions &options);

private:
    void readControls();
    void updateColorButton(QToolButton *button, const QColor &color);
    void pickColor(bool previous);

    OnionSkinOptions m_options;
    bool m_updating = false;
    QCheckBox *m_enabled = nullptr;
    QCheckBox *m_showPrevious = nullptr;
    QCheckBox *m_showNext = nullptr;
    QSpinBox *m_previousCount = nullptr;
    QSpinBox *m_nextCount = nullptr;
    QToolButton *m_previousColor = nullptr;
    QToolButton *m_nextColor = nullptr;
    QSlider *m_maxOpacity = nullptr;
    QSlider *m_minOpacity = nullptr;
    QSlider *m_tintStrength = nullptr;
    QCheckBox *m_whilePlaying = nullptr;
};

} // namespace ib
