// Generation order (SPEC.md §5), file counts, frames.json, holds, tiling.
#include "TestSupport.h"
#include "evaluation/Evaluation.h"
#include "generation/Generation.h"
#include "generation/MotionAlignment.h"
#include "generation/MotionInterpolator.h"
#include "generation/NetworkInterpolator.h"
#include "generation/PixelGrid.h"
#include "generation/SheetGeneration.h"
#include "io/ImageIo.h"
#include "util/SideBySide.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgproc.hpp>

#include <array>
#include <atomic>
#include <stdexcept>
#include <thread>
#include <tuple>

using namespace ib;

namespace {
// Each drawing carries its identity in pixel (0,0); the fake network returns
// a new identity and records which pair it was called with.
class RecordingInterpolator : public Interpolator {
public:
    std::vector<std::pair<float, float>> calls;
    float nextId = 100;
    cv::Mat interpolate(const cv::Mat &a, const cv::Mat &b) override
    {
        calls.emplace_back(a.at<cv::Vec3f>(0, 0)[0], b.at<cv::Vec3f>(0, 0)[0]);
        cv::Mat out(a.size(), CV_32FC3, cv::Scalar::all(0.5));
        out.at<cv::Vec3f>(0, 0) = cv::Vec3f(nextId, 0, 0);
        nextId += 1;
        return out;
    }
    std::string name() const override { return "recording"; }
};
// Records, for each pair it is asked for, the identities (pixel (0,0), as
// `tagged` makes them) of the pair and of the drawings around it (−1: none).
class AroundRecorder : public Interpolator {
public:
    std::vector<std::array<float, 4>> calls; // first, second, before, after
    cv::Mat interpolate(const cv::Mat &a, const cv::Mat &) override { return a.clone(); }
    std::vector<cv::Mat> inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                    const DrawingsAround &around = {}) override
    {
        auto id = [](const cv::Mat &m) { return m.empty() ? -1.f : m.at<cv::Vec3f>(0, 0)[0]; };
        calls.push_back({id(first), id(second), id(around.before), id(around.after)});
        return std::vector<cv::Mat>(size_t(factor - 1), first.clone());
    }
    std::string name() const override { return "around"; }
};
// A black ring outline on white, centred at (cx, height / 2), for the
// calibration tests; `scale` multiplies the 128 × 96 drawing and the ring.
cv::Mat ringDrawing(double cx, int scale = 1)
{
    cv::Mat m(96 * scale, 128 * scale, CV_32FC3, cv::Scalar::all(1.0));
    cv::circle(m, cv::Point(int(cx), 48 * scale), 20 * scale, cv::Scalar::all(0.0), 3 * scale, cv::LINE_AA);
    return m;
}
cv::Mat tagged(float id)
{
    cv::Mat m(16, 16, CV_32FC3, cv::Scalar::all(1.0));
    m.at<cv::Vec3f>(0, 0) = cv::Vec3f(id, 0, 0);
    return m;
}
// Random colours, each pixel repeated into a k×k block (a sprite shown
// enlarged by nearest neighbour), cropped to `size`.
cv::Mat enlargedPixelArt(cv::Size small, int k, cv::Size size, unsigned seed)
{
    cv::Mat art(small, CV_32FC3);
    cv::RNG rng(seed);
    rng.fill(art, cv::RNG::UNIFORM, cv::Scalar::all(0.0), cv::Scalar::all(1.0));
    cv::Mat out(size, CV_32FC3);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            out.at<cv::Vec3f>(y, x) = art.at<cv::Vec3f>(y / k, x / k);
    return out;
}
} // namespace

