#include "OnionSkinPanel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QPainter>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>

namespace ib {

namespace {
QSlider *percentSlider(QWidget *parent)
{
    auto *s = new QSlider(Qt::Horizontal, parent);
    s->setRange(0, 100);
    s->setPageStep(10);
    return s;
}
} // namespace

OnionSkinPanel::OnionSkinPanel(QWidget *parent) : QWidget(parent)
{
    qRegisterMetaType<ib::OnionSkinOptions>();
    auto *grid = new QGridLayout(this);
    m_enabled = new QCheckBox(tr("Onion skin"), this);
    m_enabled->setToolTip(tr("Show the neighbouring drawings under the current one (O)"));
    grid->addWidget(m_enabled, 0, 0, 1, 3);

    m_showPrevious = new QCheckBox(tr("Previous"), this);
    m_previousCount = new QSpinBox(this);
    m_previousCount->setRange(1, 10);
    m_previousCount->setAccessibleName(tr("Number of previous drawings"));
    m_previousColor = new QToolButton(this);
    m_previousColor->setToolTip(tr("Tint of the previous drawings"));
    grid->addWidget(m_showPrevious, 1, 0);
    grid->addWidget(m_previousCount, 1, 1);
    grid->addWidget(m_previousColor, 1, 2);

    m_showNext = new QCheckBox(tr("Next"), this);
    m_nextCount = new QSpinBox(this);
    m_nextCount->setRange(1, 10);
    m_nextCount->setAccessibleName(tr("Number of next drawings"));
    m_nextColor = new QToolButton(this);
    m_nextColor->setToolTip(tr("Tint of the next drawings"));
    grid->addWidget(m_showNext, 2, 0);
    grid->addWidget(m_nextCount, 2, 1);
    grid->addWidget(m_nextColor, 2, 2);

    auto *form = new QFormLayout;
    m_maxOpacity = percentSlider(this);
    m_minOpacity = percentSlider(this);
    m_tintStrength = percentSlider(this);
    form->addRow(tr("Nearest opacity"), m_maxOpacity);
    form->addRow(tr("Farthest opacity"), m_minOpacity);
    form->addRow(tr("Tint strength"), m_tintStrength);
    grid->addLayout(form, 3, 0, 1, 3);
    m_whilePlaying = new QCheckBox(tr("Show while playing"), this);
    grid->addWidget(m_whilePlaying, 4, 0, 1, 3);
    grid->setRowStretch(5, 1);

    for (QCheckBox *b : {m_enabled, m_showPrevious, m_showNext, m_whilePlaying})
        connect(b, &QCheckBox::toggled, this, &OnionSkinPanel::readControls);
    for (QSpinBox *s : {m_previousCount, m_nextCount})
        connect(s, &QSpinBox::valueChanged, this, &OnionSkinPanel::readControls);
    for (QSlider *s : {m_maxOpacity, m_minOpacity, m_tintStrength})
        connect(s, &QSlider::valueChanged, this, &OnionSkinPanel::readControls);
    connect(m_previousColor, &QToolButton::clicked, this, [this] { pickColor(true); });
    connect(m_nextColor, &QToolButton::clicked, this, [this] { pickColor(false); });
    setOptions(m_options);
}

void OnionSkinPanel::setOptions(const OnionSkinOptions &options)
{
    m_updating = true;
    m_options = options;
    m_enabled->setChecked(options.enabled);
    m_showPrevious->setChecked(options.showPrevious);
    m_showNext->setChecked(options.showNext);
    m_previousCount->setValue(options.previousCount);
    m_nextCount->setValue(options.nextCount);
    m_maxOpacity->setValue(qRound(options.maxOpacity * 100));
    m_minOpacity->setValue(qRound(options.minOpacity * 100));
    m_tintStrength->setValue(qRound(options.tintStrength * 100));
    m_whilePlaying->setChecked(options.showWhilePlaying);
    updateColorButton(m_previousColor, options.previousTint);
    updateColorButton(m_nextColor, options.nextTint);
    for (QWidget *w : std::initializer_list<QWidget *>{m_showPrevious, m_showNext, m_previousCount, m_nextCount, m_previousColor,
                                                       m_nextColor, m_maxOpacity, m_minOpacity, m_tintStrength, m_whilePlaying})
        w->setEnabled(options.enabled);
    m_updating = false;
}

void OnionSkinPanel::readControls()
{
    if (m_updating)
        return;
    OnionSkinOptions o = m_options;
    o.enabled = m_enabled->isChecked();
    o.showPrevious = m_showPrevious->isChecked();
    o.showNext = m_showNext->isChecked();
    o.previousCount = m_previousCount->value();
    o.nextCount = m_nextCount->value();
    o.maxOpacity = m_maxOpacity->value() / 100.0;
    o.minOpacity = m_minOpacity->value() / 100.0;
    o.tintStrength = m_tintStrength->value() / 100.0;
    o.showWhilePlaying = m_whilePlaying->isChecked();
    if (o == m_options)
        return;
    setOptions(o);
    Q_EMIT optionsChanged(o);
}

void OnionSkinPanel::updateColorButton(QToolButton *button, const QColor &color)
{
    QPixmap swatch(18, 18);
    swatch.fill(color);
    QPainter p(&swatch);
    p.setPen(palette().color(QPalette::Shadow));
    p.drawRect(0, 0, 17, 17);
    button->setIcon(QIcon(swatch));
    button->setAccessibleName(button->toolTip());
}

void OnionSkinPanel::pickColor(bool previous)
{
    const QColor current = previous ? m_options.previousTint : m_options.nextTint;
    const QColor picked = QColorDialog::getColor(current, this, previous ? tr("Tint of the previous drawings") : tr("Tint of the next drawings"));
    if (!picked.isValid() || picked == current)
        return;
    OnionSkinOptions o = m_options;
    (previous ? o.previousTint : o.nextTint) = picked;
    setOptions(o);
    Q_EMIT optionsChanged(o);
}

} // namespace ib
