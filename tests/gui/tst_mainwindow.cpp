// The animator's window end to end, on the offscreen platform: open a tiny
// synthetic cut, step with keys, click the timesheet, train a little (start,
// stop, close during training), generate ×2, export, and reopen the project.

#include "ExportDialog.h"
#include "ExportWorker.h"
#include "FrameCache.h"
#include "GenerationWorker.h"
#include "MainWindow.h"
#include "OnionSkinPanel.h"
#include "StatusLine.h"
#include "TestSupport.h"
#include "TimesheetView.h"
#include "TrainingPanel.h"
#include "TrainingWorker.h"

#include "project/Project.h"
#include "timing/Xdts.h"
#include "training/Trainer.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QImageReader>
#include <QLabel>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QTimer>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include "io/ImageIo.h"

#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace ib;

namespace {

StudioOptions testOptions()
{
    StudioOptions o;
    o.useSettings = false;
    o.interactive = false;
    o.cacheBytes = 64ll << 20;
    return o;
}

// Shows the window and makes it the active one, so its shortcuts fire.
bool showActive(MainWindow &w)
{
    w.show();
    QApplication::setActiveWindow(&w);
    return QTest::qWaitForWindowExposed(&w) && QTest::qWaitForWindowActive(&w);
}

bool openAndWait(MainWindow &w, const QString &path)
{
    QSignalSpy opened(&w, &MainWindow::cutOpened);
    QSignalSpy failed(&w, &MainWindow::openFailed);
    w.openPath(path);
    for (int i = 0; i < 600 && opened.isEmpty() && failed.isEmpty(); ++i)
        QTest::qWait(50);
    if (!failed.isEmpty())
        qWarning() << "open failed:" << failed.first().first().toString();
    return !opened.isEmpty();
}

int darkPixels(const QImage &image, QRect area)
{
    int n = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
            if (qGray(image.pixel(x, y)) < 100)
                ++n;
    return n;
}

// True where the pixel is distinctly red (previous-drawing tint).
bool reddish(QRgb c) { return qRed(c) > qGreen(c) + 40 && qRed(c) > qBlue(c) + 40; }
bool bluish(QRgb c) { return qBlue(c) > qRed(c) + 40 && qBlue(c) > qGreen(c) + 40; }

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    QString m_cut;

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        test::useTestThreads();
        QVERIFY(m_dir.isValid());
        m_cut = m_dir.filePath(QStringLiteral("c001"));
        // Five drawings of a disc moving right by 8 px: 64×64.
        test::writeCut(m_cut.toStdString(), test::movingDisc(cv::Size(64, 64), 5, 8.0, 6));
    }

    void opensStepsAndScrubs()
    {
        MainWindow w(testOptions());
        QVERIFY(showActive(w));
        QVERIFY(openAndWait(w, m_cut));
        QCOMPARE(w.session().drawingCount(), 5);
        QCOMPARE(w.frameCount(), 5); // no XDTS: one drawing per frame
        QCOMPARE(w.currentFrame(), 0);
        QVERIFY(!w.viewer()->image().isNull());
        QCOMPARE(w.viewer()->image().size(), QSize(64, 64));

        // Keys: arrows, period/comma, Home/End, looping past the ends.
        QTest::keyClick(&w, Qt::Key_Right);
        QCOMPARE(w.currentFrame(), 1);
        QTest::keyClick(&w, Qt::Key_Period);
        QCOMPARE(w.currentFrame(), 2);
        QTest::keyClick(&w, Qt::Key_Comma);
        QCOMPARE(w.currentFrame(), 1);
        QTest::keyClick(&w, Qt::Key_Left);
        QCOMPARE(w.currentFrame(), 0);
        QTest::keyClick(&w, Qt::Key_End);
        QCOMPARE(w.currentFrame(), 4);
        QTest::keyClick(&w, Qt::Key_Right); // loop is on
        QCOMPARE(w.currentFrame(), 0);
        QTest::keyClick(&w, Qt::Key_Home);
        QCOMPARE(w.currentFrame(), 0);

        // Clicking a timesheet cell jumps there, and the viewer follows:
        // drawing 4's disc is at x = 0.3·64 + 3·8 ≈ 43.
        TimesheetView *sheet = w.timesheetView();
        const QRect cell = sheet->cellRect(0, 3);
        QTest::mouseClick(sheet->viewport(), Qt::LeftButton, {}, cell.center());
        QCOMPARE(w.currentFrame(), 3);
        QCOMPARE(sheet->currentFrame(), 3);
        const QImage shown = w.viewer()->image();
        QVERIFY(darkPixels(shown, QRect(40, 29, 6, 6)) > 20);
        QCOMPARE(darkPixels(shown, QRect(16, 29, 6, 6)), 0);
        // Dragging scrubs.
        QTest::mousePress(sheet->viewport(), Qt::LeftButton, {}, sheet->cellRect(0, 0).center());
        QMouseEvent move(QEvent::MouseMove, QPointF(sheet->cellRect(0, 2).center()), sheet->viewport()->mapToGlobal(QPointF(sheet->cellRect(0, 2).center())),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(sheet->viewport(), &move);
        QTest::mouseRelease(sheet->viewport(), Qt::LeftButton, {}, sheet->cellRect(0, 2).center());
        QCOMPARE(w.currentFrame(), 2);

        // Onion skin toggled by its key: the previous drawing shows in red
        // where the disc was (x ≈ 27), the next in blue (x ≈ 43).
        const bool before = w.onionSkin().enabled;
        QTest::keyClick(&w, Qt::Key_O);
        QCOMPARE(w.onionSkin().enabled, !before);
        if (!w.onionSkin().enabled)
            QTest::keyClick(&w, Qt::Key_O);
        QVERIFY(w.onionSkin().enabled);
        const QImage onion = w.viewer()->image();
        QVERIFY(reddish(onion.pixel(27, 32)));
        QVERIFY(bluish(onion.pixel(43, 32)));
        QCOMPARE(qGray(onion.pixel(35, 32)) < 60, true); // the current disc on top

        // Space plays, space stops.
        QTest::keyClick(&w, Qt::Key_Space);
        QVERIFY(w.isPlaying());
        QTest::qWait(200);
        QTest::keyClick(&w, Qt::Key_Space);
        QVERIFY(!w.isPlaying());
    }

    // A cut without a model generates from motion alone, at once, and says
    // so; the frames are the drawings moved halfway (the disc's centre).
    void generatesFromMotionAloneWithoutAModel()
    {
        const QString cut = m_dir.filePath(QStringLiteral("no_model"));
        test::writeCut(cut.toStdString(), test::movingDisc(cv::Size(64, 64), 3, 8.0, 6));
        MainWindow w(testOptions());
        QVERIFY(showActive(w));
        QVERIFY(openAndWait(w, cut));
        QVERIFY(!QFileInfo::exists(w.session().checkpointPath));
        QVERIFY(w.action(QStringLiteral("generate2"))->isEnabled());
        QVERIFY(w.action(QStringLiteral("generate2"))->toolTip().contains(QStringLiteral("No model yet")));
        QSignalSpy generated(&w, &MainWindow::generationFinished);
        w.action(QStringLiteral("generate2"))->trigger();
        QVERIFY(generated.wait(120000));
        const auto gen = generated.takeFirst().first().value<GenerationOutcome>();
        QVERIFY2(gen.kind == GenerationOutcome::Kind::Finished, qPrintable(gen.message));
        QVERIFY2(w.statusMessage().contains(QStringLiteral("from motion alone")), qPrintable(w.statusMessage()));
        QCOMPARE(w.frameCount(), 5);
        // 0002.png lies between the first two drawings.
        const cv::Mat middle = cv::imread(QDir(gen.outputFolder).filePath(QStringLiteral("0002.png")).toStdString(), cv::IMREAD_GRAYSCALE);
        QVERIFY(!middle.empty());
        const cv::Moments m = cv::moments(255 - middle);
        QVERIFY(m.m00 > 0);
        const double centre = m.m10 / m.m00;
        const cv::Mat first = cv::imread(cut.toStdString() + "/0001.png", cv::IMREAD_GRAYSCALE);
        const cv::Mat second = cv::imread(cut.toStdString() + "/0002.png", cv::IMREAD_GRAYSCALE);
        const cv::Moments ma = cv::moments(255 - first), mb = cv::moments(255 - second);
        const double halfway = 0.5 * (ma.m10 / ma.m00 + mb.m10 / mb.m00);
        QVERIFY2(std::abs(centre - halfway) < 1.5, qPrintable(QStringLiteral("%1 vs %2").arg(centre).arg(halfway)));
    }

    // Key drawings numbered with gaps (0001, 0003, 0005, the inbetweens
    // 2 and 4 to come) keep their numbers on the sheet, and what Generate
    // makes is found there: 1 1b 3 3b 5.
    void keepsTheCutsDrawingNumbers()
    {
        const QString cut = m_dir.filePath(QStringLiteral("odd_numbers"));
        test::writeCut(cut.toStdString(), test::movingDisc(cv::Size(64, 64), 3, 8.0, 6), 2);
        MainWindow w(testOptions());
        QVERIFY(showActive(w));
        QVERIFY(openAndWait(w, cut));
        const Column &own = w.session().sheet().columns.at(0);
        QCOMPARE(QString::fromStdString(own.at(1).drawing), QStringLiteral("3"));
        QCOMPARE(QString::fromStdString(own.at(2).drawing), QStringLiteral("5"));
        QSignalSpy generated(&w, &MainWindow::generationFinished);
        w.action(QStringLiteral("generate2"))->trigger();
        QVERIFY(generated.wait(120000));
        QCOMPARE(generated.takeFirst().first().value<GenerationOutcome>().kind, GenerationOutcome::Kind::Finished);
        QCOMPARE(w.frameCount(), 5);
        QCOMPARE(w.session().availableGeneratedCount(), 2);
        w.setCurrentFrame(1);
        QVERIFY2(w.viewer()->caption().contains(QStringLiteral("1b")), qPrintable(w.viewer()->caption()));
        QVERIFY2(w.viewer()->caption().contains(tr("generated")), qPrintable(w.viewer()->caption()));
        w.setCurrentFrame(3);
        QVERIFY2(w.viewer()->caption().contains(QStringLiteral("3b")), qPrintable(w.viewer()->caption()));
        QVERIFY2(!w.viewer()->caption().contains(QStringLiteral("not generated")), qPrintable(w.viewer()->caption()));
    }

    // The animator marks ○ on the sheet: refused on a drawing's own frame,
    // a quarter of the way on the first held frame on threes, three quarters
    // on the last (picked with a right-click), and generation puts exactly
    // those inbetweens there.
    void marksInbetweensOnTheSheet()
    {
        const QString cut = m_dir.filePath(QStringLiteral("marked"));
        test::writeCut(cut.toStdString(), test::movingDisc(cv::Size(64, 64), 3, 8.0, 6));
        MainWindow w(testOptions());
        QVERIFY(showActive(w));
        QVERIFY(openAndWait(w, cut));
        w.action(QStringLiteral("rhythm3"))->trigger();
        QCOMPARE(w.frameCount(), 9);
        QAction *mark = w.action(QStringLiteral("markInbetween"));
        QVERIFY(mark->isEnabled());

        w.setCurrentFrame(0);
        mark->trigger();
        QVERIFY2(w.statusMessage().contains(QStringLiteral("drawing 1 starts here")), qPrintable(w.statusMessage()));
        QVERIFY(!w.session().sheet().hasTicks());

        w.setCurrentFrame(1);
        mark->trigger();
        QCOMPARE(w.session().sheet().columns[0].cells[1].mark, CellMark::Tick1);
        QVERIFY2(w.statusMessage().contains(QStringLiteral("¼ of the way from 1 to 2")), qPrintable(w.statusMessage()));
        QCOMPARE(w.timesheetView()->sheet().columns[0].cells[1].mark, CellMark::Tick1);

        QTest::mouseClick(w.timesheetView()->viewport(), Qt::RightButton, {}, w.timesheetView()->cellRect(0, 5).center());
        QCOMPARE(w.currentFrame(), 5);
        mark->trigger();
        QVERIFY2(w.statusMessage().contains(QStringLiteral("¾ of the way from 2 to 3")), qPrintable(w.statusMessage()));
        QVERIFY2(w.statusMessage().contains(QStringLiteral("2 mark")), qPrintable(w.statusMessage()));
        // Toggled twice: gone, and back.
        mark->trigger();
        QCOMPARE(w.session().sheet().columns[0].cells[5].mark, CellMark::None);
        mark->trigger();
        QCOMPARE(w.session().sheet().columns[0].cells[5].mark, CellMark::Tick1);

        QSignalSpy generated(&w, &MainWindow::generationFinished);
        w.action(QStringLiteral("generate2"))->trigger();
        QVERIFY(generated.wait(120000));
        const auto gen = generated.takeFirst().first().value<GenerationOutcome>();
        QVERIFY2(gen.kind == GenerationOutcome::Kind::Finished, qPrintable(gen.message));
        QVERIFY(w.session().resultSheet());
        const Timesheet &result = *w.session().resultSheet();
        QCOMPARE(result.duration, 9); // marks insert no frames
        const Cell &quarter = result.columns[0].cells[1];
        QVERIFY(quarter.isGenerated());
        QCOMPARE(quarter.from, std::string("1"));
        QCOMPARE(quarter.to, std::string("2"));
        QCOMPARE(quarter.fraction, 0.25);
        QCOMPARE(result.columns[0].cells[5].fraction, 0.75);
        // A ○'s inbetween is shown up to the next drawing (or ○); unmarked
        // frames keep their drawing.
        QVERIFY(result.columns[0].cells[2].isGenerated());
        QVERIFY(!result.columns[0].cells[4].isGenerated());
        // The 1/4 inbetween was made, with the disc a quarter of the way.
        const QString key = w.session().keyForCell(quarter);
        QVERIFY(w.session().isAvailable(key));
        const cv::Mat q = cv::imread(w.session().fileForKey(key).toStdString(), cv::IMREAD_GRAYSCALE);
        QVERIFY(!q.empty());
        const cv::Mat first = cv::imread(cut.toStdString() + "/0001.png", cv::IMREAD_GRAYSCALE);
        const cv::Mat second = cv::imread(cut.toStdString() + "/0002.png", cv::IMREAD_GRAYSCALE);
        const cv::Moments mq = cv::moments(255 - q), ma = cv::moments(255 - first), mb = cv::moments(255 - second);
        const double centre = mq.m10 / mq.m00, expected = 0.75 * ma.m10 / ma.m00 + 0.25 * mb.m10 / mb.m00;
        QVERIFY2(std::abs(centre - expected) < 1.0, qPrintable(QStringLiteral("%1 vs %2").arg(centre).arg(expected)));
        // Only what the marks ask for was made: two inbetweens, and not the
        // ×2 sequence (whose first inbetween, 1/2 of the way from 1 to 2,
        // would be 0002.png).
        QCOMPARE(gen.framesDone, 0);
        QCOMPARE(gen.inbetweensDone, 2);
        QVERIFY2(w.statusMessage().contains(QStringLiteral("Generated the 2 inbetween")), qPrintable(w.statusMessage()));
        QVERIFY(!QFileInfo::exists(QDir(gen.outputFolder).filePath(QStringLiteral("0002.png"))));
        QVERIFY(!QFileInfo::exists(QDir(gen.outputFolder).filePath(QStringLiteral("frames.json"))));
        // The marks are kept in the project.
        QVERIFY(w.saveProjectNow());
        const auto saved = loadProject(w.session().projectFile.toStdString());
        QVERIFY2(saved.ok(), saved.status().message.c_str());
        QVERIFY(saved->timesheet);
        QCOMPARE(saved->timesheet->columns[0].cells[1].mark, CellMark::Tick1);
        QCOMPARE(saved->timesheet->columns[0].cells[5].mark, CellMark::Tick1);
        QCOMPARE(saved->timesheet->columns[0].cells[2].mark, CellMark::None);
    }

    void trainsGeneratesExportsAndReopens()
    {
        const QString exportDir = m_dir.filePath(QStringLiteral("export"));
        {
            MainWindow w(testOptions());
            QVERIFY(showActive(w));
            QVERIFY(openAndWait(w, m_cut));
            TrainingPanel *panel = w.trainingPanel();
            panel->setPreset(QStringLiteral("quick"));
            panel->setDevice(QStringLiteral("cpu"));
            panel->setBudgetMinutes(0);
            panel->setTargetIterations(3);
            QVERIFY(panel->startButton()->isEnabled());

            // A tiny run to its target.
            QSignalSpy finished(&w, &MainWindow::trainingFinished);
            QTest::mouseClick(panel->startButton(), Qt::LeftButton);
            QVERIFY(w.trainingRunning());
            QVERIFY(finished.wait(300000));
            auto outcome = finished.takeFirst().first().value<TrainingOutcome>();
            QVERIFY2(outcome.kind == TrainingOutcome::Kind::Finished, qPrintable(outcome.message));
            QCOMPARE(outcome.iteration, qint64(3));
            QVERIFY(QFileInfo::exists(w.session().checkpointPath));
            QVERIFY(panel->plottedPoints() >= 1);

            // Start without a target, stop it from the panel: it checkpoints.
            panel->setTargetIterations(0);
            QSignalSpy progress(w.findChild<TrainingWorker *>(), &TrainingWorker::progress);
            QTest::mouseClick(panel->startButton(), Qt::LeftButton);
            QVERIFY(w.trainingRunning());
            // The window stays responsive while training: step frames.
            QTest::keyClick(&w, Qt::Key_Right);
            QCOMPARE(w.currentFrame(), 1);
            QVERIFY(progress.wait(120000));
            QTest::mouseClick(panel->pauseButton(), Qt::LeftButton);
            QCOMPARE(panel->state(), TrainingPanel::State::Paused);
            QTest::mouseClick(panel->resumeButton(), Qt::LeftButton);
            QCOMPARE(panel->state(), TrainingPanel::State::Running);
            QTest::mouseClick(panel->stopButton(), Qt::LeftButton);
            QVERIFY(finished.wait(120000));
            outcome = finished.takeFirst().first().value<TrainingOutcome>();
            QVERIFY2(outcome.kind == TrainingOutcome::Kind::Stopped, qPrintable(outcome.message));
            QVERIFY(outcome.iteration > 3);
            QCOMPARE(TrainingWorker::readCheckpoint(w.session().checkpointPath).iteration, outcome.iteration);
            QVERIFY(!panel->statusText().isEmpty());

            // Generate ×2: 5 drawings on ones → 9 frames, shown as they come.
            QSignalSpy generated(&w, &MainWindow::generationFinished);
            QSignalSpy frames(w.findChild<GenerationWorker *>(), &GenerationWorker::frameReady);
            QVERIFY(w.action(QStringLiteral("generate2"))->isEnabled());
            w.action(QStringLiteral("generate2"))->trigger();
            QVERIFY(w.generationRunning());
            QVERIFY(generated.wait(300000));
            const auto gen = generated.takeFirst().first().value<GenerationOutcome>();
            QVERIFY2(gen.kind == GenerationOutcome::Kind::Finished, qPrintable(gen.message));
            QCOMPARE(frames.count(), 9);
            const QDir out(gen.outputFolder);
            for (int i = 1; i <= 9; ++i)
                QVERIFY(out.exists(QStringLiteral("%1.png").arg(i, 4, 10, QLatin1Char('0'))));
            QVERIFY(out.exists(QStringLiteral("frames.json")));
            QVERIFY(w.showGenerated());
            QCOMPARE(w.frameCount(), 9);
            QCOMPARE(w.session().availableGeneratedCount(), 4);
            w.setCurrentFrame(1);
            QVERIFY(w.viewer()->caption().contains(QStringLiteral("1b")));
            QVERIFY(w.viewer()->caption().contains(tr("generated")));
            // "Show generated" off: back to the 5 drawings.
            QTest::keyClick(&w, Qt::Key_G);
            QVERIFY(!w.showGenerated());
            QCOMPARE(w.frameCount(), 5);
            QTest::keyClick(&w, Qt::Key_G);
            QCOMPARE(w.frameCount(), 9);

            // ×4 as well (17 frames), then back to the ×2 result.
            w.generate(4);
            QVERIFY(generated.wait(300000));
            QCOMPARE(generated.takeFirst().first().value<GenerationOutcome>().kind, GenerationOutcome::Kind::Finished);
            QCOMPARE(w.frameCount(), 17);
            QCOMPARE(w.session().availableGeneratedCount(), 12);
            QVERIFY(w.action(QStringLiteral("useResult2"))->isEnabled());
            w.action(QStringLiteral("useResult2"))->trigger();
            QCOMPARE(w.session().factor(), 2);
            QCOMPARE(w.frameCount(), 9);

            // Export: PNG sequence of the result plus its XDTS.
            ExportChoice choice;
            choice.kind = ExportChoice::Kind::PngSequence;
            choice.destination = exportDir;
            choice.prefix = QStringLiteral("c001");
            choice.writeXdts = true;
            QSignalSpy exported(&w, &MainWindow::exportFinished);
            QVERIFY(w.startExport(choice));
            QVERIFY(exported.wait(120000));
            const auto ex = exported.takeFirst().first().value<ExportOutcome>();
            QVERIFY2(ex.ok, qPrintable(ex.message));
            for (int i = 1; i <= 9; ++i)
                QVERIFY(QFileInfo::exists(QDir(exportDir).filePath(QStringLiteral("c001_%1.png").arg(i, 4, 10, QLatin1Char('0')))));
            QVERIFY(!QFileInfo::exists(QDir(exportDir).filePath(QStringLiteral("c001_0010.png"))));
            const QImage second(QDir(exportDir).filePath(QStringLiteral("c001_0002.png")));
            QCOMPARE(second.size(), QSize(64, 64));
            auto sheet = readXdts(QDir(exportDir).filePath(QStringLiteral("c001.xdts")).toStdString());
            QVERIFY2(sheet.ok(), sheet.ok() ? "" : sheet.status().message.c_str());
            QCOMPARE(sheet->duration, 9);
            QCOMPARE(QString::fromStdString(sheet->columns.at(0).at(0).drawing), QStringLiteral("1"));
            QCOMPARE(QString::fromStdString(sheet->columns.at(0).at(1).drawing), QStringLiteral("1b"));
            QCOMPARE(QString::fromStdString(sheet->columns.at(0).at(2).drawing), QStringLiteral("2"));

            // Generated frames only, numbered by position; and an APNG.
            choice.includeOriginals = false;
            choice.numbering = ExportNumbering::FramePosition;
            choice.prefix = QStringLiteral("ib");
            choice.writeXdts = false;
            QVERIFY(w.startExport(choice));
            QVERIFY(exported.wait(120000));
            QVERIFY(exported.takeFirst().first().value<ExportOutcome>().ok);
            QVERIFY(QFileInfo::exists(QDir(exportDir).filePath(QStringLiteral("ib_0002.png"))));
            QVERIFY(!QFileInfo::exists(QDir(exportDir).filePath(QStringLiteral("ib_0001.png"))));
            QVERIFY(QFileInfo::exists(QDir(exportDir).filePath(QStringLiteral("ib_0008.png"))));
            choice.kind = ExportChoice::Kind::Apng;
            choice.includeOriginals = true;
            choice.destination = m_dir.filePath(QStringLiteral("preview.png"));
            QVERIFY(w.startExport(choice));
            QVERIFY(exported.wait(120000));
            QVERIFY(exported.takeFirst().first().value<ExportOutcome>().ok);
            QFile apng(choice.destination);
            QVERIFY(apng.open(QIODevice::ReadOnly));
            const QByteArray bytes = apng.readAll();
            QVERIFY(bytes.startsWith("\x89PNG"));
            QVERIFY(bytes.contains("acTL"));
            // And an animated GIF of the same frames.
            choice.kind = ExportChoice::Kind::Gif;
            choice.destination = m_dir.filePath(QStringLiteral("preview.gif"));
            QVERIFY(w.startExport(choice));
            QVERIFY(exported.wait(120000));
            QVERIFY(exported.takeFirst().first().value<ExportOutcome>().ok);
            QImageReader gif(choice.destination);
            QCOMPARE(gif.format(), QByteArray("gif"));
            QCOMPARE(gif.imageCount(), 9);
            // A 16-bit TIFF sequence, one file per drawing (holds not repeated).
            choice.kind = ExportChoice::Kind::TiffSequence;
            choice.destination = m_dir.filePath(QStringLiteral("tiff"));
            choice.prefix = QStringLiteral("t");
            choice.numbering = ExportNumbering::Consecutive;
            choice.followTiming = false;
            QVERIFY(w.startExport(choice));
            QVERIFY(exported.wait(120000));
            QVERIFY(exported.takeFirst().first().value<ExportOutcome>().ok);
            QVERIFY(QFileInfo::exists(QDir(choice.destination).filePath(QStringLiteral("t_0009.tif"))));
            // Cels named as the timesheet names them, with the XDTS that
            // refers to them: every cell of the sheet is a file's name.
            {
                ExportChoice cels;
                cels.kind = ExportChoice::Kind::PngSequence;
                cels.destination = m_dir.filePath(QStringLiteral("cels"));
                cels.prefix = QStringLiteral("A");
                cels.numbering = ExportNumbering::DrawingName;
                cels.writeXdts = true;
                QVERIFY(w.startExport(cels));
                QVERIFY(exported.wait(120000));
                const auto celsOutcome = exported.takeFirst().first().value<ExportOutcome>();
                QVERIFY2(celsOutcome.ok, qPrintable(celsOutcome.message));
                const QStringList expected = {QStringLiteral("A_0001.png"), QStringLiteral("A_0001b.png"), QStringLiteral("A_0002.png"),
                                              QStringLiteral("A_0002b.png"), QStringLiteral("A_0003.png"), QStringLiteral("A_0003b.png"),
                                              QStringLiteral("A_0004.png"), QStringLiteral("A_0004b.png"), QStringLiteral("A_0005.png")};
                QCOMPARE(QDir(cels.destination).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name), expected);
                auto celSheet = readXdts(QDir(cels.destination).filePath(QStringLiteral("A.xdts")).toStdString());
                QVERIFY2(celSheet.ok(), celSheet.ok() ? "" : celSheet.status().message.c_str());
                for (int f = 0; f < celSheet->duration; ++f) {
                    const QString drawing = QString::fromStdString(celSheet->columns.at(0).at(f).drawing);
                    const QString file = QStringLiteral("A_%1%2.png").arg(drawing.left(1).toInt(), 4, 10, QLatin1Char('0')).arg(drawing.mid(1));
                    QVERIFY2(expected.contains(file), qPrintable(drawing));
                }
                // The in-between's file is the generated 1b itself.
                QCOMPARE(QImage(QDir(cels.destination).filePath(QStringLiteral("A_0001b.png"))).convertToFormat(QImage::Format_RGB888),
                         QImage(QDir(exportDir).filePath(QStringLiteral("c001_0002.png"))).convertToFormat(QImage::Format_RGB888));
            }
            // Cancel Export: enabled while an export runs; cancelling a
            // re-export into the first folder leaves its files as they were
            // and no temporary files. (The core test cancels mid-sequence;
            // here the worker may also finish first, writing the same bytes.)
            {
                ExportChoice again;
                again.kind = ExportChoice::Kind::PngSequence;
                again.destination = exportDir;
                again.prefix = QStringLiteral("c001");
                const QStringList before = QDir(exportDir).entryList(QDir::Files, QDir::Name);
                QFile firstFile(QDir(exportDir).filePath(QStringLiteral("c001_0002.png")));
                QVERIFY(firstFile.open(QIODevice::ReadOnly));
                const QByteArray firstBytes = firstFile.readAll();
                firstFile.close();
                QVERIFY(!w.action(QStringLiteral("cancelExport"))->isEnabled());
                QVERIFY(w.startExport(again));
                QVERIFY(w.action(QStringLiteral("cancelExport"))->isEnabled());
                w.action(QStringLiteral("cancelExport"))->trigger();
                QVERIFY(exported.wait(120000));
                const auto cancelled = exported.takeFirst().first().value<ExportOutcome>();
                QVERIFY(cancelled.cancelled || cancelled.ok);
                qInfo("re-export %s", cancelled.cancelled ? "cancelled" : "finished before the cancel arrived");
                if (cancelled.cancelled)
                    QVERIFY(!cancelled.message.isEmpty());
                QCOMPARE(QDir(exportDir).entryList(QDir::Files, QDir::Name), before);
                QVERIFY(firstFile.open(QIODevice::ReadOnly));
                QCOMPARE(firstFile.readAll(), firstBytes);
                QVERIFY(!w.action(QStringLiteral("cancelExport"))->isEnabled());
            }
            // The MP4 preview where this OpenCV can write one.
            std::string why;
            if (mp4ExportAvailable(&why)) {
                choice.kind = ExportChoice::Kind::Mp4;
                choice.destination = m_dir.filePath(QStringLiteral("preview.mp4"));
                choice.followTiming = true;
                QVERIFY(w.startExport(choice));
                QVERIFY(exported.wait(120000));
                const auto mp4 = exported.takeFirst().first().value<ExportOutcome>();
                QVERIFY2(mp4.ok, qPrintable(mp4.message));
                QVERIFY(QFileInfo(choice.destination).size() > 0);
            } else {
                qInfo("MP4 export not available here: %s", why.c_str());
            }
            // A range outside the result fails with a reason, writing nothing.
            choice.kind = ExportChoice::Kind::PngSequence;
            choice.destination = m_dir.filePath(QStringLiteral("range"));
            choice.firstFrame = 50;
            QVERIFY(w.startExport(choice));
            QVERIFY(exported.wait(120000));
            const auto bad = exported.takeFirst().first().value<ExportOutcome>();
            QVERIFY(!bad.ok);
            QVERIFY(!bad.message.isEmpty());
            QVERIFY(QDir(choice.destination).entryList(QDir::Files).isEmpty());

            // An inbetween missing from the result (frame 2 of the ×2 result,
            // 1b, is the sequence's 0002.png): the message names the file and
            // this dialog's way out, nothing is written, and without the
            // generated inbetweens the five drawings export.
            {
                const QString inbetween = QDir(gen.outputFolder).filePath(QStringLiteral("0002.png"));
                QVERIFY(QFile::rename(inbetween, inbetween + QStringLiteral(".away")));
                ExportChoice missing;
                missing.kind = ExportChoice::Kind::PngSequence;
                missing.destination = m_dir.filePath(QStringLiteral("missing"));
                missing.prefix = QStringLiteral("m");
                QVERIFY(!w.startExport(missing));
                QCOMPARE(exported.count(), 1);
                const auto refused = exported.takeFirst().first().value<ExportOutcome>();
                QVERIFY(!refused.ok);
                QVERIFY2(refused.message.contains(QStringLiteral("0002.png")), qPrintable(refused.message));
                QVERIFY2(refused.message.contains(QStringLiteral("untick \"Include the generated inbetweens\"")),
                         qPrintable(refused.message));
                QVERIFY(QDir(missing.destination).entryList(QDir::Files).isEmpty());
                missing.includeGenerated = false;
                QVERIFY(w.startExport(missing));
                QVERIFY(exported.wait(120000));
                const auto originals = exported.takeFirst().first().value<ExportOutcome>();
                QVERIFY2(originals.ok, qPrintable(originals.message));
                QCOMPARE(QDir(missing.destination).entryList({QStringLiteral("m_*.png")}, QDir::Files).size(), 5);
                QVERIFY(QFile::rename(inbetween + QStringLiteral(".away"), inbetween));
            }

            // Closing during training stops it, saves the model, then closes.
            panel->setTargetIterations(0);
            const qint64 before = TrainingWorker::readCheckpoint(w.session().checkpointPath).iteration;
            QTest::mouseClick(panel->startButton(), Qt::LeftButton);
            QVERIFY(progress.wait(120000));
            QVERIFY(!w.close()); // refused for now: it is saving
            QVERIFY(w.isVisible());
            QVERIFY(finished.wait(120000));
            QTRY_VERIFY_WITH_TIMEOUT(!w.isVisible(), 10000);
            QVERIFY(TrainingWorker::readCheckpoint(w.session().checkpointPath).iteration > before);
        }
        // Reopening the cut restores the session from the project file.
        MainWindow again(testOptions());
        again.show();
        QVERIFY(openAndWait(again, m_cut));
        QCOMPARE(again.session().factor(), 2);
        QCOMPARE(again.session().availableGeneratedCount(), 4);
        QVERIFY(again.showGenerated());
        QCOMPARE(again.frameCount(), 9);
        QCOMPARE(again.trainingPanel()->startButton()->text(), QStringLiteral("Continue"));
        // The loss plot comes back from the checkpoint's history.
        QCOMPARE(again.trainingPanel()->plottedPoints(), int(TrainingWorker::readCheckpoint(again.session().checkpointPath).lossHistory.size()));
        QVERIFY(QFileInfo::exists(again.session().projectFile));
    }

    // "Start from" hands another cut's model to the trainer for a new model
    // only: a model of another network (quick, for an aligned run) comes
    // back as a failure naming it, and a cut with a model of its own offers
    // no choice.
    // Files named after their drawings take the column's name as prefix
    // (A_0003b), numbered frames "frame"; a prefix the user typed stays.
    void exportDialogOffersTheColumnsNameForCels()
    {
        ExportChoice initial;
        initial.destination = m_dir.filePath(QStringLiteral("dialog"));
        ExportDialog dialog(initial, 9, true, true, QString(), 2, QStringLiteral("B"));
        auto *numbering = dialog.findChild<QComboBox *>(QStringLiteral("numbering"));
        auto *prefix = dialog.findChild<QLineEdit *>(QStringLiteral("prefix"));
        QVERIFY(numbering && prefix);
        QCOMPARE(prefix->text(), QStringLiteral("frame"));
        numbering->setCurrentIndex(numbering->findData(int(ExportNumbering::DrawingName)));
        QCOMPARE(prefix->text(), QStringLiteral("B"));
        QCOMPARE(dialog.choice().numbering, ExportNumbering::DrawingName);
        QCOMPARE(dialog.choice().prefix, QStringLiteral("B"));
        QCOMPARE(ExportDialog::xdtsPathFor(dialog.choice()), QDir(initial.destination).filePath(QStringLiteral("B.xdts")));
        numbering->setCurrentIndex(numbering->findData(int(ExportNumbering::Consecutive)));
        QCOMPARE(prefix->text(), QStringLiteral("frame"));
        prefix->setText(QStringLiteral("c012"));
        numbering->setCurrentIndex(numbering->findData(int(ExportNumbering::DrawingName)));
        QCOMPARE(prefix->text(), QStringLiteral("c012"));
        // An animated GIF: a .gif file, and no transparent paper (GIF has
        // only on/off transparency).
        auto *format = dialog.findChild<QComboBox *>(QStringLiteral("format"));
        auto *transparent = dialog.findChild<QCheckBox *>(QStringLiteral("transparentPaper"));
        QVERIFY(format && transparent);
        QVERIFY(transparent->isEnabled());
        format->setCurrentIndex(format->findData(int(ExportChoice::Kind::Gif)));
        QCOMPARE(dialog.choice().kind, ExportChoice::Kind::Gif);
        QCOMPARE(dialog.choice().destination, initial.destination + QStringLiteral(".gif"));
        QVERIFY(!transparent->isEnabled());
        format->setCurrentIndex(format->findData(int(ExportChoice::Kind::PngSequence)));
        QCOMPARE(dialog.choice().destination, initial.destination);
        // A saved choice comes back as it was, prefix included.
        ExportChoice saved = dialog.choice();
        ExportDialog again(saved, 9, true, true, QString(), 2, QStringLiteral("B"));
        QCOMPARE(again.choice().numbering, ExportNumbering::DrawingName);
        QCOMPARE(again.choice().prefix, QStringLiteral("c012"));
    }

    void startsFromAnotherCutsModel()
    {
        const QString other = m_dir.filePath(QStringLiteral("other-quick.ibm"));
        TrainingRequest r;
        r.drawings = std::make_shared<const std::vector<cv::Mat>>(test::movingDisc(cv::Size(64, 64), 4, 6.0, 6));
        r.settings = *presetSettings("quick");
        r.checkpointPath = other.toStdString();
        r.targetIterations = 1;
        TrainingControl control;
        QVERIFY(runTraining(r, control, {}).ok());

        const QString cut = m_dir.filePath(QStringLiteral("c003"));
        test::writeCut(cut.toStdString(), test::movingDisc(cv::Size(64, 64), 5, 4.0, 6));
        MainWindow w(testOptions());
        QVERIFY(showActive(w));
        QVERIFY(openAndWait(w, cut));
        TrainingPanel *panel = w.trainingPanel();
        QVERIFY(panel->startFromBox()->isEnabled());
        QVERIFY(panel->startFromModel().isEmpty()); // the default start unless asked
        QVERIFY(!panel->randomWeights());
        panel->setPreset(QStringLiteral("aligned"));
        panel->setDevice(QStringLiteral("cpu"));
        panel->setBudgetMinutes(0);
        panel->setTargetIterations(2);
        panel->setStartFromModel(other);
        QCOMPARE(panel->startFromModel(), other);
        QSignalSpy finished(&w, &MainWindow::trainingFinished);
        QTest::mouseClick(panel->startButton(), Qt::LeftButton);
        QVERIFY(finished.wait(300000));
        auto outcome = finished.takeFirst().first().value<TrainingOutcome>();
        QCOMPARE(outcome.kind, TrainingOutcome::Kind::Failed);
        QVERIFY2(outcome.message.contains(QStringLiteral("other-quick.ibm")) && outcome.message.contains(QStringLiteral("different network")),
                 qPrintable(outcome.message));
        QVERIFY(!QFileInfo::exists(w.session().checkpointPath));

        // Random weights train, also on a cut this short (the default would
        // start from the shipped line-art model); then the cut has its own
        // model to continue.
        panel->setStartFromModel(QString());
        QVERIFY(!panel->randomWeights());
        panel->startFromBox()->setCurrentIndex(panel->startFromBox()->findData(QStringLiteral("random")));
        QVERIFY(panel->randomWeights());
        QVERIFY(panel->startFromModel().isEmpty());
        QTest::mouseClick(panel->startButton(), Qt::LeftButton);
        QVERIFY(finished.wait(300000));
        outcome = finished.takeFirst().first().value<TrainingOutcome>();
        QVERIFY2(outcome.kind == TrainingOutcome::Kind::Finished, qPrintable(outcome.message));
        QVERIFY(QFileInfo::exists(w.session().checkpointPath));
        QVERIFY(!panel->startFromBox()->isEnabled());
        // Five drawings are too few to check the aligned preset's
        // correction on: the dock says the inbetweens will not use it.
        QVERIFY2(panel->statusText().contains(QStringLiteral("Training finished")) && panel->statusText().contains(QStringLiteral("too short")),
                 qPrintable(panel->statusText()));
    }

    // An open-ended run shows a busy bar and no loss before its first
    // iteration; once it is over the bar stands still.
    void trainingPanelAfterAnOpenEndedRun()
    {
        TrainingPanel panel;
        panel.setState(TrainingPanel::State::Idle);
        panel.setState(TrainingPanel::State::Running);
        TrainingUpdate update; // no target, no budget: open-ended
        update.smoothedLoss = -1;
        panel.showProgress(update);
        auto *bar = panel.findChild<QProgressBar *>();
        auto *figures = panel.findChild<QLabel *>(QStringLiteral("figures"));
        QVERIFY(bar && figures);
        QCOMPARE(bar->maximum(), 0);
        QVERIFY2(figures->text().endsWith(QStringLiteral("loss –")), qPrintable(figures->text()));
        update.iteration = 10;
        update.smoothedLoss = 0.0123;
        panel.showProgress(update);
        QVERIFY2(figures->text().endsWith(QStringLiteral("loss 0.0123")), qPrintable(figures->text()));
        panel.setState(TrainingPanel::State::Stopping);
        QCOMPARE(bar->maximum(), 0);
        panel.setResumableIteration(10);
        panel.setState(TrainingPanel::State::Idle);
        QCOMPARE(bar->maximum(), 1000);
        QCOMPARE(bar->value(), 0);
        QCOMPARE(bar->format(), QStringLiteral("Saved model at iteration 10"));
    }

    // An interactive export asks before it replaces files; the next
    // export of the same cut is offered the same folder, another cut's
    // its own.
    void exportAsksBeforeReplacingAndSuggestsThisCutsFolder()
    {
        StudioOptions o = testOptions();
        o.interactive = true;
        MainWindow w(o);
        QVERIFY(showActive(w));
        QVERIFY(openAndWait(w, m_cut));
        QSignalSpy exported(&w, &MainWindow::exportFinished);
        ExportChoice choice;
        choice.kind = ExportChoice::Kind::PngSequence;
        choice.destination = m_dir.filePath(QStringLiteral("asked"));
        choice.prefix = QStringLiteral("p");
        choice.includeGenerated = false;
        QVERIFY(w.startExport(choice)); // nothing there yet: no question
        QVERIFY(exported.wait(120000));
        QVERIFY(exported.takeFirst().first().value<ExportOutcome>().ok);
        QCOMPARE(w.suggestedExport().destination, choice.destination);
        const QString first = QDir(choice.destination).filePath(QStringLiteral("p_0001.png"));
        QVERIFY(QFile::remove(first)); // so "No" can be seen to write nothing

        QString asked;
        auto answer = [&asked](QMessageBox::StandardButton button) {
            QTimer::singleShot(200, [&asked, button] {
                auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
                QVERIFY(box);
                asked = box->text();
                box->button(button)->click();
            });
        };
        answer(QMessageBox::No);
        QVERIFY(!w.startExport(choice));
        QVERIFY2(asked.contains(QStringLiteral("Replace them?")) && asked.contains(QStringLiteral("p_0002.png")), qPrintable(asked));
        QCOMPARE(exported.size(), 1);
        QVERIFY(exported.takeFirst().first().value<ExportOutcome>().cancelled);
        QVERIFY(!QFileInfo::exists(first));
        answer(QMessageBox::Yes);
        QVERIFY(w.startExport(choice));
        QVERIFY(exported.wait(120000));
        QVERIFY(exported.takeFirst().first().value<ExportOutcome>().ok);
        QVERIFY(QFileInfo::exists(first));

        // Another cut: its own export folder, the other choices kept.
        const QString other = m_dir.filePath(QStringLiteral("c009"));
        test::writeCut(other.toStdString(), test::movingDisc(cv::Size(48, 32), 3, 6.0, 4));
        QVERIFY(openAndWait(w, other));
        const ExportChoice suggested = w.suggestedExport();
        QVERIFY(suggested.destination != choice.destination);
        QCOMPARE(suggested.destination, QDir(w.session().dataFolder).filePath(QStringLiteral("export")));
        QCOMPARE(suggested.prefix, QStringLiteral("p"));
    }

    void closingDuringTrainingAsks()
    {
        StudioOptions o = testOptions();
        o.interactive = true;
        auto w = std::make_unique<MainWindow>(o);
        QVERIFY(showActive(*w));
        QVERIFY(openAndWait(*w, m_cut));
        w->trainingPanel()->setTargetIterations(0);
        w->trainingPanel()->setDevice(QStringLiteral("cpu"));
        QSignalSpy progress(w->findChild<TrainingWorker *>(), &TrainingWorker::progress);
        QSignalSpy finished(w.get(), &MainWindow::trainingFinished);
        w->startTraining();
        QVERIFY(progress.wait(120000));
        // The question comes up; answer it with the given button.
        auto answer = [](const QString &button) {
            QTimer::singleShot(200, [button] {
                auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
                QVERIFY(box);
                QVERIFY(box->text().contains(QStringLiteral("save the model")));
                for (QAbstractButton *b : box->buttons())
                    if (b->text().remove(QLatin1Char('&')) == button) {
                        b->click();
                        return;
                    }
                QFAIL("no such button");
            });
        };
        answer(QStringLiteral("Cancel"));
        QVERIFY(!w->close());
        QVERIFY(w->isVisible());
        QVERIFY(w->trainingRunning()); // cancelled: it trains on
        answer(QStringLiteral("Stop and Close"));
        QVERIFY(!w->close()); // it closes once the model is saved
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.first().first().value<TrainingOutcome>().kind, TrainingOutcome::Kind::Stopped);
        QTRY_VERIFY_WITH_TIMEOUT(!w->isVisible(), 10000);
        QVERIFY(QFileInfo::exists(w->session().checkpointPath));
    }

    void readsTimingFromXdts()
    {
        // A folder with an .xdts: drawings 1, 2, 3 on twos, then an empty cel.
        const QString cut = m_dir.filePath(QStringLiteral("c002"));
        test::writeCut(cut.toStdString(), test::movingDisc(cv::Size(48, 32), 3, 6.0, 4));
        QFile xdts(QDir(cut).filePath(QStringLiteral("c002.xdts")));
        QVERIFY(xdts.open(QIODevice::WriteOnly));
        xdts.write("exchangeDigitalTimeSheet Save Data\n"
                   "{\"timeTables\":[{\"name\":\"c002\",\"duration\":8,\"fields\":[{\"fieldId\":0,\"tracks\":[{\"trackNo\":0,\"frames\":["
                   "{\"frame\":0,\"data\":[{\"id\":0,\"values\":[\"1\"]}]},"
                   "{\"frame\":2,\"data\":[{\"id\":0,\"values\":[\"2\"]}]},"
                   "{\"frame\":4,\"data\":[{\"id\":0,\"values\":[\"3\"]}]},"
                   "{\"frame\":6,\"data\":[{\"id\":0,\"values\":[\"SYMBOL_NULL_CELL\"]}]}]}]}],"
                   "\"timeTableHeaders\":[{\"fieldId\":0,\"names\":[\"A\"]}]}],\"version\":5}\n");
        xdts.close();
        MainWindow w(testOptions());
        w.show();
        QVERIFY(openAndWait(w, cut));
        QCOMPARE(w.frameCount(), 8);
        QVERIFY(w.session().xdtsPath().endsWith(QStringLiteral("c002.xdts")));
        QTest::mouseClick(w.timesheetView()->viewport(), Qt::LeftButton, {}, w.timesheetView()->cellRect(0, 3).center());
        QCOMPARE(w.currentFrame(), 3);
        QVERIFY(w.viewer()->caption().contains(QStringLiteral("2")));
        w.setCurrentFrame(6);
        QVERIFY(w.viewer()->caption().contains(tr("empty")));
    }

    void dropsAndBadFolders()
    {
        MainWindow w(testOptions());
        QSignalSpy failed(&w, &MainWindow::openFailed);
        w.openPath(m_dir.filePath(QStringLiteral("does-not-exist")));
        QCOMPARE(failed.count(), 1);
        const QString empty = m_dir.filePath(QStringLiteral("empty"));
        QDir().mkpath(empty);
        w.openPath(empty);
        QVERIFY(failed.wait(20000));
        QVERIFY(!w.session().isOpen());

        // Dropping the cut folder opens it.
        QSignalSpy opened(&w, &MainWindow::cutOpened);
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(m_cut)});
        QVERIFY(showActive(w));
        QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &drop);
        QVERIFY(opened.wait(30000));
        QCOMPARE(w.session().drawingCount(), 5);
    }

    // The export's choices (not its folder) come back in the next session.
    void remembersExportChoices()
    {
        StudioOptions o = testOptions();
        o.useSettings = true;
        QSettings().remove(QStringLiteral("export"));
        {
            MainWindow w(o);
            QVERIFY(openAndWait(w, m_cut));
            QSignalSpy exported(&w, &MainWindow::exportFinished);
            ExportChoice choice;
            choice.kind = ExportChoice::Kind::Gif;
            choice.destination = m_dir.filePath(QStringLiteral("remembered.gif"));
            choice.prefix = QStringLiteral("A");
            choice.numbering = ExportNumbering::DrawingName;
            choice.includeGenerated = false;
            choice.previewScale = 0.5;
            choice.writeXdts = false;
            QVERIFY(w.startExport(choice));
            QVERIFY(exported.wait(120000));
            QVERIFY(exported.takeFirst().first().value<ExportOutcome>().ok);
        }
        MainWindow again(o);
        QVERIFY(openAndWait(again, m_cut));
        const ExportChoice back = again.suggestedExport();
        QCOMPARE(back.kind, ExportChoice::Kind::Gif);
        QCOMPARE(back.prefix, QStringLiteral("A"));
        QCOMPARE(back.numbering, ExportNumbering::DrawingName);
        QCOMPARE(back.includeGenerated, false);
        QCOMPARE(back.previewScale, 0.5);
        QCOMPARE(back.writeXdts, false);
        // This cut's export folder, as a file of the kind's type.
        QCOMPARE(back.destination, QDir(again.session().dataFolder).filePath(QStringLiteral("export.gif")));
        QSettings().remove(QStringLiteral("export"));
    }

    void remembersRecentCuts()
    {
        StudioOptions o = testOptions();
        o.useSettings = true;
        QSettings().remove(QStringLiteral("recentCuts"));
        {
            MainWindow w(o);
            QVERIFY(openAndWait(w, m_cut));
        }
        const QStringList recent = QSettings().value(QStringLiteral("recentCuts")).toStringList();
        QCOMPARE(recent.value(0), QFileInfo(m_cut).absoluteFilePath());
        MainWindow again(o);
        QMenu *menu = again.findChild<QMenu *>();
        bool listed = false;
        for (QMenu *m : again.findChildren<QMenu *>())
            for (QAction *a : m->actions())
                listed |= a->text().contains(QDir::toNativeSeparators(QFileInfo(m_cut).absoluteFilePath()));
        QVERIFY(menu);
        QVERIFY(listed);
    }

    void opensTheSampleCut()
    {
        const QString sample = MainWindow::findSampleCut();
        if (sample.isEmpty() || QDir(sample).entryList({QStringLiteral("*.png")}).isEmpty())
            QSKIP("resources/sample_cut is not there yet");
        StudioOptions o = testOptions();
        MainWindow w(o);
        QSignalSpy opened(&w, &MainWindow::cutOpened);
        w.openSampleCut();
        QVERIFY(opened.wait(60000));
        QVERIFY(w.session().drawingCount() >= 3);
        // The sample is never written to: its project lives in the data folder.
        QVERIFY(!w.session().projectFile.startsWith(sample));
    }

    // A message longer than the status bar keeps its start and its end (the
    // folder a result went to) with the middle cut, and all of it in the
    // tooltip; a timed message clears unless another replaced it.
    void statusLineKeepsBothEndsOfALongMessage()
    {
        StatusLine line;
        line.resize(240, 20);
        line.show(); // a hidden widget gets its resize events only when shown
        QVERIFY(QTest::qWaitForWindowExposed(&line));
        const QString message = QStringLiteral("Generated ×4: 97 frames in /home/animator/projects/episode 12/cut 034/result");
        line.showText(message);
        QCOMPARE(line.fullText(), message);
        QCOMPARE(line.toolTip(), message);
        const QString shown = line.text();
        QVERIFY2(shown.size() < message.size(), qPrintable(shown));
        QVERIFY2(shown.startsWith(QStringLiteral("Gen")), qPrintable(shown));
        QVERIFY2(shown.endsWith(QStringLiteral("sult")), qPrintable(shown));
        QVERIFY2(shown.contains(QChar(0x2026)), qPrintable(shown));
        QVERIFY(line.fontMetrics().horizontalAdvance(shown) <= line.contentsRect().width());
        line.resize(2000, 20);
        QCOMPARE(line.text(), message);

        line.showText(QStringLiteral("first"), 50);
        line.showText(QStringLiteral("second"));
        QTest::qWait(150);
        QCOMPARE(line.fullText(), QStringLiteral("second"));
        line.showText(QStringLiteral("third"), 50);
        QTRY_COMPARE(line.fullText(), QString());
        QCOMPARE(line.text(), QString());
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
