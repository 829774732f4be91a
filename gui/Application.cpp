#include "Application.h"
#include "MainWindow.h"

#include "net/Device.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QElapsedTimer>
#include <QTimer>

#include <cstdio>
#include <unistd.h>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace ib {

namespace {
// Seconds since this process started (Linux), or −1.
double processAgeSeconds()
{
    QFile stat(QStringLiteral("/proc/self/stat")), uptime(QStringLiteral("/proc/uptime"));
    if (!stat.open(QIODevice::ReadOnly) || !uptime.open(QIODevice::ReadOnly))
        return -1;
    const QByteArray s = stat.readAll();
    // Field 22 (starttime, clock ticks after boot) counts from after the ")".
    const QList<QByteArray> fields = s.mid(s.lastIndexOf(')') + 2).split(' ');
    if (fields.size() < 20)
        return -1;
    const double start = fields[19].toDouble() / double(sysconf(_SC_CLK_TCK));
    return uptime.readAll().split(' ').value(0).toDouble() - start;
}
} // namespace

int defaultComputeThreads() { return std::max(1, physicalCoreCount() - 1); }

int runStudio(int argc, char **argv)
{
    QElapsedTimer sinceMain;
    sinceMain.start();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("InbetweenStudio"));
    QApplication::setApplicationName(QStringLiteral("inbetween-studio"));
    QApplication::setApplicationVersion(QStringLiteral(IB_VERSION));
    QApplication::setApplicationDisplayName(QStringLiteral("Inbetween Studio"));
    QGuiApplication::setDesktopFileName(QStringLiteral("inbetween-studio"));

    // Translations: our catalogue is compiled in (translations/, shared with
    // the engine and the CLI); Qt's own comes from qt6-translations-l10n.
    // The language follows the system unless Preferences names one (read
    // once here, so a change there takes effect on the next start).
    const QString language = QSettings().value(QLatin1String(kLanguageSetting)).toString();
    const QLocale locale = language.isEmpty() ? QLocale() : QLocale(language);
    QLocale::setDefault(locale);
    QTranslator qtTranslator, appTranslator;
    if (appTranslator.load(locale, QStringLiteral("inbetween"), QStringLiteral("_"), QStringLiteral(":/i18n")))
        QApplication::installTranslator(&appTranslator);
    if (qtTranslator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QApplication::installTranslator(&qtTranslator);

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("ib::Application", "Inbetweening for animators: train on a cut, generate its inbetweens."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("PATH"),
                                 QApplication::translate("ib::Application", "A cut folder, drawing files, or an .ibproj project to open."));
    const QCommandLineOption threads(QStringLiteral("threads"),
                                     QApplication::translate("ib::Application", "Compute threads for training and generation (default: cores − 1)."),
                                     QStringLiteral("N"));
    parser.addOption(threads);
    parser.process(app);

    int n = defaultComputeThreads();
    bool ok = false;
    const int fromEnv = qEnvironmentVariableIntValue("IB_THREADS", &ok);
    if (ok && fromEnv > 0)
        n = fromEnv;
    if (parser.isSet(threads)) {
        const int v = parser.value(threads).toInt(&ok);
        if (ok && v > 0)
            n = v;
    }
    configureThreads(n);

    MainWindow window;
    window.show();
    if (qEnvironmentVariableIsSet("IB_STARTUP_BENCHMARK")) {
        // Benchmark hook: report when the window is up, then quit.
        QTimer::singleShot(0, &app, [&] {
            std::fprintf(stderr, "window shown %lld ms after main(), %.2f s after the process started\n",
                         static_cast<long long>(sinceMain.elapsed()), processAgeSeconds());
            QCoreApplication::quit();
        });
    }
    const QStringList paths = parser.positionalArguments();
    if (paths.size() == 1)
        window.openPath(paths.front());
    else if (paths.size() > 1)
        window.openFiles(paths);
    return app.exec();
}

} // namespace ib
