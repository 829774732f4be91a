// `inbetween farm`: an episode's cuts through Slurm.
//
//   farm submit CUT... --out ROOT   writes the manifest and one job-array
//                                   script, submits it with sbatch
//   farm run-task ROOT INDEX        what each array task runs
//   farm status ROOT                per cut: queued, training, generated...
//
// See core/farm/ and docs/farm.md.

#include "cli/Commands.h"
#include "cli/CommandSupport.h"
#include "cli/TerminalProgress.h"
#include "farm/FarmEpisode.h"
#include "farm/FarmStatus.h"
#include "farm/FarmTask.h"
#include "farm/SlurmScript.h"
#include "io/AtomicFile.h"
#include "io/Cut.h"
#include "timing/Xdts.h"
#include "training/TrainingSettings.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSet>
#include <QSysInfo>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>

namespace ib::cli {
namespace {
struct FarmText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

std::atomic<bool> g_timeLimitWarning{false};
extern "C" void onTimeLimitSignal(int) { g_timeLimitWarning.store(true); }

int farmUsage()
{
    std::fprintf(stderr, "%s\n", FarmText::tr(
        "Usage: inbetween farm submit CUT... --out ROOT [--preset P] [--minutes M | --iterations N]\n"
        "                          [--partition NAME] [--gpus-per-job N] [--factor 2|4] [--dry-run]\n"
        "       inbetween farm status ROOT [--json]\n"
        "       inbetween farm run-task ROOT INDEX   (what each Slurm array task runs)\n"
        "\n"
        "Run 'inbetween farm COMMAND --help' for the options of a command.").toLocal8Bit().constData());
    return exitCodeFor(StatusCode::UsageError);
}

QString jsonText(const QJsonObject &o) { return QString::fromUtf8(QJsonDocument(o).toJson()); }

bool readPositiveInt(const QString &text, int *value, int minimum)
{
    bool ok = false;
    *value = text.toInt(&ok);
    return ok && *value >= minimum;
}

// States in which a Slurm job still holds or waits for a slot.
bool isActiveSlurmState(const QString &state)
{
    static const QStringList active{QStringLiteral("PENDING"), QStringLiteral("RUNNING"), QStringLiteral("CONFIGURING"),
                                    QStringLiteral("COMPLETING"), QStringLiteral("REQUEUED"), QStringLiteral("REQUEUE_HOLD"),
                                    QStringLiteral("REQUEUE_FED"), QStringLiteral("RESIZING"), QStringLiteral("SUSPENDED"),
                                    QStringLiteral("SIGNALING"), QStringLiteral("STAGE_OUT")};
    return active.contains(state);
}

Status writeCutInfo(const QString &root, const FarmCut &cut, const FarmSettings &settings)
{
    // For people and the GUI: which cut this folder belongs to, and where
    // its model and frames are.
    QJsonObject o;
    o[QStringLiteral("task")] = cut.task;
    o[QStringLiteral("name")] = cut.name;
    o[QStringLiteral("source")] = cut.source;
    o[QStringLiteral("model")] = farm::modelFile();
    o[QStringLiteral("frames")] = farm::framesFolder();
    o[QStringLiteral("factor")] = settings.factor;
    o[QStringLiteral("preset")] = settings.preset;
    if (!cut.timesheet.isEmpty())
        o[QStringLiteral("timesheet")] = cut.timesheet;
    const QString folder = QDir(root).filePath(cut.folder);
    if (!QDir().mkpath(folder))
        return Status::failure(FarmText::tr("Cannot create %1").arg(folder).toStdString());
    return writeFileAtomic(QDir(folder).filePath(farm::cutInfoFile()).toStdString(), QJsonDocument(o).toJson().toStdString());
}

int runSubmit(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("CUT"), FarmText::tr("Folders of the cuts' drawings."), QStringLiteral("CUT..."));
    const QCommandLineOption out(QStringLiteral("out"), FarmText::tr("Episode folder on the filesystem shared with the nodes."), QStringLiteral("ROOT"));
    const QCommandLineOption preset(QStringLiteral("preset"), FarmText::tr("Preset: %1 (default %2).").arg(QString::fromStdString(presetList()), QLatin1String(kDefaultPreset)), QStringLiteral("P"), QLatin1String(kDefaultPreset));
    const QCommandLineOption minutes(QStringLiteral("minutes"), FarmText::tr("Training budget of each cut in minutes, over all its runs (default 60 unless --iterations)."), QStringLiteral("M"));
    const QCommandLineOption iterations(QStringLiteral("iterations"), FarmText::tr("Train each cut to N iterations."), QStringLiteral("N"));
    const QCommandLineOption factor(QStringLiteral("factor"), FarmText::tr("2 or 4 (default 4)."), QStringLiteral("F"), QStringLiteral("4"));
    const QCommandLineOption partition(QStringLiteral("partition"), FarmText::tr("Slurm partition (default: the cluster's)."), QStringLiteral("NAME"));
    const QCommandLineOption gpus(QStringLiteral("gpus-per-job"), FarmText::tr("GPUs per cut (--gres=gpu:N); trains on CUDA."), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption cpus(QStringLiteral("cpus-per-job"), FarmText::tr("CPU cores per cut (default 4)."), QStringLiteral("N"), QStringLiteral("4"));
    const QCommandLineOption timeLimit(QStringLiteral("time-limit"), FarmText::tr("Slurm time limit of one run of a task in minutes; a task that reaches it checkpoints and requeues itself (default: the partition's)."), QStringLiteral("MIN"));
    const QCommandLineOption maxRunning(QStringLiteral("max-running"), FarmText::tr("At most N cuts at once (default: no limit)."), QStringLiteral("N"));
    const QCommandLineOption jobName(QStringLiteral("job-name"), FarmText::tr("Slurm job name (default inbetween)."), QStringLiteral("NAME"), QStringLiteral("inbetween"));
    const QCommandLineOption threads(QStringLiteral("threads"), FarmText::tr("Compute threads of a task (default: the CPUs Slurm gives it)."), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption device(QStringLiteral("device"), FarmText::tr("auto, cpu or cuda (default auto; cuda with --gpus-per-job)."), QStringLiteral("D"), QStringLiteral("auto"));
    const QCommandLineOption checkpointMinutes(QStringLiteral("checkpoint-minutes"), FarmText::tr("Minutes between checkpoints (default: the preset's)."), QStringLiteral("M"));
    const QCommandLineOption sbatchOption(QStringLiteral("sbatch-option"), FarmText::tr("Extra option for sbatch, e.g. --sbatch-option=--account=anim (repeatable)."), QStringLiteral("OPT"));
    const QCommandLineOption binary(QStringLiteral("binary"), FarmText::tr("The inbetween binary as the nodes see it (default: this one)."), QStringLiteral("PATH"));
    const QCommandLineOption dryRun(QStringLiteral("dry-run"), FarmText::tr("Write the manifest and the script, do not submit."));
    parser.addOptions({out, preset, minutes, iterations, factor, partition, gpus, cpus, timeLimit, maxRunning, jobName, threads,
                       device, checkpointMinutes, sbatchOption, binary, dryRun});
    if (auto code = parseOrExit(parser, arguments, FarmText::tr("Train and generate every cut of an episode as one Slurm job array.")))
        return *code;
    const QStringList cutArgs = parser.positionalArguments();
    if (cutArgs.isEmpty())
        return usageError(FarmText::tr("farm submit needs at least one CUT folder"));
    if (!parser.isSet(out))
        return usageError(FarmText::tr("farm submit needs --out ROOT"));

    FarmSettings settings;
    settings.preset = parser.value(preset);
    if (!presetSettings(settings.preset.toStdString())) {
        QStringList names;
        for (const auto &n : presetNames())
            names << QString::fromStdString(n);
        return usageError(FarmText::tr("Unknown preset '%1' (choose %2)").arg(settings.preset, names.join(QStringLiteral(", "))));
    }
    bool ok = false;
    if (parser.isSet(minutes)) {
        settings.minutes = parser.value(minutes).toDouble(&ok);
        if (!ok || !std::isfinite(settings.minutes) || settings.minutes <= 0)
            return usageError(FarmText::tr("--minutes needs a positive number"));
    }
    if (parser.isSet(iterations)) {
        settings.iterations = parser.value(iterations).toLongLong(&ok);
        if (!ok || settings.iterations <= 0)
            return usageError(FarmText::tr("--iterations needs a positive whole number"));
    }
    // A task without a budget would hold its slot until the time limit,
    // requeue itself and go on for ever.
    if (settings.minutes <= 0 && settings.iterations <= 0)
        settings.minutes = 60;
    if (!readPositiveInt(parser.value(factor), &settings.factor, 2) || (settings.factor != 2 && settings.factor != 4))
        return usageError(FarmText::tr("--factor must be 2 or 4"));
    if (!readPositiveInt(parser.value(threads), &settings.threads, 0))
        return usageError(FarmText::tr("--threads needs a whole number"));
    SlurmScriptOptions slurm;
    if (!readPositiveInt(parser.value(gpus), &slurm.gpusPerTask, 0))
        return usageError(FarmText::tr("--gpus-per-job needs a whole number"));
    if (!readPositiveInt(parser.value(cpus), &slurm.cpusPerTask, 1))
        return usageError(FarmText::tr("--cpus-per-job needs a positive whole number"));
    if (parser.isSet(timeLimit) && !readPositiveInt(parser.value(timeLimit), &slurm.timeLimitMinutes, 1))
        return usageError(FarmText::tr("--time-limit needs a positive number of minutes"));
    if (parser.isSet(maxRunning) && !readPositiveInt(parser.value(maxRunning), &slurm.maxRunning, 1))
        return usageError(FarmText::tr("--max-running needs a positive whole number"));
    slurm.signalLeadSeconds = signalLeadFor(slurm.timeLimitMinutes);
    slurm.partition = parser.value(partition);
    slurm.jobName = parser.value(jobName);
    settings.device = parser.value(device);
    if (settings.device != QLatin1String("auto") && settings.device != QLatin1String("cpu") && settings.device != QLatin1String("cuda"))
        return usageError(FarmText::tr("--device must be auto, cpu or cuda"));
    if (slurm.gpusPerTask > 0 && settings.device == QLatin1String("auto"))
        settings.device = QStringLiteral("cuda"); // fail loudly on a node without CUDA, never train on its CPU unseen
    if (parser.isSet(checkpointMinutes)) {
        settings.checkpointMinutes = parser.value(checkpointMinutes).toDouble(&ok);
        if (!ok || !std::isfinite(settings.checkpointMinutes) || settings.checkpointMinutes * 60.0 < kMinCheckpointIntervalSeconds
            || settings.checkpointMinutes * 60.0 > 1e7)
            return usageError(FarmText::tr("--checkpoint-minutes needs a number of minutes from %1 (one second) up")
                                  .arg(kMinCheckpointIntervalSeconds / 60.0, 0, 'g', 3));
    }
    const QString program = parser.isSet(binary) ? QFileInfo(parser.value(binary)).absoluteFilePath()
                                                 : QCoreApplication::applicationFilePath();

    // The cuts: absolute paths, each a folder of at least three drawings.
    FarmEpisode episode;
    episode.settings = settings;
    QSet<QString> seen;
    for (const QString &arg : cutArgs) {
        const QFileInfo info(arg);
        if (!info.isDir())
            return report(Status::badInput(FarmText::tr("%1 is not a folder").arg(arg).toStdString()));
        const QString source = info.canonicalFilePath();
        if (seen.contains(source))
            return usageError(FarmText::tr("%1 is given twice").arg(arg));
        seen.insert(source);
        auto files = listCutFolder(source.toStdString());
        if (!files.ok())
            return report(files.status());
        if (files->size() < 3)
            return report(Status::badInput(FarmText::tr("%1 has %2 drawings; training needs at least 3").arg(arg, QString::number(files->size())).toStdString()));
        FarmCut cut;
        cut.task = int(episode.cuts.size()) + 1;
        cut.name = QFileInfo(source).fileName();
        cut.source = source;
        // The cut's own timesheet, as the window would open it. Read now, so
        // that a damaged sheet stops the submission instead of a task hours later.
        const std::filesystem::path sheet = findTimesheet(source.toStdString());
        if (!sheet.empty()) {
            auto read = readXdts(sheet);
            if (!read.ok())
                return report(read.status());
            cut.timesheet = QString::fromStdString(sheet.string());
        }
        episode.cuts.push_back(cut);
    }
    for (FarmCut &cut : episode.cuts)
        cut.folder = cutFolderName(cut.task, cut.name, int(episode.cuts.size()));
    slurm.taskCount = int(episode.cuts.size());

    const QString root = QFileInfo(parser.value(out)).absoluteFilePath();
    if (!QDir().mkpath(root))
        return report(Status::failure(FarmText::tr("Cannot create %1").arg(root).toStdString()));
    // Submitting the same episode again continues it (tasks resume or skip
    // what is done); another episode in the same folder would mix files.
    if (QFileInfo::exists(farm::manifestPath(root))) {
        auto existing = readEpisode(root);
        if (!existing.ok())
            return report(existing.status());
        bool same = existing->cuts.size() == episode.cuts.size();
        for (size_t i = 0; same && i < episode.cuts.size(); ++i)
            same = existing->cuts[i].source == episode.cuts[i].source && existing->cuts[i].folder == episode.cuts[i].folder;
        if (!same)
            return report(Status::badInput(FarmText::tr("%1 already holds another episode (%2 cuts); choose another --out")
                                               .arg(root, QString::number(existing->cuts.size())).toStdString()));
        if (!parser.isSet(dryRun)) {
            QString note;
            const auto tasks = querySlurm(submittedJobIds(root), &note);
            for (const auto &entry : tasks)
                if (isActiveSlurmState(entry.second.state))
                    return report(Status::badInput(FarmText::tr("Job %1 of this episode is still %2; wait for it or scancel it first")
                                                       .arg(entry.second.jobId, entry.second.state.toLower()).toStdString()));
        }
        printError(FarmText::tr("Continuing the episode in %1: finished cuts are kept, the others resume").arg(root));
    }

    auto script = slurmBatchScript(slurm);
    if (!script.ok())
        return report(script.status());
    Status s = writeEpisode(root, episode);
    for (size_t i = 0; s.ok() && i < episode.cuts.size(); ++i)
        s = writeCutInfo(root, episode.cuts[i], settings);
    if (s.ok() && !QDir().mkpath(farm::slurmOutputFolder(root)))
        s = Status::failure(FarmText::tr("Cannot create %1").arg(farm::slurmOutputFolder(root)).toStdString());
    if (s.ok())
        s = writeFileAtomic(farm::scriptPath(root).toStdString(), script->toStdString());
    if (!s.ok())
        return report(s);
    QFile::setPermissions(farm::scriptPath(root), QFile::permissions(farm::scriptPath(root)) | QFileDevice::ExeOwner);

    // Everything user-given travels as separate arguments, never as shell text.
    QStringList sbatchArgs{QStringLiteral("--parsable"), QStringLiteral("--chdir=") + root};
    sbatchArgs << parser.values(sbatchOption);
    sbatchArgs << farm::relativeScriptPath() << program;
    if (parser.isSet(dryRun)) {
        printLine(farm::scriptPath(root));
        printError(FarmText::tr("Wrote %1 cuts to %2 and the job-array script %3 (not submitted). To submit it:\n  cd %4 && sbatch %5")
                       .arg(episode.cuts.size()).arg(farm::manifestPath(root), farm::scriptPath(root),
                                                     shellQuotedForDisplay({root}), shellQuotedForDisplay(sbatchArgs)));
        return 0;
    }

    QProcess sbatch;
    sbatch.setWorkingDirectory(root);
    sbatch.start(QStringLiteral("sbatch"), sbatchArgs);
    if (!sbatch.waitForStarted(30000))
        return report(Status::failure(FarmText::tr("Cannot run sbatch (%1): is this a Slurm submit host? "
                                                   "--dry-run writes the script without submitting")
                                          .arg(sbatch.errorString()).toStdString()));
    if (!sbatch.waitForFinished(120000)) {
        sbatch.kill();
        sbatch.waitForFinished(5000);
        return report(Status::failure(FarmText::tr("sbatch did not answer within two minutes").toStdString()));
    }
    const QString sbatchOut = QString::fromLocal8Bit(sbatch.readAllStandardOutput()).trimmed();
    const QString sbatchErr = QString::fromLocal8Bit(sbatch.readAllStandardError()).trimmed();
    if (sbatch.exitStatus() != QProcess::NormalExit || sbatch.exitCode() != 0)
        return report(Status::failure(FarmText::tr("sbatch refused the job: %1").arg(sbatchErr.isEmpty() ? sbatchOut : sbatchErr).toStdString()));
    // --parsable prints "id" or "id;cluster".
    const QString jobId = sbatchOut.section(QLatin1Char('\n'), -1).section(QLatin1Char(';'), 0, 0).trimmed();
    bool numeric = false;
    jobId.toLongLong(&numeric);
    if (!numeric)
        return report(Status::failure(FarmText::tr("sbatch answered '%1', which is not a job id").arg(sbatchOut).toStdString()));
    s = recordSubmittedJob(root, jobId);
    if (!s.ok())
        printError(QString::fromStdString(s.message));
    printLine(jobId);
    printError(FarmText::tr("Submitted %1 cuts as job array %2. Follow it with: inbetween farm status %3")
                   .arg(episode.cuts.size()).arg(jobId, shellQuotedForDisplay({root})));
    return 0;
}

int runTask(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("ROOT"), FarmText::tr("Episode folder."));
    parser.addPositionalArgument(QStringLiteral("INDEX"), FarmText::tr("The cut's task number (SLURM_ARRAY_TASK_ID)."));
    const QCommandLineOption threads(QStringLiteral("threads"), FarmText::tr("Compute threads (default: the episode's, else the CPUs Slurm gives the task)."), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption progressSeconds(QStringLiteral("progress-log-seconds"), FarmText::tr("Seconds between progress lines in train.jsonl (default 5)."), QStringLiteral("S"), QStringLiteral("5"));
    parser.addOptions({threads, progressSeconds});
    if (auto code = parseOrExit(parser, arguments, FarmText::tr("Train and generate one cut of an episode (what each Slurm array task runs).")))
        return *code;
    if (parser.positionalArguments().size() != 2)
        return usageError(FarmText::tr("farm run-task needs ROOT and INDEX"));
    int index = 0;
    if (!readPositiveInt(parser.positionalArguments().at(1), &index, 1))
        return usageError(FarmText::tr("INDEX must be a positive whole number"));

    // Installed before anything slow: USR1's default action would end us.
    struct sigaction sa = {};
    sa.sa_handler = onTimeLimitSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGUSR1, &sa, nullptr);

    const QProcessEnvironment system = QProcessEnvironment::systemEnvironment();
    FarmTaskEnvironment env;
    env.program = QCoreApplication::applicationFilePath();
    env.stopRequested = [] { return interrupted(); };
    env.timeLimitWarning = [] { return g_timeLimitWarning.load(); };
    env.message = [](const QString &text) { printError(FarmText::tr("inbetween farm: %1").arg(text)); };
    if (!readPositiveInt(parser.value(threads), &env.forcedThreads, 0))
        return usageError(FarmText::tr("--threads needs a whole number"));
    bool ok = false;
    env.progressLogSeconds = parser.value(progressSeconds).toDouble(&ok);
    if (!ok || env.progressLogSeconds < 0)
        return usageError(FarmText::tr("--progress-log-seconds needs a number"));
    // The CPUs Slurm gave this task: its share, not the whole node's cores.
    for (const QString &name : {QStringLiteral("SLURM_CPUS_PER_TASK"), QStringLiteral("SLURM_CPUS_ON_NODE")}) {
        const int n = system.value(name).toInt(&ok);
        if (ok && n > 0) {
            env.defaultThreads = n;
            break;
        }
    }
    env.jobId = system.value(QStringLiteral("SLURM_JOB_ID"));
    env.restartCount = system.value(QStringLiteral("SLURM_RESTART_COUNT")).toInt();
    env.host = QSysInfo::machineHostName();
    const QString root = QFileInfo(parser.positionalArguments().at(0)).absoluteFilePath();
    return report(runFarmTask(root, index, env));
}

QString elided(const QString &text, int width)
{
    return text.size() <= width ? text : text.left(width - 1) + QChar(0x2026);
}

QString stateWord(FarmCutState state)
{
    switch (state) {
    case FarmCutState::Queued: return FarmText::tr("queued");
    case FarmCutState::Training: return FarmText::tr("training");
    case FarmCutState::Interrupted: return FarmText::tr("interrupted");
    case FarmCutState::Requeued: return FarmText::tr("requeued");
    case FarmCutState::Generating: return FarmText::tr("generating");
    case FarmCutState::Generated: return FarmText::tr("generated");
    case FarmCutState::Failed: return FarmText::tr("failed");
    }
    return QString();
}

QString detailsOf(const FarmCutReport &r)
{
    // A task killed without a chance to write (SIGKILL, a lost node) leaves
    // "training" behind; Slurm knows better.
    const bool working = r.state == FarmCutState::Training || r.state == FarmCutState::Generating;
    if (working && r.slurm && r.slurm->state != QLatin1String("RUNNING") && r.slurm->state != QLatin1String("COMPLETING"))
        return FarmText::tr("the task is no longer running (Slurm: %1); it continues from iteration %2 when it runs again")
            .arg(r.slurm->state.toLower()).arg(r.record ? r.record->iteration : 0);
    switch (r.state) {
    case FarmCutState::Queued:
        return FarmText::tr("not started");
    case FarmCutState::Training:
        if (!r.progress)
            return FarmText::tr("starting");
        return FarmText::tr("iteration %1%2  loss %3  ETA %4")
            .arg(r.progress->iteration)
            .arg(r.progress->targetIterations > 0 ? QStringLiteral("/%1").arg(r.progress->targetIterations) : QString())
            .arg(r.progress->smoothedLoss, 0, 'f', 5)
            .arg(QString::fromStdString(formatDuration(r.progress->etaSeconds)));
    case FarmCutState::Generating:
        return FarmText::tr("trained to iteration %1").arg(r.record ? r.record->iteration : 0);
    case FarmCutState::Generated:
        return FarmText::tr("%1 frames, trained to iteration %2").arg(r.frames).arg(r.record ? r.record->iteration : 0);
    case FarmCutState::Interrupted:
    case FarmCutState::Requeued:
    case FarmCutState::Failed:
        return r.record ? r.record->reason : QString();
    }
    return QString();
}

int runStatus(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("ROOT"), FarmText::tr("Episode folder."));
    const QCommandLineOption json(QStringLiteral("json"), FarmText::tr("Print one JSON document instead of a table."));
    const QCommandLineOption noSlurm(QStringLiteral("no-slurm"), FarmText::tr("Do not ask squeue/sacct."));
    const QCommandLineOption threads(QStringLiteral("threads"), FarmText::tr("Ignored (accepted like the other commands)."), QStringLiteral("N"));
    parser.addOptions({json, noSlurm, threads});
    if (auto code = parseOrExit(parser, arguments, FarmText::tr("Show the state of every cut of an episode.")))
        return *code;
    if (parser.positionalArguments().size() != 1)
        return usageError(FarmText::tr("farm status needs ROOT"));
    const QString root = QFileInfo(parser.positionalArguments().front()).absoluteFilePath();
    auto episode = readEpisode(root);
    if (!episode.ok())
        return report(episode.status());

