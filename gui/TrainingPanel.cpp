#include "TrainingPanel.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ib {

namespace {
constexpr int kMaxPlotPoints = 2000;

QString clockText(double seconds)
{
    if (seconds < 0)
        return QStringLiteral("–");
    const qint64 s = qint64(std::llround(seconds));
    if (s >= 3600)
        return QStringLiteral("%1:%2:%3").arg(s / 3600).arg((s / 60) % 60, 2, 10, QLatin1Char('0')).arg(s % 60, 2, 10, QLatin1Char('0'));
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

// Halves a series by dropping every other point, keeping the last.
void decimate(QLineSeries *series)
{
    const QList<QPointF> points = series->points();
    QList<QPointF> kept;
    kept.reserve(points.size() / 2 + 1);
    for (int i = 0; i < points.size(); i += 2)
        kept << points[i];
    if (!points.isEmpty() && kept.last() != points.last())
        kept << points.last();
    series->replace(kept);
}
} // namespace

LossAxisSpan lossAxisSpan(double minLoss, double maxLoss)
{
    LossAxisSpan span;
    if (!(minLoss > 0) || !std::isfinite(minLoss) || !std::isfinite(maxLoss))
        return span;
    const int low = int(std::floor(std::log10(minLoss)));
    // × 1.0001: a loss of exactly 10^k gets the decade above it, not the
    // plot's top edge.
    const int high = std::max(low + 1, int(std::ceil(std::log10(maxLoss * 1.0001))));
    // The smallest step whose ticks, the ends moved out to its multiples,
    // number at most kLossAxisLabels.
    for (span.step = 1;; ++span.step) {
        span.lowDecade = span.step * int(std::floor(double(low) / span.step));
        span.highDecade = span.step * int(std::ceil(double(high) / span.step));
        if ((span.highDecade - span.lowDecade) / span.step + 1 <= kLossAxisLabels)
            return span;
    }
}

TrainingPanel::TrainingPanel(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    m_preset = new QComboBox(this);
    for (const QString &p : TrainingWorker::presets())
        m_preset->addItem(p, p);
    m_presetInfo = new QLabel(this);
    m_presetInfo->setWordWrap(true);
    m_presetInfo->setForegroundRole(QPalette::PlaceholderText);
    // Below the form, not in it: QFormLayout squeezed the wrapped text to
    // two lines in a short dock, a box layout gives it its height for the
    // dock's width. It keeps that height; the plot and the preview give way.
    m_presetInfo->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
    m_device = new QComboBox(this);
    for (const QString &d : TrainingWorker::availableDevices()) {
        const QString label = d == QLatin1String("auto") ? tr("Automatic") : d == QLatin1String("cpu") ? tr("CPU") : tr("GPU (CUDA)");
        m_device->addItem(label, d);
    }
    m_device->setToolTip(tr("Where the network runs. On the CPU, training uses all cores but one, so the window stays responsive."));
    m_budget = new QSpinBox(this);
    m_budget->setRange(0, 100000);
    m_budget->setSuffix(tr(" min"));
    m_budget->setSpecialValueText(tr("until stopped"));
    m_budget->setValue(10);
    m_budget->setToolTip(tr("Wall-clock time for this run; the model is saved when it ends"));
    m_iterations = new QSpinBox(this);
    m_iterations->setRange(0, 100000000);
    m_iterations->setSingleStep(100);
    m_iterations->setSpecialValueText(tr("no target"));
    m_iterations->setToolTip(tr("Stop when the model has been trained this many iterations in total"));
    form->addRow(tr("Preset"), m_preset);
    layout->addLayout(form);
    layout->addWidget(m_presetInfo);
    form = new QFormLayout;
    form->addRow(tr("Device"), m_device);
    form->addRow(tr("Time budget"), m_budget);
    form->addRow(tr("Iterations"), m_iterations);
    // Item data: empty for the default start, "random", or the model path;
    // the last item opens a file dialog.
    m_startFrom = new QComboBox(this);
    m_startFrom->addItem(tr("Default"), QString());
    m_startFrom->setItemData(0, tr("Random weights; a line-art cut too short to check a correction learned from it "
                                   "starts from the line-art model shipped with the app, checked on the cut"),
                             Qt::ToolTipRole);
    m_startFrom->addItem(tr("Random weights"), QStringLiteral("random"));
    m_startFrom->addItem(tr("Another cut's model…"), QStringLiteral("?"));
    m_startFrom->setToolTip(tr("A new model can start from the model of another cut with the same preset, "
                               "the previous cut of the same character for example, instead of random weights"));
    connect(m_startFrom, &QComboBox::activated, this, [this](int index) {
        if (m_startFrom->itemData(index).toString() == QLatin1String("?"))
            chooseStartFromModel();
    });
    form->addRow(tr("Start from"), m_startFrom);
    layout->addLayout(form);
    // The two forms' fields start at the same x.
    int labelWidth = 0;
    const QList<QLabel *> rowLabels = findChildren<QLabel *>(QString(), Qt::FindDirectChildrenOnly);
    for (QLabel *label : rowLabels)
        if (label != m_presetInfo)
            labelWidth = std::max(labelWidth, label->sizeHint().width());
    for (QLabel *label : rowLabels)
        if (label != m_presetInfo)
            label->setMinimumWidth(labelWidth);

    auto *buttons = new QHBoxLayout;
    m_start = new QPushButton(tr("Start"), this);
    m_pause = new QPushButton(tr("Pause"), this);
    m_resume = new QPushButton(tr("Resume"), this);
    m_stop = new QPushButton(tr("Stop"), this);
    m_start->setToolTip(tr("Train the network on this cut's drawings"));
    m_stop->setToolTip(tr("Stop training; the model is saved and can be continued later"));
    for (QPushButton *b : {m_start, m_pause, m_resume, m_stop})
        buttons->addWidget(b);
    layout->addLayout(buttons);
    connect(m_start, &QPushButton::clicked, this, &TrainingPanel::startRequested);
    connect(m_pause, &QPushButton::clicked, this, &TrainingPanel::pauseRequested);
    connect(m_resume, &QPushButton::clicked, this, &TrainingPanel::resumeRequested);
    connect(m_stop, &QPushButton::clicked, this, &TrainingPanel::stopRequested);

    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setValue(0);
    m_progress->setTextVisible(true);
    m_progress->setFormat(tr("Not started"));
    layout->addWidget(m_progress);
    m_figures = new QLabel(this);
    m_figures->setObjectName(QStringLiteral("figures"));
    m_figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_figures);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_status);

    // Loss plot: raw loss faint, smoothed loss strong, log scale.
    // No legend: it took a third of the dock's plot height, and Qt Charts
    // replaces axis labels that lack vertical room by "…". The tooltip says
    // which line is which.
    auto *chart = new QChart;
    chart->legend()->setVisible(false);
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->setBackgroundRoundness(0);
    m_loss = new QLineSeries(chart);
    m_loss->setName(tr("loss"));
    m_smoothed = new QLineSeries(chart);
    m_smoothed->setName(tr("smoothed"));
    QPen faint(QColor(120, 150, 200));
    faint.setWidthF(1.0);
    m_loss->setPen(faint);
    QPen strong(QColor(20, 60, 160));
    strong.setWidthF(2.0);
    m_smoothed->setPen(strong);
    chart->addSeries(m_loss);
    chart->addSeries(m_smoothed);
    m_xAxis = new QValueAxis(chart);
    m_xAxis->setTitleText(tr("iteration"));
    m_xAxis->setLabelFormat(QStringLiteral("%d"));
    m_xAxis->setRange(0, 100);
    m_yAxis = new QLogValueAxis(chart);
    m_yAxis->setTitleText(tr("loss"));
    m_yAxis->setLabelFormat(QStringLiteral("%.3g"));
    setLossAxis(LossAxisSpan{});
    chart->addAxis(m_xAxis, Qt::AlignBottom);
    chart->addAxis(m_yAxis, Qt::AlignLeft);
    for (QLineSeries *s : {m_loss, m_smoothed}) {
        s->attachAxis(m_xAxis);
        s->attachAxis(m_yAxis);
    }
    QFont axisFont = chart->font();
    axisFont.setPointSizeF(axisFont.pointSizeF() * 0.85);
    for (QAbstractAxis *axis : {static_cast<QAbstractAxis *>(m_xAxis), static_cast<QAbstractAxis *>(m_yAxis)}) {
        axis->setLabelsFont(axisFont);
        axis->setTitleFont(axisFont);
    }
    m_chartView = new QChartView(chart, this);
    m_chartView->setToolTip(tr("Training loss per iteration (faint) and its moving average (strong), log scale"));
    m_chartView->setRenderHint(QPainter::Antialiasing);
    m_chartView->setMinimumHeight(170);
    layout->addWidget(m_chartView, 2);

    m_previewCaption = new QLabel(tr("Prediction (drawings 1 and 3 → 2)"), this);
    layout->addWidget(m_previewCaption);
    m_previewLabel = new QLabel(this);
    m_previewLabel->setAlignment(Qt::AlignCenter);
    m_previewLabel->setMinimumHeight(120);
    m_previewLabel->setFrameShape(QFrame::StyledPanel);
    m_previewLabel->setText(tr("The model's prediction appears here while it trains"));
    m_previewLabel->setWordWrap(true);
    m_previewLabel->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    layout->addWidget(m_previewLabel, 2);

    auto presetChanged = [this] {
        m_presetInfo->setText(TrainingWorker::presetDescription(preset()));
        fitWrappedText();
        Q_EMIT settingsChanged();
    };
    connect(m_preset, &QComboBox::currentIndexChanged, this, presetChanged);
    connect(m_device, &QComboBox::currentIndexChanged, this, &TrainingPanel::settingsChanged);
    connect(m_budget, &QSpinBox::valueChanged, this, &TrainingPanel::settingsChanged);
    connect(m_iterations, &QSpinBox::valueChanged, this, &TrainingPanel::settingsChanged);
    m_presetInfo->setText(TrainingWorker::presetDescription(preset()));
    updateButtons();
}

