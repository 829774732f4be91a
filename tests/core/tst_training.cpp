// Training lowers the loss; stop + resume continues with the same state;
// checkpoints are atomic and damaged ones are rejected.
#include "TestSupport.h"
#include "evaluation/Metrics.h"
#include "generation/MotionAlignment.h"
#include "generation/MotionInterpolator.h"
#include "generation/NetworkInterpolator.h"
#include "generation/PixelGrid.h"
#include "training/Checkpoint.h"
#include "training/Trainer.h"
#include "training/ShippedModel.h"

#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <fstream>

using namespace ib;
namespace fs = std::filesystem;

namespace {
TrainingSettings tinySettings()
{
    TrainingSettings s = *presetSettings("quick");
    s.network.shape.width = 0.125;
    s.cropWidth = 48;
    s.cropHeight = 48;
    s.batchSize = 2;
    s.translationRange = 4;
    s.learningRate = 1e-3;
    s.checkpointIntervalSeconds = 1e6;
    return s;
}
TrainingRequest tinyRequest(const fs::path &model, int64_t iterations)
{
    TrainingRequest r;
    r.drawings = std::make_shared<const std::vector<cv::Mat>>(test::movingDisc({48, 48}, 4, 3, 5));
    r.settings = tinySettings();
    r.checkpointPath = model;
    r.targetIterations = iterations;
    return r;
}
std::map<std::string, torch::Tensor> optimizerState(const fs::path &model)
{
    auto c = Checkpoint::read(model);
    InbetweenNet net(c->info().settings.network);
    torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-3));
    c->restoreOptimizer(adam);
    std::map<std::string, torch::Tensor> out;
    int i = 0;
    for (auto &p : net->parameters()) {
        auto *state = dynamic_cast<torch::optim::AdamParamState *>(adam.state().at(c10::guts::to_string(p.unsafeGetTensorImpl())).get());
        out["avg" + std::to_string(i)] = state->exp_avg().clone();
        out["step" + std::to_string(i)] = torch::tensor(double(state->step()));
        ++i;
    }
    return out;
}
// A ring outline that slows down (x = 40, 62, 80, 94, 104, 110, 112): the
// arcs through a pair's neighbours differ from the straight line.
std::vector<cv::Mat> slowingRing()
{
    std::vector<cv::Mat> cut;
    for (double x : {40, 62, 80, 94, 104, 110, 112}) {
        cv::Mat m(96, 192, CV_32FC3, cv::Scalar::all(1.0));
        cv::circle(m, cv::Point(int(x), 48), 20, cv::Scalar::all(0.0), 2, cv::LINE_AA);
        cut.push_back(m);
    }
    return cut;
}
// A network whose output is its base shifted by `bias` (the output layer's
// bias; the output layers start at zero).
// The last training preview of two iterations of `preset` at a tiny size on
// `drawings`; empty if training failed.
cv::Mat lastPreview(const std::vector<cv::Mat> &drawings, const std::string &preset, DrawingMode mode)
{
    TrainingRequest r;
    r.drawings = std::make_shared<const std::vector<cv::Mat>>(drawings);
    r.settings = *presetSettings(preset);
    r.settings.network.shape.width = 0.125;
    r.settings.cropWidth = r.settings.cropHeight = 48;
    r.settings.batchSize = 2;
    r.settings.mode = mode;
    r.targetIterations = 2;
    r.previewIntervalSeconds = 1e-9;
    cv::Mat preview;
    TrainingCallbacks cb;
    cb.onPreview = [&](int64_t, const cv::Mat &image) { preview = image.clone(); };
    TrainingControl control;
    const Status s = runTraining(r, control, cb);
    return s.ok() ? preview : cv::Mat();
}

// The aligned preset at a tiny size, line art with an erase-only
// correction or cels with a free one.
TrainingSettings tinyAlignedSettings(bool lineArt)
{
    TrainingSettings s = *presetSettings("aligned");
    s.mode = lineArt ? DrawingMode::Scan : DrawingMode::Cel;
    s.network.shape.width = 0.125;
    s.cropWidth = s.cropHeight = 48;
    s.batchSize = 2;
    s.checkpointIntervalSeconds = 1e6;
    s.network.residualFromFirst = s.network.eraseOnly = lineArt;
    return s;
}
// Writes `net` as a start model of settings `s`, without optimizer state.
bool saveStartModel(const fs::path &path, InbetweenNet &net, const TrainingSettings &s)
{
    CheckpointInfo info;
    info.settings = s;
    return saveCheckpoint(path, net, nullptr, info).ok();
}
bool sameWeights(InbetweenNet &a, InbetweenNet &b)
{
    const auto pb = b->named_parameters();
    for (const auto &p : a->named_parameters())
        if (!torch::equal(p.value(), pb[p.key()]))
            return false;
    return true;
}

InbetweenNet withOutputBias(const NetworkConfig &config, float bias)
{
    InbetweenNet net(config);
    torch::NoGradGuard noGrad;
    for (auto &p : net->named_parameters())
        if (p.key() == "high28.bias")
            p.value().fill_(bias);
    return net;
}
} // namespace

