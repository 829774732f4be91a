// The timesheet model: rhythms, holds, labels, and the timing of the result
// of generation. Every expected value below was worked out by hand.

#include "timing/Timesheet.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTest>

using namespace ib;

namespace {

// A column from a compact notation, one token per frame: a drawing id, "x"
// for an empty cel, with "/o" for ○ (Tick1), "/t2" for ●, "/k" keyframe.
Column columnOf(const QString &text, const std::string &name = "A")
{
    Column column;
    column.name = name;
    for (const QString &token : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        QStringList parts = token.split(QLatin1Char('/'));
        Cell cell;
        if (parts[0] != QLatin1String("x"))
            cell.drawing = parts[0].toStdString();
        for (int i = 1; i < parts.size(); ++i) {
            if (parts[i] == QLatin1String("o"))
                cell.mark = CellMark::Tick1;
            else if (parts[i] == QLatin1String("t2"))
                cell.mark = CellMark::Tick2;
            else if (parts[i] == QLatin1String("k"))
                cell.keyframe = true;
        }
        column.cells.push_back(cell);
    }
    return column;
}

Timesheet sheetOf(const QStringList &columns)
{
    Timesheet sheet;
    for (int c = 0; c < columns.size(); ++c)
        sheet.columns.push_back(columnOf(columns[c], columnName(c)));
    sheet.duration = sheet.columns.empty() ? 0 : int(sheet.columns[0].cells.size());
    return sheet;
}

// The same notation back (generated cells show their names only).
QString textOf(const Column &column)
{
    QStringList tokens;
    for (const Cell &cell : column.cells) {
        QString token = cell.isEmpty() ? QStringLiteral("x") : QString::fromStdString(cell.drawing);
        if (cell.mark == CellMark::Tick1)
            token += QStringLiteral("/o");
        else if (cell.mark == CellMark::Tick2)
            token += QStringLiteral("/t2");
        if (cell.keyframe)
            token += QStringLiteral("/k");
        tokens << token;
    }
    return tokens.join(QLatin1Char(' '));
}

} // namespace