QString TrainingPanel::preset() const { return m_preset->currentData().toString(); }

void TrainingPanel::setPreset(const QString &preset)
{
    const int i = m_preset->findData(preset);
    if (i >= 0)
        m_preset->setCurrentIndex(i);
}

QString TrainingPanel::device() const { return m_device->currentData().toString(); }

void TrainingPanel::setDevice(const QString &device)
{
    const int i = m_device->findData(device);
    if (i >= 0)
        m_device->setCurrentIndex(i);
}

int TrainingPanel::budgetMinutes() const { return m_budget->value(); }
void TrainingPanel::setBudgetMinutes(int minutes) { m_budget->setValue(minutes); }
qint64 TrainingPanel::targetIterations() const { return m_iterations->value(); }
void TrainingPanel::setTargetIterations(qint64 iterations) { m_iterations->setValue(int(std::min<qint64>(iterations, m_iterations->maximum()))); }

void TrainingPanel::setState(State state)
{
    m_state = state;
    // An open-ended run shows a busy bar; once it is over the bar must stop
    // moving, or the panel looks as if it were still training.
    if (state == State::Idle && m_progress->maximum() == 0) {
        m_progress->setRange(0, 1000);
        m_progress->setValue(0);
    }
    updateButtons();
    switch (state) {
    case State::Running: m_progress->setFormat(tr("Training… %p%")); break;
    case State::Paused: m_progress->setFormat(tr("Paused")); break;
    case State::Stopping: m_progress->setFormat(tr("Stopping, saving the model…")); break;
    default: break;
    }
}

