#include "farm/FarmTask.h"
#include "farm/FarmStatus.h"
#include "project/Project.h"
#include "training/Checkpoint.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <csignal>
#include <sys/prctl.h>
#include <sys/types.h>

namespace ib {

namespace {
struct TaskText {
    Q_DECLARE_TR_FUNCTIONS(Farm)
};

QByteArray jsonLine(const QJsonObject &o) { return QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n'; }

struct CheckpointState {
    bool exists = false;
    qint64 iteration = 0;
    double trainedSeconds = 0;
    QJsonObject settings; // TrainingSettings::toJson() of the run
};

// What the checkpoint on disk holds (the previous one when the last write
// was cut short), to continue the budget and to say where we resume.
CheckpointState readCheckpointState(const QString &model)
{
    CheckpointState s;
    const std::filesystem::path path = model.toStdString();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return s;
    s.exists = true;
    auto checkpoint = Checkpoint::read(path);
    if (!checkpoint.ok())
        checkpoint = Checkpoint::read(previousCheckpointPath(path));
    if (checkpoint.ok()) {
        s.iteration = checkpoint->info().iteration;
        s.trainedSeconds = checkpoint->info().trainedSeconds;
        s.settings = checkpoint->info().settings.toJson();
    }
    return s;
}

// train.jsonl: everything `train --progress json` prints, except that
// progress lines (four a second) are thinned to one per interval. A run of
// days would otherwise leave hundreds of megabytes per cut on the shared
// filesystem. The last progress line is always kept.
class TrainLogWriter {
public:
    TrainLogWriter(const QString &path, double intervalSeconds)
        : m_file(path), m_interval(qint64(intervalSeconds * 1000))
    {
    }
    bool open() { return m_file.open(QIODevice::WriteOnly | QIODevice::Append); }
    QString errorString() const { return m_file.errorString(); }

    void event(const QJsonObject &o) { write(jsonLine(o)); }
    void line(const QByteArray &raw)
    {
        const QByteArray text = raw.trimmed();
        if (text.isEmpty())
            return;
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
        if (error.error != QJsonParseError::NoError || !doc.isObject()) {
            QJsonObject o;
            o[QStringLiteral("event")] = QStringLiteral("output");
            o[QStringLiteral("text")] = QString::fromUtf8(text);
            flushPending();
            write(jsonLine(o));
            return;
        }
        if (doc.object().value(QStringLiteral("event")).toString() == QLatin1String("progress")) {
            if (!m_lastWrite.isValid() || m_lastWrite.elapsed() >= m_interval) {
                write(text + '\n');
                m_pending.clear();
                m_lastWrite.start();
            } else {
                m_pending = text + '\n';
            }
            return;
        }
        flushPending();
        write(text + '\n');
    }
    void finish() { flushPending(); }

private:
    void flushPending()
    {
        if (!m_pending.isEmpty())
            write(m_pending);
        m_pending.clear();
    }
    void write(const QByteArray &bytes)
    {
        m_file.write(bytes);
        m_file.flush(); // `farm status` reads it while we run
    }

    QFile m_file;
    qint64 m_interval;
    QElapsedTimer m_lastWrite;
    QByteArray m_pending;
};

struct ChildResult {
    bool started = false;
    bool crashed = false;
    int exitCode = -1;
    bool stopForwarded = false;
    QString error;
};

// Runs one `inbetween` subcommand. stdout goes to `onLine` when given, else
// to `stdoutFile`; stderr is appended to the task log.
ChildResult runChild(const FarmTaskEnvironment &env, const QStringList &arguments, const QString &taskLog,
                     const std::function<void(const QByteArray &)> &onLine, const QString &stdoutFile)
{
    ChildResult result;
    QProcess p;
    p.setProgram(env.program);
    p.setArguments(arguments);
    p.setStandardErrorFile(taskLog, QIODevice::Append);
    if (!onLine)
        p.setStandardOutputFile(stdoutFile, QIODevice::Truncate);
    p.setChildProcessModifier([] {
        // If the task dies (SIGKILL), the child must not train on unseen:
        // a requeued task would otherwise share the cut folder with it.
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        // The time-limit warning is for the task (which stops the child with
        // SIGTERM); were it sent to the whole job, its default action would
        // kill the child before it checkpoints. Ignoring survives exec.
        ::signal(SIGUSR1, SIG_IGN);
    });
    p.start(QIODevice::ReadOnly);
    if (!p.waitForStarted(60000)) {
        result.error = p.errorString();
        return result;
    }
    result.started = true;
    auto drain = [&] {
        if (!onLine)
            return;
        while (p.canReadLine())
            onLine(p.readLine());
    };
    while (p.state() != QProcess::NotRunning) {
        if (onLine)
            p.waitForReadyRead(100);
        else
            p.waitForFinished(100);
        drain();
        if (!result.stopForwarded && (env.stopRequested() || env.timeLimitWarning())) {
            // The child checkpoints on SIGTERM (see InterruptWatcher).
            ::kill(pid_t(p.processId()), SIGTERM);
            result.stopForwarded = true;
        }
    }
    p.waitForFinished(-1);
    drain();
    if (onLine) {
        const QByteArray rest = p.readAll();
        if (!rest.isEmpty())
            onLine(rest);
    }
    result.crashed = p.exitStatus() == QProcess::CrashExit;
    result.exitCode = result.crashed ? -1 : p.exitCode();
    return result;
}

QString isoNow() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODate); }

// What identifies the timesheet a cut is generated with; empty for none, or
// when it cannot be read (generation then fails and names the file).
QString timesheetDigest(const QString &file)
{
    if (file.isEmpty())
        return {};
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QCryptographicHash hash(QCryptographicHash::Sha1);
    hash.addData(&f);
    return QString::fromLatin1(hash.result().toHex());
}

qint64 fileSize(const QString &path)
{
    const QFileInfo info(path);
    return info.exists() ? info.size() : 0;
}
} // namespace

