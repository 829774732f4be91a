// Nothing lost when the process dies: the `inbetween` command killed with
// SIGKILL at random moments resumes from its last complete checkpoint, and
// SIGINT stops training, generation and export within seconds, keeping what
// was finished and leaving no temporary files.
#include "TestSupport.h"
#include "io/ImageIo.h"
#include "training/Checkpoint.h"

#include <QDir>
#include <QDirIterator>
#include <QCryptographicHash>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

#include <signal.h>

using namespace ib;

namespace {

// Largest "iteration" of the JSON lines with the given event.
int64_t lastIteration(const QByteArray &jsonLines, const QString &event)
{
    int64_t last = -1;
    for (const QByteArray &line : jsonLines.split('\n')) {
        const QJsonObject o = QJsonDocument::fromJson(line).object();
        if (o.value(QStringLiteral("event")).toString() == event)
            last = std::max<int64_t>(last, int64_t(o.value(QStringLiteral("iteration")).toDouble()));
    }
    return last;
}

// Waits until the process printed a line with `event` (or ended).
bool waitForEvent(QProcess &p, QByteArray &out, const QString &event, int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < timeoutMs) {
        if (p.state() == QProcess::NotRunning)
            break;
        p.waitForReadyRead(100);
        out += p.readAllStandardOutput();
        if (out.contains(QStringLiteral("\"event\":\"%1\"").arg(event).toUtf8()))
            return true;
    }
    out += p.readAllStandardOutput();
    return out.contains(QStringLiteral("\"event\":\"%1\"").arg(event).toUtf8());
}

QStringList partFiles(const QString &folder)
{
    QStringList found;
    QDirIterator it(folder, {QStringLiteral("*.part")}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        found << it.next();
    return found;
}

} // namespace

