#pragma once
// Adapts core's Trainer (a training thread with callbacks) to Qt: the
// callbacks become signals carrying values, queued into the GUI thread.
// Torch errors never cross the event loop: they end the run and arrive as a
// finished() status with a message for the user.
//
// Thread-safety: create and call it on the GUI thread. Its signals are
// emitted on the training thread; connect them with the default
// (automatic) connection so they are queued. pause(), resume() and stop()
// only set flags (direct calls, so they take effect at once). Destroying
// the worker stops the run and waits for its checkpoint.
//
// No torch types in this header: the GUI compiles without LibTorch's
// headers except in the worker sources.

#include "training/TrainingSettings.h"

#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QVector>

#include <opencv2/core.hpp>

#include <atomic>
#include <memory>
#include <vector>

namespace ib {

class Trainer;

// What to train: a snapshot of the drawings and the panel's choices.
struct TrainingJob {
    std::shared_ptr<const std::vector<cv::Mat>> drawings;
    QString preset = QLatin1String(kDefaultPreset);
    QString mode = QStringLiteral("auto"); // auto, scan or cel
    QString device = QStringLiteral("auto");
    QString checkpointPath;
    bool resume = false;          // continue checkpointPath when it exists
    QString startFrom;            // a new model starts from this model's weights (TrainingRequest::startFrom); empty: random
    bool shippedStart = true;     // TrainingRequest::shippedStart
    double maxSeconds = 0;        // 0 = no limit
    qint64 targetIterations = 0;  // total for the model; 0 = no limit
    double previewIntervalSeconds = 5;
    double checkpointIntervalSeconds = 0; // 0 = the preset's
};

// One progress report (a copy of core's TrainingProgress).
struct TrainingUpdate {
    qint64 iteration = 0;
    qint64 targetIterations = 0;
    double loss = 0;
    double smoothedLoss = 0;
    double iterationsPerSecond = 0;
    double etaSeconds = -1;
    double elapsedSeconds = 0;
    double maxSeconds = 0;
    bool paused = false;

    // Fraction done in [0,1], or −1 when the run is open-ended.
    double fraction() const;
};

// The outcome of a run.
struct TrainingOutcome {
    enum class Kind { Finished, Stopped, Failed };
    Kind kind = Kind::Finished;
    QString message;
    qint64 iteration = 0;
    QString checkpointPath;
};

// What a checkpoint file says about its run (for resuming and the plot).
struct CheckpointSummary {
    bool valid = false;
    QString error;
    qint64 iteration = 0;
    double trainedSeconds = 0;
    QString preset;
    int imageWidth = 0;
    int imageHeight = 0;
    QVector<float> lossHistory; // one value per 10 iterations
    QString correctionUse;      // describeCorrectionUse: whether generation uses the network's correction; empty for the paper's presets
};

class TrainingWorker : public QObject {
    Q_OBJECT
public:
    explicit TrainingWorker(QObject *parent = nullptr);
    ~TrainingWorker() override;

    // Starts a run; false (and a finished() failure) when it cannot.
    bool start(const TrainingJob &job);
    bool running() const;
    bool paused() const { return m_paused; }
    void pause();
    void resume();
    // Asks the run to stop; it checkpoints and then emits finished().
    void stop();
    // Blocks until the training thread has ended (after stop()).
    void wait();

    // Reads a checkpoint's summary (GUI thread; small files).
    static CheckpointSummary readCheckpoint(const QString &path);
    // Devices this build can use ("auto", "cpu", and "cuda" when present).
    static QStringList availableDevices();
    static QStringList presets();
    static QString presetDescription(const QString &preset);

Q_SIGNALS:
    void started();
    void progress(const ib::TrainingUpdate &update);
    void preview(qint64 iteration, const QImage &image);
    void checkpointSaved(qint64 iteration, const QString &path);
    void note(const QString &text);
    void finished(const ib::TrainingOutcome &outcome);

private:
    void onFinishedInGui(const ib::TrainingOutcome &outcome);
    std::unique_ptr<Trainer> m_trainer;
    bool m_paused = false;
    bool m_active = false;
    std::shared_ptr<std::atomic<qint64>> m_lastIteration = std::make_shared<std::atomic<qint64>>(0);
};

} // namespace ib

Q_DECLARE_METATYPE(ib::TrainingUpdate)
Q_DECLARE_METATYPE(ib::TrainingOutcome)