void TrainingPanel::setResumableIteration(qint64 iteration)
{
    m_resumable = iteration;
    updateButtons();
}

QString TrainingPanel::startFromModel() const
{
    const QString path = m_startFrom->currentData().toString();
    return path == QLatin1String("?") || path == QLatin1String("random") ? QString() : path;
}

bool TrainingPanel::randomWeights() const { return m_startFrom->currentData().toString() == QLatin1String("random"); }

void TrainingPanel::setStartFromModel(const QString &path)
{
    if (path.isEmpty()) {
        m_startFrom->setCurrentIndex(0);
        return;
    }
    int index = m_startFrom->findData(path);
    if (index < 0) {
        index = m_startFrom->count() - 1; // before "Another cut's model…"
        m_startFrom->insertItem(index, QFileInfo(path).dir().dirName() + QLatin1Char('/') + QFileInfo(path).fileName(), path);
        m_startFrom->setItemData(index, path, Qt::ToolTipRole);
    }
    m_startFrom->setCurrentIndex(index);
}

void TrainingPanel::chooseStartFromModel()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Start from another cut's model"), QString(),
                                                      tr("Models (*.pt *.ibm);;All files (*)"));
    setStartFromModel(path); // cancelled: back to the default start
}

void TrainingPanel::updateButtons()
{
    const bool idle = m_state == State::Idle;
    m_start->setEnabled(idle);
    m_start->setText(idle && m_resumable > 0 ? tr("Continue") : tr("Start"));
    m_start->setToolTip(idle && m_resumable > 0 ? tr("Continue training the saved model from iteration %1").arg(m_resumable)
                                                : tr("Train the network on this cut's drawings"));
    m_pause->setEnabled(m_state == State::Running);
    m_resume->setEnabled(m_state == State::Paused);
    m_stop->setEnabled(m_state == State::Running || m_state == State::Paused);
    const bool editable = idle || m_state == State::NoCut;
    m_preset->setEnabled(editable && m_resumable <= 0);
    m_device->setEnabled(editable);
    m_budget->setEnabled(editable);
    m_iterations->setEnabled(editable);
    m_startFrom->setEnabled(editable && m_resumable <= 0);
    if (m_state == State::NoCut) {
        m_start->setEnabled(false);
        m_progress->setFormat(tr("Open a cut to train"));
    } else if (idle && m_progress->value() == 0) {
        m_progress->setFormat(m_resumable > 0 ? tr("Saved model at iteration %1").arg(m_resumable) : tr("Not started"));
    }
}

