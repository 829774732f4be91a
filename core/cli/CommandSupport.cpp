#include "cli/CommandSupport.h"
#include "cli/Commands.h"

#include <QCoreApplication>
#include <QJsonDocument>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>

namespace ib::cli {

namespace {
struct CliText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};
std::atomic<bool> g_interrupted{false};
extern "C" void onSignal(int) { g_interrupted.store(true); }
} // namespace

bool interrupted() { return g_interrupted.load(); }

void installInterruptHandlers()
{
    struct sigaction sa = {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

InterruptWatcher::InterruptWatcher(std::function<void()> onInterrupt)
    : m_onInterrupt(std::move(onInterrupt))
{
    m_thread = std::thread([this] {
        while (!m_done.load()) {
            if (g_interrupted.load()) {
                m_onInterrupt();
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    });
}

InterruptWatcher::~InterruptWatcher()
{
    m_done.store(true);
    m_thread.join();
}

QString jsonLine(const QJsonObject &object)
{
    return QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Compact));
}

FrameProgress::FrameProgress(TerminalProgress &bar, QString label)
    : m_bar(bar), m_label(label.toStdString())
{
}

void FrameProgress::update(int framesDone, int framesTotal)
{
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_started).count();
    const double eta = framesDone > 0 ? elapsed / framesDone * (framesTotal - framesDone) : -1;
    QJsonObject o;
    o[QStringLiteral("event")] = QStringLiteral("progress");
    o[QStringLiteral("frame")] = framesDone;
    o[QStringLiteral("frames_total")] = framesTotal;
    o[QStringLiteral("eta_seconds")] = eta;
    m_bar.update(m_label, framesTotal > 0 ? double(framesDone) / framesTotal : -1, eta,
                 CliText::tr("frame %1/%2").arg(framesDone).arg(framesTotal).toStdString(), jsonLine(o).toStdString());
}

void printLine(const QString &text)
{
    std::fprintf(stdout, "%s\n", text.toLocal8Bit().constData());
    std::fflush(stdout);
}

void printError(const QString &text)
{
    std::fprintf(stderr, "%s\n", text.toLocal8Bit().constData());
}

int report(const Status &status)
{
    if (!status.ok())
        printError(CliText::tr("inbetween: %1").arg(QString::fromStdString(status.message)));
    return exitCodeFor(status.code);
}

int usageError(const QString &message)
{
    printError(CliText::tr("inbetween: %1").arg(message));
    return exitCodeFor(StatusCode::UsageError);
}

QCommandLineOption seedOption()
{
    return QCommandLineOption(QStringLiteral("seed"), CliText::tr("Random seed of the training (default 1)."),
                              QStringLiteral("N"));
}

std::optional<int> applySeedOption(const QCommandLineParser &parser, const QCommandLineOption &seed, TrainingSettings &settings)
{
    if (!parser.isSet(seed))
        return std::nullopt;
    bool ok = false;
    const qulonglong value = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return usageError(CliText::tr("--seed needs a whole number from 0 up, not \"%1\"").arg(parser.value(seed)));
    settings.seed = value;
    return std::nullopt;
}

std::optional<int> parseOrExit(QCommandLineParser &parser, const QStringList &arguments, const QString &description)
{
    parser.setApplicationDescription(description);
    const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")}, CliText::tr("Show this help."));
    parser.addOption(help);
    QStringList all = arguments;
    all.prepend(QStringLiteral("inbetween"));
    if (!parser.parse(all))
        return usageError(parser.errorText());
    if (parser.isSet(help)) {
        std::fprintf(stdout, "%s", parser.helpText().toLocal8Bit().constData());
        return 0;
    }
    return std::nullopt;
}

std::optional<ProgressStyle> parseProgressStyle(const QString &name)
{
    if (name == QLatin1String("auto")) return ProgressStyle::Auto;
    if (name == QLatin1String("bar")) return ProgressStyle::Bar;
    if (name == QLatin1String("lines")) return ProgressStyle::Lines;
    if (name == QLatin1String("json")) return ProgressStyle::Json;
    if (name == QLatin1String("none")) return ProgressStyle::None;
    return std::nullopt;
}

Result<TrainingSettings> settingsFromOptions(const QString &preset, const QString &mode, const QString &precision, const Cut &cut)
{
    auto settings = presetSettings(preset.toStdString());
    if (!settings) {
        QStringList names;
        for (const auto &n : presetNames())
            names << QString::fromStdString(n);
        return Status::usage(CliText::tr("Unknown preset '%1' (choose %2)").arg(preset, names.join(QStringLiteral(", "))).toStdString());
    }
    if (mode == QLatin1String("scan"))
        settings->mode = DrawingMode::Scan;
    else if (mode == QLatin1String("cel"))
        settings->mode = DrawingMode::Cel;
    else if (mode == QLatin1String("auto")) {
        // The paper's presets name their material; the others look at the drawings.
        if (preset != QLatin1String("scan") && preset != QLatin1String("cell") && preset != QLatin1String("scan-rotate"))
            settings->mode = detectMode(cut);
    } else
        return Status::usage(CliText::tr("Unknown mode '%1' (use auto, scan or cel)").arg(mode).toStdString());
    if (precision == QLatin1String("bf16"))
        settings->precision = Precision::BFloat16;
    else if (precision == QLatin1String("fp32"))
        settings->precision = Precision::Float32;
    else if (precision != QLatin1String("auto"))
        return Status::usage(CliText::tr("Unknown precision '%1' (use fp32 or bf16)").arg(precision).toStdString());
    return *settings;
}

} // namespace ib::cli
