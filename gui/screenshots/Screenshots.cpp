// Renders the screenshots of docs/ (run by tools/screenshots.sh): the main
// window with a cut loaded, while training, and with generated frames under
// the onion skin. Works on the offscreen platform (QWidget::grab) or a real
// or virtual X display.
//
//   gui-screenshots OUTDIR [CUT] [--train-seconds N] [--factor 2|4]

#include "ExportDialog.h"
#include "MainWindow.h"
#include "OnionSkinPanel.h"
#include "TimesheetView.h"
#include "TrainingPanel.h"
#include "TrainingWorker.h"
#include "GenerationWorker.h"
#include "Application.h"

#include "net/Device.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>
#include <QTimer>

#include <cstdio>

using namespace ib;

namespace {

void waitFor(const std::function<bool()> &done, int timeoutMs)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
}

void pause(int ms) { waitFor([] { return false; }, ms); }

bool shoot(QWidget &w, const QString &file)
{
    pause(300);
    const QPixmap shot = w.grab();
    const bool ok = shot.save(file);
    std::fprintf(stderr, "%s %s (%dx%d)\n", ok ? "wrote" : "FAILED", qPrintable(file), shot.width(), shot.height());
    return ok;
}

} // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("InbetweenStudioScreenshots"));
    QApplication::setApplicationName(QStringLiteral("inbetween-studio"));
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("OUTDIR"), QStringLiteral("Folder for the PNGs"));
    parser.addPositionalArgument(QStringLiteral("CUT"), QStringLiteral("Cut folder (default: the sample cut)"));
    const QCommandLineOption seconds(QStringLiteral("train-seconds"), QStringLiteral("Training time before generating"), QStringLiteral("N"), QStringLiteral("300"));
    const QCommandLineOption factor(QStringLiteral("factor"), QStringLiteral("2 or 4"), QStringLiteral("F"), QStringLiteral("2"));
    const QCommandLineOption language(QStringLiteral("language"), QStringLiteral("Interface language (e.g. ja); file names get -LANG"), QStringLiteral("L"));
    parser.addOption(seconds);
    parser.addOption(factor);
    parser.addOption(language);
    parser.addHelpOption();
    parser.process(app);
    if (parser.positionalArguments().isEmpty())
        parser.showHelp(2);
    const QString out = parser.positionalArguments().at(0);
    QTranslator appTranslator, qtTranslator;
    QString suffix;
    if (parser.isSet(language)) {
        const QLocale locale(parser.value(language));
        QLocale::setDefault(locale);
        if (appTranslator.load(locale, QStringLiteral("inbetween"), QStringLiteral("_"), QStringLiteral(":/i18n")))
            QApplication::installTranslator(&appTranslator);
        if (qtTranslator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            QApplication::installTranslator(&qtTranslator);
        suffix = QLatin1Char('-') + parser.value(language);
    }
    auto name = [&](const char *base) { return QDir(out).filePath(QLatin1String(base) + suffix + QStringLiteral(".png")); };
    QDir().mkpath(out);
    configureThreads(defaultComputeThreads());

    StudioOptions options;
    options.useSettings = false;
    options.interactive = false;
    MainWindow w(options);
    w.resize(1500, 920);
    w.show();
    pause(500);

    bool opened = false, failed = false;
    QObject::connect(&w, &MainWindow::cutOpened, [&] { opened = true; });
    QObject::connect(&w, &MainWindow::openFailed, [&](const QString &m) {
        std::fprintf(stderr, "open failed: %s\n", qPrintable(m));
        failed = true;
    });
    if (parser.positionalArguments().size() > 1)
        w.openPath(parser.positionalArguments().at(1));
    else
        w.openSampleCut();
    waitFor([&] { return opened || failed; }, 120000);
    if (!opened)
        return 1;

    // 1. The cut on the timesheet and the light table.
    w.setShowGenerated(false);
    OnionSkinOptions onion = w.onionSkin();
    onion.enabled = true;
    onion.previousCount = 2;
    onion.nextCount = 2;
    w.setOnionSkin(onion);
    w.setCurrentFrame(std::min(3, w.frameCount() - 1));
    if (!shoot(w, name("screenshot-cut")))
        return 1;

    // 2. Training in progress: progress, loss plot and the prediction.
    TrainingPanel *panel = w.trainingPanel();
    panel->setPreset(QLatin1String(kDefaultPreset));
    panel->setDevice(QStringLiteral("cpu"));
    panel->setBudgetMinutes(0);
    panel->setTargetIterations(0);
    bool trained = false;
    QObject::connect(&w, &MainWindow::trainingFinished, [&] { trained = true; });
    w.startTraining();
    QElapsedTimer clock;
    clock.start();
    const int trainMs = parser.value(seconds).toInt() * 1000;
    // Wait for a preview and some plot, then keep training to the budget.
    waitFor([&] { return !panel->previewImage().isNull() && panel->plottedPoints() > 10 && clock.elapsed() > trainMs / 2; }, trainMs);
    w.stepFrames(1); // the window keeps working while it trains
    if (!shoot(w, name("screenshot-training")))
        return 1;
    waitFor([&] { return clock.elapsed() > trainMs; }, trainMs);
    w.stopTraining();
    waitFor([&] { return trained; }, 120000);

    // 3. Generated inbetweens under the onion skin.
    bool generated = false;
    QObject::connect(&w, &MainWindow::generationFinished, [&] { generated = true; });
    const int f = parser.value(factor).toInt() == 4 ? 4 : 2;
    w.generate(f);
    waitFor([&] { return generated; }, 600000);
    w.setShowGenerated(true);
    // A generated frame between the 2nd and 3rd drawings.
    int frame = 0;
    const Timesheet &sheet = w.session().displaySheet(true);
    for (int i = 0; i < sheet.duration && !sheet.columns.empty(); ++i)
        if (sheet.columns[0].at(i).isGenerated() && sheet.columns[0].at(i).from == w.session().idForIndex(2)) {
            frame = i;
            break;
        }
    w.setCurrentFrame(frame);
    onion.previousCount = 2;
    onion.nextCount = 2;
    w.setOnionSkin(onion);
    if (!shoot(w, name("screenshot-generated")))
        return 1;
    w.viewer()->zoomToActualSize();
    shoot(*w.viewer(), name("screenshot-onion-detail"));

    // 4. The export dialog.
    ExportChoice choice;
    choice.destination = QDir(w.session().dataFolder).filePath(QStringLiteral("export"));
    const QString column = w.session().sheet().columns.empty() ? QString() : QString::fromStdString(w.session().sheet().columns[0].name);
    ExportDialog dialog(choice, w.frameCount(), true, true, QString(), w.session().factor(), column, &w);
    dialog.show();
    dialog.adjustSize();
    shoot(dialog, name("screenshot-export"));
    return 0;
}