class TestGeneration : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { test::useTestThreads(); }

    void planCounts_data()
    {
        QTest::addColumn<int>("drawings");
        QTest::addColumn<int>("factor");
        QTest::addColumn<int>("frames");
        QTest::newRow("2 drawings ×2") << 2 << 2 << 3;
        QTest::newRow("5 drawings ×2") << 5 << 2 << 9;   // 2(n−1)+1
        QTest::newRow("5 drawings ×4") << 5 << 4 << 17;  // 4(n−1)+1
        QTest::newRow("9 drawings ×4") << 9 << 4 << 33;
    }
    void planCounts()
    {
        QFETCH(int, drawings);
        QFETCH(int, factor);
        QFETCH(int, frames);
        QCOMPARE(int(planFrames(drawings, factor).size()), frames);
    }

    void planOrderFactorFour()
    {
        const auto plan = planFrames(3, 4);
        const double fractions[] = {0, 0.25, 0.5, 0.75, 0, 0.25, 0.5, 0.75, 0};
        const int sources[] = {0, 0, 0, 0, 1, 1, 1, 1, 2};
        QCOMPARE(plan.size(), size_t(9));
        for (size_t i = 0; i < plan.size(); ++i) {
            QCOMPARE(plan[i].fraction, fractions[i]);
            QCOMPARE(plan[i].source, sources[i]);
        }
    }

    // f½ = CNN(f_i, f_{i+1}); f¼ = CNN(f_i, f½); f¾ = CNN(f½, f_{i+1}).
    void pairOrderFollowsPaper()
    {
        RecordingInterpolator net;
        const auto out = inbetweensForPair(net, tagged(1), tagged(2), 4);
        QCOMPARE(net.calls.size(), size_t(3));
        QCOMPARE(net.calls[0], std::make_pair(1.f, 2.f));     // half from the drawings
        QCOMPARE(net.calls[1], std::make_pair(1.f, 100.f));   // quarter from f_i and f½
        QCOMPARE(net.calls[2], std::make_pair(100.f, 2.f));   // three quarters from f½ and f_{i+1}
        QCOMPARE(out.size(), size_t(3));
        QCOMPARE(out[0].at<cv::Vec3f>(0, 0)[0], 101.f); // ¼
        QCOMPARE(out[1].at<cv::Vec3f>(0, 0)[0], 100.f); // ½
        QCOMPARE(out[2].at<cv::Vec3f>(0, 0)[0], 102.f); // ¾
    }

    // How sheet cells find the cut's drawings: the numbers in the file
    // names when each file has its own, else the position; stems work too.
    void drawingIdsFromFileNames()
    {
        const DrawingIds named({"A0002.png", "A0005.png", "A0009.png"});
        QCOMPARE(named.indexFor("2"), 0);
        QCOMPARE(named.indexFor("005"), 1);
        QCOMPARE(named.indexFor("A0009"), 2);
        QCOMPARE(named.indexFor("3"), -1);
        QCOMPARE(named.idFor(2), std::string("9"));
        QCOMPARE(named.idFor(3), std::string());
        const DrawingIds sameNumbers({"a1.png", "b1.png"});
        QCOMPARE(sameNumbers.idFor(0), std::string("1"));
        QCOMPARE(sameNumbers.indexFor("2"), 1);
        QCOMPARE(sameNumbers.indexFor("b1"), 1);
    }

    // Where a result folder keeps each inbetween: frames of the ×factor
    // sequence are numbered from 0001 (drawing 1), four or two frames per
    // pair; the rest goes to extra/, named by drawing numbers from 1.
    void resultFilesOfInbetweens()
    {
        const std::filesystem::path r = "r";
        QCOMPARE(resultFileFor(r, 4, 0, 1, 1).string(), std::string("r/0002.png"));  // 1→2 at ¼: frame 2
        QCOMPARE(resultFileFor(r, 4, 2, 3, 2).string(), std::string("r/0011.png"));  // 3→4 at ½: 2·4 + 2 + 1
        QCOMPARE(resultFileFor(r, 2, 3, 4, 2).string(), std::string("r/0008.png"));  // 4→5 at ½ on ×2: 3·2 + 1 + 1
        QCOMPARE(resultFileFor(r, 2, 0, 1, 1).string(), std::string("r/extra/1_2_1.png")); // ×2 has no ¼
        QCOMPARE(resultFileFor(r, 4, 0, 2, 2).string(), std::string("r/extra/1_3_2.png")); // a jump 1→3
        QCOMPARE(resultFileFor(r, 4, 2, 1, 3, ".tif").string(), std::string("r/extra/3_2_3.tif")); // backwards
    }

    // Which inbetweens a sheet asks for, worked out by hand from the
    // rules of resultTimesheet().
    void sheetAsksForItsInbetweens()
    {
        // ×2 sequence frames: drawing i at 2i, its 1/2 at 2i+1; ×4: 4i + q.
        QCOMPARE(sequenceFrameFor(2, 0, 1, 2), 1);
        QCOMPARE(sequenceFrameFor(4, 1, 2, 1), 5);
        QCOMPARE(sequenceFrameFor(4, 2, 3, 2), 10);
        QCOMPARE(sequenceFrameFor(2, 0, 1, 1), -1); // ×2 has no quarters
        QCOMPARE(sequenceFrameFor(2, 0, 2, 2), -1); // not consecutive drawings

        const DrawingIds ids({"1.png", "2.png", "3.png"});
        const auto summary = [](const SheetNeeds &needs) {
            std::vector<std::vector<int>> rows; // from, to, factor, quarters...
            for (const SheetInbetween &n : needs.inbetweens) {
                rows.push_back({n.from, n.to, n.factor});
                rows.back().insert(rows.back().end(), n.quarters.begin(), n.quarters.end());
            }
            return rows;
        };
        // Holds: nothing across them, each change once.
        const Timesheet held = test::sheetShowing({"1", "1", "2", "2", "2", "3"});
        auto needs = sheetInbetweens(held, 2, ids, false);
        QVERIFY(needs.ok());
        QCOMPARE(summary(*needs), (std::vector<std::vector<int>>{{0, 1, 2, 2}, {1, 2, 2, 2}}));
        QVERIFY(sheetInbetweens(held, 2, ids, true)->inbetweens.empty()); // the ×2 sequence has both
        QCOMPARE(summary(*sheetInbetweens(held, 4, ids, false)), (std::vector<std::vector<int>>{{0, 1, 4, 1, 2, 3}, {1, 2, 4, 1, 2, 3}}));
        // 1 → 3 → 2: pairs the sequence lacks; 1 → 3 again is not asked twice.
        const Timesheet jump = test::sheetShowing({"1", "3", "2", "1", "3"});
        QCOMPARE(summary(*sheetInbetweens(jump, 2, ids, true)), (std::vector<std::vector<int>>{{0, 2, 2, 2}, {2, 1, 2, 2}, {1, 0, 2, 2}}));
        // On threes with ○ on the 2nd and 3rd frames of drawing 1: 1/3 and
        // 2/3 of the way, the nearest quarters 1/4 and 3/4; nothing else.
        Timesheet marked = test::sheetShowing({"1", "1", "1", "2", "2", "2", "3"});
        marked.columns[0].cells[1].mark = CellMark::Tick1;
        marked.columns[0].cells[2].mark = CellMark::Tick1;
        QVERIFY(!sheetGeneratesWholeSequence(marked));
        QVERIFY(sheetGeneratesWholeSequence(held));
        QCOMPARE(summary(*sheetInbetweens(marked, 2, ids, false)), (std::vector<std::vector<int>>{{0, 1, 4, 1, 3}}));
        // A drawing the cut lacks is reported, not generated.
        needs = sheetInbetweens(test::sheetShowing({"1", "1", "7", "2"}), 2, ids, false);
        QVERIFY(needs.ok());
        QCOMPARE(needs->unknownDrawings, std::vector<std::string>{"7"});
        QVERIFY(needs->inbetweens.empty());
    }

    // Each asked-for inbetween reaches the callback once, made in SPEC.md
    // §5's order; a cancel or a failed save stops the run.
    void sheetInbetweensAreMadeAndHandedOver()
    {
        Cut cut;
        for (int i = 1; i <= 3; ++i) {
            cut.files.push_back(std::to_string(i) + ".png");
            cut.drawings.push_back(tagged(float(i)));
        }
        const std::vector<SheetInbetween> needs{{0, 2, 4, {1, 3}}, {1, 0, 2, {2}}};
        RecordingInterpolator net;
        std::vector<std::tuple<size_t, size_t, float>> taken;
        const auto take = [&](size_t item, size_t k, const cv::Mat &image) {
            taken.emplace_back(item, k, image.at<cv::Vec3f>(0, 0)[0]);
            return Status::success();
        };
        QVERIFY(makeSheetInbetweens(cut, net, needs, nullptr, take).ok());
        // 1→3: ½ = 100 from the pair, ¼ = 101, ¾ = 102; then 2→1: 103.
        QCOMPARE(taken, (std::vector<std::tuple<size_t, size_t, float>>{{0, 0, 101.f}, {0, 1, 102.f}, {1, 0, 103.f}}));

        CancelToken cancel;
        cancel.cancel();
        taken.clear();
        QCOMPARE(makeSheetInbetweens(cut, net, needs, &cancel, take).code, StatusCode::Cancelled);
        QVERIFY(taken.empty());
        int calls = 0;
        const Status failed = makeSheetInbetweens(cut, net, needs, nullptr, [&](size_t, size_t, const cv::Mat &) {
            ++calls;
            return Status::failure("disk full");
        });
        QCOMPARE(failed.message, std::string("disk full"));
        QCOMPARE(calls, 1);
        QCOMPARE(makeSheetInbetweens(cut, net, {{0, 5, 2, {2}}}, nullptr, take).code, StatusCode::BadInput);
    }

    // A held drawing is repeated, never blended: no network call.
    void holdsAreNotInterpolated()
    {
        RecordingInterpolator net;
        const auto out = inbetweensForPair(net, tagged(1), tagged(1), 4);
        QCOMPARE(net.calls.size(), size_t(0));
        QCOMPARE(out.size(), size_t(3));
        QCOMPARE(out[1].at<cv::Vec3f>(0, 0)[0], 1.f);
    }

    void sequenceFilesAndFramesJson()
    {
        QTemporaryDir dir;
        Cut cut;
        cut.folder = dir.filePath(QStringLiteral("cut")).toStdString();
        for (int i = 0; i < 3; ++i) {
            cut.drawings.push_back(test::discDrawing({32, 16}, 8 + 8 * i, 8, 3));
            cut.files.push_back(cut.folder / ("d" + std::to_string(i + 1) + ".png"));
        }
        RecordingInterpolator net;
        GenerationRequest request;
        request.factor = 4;
        request.outputFolder = dir.filePath(QStringLiteral("out")).toStdString();
        int progressCalls = 0;
        GenerationCallbacks callbacks;
        callbacks.onProgress = [&](const GenerationProgress &p) { ++progressCalls; QCOMPARE(p.framesTotal, 9); };
        QVERIFY(generateSequence(cut, net, request, nullptr, callbacks).ok());
        QCOMPARE(progressCalls, 9);
        for (int i = 1; i <= 9; ++i)
            QVERIFY(QFile::exists(dir.filePath(QStringLiteral("out/%1.png").arg(i, 4, 10, QLatin1Char('0')))));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("out/0010.png"))));
        QFile json(dir.filePath(QStringLiteral("out/frames.json")));
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(json.readAll()).object();
        const QJsonArray frames = root.value(QStringLiteral("frames")).toArray();
        QCOMPARE(frames.size(), 9);
        QCOMPARE(frames[5].toObject().value(QStringLiteral("file")).toString(), QStringLiteral("0006.png"));
        QCOMPARE(frames[5].toObject().value(QStringLiteral("source")).toInt(), 1);
        QCOMPARE(frames[5].toObject().value(QStringLiteral("fraction")).toDouble(), 0.25);
        QCOMPARE(frames[8].toObject().value(QStringLiteral("sourceFile")).toString(), QStringLiteral("d3.png"));
        // Output keeps the input size exactly.
        auto first = loadDrawing(dir.filePath(QStringLiteral("out/0003.png")).toStdString());
        QVERIFY(first.ok());
        QCOMPARE(first->size(), cv::Size(32, 16));
    }

    void cancelStopsEarly()
    {
        QTemporaryDir dir;
        Cut cut;
        cut.folder = dir.path().toStdString();
        for (int i = 0; i < 4; ++i) {
            cut.drawings.push_back(tagged(float(i)));
            cut.files.push_back("x.png");
        }
        RecordingInterpolator net;
        CancelToken cancel;
        GenerationCallbacks callbacks;
        callbacks.onProgress = [&](const GenerationProgress &p) { if (p.framesDone == 2) cancel.cancel(); };
        GenerationRequest request;
        request.outputFolder = dir.filePath(QStringLiteral("out")).toStdString();
        const Status s = generateSequence(cut, net, request, &cancel, callbacks);
        QCOMPARE(s.code, StatusCode::Cancelled);
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("out/frames.json"))));
    }

    // Tiled inference matches whole-image inference away from nothing: with
    // an untrained network the two agree closely (margins carry context).
    void tilingKeepsSizeAndAgrees()
    {
        torch::manual_seed(1);
        NetworkConfig config;
        config.shape.width = 0.125;
        InbetweenNet net(config);
        const cv::Mat a = test::discDrawing({200, 120}, 60, 60, 20);
        const cv::Mat b = test::discDrawing({200, 120}, 80, 60, 20);
        NetworkInterpolator whole(net, torch::kCPU, Precision::Float32, TilingSettings{1024, 64});
        NetworkInterpolator tiled(net, torch::kCPU, Precision::Float32, TilingSettings{64, 32});
        const cv::Mat w = whole.interpolate(a, b);
        const cv::Mat t = tiled.interpolate(a, b);
        QCOMPARE(w.size(), cv::Size(200, 120));
        QCOMPARE(t.size(), cv::Size(200, 120));
        cv::Mat diff;
        cv::absdiff(w, t, diff);
        QVERIFY2(cv::mean(diff)[0] < 0.05, qPrintable(QString::number(cv::mean(diff)[0])));
    }

    // Line art moves along the flow measured at each of its own pixels. A
    // line two pixels wide at x = 4 (black) and x = 5 (grey 0.4), rows 2 to
    // 13, with flow (12, 0) on its pixels and none on the paper, lands at
    // x = 10 and 11 with fraction ½, its values copied (the grey stays 0.4).
    // Where it was, nothing lands; the neighbours' mean source there is the
    // line itself, whose own motion takes it 6 px away, so it is dropped and
    // the paper is white. Every other pixel is paper that stayed put.
    void linesMoveAlongTheirOwnFlow()
    {
        cv::Mat image(16, 24, CV_32FC3, cv::Scalar::all(1.0));
        cv::Mat flow(16, 24, CV_32FC2, cv::Scalar::all(0));
        for (int y = 2; y <= 13; ++y) {
            image.at<cv::Vec3f>(y, 4) = cv::Vec3f(0, 0, 0);
            image.at<cv::Vec3f>(y, 5) = cv::Vec3f(0.4f, 0.4f, 0.4f);
            flow.at<cv::Vec2f>(y, 4) = flow.at<cv::Vec2f>(y, 5) = cv::Vec2f(12, 0);
        }
        const cv::Mat out = moveLinesByFlow(image, flow, 0.5);
        for (int y = 0; y < 16; ++y) {
            for (int x = 0; x < 24; ++x) {
                float expected = 1.0f;
                if (y >= 2 && y <= 13 && x == 10)
                    expected = 0.0f;
                if (y >= 2 && y <= 13 && x == 11)
                    expected = 0.4f;
                QCOMPARE(out.at<cv::Vec3f>(y, x)[1], expected);
            }
        }
    }

    // A flow that stretches a line leaves destinations nothing reaches
    // between the ones its pixels land on. Flow (2(x − 4), 0) everywhere
    // sends x to 2x − 4 at fraction ½: the line on rows 7 and 8 from x = 4
    // to 15 lands on every second pixel from 4 to 26. Each pixel between
    // takes the mean source of its neighbours, x + ½ on the line, whose own
    // motion lands it exactly there: the line comes out unbroken from 4 to
    // 26 and no thicker (rows 6 and 9 stay paper).
    void stretchedLinesStayContinuous()
    {
        cv::Mat image(16, 48, CV_32FC3, cv::Scalar::all(1.0));
        cv::Mat flow(16, 48, CV_32FC2);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 48; ++x)
                flow.at<cv::Vec2f>(y, x) = cv::Vec2f(2.0f * float(x - 4), 0);
        for (int x = 4; x <= 15; ++x)
            image.at<cv::Vec3f>(7, x) = image.at<cv::Vec3f>(8, x) = cv::Vec3f(0, 0, 0);
        const cv::Mat out = moveLinesByFlow(image, flow, 0.5);
        for (int x = 4; x <= 26; ++x)
            for (int y : {7, 8})
                QVERIFY2(out.at<cv::Vec3f>(y, x)[0] == 0.0f, qPrintable(QStringLiteral("gap at (%1, %2)").arg(x).arg(y)));
        for (int x = 0; x < 48; ++x) {
            for (int y : {0, 6, 9, 15})
                QCOMPARE(out.at<cv::Vec3f>(y, x)[0], 1.0f);
            // Past the line's ends, within the rounding of one pixel.
            if (x < 3 || x > 27)
                QCOMPARE(out.at<cv::Vec3f>(7, x)[0], 1.0f);
        }
    }

    // A one-pixel line at x = 10 (every row), flow (4, 0) on it and none
    // on the paper, fraction ½: it lands at x = 12 and nothing lands at 10.
    // That hole's landed neighbours within 3 px (σ = 1) came from 7, 8, 9,
    // 11, 10 (the line, now at 12) and 13: weights e^(−d²/2) for d = 1, 2,
    // 3 on each side sum to 1.50596, and the line's pixel, 2 px short of
    // where its symmetric place would be, pulls the mean source to
    // 10 − 2 × 0.13534 / 1.50596 = 9.82027. The flow there, bilinear
    // between 0 at 9 and 4 at 10, is 3.28108, and half of it takes the
    // source to 11.46081: 1.46 px from the hole. Line art (within 1 px)
    // leaves the hole paper; cels (within 2 px) keep the sample, the line's
    // own ink, there.
    void holesKeepASampleWithinAPixelForLinesAndTwoForCels()
    {
        cv::Mat image(9, 24, CV_32FC3, cv::Scalar::all(1.0));
        cv::Mat flow(9, 24, CV_32FC2, cv::Scalar::all(0));
        for (int y = 0; y < 9; ++y) {
            image.at<cv::Vec3f>(y, 10) = cv::Vec3f(0, 0, 0);
            flow.at<cv::Vec2f>(y, 10) = cv::Vec2f(4, 0);
        }
        const int row = 4; // 3 rows of neighbours on each side
        const cv::Mat lines = moveLinesByFlow(image, flow, 0.5);
        for (int x = 0; x < 24; ++x)
            QCOMPARE(lines.at<cv::Vec3f>(row, x)[0], x == 12 ? 0.0f : 1.0f);
        cv::Mat reached;
        const cv::Mat cel = moveByFlow(image, flow, 0.5, &reached);
        for (int x = 0; x < 24; ++x)
            QCOMPARE(cel.at<cv::Vec3f>(row, x)[0], x == 12 || x == 10 ? 0.0f : 1.0f);
        QCOMPARE(int(reached.at<uchar>(row, 10)), 255);
    }

    // Where two pixels land on one destination the darker wins (grey 0.2
    // over grey 0.5 over paper), where they came from is paper again, and
    // a pixel moved outside the drawing is dropped.
    void movedLinesKeepTheDarkestAndDropWhatLeaves()
    {
        cv::Mat image(3, 16, CV_32FC3, cv::Scalar::all(1.0));
        image.at<cv::Vec3f>(1, 0) = cv::Vec3f(0.5f, 0.5f, 0.5f);
        image.at<cv::Vec3f>(1, 12) = cv::Vec3f(0.2f, 0.2f, 0.2f);
        image.at<cv::Vec3f>(2, 15) = cv::Vec3f(0, 0, 0);
        cv::Mat flow(3, 16, CV_32FC2, cv::Scalar::all(0));
        flow.at<cv::Vec2f>(1, 0) = cv::Vec2f(12, 0);   // (0, 1) → (6, 1)
        flow.at<cv::Vec2f>(1, 12) = cv::Vec2f(-12, 0); // (12, 1) → (6, 1)
        flow.at<cv::Vec2f>(2, 15) = cv::Vec2f(30, 0);  // leaves the drawing
        const cv::Mat out = moveLinesByFlow(image, flow, 0.5);
        QCOMPARE(out.at<cv::Vec3f>(1, 6)[0], 0.2f);
        QCOMPARE(out.at<cv::Vec3f>(1, 0)[0], 1.0f);
        QCOMPARE(out.at<cv::Vec3f>(1, 12)[0], 1.0f);
        QCOMPARE(out.at<cv::Vec3f>(2, 15)[0], 1.0f);
        double darkest = 1;
        cv::minMaxLoc(out.reshape(1), &darkest);
        QCOMPARE(float(darkest), 0.2f);
    }

    // Inbetweens from motion alone. Held drawings: line art returns the
    // first drawing unchanged, cels the cross-fade (a + b)/2, worked out
    // here pixel by pixel. A moving disc of line art lands halfway: its ink
    // centre, measured on the output, is at x = 48 between 40 and 56. And
    // it is what the aligned presets generate when their correction is not
    // used, pixel for pixel (NetworkInterpolator with the check failed).
    void motionAloneInbetweens()
    {
        const cv::Size size(96, 64);
        const cv::Mat a = test::discDrawing(size, 40, 32, 8), b = test::discDrawing(size, 56, 32, 8);
        MotionSettings hold;
        hold.flow = MotionFlow::Hold;
        MotionInterpolator heldLines(DrawingMode::Scan, hold);
        QCOMPARE(cv::norm(heldLines.interpolate(a, b), a, cv::NORM_INF), 0.0);
        MotionInterpolator heldCels(DrawingMode::Cel, hold);
        const cv::Mat fade = heldCels.interpolate(a, b);
        for (int y = 0; y < size.height; ++y)
            for (int x = 0; x < size.width; ++x) {
                const float expected = 0.5f * (a.at<cv::Vec3f>(y, x)[0] + b.at<cv::Vec3f>(y, x)[0]);
                QVERIFY(std::abs(fade.at<cv::Vec3f>(y, x)[0] - expected) < 1e-6f);
            }

        MotionInterpolator lines(DrawingMode::Scan, MotionSettings{});
        const cv::Mat middle = lines.interpolate(a, b);
        double inkSum = 0, xSum = 0;
        for (int y = 0; y < size.height; ++y)
            for (int x = 0; x < size.width; ++x) {
                const double ink = 1.0 - middle.at<cv::Vec3f>(y, x)[0];
                inkSum += ink;
                xSum += ink * x;
            }
        QVERIFY(inkSum > 100);
        QVERIFY2(std::abs(xSum / inkSum - 48.0) < 1.5, qPrintable(QString::number(xSum / inkSum)));
        QCOMPARE(middle.at<cv::Vec3f>(2, 2)[0], 1.0f); // paper stays white

        for (DrawingMode mode : {DrawingMode::Scan, DrawingMode::Cel}) {
            TrainingSettings s = *presetSettings("aligned");
            s.mode = mode;
            s.network.shape.width = 0.125;
            s.network.residualFromFirst = mode == DrawingMode::Scan; // as the trainer sets it
            InbetweenNet net(s.network);
            NetworkInterpolator rejected(net, torch::kCPU, Precision::Float32, TilingSettings{}, InferenceOptions::from(s, false));
            MotionInterpolator motion(mode, s.motion);
            QCOMPARE(cv::norm(motion.interpolate(a, b), rejected.interpolate(a, b), cv::NORM_INF), 0.0);
        }
        // The cut's own motion: a disc moving steadily is not a hold.
        const MotionInterpolator picked = MotionInterpolator::forCut(test::movingDisc(size, 5, 8, 8), DrawingMode::Scan);
        QVERIFY(picked.motion().flow != MotionFlow::Hold);
    }

    // Pixel art enlarged by whole blocks is found from the drawings alone:
    // the largest block size at which every block of every drawing is one
    // colour, partial blocks at the right and bottom included.
    void pixelArtBlockSize()
    {
        const cv::Mat six = enlargedPixelArt({12, 9}, 6, {72, 54}, 1);
        QCOMPARE(pixelBlockSize({six}), 6); // not 3 or 2, which also hold
        QCOMPARE(pixelBlockSize({six, enlargedPixelArt({12, 9}, 6, {72, 54}, 2)}), 6);
        QCOMPARE(pixelBlockSize({enlargedPixelArt({12, 9}, 4, {46, 35}, 3)}), 4); // cropped mid-block
        // One drawing of the cut on another grid: only the common one holds.
        QCOMPARE(pixelBlockSize({six, enlargedPixelArt({24, 18}, 3, {72, 54}, 4)}), 3);
        // A single pixel off its block's colour: not pixel art at all.
        cv::Mat touched = six.clone();
        touched.at<cv::Vec3f>(13, 25) = cv::Vec3f(0.5f, 0.5f, 0.5f);
        QCOMPARE(pixelBlockSize({six, touched}), 1);
        // Drawn lines are not pixel art.
        QCOMPARE(pixelBlockSize({ringDrawing(60)}), 1);
        // 3×3 pixels enlarged 8×: 24 px is under four blocks of 8, so the
        // largest block that counts is 4 (6 would straddle the edge at 8).
        QCOMPARE(pixelBlockSize({enlargedPixelArt({3, 3}, 8, {24, 24}, 5)}), 4);
    }

    // Each block replaced by its mean, worked out by hand on a 3×5 image
    // with 2×2 blocks (partial ones at the right and bottom).
    void averageOverBlocksByHand()
    {
        const float v[3][5] = {{0.0f, 0.2f, 0.4f, 0.6f, 1.0f}, {0.4f, 0.6f, 0.0f, 0.2f, 0.0f}, {0.1f, 0.3f, 0.5f, 0.7f, 0.9f}};
        cv::Mat image(3, 5, CV_32FC3);
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 5; ++x)
                image.at<cv::Vec3f>(y, x) = cv::Vec3f(v[y][x], 1.0f - v[y][x], 0.25f);
        // Blocks: (0.0+0.2+0.4+0.6)/4 = 0.3; (0.4+0.6+0.0+0.2)/4 = 0.3;
        // (1.0+0.0)/2 = 0.5; (0.1+0.3)/2 = 0.2; (0.5+0.7)/2 = 0.6; 0.9.
        const float expected[3][5] = {{0.3f, 0.3f, 0.3f, 0.3f, 0.5f}, {0.3f, 0.3f, 0.3f, 0.3f, 0.5f}, {0.2f, 0.2f, 0.6f, 0.6f, 0.9f}};
        const cv::Mat out = averageOverBlocks(image, 2);
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 5; ++x) {
                const cv::Vec3f got = out.at<cv::Vec3f>(y, x);
                QVERIFY2(std::abs(got[0] - expected[y][x]) < 1e-6f && std::abs(got[1] - (1.0f - expected[y][x])) < 1e-6f
                             && std::abs(got[2] - 0.25f) < 1e-6f,
                         qPrintable(QStringLiteral("(%1, %2): %3").arg(y).arg(x).arg(got[0])));
            }
        QCOMPARE(cv::norm(averageOverBlocks(image, 1), image, cv::NORM_INF), 0.0);
    }

    // On the grid, a frame is never further from a real inbetween drawn on
    // that grid: the block mean is the nearest single colour to the block's
    // pixels. Cels of enlarged pixel art are put on the grid, line art and
    // other cels are not, and the network of a paper preset never is.
    void pixelArtInbetweensStayOnTheirGrid()
    {
        const cv::Mat target = enlargedPixelArt({16, 12}, 5, {80, 60}, 7);
        cv::Mat predicted(target.size(), CV_32FC3);
        cv::RNG(8).fill(predicted, cv::RNG::UNIFORM, cv::Scalar::all(0.0), cv::Scalar::all(1.0));
        const cv::Mat snapped = averageOverBlocks(predicted, 5);
        QVERIFY(cv::norm(snapped, target, cv::NORM_L2) < cv::norm(predicted, target, cv::NORM_L2));
        QCOMPARE(pixelBlockSize({snapped}), 5);

        const std::vector<cv::Mat> sprite = {enlargedPixelArt({16, 12}, 5, {80, 60}, 9), enlargedPixelArt({16, 12}, 5, {80, 60}, 10),
                                             enlargedPixelArt({16, 12}, 5, {80, 60}, 11)};
        int block = 0;
        auto cels = onPixelGrid(std::make_unique<MotionInterpolator>(MotionInterpolator::forCut(sprite, DrawingMode::Cel)), sprite,
                                DrawingMode::Cel, &block);
        QCOMPARE(block, 5);
        QCOMPARE(QString::fromStdString(cels->name()), QStringLiteral("motion"));
        MotionInterpolator plain = MotionInterpolator::forCut(sprite, DrawingMode::Cel);
        const std::vector<cv::Mat> quarters = cels->inbetweens(sprite[0], sprite[1], 4);
        const std::vector<cv::Mat> unsnapped = plain.inbetweens(sprite[0], sprite[1], 4);
        QCOMPARE(quarters.size(), size_t(3));
        for (size_t k = 0; k < quarters.size(); ++k)
            QCOMPARE(cv::norm(quarters[k], averageOverBlocks(unsnapped[k], 5), cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(cels->interpolate(sprite[0], sprite[1]), averageOverBlocks(plain.interpolate(sprite[0], sprite[1]), 5),
                          cv::NORM_INF),
                 0.0);

        auto lines = onPixelGrid(std::make_unique<MotionInterpolator>(DrawingMode::Scan, MotionSettings{}), sprite, DrawingMode::Scan,
                                 &block);
        QCOMPARE(block, 1);
        QVERIFY(dynamic_cast<MotionInterpolator *>(lines.get()) != nullptr);
        const std::vector<cv::Mat> drawn = {ringDrawing(50), ringDrawing(60), ringDrawing(70)};
        auto drawnCels = onPixelGrid(std::make_unique<MotionInterpolator>(DrawingMode::Cel, MotionSettings{}), drawn, DrawingMode::Cel,
                                     &block);
        QCOMPARE(block, 1);
        QVERIFY(dynamic_cast<MotionInterpolator *>(drawnCels.get()) != nullptr);

        for (const char *preset : {"cell", "aligned"}) {
            TrainingSettings s = *presetSettings(preset);
            s.mode = DrawingMode::Cel;
            s.network.shape.width = 0.125;
            InbetweenNet net(s.network);
            const InferenceOptions options = InferenceOptions::from(s);
            auto network = onPixelGrid(std::make_unique<NetworkInterpolator>(net, torch::kCPU, Precision::Float32, TilingSettings{}, options),
                                       sprite, options, &block);
            const bool aligned = std::string(preset) == "aligned";
            QCOMPARE(block, aligned ? 5 : 1);
            QCOMPARE(dynamic_cast<PixelGridInterpolator *>(network.get()) != nullptr, aligned);
        }
    }

    // The motion alone at ×4 makes every inbetween from the pair itself. A
    // disc of line art at x = 40 in black and at x = 56 in grey 0.25: the
    // 1/4, 1/2 and 3/4 frames have their ink centre at 40 + 16·t = 44, 48
    // and 52. The 1/4 and 1/2 frames are the first drawing's lines moved
    // (darkest pixel 0, its black); the 3/4 frame is the second's moved back
    // (darkest pixel exactly 0.25: copied, not blended, and not made from
    // the generated 1/2 frame, whose darkest is 0). Held cels at 1/4 are
    // 3/4·a + 1/4·b, pixel by pixel. A network whose correction is not used
    // gives the same three frames, for line art and cels.
    void motionAloneQuartersFromThePair()
    {
        const cv::Size size(96, 64);
        const cv::Mat a = test::discDrawing(size, 40, 32, 8);
        cv::Mat b = test::discDrawing(size, 56, 32, 8);
        b = b * 0.75 + 0.25;
        MotionInterpolator lines(DrawingMode::Scan, MotionSettings{});
        const std::vector<cv::Mat> out = lines.inbetweens(a, b, 4);
        QCOMPARE(out.size(), size_t(3));
        const double expectedCentre[] = {44, 48, 52};
        const float expectedDarkest[] = {0.0f, 0.0f, 0.25f};
        for (size_t k = 0; k < 3; ++k) {
            double inkSum = 0, xSum = 0, darkest = 1;
            for (int y = 0; y < size.height; ++y)
                for (int x = 0; x < size.width; ++x) {
                    const double v = out[k].at<cv::Vec3f>(y, x)[0];
                    inkSum += 1.0 - v;
                    xSum += (1.0 - v) * x;
                    darkest = std::min(darkest, v);
                }
            QVERIFY(inkSum > 50);
            QVERIFY2(std::abs(xSum / inkSum - expectedCentre[k]) < 1.5, qPrintable(QStringLiteral("frame %1: centre %2").arg(k).arg(xSum / inkSum)));
            QCOMPARE(float(darkest), expectedDarkest[k]);
        }
        QCOMPARE(cv::norm(out[1], lines.interpolate(a, b), cv::NORM_INF), 0.0); // 1/2 as at ×2

        MotionSettings hold;
        hold.flow = MotionFlow::Hold;
        MotionInterpolator heldCels(DrawingMode::Cel, hold);
        const cv::Mat quarter = heldCels.inbetweens(a, b, 4)[0];
        for (int y = 0; y < size.height; ++y)
            for (int x = 0; x < size.width; ++x) {
                const float expected = 0.75f * a.at<cv::Vec3f>(y, x)[0] + 0.25f * b.at<cv::Vec3f>(y, x)[0];
                QVERIFY(std::abs(quarter.at<cv::Vec3f>(y, x)[0] - expected) < 1e-6f);
            }

        for (DrawingMode mode : {DrawingMode::Scan, DrawingMode::Cel}) {
            TrainingSettings s = *presetSettings("aligned");
            s.mode = mode;
            s.network.shape.width = 0.125;
            s.network.residualFromFirst = mode == DrawingMode::Scan; // as the trainer sets it
            NetworkInterpolator rejected(InbetweenNet(s.network), torch::kCPU, Precision::Float32, TilingSettings{},
                                         InferenceOptions::from(s, false));
            MotionInterpolator motion(mode, s.motion);
            const std::vector<cv::Mat> expected = motion.inbetweens(a, b, 4), got = rejected.inbetweens(a, b, 4);
            QCOMPARE(got.size(), size_t(3));
            for (size_t k = 0; k < 3; ++k)
                QCOMPARE(cv::norm(expected[k], got[k], cv::NORM_INF), 0.0);
        }
    }

    // Calibration on the cut's own drawings. A ring outline moving 10 px per
    // drawing: the real middle is where flow puts it, so a moving candidate
    // wins over holding. A cut whose middle drawings repeat the drawing
    // before them (timed like a game sprite): holding is exact and must win.
    void calibrationPicksMotionOrHold()
    {
        auto ring = [](double cx) { return ringDrawing(cx); };
        const std::vector<cv::Mat> moving{ring(30), ring(40), ring(50), ring(60), ring(70)};
        QVERIFY(calibrateMotion(moving, DrawingMode::Scan).flow != MotionFlow::Hold);
        const std::vector<cv::Mat> held{ring(30), ring(30), ring(50), ring(50), ring(70)};
        QCOMPARE(int(calibrateMotion(held, DrawingMode::Scan).flow), int(MotionFlow::Hold));
        // Nothing to learn from (all drawings alike, or only two): the
        // default, for line art the fused flows moved whole, for cels the
        // flow on a 0.5 % blur blended ¾ with the cross-fade.
        for (const std::vector<cv::Mat> &uncalibrated : {std::vector<cv::Mat>{ring(30), ring(30), ring(30)},
                                                         std::vector<cv::Mat>{ring(30), ring(50)}}) {
            const MotionSettings line = calibrateMotion(uncalibrated, DrawingMode::Scan);
            QCOMPARE(int(line.flow), int(MotionFlow::Fused));
            QCOMPARE(line.warpShare, 1.0);
            const MotionSettings d = calibrateMotion(uncalibrated, DrawingMode::Cel);
            QCOMPARE(int(d.flow), int(MotionFlow::Blur));
            QCOMPARE(d.blur, 0.005);
            QCOMPARE(d.warpShare, 0.75);
        }
    }

    // Two vertical lines 200 px apart, the left moving 6 px right and the
    // right 6 px left; two candidate flows, one uniformly +6 px and one
    // uniformly −6 px. At the left line the first carries its edges onto
    // the moved line (score 0) and the second 12 px off (score 12): weights
    // 1 and e^−12, so the fused flow there is +6 to within 12·e^−12 ≈ 7e−5,
    // plus what the fallback's weight, alone from about 7 px (3.5σ, σ = 2 px)
    // off the line, leaks in through the smoothing: a one-sided Gaussian
    // tail of 2.3e−4 from each side, × 12 px, about 0.006. At the right line
    // the reverse. Halfway between, 50σ from any edge, the fallback alone.
    void fusedFlowTakesWhatLandsOnTheLines()
    {
        const int size = 400;
        auto drawing = [&](int leftX, int rightX) {
            cv::Mat m(size, size, CV_32FC3, cv::Scalar::all(1.0));
            cv::rectangle(m, cv::Rect(leftX, 50, 2, 300), cv::Scalar::all(0.0), cv::FILLED);
            cv::rectangle(m, cv::Rect(rightX, 50, 2, 300), cv::Scalar::all(0.0), cv::FILLED);
            return m;
        };
        const cv::Mat from = drawing(100, 300), to = drawing(106, 294);
        const std::vector<cv::Mat> candidates{cv::Mat(size, size, CV_32FC2, cv::Scalar(6.0f, 0.0f)),
                                              cv::Mat(size, size, CV_32FC2, cv::Scalar(-6.0f, 0.0f))};
        for (size_t fallback : {size_t(0), size_t(1)}) {
            const cv::Mat fused = fuseLineFlows(candidates, from, to, fallback);
            QCOMPARE(fused.type(), CV_32FC2);
            for (int y : {60, 200, 340}) {
                for (int x : {100, 101}) {
                    QVERIFY(std::abs(fused.at<cv::Vec2f>(y, x)[0] - 6.0f) < 0.02f);
                    QVERIFY(std::abs(fused.at<cv::Vec2f>(y, x + 200)[0] + 6.0f) < 0.02f);
                    QVERIFY(std::abs(fused.at<cv::Vec2f>(y, x)[1]) < 1e-6f);
                }
                const float far = fused.at<cv::Vec2f>(y, 200)[0];
                QCOMPARE(far, fallback == 0 ? 6.0f : -6.0f);
            }
        }
        // Nothing to score by (a blank drawing): the fallback as it is.
        const cv::Mat blank(size, size, CV_32FC3, cv::Scalar::all(1.0));
        const cv::Mat same = fuseLineFlows(candidates, blank, to, 1);
        QCOMPARE(cv::norm(same, candidates[1], cv::NORM_INF), 0.0);
    }

    // Candidates that disagree by less: a 2 px line moving 6 px right, one
    // candidate +6 px (its edges land on the moved line, score 0) and one
    // +4 px (columns 104 and 105, 2 and 1 px from the line: score 1.5).
    // Averaged by their weights 1 and e^−1.5 = 0.223 the flow on the line
    // would be about (6 + 4 · 0.223) / 1.223 = 5.64 px, a line carried between
    // where the two put it. With the weights raised to the 8th power the
    // second's share is at most e^−12 ≈ 6·10⁻⁶ (leaks through the
    // smoothing from off the line only add to the fallback's weight, which
    // either is, and are at most 2·10⁻⁴ before the power): the flow on the
    // line is within 10⁻³ px of +6.
    void fusedFlowLetsTheBetterCandidateTakeTheLine()
    {
        const int size = 200;
        auto drawing = [&](int x) {
            cv::Mat m(size, size, CV_32FC3, cv::Scalar::all(1.0));
            cv::rectangle(m, cv::Rect(x, 40, 2, 120), cv::Scalar::all(0.0), cv::FILLED);
            return m;
        };
        const cv::Mat from = drawing(100), to = drawing(106);
        const std::vector<cv::Mat> candidates{cv::Mat(size, size, CV_32FC2, cv::Scalar(6.0f, 0.0f)),
                                              cv::Mat(size, size, CV_32FC2, cv::Scalar(4.0f, 0.0f))};
        for (size_t fallback : {size_t(0), size_t(1)}) {
            const cv::Mat fused = fuseLineFlows(candidates, from, to, fallback);
            for (int y : {60, 100, 140})
                for (int x : {100, 101})
                    QVERIFY2(std::abs(fused.at<cv::Vec2f>(y, x)[0] - 6.0f) < 1e-3f,
                             qPrintable(QString::number(fused.at<cv::Vec2f>(y, x)[0], 'f', 5)));
        }
    }

    // arcDisplacement against values worked out by hand, each pixel of a
    // drawing at 0 moving to 8 px right at 1, from −12 (before) and on to
    // 12 (after): a move that slows down. The uniform Catmull-Rom curve
    // through −12, 0, 8, 12 is p(t) = ½[20t − 4t² + 0t³]: 4.5 at ½ (the
    // straight line: 4) and 2.375 at ¼. At constant speed (before −8,
    // after 16) it is the straight line. A neighbour 40 px before and none
    // after would throw the 1/2 frame 2.5 px; the limit, a quarter of the
    // pair's own move, keeps it to 1 px of the line (2 + 1 for a 4 px move).
    void arcsFollowTheCurveThroughTheDrawingsAround()
    {
        const cv::Size size(24, 8);
        auto field = [&](float dx) { return cv::Mat(size, CV_32FC2, cv::Scalar(dx, 0)); };
        auto at = [](const cv::Mat &d, int x) { return d.at<cv::Vec2f>(4, x); };
        auto near = [](cv::Vec2f v, float x) { return std::abs(v[0] - x) < 1e-5f && std::abs(v[1]) < 1e-5f; };
        // toBefore is the flow to the drawing before (−(p_a − p_before)),
        // afterFromOther the second drawing's flow to the one after.
        QVERIFY(near(at(arcDisplacement(field(8), field(-12), field(4), 0.5), 3), 4.5f));
        QVERIFY(near(at(arcDisplacement(field(8), field(-12), field(4), 0.25), 3), 2.375f));
        QVERIFY(near(at(arcDisplacement(field(8), field(-8), field(8), 0.5), 3), 4.0f));
        QVERIFY(near(at(arcDisplacement(field(8), field(-8), field(8), 0.25), 3), 2.0f));
        QVERIFY(near(at(arcDisplacement(field(4), field(-40), field(0), 0.5), 3), 3.0f));
        // The flow after is read where the pixel lands on the second
        // drawing: x + 8. Pixels 0–3 land on 8–11, where the drawing after
        // is 4 px on (the case above); pixels from 12 on land beyond 20,
        // where it is held (0): (12 − 0)/16 = 0.75 past the line.
        cv::Mat after = field(4);
        after.colRange(16, size.width).setTo(cv::Scalar(0, 0));
        const cv::Mat d = arcDisplacement(field(8), field(-12), after, 0.5);
        QVERIFY(near(at(d, 2), 4.5f));
        QVERIFY(near(at(d, 14), 4.75f));
    }

    // Calibration keeps arcs for a disc that slows down along a parabola
    // (x = 40 + 24k − 2k²: the curve through a triplet's neighbours passes
    // the real middle drawing, the straight line misses it by 2 px) and
    // there generates the middle nearer the real one; it moves straight
    // where the disc starts with a jump and then moves evenly, so the
    // drawings around mislead the curve. (A thin ring moved as far is
    // beyond DIS's reach to the drawings around, and a wrong flow there
    // gives no verdict either way.)
    void calibrationKeepsArcsUnlessStraightIsBetter()
    {
        auto discsAt = [](std::vector<double> xs) {
            std::vector<cv::Mat> cut;
            for (double x : xs) {
                cv::Mat m(96, 192, CV_32FC3, cv::Scalar::all(1.0));
                cv::circle(m, cv::Point(int(x), 48), 20, cv::Scalar(0.9, 0.3, 0.2), cv::FILLED, cv::LINE_AA);
                cv::circle(m, cv::Point(int(x), 48), 20, cv::Scalar::all(0.0), 2, cv::LINE_AA);
                cut.push_back(m);
            }
            return cut;
        };
        const std::vector<cv::Mat> easing = discsAt({40, 62, 80, 94, 104, 110, 112});
        const std::vector<cv::Mat> jumping = discsAt({40, 70, 80, 88, 96, 104, 105});
        for (DrawingMode mode : {DrawingMode::Scan, DrawingMode::Cel}) {
            const MotionSettings picked = calibrateMotion(easing, mode);
            QVERIFY(picked.flow != MotionFlow::Hold);
            QVERIFY(picked.arcs);
            MotionSettings straight = picked;
            straight.arcs = false;
            MotionAligner alongArcs(mode, picked), alongLines(mode, straight);
            const DrawingsAround around = drawingsAround(easing, 2, 4);
            QVERIFY(around.complete());
            const cv::Mat arcs = alongArcs.inbetweensAt(easing[2], easing[4], {0.5}, around).front();
            const cv::Mat lines = alongLines.inbetweensAt(easing[2], easing[4], {0.5}, around).front();
            const double arcError = cv::norm(arcs, easing[3], cv::NORM_L1), lineError = cv::norm(lines, easing[3], cv::NORM_L1);
            qInfo("absolute error of the middle drawing: along arcs %.1f, straight %.1f", arcError, lineError);
            QVERIFY(arcError < 0.75 * lineError);

            QVERIFY(!calibrateMotion(jumping, mode).arcs);
        }
    }

    // Pairs reach the interpolator with the drawings around them: in a
    // sequence, the drawing before and after each consecutive pair (none at
    // the cut's ends, none that holds the drawing beside it); a pair a
    // sheet asks for out of order, none; in an evaluation, the cut's
    // drawings around the pair, never a held-out frame.
    void pairsComeWithTheDrawingsAround()
    {
        QTemporaryDir dir;
        Cut cut;
        cut.folder = dir.filePath(QStringLiteral("cut")).toStdString();
        for (float id : {1.f, 2.f, 3.f, 4.f, 4.f}) {
            cut.drawings.push_back(tagged(id));
            cut.files.push_back(cut.folder / ("d" + std::to_string(cut.files.size() + 1) + ".png"));
        }
        AroundRecorder recorder;
        GenerationRequest request;
        request.factor = 2;
        request.outputFolder = dir.filePath(QStringLiteral("out")).toStdString();
        QVERIFY(generateSequence(cut, recorder, request, nullptr, {}).ok());
        using Call = std::array<float, 4>;
        QCOMPARE(recorder.calls, (std::vector<Call>{{1, 2, -1, 3}, {2, 3, 1, 4}, {3, 4, 2, -1}}));

        recorder.calls.clear();
        QVERIFY(inbetweensOfDrawings(cut, recorder, 0, 2, 2).ok());
        QVERIFY(inbetweensOfDrawings(cut, recorder, 2, 0, 2).ok());
        QCOMPARE(recorder.calls, (std::vector<Call>{{1, 3, -1, -1}, {3, 1, -1, -1}}));

        // Frames 1–7 of a sequence, every second one held out: the cut is
        // 1, 3, 5, 7 and the pair 3 → 5 has 1 and 7 around it.
        std::vector<cv::Mat> frames;
        for (int i = 1; i <= 7; ++i)
            frames.push_back(tagged(float(i)));
        recorder.calls.clear();
        QVERIFY(evaluateMethods(frames, holdOutSplit(7, 2), {&recorder}).ok());
        QCOMPARE(recorder.calls, (std::vector<Call>{{1, 3, -1, 5}, {3, 5, 1, 7}, {5, 7, 3, -1}}));
    }

    // runSideBySide: every task exactly once, on two threads; a task's
    // exception reaches the caller once both threads have stopped.
    void sideBySideRunsEachTaskOnce()
    {
        std::vector<std::atomic<int>> runs(100);
        runSideBySide(runs.size(), 2, [&](size_t i) { ++runs[i]; });
        for (const std::atomic<int> &r : runs)
            QCOMPARE(r.load(), 1);
        std::vector<int> order;
        runSideBySide(4, 1, [&](size_t i) { order.push_back(int(i)); });
        QCOMPARE(order, (std::vector<int>{0, 1, 2, 3}));
        bool thrown = false;
        try {
            runSideBySide(10, 2, [](size_t i) {
                if (i == 3)
                    throw std::runtime_error("task 3");
            });
        } catch (const std::runtime_error &e) {
            thrown = std::string(e.what()) == "task 3";
        }
        QVERIFY(thrown);
        // From inside a task the budget is spent: nested work runs in order
        // on the task's own thread.
        setSideBySideThreads(2);
        std::atomic<int> nestedOnOtherThreads{0}, nestedBudget{0};
        runSideBySide(2, sideBySideThreads(), [&](size_t) {
            nestedBudget += sideBySideThreads();
            const std::thread::id self = std::this_thread::get_id();
            runSideBySide(4, 2, [&](size_t) { nestedOnOtherThreads += std::this_thread::get_id() != self; });
        });
        test::useTestThreads();
        QCOMPARE(nestedBudget.load(), 2);
        QCOMPARE(nestedOnOtherThreads.load(), 0);
    }

    // The two directions' flows and calibration's candidates run side by
    // side (runSideBySide); what they make must not depend on how many
    // threads they get: the same frames, bit for bit, and the same pick.
    void motionIsTheSameOnOneOrTwoThreads()
    {
        auto figure = [](int cx) {
            cv::Mat m(120, 160, CV_32FC3, cv::Scalar::all(1.0));
            cv::circle(m, cv::Point(cx, 60), 24, cv::Scalar(0.8, 0.3, 0.2), cv::FILLED, cv::LINE_AA);
            cv::circle(m, cv::Point(cx, 60), 24, cv::Scalar::all(0.0), 2, cv::LINE_AA);
            cv::line(m, cv::Point(cx, 84), cv::Point(cx + 20, 110), cv::Scalar::all(0.0), 2, cv::LINE_AA);
            return m;
        };
        const std::vector<cv::Mat> cut{figure(40), figure(52), figure(66), figure(82), figure(100)};
        for (DrawingMode mode : {DrawingMode::Scan, DrawingMode::Cel}) {
            std::vector<cv::Mat> frames[2];
            MotionSettings picked[2];
            for (int threads : {1, 2}) {
                setSideBySideThreads(threads); // OpenCV itself stays at one (SideBySide.h)
                picked[threads - 1] = calibrateMotion(cut, mode);
                MotionAligner aligner(mode, picked[threads - 1]);
                frames[threads - 1] = aligner.inbetweensAt(cut[1], cut[2], {0.25, 0.5, 0.75});
                MotionSettings alongArcs = picked[threads - 1];
                alongArcs.arcs = true;
                for (const cv::Mat &frame : MotionAligner(mode, alongArcs).inbetweensAt(cut[1], cut[2], {0.25, 0.75}, drawingsAround(cut, 1, 2)))
                    frames[threads - 1].push_back(frame);
                const AlignedPair pair = aligner.alignTowardMiddle(cut[2], cut[3]);
                frames[threads - 1].push_back(pair.first);
                frames[threads - 1].push_back(pair.second);
            }
            test::useTestThreads();
            QCOMPARE(int(picked[1].flow), int(picked[0].flow));
            QCOMPARE(picked[1].blur, picked[0].blur);
            QCOMPARE(picked[1].warpShare, picked[0].warpShare);
            QCOMPARE(picked[1].arcs, picked[0].arcs);
            QCOMPARE(frames[1].size(), size_t(7));
            for (size_t k = 0; k < frames[0].size(); ++k) {
                QCOMPARE(frames[0][k].size(), cut[1].size());
                QCOMPARE(cv::norm(frames[0][k], frames[1][k], cv::NORM_INF), 0.0);
            }
        }
    }

    // Pairs taken in order reuse what the pair before made: along arcs its
    // flows second → after and second → first, and always the drawings'
    // flow inputs (blurs, distance field, line edges). The frames must be
    // those of an aligner that made everything afresh, and a drawing
    // changed in place must not be taken for the one it was.
    void flowsAndInputsOfThePairBeforeAreReusedRightly()
    {
        auto figure = [](int cx, int cy) {
            cv::Mat m(120, 160, CV_32FC3, cv::Scalar::all(1.0));
            cv::circle(m, cv::Point(cx, cy), 20, cv::Scalar::all(0.0), 2, cv::LINE_AA);
            cv::line(m, cv::Point(cx, cy + 20), cv::Point(cx + 16, cy + 50), cv::Scalar::all(0.0), 2, cv::LINE_AA);
            return m;
        };
        std::vector<cv::Mat> cut{figure(40, 40), figure(52, 44), figure(66, 50), figure(82, 52), figure(100, 50), figure(116, 46)};
        for (DrawingMode mode : {DrawingMode::Scan, DrawingMode::Cel}) {
            for (MotionFlow flow : {MotionFlow::Blur, MotionFlow::DistanceField, MotionFlow::Fused}) {
                for (bool arcs : {true, false}) {
                    MotionSettings motion{flow, 0.01};
                    motion.arcs = arcs;
                    MotionAligner inOrder(mode, motion);
                    for (int first : {1, 2}) {
                        const std::vector<cv::Mat> reused = inOrder.inbetweensAt(cut[size_t(first)], cut[size_t(first + 1)], {0.25, 0.5, 0.75},
                                                                                 drawingsAround(cut, first, first + 1));
                        const std::vector<cv::Mat> afresh = MotionAligner(mode, motion).inbetweensAt(
                            cut[size_t(first)], cut[size_t(first + 1)], {0.25, 0.5, 0.75}, drawingsAround(cut, first, first + 1));
                        QCOMPARE(reused.size(), size_t(3));
                        for (size_t k = 0; k < reused.size(); ++k)
                            QCOMPARE(cv::norm(reused[k], afresh[k], cv::NORM_INF), 0.0);
                    }
                    // The third drawing redrawn in place, at the same address:
                    // the next pair must see the new one.
                    figure(70, 62).copyTo(cut[3]);
                    const std::vector<cv::Mat> redrawn = inOrder.inbetweensAt(cut[3], cut[4], {0.5}, drawingsAround(cut, 3, 4));
                    const std::vector<cv::Mat> afresh = MotionAligner(mode, motion).inbetweensAt(cut[3], cut[4], {0.5}, drawingsAround(cut, 3, 4));
                    QCOMPARE(cv::norm(redrawn.front(), afresh.front(), cv::NORM_INF), 0.0);
                    // And the same aligner's flow() between drawings of the
                    // pairs before is the flow measured afresh.
                    QCOMPARE(cv::norm(inOrder.flow(cut[3], cut[2]), MotionAligner(mode, motion).flow(cut[3], cut[2]), cv::NORM_INF), 0.0);
                    figure(82, 52).copyTo(cut[3]);
                }
            }
        }
    }

    // Aligners sharing a FlowMemo (calibration's candidates) take each
    // flow from it when it has it: the fused flow's three are then the
    // single flows, and every flow is the one measured afresh, kind by
    // kind. keepOnly lets the other kinds go.
    void alignersSharingAMemoMeasureEachFlowOnce()
    {
        auto figure = [](int cx) {
            cv::Mat m(120, 160, CV_32FC3, cv::Scalar::all(1.0));
            cv::circle(m, cv::Point(cx, 50), 20, cv::Scalar::all(0.0), 2, cv::LINE_AA);
            cv::line(m, cv::Point(cx, 70), cv::Point(cx + 16, 100), cv::Scalar::all(0.0), 2, cv::LINE_AA);
            return m;
        };
        const cv::Mat a = figure(60), b = figure(74);
        const std::vector<MotionSettings> kinds{{MotionFlow::Fused, 0},         {MotionFlow::Blur, 0.01}, {MotionFlow::Blur, 0.02},
                                                {MotionFlow::DistanceField, 0}, {MotionFlow::Blur, 0.03}, {MotionFlow::Fused, 0}};
        const auto memo = std::make_shared<FlowMemo>();
        for (const MotionSettings &motion : kinds) {
            const cv::Mat shared = MotionAligner(DrawingMode::Scan, motion, memo).flow(a, b);
            const cv::Mat afresh = MotionAligner(DrawingMode::Scan, motion).flow(a, b);
            QCOMPARE(cv::norm(shared, afresh, cv::NORM_INF), 0.0);
        }
        const FlowMemo::Key blurred{drawingKey(a), drawingKey(b), {MotionFlow::Blur, 0.01}};
        const FlowMemo::Key fused{drawingKey(a), drawingKey(b), {MotionFlow::Fused, 0}};
        QVERIFY(!memo->find(blurred).empty());
        QVERIFY(!memo->find(fused).empty());
        QVERIFY(memo->find({drawingKey(b), drawingKey(a), {MotionFlow::Fused, 0}}).empty()); // never measured

        // What the memo holds is what an aligner with it returns: a flow
        // kept by hand (3 px to the right everywhere) comes back as it is.
        const auto planted = std::make_shared<FlowMemo>();
        const cv::Mat right(a.size(), CV_32FC2, cv::Scalar(3.0, 0.0));
        planted->keep(blurred, right);
        QCOMPARE(cv::norm(MotionAligner(DrawingMode::Scan, {MotionFlow::Blur, 0.01}, planted).flow(a, b), right, cv::NORM_INF), 0.0);
        QVERIFY(cv::norm(MotionAligner(DrawingMode::Scan, {MotionFlow::Blur, 0.02}, planted).flow(a, b), right, cv::NORM_INF) > 0.5);

        memo->keepOnly(FlowMemo::kindOf({MotionFlow::Fused, 0}));
        QVERIFY(memo->find(blurred).empty());
        QVERIFY(!memo->find(fused).empty());
        MotionAligner(DrawingMode::Scan, {MotionFlow::Blur, 0.01}, memo).flow(a, b);
        QVERIFY(memo->find(blurred).empty()); // measured, not kept
    }

    // A cut larger than kCalibrationShorterSide is calibrated on smaller
    // copies; the picks must still follow the cut: the same ring, eight
    // times as large (768 × 1024), moving and held.
    void calibrationOfLargeDrawingsFollowsTheCut()
    {
        QVERIFY(768 > kCalibrationShorterSide);
        auto ring = [](double cx) { return ringDrawing(cx, 8); };
        const std::vector<cv::Mat> moving{ring(240), ring(320), ring(400), ring(480), ring(560)};
        QVERIFY(calibrateMotion(moving, DrawingMode::Scan).flow != MotionFlow::Hold);
        QVERIFY(calibrateMotion(moving, DrawingMode::Cel).flow != MotionFlow::Hold);
        const std::vector<cv::Mat> held{ring(240), ring(240), ring(360), ring(360), ring(480)};
        QCOMPARE(int(calibrateMotion(held, DrawingMode::Scan).flow), int(MotionFlow::Hold));
        QCOMPARE(int(calibrateMotion(held, DrawingMode::Cel).flow), int(MotionFlow::Hold));
    }

    // A cel pair aligned with warp share ½ is, pixel for pixel, half the
    // warped drawing and half the drawing itself: the pair's mean is then
    // the mean of the optical-flow inbetween and the cross-fade.
    void celWarpShareBlendsWithTheDrawing()
    {
        auto disc = [](int cx, cv::Scalar colour) {
            cv::Mat m(64, 96, CV_32FC3, cv::Scalar::all(1.0));
            cv::circle(m, cv::Point(cx, 32), 12, colour, cv::FILLED, cv::LINE_AA);
            return m;
        };
        const cv::Mat a = disc(36, cv::Scalar(0.9, 0.2, 0.1)), b = disc(52, cv::Scalar(0.9, 0.2, 0.1));
        MotionSettings whole{MotionFlow::Blur, 0.005, 1.0}, half{MotionFlow::Blur, 0.005, 0.5};
        MotionAligner moved(DrawingMode::Cel, whole), blended(DrawingMode::Cel, half);
        const AlignedPair w = moved.alignTowardMiddle(a, b), h = blended.alignTowardMiddle(a, b);
        for (const auto &[y, x] : {std::pair{32, 36}, std::pair{32, 44}, std::pair{32, 52}, std::pair{10, 10}}) {
            for (int c = 0; c < 3; ++c) {
                QVERIFY(std::abs(h.first.at<cv::Vec3f>(y, x)[c] - (0.5f * w.first.at<cv::Vec3f>(y, x)[c] + 0.5f * a.at<cv::Vec3f>(y, x)[c])) < 1e-5f);
                QVERIFY(std::abs(h.second.at<cv::Vec3f>(y, x)[c] - (0.5f * w.second.at<cv::Vec3f>(y, x)[c] + 0.5f * b.at<cv::Vec3f>(y, x)[c])) < 1e-5f);
            }
        }
        // Just inside the moved disc, paper in a: the blend is halfway to paper.
        QVERIFY(std::abs(h.first.at<cv::Vec3f>(32, 53)[1] - 0.5f * (w.first.at<cv::Vec3f>(32, 53)[1] + 1.0f)) < 1e-5f);
        QVERIFY(w.first.at<cv::Vec3f>(32, 53)[1] < 0.4f);
        QCOMPARE(a.at<cv::Vec3f>(32, 53)[1], 1.0f);
    }

    // A cel part that moves further than its own radius: moved forward,
    // each pixel by its own flow, the two cels meet where the real middle
    // drawing has the disc; the backward warp (which samples the flow at
    // the destination, where the first cel is still paper) tears it.
    void celsMoveForwardWithTheirOwnFlow()
    {
        auto disc = [](int cx) {
            cv::Mat m(96, 160, CV_32FC3, cv::Scalar::all(1.0));
            cv::circle(m, cv::Point(cx, 48), 14, cv::Scalar(0.9, 0.2, 0.1), cv::FILLED, cv::LINE_AA);
            return m;
        };
        const cv::Mat a = disc(58), middle = disc(70), b = disc(82);
        MotionAligner aligner(DrawingMode::Cel, MotionSettings{MotionFlow::Blur, 0.005, 1.0});
        const cv::Mat inbetween = aligner.inbetweensAt(a, b, {0.5}).front();
        const cv::Mat forward = aligner.flow(a, b), backward = aligner.flow(b, a);
        cv::Mat warped;
        cv::addWeighted(warpByFlow(a, forward, 0.5), 0.5, warpByFlow(b, backward, 0.5), 0.5, 0.0, warped);
        const double movedError = cv::norm(inbetween, middle, cv::NORM_L1) / double(middle.total());
        const double warpedError = cv::norm(warped, middle, cv::NORM_L1) / double(middle.total());
        qInfo("mean absolute error against the real middle: moved %.5f, backward-warped %.5f", movedError, warpedError);
        QVERIFY(movedError < 0.5 * warpedError);
        // The disc's centre and both edges are the disc's colour; where the
        // first cel's disc was and the middle's is not, paper.
        for (int x : {60, 70, 80})
            QVERIFY(std::abs(inbetween.at<cv::Vec3f>(48, x)[1] - 0.2f) < 0.05f);
        QVERIFY(inbetween.at<cv::Vec3f>(48, 50)[1] > 0.95f);
    }

    // Cel calibration: a disc that moves is inbetweened by the flow alone
    // (any share of the cross-fade leaves a ghost at both ends); a disc
    // that fades from red to blue in place is the cross-fade exactly.
    void celCalibrationPicksFlowOrCrossFade()
    {
        auto disc = [](int cx, double t) {
            cv::Mat m(96, 128, CV_32FC3, cv::Scalar::all(1.0));
            cv::circle(m, cv::Point(cx, 48), 16, cv::Scalar(1.0 - t, 0.1, t), cv::FILLED, cv::LINE_AA);
            return m;
        };
        const std::vector<cv::Mat> moving{disc(30, 0), disc(42, 0), disc(54, 0), disc(66, 0), disc(78, 0)};
        const MotionSettings m = calibrateMotion(moving, DrawingMode::Cel);
        QVERIFY(m.flow != MotionFlow::Hold);
        QCOMPARE(m.warpShare, 1.0);
        const std::vector<cv::Mat> fading{disc(64, 0), disc(64, 0.25), disc(64, 0.5), disc(64, 0.75), disc(64, 1.0)};
        // Whatever it picked must reproduce the fade: its pair's mean is the
        // real middle drawing (the cross-fade of 0 and 1 is the disc at 0.5).
        MotionAligner aligner(DrawingMode::Cel, calibrateMotion(fading, DrawingMode::Cel));
        const AlignedPair pair = aligner.alignTowardMiddle(fading[0], fading[4]);
        cv::Mat mean;
        cv::addWeighted(pair.first, 0.5, pair.second, 0.5, 0.0, mean);
        QVERIFY(cv::norm(mean, fading[2], cv::NORM_INF) < 0.02);
    }
};

QTEST_GUILESS_MAIN(TestGeneration)
#include "tst_generation.moc"