    const QStringList jobs = submittedJobIds(root);
    QString slurmNote;
    std::map<int, SlurmTaskInfo> slurm;
    if (!parser.isSet(noSlurm) && !jobs.isEmpty())
        slurm = querySlurm(jobs, &slurmNote);
    std::vector<FarmCutReport> reports;
    std::map<FarmCutState, int> counts;
    for (const FarmCut &cut : episode->cuts) {
        FarmCutReport r = reportCut(root, cut);
        const auto it = slurm.find(cut.task);
        if (it != slurm.end())
            r.slurm = it->second;
        ++counts[r.state];
        reports.push_back(std::move(r));
    }

    if (parser.isSet(json)) {
        QJsonArray cuts;
        for (const FarmCutReport &r : reports) {
            QJsonObject o;
            o[QStringLiteral("task")] = r.cut.task;
            o[QStringLiteral("name")] = r.cut.name;
            o[QStringLiteral("source")] = r.cut.source;
            o[QStringLiteral("folder")] = QDir(root).filePath(r.cut.folder);
            o[QStringLiteral("state")] = QLatin1String(farmCutStateName(r.state));
            if (r.record) {
                o[QStringLiteral("reason")] = r.record->reason;
                o[QStringLiteral("checkpoint_iteration")] = double(r.record->iteration);
                o[QStringLiteral("restart_count")] = r.record->restartCount;
            }
            if (r.progress) {
                o[QStringLiteral("iteration")] = double(r.progress->iteration);
                o[QStringLiteral("target_iterations")] = double(r.progress->targetIterations);
                o[QStringLiteral("loss")] = r.progress->smoothedLoss;
                o[QStringLiteral("eta_seconds")] = r.progress->etaSeconds;
            }
            o[QStringLiteral("frames")] = r.frames;
            if (r.slurm) {
                o[QStringLiteral("slurm_job")] = r.slurm->jobId;
                o[QStringLiteral("slurm_state")] = r.slurm->state;
                o[QStringLiteral("slurm_where")] = r.slurm->where;
            }
            cuts.append(o);
        }
        QJsonObject top;
        top[QStringLiteral("root")] = root;
        top[QStringLiteral("jobs")] = QJsonArray::fromStringList(jobs);
        if (!slurmNote.isEmpty())
            top[QStringLiteral("slurm_note")] = slurmNote;
        top[QStringLiteral("cuts")] = cuts;
        std::fprintf(stdout, "%s", jsonText(top).toUtf8().constData());
        return 0;
    }

