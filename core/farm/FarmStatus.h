#pragma once
// What a farm task records about its cut (status.json), and reading it
// back together with the task's logs and Slurm's queue for
// `inbetween farm status`.
//
// Thread safety: plain values; the functions read files and may start
// squeue/sacct (blocking, with a timeout), so call them off the GUI thread.

#include "farm/FarmEpisode.h"
#include "util/Status.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <map>
#include <optional>

namespace ib {

enum class FarmCutState {
    Queued,      // no task has started on it yet
    Training,
    Interrupted, // stopped (scancel, preemption): continues from its checkpoint when run again
    Requeued,    // the time limit was near: checkpointed and asked Slurm to run it again
    Generating,
    Generated,
    Failed,
};
const char *farmCutStateName(FarmCutState state);
std::optional<FarmCutState> farmCutStateFromName(const QString &name);

// status.json of a cut folder, written atomically by its task.
struct FarmTaskRecord {
    FarmCutState state = FarmCutState::Queued;
    QString reason;          // why it failed or stopped
    qint64 iteration = 0;    // of the checkpoint
    double trainedSeconds = 0;
    int frames = 0;          // when generated
    QString jobId;           // SLURM_JOB_ID, empty outside Slurm
    int restartCount = 0;    // SLURM_RESTART_COUNT
    QString host;
    QString updated;         // ISO 8601, UTC
    // SHA-1 of the timesheet the frames were generated with (hex; empty
    // without one): a sheet edited since then is generated for again.
    QString timesheetDigest;

    QJsonObject toJson() const;
    static std::optional<FarmTaskRecord> fromJson(const QJsonObject &json);
};

Status writeTaskRecord(const QString &cutFolder, const FarmTaskRecord &record);
std::optional<FarmTaskRecord> readTaskRecord(const QString &cutFolder);

// The last "progress" event of a train.jsonl (read from the file's end, so
// a long log costs nothing).
struct TrainingSnapshot {
    qint64 iteration = 0;
    qint64 targetIterations = 0;
    double loss = 0;
    double smoothedLoss = 0;
    double etaSeconds = -1;
    double iterationsPerSecond = 0;
};
std::optional<TrainingSnapshot> lastTrainingProgress(const QString &trainLog);

// Frames listed in frames/frames.json; -1 when there is no complete result.
int generatedFrameCount(const QString &cutFolder);

// The last line of a log that looks like an error ("inbetween: ..."), else
// its last non-empty line; `fromOffset` skips what earlier runs wrote.
QString lastErrorLine(const QString &logFile, qint64 fromOffset = 0);

// One array task as Slurm sees it.
struct SlurmTaskInfo {
    QString jobId;   // "123_4"
    QString state;   // PENDING, RUNNING, COMPLETED, FAILED, ...
    QString where;   // node list or pending reason
    QString exitCode;
};
// Queries squeue (and sacct for tasks no longer queued) about the given
// array jobs. Returns what it could learn by task index; `note` says why
// nothing could be asked (no Slurm here, accounting off...). Never fails.
std::map<int, SlurmTaskInfo> querySlurm(const QStringList &arrayJobIds, QString *note);

// Job ids recorded in ROOT/farm/jobs.tsv, oldest first.
QStringList submittedJobIds(const QString &root);
Status recordSubmittedJob(const QString &root, const QString &jobId);

struct FarmCutReport {
    FarmCut cut;
    FarmCutState state = FarmCutState::Queued;
    std::optional<FarmTaskRecord> record;
    std::optional<TrainingSnapshot> progress;
    int frames = -1;
    std::optional<SlurmTaskInfo> slurm;
};
FarmCutReport reportCut(const QString &root, const FarmCut &cut);

} // namespace ib
