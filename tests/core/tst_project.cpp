// The .ibproj project file: round trip, relative paths, atomic save with
// one backup, falling back to the backup, hostile files.

#include "project/Project.h"
#include "timing/Xdts.h"
#include "training/TrainingSettings.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>

using namespace ib;
namespace fs = std::filesystem;

namespace {

fs::path pathOf(const QTemporaryDir &dir) { return fs::path(dir.path().toStdString()); }

void writeText(const fs::path &path, const QByteArray &bytes)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.constData(), bytes.size());
}

QByteArray readText(const fs::path &path)
{
    QFile f(QString::fromStdString(path.string()));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

Project sampleProject(const fs::path &folder, const fs::path &elsewhere)
{
    Project p;
    p.cutFolder = folder / "cut 12";
    Timesheet sheet = Timesheet::onRhythm(3, 2, 30);
    sheet.name = "c012";
    sheet.columns[0].cells[3].mark = CellMark::Tick1;
    p.timesheet = sheet;
    p.setTrainingSettings(*presetSettings("quick"));
    p.checkpoint = elsewhere / "models" / "c012.pt";
    p.generatedFolder = folder / "generated";
    p.generatedFactor = 2;
    p.view = QJsonObject{{QStringLiteral("onionBefore"), 2}, {QStringLiteral("tintPrevious"), QStringLiteral("#ff0000")}};
    return p;
}

QByteArray projectJson(const char *body)
{
    return QByteArray("{\"format\":\"inbetween-studio-project\",\"formatVersion\":1") + body + "}";
}

} // namespace