    // Multi-argument arg(): a '%' in a user's name is never taken for a placeholder.
    printLine(FarmText::tr("Episode %1: %2 cuts%3").arg(root, QString::number(episode->cuts.size()),
                  jobs.isEmpty() ? FarmText::tr(", not submitted") : FarmText::tr(", job %1").arg(jobs.join(QStringLiteral(", ")))));
    int nameWidth = 4;
    for (const FarmCutReport &r : reports)
        nameWidth = std::max(nameWidth, int(std::min<qsizetype>(r.cut.name.size(), 32)));
    for (const FarmCutReport &r : reports) {
        QString line = QString::number(r.cut.task).rightJustified(4) + QLatin1String("  ")
                       + elided(r.cut.name, 32).leftJustified(nameWidth) + QLatin1String("  ")
                       + stateWord(r.state).leftJustified(11) + QLatin1String("  ") + detailsOf(r);
        if (r.slurm)
            line += QStringLiteral("  [%1 %2%3]").arg(r.slurm->jobId, r.slurm->state,
                                                      r.slurm->where.isEmpty() ? QString() : QLatin1Char(' ') + r.slurm->where);
        printLine(line);
    }
    QStringList summary;
    for (const auto &entry : counts)
        summary << QStringLiteral("%1 %2").arg(entry.second).arg(stateWord(entry.first));
    printLine(summary.join(QStringLiteral(", ")));
    if (!slurmNote.isEmpty())
        printError(FarmText::tr("Note: %1").arg(slurmNote));
    return 0;
}
} // namespace

int runFarm(const QStringList &arguments)
{
    if (arguments.isEmpty())
        return farmUsage();
    QStringList rest = arguments;
    const QString sub = rest.takeFirst();
    if (sub == QLatin1String("submit"))
        return runSubmit(rest);
    if (sub == QLatin1String("status"))
        return runStatus(rest);
    if (sub == QLatin1String("run-task"))
        return runTask(rest);
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h") || sub == QLatin1String("help")) {
        farmUsage();
        return 0;
    }
    printError(FarmText::tr("inbetween: unknown farm command '%1'").arg(sub));
    return farmUsage();
}
} // namespace ib::cli
