// Hold-out evaluation: which frames are the cut and which are targets, the
// factor-4 chain, sequence styles, and `inbetween evaluate` end to end.
#include "TestSupport.h"
#include "evaluation/Baselines.h"
#include "evaluation/Evaluation.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace ib;

namespace {
std::vector<int> targetFrames(const HoldOutSplit &s)
{
    std::vector<int> v;
    for (const HoldOutTarget &t : s.targets)
        v.push_back(t.frame);
    return v;
}

cv::Mat constant(double v) { return cv::Mat(8, 8, CV_32FC3, cv::Scalar::all(v)); }

void writeText(const QString &path, const QByteArray &text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}
} // namespace

class TestEvaluation : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        test::useTestThreads();
        cv::setNumThreads(1);
    }

    // 8 frames (indices 0..7): cut = 1st, 3rd, 5th, 7th frame = 0, 2, 4, 6;
    // targets 1, 3, 5 between them; frame 7 follows the last cut drawing.
    // 9 frames: cut 0, 2, 4, 6, 8; targets 1, 3, 5, 7.
    void splitFactorTwo()
    {
        HoldOutSplit s = holdOutSplit(8, 2);
        QCOMPARE(s.cutFrames, (std::vector<int>{0, 2, 4, 6}));
        QCOMPARE(targetFrames(s), (std::vector<int>{1, 3, 5}));
        QCOMPARE(s.targets[1].before, 2);
        QCOMPARE(s.targets[1].after, 4);
        QCOMPARE(s.targets[1].fraction, 0.5);

        s = holdOutSplit(9, 2);
        QCOMPARE(s.cutFrames, (std::vector<int>{0, 2, 4, 6, 8}));
        QCOMPARE(targetFrames(s), (std::vector<int>{1, 3, 5, 7}));
        QCOMPARE(s.targets.back().before, 6);
        QCOMPARE(s.targets.back().after, 8);
    }

    // Factor 4, 9 frames: cut 0, 4, 8; targets 1, 2, 3 (1/4, 1/2, 3/4 between
    // 0 and 4) and 5, 6, 7. 8 frames: cut 0, 4; targets 1, 2, 3 only.
    void splitFactorFour()
    {
        HoldOutSplit s = holdOutSplit(9, 4);
        QCOMPARE(s.cutFrames, (std::vector<int>{0, 4, 8}));
        QCOMPARE(targetFrames(s), (std::vector<int>{1, 2, 3, 5, 6, 7}));
        QCOMPARE(s.targets[0].fraction, 0.25);
        QCOMPARE(s.targets[1].fraction, 0.5);
        QCOMPARE(s.targets[2].fraction, 0.75);
        QCOMPARE(s.targets[3].before, 4);
        QCOMPARE(s.targets[3].after, 8);

        s = holdOutSplit(8, 4);
        QCOMPARE(s.cutFrames, (std::vector<int>{0, 4}));
        QCOMPARE(targetFrames(s), (std::vector<int>{1, 2, 3}));
    }

    void splitTooShort()
    {
        QVERIFY(holdOutSplit(2, 2).targets.empty());
        QCOMPARE(holdOutSplit(3, 2).targets.size(), size_t(1));
        QVERIFY(holdOutSplit(4, 4).targets.empty());
        QVERIFY(holdOutSplit(9, 3).cutFrames.empty()); // only 2 and 4 exist
        const std::vector<cv::Mat> two{constant(0), constant(1)};
        RepeatInterpolator repeat;
        const auto r = evaluateMethods(two, holdOutSplit(2, 2), {&repeat});
        QVERIFY(!r.ok());
        QCOMPARE(r.status().code, StatusCode::BadInput);
    }

    // Factor 4 on flat frames 0, 0.25, 0.5, 0.75, 1 (cut: frames 0 and 4).
    // Cross-fade: half = (0 + 1)/2 = 0.5; 1/4 = CF(0, half) = 0.25; 3/4 =
    // CF(half, 1) = 0.75 — exact, PSNR at the cap. Had the quarters been made
    // from the two drawings they would be 0.5, PSNR 20·log10(1/0.25) = 12.04.
    // Repeat gives frame 0 (value 0) for all three: errors 0.25, 0.5, 0.75 →
    // PSNR 20·log10(4) = 12.0412, 20·log10(2) = 6.0206, 20·log10(4/3) = 2.4988;
    // mean 6.8535, mean at 1/2 6.0206, mean of 1/4 and 3/4 7.2700.
    void factorFourChainsThroughTheHalf()
    {
        const std::vector<cv::Mat> frames{constant(0), constant(0.25), constant(0.5), constant(0.75), constant(1)};
        CrossFadeInterpolator fade;
        RepeatInterpolator repeat;
        const auto r = evaluateMethods(frames, holdOutSplit(5, 4), {&fade, &repeat});
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(r->size(), size_t(2));
        const MethodEvaluation &f = (*r)[0];
        QCOMPARE(QString::fromStdString(f.method), QStringLiteral("cross-fade"));
        QCOMPARE(f.frames.size(), size_t(3));
        for (const FrameEvaluation &e : f.frames)
            QVERIFY2(e.scores.psnr > 99.0, qPrintable(QStringLiteral("frame %1: %2 dB").arg(e.target.frame).arg(e.scores.psnr)));
        const MethodEvaluation &rep = (*r)[1];
        QCOMPARE(rep.frames[0].target.frame, 1);
        QVERIFY(std::abs(rep.frames[0].scores.psnr - 12.0412) < 1e-3);
        QVERIFY(std::abs(rep.frames[1].scores.psnr - 6.0206) < 1e-3);
        QVERIFY(std::abs(rep.frames[2].scores.psnr - 2.4988) < 1e-3);
        QVERIFY(std::abs(rep.mean.psnr - 6.8535) < 1e-3);
        QVERIFY(std::abs(rep.meanHalf.psnr - 6.0206) < 1e-3);
        QVERIFY(std::abs(rep.meanQuarters.psnr - 7.2700) < 1e-3);
    }

    // A hold (identical cut drawings) is repeated, never interpolated: even
    // a method that returns black gives the held drawing there.
    void holdsAreRepeated()
    {
        struct Black : Interpolator {
            cv::Mat interpolate(const cv::Mat &a, const cv::Mat &) override { return cv::Mat(a.size(), CV_32FC3, cv::Scalar::all(0)); }
            std::string name() const override { return "black"; }
        } black;
        const std::vector<cv::Mat> frames{constant(0.5), constant(0.5), constant(0.5), constant(0.9), constant(0.0)};
        const auto r = evaluateMethods(frames, holdOutSplit(5, 2), {&black});
        QVERIFY(r.ok());
        QVERIFY((*r)[0].frames[0].scores.psnr > 99.0); // frames 0 and 2 are a hold
        // Frames 2 → 4 are not: black against 0.9 → 20·log10(1/0.9) = 0.915 dB.
        QVERIFY(std::abs((*r)[0].frames[1].scores.psnr - 0.9151) < 1e-3);
    }

    void sequenceStyle()
    {
        QTemporaryDir dir;
        const QString line = dir.filePath(QStringLiteral("line")), sprite = dir.filePath(QStringLiteral("sprite"));
        const QString plain = dir.filePath(QStringLiteral("plain")), broken = dir.filePath(QStringLiteral("broken"));
        for (const QString &d : {line, sprite, plain, broken})
            test::writeCut(d.toStdString(), test::movingDisc({96, 64}, 3, 2, 4));
        writeText(line + QStringLiteral("/info.json"), "{\"style\": \"lineart (genuine)\"}");
        writeText(sprite + QStringLiteral("/info.json"), "{\"style\": \"sprite (pixel art, outlined)\"}");
        writeText(broken + QStringLiteral("/info.json"), "{not json");

        auto info = [](const QString &d, std::string *warning = nullptr) {
            const auto cut = loadCut(d.toStdString());
            return readSequenceInfo(d.toStdString(), *cut, warning);
        };
        SequenceInfo i = info(line);
        QVERIFY(i.lineArt && i.fromInfoFile);
        QCOMPARE(QString::fromStdString(i.name), QStringLiteral("line"));
        i = info(sprite);
        QVERIFY(!i.lineArt && i.fromInfoFile);
        // No info.json: a black disc on white is a line drawing (scan mode).
        i = info(plain);
        QVERIFY(i.lineArt && !i.fromInfoFile);
        std::string warning;
        i = info(broken, &warning);
        QVERIFY(!i.fromInfoFile && i.lineArt);
        QVERIFY(!warning.empty());

        // A painted (mid-grey) sequence without info.json is colour.
        const QString painted = dir.filePath(QStringLiteral("painted"));
        test::writeCut(painted.toStdString(), {cv::Mat(32, 32, CV_32FC3, cv::Scalar(0.8, 0.3, 0.2)),
                                              cv::Mat(32, 32, CV_32FC3, cv::Scalar(0.7, 0.3, 0.2)),
                                              cv::Mat(32, 32, CV_32FC3, cv::Scalar(0.6, 0.3, 0.2))});
        QVERIFY(!info(painted).lineArt);
    }

    void cliUsageErrors()
    {
        QCOMPARE(test::runCli({QStringLiteral("evaluate")}).exitCode, 2);
        QTemporaryDir dir;
        test::writeCut(dir.path().toStdString(), test::movingDisc({48, 32}, 5, 2, 4));
        QCOMPARE(test::runCli({QStringLiteral("evaluate"), dir.path(), QStringLiteral("--factor"), QStringLiteral("3")}).exitCode, 2);
        QCOMPARE(test::runCli({QStringLiteral("evaluate"), dir.path(), QStringLiteral("--minutes"), QStringLiteral("0")}).exitCode, 2);
        const auto badSeed = test::runCli({QStringLiteral("evaluate"), dir.path(), QStringLiteral("--seed"), QStringLiteral("1e3")});
        QCOMPARE(badSeed.exitCode, 2);
        QVERIFY2(badSeed.err.contains(QStringLiteral("--seed")) && badSeed.err.contains(QStringLiteral("\"1e3\"")), qPrintable(badSeed.err));
        // Factor 4 on 5 frames: a cut of 2 drawings cannot be trained.
        const auto r = test::runCli({QStringLiteral("evaluate"), dir.path(), QStringLiteral("--factor"), QStringLiteral("4")});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("--baselines-only")), qPrintable(r.err));
    }

    // Baselines only, on 5 frames of 32×32 with one black pixel at row 10,
    // column 4 + 4i in frame i (0-based): cut = frames 1, 3, 5 (indices 0, 2,
    // 4), targets 2 and 4. For the target at index 3 (column 16):
    //   repeat predicts index 2 (column 12): distance 4 both ways, d = √2048 =
    //     45.2548 → CD = 4 / (1024 · 45.2548) = 8.6316e-5 → 8.6316 (×10⁵);
    //     two pixels wrong by 1 on 3 channels: MSE = 6 / 3072 → 10·log10(512) = 27.0927 dB.
    //   cross-fade: grey 0.5 at columns 12 and 20, both "line" at 0.99:
    //     Σ G·D_P = 4, Σ P·D_G = 4 + 4 → CD = 12 / (2 · 1024 · 45.2548) = 12.947;
    //     errors 0.5, 0.5 and 1 on 3 channels: SSE = 4.5 → 10·log10(3072 / 4.5) = 28.3418 dB.
    void cliBaselinesJson()
    {
        QTemporaryDir dir;
        const QString seq = dir.filePath(QStringLiteral("シーケンス"));
        std::vector<cv::Mat> frames;
        for (int i = 0; i < 5; ++i) {
            cv::Mat m(32, 32, CV_32FC3, cv::Scalar::all(1.0));
            m.at<cv::Vec3f>(10, 4 + 4 * i) = cv::Vec3f(0, 0, 0);
            frames.push_back(m);
        }
        test::writeCut(seq.toStdString(), frames);
        const QString json = dir.filePath(QStringLiteral("report.json"));
        const auto r = test::runCli({QStringLiteral("evaluate"), seq, QStringLiteral("--baselines-only"), QStringLiteral("--json"), json,
                                     QStringLiteral("--progress"), QStringLiteral("none")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral("optical-flow")), qPrintable(r.out));
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(root.value(QStringLiteral("cut_frames")).toArray(), (QJsonArray{1, 3, 5}));
        QCOMPARE(root.value(QStringLiteral("training")).toObject().value(QStringLiteral("trained")).toBool(), false);
        const QJsonArray methods = root.value(QStringLiteral("methods")).toArray();
        QCOMPARE(methods.size(), 3);
        QStringList names;
        for (const QJsonValue &m : methods)
            names << m.toObject().value(QStringLiteral("name")).toString();
        QCOMPARE(names, (QStringList{QStringLiteral("repeat"), QStringLiteral("cross-fade"), QStringLiteral("optical-flow")}));

        const QJsonArray repeatFrames = methods[0].toObject().value(QStringLiteral("frames")).toArray();
        QCOMPARE(repeatFrames.size(), 2);
        const QJsonObject repeat4 = repeatFrames[1].toObject();
        QCOMPARE(repeat4.value(QStringLiteral("frame")).toInt(), 4);
        QCOMPARE(repeat4.value(QStringLiteral("before")).toInt(), 3);
        QCOMPARE(repeat4.value(QStringLiteral("after")).toInt(), 5);
        QVERIFY(std::abs(repeat4.value(QStringLiteral("cd")).toDouble() - 8.6316) < 1e-3);
        QVERIFY(std::abs(repeat4.value(QStringLiteral("psnr")).toDouble() - 27.0927) < 1e-3);
        const QJsonObject fade4 = methods[1].toObject().value(QStringLiteral("frames")).toArray()[1].toObject();
        QVERIFY(std::abs(fade4.value(QStringLiteral("cd")).toDouble() - 12.947) < 1e-2);
        QVERIFY(std::abs(fade4.value(QStringLiteral("psnr")).toDouble() - 28.3418) < 1e-3);
        // Every frame of this sequence is alike up to a shift: the mean is the same.
        QVERIFY(std::abs(methods[0].toObject().value(QStringLiteral("mean")).toObject().value(QStringLiteral("cd")).toDouble() - 8.6316) < 1e-3);
    }

    // The default's motion alone, scored without training: a disc moving
    // 4 px a frame, so the cut's drawings are 8 px apart and each held-out
    // frame has the disc halfway. Moved halfway along the flow it must land
    // closer to the real frame than repeating the drawing (4 px off) or the
    // cross-fade (two half-grey discs); it counts as the method under test,
    // never as the best baseline, and nothing is trained.
    void cliMotionOnly()
    {
        QTemporaryDir dir;
        test::writeCut(dir.path().toStdString(), test::movingDisc({64, 48}, 7, 4, 6));
        const QString json = dir.filePath(QStringLiteral("report.json"));
        QCOMPARE(test::runCli({QStringLiteral("evaluate"), dir.path(), QStringLiteral("--motion-only"), QStringLiteral("--baselines-only")}).exitCode, 2);
        const auto r = test::runCli({QStringLiteral("evaluate"), dir.path(), QStringLiteral("--motion-only"), QStringLiteral("--json"), json,
                                     QStringLiteral("--progress"), QStringLiteral("none")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral("Motion alone:")), qPrintable(r.out));
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(root.value(QStringLiteral("training")).toObject().value(QStringLiteral("trained")).toBool(), false);
        QVERIFY(!root.value(QStringLiteral("motion")).toObject().value(QStringLiteral("description")).toString().isEmpty());
        const QJsonArray methods = root.value(QStringLiteral("methods")).toArray();
        QCOMPARE(methods.size(), 4);
        auto meanCd = [&](int i) { return methods[i].toObject().value(QStringLiteral("mean")).toObject().value(QStringLiteral("cd")).toDouble(); };
        QCOMPARE(methods[0].toObject().value(QStringLiteral("name")).toString(), QStringLiteral("motion"));
        QVERIFY(methods[0].toObject().value(QStringLiteral("is_model")).toBool());
        QCOMPARE(methods[1].toObject().value(QStringLiteral("name")).toString(), QStringLiteral("repeat"));
        QCOMPARE(methods[2].toObject().value(QStringLiteral("name")).toString(), QStringLiteral("cross-fade"));
        QVERIFY2(meanCd(0) < meanCd(1) && meanCd(0) < meanCd(2),
                 qPrintable(QStringLiteral("motion %1, repeat %2, cross-fade %3").arg(meanCd(0)).arg(meanCd(1)).arg(meanCd(2))));
        QVERIFY(root.value(QStringLiteral("best_baseline")).toString() != QLatin1String("motion"));
    }

    // The model path: train a few seconds on the cut, then score it too.
    void cliWithModel()
    {
        QTemporaryDir dir;
        test::writeCut(dir.path().toStdString(), test::movingDisc({48, 32}, 5, 2, 4));
        const QString json = dir.filePath(QStringLiteral("report.json"));
        // Random weights: the shipped line-art start would keep its model
        // untrained on a cut this short.
        const auto r = test::runCli({QStringLiteral("evaluate"), dir.path(), QStringLiteral("--minutes"), QStringLiteral("0.05"),
                                     QStringLiteral("--json"), json, QStringLiteral("--progress"), QStringLiteral("none"),
                                     QStringLiteral("--random-weights"), QStringLiteral("--seed"), QStringLiteral("7")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        const QJsonObject training = root.value(QStringLiteral("training")).toObject();
        QVERIFY(training.value(QStringLiteral("trained")).toBool());
        QVERIFY(training.value(QStringLiteral("iterations")).toDouble() >= 1);
        QVERIFY(training.value(QStringLiteral("random_weights")).toBool());
        QCOMPARE(training.value(QStringLiteral("settings")).toObject().value(QStringLiteral("seed")).toString(), QStringLiteral("7"));
        const QJsonArray methods = root.value(QStringLiteral("methods")).toArray();
        // The model, the aligned preset's motion alone, three baselines.
        QCOMPARE(methods.size(), 5);
        QCOMPARE(methods[0].toObject().value(QStringLiteral("name")).toString(), QStringLiteral("model"));
        QCOMPARE(methods[0].toObject().value(QStringLiteral("frames")).toArray().size(), 2);
        QCOMPARE(methods[1].toObject().value(QStringLiteral("name")).toString(), QStringLiteral("motion"));
        // A cut of three drawings cannot check the correction, so the model
        // generates the motion alone: the same scores, to the last digit.
        QVERIFY(!training.value(QStringLiteral("refinementAccepted")).toBool());
        const QJsonObject modelMean = methods[0].toObject().value(QStringLiteral("mean")).toObject();
        const QJsonObject motionMean = methods[1].toObject().value(QStringLiteral("mean")).toObject();
        for (const char *key : {"cd", "psnr"})
            QCOMPARE(modelMean.value(QLatin1String(key)).toDouble(), motionMean.value(QLatin1String(key)).toDouble());
        QVERIFY2(r.out.contains(QStringLiteral("The network's correction:")), qPrintable(r.out));
        QCOMPARE(root.value(QStringLiteral("best_baseline")).toString() == QLatin1String("motion"), false);
    }
};

QTEST_GUILESS_MAIN(TestEvaluation)
#include "tst_evaluation.moc"
