// `inbetween farm` without Slurm: the script and manifest of `submit`
// (--dry-run, and with a stand-in sbatch that records its arguments),
// `run-task` on a tiny cut, stop and resume, the time-limit requeue (with
// a stand-in scontrol), and `status`. The cut folders are named to break
// anything that lets a shell see them; the test checks nothing ran.

#include "TestSupport.h"
#include "farm/FarmEpisode.h"
#include "farm/FarmStatus.h"
#include "farm/SlurmScript.h"
#include "project/Project.h"
#include "timing/Xdts.h"
#include "training/TrainingSettings.h"

#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <functional>

using namespace ib;

namespace {
// Spaces, both quotes, command substitution, backticks, a separator and
// Japanese: every one of them means something to a shell.
const QString kHostileName = QStringLiteral("カット 12 'a' $(touch pwned) `touch pwned-bt`; touch \"pwned-q\"");
const QString kHostileName2 = QStringLiteral("カット 12 \"a\" $(touch pwned2)");

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};
} // namespace

class TestFarm : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_tmp;
    QString m_work;   // the working directory of every process we start
    QString m_bin;    // stand-ins for sbatch, squeue, scontrol
    QString m_cut1, m_cut2, m_cut3;

    QString path(const QString &rel) const { return QDir(m_tmp.path()).filePath(rel); }

    Run run(const QStringList &arguments, const QMap<QString, QString> &extraEnv = {}, int timeoutSeconds = 300,
            const std::function<void(QProcess &)> &whileRunning = {})
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("OMP_NUM_THREADS"), QStringLiteral("1"));
        env.insert(QStringLiteral("PATH"), m_bin + QLatin1Char(':') + env.value(QStringLiteral("PATH")));
        env.insert(QStringLiteral("FAKE_LOG"), path(QStringLiteral("fake.log")));
        for (auto it = extraEnv.cbegin(); it != extraEnv.cend(); ++it)
            env.insert(it.key(), it.value());
        for (const QString &name : {QStringLiteral("SLURM_JOB_ID"), QStringLiteral("SLURM_ARRAY_TASK_ID"), QStringLiteral("SLURM_CPUS_PER_TASK")})
            if (!extraEnv.contains(name))
                env.remove(name);
        p.setProcessEnvironment(env);
        p.setWorkingDirectory(m_work);
        p.start(test::cliPath(), arguments);
        Run r;
        if (!p.waitForStarted(30000))
            return r;
        if (whileRunning)
            whileRunning(p);
        if (!p.waitForFinished(timeoutSeconds * 1000)) {
            p.kill();
            p.waitForFinished();
            r.err = QStringLiteral("timed out");
            return r;
        }
        r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
        r.out = QString::fromUtf8(p.readAllStandardOutput());
        r.err = QString::fromUtf8(p.readAllStandardError());
        return r;
    }

    static QJsonObject readJson(const QString &file)
    {
        QFile f(file);
        if (!f.open(QIODevice::ReadOnly))
            return {};
        return QJsonDocument::fromJson(f.readAll()).object();
    }
    static QList<QJsonObject> readJsonLines(const QString &file)
    {
        QList<QJsonObject> out;
        QFile f(file);
        if (!f.open(QIODevice::ReadOnly))
            return out;
        for (const QByteArray &line : f.readAll().split('\n'))
            if (!line.trimmed().isEmpty())
                out << QJsonDocument::fromJson(line).object();
        return out;
    }
    static QStringList filesUnder(const QString &dir)
    {
        QStringList out;
        QDirIterator it(dir, QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
        while (it.hasNext())
            out << QDir(dir).relativeFilePath(it.next());
        out.sort();
        return out;
    }
    static void writeExecutable(const QString &file, const QByteArray &text)
    {
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(text);
        f.close();
        QVERIFY(f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner));
    }
    // Waits until the cut's train.jsonl shows a training iteration ≥ n.
    static bool waitForIteration(const QString &trainLog, qint64 n, int timeoutSeconds)
    {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < timeoutSeconds * 1000) {
            const auto p = lastTrainingProgress(trainLog);
            if (p && p->iteration >= n)
                return true;
            QTest::qWait(100);
        }
        return false;
    }

