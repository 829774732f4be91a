#pragma once
// Runs an export (core/export, and the XDTS of core/timing) on a thread of
// its own; progress and the outcome come back as queued signals.
// Thread-safety: GUI thread for the calls; cancel() is a direct atomic call.

#include "export/Export.h"
#include "timing/Timesheet.h"

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <thread>

namespace ib {

struct ExportJob {
    std::vector<ExportFrame> frames; // may be empty for a timesheet alone
    ExportSettings settings;
    bool writeImages = true;
    std::optional<Timesheet> sheet;  // written when set
    QString xdtsPath;
};

struct ExportOutcome {
    bool ok = false;
    bool cancelled = false;
    QString message;
    QStringList files;
};

class ExportWorker : public QObject {
    Q_OBJECT
public:
    explicit ExportWorker(QObject *parent = nullptr);
    ~ExportWorker() override;
    bool start(ExportJob job);
    bool running() const { return m_active; }
    void cancel();
    void wait();

Q_SIGNALS:
    void progress(int done, int total);
    void finished(const ib::ExportOutcome &outcome);

private:
    std::thread m_thread;
    std::shared_ptr<CancelToken> m_cancel;
    bool m_active = false;
};

} // namespace ib

Q_DECLARE_METATYPE(ib::ExportOutcome)
