#pragma once
// The training dock: preset, device, time budget and iteration target;
// Start, Pause, Resume, Stop; a progress bar with iteration, iterations per
// second and ETA; the loss plotted live (Qt Charts); the model's current
// prediction for the first held-out triplet; the run's status (errors stay
// visible). It only shows and asks: the main window runs the worker.
// GUI thread only.

#include "TrainingWorker.h"

#include <QImage>
#include <QWidget>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QChartView;
class QLineSeries;
class QValueAxis;
class QLogValueAxis;

namespace ib {

// The loss plot's log axis: from 10^lowDecade to 10^highDecade, a
// labelled tick every `step` decades. Where the losses span more decades
// than kLossAxisLabels − 1, ticks stand every few decades instead (the
// axis base 10^step, the ends on multiples of step): with a label per
// decade they would lack room, and Qt Charts then draws each as "…".
struct LossAxisSpan {
    int lowDecade = -3;
    int highDecade = 0;
    int step = 1;
};
constexpr int kLossAxisLabels = 5;
LossAxisSpan lossAxisSpan(double minLoss, double maxLoss); // both > 0

class TrainingPanel : public QWidget {
    Q_OBJECT
public:
    enum class State { NoCut, Idle, Running, Paused, Stopping };

    explicit TrainingPanel(QWidget *parent = nullptr);

    QString preset() const;
    void setPreset(const QString &preset);
    QString device() const;
    void setDevice(const QString &device);
    // Minutes for this run; 0 = until stopped.
    int budgetMinutes() const;
    void setBudgetMinutes(int minutes);
    // Total iterations to reach; 0 = no target.
    qint64 targetIterations() const;
    void setTargetIterations(qint64 iterations);
    // The model file a new model starts from (another cut's), or empty for
    // the default start (TrainingRequest::shippedStart) or random weights.
    // Only offered while the cut has no model of its own.
    QString startFromModel() const;
    void setStartFromModel(const QString &path); // empty: the default start
    // "Random weights" chosen: no shipped start either.
    bool randomWeights() const;

    State state() const { return m_state; }
    void setState(State state);
    // A model exists (Start continues it) at this iteration, or −1.
    void setResumableIteration(qint64 iteration);

    void showProgress(const TrainingUpdate &update);
    void showPreview(qint64 iteration, const QImage &image);
    void showStatus(const QString &text, bool error = false);
    QString statusText() const;
    // Replaces the plot with a run's history (one value per 10 iterations).
    void setLossHistory(const QVector<float> &history);
    void clearPlot();
    int plottedPoints() const;
    LossAxisSpan lossAxis() const { return m_lossAxis; }
    QImage previewImage() const { return m_preview; }

    QPushButton *startButton() const { return m_start; }
    QPushButton *pauseButton() const { return m_pause; }
    QPushButton *resumeButton() const { return m_resume; }
    QPushButton *stopButton() const { return m_stop; }
    QComboBox *startFromBox() const { return m_startFrom; }

Q_SIGNALS:
    void startRequested();
    void pauseRequested();
    void resumeRequested();
    void stopRequested();
    void settingsChanged();

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void addPoint(double iteration, double loss, double smoothed);
    void setLossAxis(const LossAxisSpan &span);
    void updatePreviewLabel();
    void fitWrappedText();
    void updateButtons();
    void chooseStartFromModel();

    State m_state = State::NoCut;
    qint64 m_resumable = -1;
    QComboBox *m_preset = nullptr;
    QLabel *m_presetInfo = nullptr;
    QComboBox *m_device = nullptr;
    QSpinBox *m_budget = nullptr;
    QSpinBox *m_iterations = nullptr;
    QComboBox *m_startFrom = nullptr;
    QPushButton *m_start = nullptr;
    QPushButton *m_pause = nullptr;
    QPushButton *m_resume = nullptr;
    QPushButton *m_stop = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_figures = nullptr;
    QLabel *m_status = nullptr;
    QChartView *m_chartView = nullptr;
    QLineSeries *m_loss = nullptr;
    QLineSeries *m_smoothed = nullptr;
    QValueAxis *m_xAxis = nullptr;
    QLogValueAxis *m_yAxis = nullptr;
    double m_minLoss = 0, m_maxLoss = 0, m_maxIteration = 0;
    LossAxisSpan m_lossAxis;
    QLabel *m_previewLabel = nullptr;
    QLabel *m_previewCaption = nullptr;
    QImage m_preview;
};

} // namespace ib
