// Soak test: the animator's loop on the bundled sample cut — train, pause,
// resume, generate ×2, export (PNG sequence, APNG, XDTS) — repeated in one
// process for a bounded time, checking that each round's work is complete
// and that resident memory stays flat once the first rounds have filled
// the allocator's and oneDNN's caches.
//
// IB_SOAK_SECONDS sets the time (default 40; a longer run prints the same
// table and raises QtTest's five-minute limit to fit). The figures are printed to the test log:
//   ctest -R core.soak -V
#include "TestSupport.h"

#include "export/Export.h"
#include "generation/Generation.h"
#include "generation/NetworkInterpolator.h"
#include "io/Cut.h"
#include "net/Device.h"
#include "timing/Timesheet.h"
#include "timing/Xdts.h"
#include "training/Checkpoint.h"
#include "training/Trainer.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgproc.hpp>

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <future>
#include <thread>

using namespace ib;
namespace fs = std::filesystem;

// Under AddressSanitizer freed memory waits in a quarantine and is not
// returned, so resident memory grows by design; LeakSanitizer checks for
// leaks there instead. (ThreadSanitizer's shadow memory likewise.)
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define IB_SANITIZED_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define IB_SANITIZED_ALLOCATOR 1
#endif
#endif

namespace {

// Resident and peak resident memory of this process, in MiB.
double statusMiB(const char *field)
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray &line : status.readAll().split('\n'))
        if (line.startsWith(field))
            return line.mid(int(qstrlen(field))).trimmed().split(' ').value(0).toDouble() / 1024.0;
    return -1;
}

// The sample cut at a quarter of its size (320×200), so a round takes
// seconds on one thread; the drawings are the real ones.
Cut smallSampleCut()
{
    const fs::path folder = fs::path(qEnvironmentVariable("IB_SOURCE_DIR").toStdString()) / "resources" / "sample_cut";
    auto cut = loadCut(folder);
    if (!cut.ok())
        qFatal("%s", cut.status().message.c_str());
    Cut small = *cut;
    for (cv::Mat &drawing : small.drawings) {
        cv::Mat scaled;
        cv::resize(drawing, scaled, cv::Size(320, 200), 0, 0, cv::INTER_AREA);
        drawing = scaled;
    }
    return small;
}

} // namespace