class TestCrash : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void killedTrainingResumesFromLastCheckpoint()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        test::writeCut(cut.toStdString(), test::movingDisc({48, 40}, 5, 3, 5));
        const QString model = dir.filePath(QStringLiteral("model.ibm"));
        constexpr int kTarget = 1200;
        // A checkpoint every 1.2 s (the shortest interval is 1 s), so that
        // kills land before, during and after writes.
        const QStringList train{QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--preset"),
                                QStringLiteral("quick"), QStringLiteral("--iterations"), QString::number(kTarget),
                                QStringLiteral("--checkpoint-minutes"), QStringLiteral("0.02"), QStringLiteral("--resume"),
                                QStringLiteral("--progress"), QStringLiteral("json")};
        QRandomGenerator rng(20261215);
        int64_t resumedFrom = 0;
        int kills = 0;
        for (int round = 0; round < 5; ++round) {
            QProcess p;
            test::startCli(p, train);
            QVERIFY(p.waitForStarted());
            QByteArray out;
            // Wait for the first checkpoint of this run, then a random moment.
            const bool checkpointed = waitForEvent(p, out, QStringLiteral("checkpoint"), 60000);
            if (p.state() == QProcess::NotRunning)
                break; // reached the target
            QVERIFY2(checkpointed, out.constData());
            p.waitForFinished(int(rng.bounded(100, 2500)));
            if (p.state() == QProcess::NotRunning)
                break;
            ::kill(pid_t(p.processId()), SIGKILL);
            QVERIFY(p.waitForFinished(10000));
            ++kills;
            out += p.readAllStandardOutput();
            const int64_t reported = lastIteration(out, QStringLiteral("checkpoint"));
            QVERIFY(reported > 0);

            // The model file is always a complete checkpoint, at least as far
            // as the last one the run reported, never behind the one it
            // resumed from.
            auto checkpoint = Checkpoint::read(model.toStdString());
            QVERIFY2(checkpoint.ok(), checkpoint.ok() ? "" : checkpoint.status().message.c_str());
            const int64_t saved = checkpoint->info().iteration;
            QVERIFY2(saved >= reported, qPrintable(QStringLiteral("saved %1, reported %2").arg(saved).arg(reported)));
            QVERIFY(saved >= resumedFrom);
            // What the kill lost is what ran after the last checkpoint.
            const int64_t progressed = lastIteration(out, QStringLiteral("progress"));
            QVERIFY(progressed < 0 || saved >= std::min<int64_t>(reported, progressed));
            resumedFrom = saved;
        }
        QVERIFY2(kills >= 3, qPrintable(QStringLiteral("only %1 kills landed").arg(kills)));

        // The last run finishes the target from where the kills left it.
        QProcess last;
        test::startCli(last, train);
        QVERIFY(last.waitForFinished(300000));
        QCOMPARE(last.exitStatus(), QProcess::NormalExit);
        QVERIFY2(last.exitCode() == 0, last.readAllStandardError().constData());
        auto final = Checkpoint::read(model.toStdString());
        QVERIFY(final.ok());
        QCOMPARE(final->info().iteration, int64_t(kTarget));
        QVERIFY2(partFiles(dir.path()).isEmpty(), qPrintable(partFiles(dir.path()).join(QLatin1Char(' '))));
    }

    void interruptStopsTrainingAndKeepsTheModel()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        test::writeCut(cut.toStdString(), test::movingDisc({48, 40}, 5, 3, 5));
        const QString model = dir.filePath(QStringLiteral("model.ibm"));
        QProcess p;
        test::startCli(p, {QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--preset"), QStringLiteral("quick"),
                     QStringLiteral("--minutes"), QStringLiteral("10"), QStringLiteral("--progress"), QStringLiteral("json")});
        QVERIFY(p.waitForStarted());
        QByteArray out;
        QVERIFY2(waitForEvent(p, out, QStringLiteral("progress"), 60000), out.constData());
        QTest::qWait(300);
        QElapsedTimer timer;
        timer.start();
        ::kill(pid_t(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(10000));
        const qint64 stopMs = timer.elapsed();
        QVERIFY2(stopMs < 2500, qPrintable(QStringLiteral("stopped after %1 ms").arg(stopMs)));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 130);
        out += p.readAllStandardOutput();
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(err.contains(QStringLiteral("--resume")), qPrintable(err));
        // The run's iterations are in the model, written completely.
        auto checkpoint = Checkpoint::read(model.toStdString());
        QVERIFY2(checkpoint.ok(), checkpoint.ok() ? "" : checkpoint.status().message.c_str());
        QVERIFY(checkpoint->info().iteration >= lastIteration(out, QStringLiteral("progress")));
        QVERIFY(checkpoint->info().iteration > 0);
        QVERIFY(partFiles(dir.path()).isEmpty());
    }

    void interruptStopsGenerationAndKeepsFinishedFrames()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        // Enough frames that generation is still running when interrupted.
        test::writeCut(cut.toStdString(), test::movingDisc({320, 240}, 40, 2, 12));
        const QString model = dir.filePath(QStringLiteral("model.ibm"));
        auto r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--preset"),
                               QStringLiteral("quick"), QStringLiteral("--iterations"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));

        const QString out = dir.filePath(QStringLiteral("frames"));
        QProcess p;
        test::startCli(p, {QStringLiteral("generate"), cut, QStringLiteral("--model"), model, QStringLiteral("--out"), out,
                     QStringLiteral("--progress"), QStringLiteral("json")});
        QVERIFY(p.waitForStarted());
        QByteArray lines;
        QVERIFY2(waitForEvent(p, lines, QStringLiteral("progress"), 60000), lines.constData());
        QTest::qWait(200);
        if (p.state() == QProcess::NotRunning)
            QSKIP("generation finished before it could be interrupted");
        QElapsedTimer timer;
        timer.start();
        ::kill(pid_t(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(10000));
        QVERIFY2(timer.elapsed() < 2500, qPrintable(QStringLiteral("stopped after %1 ms").arg(timer.elapsed())));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 130);
        // Frames written before the interrupt are complete images; nothing
        // half-written is left behind.
        QVERIFY(partFiles(out).isEmpty());
        const QStringList written = QDir(out).entryList({QStringLiteral("*.png")}, QDir::Files);
        QVERIFY(written.size() < 4 * 39 + 1);
        for (const QString &name : written) {
            const auto image = loadDrawing(QDir(out).filePath(name).toStdString());
            QVERIFY2(image.ok(), qPrintable(name));
            QCOMPARE(image->cols, 320);
            QCOMPARE(image->rows, 240);
        }
    }
    void interruptStopsExportAndKeepsTheEarlierExport()
    {
        QTemporaryDir dir;
        // Two results of 2·20−1 frames at ×2, each frame a large drawing, so
        // that a 16-bit TIFF export takes seconds. The second differs from
        // the first, so an export that was not stopped would change files.
        constexpr int kDrawings = 20;
        auto writeResult = [&](const QString &folder, double radius) {
            const auto drawings = test::movingDisc({1600, 1200}, kDrawings, 20, radius);
            test::writeCut(folder.toStdString(), drawings);
            QString frames;
            for (int i = 0; i < 2 * kDrawings - 1; ++i)
                frames += QStringLiteral("%1{\"file\":\"%2.png\",\"source\":%3,\"fraction\":%4}")
                              .arg(i ? QStringLiteral(",") : QString())
                              .arg(i / 2 + 1 + (i % 2), 4, 10, QLatin1Char('0'))
                              .arg(i / 2)
                              .arg(i % 2 ? 0.5 : 0.0);
            QFile json(QDir(folder).filePath(QStringLiteral("frames.json")));
            QVERIFY(json.open(QIODevice::WriteOnly));
            json.write(QStringLiteral("{\"factor\":2,\"drawings\":%1,\"width\":1600,\"height\":1200,\"frames\":[%2]}")
                           .arg(kDrawings).arg(frames).toUtf8());
        };
        const QString first = dir.filePath(QStringLiteral("first"));
        const QString second = dir.filePath(QStringLiteral("second"));
        writeResult(first, 30);
        writeResult(second, 60);
        const QString out = dir.filePath(QStringLiteral("書き出し"));
        auto r = test::runCli({QStringLiteral("export"), first, QStringLiteral("--out"), out, QStringLiteral("--format"), QStringLiteral("tif")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        auto contents = [&] {
            QMap<QString, QByteArray> hashes;
            for (const QString &name : QDir(out).entryList(QDir::Files, QDir::Name)) {
                QFile f(QDir(out).filePath(name));
                if (f.open(QIODevice::ReadOnly))
                    hashes[name] = QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha1);
            }
            return hashes;
        };
        const auto before = contents();
        QCOMPARE(before.size(), 2 * kDrawings - 1 + 1); // the frames and frame.xdts

        QProcess p;
        test::startCli(p, {QStringLiteral("export"), second, QStringLiteral("--out"), out, QStringLiteral("--format"), QStringLiteral("tif"),
                           QStringLiteral("--progress"), QStringLiteral("json")});
        QVERIFY(p.waitForStarted());
        QByteArray lines;
        QVERIFY2(waitForEvent(p, lines, QStringLiteral("progress"), 60000), lines.constData());
        if (p.state() == QProcess::NotRunning)
            QSKIP("the export finished before it could be interrupted");
        QElapsedTimer timer;
        timer.start();
        ::kill(pid_t(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(10000));
        QVERIFY2(timer.elapsed() < 2500, qPrintable(QStringLiteral("stopped after %1 ms").arg(timer.elapsed())));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 130);
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(err.contains(QStringLiteral("cancelled")), qPrintable(err));
        // The earlier export is there byte for byte, timesheet included, and
        // no temporary file is left.
        QVERIFY(partFiles(out).isEmpty());
        QCOMPARE(contents(), before);
    }
};

QTEST_GUILESS_MAIN(TestCrash)
#include "tst_crash.moc"
