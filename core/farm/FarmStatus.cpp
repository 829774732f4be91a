#include "farm/FarmStatus.h"
#include "io/AtomicFile.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>

namespace ib {

namespace {
struct StatusText {
    Q_DECLARE_TR_FUNCTIONS(Farm)
};

constexpr qint64 kTailBytes = 64 * 1024;

// The last `bytes` of a file (or all from `fromOffset` when that is later).
QByteArray readTail(const QString &path, qint64 bytes, qint64 fromOffset = 0)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const qint64 start = std::max(fromOffset, f.size() - bytes);
    if (start > 0 && !f.seek(start))
        return {};
    QByteArray data = f.readAll();
    // A tail starting mid-line: drop the partial first line.
    if (start > fromOffset) {
        const qsizetype nl = data.indexOf('\n');
        data = nl < 0 ? QByteArray() : data.mid(nl + 1);
    }
    return data;
}

struct ProcessOutput {
    bool started = false;
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

ProcessOutput runTool(const QString &program, const QStringList &arguments, int timeoutMs = 15000)
{
    ProcessOutput r;
    QProcess p;
    p.setProgram(program);
    p.setArguments(arguments);
    p.start(QIODevice::ReadOnly);
    if (!p.waitForStarted(timeoutMs))
        return r;
    r.started = true;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished(2000);
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

// "123_4" → 4; anything else (a whole array "123_[1-3]") → 0.
int arrayIndexOf(const QString &jobId)
{
    const qsizetype underscore = jobId.lastIndexOf(QLatin1Char('_'));
    if (underscore < 0)
        return 0;
    bool ok = false;
    const int index = jobId.mid(underscore + 1).toInt(&ok);
    return ok ? index : 0;
}
} // namespace

const char *farmCutStateName(FarmCutState state)
{
    switch (state) {
    case FarmCutState::Queued: return "queued";
    case FarmCutState::Training: return "training";
    case FarmCutState::Interrupted: return "interrupted";
    case FarmCutState::Requeued: return "requeued";
    case FarmCutState::Generating: return "generating";
    case FarmCutState::Generated: return "generated";
    case FarmCutState::Failed: return "failed";
    }
    return "queued";
}

std::optional<FarmCutState> farmCutStateFromName(const QString &name)
{
    for (FarmCutState s : {FarmCutState::Queued, FarmCutState::Training, FarmCutState::Interrupted, FarmCutState::Requeued,
                           FarmCutState::Generating, FarmCutState::Generated, FarmCutState::Failed})
        if (name == QLatin1String(farmCutStateName(s)))
            return s;
    return std::nullopt;
}

QJsonObject FarmTaskRecord::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("state")] = QLatin1String(farmCutStateName(state));
    o[QStringLiteral("reason")] = reason;
    o[QStringLiteral("iteration")] = double(iteration);
    o[QStringLiteral("trained_seconds")] = trainedSeconds;
    o[QStringLiteral("frames")] = frames;
    o[QStringLiteral("job_id")] = jobId;
    o[QStringLiteral("restart_count")] = restartCount;
    o[QStringLiteral("host")] = host;
    o[QStringLiteral("updated")] = updated;
    if (!timesheetDigest.isEmpty())
        o[QStringLiteral("timesheet_sha1")] = timesheetDigest;
    return o;
}

std::optional<FarmTaskRecord> FarmTaskRecord::fromJson(const QJsonObject &o)
{
    const auto state = farmCutStateFromName(o.value(QStringLiteral("state")).toString());
    if (!state)
        return std::nullopt;
    FarmTaskRecord r;
    r.state = *state;
    r.reason = o.value(QStringLiteral("reason")).toString();
    r.iteration = qint64(o.value(QStringLiteral("iteration")).toDouble());
    r.trainedSeconds = o.value(QStringLiteral("trained_seconds")).toDouble();
    r.frames = o.value(QStringLiteral("frames")).toInt();
    r.jobId = o.value(QStringLiteral("job_id")).toString();
    r.restartCount = o.value(QStringLiteral("restart_count")).toInt();
    r.host = o.value(QStringLiteral("host")).toString();
    r.updated = o.value(QStringLiteral("updated")).toString();
    r.timesheetDigest = o.value(QStringLiteral("timesheet_sha1")).toString();
    return r;
}

Status writeTaskRecord(const QString &cutFolder, const FarmTaskRecord &record)
{
    FarmTaskRecord r = record;
    r.updated = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    return writeFileAtomic(QDir(cutFolder).filePath(farm::statusFile()).toStdString(),
                           QJsonDocument(r.toJson()).toJson().toStdString());
}

std::optional<FarmTaskRecord> readTaskRecord(const QString &cutFolder)
{
    QFile f(QDir(cutFolder).filePath(farm::statusFile()));
    if (!f.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QJsonDocument doc = QJsonDocument::fromJson(f.read(1 << 20));
    if (!doc.isObject())
        return std::nullopt;
    return FarmTaskRecord::fromJson(doc.object());
}

std::optional<TrainingSnapshot> lastTrainingProgress(const QString &trainLog)
{
    const QList<QByteArray> lines = readTail(trainLog, kTailBytes).split('\n');
    for (auto it = lines.crbegin(); it != lines.crend(); ++it) {
        if (it->trimmed().isEmpty())
            continue;
        const QJsonObject o = QJsonDocument::fromJson(*it).object();
        if (o.value(QStringLiteral("event")).toString() != QLatin1String("progress"))
            continue;
        TrainingSnapshot s;
        s.iteration = qint64(o.value(QStringLiteral("iteration")).toDouble());
        s.targetIterations = qint64(o.value(QStringLiteral("target_iterations")).toDouble());
        s.loss = o.value(QStringLiteral("loss")).toDouble();
        s.smoothedLoss = o.value(QStringLiteral("smoothed_loss")).toDouble();
        s.etaSeconds = o.value(QStringLiteral("eta_seconds")).toDouble(-1);
        s.iterationsPerSecond = o.value(QStringLiteral("iterations_per_second")).toDouble();
        return s;
    }
    return std::nullopt;
}

int generatedFrameCount(const QString &cutFolder)
{
    QFile f(QDir(QDir(cutFolder).filePath(farm::framesFolder())).filePath(QStringLiteral("frames.json")));
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll());
    const QJsonValue frames = doc.object().value(QStringLiteral("frames"));
    return frames.isArray() ? int(frames.toArray().size()) : -1;
}