class TestTraining : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { test::useTestThreads(); }

    void lossDecreases()
    {
        QTemporaryDir dir;
        TrainingRequest r = tinyRequest(dir.filePath(QStringLiteral("m.ibm")).toStdString(), 120);
        TrainingControl control;
        std::vector<double> losses;
        TrainingCallbacks cb;
        int progressCalls = 0;
        cb.onProgress = [&](const TrainingProgress &p) { ++progressCalls; };
        const Status s = runTraining(r, control, cb);
        QVERIFY2(s.ok(), s.message.c_str());
        QVERIFY(progressCalls > 0);
        auto c = Checkpoint::read(r.checkpointPath);
        QVERIFY(c.ok());
        QCOMPARE(c->info().iteration, int64_t(120));
        const auto &h = c->info().lossHistory; // means of 10 iterations each
        QCOMPARE(h.size(), size_t(12));
        const double early = (h[0] + h[1]) / 2, late = (h[10] + h[11]) / 2;
        QVERIFY2(late < early * 0.8, qPrintable(QStringLiteral("early %1 late %2").arg(early).arg(late)));
    }

    // The data thread runs OpenCV on one thread while training, and
    // OpenCV's count is process-wide: the rest of the process (the
    // studio generating after training) must get its own count back.
    void trainingGivesOpenCvItsThreadsBack()
    {
#if defined(__SANITIZE_THREAD__)
        constexpr bool underTsan = true;
#elif defined(__has_feature)
        constexpr bool underTsan = __has_feature(thread_sanitizer);
#else
        constexpr bool underTsan = false;
#endif
        if (underTsan) // TBB's uninstrumented hand-overs read as races there (util/SideBySide.h)
            QSKIP("OpenCV on two threads is not checked under ThreadSanitizer");
        QTemporaryDir dir;
        cv::setNumThreads(2);
        TrainingControl control;
        const Status s = runTraining(tinyRequest(dir.filePath(QStringLiteral("m.ibm")).toStdString(), 4), control, {});
        const int after = cv::getNumThreads();
        test::useTestThreads();
        QVERIFY2(s.ok(), s.message.c_str());
        QCOMPARE(after, 2);
    }

    // Stop at 20, resume to 30: the resumed run starts at 20 with the saved
    // optimizer moments, and the RNG continues instead of restarting.
    void stopAndResume()
    {
        QTemporaryDir dir;
        const fs::path model = dir.filePath(QStringLiteral("m.ibm")).toStdString();
        TrainingControl control;
        QVERIFY(runTraining(tinyRequest(model, 20), control, {}).ok());
        const auto saved = optimizerState(model);
        QCOMPARE(saved.at("step0").item<double>(), 20.0);
        const std::string rngAt20 = Checkpoint::read(model)->info().rngState;

        TrainingRequest resume = tinyRequest(model, 30);
        resume.resume = true;
        int64_t firstIteration = -1;
        TrainingCallbacks cb;
        cb.onProgress = [&](const TrainingProgress &p) { if (firstIteration < 0) firstIteration = p.iteration; };
        TrainingControl control2;
        QVERIFY(runTraining(resume, control2, cb).ok());
        QVERIFY(firstIteration >= 21 && firstIteration <= 30);
        auto after = Checkpoint::read(model);
        QCOMPARE(after->info().iteration, int64_t(30));
        QVERIFY(after->info().rngState != rngAt20);
        const auto resumed = optimizerState(model);
        QCOMPARE(resumed.at("step0").item<double>(), 30.0); // 20 restored + 10 new, not 10
        // The previous checkpoint is kept beside the new one.
        QVERIFY(fs::exists(previousCheckpointPath(model)));
        QCOMPARE(Checkpoint::read(previousCheckpointPath(model))->info().iteration, int64_t(20));
        // The moments continued from the saved ones: restoring the .prev
        // file gives exactly the state saved at iteration 20.
        const auto prev = optimizerState(previousCheckpointPath(model));
        QVERIFY(torch::equal(prev.at("avg0"), saved.at("avg0")));
    }

    void requestStopCheckpoints()
    {
        QTemporaryDir dir;
        const fs::path model = dir.filePath(QStringLiteral("m.ibm")).toStdString();
        Trainer trainer;
        std::atomic<int64_t> seen{0};
        TrainingCallbacks cb;
        cb.onProgress = [&](const TrainingProgress &p) { seen = p.iteration; };
        std::promise<Status> done;
        trainer.start(tinyRequest(model, 0), cb, [&](const Status &s) { done.set_value(s); });
        QTRY_VERIFY_WITH_TIMEOUT(seen.load() >= 3, 60000);
        trainer.pause();
        trainer.resume();
        trainer.requestStop();
        const Status s = done.get_future().get();
        QCOMPARE(s.code, StatusCode::Cancelled);
        auto c = Checkpoint::read(model);
        QVERIFY(c.ok());
        QVERIFY(c->info().iteration >= 3);
    }

    void damagedCheckpointsRejected()
    {
        QTemporaryDir dir;
        const fs::path model = dir.filePath(QStringLiteral("m.ibm")).toStdString();
        TrainingControl control;
        QVERIFY(runTraining(tinyRequest(model, 2), control, {}).ok());
        const auto size = fs::file_size(model);
        const fs::path cut = dir.filePath(QStringLiteral("cut.ibm")).toStdString();
        fs::copy_file(model, cut);
        fs::resize_file(cut, size / 2);
        auto truncated = Checkpoint::read(cut);
        QVERIFY(!truncated.ok());
        QVERIFY2(truncated.status().message.find("truncated") != std::string::npos, truncated.status().message.c_str());
        std::ofstream(dir.filePath(QStringLiteral("text.ibm")).toStdString()) << "hello";
        QVERIFY(!Checkpoint::read(dir.filePath(QStringLiteral("text.ibm")).toStdString()).ok());
        QVERIFY(!Checkpoint::read(dir.filePath(QStringLiteral("missing.ibm")).toStdString()).ok());

        // A resume whose checkpoint is damaged falls back to the .prev one.
        TrainingRequest again = tinyRequest(model, 4);
        again.resume = true;
        QVERIFY(runTraining(again, control, {}).ok()); // writes .prev = iteration 2
        fs::resize_file(model, fs::file_size(model) / 3);
        TrainingRequest fallback = tinyRequest(model, 6);
        fallback.resume = true;
        std::string note;
        TrainingCallbacks cb;
        cb.onNote = [&](const std::string &n) { note = n; };
        QVERIFY(runTraining(fallback, control, cb).ok());
        QVERIFY2(note.find("previous checkpoint") != std::string::npos, note.c_str());
        QCOMPARE(Checkpoint::read(model)->info().iteration, int64_t(6));
    }

    void resumeRejectsOtherImageSize()
    {
        QTemporaryDir dir;
        const fs::path model = dir.filePath(QStringLiteral("m.ibm")).toStdString();
        TrainingControl control;
        QVERIFY(runTraining(tinyRequest(model, 2), control, {}).ok());
        TrainingRequest other = tinyRequest(model, 4);
        other.resume = true;
        other.drawings = std::make_shared<const std::vector<cv::Mat>>(test::movingDisc({64, 48}, 4, 3, 5));
        const Status s = runTraining(other, control, {});
        QCOMPARE(s.code, StatusCode::BadInput);
        QVERIFY2(s.message.find("48×48") != std::string::npos, s.message.c_str());
        QCOMPARE(Checkpoint::read(model)->info().iteration, int64_t(2)); // untouched
    }

    // A new model can start from another cut's weights: they arrive
    // unchanged (learning rate 0 for the one step taken), while the
    // iteration count and the optimizer start from zero, and the other cut
    // may have another image size.
    void startFromAnotherModel()
    {
        QTemporaryDir dir;
        const fs::path previous = dir.filePath(QStringLiteral("previous.ibm")).toStdString();
        TrainingControl control;
        QVERIFY(runTraining(tinyRequest(previous, 20), control, {}).ok());

        const fs::path next = dir.filePath(QStringLiteral("next.ibm")).toStdString();
        TrainingRequest r = tinyRequest(next, 1);
        r.drawings = std::make_shared<const std::vector<cv::Mat>>(test::movingDisc({64, 48}, 5, 3, 7));
        r.settings.learningRate = 0;
        r.startFrom = previous;
        std::vector<std::string> notes;
        TrainingCallbacks cb;
        cb.onNote = [&](const std::string &n) { notes.push_back(n); };
        const Status s = runTraining(r, control, cb);
        QVERIFY2(s.ok(), s.message.c_str());
        QVERIFY(std::any_of(notes.begin(), notes.end(), [](const std::string &n) { return n.find("previous.ibm") != std::string::npos; }));

        auto from = Checkpoint::read(previous)->restoreModel(torch::kCPU);
        auto started = Checkpoint::read(next);
        QCOMPARE(started->info().iteration, int64_t(1));
        QCOMPARE(started->info().imageWidth, 64);
        auto to = started->restoreModel(torch::kCPU);
        const auto a = (*from)->named_parameters();
        const auto b = (*to)->named_parameters();
        QCOMPARE(a.size(), b.size());
        for (const auto &p : a)
            QVERIFY2(torch::equal(p.value(), b[p.key()]), p.key().c_str());
        // A random start differs: the copy is not what a seed gives anyway.
        InbetweenNet fresh(r.settings.network);
        QVERIFY(!torch::equal(fresh->named_parameters()["high5.weight"], a["high5.weight"]));
        QCOMPARE(optimizerState(next).at("step0").item<double>(), 1.0);
    }

    // A cut too short for held-out triplets (seven drawings: five motion
    // triplets, where the check needs seven) cannot check what it teaches,
    // but a start model learned none of it: the start model is checked on
    // the cut's own triplets (four, spread over the five) and kept as it
    // is, also when the run is resumed. Without a start model the same cut
    // trains, unchecked, as before.
    void shortCutChecksItsStartModelAndKeepsIt()
    {
        QTemporaryDir dir;
        const TrainingSettings s = tinyAlignedSettings(true);
        const fs::path startPath = dir.filePath(QStringLiteral("start.ibm")).toStdString();
        InbetweenNet start = withOutputBias(s.network, 0.95f); // erases all it may
        QVERIFY(saveStartModel(startPath, start, s));

        const std::vector<cv::Mat> cut = slowingRing();
        const fs::path modelPath = dir.filePath(QStringLiteral("short.ibm")).toStdString();
        TrainingRequest r;
        r.drawings = std::make_shared<const std::vector<cv::Mat>>(cut);
        r.settings = s;
        r.checkpointPath = modelPath;
        r.targetIterations = 20;
        r.startFrom = startPath;
        std::vector<std::string> notes;
        TrainingCallbacks cb;
        cb.onNote = [&](const std::string &n) { notes.push_back(n); };
        TrainingControl control;
        Status status = runTraining(r, control, cb);
        QVERIFY2(status.ok(), status.message.c_str());
        QVERIFY(std::any_of(notes.begin(), notes.end(), [](const std::string &n) { return n.find("kept as it is") != std::string::npos; }));

        auto checkWeightsAreTheStartModels = [&] {
            auto kept = Checkpoint::read(modelPath);
            QVERIFY(kept.ok());
            QCOMPARE(kept->info().iteration, int64_t(0));
            QCOMPARE(kept->info().refinementTriplets, 4);
            auto net = kept->restoreModel(torch::kCPU);
            const auto a = start->named_parameters();
            const auto b = (*net)->named_parameters();
            for (const auto &p : a)
                QVERIFY2(torch::equal(p.value(), b[p.key()]), p.key().c_str());
            // The verdict is the check of that network on the cut's motion triplets.
            std::vector<Triplet> motion;
            for (const Triplet &t : paperTriplets(int(cut.size())))
                if (t.first != t.last)
                    motion.push_back(t);
            QCOMPARE(motion.size(), size_t(5));
            const TrainingSettings &used = kept->info().settings;
            const RefinementCheck check = checkRefinement(start, refinementCases(cut, motion, used), used, torch::kCPU);
            QCOMPARE(kept->info().refinementScore, check.network);
            QCOMPARE(kept->info().baseScore, check.base);
            QCOMPARE(kept->info().refinementAccepted, check.accepted);
            QVERIFY(check.network != check.base); // the erasing start model changed the frames it was checked on
        };
        checkWeightsAreTheStartModels();
        r.resume = true;
        r.startFrom.clear();
        status = runTraining(r, control, cb);
        QVERIFY2(status.ok(), status.message.c_str());
        checkWeightsAreTheStartModels();

        TrainingRequest fresh = r;
        fresh.resume = false;
        fresh.targetIterations = 3;
        fresh.checkpointPath = dir.filePath(QStringLiteral("fresh.ibm")).toStdString();
        status = runTraining(fresh, control, {});
        QVERIFY2(status.ok(), status.message.c_str());
        auto trained = Checkpoint::read(fresh.checkpointPath);
        QCOMPARE(trained->info().iteration, int64_t(3));
        QCOMPARE(trained->info().refinementTriplets, 0);
        QVERIFY(!trained->info().refinementAccepted);
    }

    // Without a start model, a new line-art model of the aligned preset on
    // a cut too short to check a correction learned from it starts from the
    // line-art model shipped with the app and keeps it after the check.
    // Asked for random weights, with a network of another width, on a cut
    // long enough to check, or on cels, it starts from random weights and
    // trains, as before.
    void shortLineArtCutStartsFromTheShippedModel()
    {
        const fs::path shipped = shippedLineArtModel();
        QVERIFY2(!shipped.empty(), "resources/models/synthetic-line.ibm is missing");
        auto shippedModel = Checkpoint::read(shipped);
        QVERIFY2(shippedModel.ok(), shippedModel.status().message.c_str());
        QVERIFY(shippedModel->info().settings.network.eraseOnly);

        QTemporaryDir dir;
        TrainingSettings s = *presetSettings("aligned");
        s.mode = DrawingMode::Scan;
        s.cropWidth = s.cropHeight = 48;
        s.batchSize = 2;
        s.checkpointIntervalSeconds = 1e6;
        auto train = [&](const std::vector<cv::Mat> &cut, const TrainingSettings &settings, bool shippedStart, const QString &name,
                         std::vector<std::string> *notes) {
            TrainingRequest r;
            r.drawings = std::make_shared<const std::vector<cv::Mat>>(cut);
            r.settings = settings;
            r.checkpointPath = dir.filePath(name).toStdString();
            r.targetIterations = 2;
            r.shippedStart = shippedStart;
            TrainingCallbacks cb;
            cb.onNote = [notes](const std::string &n) { notes->push_back(n); };
            TrainingControl control;
            const Status status = runTraining(r, control, cb);
            return status.ok() ? Checkpoint::read(r.checkpointPath) : Result<Checkpoint>(status);
        };
        auto saysShipped = [&](const std::vector<std::string> &notes) {
            return std::any_of(notes.begin(), notes.end(), [&](const std::string &n) { return n.find(shipped.string()) != std::string::npos; });
        };

        std::vector<std::string> notes;
        auto kept = train(slowingRing(), s, true, QStringLiteral("short.ibm"), &notes);
        QVERIFY2(kept.ok(), kept.status().message.c_str());
        QVERIFY(saysShipped(notes));
        QCOMPARE(kept->info().iteration, int64_t(0));
        QCOMPARE(kept->info().refinementTriplets, 4);
        const auto a = (*shippedModel->restoreModel(torch::kCPU))->named_parameters();
        const auto b = (*kept->restoreModel(torch::kCPU))->named_parameters();
        for (const auto &p : a)
            QVERIFY2(torch::equal(p.value(), b[p.key()]), p.key().c_str());

        auto trainsFromRandom = [&](const std::vector<cv::Mat> &cut, const TrainingSettings &settings, bool shippedStart,
                                    const QString &name) {
            std::vector<std::string> n;
            auto m = train(cut, settings, shippedStart, name, &n);
            return m.ok() && !saysShipped(n) && m->info().iteration == 2;
        };
        QVERIFY(trainsFromRandom(slowingRing(), s, false, QStringLiteral("random.ibm")));
        TrainingSettings narrow = s;
        narrow.network.shape.width = 0.125;
        QVERIFY(trainsFromRandom(slowingRing(), narrow, true, QStringLiteral("narrow.ibm")));
        QVERIFY(trainsFromRandom(test::movingDisc({64, 48}, 9, 3, 5), s, true, QStringLiteral("long.ibm")));
        TrainingSettings cel = s;
        cel.mode = DrawingMode::Cel;
        QVERIFY(trainsFromRandom(slowingRing(), cel, true, QStringLiteral("cel.ibm")));
    }

    void startFromRefusesAnotherNetwork()
    {
        QTemporaryDir dir;
        const fs::path wide = dir.filePath(QStringLiteral("wide.ibm")).toStdString();
        TrainingControl control;
        TrainingRequest first = tinyRequest(wide, 2);
        first.settings.network.shape.width = 0.25;
        QVERIFY(runTraining(first, control, {}).ok());

        const fs::path next = dir.filePath(QStringLiteral("next.ibm")).toStdString();
        TrainingRequest r = tinyRequest(next, 2);
        r.startFrom = wide;
        Status s = runTraining(r, control, {});
        QCOMPARE(s.code, StatusCode::BadInput);
        QVERIFY2(s.message.find("wide.ibm") != std::string::npos && s.message.find("width 0.25") != std::string::npos &&
                     s.message.find("width 0.125") != std::string::npos,
                 s.message.c_str());
        QVERIFY(!fs::exists(next));

        r.startFrom = dir.filePath(QStringLiteral("missing.ibm")).toStdString();
        s = runTraining(r, control, {});
        QVERIFY(!s.ok());
        QVERIFY2(s.message.find("missing.ibm") != std::string::npos, s.message.c_str());
        QVERIFY(!fs::exists(next));
    }

    // The refinement check keeps the network only where it beats its base.
    // Cels (squared error, geometric mean): the target is grey 0.5, both moved drawings
    // white and so is the frame made without the correction (MSE 0.25); a
    // network whose output bias is −0.5 returns exactly the target and must
    // be accepted. Line art (chamfer): the frame without the correction is
    // already the target (one dark dot); an output bias of −0.3 turns all
    // paper to grey 0.7, "line" at the 0.99 threshold, and must be
    // rejected; an untrained network returns its first input, here that
    // same frame, a tie, which keeps the motion alone too.
    void refinementCheckKeepsOnlyImprovements()
    {
        TrainingSettings s = *presetSettings("aligned");
        s.network.shape.width = 0.125;
        const cv::Mat white(32, 32, CV_32FC3, cv::Scalar::all(1.0));
        const cv::Mat grey(32, 32, CV_32FC3, cv::Scalar::all(0.5));
        cv::Mat dot = white.clone();
        dot.at<cv::Vec3f>(16, 16) = cv::Vec3f(0, 0, 0);
        const std::vector<RefinementCase> celCase{{{white, white}, white, grey}};
        const std::vector<RefinementCase> lineCase{{{dot, white}, dot, dot}};

        {
            s.mode = DrawingMode::Cel;
            s.network.residualFromFirst = false;
            InbetweenNet net = withOutputBias(s.network, -0.5f);
            const RefinementCheck c = checkRefinement(net, celCase, s, torch::kCPU);
            QVERIFY2(c.accepted, qPrintable(QStringLiteral("%1 vs %2").arg(c.network).arg(c.base)));
            QVERIFY(std::abs(c.base - 0.25) < 1e-6);
            QVERIFY(c.network < 1.0001e-10); // a PSNR of 100 dB, where evaluation stops counting
        }
        {
            // Cels are scored by the squared error's geometric mean, which
            // ranks as the mean PSNR does. A correction of −0.1 everywhere:
            // on the grey target it gives 0.9 (MSE 0.16 against 0.25), on a
            // white target that the motion alone already is, 0.9 too (MSE
            // 0.01 against 0, counted as 1e-10). Arithmetic means
            // 0.085 < 0.125 would accept it; geometric ones √(0.16·0.01) =
            // 0.04 against √(0.25·1e-10) = 5e-6 reject it: faint noise on a
            // frame that does not move is not an improvement.
            InbetweenNet net = withOutputBias(s.network, -0.1f);
            const std::vector<RefinementCase> cases{celCase.front(), {{white, white}, white, white}};
            const RefinementCheck c = checkRefinement(net, cases, s, torch::kCPU);
            QVERIFY2(std::abs(c.network - 0.04) < 1e-6 && std::abs(c.base - 5e-6) < 1e-9,
                     qPrintable(QStringLiteral("%1 vs %2").arg(c.network).arg(c.base)));
            QVERIFY(!c.accepted);
        }
        s.mode = DrawingMode::Scan;
        s.network.residualFromFirst = true;
        {
            InbetweenNet net = withOutputBias(s.network, -0.3f);
            const RefinementCheck c = checkRefinement(net, lineCase, s, torch::kCPU);
            QCOMPARE(c.base, 0.0);
            QVERIFY(c.network > 0.0);
            QVERIFY(!c.accepted);
        }
        {
            InbetweenNet untrained(s.network);
            const RefinementCheck c = checkRefinement(untrained, lineCase, s, torch::kCPU);
            QCOMPARE(c.network, c.base);
            QVERIFY(!c.accepted);
        }
        {
            // The frame without the correction, not the network's input,
            // is what it must beat: here a target the input already is.
            InbetweenNet untrained(s.network);
            const RefinementCheck c = checkRefinement(untrained, {{{dot, white}, white, dot}}, s, torch::kCPU);
            QVERIFY(c.base > 0.0);
            QCOMPARE(c.network, 0.0);
            QVERIFY(c.accepted);
        }
        {
            // Nothing held out: nothing shows the correction generalises.
            InbetweenNet net = withOutputBias(s.network, -0.5f);
            const RefinementCheck c = checkRefinement(net, {}, s, torch::kCPU);
            QVERIFY(!c.accepted);
            QCOMPARE(c.triplets, 0);
        }
    }

    // A run keeps the weights that scored best on the check: a lower score
    // replaces the kept copy, a tie, a higher score or none (−1) does not;
    // swapping gives the network the kept weights and keeps its own, and
    // swapping again restores both. Looking costs at most a twentieth of
    // the training time: every 3 s, or 20× the last check where that is
    // longer (hand values).
    void bestCheckedWeightsAreKept()
    {
        TrainingSettings s = *presetSettings("aligned");
        s.network.shape.width = 0.125;
        InbetweenNet first = withOutputBias(s.network, -0.5f), second = withOutputBias(s.network, -0.1f);
        auto bias = [](InbetweenNet &net) {
            return net->named_parameters()["high28.bias"].view(-1)[0].item<float>();
        };
        BestCheckedWeights best;
        QVERIFY(best.empty());
        QVERIFY(!best.offer(-1.0, 5, first));
        QVERIFY(best.offer(0.3, 10, first));
        QVERIFY(!best.offer(0.3, 15, second));
        QVERIFY(!best.offer(0.5, 20, second));
        QCOMPARE(best.iteration(), int64_t(10));
        QCOMPARE(best.score(), 0.3);
        best.swapWith(second);
        QCOMPARE(bias(second), -0.5f);
        best.swapWith(second);
        QCOMPARE(bias(second), -0.1f);
        {
            // The copy is a copy: training the network on does not change it.
            torch::NoGradGuard noGrad;
            first->named_parameters()["high28.bias"].fill_(0.25f);
        }
        best.swapWith(first);
        QCOMPARE(bias(first), -0.5f);
        QVERIFY(best.offer(0.2, 30, second));
        QCOMPARE(best.iteration(), int64_t(30));
        QCOMPARE(secondsBetweenBestWeightsChecks(0.1), 3.0);
        QCOMPARE(secondsBetweenBestWeightsChecks(0.5), 10.0);
    }

    // On a cut long enough to hold triplets out, training that makes an
    // erase-only network worse keeps the weights it started from: a model
    // started from an untrained one (the motion alone, which nearly is the
    // cut's evenly moving disc) and trained at a learning rate that
    // scrambles it ends with the start model's weights and their own
    // check. A cel correction keeps its last weights, whatever the check.
    void trainingKeepsTheBestCheckedWeights_data()
    {
        QTest::addColumn<bool>("lineArt");
        QTest::newRow("line art, erase-only") << true;
        QTest::newRow("cels") << false;
    }
    void trainingKeepsTheBestCheckedWeights()
    {
        QFETCH(bool, lineArt);
        QTemporaryDir dir;
        const TrainingSettings s = tinyAlignedSettings(lineArt);
        const fs::path startPath = dir.filePath(QStringLiteral("start.ibm")).toStdString();
        InbetweenNet start(s.network);
        QVERIFY(saveStartModel(startPath, start, s));

        const std::vector<cv::Mat> cut = test::movingDisc({96, 64}, 9, 4);
        TrainingRequest r;
        r.drawings = std::make_shared<const std::vector<cv::Mat>>(cut);
        r.settings = s;
        r.settings.learningRate = 0.05;
        r.checkpointPath = dir.filePath(QStringLiteral("m.ibm")).toStdString();
        r.targetIterations = 6;
        r.startFrom = startPath;
        TrainingControl control;
        const Status status = runTraining(r, control, {});
        QVERIFY2(status.ok(), status.message.c_str());
        auto kept = Checkpoint::read(r.checkpointPath);
        QVERIFY(kept.ok());
        QCOMPARE(kept->info().iteration, int64_t(6));
        QVERIFY(kept->info().refinementTriplets >= 2);
        auto net = kept->restoreModel(torch::kCPU);
        QCOMPARE(sameWeights(start, *net), lineArt);
        if (lineArt)
            QCOMPARE(kept->info().refinementScore, kept->info().baseScore); // untrained: the motion alone
        else
            QVERIFY(kept->info().refinementScore != kept->info().baseScore);
        QVERIFY(!kept->info().refinementAccepted);
    }

    // The check's held-out triplets are moved as generation moves them: the
    // frame it must beat is the motion alone's 1/2 frame, along the arcs
    // through the drawings two before and two after where the cut has them
    // (a ring that slows down: the arcs' frame differs from the straight
    // one), straight where it does not; an erase-only correction is run on
    // that very frame and the other drawing moved to the same place, a cel
    // correction on the pair moved straight, as it was trained.
    void refinementCasesAreMovedAsGenerationMovesThem()
    {
        const std::vector<cv::Mat> cut = slowingRing();
        const std::vector<Triplet> heldOut{{0, 1, 2}, {2, 3, 4}};
        for (DrawingMode mode : {DrawingMode::Scan, DrawingMode::Cel}) {
            TrainingSettings s = *presetSettings("aligned");
            s.mode = mode;
            s.motion.arcs = true;
            s.network.residualFromFirst = s.network.eraseOnly = mode == DrawingMode::Scan;
            const std::vector<RefinementCase> cases = refinementCases(cut, heldOut, s);
            QCOMPARE(cases.size(), size_t(2));
            MotionInterpolator motion(mode, s.motion);
            const cv::Mat alongArcs = motion.inbetweens(cut[2], cut[4], 2, DrawingsAround{cut[0], cut[6]}).front();
            const cv::Mat straight = motion.inbetweens(cut[2], cut[4], 2).front();
            QVERIFY(cv::norm(alongArcs, straight, cv::NORM_INF) > 0.1);
            QCOMPARE(cv::norm(cases[1].withoutCorrection, alongArcs, cv::NORM_INF), 0.0);
            QCOMPARE(cv::norm(cases[0].withoutCorrection, motion.inbetweens(cut[0], cut[2], 2).front(), cv::NORM_INF), 0.0);
            QCOMPARE(cv::norm(cases[1].target, cut[3], cv::NORM_INF), 0.0);
            MotionAligner aligner(mode, s.motion);
            if (mode == DrawingMode::Scan) {
                QCOMPARE(cv::norm(cases[1].inputs.first, alongArcs, cv::NORM_INF), 0.0);
                const MovedPair pair = aligner.lineArtPairsAt(cut[2], cut[4], {0.5}, DrawingsAround{cut[0], cut[6]}).front();
                QCOMPARE(cv::norm(cases[1].inputs.second, pair.farther, cv::NORM_INF), 0.0);
            } else {
                const AlignedPair pair = aligner.alignTowardMiddle(cut[2], cut[4]);
                QCOMPARE(cv::norm(cases[1].inputs.first, pair.first, cv::NORM_INF), 0.0);
                QCOMPARE(cv::norm(cases[1].inputs.second, pair.second, cv::NORM_INF), 0.0);
            }
        }
    }

    // keepErasures by hand: ink becomes paper only where the corrected gray
    // reaches kEraseLevel (0.9) and is kEraseLift (0.05) lighter than the
    // ink, and the other moved drawing has paper there; paper and what the
    // metrics count as paper (gray ≥ 0.99) stay as they are whatever the
    // correction says.
    void erasuresAreKeptAndNothingElse()
    {
        // Pixels 6 and 7: a line's faint edge (gray 0.93) lifted by 0.03
        // stays, lifted by 0.06 goes. Pixels 8 and 9: ink the correction
        // would erase, where the other drawing has ink (gray 0.5; stays) and
        // where it has paper at the threshold (0.99; goes).
        const std::vector<cv::Vec3f> base{{0.2f, 0.2f, 0.2f}, {0.2f, 0.2f, 0.2f}, {1, 1, 1},
                                          {0.995f, 0.995f, 0.995f}, {0.9f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f},
                                          {0.93f, 0.93f, 0.93f}, {0.93f, 0.93f, 0.93f}, {0.2f, 0.2f, 0.2f},
                                          {0.2f, 0.2f, 0.2f}};
        // gray of the red ink: 0.299·0.9 + 0.587·0.1 + 0.114·0.1 = 0.3398
        const std::vector<cv::Vec3f> corrected{{0.95f, 0.95f, 0.95f}, {0.85f, 0.85f, 0.85f}, {0.3f, 0.3f, 0.3f},
                                               {0.95f, 0.95f, 0.95f}, {0.92f, 0.92f, 0.92f}, {0.9f, 0.9f, 0.9f},
                                               {0.96f, 0.96f, 0.96f}, {0.99f, 0.99f, 0.99f}, {0.95f, 0.95f, 0.95f},
                                               {0.95f, 0.95f, 0.95f}};
        const std::vector<cv::Vec3f> expected{{1, 1, 1}, {0.2f, 0.2f, 0.2f}, {1, 1, 1},
                                              {0.995f, 0.995f, 0.995f}, {1, 1, 1}, {1, 1, 1},
                                              {0.93f, 0.93f, 0.93f}, {1, 1, 1}, {0.2f, 0.2f, 0.2f},
                                              {1, 1, 1}};
        const int n = int(base.size());
        cv::Mat b(1, n, CV_32FC3), c(1, n, CV_32FC3), other(1, n, CV_32FC3, cv::Scalar::all(1.0));
        for (int i = 0; i < n; ++i) {
            b.at<cv::Vec3f>(0, i) = base[size_t(i)];
            c.at<cv::Vec3f>(0, i) = corrected[size_t(i)];
        }
        other.at<cv::Vec3f>(0, 8) = cv::Vec3f(0.5f, 0.5f, 0.5f);
        other.at<cv::Vec3f>(0, 9) = cv::Vec3f(0.99f, 0.99f, 0.99f);
        const cv::Mat out = keepErasures(b, other, c);
        for (int i = 0; i < n; ++i)
            QVERIFY2(out.at<cv::Vec3f>(0, i) == expected[size_t(i)], qPrintable(QStringLiteral("pixel %1").arg(i)));
    }

    // An erase-only line-art network (what the trainer makes for the aligned
    // preset) cannot draw: an output bias of −0.3, which turns the paper of
    // a free correction grey, leaves the moved drawing exactly as it is;
    // one of +0.95 erases its ink and only that.
    void eraseOnlyCorrectionCannotDraw()
    {
        TrainingSettings s = *presetSettings("aligned");
        s.mode = DrawingMode::Scan;
        s.network.shape.width = 0.125;
        s.network.residualFromFirst = true;
        const cv::Mat white(32, 32, CV_32FC3, cv::Scalar::all(1.0));
        cv::Mat dot = white.clone();
        dot.at<cv::Vec3f>(16, 16) = cv::Vec3f(0, 0, 0);
        auto run = [&](bool eraseOnly, float bias) {
            NetworkConfig config = s.network;
            config.eraseOnly = eraseOnly;
            InbetweenNet net = withOutputBias(config, bias);
            InferenceOptions options; // inputs aligned already, as in the refinement check
            options.mode = DrawingMode::Scan;
            NetworkInterpolator model(net, torch::kCPU, Precision::Float32, TilingSettings{}, options);
            return model.interpolate(dot, white);
        };
        QVERIFY(std::abs(run(false, -0.3f).at<cv::Vec3f>(2, 2)[0] - 0.7f) < 1e-5); // a free correction greys paper
        QCOMPARE(cv::norm(run(true, -0.3f), dot, cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(run(true, 0.95f), white, cv::NORM_INF), 0.0);
    }

    // With an erase-only correction in use, generation keeps the motion
    // alone's frames and only erases from them: at ×4 each of the 1/4, 1/2
    // and 3/4 frames is made from the pair itself along the arcs through
    // the drawings around, as MotionInterpolator makes it (not from a
    // generated 1/2 frame, SPEC.md §5's order), and the network runs on
    // each (an output that erases nothing leaves them exactly; one that
    // erases everything leaves only the ink the other drawing, moved to the
    // same place, has too).
    void eraseOnlyCorrectionKeepsTheMotionsFrames()
    {
        const std::vector<cv::Mat> cut = slowingRing();
        TrainingSettings s = *presetSettings("aligned");
        s.mode = DrawingMode::Scan;
        s.motion.arcs = true;
        s.network.shape.width = 0.125;
        s.network.residualFromFirst = s.network.eraseOnly = true;
        const DrawingsAround around{cut[0], cut[6]};
        const std::vector<cv::Mat> motion = MotionInterpolator(DrawingMode::Scan, s.motion).inbetweens(cut[2], cut[4], 4, around);
        const std::vector<cv::Mat> straight = MotionInterpolator(DrawingMode::Scan, s.motion).inbetweens(cut[2], cut[4], 4);
        QVERIFY(cv::norm(motion[1], straight[1], cv::NORM_INF) > 0.1);
        for (float bias : {-0.5f, 0.95f}) {
            InbetweenNet net = withOutputBias(s.network, bias);
            NetworkInterpolator model(net, torch::kCPU, Precision::Float32, TilingSettings{}, InferenceOptions::from(s, true));
            const std::vector<cv::Mat> frames = model.inbetweens(cut[2], cut[4], 4, around);
            QCOMPARE(frames.size(), size_t(3));
            MotionAligner aligner(DrawingMode::Scan, s.motion);
            const std::vector<MovedPair> pairs = aligner.lineArtPairsAt(cut[2], cut[4], {0.25, 0.5, 0.75}, around);
            for (size_t k = 0; k < 3; ++k) {
                QCOMPARE(cv::norm(pairs[k].nearer, motion[k], cv::NORM_INF), 0.0);
                if (bias < 0) {
                    QCOMPARE(cv::norm(frames[k], motion[k], cv::NORM_INF), 0.0);
                    continue;
                }
                const cv::Mat nearerInk = grayOf(motion[k]) < kLineThreshold, fartherInk = grayOf(pairs[k].farther) < kLineThreshold;
                const cv::Mat frameInk = grayOf(frames[k]) < kLineThreshold;
                QCOMPARE(cv::countNonZero(frameInk != (nearerInk & fartherInk)), 0);
                QVERIFY(cv::countNonZero(frameInk) > 0 && cv::countNonZero(frameInk) < cv::countNonZero(nearerInk));
            }
            if (bias < 0)
                QCOMPARE(cv::norm(model.interpolate(cut[2], cut[4]), straight[1], cv::NORM_INF), 0.0);
        }
    }

    // The trainer makes the aligned preset's line-art correction erase-only,
    // trained at half the preset's learning rate, and leaves cels' free at
    // the preset's rate; the choice is kept with the model, and a model
    // written before it existed corrects freely as it did.
    void eraseOnlyIsSetForLineArtAndStored()
    {
        for (DrawingMode mode : {DrawingMode::Scan, DrawingMode::Cel}) {
            QTemporaryDir dir;
            const fs::path model = dir.filePath(QStringLiteral("m.ibm")).toStdString();
            TrainingRequest r = tinyRequest(model, 1);
            TrainingSettings s = *presetSettings("aligned");
            s.mode = mode;
            s.network.shape.width = 0.125;
            s.cropWidth = s.cropHeight = 48;
            s.batchSize = 1;
            r.settings = s;
            TrainingControl control;
            const Status status = runTraining(r, control, {});
            QVERIFY2(status.ok(), status.message.c_str());
            const TrainingSettings storedSettings = Checkpoint::read(model)->info().settings;
            const NetworkConfig stored = storedSettings.network;
            QCOMPARE(stored.eraseOnly, mode == DrawingMode::Scan);
            QCOMPARE(storedSettings.learningRate, mode == DrawingMode::Scan ? 2.5e-4 : 5e-4);
            QCOMPARE(stored.residualFromFirst, mode == DrawingMode::Scan);
        }
        TrainingSettings settings = *presetSettings("aligned");
        settings.network.eraseOnly = true;
        QJsonObject json = settings.toJson();
        std::string error;
        QCOMPARE(TrainingSettings::fromJson(json, &error)->network.eraseOnly, true);
        json.remove(QStringLiteral("eraseOnly"));
        QCOMPARE(TrainingSettings::fromJson(json, &error)->network.eraseOnly, false);
        json[QStringLiteral("eraseOnly")] = 1;
        QVERIFY(!TrainingSettings::fromJson(json, &error).has_value());
        QVERIFY(error.find("eraseOnly") != std::string::npos);
    }

    // What the person who trained is told about the network's use: the
    // check's own figures, or that there was nothing to check it on; and
    // nothing for the paper's presets, whose output is the network's.
    void correctionUseIsExplained()
    {
        CheckpointInfo info;
        info.settings = *presetSettings("aligned");
        info.refinementTriplets = 3;
        info.refinementAccepted = false;
        info.refinementScore = 332.1;
        info.baseScore = 3.27;
        QString text = QString::fromStdString(describeCorrectionUse(info));
        QVERIFY2(text.contains(QStringLiteral("not used")) && text.contains(QStringLiteral("332.1 against 3.27"))
                     && text.contains(QStringLiteral("on 3 inbetween(s) of the cut that it did not learn from")),
                 qPrintable(text));
        info.refinementAccepted = true;
        info.refinementScore = 0.0049;
        info.baseScore = 0.0085;
        info.refinementTriplets = 1;
        text = QString::fromStdString(describeCorrectionUse(info));
        QVERIFY2(text.contains(QStringLiteral("is used")) && text.contains(QStringLiteral("0.0049 against 0.0085"))
                     && text.contains(QStringLiteral("on 1 inbetween(s) of the cut that it did not learn from")),
                 qPrintable(text));
        info.refinementTriplets = 0;
        text = QString::fromStdString(describeCorrectionUse(info));
        QVERIFY2(text.contains(QStringLiteral("not used")) && text.contains(QStringLiteral("too short")), qPrintable(text));
        info.settings = *presetSettings("scan");
        QVERIFY(describeCorrectionUse(info).empty());
    }

    // Erasing from drawings that calibration holds is never used, however
    // it scores: a stray dot on a held drawing, which an erase-everything
    // network removes (chamfer 0 against the target, the drawing alone more),
    // is accepted when the drawings move and rejected when they are held;
    // generation leaves it out and the model says why. A cel's correction of
    // held drawings is the check's to judge, as before.
    void heldDrawingsAreNotErasedFrom()
    {
        TrainingSettings s = *presetSettings("aligned");
        s.mode = DrawingMode::Scan;
        s.network.shape.width = 0.125;
        s.network.residualFromFirst = s.network.eraseOnly = true;
        cv::Mat target(32, 32, CV_32FC3, cv::Scalar::all(1.0));
        cv::line(target, {4, 8}, {27, 8}, cv::Scalar::all(0.0), 1);
        cv::Mat strayDot = target.clone();
        strayDot.at<cv::Vec3f>(24, 24) = cv::Vec3f(0, 0, 0);
        const std::vector<RefinementCase> cases{{{strayDot, target}, strayDot, target}};
        InbetweenNet net = withOutputBias(s.network, 0.95f);

        s.motion.flow = MotionFlow::Fused;
        QVERIFY(!s.erasesFromHeldDrawings());
        RefinementCheck moved = checkRefinement(net, cases, s, torch::kCPU);
        QCOMPARE(moved.network, 0.0);
        QVERIFY(moved.base > 0.0);
        QVERIFY(moved.accepted);
        QVERIFY(InferenceOptions::from(s, true).applyNetwork);

        s.motion.flow = MotionFlow::Hold;
        QVERIFY(s.erasesFromHeldDrawings());
        const RefinementCheck held = checkRefinement(net, cases, s, torch::kCPU);
        QCOMPARE(held.network, moved.network);
        QCOMPARE(held.base, moved.base);
        QVERIFY(!held.accepted);
        QVERIFY(!InferenceOptions::from(s, true).applyNetwork);
        CheckpointInfo info;
        info.settings = s;
        info.refinementAccepted = true; // as a file written before the rule would say
        info.refinementTriplets = 2;
        info.refinementScore = 0;
        info.baseScore = held.base;
        const QString text = QString::fromStdString(describeCorrectionUse(info));
        QVERIFY2(text.contains(QStringLiteral("not used")) && text.contains(QStringLiteral("held")), qPrintable(text));

        s.network.eraseOnly = false;
        QVERIFY(!s.erasesFromHeldDrawings());
        QVERIFY(InferenceOptions::from(s, true).applyNetwork);
    }

    // Which triplets the check holds out, worked out by hand from the rule
    // "every fourth motion triplet from the third, with the identity
    // triplet of its middle drawing, once there are seven motion triplets"
    // (the fewest that leave two held out).
    void heldOutTripletsForTheRefinementCheck()
    {
        auto same = [](const Triplet &a, const Triplet &b) { return a.first == b.first && a.middle == b.middle && a.last == b.last; };
        auto contains = [&](const std::vector<Triplet> &list, Triplet t) {
            return std::any_of(list.begin(), list.end(), [&](const Triplet &u) { return same(u, t); });
        };
        // 5 drawings: 3 motion triplets, too few; everything trains.
        TripletSplit five = splitForRefinementCheck(paperTriplets(5));
        QVERIFY(five.heldOut.empty());
        QCOMPARE(five.training.size(), size_t(3 + 5));
        // 8 drawings: 6 motion triplets would leave one held out, which is
        // too weak a check; everything trains.
        TripletSplit eight = splitForRefinementCheck(paperTriplets(8));
        QVERIFY(eight.heldOut.empty());
        QCOMPARE(eight.training.size(), size_t(6 + 8));
        // 9 drawings: (2,3,4) and (6,7,8) are held out with (3,3,3) and (7,7,7).
        TripletSplit nine = splitForRefinementCheck(paperTriplets(9));
        QCOMPARE(nine.heldOut.size(), size_t(2));
        QVERIFY(same(nine.heldOut[0], {2, 3, 4}));
        QVERIFY(same(nine.heldOut[1], {6, 7, 8}));
        QCOMPARE(nine.training.size(), size_t(7 + 9 - 4));
        QVERIFY(!contains(nine.training, {2, 3, 4}));
        QVERIFY(!contains(nine.training, {3, 3, 3}));
        QVERIFY(!contains(nine.training, {7, 7, 7}));
        QVERIFY(contains(nine.training, {1, 2, 3}));
        QVERIFY(contains(nine.training, {3, 4, 5}));
        QVERIFY(contains(nine.training, {4, 4, 4}));
        QVERIFY(contains(nine.training, {8, 8, 8}));
        // 14 drawings: 12 motion triplets, three held out.
        TripletSplit fourteen = splitForRefinementCheck(paperTriplets(14));
        QCOMPARE(fourteen.heldOut.size(), size_t(3));
        QVERIFY(same(fourteen.heldOut[0], {2, 3, 4}));
        QVERIFY(same(fourteen.heldOut[1], {6, 7, 8}));
        QVERIFY(same(fourteen.heldOut[2], {10, 11, 12}));
        QCOMPARE(fourteen.training.size(), size_t(12 + 14 - 6));
        for (int middle : {3, 7, 11})
            QVERIFY(!contains(fourteen.training, {middle, middle, middle}));
    }

    // A rejected correction: generation returns the aligned first drawing
    // itself (the splat), whatever the network's weights.
    void rejectedRefinementReturnsTheBase()
    {
        TrainingSettings s = *presetSettings("aligned");
        s.mode = DrawingMode::Scan;
        s.network.shape.width = 0.125;
        s.network.residualFromFirst = true;
        InbetweenNet net(s.network);
        {
            torch::NoGradGuard noGrad;
            for (auto &p : net->parameters())
                p.fill_(0.01f);
        }
        const cv::Mat a = test::discDrawing({64, 48}, 20, 24, 6), b = test::discDrawing({64, 48}, 30, 24, 6);
        NetworkInterpolator model(net, torch::kCPU, Precision::Float32, TilingSettings{}, InferenceOptions::from(s, false));
        const cv::Mat out = model.interpolate(a, b);
        MotionAligner aligner(DrawingMode::Scan);
        const cv::Mat expected = aligner.alignTowardMiddle(a, b).first;
        QCOMPARE(cv::norm(out, expected, cv::NORM_INF), 0.0);
        NetworkInterpolator used(net, torch::kCPU, Precision::Float32, TilingSettings{}, InferenceOptions::from(s, true));
        QVERIFY(cv::norm(used.interpolate(a, b), expected, cv::NORM_INF) > 0.0);
    }

    // The cel blend is kept with the model; files written before it existed
    // move cels whole, and a share outside [0, 1] is refused.
    // The training preview is what Generate would make of its pair: on a
    // sprite's pixel grid with the aligned preset, the network's own pixels
    // with the paper's (whose output SPEC.md fixes).
    void previewIsOnAPixelArtCutsGrid()
    {
        std::vector<cv::Mat> sprites;
        for (const cv::Mat &small : test::movingDisc({24, 24}, 4, 3, 5)) {
            cv::Mat enlarged;
            cv::resize(small, enlarged, {}, 4, 4, cv::INTER_NEAREST);
            sprites.push_back(enlarged);
        }
        const cv::Mat aligned = lastPreview(sprites, "aligned", DrawingMode::Cel);
        QVERIFY(!aligned.empty());
        QCOMPARE(aligned.size(), sprites.front().size());
        QCOMPARE(cv::norm(aligned, averageOverBlocks(aligned, 4), cv::NORM_INF), 0.0);
        const cv::Mat paper = lastPreview(sprites, "cell", DrawingMode::Cel);
        QVERIFY(!paper.empty());
        QVERIFY(cv::norm(paper, averageOverBlocks(paper, 4), cv::NORM_INF) > 1e-3);
    }

    // An erase-only correction's preview is what generation would make of
    // the pair: the first drawing moved, with some of its ink turned to
    // paper and nothing else changed (not the network's grey output).
    void erasingPreviewOnlyErases()
    {
        const std::vector<cv::Mat> drawings = test::movingDisc({48, 48}, 4, 3, 5);
        const cv::Mat preview = lastPreview(drawings, "aligned", DrawingMode::Scan);
        QVERIFY(!preview.empty());
        const cv::Mat moved = MotionAligner(DrawingMode::Scan, presetSettings("aligned")->motion).alignTowardMiddle(drawings[0], drawings[2]).first;
        for (int y = 0; y < preview.rows; ++y)
            for (int x = 0; x < preview.cols; ++x) {
                const cv::Vec3f p = preview.at<cv::Vec3f>(y, x);
                QVERIFY2(p == moved.at<cv::Vec3f>(y, x) || p == cv::Vec3f(1, 1, 1), qPrintable(QStringLiteral("pixel %1, %2").arg(x).arg(y)));
            }
    }

    void motionWarpShareIsStored()
    {
        TrainingSettings settings = *presetSettings("aligned");
        settings.motion = MotionSettings{MotionFlow::Blur, 0.01, 0.25};
        QJsonObject json = settings.toJson();
        std::string error;
        const auto back = TrainingSettings::fromJson(json, &error);
        QVERIFY2(back.has_value(), error.c_str());
        QCOMPARE(back->motion.warpShare, 0.25);
        QCOMPARE(back->motion.blur, 0.01);
        json.remove(QStringLiteral("motionWarpShare"));
        QCOMPARE(TrainingSettings::fromJson(json, &error)->motion.warpShare, 1.0);
        json[QStringLiteral("motionWarpShare")] = 1.5;
        QVERIFY(!TrainingSettings::fromJson(json, &error).has_value());
        QVERIFY(error.find("motionWarpShare") != std::string::npos);
    }

    // Arcs are kept with the model; a model written before them moved
    // straight and still does.
    void motionArcsAreStored()
    {
        TrainingSettings settings = *presetSettings("aligned");
        settings.motion = MotionSettings{MotionFlow::Blur, 0.01, 1.0, true};
        QJsonObject json = settings.toJson();
        std::string error;
        QCOMPARE(TrainingSettings::fromJson(json, &error)->motion.arcs, true);
        json.remove(QStringLiteral("motionArcs"));
        QCOMPARE(TrainingSettings::fromJson(json, &error)->motion.arcs, false);
        json[QStringLiteral("motionArcs")] = QStringLiteral("yes");
        QVERIFY(!TrainingSettings::fromJson(json, &error).has_value());
        QVERIFY(error.find("motionArcs") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestTraining)
#include "tst_training.moc"