private Q_SLOTS:
    // Every episode here trains the quick preset: its cuts of three and four
    // line drawings would start from the shipped line-art model with the
    // aligned preset and keep it untrained, and these tests follow training
    // through kills and resumes.
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        m_work = path(QStringLiteral("work"));
        m_bin = path(QStringLiteral("bin"));
        QVERIFY(QDir().mkpath(m_work));
        QVERIFY(QDir().mkpath(m_bin));
        // Stand-ins: record the argument vector exactly (NUL-separated) and
        // the working directory, answer like the real tools.
        writeExecutable(QDir(m_bin).filePath(QStringLiteral("sbatch")),
                        "#!/bin/sh\n{ printf 'sbatch'; printf '\\0%s' \"$@\"; printf '\\0pwd=%s\\n' \"$(pwd -P)\"; } >> \"$FAKE_LOG\"\n"
                        "echo 4242\n");
        writeExecutable(QDir(m_bin).filePath(QStringLiteral("scontrol")),
                        "#!/bin/sh\n{ printf 'scontrol'; printf '\\0%s' \"$@\"; printf '\\n'; } >> \"$FAKE_LOG\"\nexit 0\n");
        writeExecutable(QDir(m_bin).filePath(QStringLiteral("squeue")),
                        "#!/bin/sh\ncase \"$*\" in *--jobs=4242*) echo '4242_2|RUNNING|node7' ;; esac\nexit 0\n");
        writeExecutable(QDir(m_bin).filePath(QStringLiteral("sacct")), "#!/bin/sh\necho 'accounting is off' >&2\nexit 1\n");

        m_cut1 = path(QStringLiteral("cuts/") + kHostileName);
        m_cut2 = path(QStringLiteral("cuts/") + kHostileName2);
        m_cut3 = path(QStringLiteral("cuts/-rf"));
        test::writeCut(m_cut1.toStdString(), test::movingDisc(cv::Size(64, 64), 4, 4.0, 6));
        test::writeCut(m_cut2.toStdString(), test::movingDisc(cv::Size(64, 64), 3, 5.0, 5));
        test::writeCut(m_cut3.toStdString(), test::movingDisc(cv::Size(64, 64), 3, 3.0, 7));
    }

    void sanitizedNames_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("expected");
        QTest::newRow("hostile") << kHostileName << QStringLiteral("カット_12_a_touch_pwned_touch_pwned-bt_touc");
        QTest::newRow("plain") << QStringLiteral("C012") << QStringLiteral("C012");
        QTest::newRow("hidden") << QStringLiteral("..") << QStringLiteral("cut");
        QTest::newRow("option") << QStringLiteral("-rf") << QStringLiteral("rf");
        QTest::newRow("slashes") << QStringLiteral("a/../b") << QStringLiteral("a_.._b");
        QTest::newRow("empty") << QString() << QStringLiteral("cut");
    }
    void sanitizedNames()
    {
        QFETCH(QString, name);
        QFETCH(QString, expected);
        QCOMPARE(sanitizedCutName(name), expected);
        QCOMPARE(cutFolderName(7, name, 3), QStringLiteral("0007-") + expected);
    }

    void manifestRejectsEscapingFolders()
    {
        FarmEpisode e;
        e.cuts.push_back({1, QStringLiteral("a"), QStringLiteral("/x/a"), QStringLiteral("../elsewhere"), {}});
        QVERIFY(!episodeFromJson(episodeToJson(e), QStringLiteral("m")).ok());
        e.cuts[0].folder = QStringLiteral("0001-a");
        QVERIFY(episodeFromJson(episodeToJson(e), QStringLiteral("m")).ok());
        // A timesheet travels as an absolute path, or not at all.
        e.cuts[0].timesheet = QStringLiteral("/x/a/c001.xdts");
        auto read = episodeFromJson(episodeToJson(e), QStringLiteral("m"));
        QVERIFY(read.ok());
        QCOMPARE(read->cuts[0].timesheet, QStringLiteral("/x/a/c001.xdts"));
        e.cuts[0].timesheet = QStringLiteral("c001.xdts");
        QVERIFY(!episodeFromJson(episodeToJson(e), QStringLiteral("m")).ok());
        QJsonObject json = episodeToJson(e);
        QJsonArray cuts = json.value(QStringLiteral("cuts")).toArray();
        QJsonObject first = cuts[0].toObject();
        first[QStringLiteral("timesheet")] = 12;
        cuts[0] = first;
        json[QStringLiteral("cuts")] = cuts;
        QVERIFY(!episodeFromJson(json, QStringLiteral("m")).ok());
        e.cuts[0].timesheet.clear();
        e.cuts.push_back({1, QStringLiteral("b"), QStringLiteral("/x/b"), QStringLiteral("0002-b"), {}});
        QVERIFY(!episodeFromJson(episodeToJson(e), QStringLiteral("m")).ok()); // task 1 twice
    }

    void dryRunScriptNamesNoPath()
    {
        const QString root = path(QStringLiteral("episode dry $(touch pwned-root) 'x'"));
        const Run r = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), m_cut1, m_cut2, m_cut3, QStringLiteral("--out"), root,
                           QStringLiteral("--iterations"), QStringLiteral("4"), QStringLiteral("--dry-run"),
                           QStringLiteral("--partition"), QStringLiteral("gpu-a100"), QStringLiteral("--gpus-per-job"), QStringLiteral("2"),
                           QStringLiteral("--time-limit"), QStringLiteral("90"), QStringLiteral("--max-running"), QStringLiteral("20")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile script(farm::scriptPath(root));
        QVERIFY(script.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(script.readAll());
        for (const QString &forbidden : {QStringLiteral("pwned"), QStringLiteral("カット"), QStringLiteral("touch"),
                                         QStringLiteral("$("), QStringLiteral("`"), m_tmp.path()})
            QVERIFY2(!text.contains(forbidden), qPrintable(forbidden + QStringLiteral(" in:\n") + text));
        for (const QString &expected : {QStringLiteral("#SBATCH --array=1-3%20"), QStringLiteral("#SBATCH --requeue"),
                                        QStringLiteral("#SBATCH --signal=B:USR1@120"), QStringLiteral("#SBATCH --partition=gpu-a100"),
                                        QStringLiteral("#SBATCH --gres=gpu:2"), QStringLiteral("#SBATCH --time=90"),
                                        QStringLiteral("farm run-task . \"${SLURM_ARRAY_TASK_ID")})
            QVERIFY2(text.contains(expected), qPrintable(expected + QStringLiteral(" missing in:\n") + text));

        auto episode = readEpisode(root);
        QVERIFY2(episode.ok(), episode.status().message.c_str());
        QCOMPARE(int(episode->cuts.size()), 3);
        QCOMPARE(episode->cuts[0].source, QFileInfo(m_cut1).canonicalFilePath());
        QCOMPARE(episode->cuts[0].name, kHostileName);
        QCOMPARE(episode->cuts[1].source, QFileInfo(m_cut2).canonicalFilePath());
        QCOMPARE(episode->cuts[2].folder, QStringLiteral("0003-rf"));
        QCOMPARE(episode->settings.device, QStringLiteral("cuda")); // GPUs asked for: never fall back to the CPU unseen
        for (const FarmCut &cut : episode->cuts) {
            const QJsonObject info = readJson(QDir(root).filePath(cut.folder + QStringLiteral("/cut.json")));
            QCOMPARE(info.value(QStringLiteral("source")).toString(), cut.source);
        }
        // A hostile partition name could end the #SBATCH line.
        const Run bad = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), m_cut1, QStringLiteral("--out"), path(QStringLiteral("bad")),
                             QStringLiteral("--dry-run"), QStringLiteral("--partition"), QStringLiteral("gpu\ntouch pwned")});
        QCOMPARE(bad.exitCode, 2);
        // Another episode in the same folder would mix files.
        const Run other = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), m_cut1, QStringLiteral("--out"), root, QStringLiteral("--dry-run")});
        QCOMPARE(other.exitCode, 3);
    }

    void submitPassesArgumentsAsList()
    {
        QFile::remove(path(QStringLiteral("fake.log")));
        const QString root = path(QStringLiteral("episode 'sub' `touch pwned-sub`"));
        const Run r = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), m_cut1, m_cut2, QStringLiteral("--out"), root,
                           QStringLiteral("--iterations"), QStringLiteral("4"), QStringLiteral("--cpus-per-job"), QStringLiteral("1"),
                           QStringLiteral("--sbatch-option=--comment=$(touch pwned-opt) x")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(r.out.trimmed(), QStringLiteral("4242"));
        QFile log(path(QStringLiteral("fake.log")));
        QVERIFY(log.open(QIODevice::ReadOnly));
        const QList<QByteArray> fields = log.readAll().trimmed().split('\0');
        QStringList args;
        for (const QByteArray &f : fields)
            args << QString::fromUtf8(f);
        const QStringList expected{QStringLiteral("sbatch"), QStringLiteral("--parsable"), QStringLiteral("--chdir=") + root,
                                   QStringLiteral("--comment=$(touch pwned-opt) x"), QStringLiteral("farm/episode.sbatch"),
                                   QFileInfo(test::cliPath()).canonicalFilePath(), QStringLiteral("pwd=") + root};
        QCOMPARE(args, expected);
        QCOMPARE(submittedJobIds(root), QStringList{QStringLiteral("4242")});

        // Submitting again while the array is still in the queue would run
        // two tasks on one cut folder: refused (the stand-in squeue says task 2 runs).
        const Run again = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), m_cut1, m_cut2, QStringLiteral("--out"), root,
                               QStringLiteral("--iterations"), QStringLiteral("4")});
        QCOMPARE(again.exitCode, 3);
        QVERIFY2(again.err.contains(QStringLiteral("4242_2")), qPrintable(again.err));

        // status shows the queue next to what the tasks wrote.
        const Run status = run({QStringLiteral("farm"), QStringLiteral("status"), root});
        QVERIFY2(status.exitCode == 0, qPrintable(status.err));
        QVERIFY2(status.out.contains(QStringLiteral("RUNNING node7")), qPrintable(status.out));
        QVERIFY2(status.out.contains(QStringLiteral("queued")), qPrintable(status.out));
    }

    void runTaskTrainsAndGeneratesInItsFolder()
    {
        const QString root = path(QStringLiteral("episode run"));
        Run r = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), m_cut1, m_cut2, QStringLiteral("--out"), root,
                     QStringLiteral("--iterations"), QStringLiteral("3"), QStringLiteral("--dry-run")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        auto episode = readEpisode(root);
        QVERIFY(episode.ok());
        const QStringList before = filesUnder(root);

        r = run({QStringLiteral("farm"), QStringLiteral("run-task"), root, QStringLiteral("1"), QStringLiteral("--threads"), QStringLiteral("1")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));

        const QString folder = QDir(root).filePath(episode->cuts[0].folder);
        // 4 drawings ×4: 4(n−1)+1 frames.
        QCOMPARE(generatedFrameCount(folder), 13);
        QCOMPARE(QDir(folder + QStringLiteral("/frames")).entryList({QStringLiteral("*.png")}, QDir::Files).size(), 13);
        const auto record = readTaskRecord(folder);
        QVERIFY(record);
        QCOMPARE(record->state, FarmCutState::Generated);
        QCOMPARE(record->iteration, qint64(3));
        QCOMPARE(record->frames, 13);
        const auto events = readJsonLines(QDir(folder).filePath(farm::trainLogFile()));
        QVERIFY(!events.isEmpty());
        QCOMPARE(events.front().value(QStringLiteral("event")).toString(), QStringLiteral("task-start"));
        QCOMPARE(events.back().value(QStringLiteral("result")).toString(), QStringLiteral("generated"));

        // The GUI opens the cut through its project file like a local one.
        auto project = loadProject(QDir(folder).filePath(farm::projectFile()).toStdString());
        QVERIFY2(project.ok(), project.status().message.c_str());
        QCOMPARE(QString::fromStdString(project->cutFolder.string()), episode->cuts[0].source);
        QCOMPARE(QString::fromStdString(project->checkpoint.string()), QDir(folder).filePath(farm::modelFile()));
        QCOMPARE(QString::fromStdString(project->generatedFolder.string()), QDir(folder).filePath(farm::framesFolder()));
        QCOMPARE(project->generatedFactor, 4);
        QVERIFY(project->trainingSettings().has_value());

        // Nothing new outside the task's own folder.
        for (const QString &file : filesUnder(root))
            QVERIFY2(before.contains(file) || file.startsWith(episode->cuts[0].folder + QLatin1Char('/')), qPrintable(file));

        // Done is done: running it again changes nothing.
        r = run({QStringLiteral("farm"), QStringLiteral("run-task"), root, QStringLiteral("1"), QStringLiteral("--threads"), QStringLiteral("1")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(readJsonLines(QDir(folder).filePath(farm::trainLogFile())).size(), events.size());

        r = run({QStringLiteral("farm"), QStringLiteral("status"), root, QStringLiteral("--json"), QStringLiteral("--no-slurm")});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray cuts = QJsonDocument::fromJson(r.out.toUtf8()).object().value(QStringLiteral("cuts")).toArray();
        QCOMPARE(cuts.size(), 2);
        QCOMPARE(cuts[0].toObject().value(QStringLiteral("state")).toString(), QStringLiteral("generated"));
        QCOMPARE(cuts[0].toObject().value(QStringLiteral("frames")).toInt(), 13);
        QCOMPARE(cuts[1].toObject().value(QStringLiteral("state")).toString(), QStringLiteral("queued"));

        // A task number the episode does not have.
        r = run({QStringLiteral("farm"), QStringLiteral("run-task"), root, QStringLiteral("9")});
        QCOMPARE(r.exitCode, 3);
    }

    // A cut folder with an .xdts: the task generates the sequence and what
    // the sheet needs beyond it where the window looks, and the project
    // opens with that sheet. A damaged sheet stops the submission.
    void runTaskFollowsTheCutsTimesheet()
    {
        const QString cut = path(QStringLiteral("cuts/sheeted カット"));
        test::writeCut(cut.toStdString(), test::movingDisc(cv::Size(64, 64), 3, 4.0, 6));
        const Timesheet sheet = test::sheetShowing({"1", "1", "3", "3"}); // jumps from drawing 1 to 3
        const QString sheetFile = QDir(cut).filePath(QStringLiteral("c001.xdts"));
        QVERIFY(writeXdts(sheetFile.toStdString(), sheet).ok());

        const QString root = path(QStringLiteral("episode sheet"));
        Run r = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), cut, QStringLiteral("--out"), root, QStringLiteral("--factor"),
                     QStringLiteral("2"), QStringLiteral("--iterations"), QStringLiteral("2"), QStringLiteral("--dry-run")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        auto episode = readEpisode(root);
        QVERIFY(episode.ok());
        const QString canonicalSheet = QDir(QFileInfo(cut).canonicalFilePath()).filePath(QStringLiteral("c001.xdts"));
        QCOMPARE(episode->cuts[0].timesheet, canonicalSheet);
        const QString folder = QDir(root).filePath(episode->cuts[0].folder);
        QCOMPARE(readJson(QDir(folder).filePath(farm::cutInfoFile())).value(QStringLiteral("timesheet")).toString(), canonicalSheet);

        r = run({QStringLiteral("farm"), QStringLiteral("run-task"), root, QStringLiteral("1"), QStringLiteral("--threads"), QStringLiteral("1")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(generatedFrameCount(folder), 5);
        QVERIFY(QFileInfo::exists(QDir(folder).filePath(QStringLiteral("frames/extra/1_3_2.png"))));
        auto project = loadProject(QDir(folder).filePath(farm::projectFile()).toStdString());
        QVERIFY2(project.ok(), project.status().message.c_str());
        QCOMPARE(QString::fromStdString(project->timesheetFile.string()), canonicalSheet);

        // Run again unchanged: nothing to do. With the sheet edited (3 3 1 1
        // jumps back from 3 to 1), the inbetweens are made again for it,
        // without training again.
        const int eventsBefore = readJsonLines(QDir(folder).filePath(farm::trainLogFile())).size();
        r = run({QStringLiteral("farm"), QStringLiteral("run-task"), root, QStringLiteral("1"), QStringLiteral("--threads"), QStringLiteral("1")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(readJsonLines(QDir(folder).filePath(farm::trainLogFile())).size(), eventsBefore);
        QVERIFY(writeXdts(sheetFile.toStdString(), test::sheetShowing({"3", "3", "1", "1"})).ok());
        r = run({QStringLiteral("farm"), QStringLiteral("run-task"), root, QStringLiteral("1"), QStringLiteral("--threads"), QStringLiteral("1")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("changed")), qPrintable(r.err));
        QVERIFY(!r.err.contains(QStringLiteral("training")));
        QVERIFY(QFileInfo::exists(QDir(folder).filePath(QStringLiteral("frames/extra/3_1_2.png"))));
        QCOMPARE(readTaskRecord(folder)->state, FarmCutState::Generated);
        QCOMPARE(readTaskRecord(folder)->iteration, qint64(2));

        const QString broken = path(QStringLiteral("cuts/broken sheet"));
        test::writeCut(broken.toStdString(), test::movingDisc(cv::Size(64, 64), 3, 4.0, 6));
        QFile damaged(QDir(broken).filePath(QStringLiteral("c002.xdts")));
        QVERIFY(damaged.open(QIODevice::WriteOnly));
        damaged.write("not a timesheet");
        damaged.close();
        r = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), broken, QStringLiteral("--out"), path(QStringLiteral("episode broken")),
                 QStringLiteral("--dry-run")});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("c002.xdts")), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(farm::manifestPath(path(QStringLiteral("episode broken")))));
    }

    void stoppedTaskResumesFromItsCheckpoint()
    {
        const QString root = path(QStringLiteral("episode resume"));
        Run r = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), m_cut2, QStringLiteral("--out"), root,
                     QStringLiteral("--minutes"), QStringLiteral("0.2"), QStringLiteral("--factor"), QStringLiteral("2"), QStringLiteral("--dry-run")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        auto episode = readEpisode(root);
        QVERIFY(episode.ok());
        const QString folder = QDir(root).filePath(episode->cuts[0].folder);
        const QString trainLog = QDir(folder).filePath(farm::trainLogFile());
        const QStringList args{QStringLiteral("farm"), QStringLiteral("run-task"), root, QStringLiteral("1"),
                               QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--progress-log-seconds"), QStringLiteral("0")};

        bool sawIteration = false;
        r = run(args, {}, 300, [&](QProcess &p) {
            sawIteration = waitForIteration(trainLog, 2, 120);
            ::kill(pid_t(p.processId()), SIGTERM);
        });
        QVERIFY(sawIteration);
        QCOMPARE(r.exitCode, 130);
        auto record = readTaskRecord(folder);
        QVERIFY(record);
        QCOMPARE(record->state, FarmCutState::Interrupted);
        const qint64 stoppedAt = record->iteration;
        QVERIFY(stoppedAt >= 2);
        QVERIFY(record->trainedSeconds > 0);

        // Run again: the rest of the budget, from the checkpoint.
        r = run(args);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        record = readTaskRecord(folder);
        QCOMPARE(record->state, FarmCutState::Generated);
        QCOMPARE(record->frames, 5); // 3 drawings ×2
        QVERIFY(record->iteration > stoppedAt);
        const auto events = readJsonLines(trainLog);
        int starts = 0;
        qint64 firstAfterResume = -1;
        for (const QJsonObject &e : events) {
            const QString kind = e.value(QStringLiteral("event")).toString();
            if (kind == QLatin1String("task-start")) {
                ++starts;
                if (starts == 2)
                    QCOMPARE(qint64(e.value(QStringLiteral("resume_iteration")).toDouble()), stoppedAt);
            } else if (kind == QLatin1String("progress") && starts == 2 && firstAfterResume < 0) {
                firstAfterResume = qint64(e.value(QStringLiteral("iteration")).toDouble());
            }
        }
        QCOMPARE(starts, 2);
        QVERIFY2(firstAfterResume > stoppedAt, qPrintable(QString::number(firstAfterResume)));
        // The budget is for the cut: the two runs together stay near 12 s.
        QVERIFY(record->trainedSeconds < 0.2 * 60 + 10);
    }

    void timeLimitWarningRequeues()
    {
        QFile::remove(path(QStringLiteral("fake.log")));
        const QString root = path(QStringLiteral("episode requeue"));
        Run r = run({QStringLiteral("farm"), QStringLiteral("submit"), QStringLiteral("--preset"), QStringLiteral("quick"), m_cut3, QStringLiteral("--out"), root,
                     QStringLiteral("--iterations"), QStringLiteral("100000"), QStringLiteral("--dry-run")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        auto episode = readEpisode(root);
        QVERIFY(episode.ok());
        const QString folder = QDir(root).filePath(episode->cuts[0].folder);
        bool sawIteration = false;
        r = run({QStringLiteral("farm"), QStringLiteral("run-task"), root, QStringLiteral("1"), QStringLiteral("--threads"), QStringLiteral("1"),
                 QStringLiteral("--progress-log-seconds"), QStringLiteral("0")},
                {{QStringLiteral("SLURM_JOB_ID"), QStringLiteral("999")}}, 300, [&](QProcess &p) {
                    sawIteration = waitForIteration(QDir(folder).filePath(farm::trainLogFile()), 1, 120);
                    ::kill(pid_t(p.processId()), SIGUSR1);
                });
        QVERIFY(sawIteration);
        QCOMPARE(r.exitCode, 130);
        const auto record = readTaskRecord(folder);
        QVERIFY(record);
        QCOMPARE(record->state, FarmCutState::Requeued);
        QVERIFY(record->iteration >= 1);
        QVERIFY(QFileInfo::exists(QDir(folder).filePath(farm::modelFile())));
        QFile log(path(QStringLiteral("fake.log")));
        QVERIFY(log.open(QIODevice::ReadOnly));
        QCOMPARE(log.readAll(), QByteArray("scontrol\0requeue\0" "999\n", 21));
    }

    void nothingWasExecuted()
    {
        QStringList found;
        for (const QString &dir : {m_tmp.path(), QDir::currentPath(), QDir::homePath(), QDir::tempPath()}) {
            QDirIterator it(dir, {QStringLiteral("pwned*")}, QDir::Files | QDir::Hidden,
                            dir == m_tmp.path() ? QDirIterator::Subdirectories : QDirIterator::NoIteratorFlags);
            while (it.hasNext())
                found << it.next();
        }
        QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
    }
};

QTEST_GUILESS_MAIN(TestFarm)
#include "tst_farm.moc"