Status runFarmTask(const QString &root, int task, const FarmTaskEnvironment &env)
{
    auto episode = readEpisode(root);
    if (!episode.ok())
        return episode.status();
    const FarmCut *found = episode->cutForTask(task);
    if (!found)
        return Status::badInput(toStd(TaskText::tr("Task %1 is not part of the episode in %2 (it has %3 cuts)")
                                          .arg(QString::number(task), root, QString::number(episode->cuts.size()))));
    const FarmCut cut = *found;
    const FarmSettings &settings = episode->settings;
    const QDir folder(QDir(root).filePath(cut.folder));
    if (!QDir().mkpath(folder.path()))
        return Status::failure(toStd(TaskText::tr("Cannot create %1").arg(folder.path())));
    const QString model = folder.filePath(farm::modelFile());
    const QString taskLog = folder.filePath(farm::taskLogFile());
    const QString framesDir = folder.filePath(farm::framesFolder());
    const int threads = env.forcedThreads > 0 ? env.forcedThreads : settings.threads > 0 ? settings.threads : env.defaultThreads;
    auto say = [&](const QString &text) {
        if (env.message)
            env.message(TaskText::tr("task %1 (%2): %3").arg(task).arg(cut.name, text));
    };

    FarmTaskRecord record;
    record.jobId = env.jobId;
    record.restartCount = env.restartCount;
    record.host = env.host;
    const std::optional<FarmTaskRecord> previous = readTaskRecord(folder.path());

    TrainLogWriter trainLog(folder.filePath(farm::trainLogFile()), env.progressLogSeconds);
    if (!trainLog.open())
        return Status::failure(toStd(TaskText::tr("Cannot write %1: %2").arg(folder.filePath(farm::trainLogFile()), trainLog.errorString())));

    CheckpointState checkpoint = readCheckpointState(model);
    record.iteration = checkpoint.iteration;
    record.trainedSeconds = checkpoint.trainedSeconds;

    // A budget in minutes is for the cut, not for each run: a requeued task
    // trains for what is left of it.
    const double budgetSeconds = settings.minutes * 60.0;
    const double remainingSeconds = budgetSeconds - checkpoint.trainedSeconds;
    const bool targetReached = settings.iterations > 0 && checkpoint.iteration >= settings.iterations;
    const bool budgetSpent = budgetSeconds > 0 && remainingSeconds < 1.0;
    const bool needsTraining = !checkpoint.exists || !(targetReached || budgetSpent);
    const QString sheetDigest = timesheetDigest(cut.timesheet);
    const bool generatedBefore = previous && previous->state == FarmCutState::Generated && generatedFrameCount(folder.path()) >= 0;
    const bool sheetChanged = generatedBefore && previous->timesheetDigest != sheetDigest;
    const bool alreadyGenerated = generatedBefore && !sheetChanged;

    auto interrupted = [&](const QString &stage) -> Status {
        checkpoint = readCheckpointState(model);
        record.iteration = checkpoint.iteration;
        record.trainedSeconds = checkpoint.trainedSeconds;
        record.state = FarmCutState::Interrupted;
        const bool timeUp = env.timeLimitWarning() && !env.stopRequested();
        if (!timeUp)
            record.reason = TaskText::tr("stopped during %1 at iteration %2; continues from its checkpoint when run again")
                                .arg(stage).arg(checkpoint.iteration);
        else if (env.jobId.isEmpty())
            record.reason = TaskText::tr("time limit near during %1: checkpointed at iteration %2; run the task again to continue")
                                .arg(stage).arg(checkpoint.iteration);
        else {
            record.state = FarmCutState::Requeued;
            record.reason = TaskText::tr("time limit near during %1: checkpointed at iteration %2 and requeued")
                                .arg(stage).arg(checkpoint.iteration);
            // Recorded first: Slurm ends this job as soon as it accepts the
            // requeue (SIGTERM), and runs it again later.
            writeTaskRecord(folder.path(), record);
            QProcess requeue;
            requeue.start(env.scontrol, {QStringLiteral("requeue"), env.jobId});
            const bool ok = requeue.waitForFinished(30000) && requeue.exitStatus() == QProcess::NormalExit
                            && requeue.exitCode() == 0;
            if (!ok) {
                const QString why = requeue.error() == QProcess::FailedToStart
                                        ? requeue.errorString()
                                        : QString::fromLocal8Bit(requeue.readAllStandardError()).trimmed();
                record.state = FarmCutState::Interrupted;
                record.reason = TaskText::tr("time limit near during %1: checkpointed at iteration %2, but scontrol "
                                             "requeue failed (%3); submit again to continue")
                                    .arg(stage).arg(checkpoint.iteration).arg(why);
            }
        }
        writeTaskRecord(folder.path(), record);
        QJsonObject end;
        end[QStringLiteral("event")] = QStringLiteral("task-end");
        end[QStringLiteral("time")] = isoNow();
        end[QStringLiteral("result")] = QLatin1String(farmCutStateName(record.state));
        end[QStringLiteral("iteration")] = double(checkpoint.iteration);
        end[QStringLiteral("reason")] = record.reason;
        trainLog.event(end);
        say(record.reason);
        return Status::cancelled(toStd(record.reason));
    };
    auto failed = [&](const QString &reason) -> Status {
        record.state = FarmCutState::Failed;
        record.reason = reason;
        writeTaskRecord(folder.path(), record);
        QJsonObject end;
        end[QStringLiteral("event")] = QStringLiteral("task-end");
        end[QStringLiteral("time")] = isoNow();
        end[QStringLiteral("result")] = QStringLiteral("failed");
        end[QStringLiteral("reason")] = reason;
        trainLog.event(end);
        say(TaskText::tr("failed: %1").arg(reason));
        return Status::failure(toStd(TaskText::tr("Task %1 (%2) failed: %3").arg(task).arg(cut.name, reason)));
    };
    auto childFailure = [&](const ChildResult &r, const QString &command, qint64 logOffset) {
        if (!r.started)
            return TaskText::tr("cannot start %1: %2").arg(env.program, r.error);
        QString reason = lastErrorLine(taskLog, logOffset);
        if (r.crashed)
            return TaskText::tr("%1 stopped unexpectedly (killed, or out of memory?)%2")
                .arg(command, reason.isEmpty() ? QString() : QStringLiteral(": ") + reason);
        return reason.isEmpty() ? TaskText::tr("%1 exited with code %2").arg(command).arg(r.exitCode) : reason;
    };

    if (!needsTraining && alreadyGenerated) {
        say(TaskText::tr("already trained and generated; nothing to do"));
        return Status::success();
    }

    QJsonObject start;
    start[QStringLiteral("event")] = QStringLiteral("task-start");
    start[QStringLiteral("time")] = isoNow();
    start[QStringLiteral("task")] = task;
    start[QStringLiteral("job_id")] = env.jobId;
    start[QStringLiteral("restart_count")] = env.restartCount;
    start[QStringLiteral("host")] = env.host;
    start[QStringLiteral("resume_iteration")] = double(checkpoint.iteration);
    start[QStringLiteral("trained_seconds")] = checkpoint.trainedSeconds;
    trainLog.event(start);

    if (env.stopRequested())
        return interrupted(TaskText::tr("start-up"));

    if (needsTraining) {
        record.state = FarmCutState::Training;
        writeTaskRecord(folder.path(), record);
        say(checkpoint.exists ? TaskText::tr("training, continuing from iteration %1").arg(checkpoint.iteration)
                              : TaskText::tr("training from scratch"));
        QStringList args{QStringLiteral("train"), QStringLiteral("--model"), model, QStringLiteral("--resume"),
                         QStringLiteral("--progress"), QStringLiteral("json"), QStringLiteral("--preset"), settings.preset,
                         QStringLiteral("--device"), settings.device, QStringLiteral("--threads"), QString::number(threads)};
        if (settings.iterations > 0)
            args << QStringLiteral("--iterations") << QString::number(settings.iterations);
        if (budgetSeconds > 0)
            args << QStringLiteral("--minutes") << QString::number(std::max(remainingSeconds, 1.0) / 60.0, 'g', 10);
        if (settings.checkpointMinutes > 0)
            args << QStringLiteral("--checkpoint-minutes") << QString::number(settings.checkpointMinutes, 'g', 10);
        // "--": a cut path is never read as an option, whatever it looks like.
        args << QStringLiteral("--") << cut.source;
        const qint64 logOffset = fileSize(taskLog);
        const ChildResult r = runChild(env, args, taskLog, [&](const QByteArray &line) { trainLog.line(line); }, QString());
        trainLog.finish();
        if (r.stopForwarded || env.stopRequested() || env.timeLimitWarning() || (r.started && !r.crashed && r.exitCode == 130))
            return interrupted(TaskText::tr("training"));
        if (!r.started || r.crashed || r.exitCode != 0)
            return failed(childFailure(r, QStringLiteral("train"), logOffset));
        checkpoint = readCheckpointState(model);
        record.iteration = checkpoint.iteration;
        record.trainedSeconds = checkpoint.trainedSeconds;
    }

    record.state = FarmCutState::Generating;
    writeTaskRecord(folder.path(), record);
    if (sheetChanged && !needsTraining)
        say(TaskText::tr("the timesheet %1 changed since the inbetweens were made; generating again").arg(cut.timesheet));
    say(TaskText::tr("generating ×%1 from iteration %2").arg(settings.factor).arg(checkpoint.iteration));
    // Read again: the sheet may have been edited while the cut trained.
    const QString generatedDigest = timesheetDigest(cut.timesheet);
    QStringList args{QStringLiteral("generate"), QStringLiteral("--model"), model, QStringLiteral("--out"), framesDir,
                     QStringLiteral("--factor"), QString::number(settings.factor), QStringLiteral("--device"), settings.device,
                     QStringLiteral("--threads"), QString::number(threads), QStringLiteral("--progress"), QStringLiteral("json")};
    // The sequence plus what the cut's timesheet needs beyond it, kept as the
    // window keeps a result, so the cut opens there with its timing.
    if (!cut.timesheet.isEmpty())
        args << QStringLiteral("--with-timesheet") << cut.timesheet;
    args << QStringLiteral("--") << cut.source;
    const qint64 logOffset = fileSize(taskLog);
    const ChildResult r = runChild(env, args, taskLog, {}, folder.filePath(farm::generateLogFile()));
    if (r.stopForwarded || env.stopRequested() || env.timeLimitWarning() || (r.started && !r.crashed && r.exitCode == 130))
        return interrupted(TaskText::tr("generation"));
    if (!r.started || r.crashed || r.exitCode != 0)
        return failed(childFailure(r, QStringLiteral("generate"), logOffset));

    // A project file, so the GUI opens this cut like one trained at the desk.
    Project project;
    project.cutFolder = cut.source.toStdString();
    project.checkpoint = model.toStdString();
    project.generatedFolder = framesDir.toStdString();
    project.generatedFactor = settings.factor;
    project.timesheetFile = cut.timesheet.toStdString();
    project.training = checkpoint.settings;
    const Status saved = saveProject(project, folder.filePath(farm::projectFile()).toStdString());
    if (!saved.ok())
        say(TaskText::tr("could not write the project file: %1").arg(QString::fromStdString(saved.message)));

    record.state = FarmCutState::Generated;
    record.reason.clear();
    record.timesheetDigest = generatedDigest;
    record.frames = generatedFrameCount(folder.path());
    writeTaskRecord(folder.path(), record);
    QJsonObject end;
    end[QStringLiteral("event")] = QStringLiteral("task-end");
    end[QStringLiteral("time")] = isoNow();
    end[QStringLiteral("result")] = QStringLiteral("generated");
    end[QStringLiteral("iteration")] = double(checkpoint.iteration);
    end[QStringLiteral("frames")] = record.frames;
    trainLog.event(end);
    say(TaskText::tr("generated %1 frames").arg(record.frames));
    return Status::success();
}

} // namespace ib
