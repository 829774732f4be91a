#include "TrainingWorker.h"
#include "ImageConvert.h"

#include "net/Device.h"
#include "training/Checkpoint.h"
#include "training/Trainer.h"
#include "training/TrainingSettings.h"

#include <QFileInfo>

namespace ib {

double TrainingUpdate::fraction() const
{
    double f = -1;
    if (targetIterations > 0)
        f = double(iteration) / double(targetIterations);
    if (maxSeconds > 0)
        f = std::max(f, elapsedSeconds / maxSeconds);
    return f < 0 ? -1 : std::min(1.0, f);
}

TrainingWorker::TrainingWorker(QObject *parent) : QObject(parent), m_trainer(std::make_unique<Trainer>())
{
    qRegisterMetaType<ib::TrainingUpdate>();
    qRegisterMetaType<ib::TrainingOutcome>();
}

TrainingWorker::~TrainingWorker()
{
    // Trainer's destructor requests a stop and joins: the run checkpoints
    // before the thread ends, so nothing trained is lost.
    m_trainer.reset();
}

bool TrainingWorker::running() const { return m_active; }

bool TrainingWorker::start(const TrainingJob &job)
{
    auto fail = [this](const QString &message) {
        TrainingOutcome o;
        o.kind = TrainingOutcome::Kind::Failed;
        o.message = message;
        QMetaObject::invokeMethod(this, [this, o] { Q_EMIT finished(o); }, Qt::QueuedConnection);
        return false;
    };
    if (m_active)
        return fail(tr("Training is already running"));
    if (!job.drawings || job.drawings->size() < 3)
        return fail(tr("Training needs a cut of at least 3 drawings"));

    TrainingRequest request;
    try {
        auto settings = presetSettings(job.preset.toStdString());
        if (!settings)
            return fail(tr("Unknown training preset '%1'").arg(job.preset));
        const bool paperPreset = job.preset == QLatin1String("scan") || job.preset == QLatin1String("cell")
                                 || job.preset == QLatin1String("scan-rotate");
        if (job.mode == QLatin1String("scan"))
            settings->mode = DrawingMode::Scan;
        else if (job.mode == QLatin1String("cel"))
            settings->mode = DrawingMode::Cel;
        else if (!paperPreset) {
            Cut probe;
            probe.drawings = *job.drawings; // headers only: the pixels are shared
            settings->mode = detectMode(probe);
        }
        if (job.checkpointIntervalSeconds > 0)
            settings->checkpointIntervalSeconds = job.checkpointIntervalSeconds;
        auto device = resolveDevice(job.device.toStdString());
        if (!device.ok())
            return fail(QString::fromStdString(device.status().message));
        request.device = *device;
        request.settings = *settings;
    } catch (const std::exception &e) {
        return fail(tr("Cannot prepare training: %1").arg(QString::fromLocal8Bit(e.what())));
    }
    request.drawings = job.drawings;
    request.checkpointPath = job.checkpointPath.toStdString();
    request.resume = job.resume && QFileInfo::exists(job.checkpointPath);
    if (!request.resume)
        request.startFrom = job.startFrom.toStdString();
    request.shippedStart = job.shippedStart;
    request.targetIterations = job.targetIterations;
    request.maxSeconds = job.maxSeconds;
    request.previewIntervalSeconds = job.previewIntervalSeconds;

    const double maxSeconds = job.maxSeconds;
    TrainingCallbacks callbacks;
    // These run on the training thread: they copy values into signals.
    auto lastIteration = m_lastIteration;
    lastIteration->store(0);
    callbacks.onProgress = [this, maxSeconds, lastIteration](const TrainingProgress &p) {
        lastIteration->store(qint64(p.iteration));
        TrainingUpdate u;
        u.iteration = p.iteration;
        u.targetIterations = p.targetIterations;
        u.loss = p.loss;
        u.smoothedLoss = p.smoothedLoss;
        u.iterationsPerSecond = p.iterationsPerSecond;
        u.etaSeconds = p.etaSeconds;
        u.elapsedSeconds = p.elapsedSeconds;
        u.maxSeconds = maxSeconds;
        u.paused = p.paused;
        Q_EMIT progress(u);
    };
    callbacks.onPreview = [this](int64_t iteration, const cv::Mat &image) { Q_EMIT preview(qint64(iteration), toQImage(image)); };
    callbacks.onCheckpoint = [this](int64_t iteration, const std::filesystem::path &path) {
        Q_EMIT checkpointSaved(qint64(iteration), QString::fromStdString(path.string()));
    };
    callbacks.onNote = [this](const std::string &text) { Q_EMIT note(QString::fromStdString(text)); };
    const QString checkpointPath = job.checkpointPath;
    auto onFinished = [this, checkpointPath](const Status &status) {
        TrainingOutcome o;
        o.kind = status.ok() ? TrainingOutcome::Kind::Finished
                 : status.code == StatusCode::Cancelled ? TrainingOutcome::Kind::Stopped
                                                        : TrainingOutcome::Kind::Failed;
        o.message = QString::fromStdString(status.message);
        o.checkpointPath = checkpointPath;
        QMetaObject::invokeMethod(this, [this, o] { onFinishedInGui(o); }, Qt::QueuedConnection);
    };
    m_paused = false;
    if (!m_trainer->start(std::move(request), std::move(callbacks), std::move(onFinished)))
        return fail(tr("Training is already running"));
    m_active = true;
    Q_EMIT started();
    return true;
}

void TrainingWorker::onFinishedInGui(const TrainingOutcome &outcome)
{
    m_trainer->wait(); // the thread has returned; join it
    m_active = false;
    m_paused = false;
    TrainingOutcome o = outcome;
    o.iteration = m_lastIteration->load();
    Q_EMIT finished(o);
}

void TrainingWorker::pause()
{
    if (!m_active)
        return;
    m_paused = true;
    m_trainer->pause();
}

void TrainingWorker::resume()
{
    if (!m_active)
        return;
    m_paused = false;
    m_trainer->resume();
}

void TrainingWorker::stop()
{
    if (!m_active)
        return;
    m_trainer->resume(); // a paused run must wake up to see the stop
    m_trainer->requestStop();
}

void TrainingWorker::wait() { m_trainer->wait(); }

CheckpointSummary TrainingWorker::readCheckpoint(const QString &path)
{
    CheckpointSummary s;
    if (path.isEmpty() || !QFileInfo::exists(path)) {
        s.error = tr("No model file yet");
        return s;
    }
    try {
        auto checkpoint = Checkpoint::read(path.toStdString());
        if (!checkpoint.ok()) {
            s.error = QString::fromStdString(checkpoint.status().message);
            return s;
        }
        const CheckpointInfo &info = checkpoint->info();
        s.valid = true;
        s.iteration = info.iteration;
        s.trainedSeconds = info.trainedSeconds;
        s.preset = QString::fromStdString(info.settings.preset);
        s.imageWidth = info.imageWidth;
        s.imageHeight = info.imageHeight;
        s.lossHistory = QVector<float>(info.lossHistory.begin(), info.lossHistory.end());
        s.correctionUse = QString::fromStdString(describeCorrectionUse(info));
    } catch (const std::exception &e) {
        s.error = QString::fromLocal8Bit(e.what());
    }
    return s;
}

QStringList TrainingWorker::availableDevices()
{
    QStringList devices{QStringLiteral("auto"), QStringLiteral("cpu")};
    try {
        if (torch::cuda::is_available())
            devices << QStringLiteral("cuda");
    } catch (...) {
    }
    return devices;
}

QStringList TrainingWorker::presets()
{
    QStringList names;
    for (const std::string &n : presetNames())
        names << QString::fromStdString(n);
    return names;
}

QString TrainingWorker::presetDescription(const QString &preset)
{
    return QString::fromStdString(ib::presetDescription(preset.toStdString()));
}

} // namespace ib
