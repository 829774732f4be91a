// The `inbetween` command end to end: exit codes, train → generate → export files.
#include "TestSupport.h"
#include "io/ImageIo.h"
#include "project/Project.h"
#include "timing/Xdts.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace ib;

class TestCli : public QObject {
    Q_OBJECT

    // `generate CUT --motion-only` into `out` at ×factor, quietly.
    static test::ProcessResult generateMotionOnly(const QString &cut, const QString &out, const QString &factor, const QStringList &more)
    {
        return test::runCli(QStringList{QStringLiteral("generate"), cut, QStringLiteral("--motion-only"), QStringLiteral("--out"), out,
                                        QStringLiteral("--factor"), factor, QStringLiteral("--progress"), QStringLiteral("none")} + more);
    }
    // Two image files with exactly the same pixels.
    static bool pixelsEqual(const QString &a, const QString &b)
    {
        const cv::Mat x = cv::imread(a.toStdString(), cv::IMREAD_UNCHANGED);
        const cv::Mat y = cv::imread(b.toStdString(), cv::IMREAD_UNCHANGED);
        return !x.empty() && !y.empty() && cv::norm(x, y, cv::NORM_INF) == 0;
    }

private Q_SLOTS:
    void usageErrors()
    {
        QCOMPARE(test::runCli({}).exitCode, 2);
        QCOMPARE(test::runCli({QStringLiteral("frobnicate")}).exitCode, 2);
        const auto r = test::runCli({QStringLiteral("train"), QStringLiteral("somewhere")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("--model")), qPrintable(r.err));
        QTemporaryDir dir;
        test::writeCut(dir.path().toStdString(), test::movingDisc({32, 32}, 3, 2));
        const auto badSeed = test::runCli({QStringLiteral("train"), dir.path(), QStringLiteral("--model"), dir.filePath(QStringLiteral("m.ibm")),
                                           QStringLiteral("--seed"), QStringLiteral("seven")});
        QCOMPARE(badSeed.exitCode, 2);
        QVERIFY2(badSeed.err.contains(QStringLiteral("--seed needs a whole number")), qPrintable(badSeed.err));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("m.ibm"))));
        QCOMPARE(test::runCli({QStringLiteral("generate"), QStringLiteral("x"), QStringLiteral("--model"), QStringLiteral("m"),
                               QStringLiteral("--out"), QStringLiteral("o"), QStringLiteral("--factor"), QStringLiteral("3")}).exitCode, 2);
    }

    void badInputExitCode()
    {
        QTemporaryDir dir;
        const auto r = test::runCli({QStringLiteral("train"), dir.path(), QStringLiteral("--model"), dir.filePath(QStringLiteral("m.ibm"))});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("holds no drawings")), qPrintable(r.err));
        test::writeCut(dir.filePath(QStringLiteral("two")).toStdString(), test::movingDisc({32, 32}, 2, 2));
        const auto two = test::runCli({QStringLiteral("train"), dir.filePath(QStringLiteral("two")), QStringLiteral("--model"), dir.filePath(QStringLiteral("m.ibm"))});
        QCOMPARE(two.exitCode, 3);
        QVERIFY2(two.err.contains(QStringLiteral("at least 3")), qPrintable(two.err));
    }

    void trainThenGenerate()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("カット 1"));
        test::writeCut(cut.toStdString(), test::movingDisc({40, 36}, 4, 3, 4));
        const QString model = dir.filePath(QStringLiteral("model.ibm"));
        // By default a cut this short starts from the line-art model shipped
        // with the app, checks it on its own drawings and keeps it untrained.
        const QString shipped = dir.filePath(QStringLiteral("shipped.ibm"));
        auto r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), shipped, QStringLiteral("--iterations"),
                               QStringLiteral("6"), QStringLiteral("--progress"), QStringLiteral("json")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("shipped with the app")) && r.err.contains(QStringLiteral("kept as it is"))
                     && r.out.contains(QStringLiteral("\"iteration\":0")) && !r.out.contains(QStringLiteral("\"iteration\":1")),
                 qPrintable(r.err + r.out));
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), dir.filePath(QStringLiteral("two-starts.ibm")),
                          QStringLiteral("--random-weights"), QStringLiteral("--start-from"), shipped});
        QCOMPARE(r.exitCode, 2);

        // Asked for random weights, it trains.
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--iterations"),
                          QStringLiteral("6"), QStringLiteral("--progress"), QStringLiteral("json"), QStringLiteral("--random-weights")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // One JSON object per line with the fields scripts rely on.
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QVERIFY(!lines.isEmpty());
        const QJsonObject last = QJsonDocument::fromJson(lines.last().toUtf8()).object();
        QVERIFY(last.contains(QStringLiteral("iteration")) || last.contains(QStringLiteral("path")));
        bool sawProgress = false;
        for (const QString &line : lines) {
            const QJsonObject o = QJsonDocument::fromJson(line.toUtf8()).object();
            if (o.value(QStringLiteral("event")).toString() == QLatin1String("progress")) {
                sawProgress = true;
                for (const char *key : {"iteration", "loss", "iterations_per_second", "eta_seconds"})
                    QVERIFY2(o.contains(QLatin1String(key)), key);
            }
        }
        QVERIFY(sawProgress);
        // Four drawings cannot spare any to check the correction on, and
        // the run says that the inbetweens will not use it.
        QVERIFY2(r.err.contains(QStringLiteral("correction is not used")) && r.err.contains(QStringLiteral("too short")), qPrintable(r.err));

        // An existing model is not overwritten by accident.
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--iterations"), QStringLiteral("8")});
        QCOMPARE(r.exitCode, 2);
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--iterations"), QStringLiteral("8"),
                          QStringLiteral("--resume"), QStringLiteral("--progress"), QStringLiteral("json")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral("\"iteration\":8")), qPrintable(r.out));

        // A new model may start from this one's weights; resuming and
        // starting from another model at once is refused, and so is a model
        // of another network (the quick preset's plain output).
        const QString next = dir.filePath(QStringLiteral("next.ibm"));
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--iterations"), QStringLiteral("9"),
                          QStringLiteral("--resume"), QStringLiteral("--start-from"), next});
        QCOMPARE(r.exitCode, 2);
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), next, QStringLiteral("--iterations"), QStringLiteral("2"),
                          QStringLiteral("--start-from"), model});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("Starting from the weights of")) && r.err.contains(QStringLiteral("model.ibm")), qPrintable(r.err));
        const QString other = dir.filePath(QStringLiteral("other.ibm"));
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), other, QStringLiteral("--iterations"), QStringLiteral("2"),
                          QStringLiteral("--preset"), QStringLiteral("quick"), QStringLiteral("--start-from"), model});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("model.ibm")) && r.err.contains(QStringLiteral("different network")), qPrintable(r.err));
        QVERIFY(!QFile::exists(other));

        const QString out = dir.filePath(QStringLiteral("out"));
        r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--model"), model, QStringLiteral("--out"), out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QDir result(out);
        QCOMPARE(result.entryList({QStringLiteral("*.png")}).size(), 13); // 4(n−1)+1
        QFile json(result.filePath(QStringLiteral("frames.json")));
        QVERIFY(json.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(json.readAll()).object().value(QStringLiteral("frames")).toArray().size(), 13);

        const QString out2 = dir.filePath(QStringLiteral("out2"));
        r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--model"), model, QStringLiteral("--out"), out2,
                          QStringLiteral("--factor"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(out2).entryList({QStringLiteral("*.png")}).size(), 7); // 2(n−1)+1

        // From motion alone, no model: the same frames as that model's,
        // whose correction is not used on a cut this short.
        const QString motion = dir.filePath(QStringLiteral("motion"));
        r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--motion-only"), QStringLiteral("--out"), motion,
                          QStringLiteral("--factor"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("From motion alone")), qPrintable(r.err));
        const QStringList frames = QDir(out2).entryList({QStringLiteral("*.png")});
        QCOMPARE(QDir(motion).entryList({QStringLiteral("*.png")}), frames);
        for (const QString &name : frames) {
            const cv::Mat fromModel = cv::imread(QDir(out2).filePath(name).toStdString(), cv::IMREAD_UNCHANGED);
            const cv::Mat fromMotion = cv::imread(QDir(motion).filePath(name).toStdString(), cv::IMREAD_UNCHANGED);
            QVERIFY2(!fromModel.empty() && cv::norm(fromModel, fromMotion, cv::NORM_INF) == 0, qPrintable(name));
        }
        // One source or the other.
        r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--motion-only"), QStringLiteral("--model"), model, QStringLiteral("--out"), motion});
        QCOMPARE(r.exitCode, 2);
        r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--out"), motion});
        QCOMPARE(r.exitCode, 2);
    }

    // --with-timesheet: the whole sequence as without it, and what the
    // sheet needs beyond it in extra/, where the window looks for it.
    void generateWithATimesheetKeepsTheWindowsLayout()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        test::writeCut(cut.toStdString(), test::movingDisc({48, 40}, 3, 4, 5));
        const auto run = [&](const QString &out, const QString &factor, const QStringList &more = {}) {
            return generateMotionOnly(cut, out, factor, more);
        };
        const QStringList sequence2{QStringLiteral("0001.png"), QStringLiteral("0002.png"), QStringLiteral("0003.png"),
                                    QStringLiteral("0004.png"), QStringLiteral("0005.png"), QStringLiteral("frames.json")};
        const QString whole2 = dir.filePath(QStringLiteral("whole2")), whole4 = dir.filePath(QStringLiteral("whole4"));
        QCOMPARE(run(whole2, QStringLiteral("2")).exitCode, 0);
        QCOMPARE(run(whole4, QStringLiteral("4")).exitCode, 0);

        // 1 1 3 3 jumps from drawing 1 to 3: at ×2 the 1→3 inbetween is
        // not in the sequence, so it goes to extra/1_3_2.png.
        const Timesheet jump = test::sheetShowing({"1", "1", "3", "3"});
        const QString jumpFile = dir.filePath(QStringLiteral("jump.xdts"));
        QVERIFY(writeXdts(jumpFile.toStdString(), jump).ok());
        const QString layout = dir.filePath(QStringLiteral("layout"));
        auto r = run(layout, QStringLiteral("2"), {QStringLiteral("--with-timesheet"), jumpFile});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(layout).entryList(QDir::Files), sequence2);
        QCOMPARE(QDir(layout + QStringLiteral("/extra")).entryList(QDir::Files), QStringList{QStringLiteral("1_3_2.png")});
        for (const QString &frame : sequence2.mid(0, 5))
            QVERIFY2(pixelsEqual(QDir(layout).filePath(frame), QDir(whole2).filePath(frame)), qPrintable(frame));
        // The same inbetween as --timesheet makes under the sheet's name.
        const QString named = dir.filePath(QStringLiteral("named"));
        QCOMPARE(run(named, QStringLiteral("2"), {QStringLiteral("--timesheet"), jumpFile}).exitCode, 0);
        const QStringList namedFiles = QDir(named).entryList({QStringLiteral("*.png")});
        QCOMPARE(namedFiles.size(), 1);
        QVERIFY(pixelsEqual(QDir(layout).filePath(QStringLiteral("extra/1_3_2.png")), QDir(named).filePath(namedFiles.front())));

        // A ○ a quarter of the way from 1 to 2: in the ×4 sequence already
        // (no extra/), beside the ×2 one as extra/1_2_1.png.
        Timesheet marked = test::sheetShowing({"1", "1", "1", "1", "2", "3"});
        marked.columns[0].cells[1].mark = CellMark::Tick1;
        const QString markedFile = dir.filePath(QStringLiteral("marked.xdts"));
        QVERIFY(writeXdts(markedFile.toStdString(), marked).ok());
        const QString marked4 = dir.filePath(QStringLiteral("marked4"));
        r = run(marked4, QStringLiteral("4"), {QStringLiteral("--with-timesheet"), markedFile});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(marked4).entryList(QDir::Files).size(), 10); // 9 frames and frames.json
        QVERIFY(!QDir(marked4 + QStringLiteral("/extra")).exists());
        const QString marked2 = dir.filePath(QStringLiteral("marked2"));
        r = run(marked2, QStringLiteral("2"), {QStringLiteral("--with-timesheet"), markedFile});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(marked2).entryList(QDir::Files), sequence2);
        QCOMPARE(QDir(marked2 + QStringLiteral("/extra")).entryList(QDir::Files), QStringList{QStringLiteral("1_2_1.png")});
        QVERIFY(pixelsEqual(QDir(marked2).filePath(QStringLiteral("extra/1_2_1.png")), QDir(whole4).filePath(QStringLiteral("0002.png"))));

        // One way of following a sheet at a time; a damaged sheet is named.
        r = run(dir.filePath(QStringLiteral("both")), QStringLiteral("2"),
                {QStringLiteral("--with-timesheet"), jumpFile, QStringLiteral("--timesheet"), jumpFile});
        QCOMPARE(r.exitCode, 2);
        QFile damaged(dir.filePath(QStringLiteral("damaged.xdts")));
        QVERIFY(damaged.open(QIODevice::WriteOnly));
        damaged.write("exchangeDigitalTimeSheet Save Data\n[");
        damaged.close();
        r = run(dir.filePath(QStringLiteral("none")), QStringLiteral("2"), {QStringLiteral("--with-timesheet"), damaged.fileName()});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("damaged.xdts")), qPrintable(r.err));
        QVERIFY(!QDir(dir.filePath(QStringLiteral("none"))).exists());
    }

    // A sprite enlarged by repeating its pixels (here 4×) is inbetweened
    // on that grid: the command says so, and every 4×4 block of a generated
    // frame is one colour. Drawn line art of the same size is not.
    void generatePutsPixelArtOnItsGrid()
    {
        QTemporaryDir dir;
        std::vector<cv::Mat> sprite;
        for (int i = 0; i < 3; ++i) {
            cv::Mat small(20, 24, CV_32FC3, cv::Scalar(1.0, 1.0, 1.0));
            cv::rectangle(small, cv::Rect(3 + 3 * i, 6, 7, 6), cv::Scalar(0.9, 0.3, 0.2), cv::FILLED);
            cv::rectangle(small, cv::Rect(5 + 3 * i, 8, 3, 2), cv::Scalar(0.1, 0.2, 0.6), cv::FILLED);
            cv::Mat big;
            cv::resize(small, big, cv::Size(), 4, 4, cv::INTER_NEAREST);
            sprite.push_back(big);
        }
        const QString cut = dir.filePath(QStringLiteral("sprite"));
        test::writeCut(cut.toStdString(), sprite);
        const QString out = dir.filePath(QStringLiteral("out"));
        auto r = generateMotionOnly(cut, out, QStringLiteral("2"), {QStringLiteral("--mode"), QStringLiteral("cel")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("pixel art enlarged 4×")), qPrintable(r.err));
        const cv::Mat frame = cv::imread(QDir(out).filePath(QStringLiteral("0002.png")).toStdString(), cv::IMREAD_COLOR);
        QCOMPARE(frame.size(), cv::Size(96, 80));
        for (int y = 0; y < frame.rows; ++y)
            for (int x = 0; x < frame.cols; ++x)
                QVERIFY2(frame.at<cv::Vec3b>(y, x) == frame.at<cv::Vec3b>(y - y % 4, x - x % 4),
                         qPrintable(QStringLiteral("(%1, %2) differs from its block").arg(x).arg(y)));
        // Something moved: the inbetween is neither drawing.
        const cv::Mat first = cv::imread(QDir(cut).filePath(QStringLiteral("0001.png")).toStdString(), cv::IMREAD_COLOR);
        QVERIFY(cv::norm(frame, first, cv::NORM_INF) > 0);

        r = generateMotionOnly(cut, dir.filePath(QStringLiteral("lines")), QStringLiteral("2"), {QStringLiteral("--mode"), QStringLiteral("scan")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(!r.err.contains(QStringLiteral("pixel art")), qPrintable(r.err));
    }

    void generateFollowsATimesheet()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        test::writeCut(cut.toStdString(), test::movingDisc({48, 40}, 3, 4, 5));
        const auto run = [&](const QString &out, const QString &factor, const QStringList &more = {}) {
            return generateMotionOnly(cut, out, factor, more);
        };
        // The whole sequences, to compare with: ×2 0002 is 1→2 at 1/2,
        // 0004 is 2→3 at 1/2; ×4 0002 is 1→2 at 1/4.
        const QString whole2 = dir.filePath(QStringLiteral("whole2")), whole4 = dir.filePath(QStringLiteral("whole4"));
        QCOMPARE(run(whole2, QStringLiteral("2")).exitCode, 0);
        QCOMPARE(run(whole4, QStringLiteral("4")).exitCode, 0);

        // Held on twos with drawing 2 held three frames: 1 1 2 2 2 3 at ×2
        // gives 1 1 1b 2 2 2 2b 3, the inbetweens only between different drawings.
        const Timesheet held = test::sheetShowing({"1", "1", "2", "2", "2", "3"});
        const QString heldFile = dir.filePath(QStringLiteral("c001.xdts"));
        QVERIFY(writeXdts(heldFile.toStdString(), held).ok());
        const QString onHolds = dir.filePath(QStringLiteral("on-holds"));
        auto r = run(onHolds, QStringLiteral("2"), {QStringLiteral("--timesheet"), heldFile});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(onHolds).entryList(QDir::Files), (QStringList{QStringLiteral("1b.png"), QStringLiteral("2b.png"), QStringLiteral("c001.xdts")}));
        QVERIFY(pixelsEqual(QDir(onHolds).filePath(QStringLiteral("1b.png")), QDir(whole2).filePath(QStringLiteral("0002.png"))));
        QVERIFY(pixelsEqual(QDir(onHolds).filePath(QStringLiteral("2b.png")), QDir(whole2).filePath(QStringLiteral("0004.png"))));
        auto result = readXdts(QDir(onHolds).filePath(QStringLiteral("c001.xdts")).toStdString());
        QVERIFY2(result.ok(), result.status().message.c_str());
        QCOMPARE(result->duration, 8);
        std::vector<std::string> cells;
        for (const Cell &cell : result->columns.at(0).cells)
            cells.push_back(cell.drawing);
        QCOMPARE(cells, (std::vector<std::string>{"1", "1", "1b", "2", "2", "2", "2b", "3"}));

        // On threes with one ○ on the second frame of drawing 1: only the
        // 1/4 inbetween it asks for, and the sheet keeps its 7 frames.
        Timesheet marked = test::sheetShowing({"1", "1", "1", "2", "2", "2", "3"});
        marked.columns[0].cells[1].mark = CellMark::Tick1;
        const QString markedFile = dir.filePath(QStringLiteral("marked.xdts"));
        QVERIFY(writeXdts(markedFile.toStdString(), marked).ok());
        const QString atMarks = dir.filePath(QStringLiteral("at-marks"));
        r = run(atMarks, QStringLiteral("2"), {QStringLiteral("--timesheet"), markedFile});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("1 inbetween")), qPrintable(r.err));
        QCOMPARE(QDir(atMarks).entryList(QDir::Files), (QStringList{QStringLiteral("1a.png"), QStringLiteral("marked.xdts")}));
        QVERIFY(pixelsEqual(QDir(atMarks).filePath(QStringLiteral("1a.png")), QDir(whole4).filePath(QStringLiteral("0002.png"))));
        result = readXdts(QDir(atMarks).filePath(QStringLiteral("marked.xdts")).toStdString());
        QVERIFY(result.ok());
        cells.clear();
        for (const Cell &cell : result->columns.at(0).cells)
            cells.push_back(cell.drawing);
        QCOMPARE(cells, (std::vector<std::string>{"1", "1a", "1a", "2", "2", "2", "3"}));

        // A drawing the cut lacks is named; the rest is still made.
        Timesheet unknown = held;
        unknown.columns[0].cells[5] = Cell::ofDrawing("7");
        const QString unknownFile = dir.filePath(QStringLiteral("unknown.xdts"));
        QVERIFY(writeXdts(unknownFile.toStdString(), unknown).ok());
        const QString partly = dir.filePath(QStringLiteral("partly"));
        r = run(partly, QStringLiteral("2"), {QStringLiteral("--timesheet"), unknownFile});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("drawing(s) 7")), qPrintable(r.err));
        QCOMPARE(QDir(partly).entryList({QStringLiteral("*.png")}), QStringList{QStringLiteral("1b.png")});

        // The result never replaces the sheet it reads; a damaged sheet is named.
        r = run(dir.path(), QStringLiteral("2"), {QStringLiteral("--timesheet"), heldFile});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("c001.xdts")), qPrintable(r.err));
        QFile damaged(dir.filePath(QStringLiteral("damaged.xdts")));
        QVERIFY(damaged.open(QIODevice::WriteOnly));
        damaged.write("exchangeDigitalTimeSheet Save Data\n{\"version\": ");
        damaged.close();
        r = run(dir.filePath(QStringLiteral("none")), QStringLiteral("2"), {QStringLiteral("--timesheet"), damaged.fileName()});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("damaged.xdts")), qPrintable(r.err));
        QVERIFY(!QDir(dir.filePath(QStringLiteral("none"))).exists());
    }

    void exportWritesSequencePreviewAndTimesheet()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        // Drawings 2 and 3 are the same: a hold, where nothing is generated.
        std::vector<cv::Mat> drawings = test::movingDisc({40, 36}, 3, 4, 4);
        drawings.insert(drawings.begin() + 2, drawings[1].clone());
        test::writeCut(cut.toStdString(), drawings);
        const QString model = dir.filePath(QStringLiteral("model.ibm"));
        auto r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--iterations"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QString result = dir.filePath(QStringLiteral("結果 1"));
        r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--model"), model, QStringLiteral("--out"), result});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));

        // A PNG sequence with its timesheet next to it.
        const QString seq = dir.filePath(QStringLiteral("export/seq"));
        r = test::runCli({QStringLiteral("export"), result, QStringLiteral("--out"), seq, QStringLiteral("--prefix"), QStringLiteral("c012")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QStringList names = QDir(seq).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
        QCOMPARE(names.size(), 13); // 4 drawings at ×4
        QCOMPARE(names.front(), QStringLiteral("c012_0001.png"));
        QCOMPARE(names.back(), QStringLiteral("c012_0013.png"));
        for (int i = 0; i < 13; ++i) {
            auto exported = loadDrawing(QDir(seq).filePath(names[i]).toStdString());
            auto generated = loadDrawing(QDir(result).filePath(QStringLiteral("%1.png").arg(i + 1, 4, 10, QLatin1Char('0'))).toStdString());
            QVERIFY(exported.ok() && generated.ok());
            QCOMPARE(cv::norm(*exported, *generated, cv::NORM_INF), 0.0);
        }
        auto sheet = readXdts(QDir(seq).filePath(QStringLiteral("c012.xdts")).toStdString());
        QVERIFY2(sheet.ok(), sheet.ok() ? "" : sheet.status().message.c_str());
        QCOMPARE(sheet->duration, 13);
        QCOMPARE(sheet->columns.size(), size_t(1));
        // 1 1a 1b 1c 2, then the hold: 2 on all four frames up to drawing 3
        // (its copy), then 3 3a 3b 3c 4.
        const std::vector<std::string> expected = {"1", "1a", "1b", "1c", "2", "2", "2", "2", "3", "3a", "3b", "3c", "4"};
        for (int f = 0; f < 13; ++f)
            QCOMPARE(sheet->columns[0].at(f).drawing, expected[size_t(f)]);

        // An animated PNG of the inbetweens alone, timesheet beside it.
        const QString apng = dir.filePath(QStringLiteral("export/preview.png"));
        r = test::runCli({QStringLiteral("export"), result, QStringLiteral("--out"), apng, QStringLiteral("--format"), QStringLiteral("apng"),
                          QStringLiteral("--inbetweens-only"), QStringLiteral("--scale"), QStringLiteral("0.5")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("Exported 9 frame")), qPrintable(r.err)); // 13 less the 4 drawings
        QVERIFY(QFileInfo(apng).size() > 0);
        QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("export/preview.xdts"))));

        // A range, numbered by position in the result, without a timesheet.
        const QString part = dir.filePath(QStringLiteral("export/part"));
        r = test::runCli({QStringLiteral("export"), result, QStringLiteral("--out"), part, QStringLiteral("--frames"), QStringLiteral("2-5"),
                          QStringLiteral("--numbering"), QStringLiteral("position"), QStringLiteral("--no-xdts")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(part).entryList(QDir::Files, QDir::Name),
                 (QStringList{QStringLiteral("frame_0002.png"), QStringLiteral("frame_0003.png"), QStringLiteral("frame_0004.png"),
                              QStringLiteral("frame_0005.png")}));

        // Transparent paper: RGBA files whose paper has alpha 0 and which,
        // over white, are the generated frames.
        const QString clear = dir.filePath(QStringLiteral("export/clear"));
        r = test::runCli({QStringLiteral("export"), result, QStringLiteral("--out"), clear, QStringLiteral("--transparent-paper"),
                          QStringLiteral("--no-xdts")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        {
            const QString file = QDir(clear).filePath(QStringLiteral("frame_0003.png"));
            const cv::Mat rgba = cv::imread(file.toStdString(), cv::IMREAD_UNCHANGED);
            QCOMPARE(rgba.type(), CV_8UC4);
            QCOMPARE(int(rgba.at<cv::Vec4b>(0, 0)[3]), 0); // the corner is paper
            auto overWhite = loadDrawing(file.toStdString());
            auto generated = loadDrawing(QDir(result).filePath(QStringLiteral("0003.png")).toStdString());
            QVERIFY(overWhite.ok() && generated.ok());
            QVERIFY(cv::norm(*overWhite, *generated, cv::NORM_INF) <= 2.0 / 255.0);
        }

        // An animated GIF preview, with its timesheet beside it.
        const QString gif = dir.filePath(QStringLiteral("export/preview.gif"));
        r = test::runCli({QStringLiteral("export"), result, QStringLiteral("--out"), gif, QStringLiteral("--format"), QStringLiteral("gif")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        {
            QFile file(gif);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QVERIFY(file.read(6) == "GIF89a");
            QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("export/preview.xdts"))));
        }

        // Usage errors: exit code 2, nothing written.
        const QString unused = dir.filePath(QStringLiteral("unused"));
        for (const QStringList &bad : {QStringList{QStringLiteral("--format"), QStringLiteral("bmp")},
                                       QStringList{QStringLiteral("--format"), QStringLiteral("mp4"), QStringLiteral("--transparent-paper")},
                                       QStringList{QStringLiteral("--format"), QStringLiteral("gif"), QStringLiteral("--transparent-paper")},
                                       QStringList{QStringLiteral("--frames"), QStringLiteral("5-2")},
                                       QStringList{QStringLiteral("--frames"), QStringLiteral("10-20")},
                                       QStringList{QStringLiteral("--fps"), QStringLiteral("0")},
                                       QStringList{QStringLiteral("--xdts"), QStringLiteral("a.xdts"), QStringLiteral("--no-xdts")}}) {
            r = test::runCli(QStringList{QStringLiteral("export"), result, QStringLiteral("--out"), unused} + bad);
            QVERIFY2(r.exitCode == 2, qPrintable(bad.join(QLatin1Char(' ')) + QStringLiteral(": ") + r.err));
            QVERIFY(!QFileInfo::exists(unused));
        }
    }

    // The exported sheet names drawings as the cut's files do: key drawings
    // 0001, 0003, 0005 are 1, 3, 5 there, and their inbetweens 1b, 3b.
    void exportKeepsTheCutsDrawingNumbers()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("keys"));
        test::writeCut(cut.toStdString(), test::movingDisc({40, 36}, 3, 4, 4), 2);
        const QString result = dir.filePath(QStringLiteral("result"));
        auto r = generateMotionOnly(cut, result, QStringLiteral("2"), {});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QString seq = dir.filePath(QStringLiteral("seq"));
        r = test::runCli({QStringLiteral("export"), result, QStringLiteral("--out"), seq, QStringLiteral("--prefix"), QStringLiteral("c")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        auto sheet = readXdts(QDir(seq).filePath(QStringLiteral("c.xdts")).toStdString());
        QVERIFY2(sheet.ok(), sheet.ok() ? "" : sheet.status().message.c_str());
        const std::vector<std::string> expected = {"1", "1b", "3", "3b", "5"};
        QCOMPARE(sheet->duration, 5);
        for (int f = 0; f < 5; ++f)
            QCOMPARE(sheet->columns[0].at(f).drawing, expected[size_t(f)]);
        // Named after their drawings, the files are the sheet's cells.
        const QString cels = dir.filePath(QStringLiteral("cels"));
        r = test::runCli({QStringLiteral("export"), result, QStringLiteral("--out"), cels, QStringLiteral("--numbering"), QStringLiteral("drawing")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(cels).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name),
                 (QStringList{QStringLiteral("A_0001.png"), QStringLiteral("A_0001b.png"), QStringLiteral("A_0003.png"),
                              QStringLiteral("A_0003b.png"), QStringLiteral("A_0005.png")}));
        QVERIFY(QFileInfo::exists(QDir(cels).filePath(QStringLiteral("A.xdts"))));
    }

    // A project exports as its timesheet times it: the result's sheet, one
    // file per frame (or per drawing), inbetweens from where the window and
    // the farm keep them.
    void exportFollowsAProjectsTimesheet()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        test::writeCut(cut.toStdString(), test::movingDisc({48, 40}, 3, 4, 5));
        const Timesheet jump = test::sheetShowing({"1", "1", "3", "3"}); // at ×2 the result is 1 1 1b 3 3
        const QString sheetFile = QDir(cut).filePath(QStringLiteral("c001.xdts"));
        QVERIFY(writeXdts(sheetFile.toStdString(), jump).ok());
        const QString result = dir.filePath(QStringLiteral("result"));
        auto r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--motion-only"), QStringLiteral("--out"), result,
                               QStringLiteral("--factor"), QStringLiteral("2"), QStringLiteral("--with-timesheet"), sheetFile,
                               QStringLiteral("--progress"), QStringLiteral("none")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        Project project;
        project.cutFolder = cut.toStdString();
        project.timesheetFile = sheetFile.toStdString();
        project.generatedFolder = result.toStdString();
        project.generatedFactor = 2;
        const QString projectFile = dir.filePath(QStringLiteral("cut.ibproj"));
        QVERIFY(saveProject(project, projectFile.toStdString()).ok());

        const auto gray = [](const QString &file) { return cv::imread(file.toStdString(), cv::IMREAD_GRAYSCALE); };
        const auto same = [&](const QString &a, const QString &b) {
            const cv::Mat x = gray(a), y = gray(b);
            return !x.empty() && x.size() == y.size() && cv::norm(x, y, cv::NORM_INF) <= 1;
        };
        const QString perFrame = dir.filePath(QStringLiteral("per-frame"));
        r = test::runCli({QStringLiteral("export"), projectFile, QStringLiteral("--out"), perFrame, QStringLiteral("--progress"), QStringLiteral("none")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(perFrame).entryList({QStringLiteral("*.png")}).size(), 5);
        const QString frame = perFrame + QStringLiteral("/frame_%1.png");
        QVERIFY(same(frame.arg(QStringLiteral("0001")), cut + QStringLiteral("/0001.png")));
        QVERIFY(same(frame.arg(QStringLiteral("0002")), cut + QStringLiteral("/0001.png")));
        QVERIFY(same(frame.arg(QStringLiteral("0003")), result + QStringLiteral("/extra/1_3_2.png")));
        QVERIFY(same(frame.arg(QStringLiteral("0004")), cut + QStringLiteral("/0003.png")));
        QVERIFY(same(frame.arg(QStringLiteral("0005")), cut + QStringLiteral("/0003.png")));
        auto written = readXdts(QDir(perFrame).filePath(QStringLiteral("frame.xdts")).toStdString());
        QVERIFY2(written.ok(), written.status().message.c_str());
        std::vector<std::string> cells;
        for (const Cell &cell : written->columns.at(0).cells)
            cells.push_back(cell.drawing);
        QCOMPARE(cells, (std::vector<std::string>{"1", "1", "1b", "3", "3"}));

        const QString perDrawing = dir.filePath(QStringLiteral("per-drawing"));
        r = test::runCli({QStringLiteral("export"), projectFile, QStringLiteral("--out"), perDrawing, QStringLiteral("--per-drawing"),
                          QStringLiteral("--progress"), QStringLiteral("none")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(perDrawing).entryList({QStringLiteral("*.png")}).size(), 3);
        QVERIFY(same(perDrawing + QStringLiteral("/frame_0002.png"), result + QStringLiteral("/extra/1_3_2.png")));
        QVERIFY(same(perDrawing + QStringLiteral("/frame_0003.png"), cut + QStringLiteral("/0003.png")));

        // Cels named as the sheet names them, under the column's name: the
        // folder the XDTS written beside them refers to.
        const QString cels = dir.filePath(QStringLiteral("cels"));
        r = test::runCli({QStringLiteral("export"), projectFile, QStringLiteral("--out"), cels, QStringLiteral("--numbering"),
                          QStringLiteral("drawing"), QStringLiteral("--progress"), QStringLiteral("none")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(cels).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name),
                 (QStringList{QStringLiteral("A_0001.png"), QStringLiteral("A_0001b.png"), QStringLiteral("A_0003.png")}));
        QVERIFY(same(cels + QStringLiteral("/A_0001b.png"), result + QStringLiteral("/extra/1_3_2.png")));
        QVERIFY(same(cels + QStringLiteral("/A_0003.png"), cut + QStringLiteral("/0003.png")));
        QVERIFY(QFileInfo::exists(QDir(cels).filePath(QStringLiteral("A.xdts"))));
        r = test::runCli({QStringLiteral("export"), projectFile, QStringLiteral("--out"), cels, QStringLiteral("--numbering"),
                          QStringLiteral("drawings")});
        QCOMPARE(r.exitCode, 2);

        // A column the sheet lacks; --per-drawing without a project.
        r = test::runCli({QStringLiteral("export"), projectFile, QStringLiteral("--out"), dir.filePath(QStringLiteral("x")),
                          QStringLiteral("--column"), QStringLiteral("2")});
        QCOMPARE(r.exitCode, 2);
        r = test::runCli({QStringLiteral("export"), result, QStringLiteral("--out"), dir.filePath(QStringLiteral("x")), QStringLiteral("--per-drawing")});
        QCOMPARE(r.exitCode, 2);
        // An inbetween the sheet shows and nobody made is named, and nothing is written.
        QVERIFY(QFile::remove(result + QStringLiteral("/extra/1_3_2.png")));
        const QString incomplete = dir.filePath(QStringLiteral("incomplete"));
        r = test::runCli({QStringLiteral("export"), projectFile, QStringLiteral("--out"), incomplete});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("Frame 3 (1b)")), qPrintable(r.err));
        QVERIFY(!QDir(incomplete).exists());
        // A sheet that cannot be read stops the export instead of other timing.
        QFile damaged(sheetFile);
        QVERIFY(damaged.open(QIODevice::WriteOnly | QIODevice::Truncate));
        damaged.write("exchangeDigitalTimeSheet Save Data\n{");
        damaged.close();
        r = test::runCli({QStringLiteral("export"), projectFile, QStringLiteral("--out"), incomplete});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("c001.xdts")), qPrintable(r.err));
        // Nothing generated yet.
        project.generatedFolder.clear();
        QVERIFY(saveProject(project, projectFile.toStdString()).ok());
        r = test::runCli({QStringLiteral("export"), projectFile, QStringLiteral("--out"), incomplete});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("nothing has been generated")), qPrintable(r.err));
    }

    void exportRefusesIncompleteOrDamagedResults()
    {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("result"));
        QVERIFY(QDir().mkpath(folder));
        const QString out = dir.filePath(QStringLiteral("out"));
        // No frames.json: generation did not finish there.
        auto r = test::runCli({QStringLiteral("export"), folder, QStringLiteral("--out"), out});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("frames.json")) && r.err.contains(QStringLiteral("result")), qPrintable(r.err));

        test::writeCut(folder.toStdString(), test::movingDisc({16, 16}, 2, 2));
        const QDir d(folder);
        const QStringList files = d.entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
        QCOMPARE(files.size(), 2);
        auto frames = [&](const QString &first, const QString &middle) {
            return QStringLiteral("{\"factor\":2,\"drawings\":2,\"width\":16,\"height\":16,\"frames\":["
                                  "{\"file\":\"%1\",\"source\":0,\"fraction\":0},"
                                  "{\"file\":\"%2\",\"source\":0,\"fraction\":0.5},"
                                  "{\"file\":\"%3\",\"source\":1,\"fraction\":0}]}")
                .arg(first, middle, files[1]);
        };
        struct Case {
            QString json;
            QString says;
        };
        const std::vector<Case> cases = {
            {QStringLiteral("{\"factor\":2,"), QStringLiteral("damaged")},
            {QStringLiteral("[1,2]"), QStringLiteral("JSON object")},
            {frames(files[0], files[0]).replace(QStringLiteral("\"factor\":2"), QStringLiteral("\"factor\":3")), QStringLiteral("factor")},
            {frames(files[0], QStringLiteral("../../escape.png")), QStringLiteral("frame 2")},
            {frames(files[0], QStringLiteral("missing.png")), QStringLiteral("missing.png")},
            {frames(files[0], files[0]).replace(QStringLiteral("\"fraction\":0.5"), QStringLiteral("\"fraction\":0.25")), QStringLiteral("frame 2")},
            {frames(files[0], files[0]).replace(QStringLiteral("\"drawings\":2"), QStringLiteral("\"drawings\":1e300")), QStringLiteral("drawings")},
        };
        for (const Case &c : cases) {
            QFile json(d.filePath(QStringLiteral("frames.json")));
            QVERIFY(json.open(QIODevice::WriteOnly | QIODevice::Truncate));
            json.write(c.json.toUtf8());
            json.close();
            r = test::runCli({QStringLiteral("export"), folder, QStringLiteral("--out"), out});
            QVERIFY2(r.exitCode == 3, qPrintable(c.json + QStringLiteral(": ") + r.err));
            QVERIFY2(r.err.contains(QStringLiteral("frames.json")) && r.err.contains(c.says), qPrintable(c.json + QStringLiteral(": ") + r.err));
            QVERIFY(!QFileInfo::exists(out));
        }
        // The well-formed list exports.
        QFile json(d.filePath(QStringLiteral("frames.json")));
        QVERIFY(json.open(QIODevice::WriteOnly | QIODevice::Truncate));
        json.write(frames(files[0], files[0]).toUtf8());
        json.close();
        r = test::runCli({QStringLiteral("export"), folder, QStringLiteral("--out"), out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(out).entryList({QStringLiteral("*.png")}, QDir::Files).size(), 3);
    }

    void damagedModelIsBadInput()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        test::writeCut(cut.toStdString(), test::movingDisc({32, 32}, 3, 2));
        QFile f(dir.filePath(QStringLiteral("bad.ibm")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("PK\x03\x04 not really");
        f.close();
        const auto r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--model"), f.fileName(), QStringLiteral("--out"),
                                     dir.filePath(QStringLiteral("o"))});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("bad.ibm")), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