class TestSoak : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { test::useTestThreads(); }

    void trainPauseResumeGenerateExportInALoop()
    {
        bool ok = false;
        double seconds = qEnvironmentVariableIntValue("IB_SOAK_SECONDS", &ok);
        if (!ok || seconds <= 0)
            seconds = 40;
        const Cut cut = smallSampleCut();
        QVERIFY(cut.count() >= 3);
        const auto drawings = std::make_shared<const std::vector<cv::Mat>>(cut.drawings);

        // The default preset, with a narrow network and small crops so that
        // every stage of it (calibration, training, the held-out check,
        // checkpoints, aligned generation) runs in each round.
        TrainingSettings settings = *presetSettings(kDefaultPreset);
        settings.mode = detectMode(cut);
        settings.network.shape.width = 0.125;
        settings.cropWidth = 64;
        settings.cropHeight = 64;
        settings.batchSize = 2;
        settings.checkpointIntervalSeconds = 1e6; // only the final one of each run

        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        const fs::path model = root / "soak.ibm";
        constexpr int64_t kIterationsPerRound = 48;

        struct Round {
            double seconds;
            double rssMiB;
        };
        std::vector<Round> rounds;
        const auto start = std::chrono::steady_clock::now();
        auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

        for (int round = 0; round < 4 || elapsed() < seconds; ++round) {
            // Train to the next target, pausing half way.
            TrainingRequest request;
            request.drawings = drawings;
            request.settings = settings;
            request.checkpointPath = model;
            request.resume = round > 0;
            request.targetIterations = (round + 1) * kIterationsPerRound;
            std::atomic<int64_t> iteration{0};
            std::atomic<bool> reportedPaused{false};
            TrainingCallbacks callbacks;
            callbacks.onProgress = [&](const TrainingProgress &p) {
                iteration = p.iteration;
                reportedPaused = p.paused;
            };
            std::promise<Status> finished;
            Trainer trainer;
            QVERIFY(trainer.start(request, callbacks, [&](const Status &s) { finished.set_value(s); }));
            // Pause at the first report of this run (progress comes every
            // 0.25 s), well before the target.
            QTRY_VERIFY_WITH_TIMEOUT(iteration.load() > round * kIterationsPerRound, 120000);
            trainer.pause();
            QTRY_VERIFY_WITH_TIMEOUT(reportedPaused.load(), 10000);
            const int64_t pausedAt = iteration.load();
            QVERIFY(pausedAt < request.targetIterations);
            std::this_thread::sleep_for(std::chrono::milliseconds(400));
            QCOMPARE(iteration.load(), pausedAt); // nothing trains while paused
            trainer.resume();
            const Status trained = finished.get_future().get();
            trainer.wait();
            QVERIFY2(trained.ok(), trained.message.c_str());

            // Generate ×2 with the model as saved.
            auto checkpoint = Checkpoint::read(model);
            QVERIFY2(checkpoint.ok(), checkpoint.status().message.c_str());
            QCOMPARE(checkpoint->info().iteration, request.targetIterations);
            auto net = checkpoint->restoreModel(torch::kCPU);
            QVERIFY2(net.ok(), net.status().message.c_str());
            {
                NetworkInterpolator interpolator(*net, torch::kCPU, Precision::Float32, TilingSettings{},
                                                 InferenceOptions::from(checkpoint->info().settings,
                                                                        checkpoint->info().refinementAccepted));
                GenerationRequest generation;
                generation.factor = 2;
                generation.outputFolder = root / "generated";
                const Status generated = generateSequence(cut, interpolator, generation, nullptr, {});
                QVERIFY2(generated.ok(), generated.message.c_str());
            }

            // Export the result: a PNG sequence, an APNG and its timesheet.
            const auto plan = planFrames(cut.count(), 2);
            const auto frames = framesFromGeneratedFolder(root / "generated", plan);
            ExportSettings sequence;
            sequence.destination = root / "export";
            auto exported = exportFrames(frames, sequence);
            QVERIFY2(exported.ok(), exported.status().message.c_str());
            QCOMPARE(exported->frameCount, int(plan.size()));
            ExportSettings animated;
            animated.format = ExportFormat::AnimatedPng;
            animated.destination = root / "preview.png";
            animated.previewScale = 0.5;
            auto preview = exportFrames(frames, animated);
            QVERIFY2(preview.ok(), preview.status().message.c_str());
            auto sheet = resultTimesheet(Timesheet::onRhythm(cut.count(), 2), 2);
            QVERIFY2(sheet.ok(), sheet.status().message.c_str());
            const Status written = writeXdts(root / "result.xdts", *sheet);
            QVERIFY2(written.ok(), written.message.c_str());

            // Memory the process really holds: freed heap returned first, so
            // what remains is live data (or a leak), not allocator slack.
            malloc_trim(0);
            rounds.push_back({elapsed(), statusMiB("VmRSS:")});
            qInfo("  round %2zu  at %6.1f s  paused at iteration %lld  resident %7.1f MiB", rounds.size(),
                  rounds.back().seconds, static_cast<long long>(pausedAt), rounds.back().rssMiB);
        }

        QVERIFY(rounds.size() >= 4);
        qInfo("soak: %zu rounds of train (pause, resume) + generate x2 + export in %.1f s, sample cut at 320x200",
              rounds.size(), rounds.back().seconds);
        // From the second round on (the first fills the caches), resident
        // memory may wander by the allocator's noise but not grow with
        // the number of rounds.
        const double settled = rounds[1].rssMiB;
        // The last rounds' median, so that one round caught mid-allocation
        // does not decide.
        std::vector<double> lastRounds;
        for (size_t i = rounds.size() - 3; i < rounds.size(); ++i)
            lastRounds.push_back(rounds[i].rssMiB);
        std::sort(lastRounds.begin(), lastRounds.end());
        const double last = lastRounds[1];
        double highest = settled;
        for (size_t i = 1; i < rounds.size(); ++i)
            highest = std::max(highest, rounds[i].rssMiB);
        qInfo("soak: resident after round 2 %.1f MiB, over the last three rounds (median) %.1f MiB (%+.1f), highest %.1f; peak %.1f MiB",
              settled, last, last - settled, highest, statusMiB("VmHWM:"));
#ifdef IB_SANITIZED_ALLOCATOR
        qInfo("soak: resident memory not judged under a sanitizer (its allocator keeps freed memory)");
        return;
#endif
        const double allowance = std::max(16.0, 0.03 * settled);
        QVERIFY2(last - settled <= allowance,
                 qPrintable(QStringLiteral("resident memory grew from %1 to %2 MiB over %3 rounds")
                                .arg(settled).arg(last).arg(rounds.size())));
    }
};

// QtTest's watchdog ends a test function after five minutes; a longer soak
// asked for with IB_SOAK_SECONDS gets the time it needs, plus ten minutes.
int main(int argc, char **argv)
{
    bool ok = false;
    const int seconds = qEnvironmentVariableIntValue("IB_SOAK_SECONDS", &ok);
    if (ok && seconds > 0 && !qEnvironmentVariableIsSet("QTEST_FUNCTION_TIMEOUT"))
        qputenv("QTEST_FUNCTION_TIMEOUT", QByteArray::number((qint64(seconds) + 600) * 1000));
    QCoreApplication app(argc, argv);
    TestSoak test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}
#include "tst_soak.moc"
