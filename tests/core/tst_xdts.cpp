// XDTS reading and writing: the example of REFERENCE.md, round trips,
// CLIP STUDIO's negative frames, and hostile files. Expected cells are
// worked out by hand from the files' text.

#include "timing/Xdts.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace ib;

namespace {

const char *const kReferenceExample =
    "exchangeDigitalTimeSheet Save Data\n"
    "{\"header\":{\"cut\":\"12\",\"scene\":\"1\"},\"timeTables\":[{\"name\":\"c012\",\n"
    " \"duration\":24,\"fields\":[{\"fieldId\":0,\"tracks\":[{\"trackNo\":0,\"frames\":[\n"
    " {\"frame\":0,\"data\":[{\"id\":0,\"values\":[\"1\"]}]},\n"
    " {\"frame\":2,\"data\":[{\"id\":0,\"values\":[\"2\"]}]},\n"
    " {\"frame\":4,\"data\":[{\"id\":0,\"values\":[\"3\"]}]},\n"
    " {\"frame\":6,\"data\":[{\"id\":0,\"values\":[\"SYMBOL_NULL_CELL\"]}]}]}]}],\n"
    " \"timeTableHeaders\":[{\"fieldId\":0,\"names\":[\"A\"]}]}],\"version\":5}\n";

// An XDTS file with one cell track whose frames are given as JSON text.
QByteArray withFrames(int duration, const char *frames, const char *names = "[\"A\"]")
{
    return QByteArray("exchangeDigitalTimeSheet Save Data\n{\"timeTables\":[{\"name\":\"t\",\"duration\":")
        + QByteArray::number(duration) + ",\"fields\":[{\"fieldId\":0,\"tracks\":[{\"trackNo\":0,\"frames\":[" + frames
        + "]}]}],\"timeTableHeaders\":[{\"fieldId\":0,\"names\":" + names + "}]}],\"version\":5}";
}

QByteArray entry(int frame, const char *values)
{
    return "{\"frame\":" + QByteArray::number(frame) + ",\"data\":[{\"id\":0,\"values\":[" + values + "]}]}";
}

// Drawing ids of a column, "x" for empty, "/o" ○, "/t2" ●, "/k" keyframe.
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
        if (cell.referenceFrame)
            token += QStringLiteral("/r");
        tokens << token;
    }
    return tokens.join(QLatin1Char(' '));
}

Timesheet parseOk(const QByteArray &bytes)
{
    auto sheet = parseXdts(bytes, "test.xdts");
    if (!sheet.ok())
        qFatal("%s", sheet.status().message.c_str());
    return *sheet;
}

QJsonObject jsonOfFile(const QByteArray &bytes)
{
    const qsizetype newline = bytes.indexOf('\n');
    return QJsonDocument::fromJson(bytes.mid(newline + 1)).object();
}

QByteArray nested(int depth)
{
    return QByteArray(depth, '[') + QByteArray(depth, ']');
}

} // namespace