class TestProject : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void roundTrip()
    {
        QTemporaryDir dir, other;
        const fs::path folder = pathOf(dir), elsewhere = pathOf(other);
        const fs::path file = folder / "c012.ibproj";
        const Project saved = sampleProject(folder, elsewhere);
        QVERIFY(saveProject(saved, file).ok());

        auto loaded = loadProject(file);
        QVERIFY2(loaded.ok(), loaded.status().message.c_str());
        QCOMPARE(loaded->cutFolder, folder / "cut 12");
        QCOMPARE(loaded->checkpoint, elsewhere / "models" / "c012.pt");
        QCOMPARE(loaded->generatedFolder, folder / "generated");
        QCOMPARE(loaded->generatedFactor, 2);
        QVERIFY(loaded->timesheetFile.empty());
        QVERIFY(loaded->timesheet.has_value());
        QCOMPARE(loaded->timesheet->fps, 30);
        QCOMPARE(loaded->timesheet->duration, 6);
        QCOMPARE(loaded->timesheet->name, std::string("c012"));
        QCOMPARE(loaded->timesheet->columns[0].cells[2].drawing, std::string("2"));
        QCOMPARE(loaded->timesheet->columns[0].cells[3].mark, CellMark::Tick1);
        QCOMPARE(loaded->view, saved.view);
        QCOMPARE(loaded->training, saved.training);
        std::string why;
        auto settings = loaded->trainingSettings(&why);
        QVERIFY2(settings.has_value(), why.c_str());
        QCOMPARE(settings->batchSize, presetSettings("quick")->batchSize);
        QCOMPARE(settings->cropWidth, 256);

        // Under the project's folder: relative; elsewhere: absolute.
        const QJsonObject root = QJsonDocument::fromJson(readText(file)).object();
        QCOMPARE(root[QStringLiteral("cutFolder")].toString(), QStringLiteral("cut 12"));
        QCOMPARE(root[QStringLiteral("generated")].toObject()[QStringLiteral("folder")].toString(), QStringLiteral("generated"));
        QCOMPARE(root[QStringLiteral("checkpoint")].toString(), QString::fromStdString((elsewhere / "models" / "c012.pt").string()));
        QCOMPARE(root[QStringLiteral("formatVersion")].toInt(), 1);
    }

    void timingFromAnXdtsFile()
    {
        QTemporaryDir dir;
        const fs::path folder = pathOf(dir);
        Project p;
        p.cutFolder = folder;
        p.timesheetFile = folder / "cut" / "c012.xdts";
        QVERIFY(saveProject(p, folder / "a.ibproj").ok());
        const QJsonObject root = QJsonDocument::fromJson(readText(folder / "a.ibproj")).object();
        QCOMPARE(root[QStringLiteral("timing")].toObject()[QStringLiteral("file")].toString(), QStringLiteral("cut/c012.xdts"));
        QCOMPARE(root[QStringLiteral("cutFolder")].toString(), QStringLiteral("."));
        auto loaded = loadProject(folder / "a.ibproj");
        QVERIFY(loaded.ok());
        QCOMPARE(loaded->timesheetFile, folder / "cut" / "c012.xdts");
        QCOMPARE(loaded->cutFolder, folder);
        QVERIFY(!loaded->timesheet.has_value());
        QVERIFY(loaded->training.isEmpty());
        QVERIFY(!loaded->trainingSettings().has_value());
    }

    // A sheet saved when drawings were numbered by position (key drawings
    // 0001, 0003, 0005 as 1, 2, 3) opens under the files' own numbers,
    // its ○ kept; a sheet whose drawings the cut has is left alone.
    void positionalSheetsOfOlderProjectsAreRenumbered()
    {
        QTemporaryDir dir;
        const fs::path cut = pathOf(dir) / "keys";
        fs::create_directories(cut);
        for (const char *name : {"0001.png", "0003.png", "0005.png"})
            writeText(cut / name, "not decoded here");
        Project p;
        p.cutFolder = cut;
        Timesheet positional = Timesheet::onRhythm(3, 2);
        positional.columns[0].cells[3].mark = CellMark::Tick1;
        p.timesheet = positional;
        OpeningTiming timing = openingTiming(&p, cut);
        QVERIFY(timing.sheet);
        const std::vector<std::string> expected = {"1", "1", "3", "3", "5", "5"};
        for (int f = 0; f < 6; ++f)
            QCOMPARE(timing.sheet->columns[0].at(f).drawing, expected[size_t(f)]);
        QCOMPARE(timing.sheet->columns[0].at(3).mark, CellMark::Tick1);

        // Already the files' numbers: unchanged (1 3 5, not 1 5 ...).
        p.timesheet = Timesheet::onRhythm(DrawingIds({cut / "0001.png", cut / "0003.png", cut / "0005.png"}), 1);
        timing = openingTiming(&p, cut);
        QCOMPARE(timing.sheet->columns[0].at(1).drawing, std::string("3"));
        QCOMPARE(timing.sheet->columns[0].at(2).drawing, std::string("5"));
        // A drawing beyond the cut's count is not a position: left as written.
        Timesheet other = Timesheet::onRhythm(3, 1);
        other.columns[0].cells[2].drawing = "9";
        p.timesheet = other;
        timing = openingTiming(&p, cut);
        QCOMPARE(timing.sheet->columns[0].at(1).drawing, std::string("2"));
        QCOMPARE(timing.sheet->columns[0].at(2).drawing, std::string("9"));
    }

    void movedWithItsCut()
    {
        QTemporaryDir dir, other;
        const fs::path first = pathOf(dir) / "shot";
        fs::create_directories(first);
        QVERIFY(saveProject(sampleProject(first, pathOf(other)), first / "c012.ibproj").ok());
        const fs::path moved = pathOf(dir) / "moved shot";
        fs::rename(first, moved);
        auto loaded = loadProject(moved / "c012.ibproj");
        QVERIFY2(loaded.ok(), loaded.status().message.c_str());
        QCOMPARE(loaded->cutFolder, moved / "cut 12");
        QCOMPARE(loaded->checkpoint, pathOf(other) / "models" / "c012.pt");
    }

    void saveKeepsOneBackup()
    {
        QTemporaryDir dir;
        const fs::path file = pathOf(dir) / "shot.ibproj";
        const fs::path backup = pathOf(dir) / "shot.ibproj.bak";
        QCOMPARE(projectBackupPath(file), backup);
        Project p;
        p.generatedFactor = 4;
        QVERIFY(saveProject(p, file).ok());
        QVERIFY(!fs::exists(backup)); // nothing to back up yet
        p.generatedFactor = 2;
        QVERIFY(saveProject(p, file).ok());
        QCOMPARE(loadProject(backup)->generatedFactor, 4);
        QCOMPARE(loadProject(file)->generatedFactor, 2);
        p.view = QJsonObject{{QStringLiteral("v"), 3}};
        QVERIFY(saveProject(p, file).ok());
        QCOMPARE(loadProject(backup)->generatedFactor, 2);
        QVERIFY(loadProject(backup)->view.isEmpty());
        QCOMPARE(loadProject(file)->view[QStringLiteral("v")].toInt(), 3);
        // Only the two files: no temporaries left, no second backup.
        int entries = 0;
        for (const auto &e : fs::directory_iterator(pathOf(dir))) {
            Q_UNUSED(e);
            ++entries;
        }
        QCOMPARE(entries, 2);
    }

    void damagedMainFileFallsBackToTheBackup()
    {
        QTemporaryDir dir;
        const fs::path file = pathOf(dir) / "shot.ibproj";
        Project p;
        p.generatedFactor = 4;
        QVERIFY(saveProject(p, file).ok());
        p.generatedFactor = 2;
        QVERIFY(saveProject(p, file).ok());
        // Truncate the main file, as a full disk or a bad copy would.
        const QByteArray whole = readText(file);
        writeText(file, whole.left(whole.size() / 2));

        auto direct = loadProject(file);
        QVERIFY(!direct.ok());
        QVERIFY(direct.status().message.find(file.string()) != std::string::npos);

        auto loaded = loadWithFallback(file);
        QVERIFY2(loaded.ok(), loaded.status().message.c_str());
        QVERIFY(loaded->fromBackup);
        QCOMPARE(loaded->project.generatedFactor, 4);
        QVERIFY2(loaded->notice.find(file.string()) != std::string::npos, loaded->notice.c_str());
        QVERIFY2(loaded->notice.find("shot.ibproj.bak") != std::string::npos, loaded->notice.c_str());
        QVERIFY2(loaded->notice.find("damaged or truncated") != std::string::npos, loaded->notice.c_str());

        // Saving now must not put the damaged file in place of the backup.
        Project fresh = loaded->project;
        fresh.view = QJsonObject{{QStringLiteral("saved"), true}};
        QVERIFY(saveProject(fresh, file).ok());
        QCOMPARE(loadProject(projectBackupPath(file))->generatedFactor, 4);
        QVERIFY(loadProject(projectBackupPath(file))->view.isEmpty());
        auto repaired = loadWithFallback(file);
        QVERIFY(repaired.ok());
        QVERIFY(!repaired->fromBackup);
        QVERIFY(repaired->notice.empty());
        QVERIFY(repaired->project.view[QStringLiteral("saved")].toBool());
    }

    void missingMainFileFallsBackToo()
    {
        QTemporaryDir dir;
        const fs::path file = pathOf(dir) / "shot.ibproj";
        Project p;
        QVERIFY(saveProject(p, file).ok());
        QVERIFY(saveProject(p, file).ok());
        fs::remove(file);
        auto loaded = loadWithFallback(file);
        QVERIFY(loaded.ok());
        QVERIFY(loaded->fromBackup);
    }

    void bothDamaged()
    {
        QTemporaryDir dir;
        const fs::path file = pathOf(dir) / "shot.ibproj";
        writeText(file, "{\"format\":");
        writeText(projectBackupPath(file), "");
        auto loaded = loadWithFallback(file);
        QVERIFY(!loaded.ok());
        const std::string &m = loaded.status().message;
        QVERIFY2(m.find("shot.ibproj:") != std::string::npos, m.c_str());
        QVERIFY2(m.find("shot.ibproj.bak: the file is empty") != std::string::npos, m.c_str());
        QVERIFY2(m.find("The backup could not be opened either") != std::string::npos, m.c_str());

        auto none = loadWithFallback(pathOf(dir) / "none.ibproj");
        QVERIFY(!none.ok());
        QVERIFY(none.status().message.find("none.ibproj") != std::string::npos);
    }

    void hostile_data()
    {
        QTest::addColumn<QByteArray>("file");
        QTest::addColumn<QString>("message");
        QTest::newRow("empty") << QByteArray() << QStringLiteral("the file is empty");
        QTest::newRow("truncated") << projectJson(",\"cutFolder\":\"cut\"").left(40) << QStringLiteral("damaged or truncated");
        QTest::newRow("not an object") << QByteArray("[1]") << QStringLiteral("it is not an Inbetween Studio project");
        QTest::newRow("another format") << QByteArray("{\"format\":\"krita\",\"formatVersion\":1}")
                                        << QStringLiteral("it is not an Inbetween Studio project");
        QTest::newRow("no version") << QByteArray("{\"format\":\"inbetween-studio-project\"}")
                                    << QStringLiteral("it does not say its format version");
        QTest::newRow("version text") << QByteArray("{\"format\":\"inbetween-studio-project\",\"formatVersion\":\"1\"}")
                                      << QStringLiteral("“formatVersion” should be a whole number");
        QTest::newRow("newer version") << QByteArray("{\"format\":\"inbetween-studio-project\",\"formatVersion\":2}")
                                       << QStringLiteral("it was saved by a newer Inbetween Studio (format 2; this version reads up to 1)");
        QTest::newRow("huge version") << QByteArray("{\"format\":\"inbetween-studio-project\",\"formatVersion\":1e300}")
                                      << QStringLiteral("“formatVersion” is 1e+300; it should be a whole number from 1 to 1000000");
        QTest::newRow("path a number") << projectJson(",\"cutFolder\":5") << QStringLiteral("“cutFolder” should be a path (text)");
        QTest::newRow("path with NUL") << projectJson(",\"checkpoint\":\"a\\u0000b\"")
                                       << QStringLiteral("the path “checkpoint” contains a NUL character");
        QTest::newRow("path too long") << projectJson((",\"cutFolder\":\"" + QByteArray(5000, 'a') + "\"").constData())
                                       << QStringLiteral("the path “cutFolder” is longer than 4096 bytes");
        QTest::newRow("timing a list") << projectJson(",\"timing\":[]") << QStringLiteral("“timing” should be an object");
        QTest::newRow("sheet text") << projectJson(",\"timing\":{\"sheet\":\"x\"}") << QStringLiteral("“timing.sheet” should be an object");
        QTest::newRow("sheet negative duration") << projectJson(",\"timing\":{\"sheet\":{\"timeTables\":[{\"duration\":-1}]}}")
                                                 << QStringLiteral("timing.sheet.timeTables[0].duration is -1; a duration cannot be negative");
        QTest::newRow("sheet huge frame")
            << projectJson(",\"timing\":{\"sheet\":{\"timeTables\":[{\"duration\":2,\"fields\":[{\"fieldId\":0,\"tracks\":[{\"trackNo\":0,"
                           "\"frames\":[{\"frame\":1e15,\"data\":[]}]}]}]}]}}")
            << QStringLiteral("frames[0].frame is 1e+15, outside the supported range -100000 to 100000");
        QTest::newRow("fps zero") << projectJson(",\"timing\":{\"fps\":0,\"sheet\":{\"timeTables\":[{\"duration\":1}]}}")
                                  << QStringLiteral("“timing.fps” is 0; it should be a whole number from 1 to 1000");
        QTest::newRow("training a list") << projectJson(",\"training\":[1]") << QStringLiteral("“training” should be an object");
        QTest::newRow("training invalid") << projectJson(",\"training\":{\"width\":\"wide\"}")
                                          << QStringLiteral("its training settings are invalid (bad or missing field 'width')");
        QTest::newRow("factor 3") << projectJson(",\"generated\":{\"factor\":3}") << QStringLiteral("“generated.factor” is 3; it should be 2 or 4");
        QTest::newRow("factor huge") << projectJson(",\"generated\":{\"factor\":1e12}")
                                     << QStringLiteral("“generated.factor” is 1000000000000; it should be a whole number from 2 to 4");
        QTest::newRow("view text") << projectJson(",\"view\":\"big\"") << QStringLiteral("“view” should be an object");
        QTest::newRow("deep nesting") << projectJson((",\"view\":{\"a\":" + QByteArray(100000, '[') + QByteArray(100000, ']') + "}").constData())
                                      << QStringLiteral("damaged or truncated");
        QTest::newRow("over 64 MB") << QByteArray(64 * 1024 * 1024 + 1, ' ') << QStringLiteral("it is larger than 64 MB");
    }
    void hostile()
    {
        QFETCH(QByteArray, file);
        QFETCH(QString, message);
        auto project = parseProject(file, "/shots/c012/hostile.ibproj");
        QVERIFY(!project.ok());
        QCOMPARE(project.status().code, StatusCode::BadInput);
        const QString text = QString::fromStdString(project.status().message);
        QVERIFY2(text.contains(QStringLiteral("/shots/c012/hostile.ibproj")), qPrintable(text));
        QVERIFY2(text.contains(message), qPrintable(text));
    }

    void hostileFileOnDisk()
    {
        QTemporaryDir dir;
        const fs::path file = pathOf(dir) / "プロジェクト 1.ibproj";
        writeText(file, projectJson(",\"generated\":{\"factor\":\"4\"}"));
        auto loaded = loadProject(file);
        QVERIFY(!loaded.ok());
        QVERIFY2(loaded.status().message.find(file.string()) != std::string::npos, loaded.status().message.c_str());
        QVERIFY2(loaded.status().message.find("“generated.factor” should be a whole number") != std::string::npos,
                 loaded.status().message.c_str());
    }

    void invalidProjectsAreNotSaved()
    {
        QTemporaryDir dir;
        const fs::path file = pathOf(dir) / "shot.ibproj";
        Project p;
        p.generatedFactor = 3;
        QVERIFY(!saveProject(p, file).ok());
        p.generatedFactor = 4;
        Timesheet broken = Timesheet::onRhythm(2, 1);
        broken.duration = 5;
        p.timesheet = broken;
        const Status refused = saveProject(p, file);
        QVERIFY(!refused.ok());
        QVERIFY2(refused.message.find("shot.ibproj") != std::string::npos, refused.message.c_str());
        QVERIFY(!fs::exists(file));
    }

    void minimalProjectLoads()
    {
        auto p = parseProject(projectJson(""), "/tmp/x.ibproj");
        QVERIFY2(p.ok(), p.status().message.c_str());
        QVERIFY(p->cutFolder.empty());
        QCOMPARE(p->generatedFactor, 4);
        QVERIFY(!p->timesheet.has_value());
    }

    // The fuzzers (tests/fuzz) start from these seeds; they must be files the
    // readers accept, or the fuzzers would mostly explore refusals.
    void fuzzSeedsAreValidFiles()
    {
        const fs::path corpus = fs::path(qEnvironmentVariable("IB_SOURCE_DIR").toStdString()) / "tests/fuzz/corpus";
        const QByteArray projectBytes = readText(corpus / "project/sample.ibproj");
        auto project = parseProject(projectBytes, "/seed/sample.ibproj");
        QVERIFY2(project.ok(), project.status().message.c_str());
        QVERIFY(project->timesheet.has_value());
        QCOMPARE(project->timesheet->duration, 18);
        std::string error;
        const auto settings = project->trainingSettings(&error);
        QVERIFY2(settings.has_value(), error.c_str());
        QCOMPARE(settings->preset, std::string("aligned"));
        auto sheet = parseXdts(readText(corpus / "xdts/sample.xdts"), "sample.xdts");
        QVERIFY2(sheet.ok(), sheet.status().message.c_str());
        QCOMPARE(sheet->duration, 18);
    }
};

QTEST_GUILESS_MAIN(TestProject)
#include "tst_project.moc"