class TestTimesheet : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void rhythm_data()
    {
        QTest::addColumn<int>("drawings");
        QTest::addColumn<int>("framesPerDrawing");
        QTest::addColumn<QString>("expected");
        QTest::newRow("ones") << 3 << 1 << QStringLiteral("1 2 3");
        QTest::newRow("twos") << 3 << 2 << QStringLiteral("1 1 2 2 3 3");
        QTest::newRow("threes") << 2 << 3 << QStringLiteral("1 1 1 2 2 2");
        QTest::newRow("no drawings") << 0 << 2 << QString();
        QTest::newRow("bad rhythm") << 3 << 0 << QString();
    }
    void rhythm()
    {
        QFETCH(int, drawings);
        QFETCH(int, framesPerDrawing);
        QFETCH(QString, expected);
        const Timesheet sheet = Timesheet::onRhythm(drawings, framesPerDrawing);
        QCOMPARE(sheet.fps, 24);
        QCOMPARE(sheet.columns.size(), size_t(1));
        QCOMPARE(sheet.columns[0].name, std::string("A"));
        QCOMPARE(textOf(sheet.columns[0]), expected);
        QCOMPARE(sheet.duration, int(sheet.columns[0].cells.size()));
        QVERIFY(sheet.validate().ok());
    }

    // A cut's own numbers: key drawings numbered with gaps for the
    // inbetweens to come keep them on the sheet; files without distinct
    // numbers are numbered in order.
    void rhythmUnderTheCutsIds()
    {
        Timesheet sheet = Timesheet::onRhythm(DrawingIds({"A0001.png", "A0003.png", "A0005.png"}), 2, 30);
        QCOMPARE(sheet.fps, 30);
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("1 1 3 3 5 5"));
        QVERIFY(sheet.validate().ok());
        sheet = Timesheet::onRhythm(DrawingIds({"pose.png", "wave.png"}), 1);
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("1 2"));
        QCOMPARE(Timesheet::onRhythm(DrawingIds(), 2).duration, 0);
    }

    void rhythmIsCappedAtTheFrameLimit()
    {
        const Timesheet sheet = Timesheet::onRhythm(60000, 2);
        QCOMPARE(sheet.duration, 100000);
        QCOMPARE(sheet.columns[0].cells.back().drawing, std::string("50000"));
    }

    void changesAndHoldsOnTwos()
    {
        const Timesheet sheet = Timesheet::onRhythm(3, 2);
        const Column &a = sheet.columns[0];
        // Numbers written at frames 0, 2, 4; hold lines at 1, 3, 5.
        const bool changes[] = {true, false, true, false, true, false};
        for (int f = 0; f < 6; ++f) {
            QCOMPARE(a.changesAt(f), changes[f]);
            QCOMPARE(a.isHeld(f), !changes[f]);
        }
        QVERIFY(!a.changesAt(6));
        QVERIFY(!a.changesAt(-1));
        QCOMPARE(a.exposureStart(3), 2);
        QCOMPARE(a.exposureEnd(3), 4);
        QCOMPARE(a.exposureStart(0), 0);
        QCOMPARE(a.exposureEnd(5), 6);
        const auto runs = a.exposures();
        QCOMPARE(runs.size(), size_t(3));
        QCOMPARE(runs[1].first, 2);
        QCOMPARE(runs[1].length, 2);
        QCOMPARE(runs[1].cell.drawing, std::string("2"));
        QVERIFY(a.at(99).isEmpty());
    }

    void emptyCels()
    {
        const Column a = columnOf(QStringLiteral("x 1 1 x x 2"));
        QVERIFY(!a.changesAt(0)); // nothing written on an empty first row
        QVERIFY(a.changesAt(1));
        QVERIFY(a.isHeld(2));
        QVERIFY(a.changesAt(3));  // × where the cel ends
        QVERIFY(!a.changesAt(4));
        QVERIFY(!a.isHeld(4));    // no hold line under ×
        QVERIFY(a.changesAt(5));
        const auto runs = a.exposures();
        QCOMPARE(runs.size(), size_t(4));
        QVERIFY(runs[0].cell.isEmpty());
        QCOMPARE(runs[0].length, 1);
        QCOMPARE(runs[2].first, 3);
        QCOMPARE(runs[2].length, 2);
        QVERIFY(runs[2].cell.isEmpty());
    }

    void aTickDoesNotBreakAHold()
    {
        const Column a = columnOf(QStringLiteral("1 1/o 1 2"));
        QVERIFY(a.isHeld(1));
        QCOMPARE(a.exposureEnd(0), 3);
        QCOMPARE(a.exposures().size(), size_t(2));
    }

    void durationLabels_data()
    {
        QTest::addColumn<int>("frames");
        QTest::addColumn<int>("fps");
        QTest::addColumn<QString>("label");
        QTest::newRow("1+12") << 36 << 24 << QStringLiteral("1+12");
        QTest::newRow("2 s") << 48 << 24 << QStringLiteral("2+0");
        QTest::newRow("frames only") << 5 << 24 << QStringLiteral("0+5");
        QTest::newRow("nothing") << 0 << 24 << QStringLiteral("0+0");
        QTest::newRow("6 s sheet") << 144 << 24 << QStringLiteral("6+0");
        QTest::newRow("30 fps") << 45 << 30 << QStringLiteral("1+15");
    }
    void durationLabels()
    {
        QFETCH(int, frames);
        QFETCH(int, fps);
        QFETCH(QString, label);
        QCOMPARE(QString::fromStdString(durationLabel(frames, fps)), label);
        QCOMPARE(parseDurationLabel(label.toStdString(), fps).value_or(-1), frames);
    }

    // Rows count from 1 as on paper: row N is frame index N-1 and its label is
    // the time through that row, so the last row of a 1+12 cut reads 1+12.
    void frameLabels_data()
    {
        QTest::addColumn<int>("frameIndex");
        QTest::addColumn<QString>("label");
        QTest::addColumn<bool>("endsSecond");
        QTest::newRow("first row") << 0 << QStringLiteral("0+1") << false;
        QTest::newRow("row 24") << 23 << QStringLiteral("1+0") << true;
        QTest::newRow("row 25") << 24 << QStringLiteral("1+1") << false;
        QTest::newRow("row 36") << 35 << QStringLiteral("1+12") << false;
        QTest::newRow("row 37") << 36 << QStringLiteral("1+13") << false;
        QTest::newRow("row 48") << 47 << QStringLiteral("2+0") << true;
    }
    void frameLabels()
    {
        QFETCH(int, frameIndex);
        QFETCH(QString, label);
        QFETCH(bool, endsSecond);
        QCOMPARE(QString::fromStdString(frameLabel(frameIndex, 24)), label);
        QCOMPARE(ib::endsSecond(frameIndex, 24), endsSecond);
        QCOMPARE(sheetRowNumber(frameIndex), frameIndex + 1);
    }

    void parseLabels_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("frames"); // -1: rejected
        QTest::newRow("plain frames") << QStringLiteral("36") << 36;
        QTest::newRow("spaces") << QStringLiteral(" 1+1 ") << 25;
        QTest::newRow("frames past the second") << QStringLiteral("0+24") << -1;
        QTest::newRow("words") << QStringLiteral("one") << -1;
        QTest::newRow("empty") << QString() << -1;
        QTest::newRow("no frames") << QStringLiteral("1+") << -1;
        QTest::newRow("negative") << QStringLiteral("-3") << -1;
        QTest::newRow("too long") << QStringLiteral("5000+0") << -1;
    }
    void parseLabels()
    {
        QFETCH(QString, text);
        QFETCH(int, frames);
        QCOMPARE(parseDurationLabel(text.toStdString(), 24).value_or(-1), frames);
    }

    void names()
    {
        QCOMPARE(columnName(0), std::string("A"));
        QCOMPARE(columnName(25), std::string("Z"));
        QCOMPARE(columnName(26), std::string("AA"));
        QCOMPARE(columnName(27), std::string("AB"));
        QCOMPARE(columnName(103), std::string("CZ"));
        QCOMPARE(drawingIdForIndex(0), std::string("1"));
        QCOMPARE(drawingIndexForId("3"), 2);
        QCOMPARE(drawingIndexForId("003"), 2);
        QCOMPARE(drawingIndexForId("3a"), -1);
        QCOMPARE(drawingIndexForId("0"), -1);
        QCOMPARE(drawingIndexForId(""), -1);
        QCOMPARE(drawingIndexForId("99999999999"), -1);
        QCOMPARE(generatedDrawingName("1", 0.25), std::string("1a"));
        QCOMPARE(generatedDrawingName("1", 0.5), std::string("1b"));
        QCOMPARE(generatedDrawingName("1", 0.75), std::string("1c"));
        QCOMPARE(generatedDrawingName("12", 0.5, 1), std::string("12e"));
        QCOMPARE(generatedDrawingName("1", 0.75, 7), std::string("1x"));
        QCOMPARE(generatedDrawingName("1", 0.5, 8, "9"), std::string("1-9b"));
    }

    void resultTiming_data()
    {
        QTest::addColumn<int>("factor");
        QTest::addColumn<QString>("sheet");
        QTest::addColumn<QString>("expected");
        // Unmarked sheets: inbetweens inserted between different drawings.
        QTest::newRow("ones x2") << 2 << QStringLiteral("1 2 3") << QStringLiteral("1 1b 2 2b 3");
        QTest::newRow("ones x4") << 4 << QStringLiteral("1 2 3") << QStringLiteral("1 1a 1b 1c 2 2a 2b 2c 3");
        QTest::newRow("twos x2") << 2 << QStringLiteral("1 1 2 2 3 3") << QStringLiteral("1 1 1b 2 2 2b 3 3");
        QTest::newRow("twos x4") << 4 << QStringLiteral("1 1 2 2") << QStringLiteral("1 1 1a 1b 1c 2 2");
        QTest::newRow("threes x4") << 4 << QStringLiteral("1 1 1 2 2 2") << QStringLiteral("1 1 1 1a 1b 1c 2 2 2");
        QTest::newRow("long hold stays") << 2 << QStringLiteral("1 1 1 1 2") << QStringLiteral("1 1 1 1 1b 2");
        QTest::newRow("only a hold") << 4 << QStringLiteral("1 1 1") << QStringLiteral("1 1 1");
        QTest::newRow("no inbetween across x") << 2 << QStringLiteral("1 x 2") << QStringLiteral("1 x 2");
        QTest::newRow("into x") << 2 << QStringLiteral("1 2 x") << QStringLiteral("1 1b 2 x");
        QTest::newRow("marks stay on their frame") << 2 << QStringLiteral("1/k 1/t2 2") << QStringLiteral("1/k 1/t2 1b 2");
        // 1 leads to 2 and later to 3: the second pair gets the next letters.
        QTest::newRow("two successors") << 2 << QStringLiteral("1 2 1 3") << QStringLiteral("1 1b 2 2b 1 1e 3");
        // A hand-drawn 1b exists: names for 1 skip to d/e/f.
        QTest::newRow("name taken") << 2 << QStringLiteral("1 1b 2") << QStringLiteral("1 1e 1b 1bb 2");
        // Marked sheets: inbetweens exactly at the ○, the duration unchanged.
        QTest::newRow("one tick x2") << 2 << QStringLiteral("1 1 1/o 1 2 2") << QStringLiteral("1 1 1b 1b 2 2");
        QTest::newRow("one tick x4") << 4 << QStringLiteral("1 1 1/o 1 2 2") << QStringLiteral("1 1 1b 1b 2 2");
        // 1 at 0, ○ at 2 and 4, 3 at 6: 2/6 → 1/4, 4/6 → 3/4.
        QTest::newRow("two ticks") << 4 << QStringLiteral("1 1 1/o 1 1/o 1 3 3") << QStringLiteral("1 1 1a 1a 1c 1c 3 3");
        QTest::newRow("three ticks") << 2 << QStringLiteral("1 1/o 1/o 1/o 2") << QStringLiteral("1 1a 1b 1c 2");
        QTest::newRow("tick with nothing after") << 4 << QStringLiteral("1 1/o 1") << QStringLiteral("1 1/o 1");
        QTest::newRow("tick before x") << 4 << QStringLiteral("1 1/o x 2") << QStringLiteral("1 1/o x 2");
        // Marked sheets get no inserted frames, even where there is no ○.
        QTest::newRow("tick on a drawing") << 2 << QStringLiteral("1 2/o 2 3") << QStringLiteral("1 2/o 2 3");
        QTest::newRow("tick keeps the other marks") << 4 << QStringLiteral("1 1/o 1/t2 2") << QStringLiteral("1 1a 1a/t2 2");
        QTest::newRow("black tick is not a request") << 2 << QStringLiteral("1 1/t2 2") << QStringLiteral("1 1/t2 1b 2");
    }
    void resultTiming()
    {
        QFETCH(int, factor);
        QFETCH(QString, sheet);
        QFETCH(QString, expected);
        const Timesheet input = sheetOf({sheet});
        auto result = resultTimesheet(input, factor);
        QVERIFY2(result.ok(), result.status().message.c_str());
        QCOMPARE(textOf(result->columns[0]), expected);
        QCOMPARE(result->duration, int(result->columns[0].cells.size()));
        QVERIFY(result->validate().ok());
    }

    void provenance()
    {
        auto result = resultTimesheet(sheetOf({QStringLiteral("1 1 2 2")}), 4);
        QVERIFY(result.ok());
        const Column &a = result->columns[0];
        QVERIFY(!a.cells[1].isGenerated());
        const Cell &quarter = a.cells[2];
        QVERIFY(quarter.isGenerated());
        QCOMPARE(quarter.drawing, std::string("1a"));
        QCOMPARE(quarter.from, std::string("1"));
        QCOMPARE(quarter.to, std::string("2"));
        QCOMPARE(quarter.fraction, 0.25);
        QCOMPARE(a.cells[4].fraction, 0.75);
        QVERIFY(a.changesAt(2) && a.changesAt(3) && a.changesAt(4) && a.changesAt(5));
    }

    void columnsStayInSync()
    {
        // A changes at frame 1, B at frame 2: one insertion each, and the
        // other column holds its drawing over it.
        const Timesheet input = sheetOf({QStringLiteral("1 2 2"), QStringLiteral("1 1 2")});
        auto result = resultTimesheet(input, 2);
        QVERIFY(result.ok());
        QCOMPARE(result->duration, 5);
        QCOMPARE(textOf(result->columns[0]), QStringLiteral("1 1b 2 2 2"));
        QCOMPARE(textOf(result->columns[1]), QStringLiteral("1 1 1 1b 2"));
        QCOMPARE(result->columns[1].name, std::string("B"));
    }

    void aResultIsNotInbetweenedAgain()
    {
        auto once = resultTimesheet(sheetOf({QStringLiteral("1 2")}), 2);
        QVERIFY(once.ok());
        auto twice = resultTimesheet(*once, 2);
        QVERIFY(twice.ok());
        QCOMPARE(textOf(twice->columns[0]), QStringLiteral("1 1b 2"));
    }

    void keptXdtsFieldsFollowInsertedFrames()
    {
        // A dialogue field with entries at frames 0, 1, 2 and 3 (the end) on
        // a sheet on ones: ×2 puts frames 0, 1, 2 at 0, 2, 4, the end at 5.
        Timesheet sheet = sheetOf({QStringLiteral("1 2 3")});
        QJsonArray frames;
        for (int f : {0, 1, 2, 3, -1})
            frames.append(QJsonObject{{QStringLiteral("frame"), f}});
        QJsonObject track{{QStringLiteral("trackNo"), 0}, {QStringLiteral("frames"), frames}};
        QJsonObject field{{QStringLiteral("fieldId"), 3}, {QStringLiteral("tracks"), QJsonArray{track}}};
        sheet.xdtsExtras[QStringLiteral("fields")] = QJsonArray{field};
        auto result = resultTimesheet(sheet, 2);
        QVERIFY(result.ok());
        const QJsonArray moved = result->xdtsExtras[QStringLiteral("fields")].toArray()[0].toObject()[QStringLiteral("tracks")]
                                     .toArray()[0].toObject()[QStringLiteral("frames")].toArray();
        QCOMPARE(moved.size(), 5);
        const int expected[] = {0, 2, 4, 5, -1};
        for (int i = 0; i < 5; ++i)
            QCOMPARE(moved[i].toObject()[QStringLiteral("frame")].toInt(), expected[i]);
    }

    void pairs()
    {
        auto ones = inbetweenPairs(sheetOf({QStringLiteral("1 1 2 2 3 3")}), 4);
        QVERIFY(ones.ok());
        QCOMPARE(ones->size(), size_t(2));
        QCOMPARE((*ones)[0].column, 0);
        QCOMPARE((*ones)[0].from, std::string("1"));
        QCOMPARE((*ones)[0].to, std::string("2"));
        QCOMPARE((*ones)[0].fractions, (std::vector<double>{0.25, 0.5, 0.75}));
        QCOMPARE((*ones)[0].names, (std::vector<std::string>{"1a", "1b", "1c"}));
        QCOMPARE((*ones)[1].from, std::string("2"));
        QCOMPARE((*ones)[1].names, (std::vector<std::string>{"2a", "2b", "2c"}));

        // A cycle repeats pairs: each is generated once.
        auto cycle = inbetweenPairs(sheetOf({QStringLiteral("1 2 1 2")}), 2);
        QVERIFY(cycle.ok());
        QCOMPARE(cycle->size(), size_t(2));
        QCOMPARE((*cycle)[0].names, (std::vector<std::string>{"1b"}));
        QCOMPARE((*cycle)[1].from, std::string("2"));
        QCOMPARE((*cycle)[1].to, std::string("1"));

        auto ticks = inbetweenPairs(sheetOf({QStringLiteral("1 1 1/o 1 1/o 1 3 3")}), 2);
        QVERIFY(ticks.ok());
        QCOMPARE(ticks->size(), size_t(1));
        QCOMPARE((*ticks)[0].to, std::string("3"));
        QCOMPARE((*ticks)[0].fractions, (std::vector<double>{0.25, 0.75}));
        QCOMPARE((*ticks)[0].names, (std::vector<std::string>{"1a", "1c"}));

        auto second = inbetweenPairs(sheetOf({QStringLiteral("1 1"), QStringLiteral("4 5")}), 2);
        QVERIFY(second.ok());
        QCOMPARE(second->size(), size_t(1));
        QCOMPARE((*second)[0].column, 1);

        auto hold = inbetweenPairs(sheetOf({QStringLiteral("1 1 1")}), 2);
        QVERIFY(hold.ok());
        QVERIFY(hold->empty());
    }

    void badRequests()
    {
        auto three = resultTimesheet(Timesheet::onRhythm(3, 1), 3);
        QVERIFY(!three.ok());
        QCOMPARE(three.status().code, StatusCode::UsageError);
        QVERIFY(!inbetweenPairs(Timesheet::onRhythm(3, 1), 1).ok());

        // 60000 drawings on ones, ×2: 119999 frames, over the limit.
        auto tooLong = resultTimesheet(Timesheet::onRhythm(60000, 1), 2);
        QVERIFY(!tooLong.ok());
        QVERIFY(tooLong.status().message.find("100000") != std::string::npos);

        Timesheet broken = Timesheet::onRhythm(3, 1);
        broken.duration = 4; // the column still has 3 cells
        QVERIFY(!broken.validate().ok());
        QVERIFY(!resultTimesheet(broken, 2).ok());
        Timesheet badFps = Timesheet::onRhythm(3, 1);
        badFps.fps = 0;
        QVERIFY(!badFps.validate().ok());
    }

    void editing()
    {
        Timesheet sheet = sheetOf({QStringLiteral("1 2/o")});
        sheet.resize(4);
        QCOMPARE(sheet.duration, 4);
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("1 2/o 2 2"));
        Column &b = sheet.addColumn();
        QCOMPARE(b.name, std::string("B"));
        QCOMPARE(textOf(b), QStringLiteral("x x x x"));
        sheet.resize(1);
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("1"));
        QVERIFY(sheet.validate().ok());
        QVERIFY(!sheet.hasTicks());
    }

    // Marking ○ on a sheet by hand: where it is accepted, what it asks for,
    // and that a second toggle takes it away again.
    void markingInbetweens_data()
    {
        QTest::addColumn<QString>("sheet");
        QTest::addColumn<int>("frame");
        QTest::addColumn<QString>("marked"); // "" where refused
        QTest::addColumn<double>("fraction");
        QTest::addColumn<QString>("words");  // part of the refusal
        // On threes: 1 at 0, 2 at 3; frame 1 is 1/3 → 1/4, frame 2 is 2/3 → 3/4.
        QTest::newRow("a third of the way") << QStringLiteral("1 1 1 2 2 2") << 1 << QStringLiteral("1 1/o 1 2 2 2") << 0.25 << QString();
        QTest::newRow("two thirds") << QStringLiteral("1 1 1 2 2 2") << 2 << QStringLiteral("1 1 1/o 2 2 2") << 0.75 << QString();
        QTest::newRow("on twos, halfway") << QStringLiteral("1 1 2 2") << 1 << QStringLiteral("1 1/o 2 2") << 0.5 << QString();
        QTest::newRow("black tick replaced") << QStringLiteral("1 1/t2 2") << 1 << QStringLiteral("1 1/o 2") << 0.5 << QString();
        QTest::newRow("first frame of a drawing") << QStringLiteral("1 1 2 2") << 2 << QString() << 0.0 << QStringLiteral("Frame 3 of column A: drawing 2 starts here");
        QTest::newRow("held to the end") << QStringLiteral("1 1 2 2") << 3 << QString() << 0.0 << QStringLiteral("no other drawing follows drawing 2");
        QTest::newRow("held up to an empty cel") << QStringLiteral("1 1 x 2") << 1 << QString() << 0.0 << QStringLiteral("no other drawing follows drawing 1");
        QTest::newRow("empty cel") << QStringLiteral("1 x x 2") << 2 << QString() << 0.0 << QStringLiteral("an empty cel");
        QTest::newRow("outside") << QStringLiteral("1 1 2") << 3 << QString() << 0.0 << QStringLiteral("outside the sheet");
    }
    // The quarter a fraction goes to: a ○ at 1/3 of a hold gives 1/4, at 2/3 gives 3/4.
    void quarterOfAFraction()
    {
        QCOMPARE(quarterOf(0.25), 1);
        QCOMPARE(quarterOf(0.5), 2);
        QCOMPARE(quarterOf(0.75), 3);
        QCOMPARE(quarterOf(1.0 / 3), 1);
        QCOMPARE(quarterOf(2.0 / 3), 3);
        QCOMPARE(quarterOf(0.05), 1);
        QCOMPARE(quarterOf(0.99), 3);
    }

    void markingInbetweens()
    {
        QFETCH(QString, sheet);
        QFETCH(int, frame);
        QFETCH(QString, marked);
        QFETCH(double, fraction);
        QFETCH(QString, words);
        Timesheet s = sheetOf({sheet});
        const Result<MarkTarget> target = inbetweenMarkTarget(s, 0, frame);
        const Status toggled = toggleInbetweenMark(s, 0, frame);
        if (marked.isEmpty()) {
            QVERIFY(!target.ok());
            QVERIFY(!toggled.ok());
            QVERIFY2(QString::fromStdString(toggled.message).contains(words), toggled.message.c_str());
            QCOMPARE(textOf(s.columns[0]), sheet); // unchanged
            return;
        }
        QVERIFY2(toggled.ok(), toggled.message.c_str());
        QCOMPARE(textOf(s.columns[0]), marked);
        QCOMPARE(target->fraction, fraction);
        // resultTimesheet() puts that very inbetween there.
        const auto result = resultTimesheet(s, 2);
        QVERIFY(result.ok());
        const Cell &placed = result->columns[0].cells[size_t(frame)];
        QCOMPARE(placed.from, target->from);
        QCOMPARE(placed.to, target->to);
        QCOMPARE(placed.fraction, fraction);
        // Toggled again: the ○ is gone, whatever was there before.
        QVERIFY(toggleInbetweenMark(s, 0, frame).ok());
        QCOMPARE(s.columns[0].cells[size_t(frame)].mark, CellMark::None);
        QVERIFY(!s.hasTicks());
    }

    void markingNeedsAColumn()
    {
        Timesheet s = sheetOf({QStringLiteral("1 1 2")});
        const Status status = toggleInbetweenMark(s, 1, 1);
        QVERIFY(!status.ok());
        QVERIFY2(QString::fromStdString(status.message).contains(QStringLiteral("no column 2")), status.message.c_str());
    }
};

QTEST_GUILESS_MAIN(TestTimesheet)
#include "tst_timesheet.moc"
