// The workers that adapt core to Qt (signals carrying values, arriving on
// the GUI thread; errors as an outcome, never an exception) and the cut
// session's naming of frames.

#include "CutSession.h"
#include "GenerationWorker.h"
#include "TestSupport.h"
#include "TrainingWorker.h"

#include "generation/Generation.h"
#include "io/Cut.h"
#include "io/ImageIo.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace ib;

namespace {
std::shared_ptr<const Cut> makeCut(const QString &folder, int n)
{
    test::writeCut(folder.toStdString(), test::movingDisc(cv::Size(32, 32), n, 4.0, 4));
    auto cut = loadCut(folder.toStdString());
    return cut.ok() ? std::make_shared<const Cut>(*cut) : nullptr;
}
} // namespace

class TestWorkers : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase() { test::useTestThreads(); }

    void trainingFailuresBecomeAnOutcome()
    {
        TrainingWorker worker;
        QSignalSpy finished(&worker, &TrainingWorker::finished);
        TrainingJob job;
        job.drawings = std::make_shared<const std::vector<cv::Mat>>(test::movingDisc(cv::Size(32, 32), 2, 4.0));
        QVERIFY(!worker.start(job));
        QVERIFY(finished.wait(5000));
        auto outcome = finished.takeFirst().first().value<TrainingOutcome>();
        QCOMPARE(outcome.kind, TrainingOutcome::Kind::Failed);
        QVERIFY(outcome.message.contains(QStringLiteral("3")));

        job.drawings = std::make_shared<const std::vector<cv::Mat>>(test::movingDisc(cv::Size(32, 32), 4, 4.0));
        job.preset = QStringLiteral("no-such-preset");
        QVERIFY(!worker.start(job));
        QVERIFY(finished.wait(5000));
        QCOMPARE(finished.takeFirst().first().value<TrainingOutcome>().kind, TrainingOutcome::Kind::Failed);

        if (!TrainingWorker::availableDevices().contains(QStringLiteral("cuda"))) {
            job.preset = QStringLiteral("quick");
            job.device = QStringLiteral("cuda");
            QVERIFY(!worker.start(job));
            QVERIFY(finished.wait(5000));
            outcome = finished.takeFirst().first().value<TrainingOutcome>();
            QCOMPARE(outcome.kind, TrainingOutcome::Kind::Failed);
            QVERIFY(outcome.message.contains(QStringLiteral("cuda"), Qt::CaseInsensitive));
        }
    }

    void trainingSignalsArriveOnTheGuiThread()
    {
        TrainingWorker worker;
        TrainingJob job;
        job.drawings = std::make_shared<const std::vector<cv::Mat>>(test::movingDisc(cv::Size(32, 32), 4, 4.0));
        job.device = QStringLiteral("cpu");
        job.targetIterations = 2;
        job.checkpointPath = m_dir.filePath(QStringLiteral("model.pt"));
        job.previewIntervalSeconds = 0.001;
        job.shippedStart = false; // the shipped line-art start would not train a cut this short
        bool offThread = false;
        int previews = 0;
        connect(&worker, &TrainingWorker::progress, this, [&](const TrainingUpdate &) { offThread |= QThread::currentThread() != thread(); });
        connect(&worker, &TrainingWorker::preview, this, [&](qint64, const QImage &image) {
            offThread |= QThread::currentThread() != thread();
            if (image.size() == QSize(32, 32))
                ++previews;
        });
        QSignalSpy finished(&worker, &TrainingWorker::finished);
        QVERIFY(worker.start(job));
        QVERIFY(worker.running());
        QVERIFY(finished.wait(120000));
        const auto outcome = finished.takeFirst().first().value<TrainingOutcome>();
        QVERIFY2(outcome.kind == TrainingOutcome::Kind::Finished, qPrintable(outcome.message));
        QCOMPARE(outcome.iteration, qint64(2));
        QVERIFY(!worker.running());
        QVERIFY(!offThread);
        QVERIFY(previews >= 1);
        const CheckpointSummary s = TrainingWorker::readCheckpoint(job.checkpointPath);
        QVERIFY2(s.valid, qPrintable(s.error));
        QCOMPARE(s.iteration, qint64(2));
        QCOMPARE(s.imageWidth, 32);
    }

    void generationFailuresBecomeAnOutcome()
    {
        GenerationWorker worker;
        QSignalSpy finished(&worker, &GenerationWorker::finished);
        GenerationJob job;
        job.cut = makeCut(m_dir.filePath(QStringLiteral("g")), 3);
        QVERIFY(job.cut);
        job.device = QStringLiteral("cpu");
        job.checkpointPath = m_dir.filePath(QStringLiteral("missing.pt"));
        job.outputFolder = m_dir.filePath(QStringLiteral("out"));
        QVERIFY(worker.start(job));
        QVERIFY(finished.wait(60000));
        const auto outcome = finished.takeFirst().first().value<GenerationOutcome>();
        QCOMPARE(outcome.kind, GenerationOutcome::Kind::Failed);
        QVERIFY2(outcome.message.contains(QStringLiteral("missing.pt")), qPrintable(outcome.message));
        QVERIFY(!worker.running());
    }

    void sessionNamesFramesAfterTheTiming()
    {
        // Files A0002, A0005, A0009: ids are the numbers in the names.
        const QString folder = m_dir.filePath(QStringLiteral("named"));
        QDir().mkpath(folder);
        const auto drawings = test::movingDisc(cv::Size(16, 16), 3, 2.0, 3);
        const char *names[] = {"A0002.png", "A0005.png", "A0009.png"};
        for (int i = 0; i < 3; ++i)
            QVERIFY(saveDrawing((folder + QLatin1Char('/') + QLatin1String(names[i])).toStdString(), drawings[size_t(i)]).ok());
        auto cut = loadCut(folder.toStdString());
        QVERIFY(cut.ok());
        CutSession s(std::make_shared<const Cut>(*cut), Timesheet{}, QString());
        QCOMPARE(s.indexForId("2"), 0);
        QCOMPARE(s.indexForId("005"), 1);
        QCOMPARE(s.indexForId("A0009"), 2);
        QCOMPARE(s.indexForId("3"), -1);
        QCOMPARE(QString::fromStdString(s.idForIndex(2)), QStringLiteral("9"));

        // On twos, ×2: 1 1 1b 2 2 ...; the 1/2 frames are the sequence's 2nd, 4th...
        CutSession t(makeCut(m_dir.filePath(QStringLiteral("t")), 3), Timesheet{}, QString());
        t.setRhythm(2);
        QCOMPARE(t.sheet().duration, 6);
        t.setGeneration(2, m_dir.filePath(QStringLiteral("gen")));
        QVERIFY(t.resultSheet());
        const Column &col = t.resultSheet()->columns.at(0);
        QCOMPARE(t.resultSheet()->duration, 8);
        QCOMPARE(QString::fromStdString(col.at(2).drawing), QStringLiteral("1b"));
        const QString key = t.keyForCell(col.at(2));
        QCOMPARE(key, CutSession::generatedKey(0, 1, 2));
        QCOMPARE(key, t.keyForPlanIndex(1));
        QVERIFY(t.fileForKey(key).endsWith(QStringLiteral("gen/0002.png")));
        QVERIFY(!t.isAvailable(key));
        QVERIFY(t.isAvailable(t.keyForCell(col.at(0))));
        QVERIFY(t.extraInbetweens().empty());

        // A sheet that goes 1 → 3 needs an inbetween the sequence lacks.
        Timesheet jump = Timesheet::onRhythm(3, 1);
        jump.columns[0].cells[1] = Cell::ofDrawing("3");
        jump.columns[0].cells[2] = Cell::ofDrawing("2");
        t.setSheet(jump);
        t.setGeneration(2, m_dir.filePath(QStringLiteral("gen")));
        const auto extras = t.extraInbetweens();
        QCOMPARE(int(extras.size()), 2); // 1→3 and 3→2
        QCOMPARE(extras[0].from, 0);
        QCOMPARE(extras[0].to, 2);
        QCOMPARE(extras[0].quarters, std::vector<int>{2});
        QVERIFY(t.fileForKey(CutSession::generatedKey(0, 2, 2)).endsWith(QStringLiteral("gen/extra/1_3_2.png")));
    }
};

QTEST_MAIN(TestWorkers)
#include "tst_workers.moc"
