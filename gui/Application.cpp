#include "Application.h"
#include "FrameCache.h"
#include "MainWindow.h"

#include "net/Device.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QElapsedTimer>
#include <QTimer>

#include <cstdio>
#include <memory>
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

// Benchmark hook (IB_STARTUP_BENCHMARK set; tools/startup-benchmark.sh):
// reports on stderr when the main window has painted for the first time
// and, when a cut was named, when its first drawing is on screen, then
// quits. Times count from main() and from the process start, which
// includes loading the shared libraries.
class StartupProbe : public QObject {
public:
    StartupProbe(MainWindow *window, QElapsedTimer sinceMain, bool waitForDrawing)
        : m_window(window), m_sinceMain(sinceMain), m_waitForDrawing(waitForDrawing)
    {
        window->installEventFilter(this);
        if (waitForDrawing) {
            QObject::connect(window->frameCache(), &FrameCache::frameReady, this, [this] {
                // The decoded drawing is shown by the window's own handler of
                // this signal; report after the repaint that follows.
                QTimer::singleShot(0, this, [this] {
                    m_window->repaint();
                    report("first drawing shown");
                    QCoreApplication::quit();
                });
            }, Qt::QueuedConnection);
        }
    }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (!m_painted && watched == m_window && event->type() == QEvent::Paint) {
            m_painted = true;
            QTimer::singleShot(0, this, [this] {
                report("window painted");
                if (!m_waitForDrawing)
                    QCoreApplication::quit();
            });
        }
        return false;
    }

private:
    void report(const char *what) const
    {
        std::fprintf(stderr, "%s %lld ms after main(), %.2f s after the process started\n", what,
                     static_cast<long long>(m_sinceMain.elapsed()), processAgeSeconds());
    }
    MainWindow *m_window;
    QElapsedTimer m_sinceMain; // a copy runs from the same start
    bool m_waitForDrawing;
    bool m_painted = false;
};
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
    std::unique_ptr<StartupProbe> probe;
    if (qEnvironmentVariableIsSet("IB_STARTUP_BENCHMARK"))
        probe = std::make_unique<StartupProbe>(&window, sinceMain, !parser.positionalArguments().isEmpty());
    window.show();
    const QStringList paths = parser.positionalArguments();
    if (paths.size() == 1)
        window.openPath(paths.front());
    else if (paths.size() > 1)
        window.openFiles(paths);
    return app.exec();
}

} // namespace ib