QString lastErrorLine(const QString &logFile, qint64 fromOffset)
{
    const QString text = QString::fromUtf8(readTail(logFile, kTailBytes, fromOffset));
    const QStringList lines = text.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    const QString prefix = QStringLiteral("inbetween: ");
    for (auto it = lines.crbegin(); it != lines.crend(); ++it)
        if (it->startsWith(prefix))
            return it->mid(prefix.size()).trimmed();
    return lines.isEmpty() ? QString() : lines.back().trimmed();
}

std::map<int, SlurmTaskInfo> querySlurm(const QStringList &arrayJobIds, QString *note)
{
    std::map<int, SlurmTaskInfo> tasks;
    if (arrayJobIds.isEmpty()) {
        if (note)
            *note = StatusText::tr("no job was submitted from this folder");
        return tasks;
    }
    bool squeueRan = false;
    // One query per job: squeue refuses the whole list when one id has left
    // the controller's memory. Later submissions win for a task index.
    for (const QString &job : arrayJobIds) {
        const ProcessOutput r = runTool(QStringLiteral("squeue"),
                                        {QStringLiteral("--noheader"), QStringLiteral("--array"), QStringLiteral("--jobs=") + job,
                                         QStringLiteral("--format=%i|%T|%R")});
        if (!r.started) {
            if (note)
                *note = StatusText::tr("squeue is not available here; showing what the tasks wrote");
            return tasks;
        }
        squeueRan = true;
        for (const QByteArray &line : r.out.split('\n')) {
            const QStringList f = QString::fromUtf8(line).trimmed().split(QLatin1Char('|'));
            if (f.size() < 3)
                continue;
            const int index = arrayIndexOf(f[0]);
            if (index <= 0)
                continue;
            tasks[index] = SlurmTaskInfo{f[0], f[1], f[2], QString()};
        }
    }
    // sacct knows the tasks that have left the queue, where accounting is on.
    bool accounting = false;
    for (const QString &job : arrayJobIds) {
        const ProcessOutput r = runTool(QStringLiteral("sacct"),
                                        {QStringLiteral("--noheader"), QStringLiteral("--parsable2"), QStringLiteral("--allocations"),
                                         QStringLiteral("--jobs=") + job, QStringLiteral("--format=JobID,State,NodeList,ExitCode")});
        if (!r.started || r.exitCode != 0)
            break;
        accounting = true;
        for (const QByteArray &line : r.out.split('\n')) {
            const QStringList f = QString::fromUtf8(line).trimmed().split(QLatin1Char('|'));
            if (f.size() < 4)
                continue;
            const int index = arrayIndexOf(f[0]);
            if (index <= 0 || tasks.count(index))
                continue;
            // sacct's state may read "CANCELLED by 0": keep the word.
            tasks[index] = SlurmTaskInfo{f[0], f[1].section(QLatin1Char(' '), 0, 0), f[2], f[3]};
        }
    }
    if (note && squeueRan && !accounting)
        *note = StatusText::tr("sacct gave nothing (accounting off?): finished tasks show what they wrote");
    return tasks;
}

QStringList submittedJobIds(const QString &root)
{
    QStringList ids;
    QFile f(farm::jobsPath(root));
    if (!f.open(QIODevice::ReadOnly))
        return ids;
    for (const QByteArray &line : f.readAll().split('\n')) {
        const QString id = QString::fromUtf8(line).section(QLatin1Char('\t'), 0, 0).trimmed();
        bool numeric = false;
        id.toLongLong(&numeric);
        if (numeric)
            ids << id;
    }
    return ids;
}

Status recordSubmittedJob(const QString &root, const QString &jobId)
{
    QFile f(farm::jobsPath(root));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Append))
        return Status::failure(toStd(StatusText::tr("Cannot write %1: %2").arg(f.fileName(), f.errorString())));
    const QByteArray line = (jobId + QLatin1Char('\t') + QDateTime::currentDateTimeUtc().toString(Qt::ISODate) + QLatin1Char('\n')).toUtf8();
    if (f.write(line) != line.size())
        return Status::failure(toStd(StatusText::tr("Cannot write %1: %2").arg(f.fileName(), f.errorString())));
    return Status::success();
}

FarmCutReport reportCut(const QString &root, const FarmCut &cut)
{
    FarmCutReport report;
    report.cut = cut;
    const QString folder = QDir(root).filePath(cut.folder);
    report.record = readTaskRecord(folder);
    if (report.record)
        report.state = report.record->state;
    report.progress = lastTrainingProgress(QDir(folder).filePath(farm::trainLogFile()));
    report.frames = generatedFrameCount(folder);
    return report;
}

} // namespace ib