class TestXdts : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void referenceExample()
    {
        const Timesheet sheet = parseOk(kReferenceExample);
        QCOMPARE(sheet.duration, 24);
        QCOMPARE(sheet.fps, 24);
        QCOMPARE(sheet.name, std::string("c012"));
        QCOMPARE(sheet.columns.size(), size_t(1));
        QCOMPARE(sheet.columns[0].name, std::string("A"));
        QCOMPARE(textOf(sheet.columns[0]),
                 QStringLiteral("1 1 2 2 3 3 x x x x x x x x x x x x x x x x x x"));
    }

    void writesTheReferenceExampleBack()
    {
        auto bytes = xdtsBytes(parseOk(kReferenceExample));
        QVERIFY(bytes.ok());
        QVERIFY(bytes->startsWith("exchangeDigitalTimeSheet Save Data\n{"));
        const QJsonObject root = jsonOfFile(*bytes);
        QCOMPARE(root[QStringLiteral("version")].toInt(), 5);
        QCOMPARE(root[QStringLiteral("header")].toObject()[QStringLiteral("cut")].toString(), QStringLiteral("12"));
        const QJsonObject table = root[QStringLiteral("timeTables")].toArray()[0].toObject();
        QCOMPARE(table[QStringLiteral("name")].toString(), QStringLiteral("c012"));
        QCOMPARE(table[QStringLiteral("duration")].toInt(), 24);
        const QJsonArray frames = table[QStringLiteral("fields")].toArray()[0].toObject()[QStringLiteral("tracks")]
                                      .toArray()[0].toObject()[QStringLiteral("frames")].toArray();
        // Only the changes: 1 at 0, 2 at 2, 3 at 4, × at 6.
        QCOMPARE(frames.size(), 4);
        const int expectedFrames[] = {0, 2, 4, 6};
        const char *expectedValues[] = {"1", "2", "3", "SYMBOL_NULL_CELL"};
        for (int i = 0; i < 4; ++i) {
            const QJsonObject e = frames[i].toObject();
            QCOMPARE(e[QStringLiteral("frame")].toInt(), expectedFrames[i]);
            const QJsonObject data = e[QStringLiteral("data")].toArray()[0].toObject();
            QCOMPARE(data[QStringLiteral("id")].toInt(), 0);
            QCOMPARE(data[QStringLiteral("values")].toArray(), QJsonArray{QString::fromLatin1(expectedValues[i])});
        }
        QCOMPARE(table[QStringLiteral("timeTableHeaders")].toArray()[0].toObject()[QStringLiteral("names")].toArray(),
                 QJsonArray{QStringLiteral("A")});
    }

    void roundTrip_data()
    {
        QTest::addColumn<QByteArray>("file");
        QTest::newRow("reference example") << QByteArray(kReferenceExample);
        QTest::newRow("ticks and holds") << withFrames(8, (entry(0, "\"1\"") + "," + entry(2, "\"SYMBOL_TICK_1\"") + ","
                                                           + entry(4, "\"SYMBOL_TICK_2\"") + "," + entry(6, "\"3a\""))
                                                              .constData());
        QTest::newRow("starts empty") << withFrames(5, (entry(0, "\"SYMBOL_NULL_CELL\"") + "," + entry(2, "\"7\"")).constData());
    }
    void roundTrip()
    {
        QFETCH(QByteArray, file);
        const Timesheet first = parseOk(file);
        auto written = xdtsBytes(first);
        QVERIFY(written.ok());
        const Timesheet second = parseOk(*written);
        QCOMPARE(second.duration, first.duration);
        QCOMPARE(second.name, first.name);
        QCOMPARE(second.columns.size(), first.columns.size());
        for (size_t c = 0; c < first.columns.size(); ++c) {
            QCOMPARE(second.columns[c].name, first.columns[c].name);
            QCOMPARE(textOf(second.columns[c]), textOf(first.columns[c]));
        }
        // Writing again gives the same bytes.
        auto again = xdtsBytes(second);
        QVERIFY(again.ok());
        QCOMPARE(*again, *written);
    }

    // The sheet a cut folder carries: the first .xdts in natural order,
    // whatever the extension's case; hidden files and folders are not sheets.
    void timesheetOfACutFolder()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::filesystem::path folder = dir.path().toStdString();
        QVERIFY(findTimesheet(folder).empty());
        for (const char *name : {"sheet10.xdts", "sheet2.XDTS", ".a.xdts", "a.txt", "0001.png"}) {
            QFile f(QString::fromStdString((folder / name).string()));
            QVERIFY(f.open(QIODevice::WriteOnly));
        }
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("a.xdts")));
        QCOMPARE(findTimesheet(folder).filename().string(), std::string("sheet2.XDTS"));
        QVERIFY(QFile::remove(dir.filePath(QStringLiteral("sheet2.XDTS"))));
        QCOMPARE(findTimesheet(folder).filename().string(), std::string("sheet10.xdts"));
        QVERIFY(findTimesheet(folder / "missing").empty());
    }

    void roundTripOfABuiltSheet()
    {
        Timesheet sheet = Timesheet::onRhythm(3, 2);
        sheet.name = "c005";
        sheet.resize(8);
        sheet.columns[0].cells[7] = Cell(); // × on the last frame
        sheet.columns[0].cells[1].mark = CellMark::Tick1;
        sheet.columns[0].cells[2].keyframe = true;
        sheet.columns[0].cells[3].referenceFrame = true; // on a held frame
        Column &b = sheet.addColumn();
        b.cells[3] = Cell::ofDrawing("12");
        b.cells[4] = Cell::ofDrawing("12");
        b.cells[5].mark = CellMark::Tick2; // ● on an empty cel
        sheet.addColumn("BG"); // an empty column keeps its place and name

        auto bytes = xdtsBytes(sheet);
        QVERIFY(bytes.ok());
        QCOMPARE(jsonOfFile(*bytes)[QStringLiteral("subversion")].toString(), QStringLiteral("p1"));
        const Timesheet back = parseOk(*bytes);
        QCOMPARE(back.name, std::string("c005"));
        QCOMPARE(back.duration, 8);
        QCOMPARE(back.columns.size(), size_t(3));
        QCOMPARE(textOf(back.columns[0]), QStringLiteral("1 1/o 2/k 2/r 3 3 3 x"));
        QCOMPARE(textOf(back.columns[1]), QStringLiteral("x x x 12 12 x/t2 x x"));
        QCOMPARE(back.columns[1].name, std::string("B"));
        QCOMPARE(back.columns[2].name, std::string("BG"));
        QCOMPARE(textOf(back.columns[2]), QStringLiteral("x x x x x x x x"));
    }

    void negativeFramesSetTheInitialCell()
    {
        // -3 sets 5, -1 sets 6 (the later one wins), 6 holds until frame 3.
        const Timesheet sheet = parseOk(withFrames(5, (entry(-3, "\"5\"") + "," + entry(-1, "\"6\"") + ","
                                                       + entry(-2, "\"SYMBOL_TICK_1\"") + "," + entry(3, "\"7\""))
                                                          .constData()));
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("6 6 6 7 7"));
        // An entry at frame 0 overrides the initial cell.
        const Timesheet overridden = parseOk(withFrames(3, (entry(-1, "\"5\"") + "," + entry(0, "\"8\"")).constData()));
        QCOMPARE(textOf(overridden.columns[0]), QStringLiteral("8 8 8"));
    }

    void symbols()
    {
        // ○ on a held frame keeps the drawing; the hyphen continues; a ○
        // before any drawing marks an empty cel.
        const Timesheet sheet = parseOk(withFrames(7, (entry(0, "\"SYMBOL_TICK_1\"") + "," + entry(1, "\"4\"") + ","
                                                       + entry(3, "\"SYMBOL_TICK_1\"") + "," + entry(4, "\"SYMBOL_HYPHEN\"") + ","
                                                       + entry(5, "\"SYMBOL_NULL_CELL\""))
                                                          .constData()));
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("x/o 4 4 4/o 4 x x"));
        QVERIFY(sheet.hasTicks());
    }

    void entriesOutOfOrderAndPastTheEnd()
    {
        const Timesheet sheet = parseOk(withFrames(4, (entry(2, "\"2\"") + "," + entry(0, "\"1\"") + "," + entry(4, "\"9\"") + ","
                                                       + entry(90, "\"9\""))
                                                          .constData()));
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("1 1 2 2"));
    }

    void optionsAndEmptyValues()
    {
        const Timesheet sheet = parseOk(withFrames(
            3, "{\"frame\":0,\"data\":[{\"id\":0,\"values\":[\"1\"],\"options\":[\"OPTION_KEYFRAME\",\"OPTION_SOMETHING\"]}]},"
               "{\"frame\":2,\"data\":[{\"id\":0,\"values\":[]}]}"));
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("1/k 1 x"));
    }

    void columnNamesAndMissingTracks()
    {
        // Track 1 only, two names: column A stays empty.
        const QByteArray file = "exchangeDigitalTimeSheet Save Data\r\n{\"timeTables\":[{\"duration\":2,\"fields\":[{\"fieldId\":0,"
                                "\"tracks\":[{\"trackNo\":1,\"frames\":[" + entry(0, "\"1\"") + "]}]}],"
                                "\"timeTableHeaders\":[{\"fieldId\":0,\"names\":[\"BOOK\",\"A\"]}]}]}";
        const Timesheet sheet = parseOk(file);
        QCOMPARE(sheet.columns.size(), size_t(2));
        QCOMPARE(sheet.columns[0].name, std::string("BOOK"));
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("x x"));
        QCOMPARE(textOf(sheet.columns[1]), QStringLiteral("1 1"));
        // No names at all: A, B.
        const QByteArray unnamed = "exchangeDigitalTimeSheet Save Data\n{\"timeTables\":[{\"duration\":1,\"fields\":[{\"fieldId\":0,"
                                   "\"tracks\":[{\"trackNo\":1,\"frames\":[" + entry(0, "\"1\"") + "]}]}]}]}";
        const Timesheet plain = parseOk(unnamed);
        QCOMPARE(plain.columns[0].name, std::string("A"));
        QCOMPARE(plain.columns[1].name, std::string("B"));
    }

    void otherFieldsSurvive()
    {
        const QJsonObject dialogue = QJsonDocument::fromJson(
            "{\"fieldId\":3,\"tracks\":[{\"trackNo\":0,\"frames\":[{\"frame\":0,\"data\":[{\"id\":0,\"values\":[\"Hey\"]}]},"
            "{\"frame\":1,\"data\":[{\"id\":0,\"values\":[\"SYMBOL_HYPHEN\"]}]}]}]}").object();
        const QJsonObject camera = QJsonDocument::fromJson(
            "{\"fieldId\":5,\"tracks\":[{\"trackNo\":0,\"frames\":[{\"frame\":0,\"data\":[{\"id\":0,\"values\":[\"PAN\"]}]}]}]}")
            .object();
        QJsonObject cell = QJsonDocument::fromJson(
            "{\"fieldId\":0,\"tracks\":[{\"trackNo\":0,\"frames\":[{\"frame\":0,\"data\":[{\"id\":0,\"values\":[\"1\"]}]}]}]}")
            .object();
        QJsonObject table;
        table[QStringLiteral("name")] = QStringLiteral("c1");
        table[QStringLiteral("duration")] = 3;
        table[QStringLiteral("fields")] = QJsonArray{dialogue, cell, camera};
        const QJsonObject dialogueHeader{{QStringLiteral("fieldId"), 3}, {QStringLiteral("names"), QJsonArray{QStringLiteral("S1")}}};
        table[QStringLiteral("timeTableHeaders")] = QJsonArray{
            QJsonObject{{QStringLiteral("fieldId"), 0}, {QStringLiteral("names"), QJsonArray{QStringLiteral("A")}}}, dialogueHeader};
        table[QStringLiteral("operatorName")] = QStringLiteral("someone");
        QJsonObject second{{QStringLiteral("name"), QStringLiteral("page 2")}, {QStringLiteral("duration"), 10}};
        QJsonObject root;
        root[QStringLiteral("timeTables")] = QJsonArray{table, second};
        root[QStringLiteral("version")] = 5;
        root[QStringLiteral("subversion")] = QStringLiteral("p1");
        root[QStringLiteral("future")] = QJsonObject{{QStringLiteral("k"), QJsonDocument::fromJson(nested(20)).array()}};
        const QByteArray file = QByteArray("exchangeDigitalTimeSheet Save Data\n") + QJsonDocument(root).toJson();

        const Timesheet sheet = parseOk(file);
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("1 1 1"));
        auto bytes = xdtsBytes(sheet);
        QVERIFY(bytes.ok());
        const QJsonObject out = jsonOfFile(*bytes);
        QCOMPARE(out[QStringLiteral("subversion")].toString(), QStringLiteral("p1"));
        QCOMPARE(out[QStringLiteral("future")], root[QStringLiteral("future")]);
        const QJsonArray tables = out[QStringLiteral("timeTables")].toArray();
        QCOMPARE(tables.size(), 2);
        QCOMPARE(tables[1].toObject(), second);
        const QJsonObject first = tables[0].toObject();
        QCOMPARE(first[QStringLiteral("operatorName")].toString(), QStringLiteral("someone"));
        const QJsonArray fields = first[QStringLiteral("fields")].toArray();
        QCOMPARE(fields.size(), 3);
        QCOMPARE(fields[0].toObject()[QStringLiteral("fieldId")].toInt(), 0);
        QCOMPARE(fields[1].toObject(), dialogue);
        QCOMPARE(fields[2].toObject(), camera);
        QCOMPARE(first[QStringLiteral("timeTableHeaders")].toArray()[1].toObject(), dialogueHeader);
    }

    void byteOrderMarksInsideTheData()
    {
        // Found by the fuzzer: Qt's parser drops a raw U+FEFF at the start of a
        // string and cannot find a key that starts with one, so a sheet kept
        // such a key as an unknown extra and wrote a second "timeTableHeaders"
        // that broke the next reading. The marks are now dropped on reading:
        // the BOM-prefixed key below is the cell header, raw and escaped marks
        // vanish from drawing names, and the sheet reads back the same.
        const QByteArray bom("\xEF\xBB\xBF");
        const QByteArray file = "exchangeDigitalTimeSheet Save Data\n{\"timeTables\":[{\"duration\":3,\"fields\":[{\"fieldId\":0,"
                                "\"tracks\":[{\"trackNo\":0,\"frames\":[" + entry(0, "\"\\ufeff1\"") + "," + entry(1, "\"2" + bom + "\"") + "]}]}],"
                                "\"" + bom + "timeTableHeaders\":[{\"fieldId\":0,\"names\":[\"" + bom + "BOOK\"]}]}]}";
        const Timesheet sheet = parseOk(file);
        QCOMPARE(sheet.columns.size(), size_t(1));
        QCOMPARE(sheet.columns[0].name, std::string("BOOK"));
        QCOMPARE(textOf(sheet.columns[0]), QStringLiteral("1 2 2"));
        auto bytes = xdtsBytes(sheet);
        QVERIFY(bytes.ok());
        QVERIFY(!bytes->contains(bom));
        const Timesheet again = parseOk(*bytes);
        QCOMPARE(again.columns[0].name, std::string("BOOK"));
        QCOMPARE(again.columns[0].cells, sheet.columns[0].cells);
        QCOMPARE(again.duration, 3);
    }

    void hostile_data()
    {
        QTest::addColumn<QByteArray>("file");
        QTest::addColumn<QString>("message");
        const QByteArray head("exchangeDigitalTimeSheet Save Data\n");
        QTest::newRow("empty") << QByteArray() << QStringLiteral("the file is empty");
        QTest::newRow("no header line") << QByteArray("{\"timeTables\":[]}")
                                        << QStringLiteral("its first line should be “exchangeDigitalTimeSheet Save Data”");
        QTest::newRow("another header") << QByteArray("exchangeDigitalTimeSheet Save Data v2\n{}")
                                        << QStringLiteral("is not an XDTS timesheet");
        QTest::newRow("header only") << QByteArray("exchangeDigitalTimeSheet Save Data") << QStringLiteral("ends after its first line");
        QTest::newRow("truncated") << QByteArray(kReferenceExample).left(200) << QStringLiteral("damaged or truncated");
        QTest::newRow("not an object") << head + "[1,2]" << QStringLiteral("not a JSON object");
        QTest::newRow("deep nesting") << head + "{\"a\":" + nested(200000) + "}" << QStringLiteral("damaged or truncated");
        QTest::newRow("timeTables not a list") << head + "{\"timeTables\":5}" << QStringLiteral("timeTables should be a list");
        QTest::newRow("no time table") << head + "{\"timeTables\":[]}" << QStringLiteral("holds no time table");
        QTest::newRow("time table not an object") << head + "{\"timeTables\":[\"x\"]}"
                                                  << QStringLiteral("timeTables[0] should be an object");
        QTest::newRow("duration missing") << head + "{\"timeTables\":[{}]}"
                                          << QStringLiteral("timeTables[0].duration should be a whole number");
        QTest::newRow("duration text") << head + "{\"timeTables\":[{\"duration\":\"24\"}]}"
                                       << QStringLiteral("timeTables[0].duration should be a whole number");
        QTest::newRow("duration 1e12") << head + "{\"timeTables\":[{\"duration\":1e12}]}"
                                       << QStringLiteral("timeTables[0].duration is 1000000000000 frames, more than the 100000 frames supported");
        QTest::newRow("duration negative") << head + "{\"timeTables\":[{\"duration\":-5}]}"
                                           << QStringLiteral("timeTables[0].duration is -5; a duration cannot be negative");
        QTest::newRow("duration fraction") << head + "{\"timeTables\":[{\"duration\":2.5}]}"
                                           << QStringLiteral("timeTables[0].duration is 2.5, not a whole number");
        QTest::newRow("frame 2^40") << withFrames(24, entry(0, "\"1\"").replace("\"frame\":0", "\"frame\":1099511627776").constData())
                                    << QStringLiteral("timeTables[0].fields[0].tracks[0].frames[0].frame is 1099511627776, "
                                                      "outside the supported range -100000 to 100000");
        QTest::newRow("frame text") << withFrames(24, "{\"frame\":\"0\",\"data\":[]}")
                                    << QStringLiteral("frames[0].frame should be a whole number");
        QTest::newRow("trackNo 500") << head + "{\"timeTables\":[{\"duration\":1,\"fields\":[{\"fieldId\":0,\"tracks\":[{\"trackNo\":500}]}]}]}"
                                     << QStringLiteral("timeTables[0].fields[0].tracks[0].trackNo is 500, outside the supported range 0 to 103");
        QTest::newRow("trackNo negative") << head + "{\"timeTables\":[{\"duration\":1,\"fields\":[{\"fieldId\":0,\"tracks\":[{\"trackNo\":-1}]}]}]}"
                                          << QStringLiteral("trackNo is -1, outside the supported range 0 to 103");
        QTest::newRow("fields not a list") << head + "{\"timeTables\":[{\"duration\":1,\"fields\":{}}]}"
                                           << QStringLiteral("timeTables[0].fields should be a list");
        QTest::newRow("field not an object") << head + "{\"timeTables\":[{\"duration\":1,\"fields\":[7]}]}"
                                             << QStringLiteral("timeTables[0].fields[0] should be an object");
        QTest::newRow("fieldId missing") << head + "{\"timeTables\":[{\"duration\":1,\"fields\":[{}]}]}"
                                         << QStringLiteral("timeTables[0].fields[0].fieldId should be a whole number");
        QTest::newRow("tracks not a list") << head + "{\"timeTables\":[{\"duration\":1,\"fields\":[{\"fieldId\":0,\"tracks\":\"A\"}]}]}"
                                           << QStringLiteral("timeTables[0].fields[0].tracks should be a list");
        QTest::newRow("data not a list") << withFrames(4, "{\"frame\":0,\"data\":{}}")
                                         << QStringLiteral("frames[0].data should be a list");
        QTest::newRow("values not a list") << withFrames(4, "{\"frame\":0,\"data\":[{\"id\":0,\"values\":\"1\"}]}")
                                           << QStringLiteral("frames[0].data[0].values should be a list");
        QTest::newRow("value a number") << withFrames(4, entry(0, "1").constData())
                                        << QStringLiteral("frames[0].data[0].values[0] should be text");
        QTest::newRow("value too long") << withFrames(4, entry(0, ("\"" + QByteArray(300, '7') + "\"").constData()).constData())
                                        << QStringLiteral("values[0] is longer than 256 characters");
        QTest::newRow("names not a list") << withFrames(4, entry(0, "\"1\"").constData(), "\"A\"")
                                          << QStringLiteral("timeTables[0].timeTableHeaders[0].names should be a list");
        QTest::newRow("too many names") << withFrames(4, entry(0, "\"1\"").constData(),
                                                      ("[" + QByteArray("\"A\",").repeated(200) + "\"A\"]").constData())
                                        << QStringLiteral("names lists 201 columns; at most 104 are supported");
        QTest::newRow("too many cells") << withFrames(100000, entry(0, "\"1\"").constData(),
                                                      ("[" + QByteArray("\"A\",").repeated(103) + "\"A\"]").constData())
                                        << QStringLiteral("it has 104 columns of 100000 frames, more than the 1000000 cells supported");
        QTest::newRow("version text") << head + "{\"timeTables\":[],\"version\":\"5\"}" << QStringLiteral("version should be a whole number");
        QTest::newRow("newer version") << head + "{\"timeTables\":[],\"version\":6}"
                                       << QStringLiteral("it was written in XDTS version 6, and this program reads versions up to 5");
        QTest::newRow("over 64 MB") << QByteArray(64 * 1024 * 1024 + 1, ' ') << QStringLiteral("it is larger than 64 MB");
    }
    void hostile()
    {
        QFETCH(QByteArray, file);
        QFETCH(QString, message);
        auto sheet = parseXdts(file, "/cuts/c012/hostile.xdts");
        QVERIFY(!sheet.ok());
        QCOMPARE(sheet.status().code, StatusCode::BadInput);
        const QString text = QString::fromStdString(sheet.status().message);
        QVERIFY2(text.startsWith(QStringLiteral("Cannot read the timesheet /cuts/c012/hostile.xdts: ")), qPrintable(text));
        QVERIFY2(text.contains(message), qPrintable(text));
    }

    // Nesting that the parser accepts, in keys we keep, must not crash a
    // round trip either.
    void deepButAcceptedNesting()
    {
        const QByteArray file = QByteArray("exchangeDigitalTimeSheet Save Data\n{\"x\":") + nested(500)
            + ",\"timeTables\":[{\"duration\":1}]}";
        auto sheet = parseXdts(file, "deep.xdts");
        QVERIFY2(sheet.ok(), sheet.status().message.c_str());
        auto bytes = xdtsBytes(*sheet);
        QVERIFY(bytes.ok());
        QVERIFY(parseXdts(*bytes, "deep.xdts").ok());
    }

    void byteOrderMarkIsAccepted()
    {
        const Timesheet sheet = parseOk(QByteArray("\xEF\xBB\xBF") + kReferenceExample);
        QCOMPARE(sheet.duration, 24);
    }

    void files()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::filesystem::path path = std::filesystem::path(dir.path().toStdString()) / "タイムシート c012.xdts";
        const Timesheet sheet = parseOk(kReferenceExample);
        QVERIFY(writeXdts(path, sheet).ok());
        QVERIFY(std::filesystem::exists(path));
        QVERIFY(!std::filesystem::exists(std::filesystem::path(path.string() + ".part")));
        auto back = readXdts(path);
        QVERIFY2(back.ok(), back.status().message.c_str());
        QCOMPARE(textOf(back->columns[0]), textOf(sheet.columns[0]));

        // A failing write names the file and leaves the old one as it was.
        Timesheet bad = sheet;
        bad.columns[0].cells[0].drawing = "SYMBOL_TICK_1";
        const Status refused = writeXdts(path, bad);
        QVERIFY(!refused.ok());
        QVERIFY2(QString::fromStdString(refused.message).contains(QString::fromStdString(path.string())), refused.message.c_str());
        QVERIFY(readXdts(path).ok());

        const Status noFolder = writeXdts(path.parent_path() / "missing" / "x.xdts", sheet);
        QVERIFY(!noFolder.ok());
        QVERIFY(noFolder.message.find("x.xdts") != std::string::npos);

        auto missing = readXdts(path.parent_path() / "none.xdts");
        QVERIFY(!missing.ok());
        QVERIFY(missing.status().message.find("none.xdts") != std::string::npos);
    }

    void embeddedJsonNamesItsPlace()
    {
        QJsonObject bad{{QStringLiteral("timeTables"), QJsonArray{QJsonObject{{QStringLiteral("duration"), -1}}}}};
        auto sheet = timesheetFromXdtsJson(bad, "shot.ibproj", "timing.sheet");
        QVERIFY(!sheet.ok());
        QVERIFY2(sheet.status().message.find("shot.ibproj: timing.sheet.timeTables[0].duration is -1") != std::string::npos,
                 sheet.status().message.c_str());
    }
};

QTEST_GUILESS_MAIN(TestXdts)
#include "tst_xdts.moc"
