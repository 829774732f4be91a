#include "ExportWorker.h"

#include "timing/Xdts.h"

namespace ib {

ExportWorker::ExportWorker(QObject *parent) : QObject(parent) { qRegisterMetaType<ib::ExportOutcome>(); }

ExportWorker::~ExportWorker()
{
    cancel();
    wait();
}

void ExportWorker::cancel()
{
    if (m_cancel)
        m_cancel->cancel();
}

void ExportWorker::wait()
{
    if (m_thread.joinable())
        m_thread.join();
}

bool ExportWorker::start(ExportJob job)
{
    if (m_active)
        return false;
    wait();
    m_active = true;
    m_cancel = std::make_shared<CancelToken>();
    auto cancel = m_cancel;
    m_thread = std::thread([this, job = std::move(job), cancel] {
        ExportOutcome outcome;
        outcome.ok = true;
        try {
            if (job.writeImages) {
                ExportCallbacks callbacks;
                callbacks.onProgress = [this](const ExportProgress &p) { Q_EMIT progress(p.framesDone, p.framesTotal); };
                auto summary = exportFrames(job.frames, job.settings, callbacks, cancel.get());
                if (!summary.ok()) {
                    outcome.ok = false;
                    outcome.cancelled = summary.status().code == StatusCode::Cancelled;
                    outcome.message = QString::fromStdString(summary.status().message);
                } else {
                    for (const auto &f : summary->files)
                        outcome.files << QString::fromStdString(f.string());
                }
            }
            if (outcome.ok && job.sheet && !job.xdtsPath.isEmpty()) {
                const Status s = writeXdts(job.xdtsPath.toStdString(), *job.sheet);
                if (!s.ok()) {
                    outcome.ok = false;
                    outcome.message = QString::fromStdString(s.message);
                } else {
                    outcome.files << job.xdtsPath;
                }
            }
        } catch (const std::exception &e) {
            outcome.ok = false;
            outcome.message = tr("Export failed: %1").arg(QString::fromLocal8Bit(e.what()));
        }
        QMetaObject::invokeMethod(
            this,
            [this, outcome] {
                wait();
                m_active = false;
                Q_EMIT finished(outcome);
            },
            Qt::QueuedConnection);
    });
    return true;
}

} // namespace ib