void TrainingPanel::showProgress(const TrainingUpdate &u)
{
    const double fraction = u.fraction();
    if (fraction < 0) {
        m_progress->setRange(0, 0); // busy indicator for open-ended runs
    } else {
        m_progress->setRange(0, 1000);
        m_progress->setValue(int(std::lround(fraction * 1000)));
    }
    m_figures->setText(tr("iteration %1 · %2 it/s · ETA %3 · loss %4")
                           .arg(u.iteration)
                           .arg(u.iterationsPerSecond, 0, 'f', u.iterationsPerSecond < 10 ? 2 : 1)
                           .arg(clockText(u.etaSeconds))
                           // No loss before the first iteration.
                           .arg(u.smoothedLoss > 0 ? QString::number(u.smoothedLoss, 'g', 4) : QStringLiteral("–")));
    if (u.paused && m_state == State::Running)
        setState(State::Paused);
    if (!u.paused && u.iteration > 0 && u.loss > 0)
        addPoint(double(u.iteration), u.loss, u.smoothedLoss > 0 ? u.smoothedLoss : u.loss);
}

void TrainingPanel::addPoint(double iteration, double loss, double smoothed)
{
    if (!(loss > 0) || !std::isfinite(loss))
        return;
    if (!m_loss->points().isEmpty() && iteration <= m_loss->points().last().x())
        return;
    const bool first = m_loss->count() == 0;
    m_loss->append(iteration, loss);
    if (smoothed > 0 && std::isfinite(smoothed))
        m_smoothed->append(iteration, smoothed);
    if (m_loss->count() > kMaxPlotPoints) {
        decimate(m_loss);
        decimate(m_smoothed);
    }
    m_minLoss = first ? std::min(loss, smoothed) : std::min({m_minLoss, loss, smoothed});
    m_maxLoss = first ? std::max(loss, smoothed) : std::max({m_maxLoss, loss, smoothed});
    m_maxIteration = std::max(m_maxIteration, iteration);
    m_xAxis->setRange(0, std::max(10.0, m_maxIteration * 1.05));
    setLossAxis(lossAxisSpan(m_minLoss, m_maxLoss));
}

void TrainingPanel::setLossAxis(const LossAxisSpan &span)
{
    m_lossAxis = span;
    m_yAxis->setBase(std::pow(10.0, span.step));
    m_yAxis->setRange(std::pow(10.0, span.lowDecade), std::pow(10.0, span.highDecade));
}

void TrainingPanel::setLossHistory(const QVector<float> &history)
{
    clearPlot();
    double smoothed = -1;
    for (int i = 0; i < history.size(); ++i) {
        const double v = history[i];
        smoothed = smoothed < 0 ? v : 0.8 * smoothed + 0.2 * v;
        addPoint(double((i + 1) * 10), v, smoothed);
    }
}

void TrainingPanel::clearPlot()
{
    m_loss->clear();
    m_smoothed->clear();
    m_minLoss = m_maxLoss = m_maxIteration = 0;
    m_xAxis->setRange(0, 100);
    setLossAxis(LossAxisSpan{});
}

int TrainingPanel::plottedPoints() const { return m_loss->count(); }

void TrainingPanel::showPreview(qint64 iteration, const QImage &image)
{
    m_preview = image;
    m_previewCaption->setText(tr("Prediction at iteration %1 (drawings 1 and 3 → 2)").arg(iteration));
    updatePreviewLabel();
}

void TrainingPanel::updatePreviewLabel()
{
    if (m_preview.isNull())
        return;
    const QSize box = m_previewLabel->contentsRect().size();
    if (box.width() < 8 || box.height() < 8)
        return;
    m_previewLabel->setPixmap(QPixmap::fromImage(m_preview.scaled(box, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
}

void TrainingPanel::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    fitWrappedText();
    updatePreviewLabel();
}

void TrainingPanel::fitWrappedText()
{
    // A word-wrapped label's minimum height is worked out for a width of
    // its own choosing, so a narrow dock's layout (and the scroll area
    // around it) counted fewer lines than it shows and squeezed the plot
    // and the preview over each other. The lines at the real width count.
    for (QLabel *label : {m_presetInfo, m_status}) {
        const int height = label->text().isEmpty() ? 0 : label->heightForWidth(label->width());
        if (height != label->minimumHeight())
            label->setMinimumHeight(std::max(0, height));
    }
}

void TrainingPanel::showStatus(const QString &text, bool error)
{
    m_status->setText(text);
    fitWrappedText();
    QPalette pal = palette();
    if (error)
        pal.setColor(QPalette::WindowText, QColor(190, 20, 20));
    m_status->setPalette(pal);
}

QString TrainingPanel::statusText() const { return m_status->text(); }

} // namespace ib
