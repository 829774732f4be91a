#pragma once
// Pieces shared by the subcommands: option parsing helpers, messages,
// interrupt handling.

#include "cli/TerminalProgress.h"
#include "io/Cut.h"
#include "training/TrainingSettings.h"
#include "util/CancelToken.h"
#include "util/Status.h"

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>

#include <chrono>
#include <functional>
#include <optional>
#include <thread>

namespace ib::cli {

// Prints the status (when not ok) and returns its exit code.
int report(const Status &status);
int usageError(const QString &message);

void printLine(const QString &text);   // stdout
void printError(const QString &text);  // stderr

// Parses the parser and handles --help; returns an exit code to stop with,
// or nothing to go on.
std::optional<int> parseOrExit(QCommandLineParser &parser, const QStringList &arguments, const QString &description);

std::optional<ProgressStyle> parseProgressStyle(const QString &name);

// The preset plus overrides from the command line. Fails for unknown names.
Result<TrainingSettings> settingsFromOptions(const QString &preset, const QString &mode, const QString &precision,
                                             const Cut &cut);

// The --seed option of the commands that train, and its value: sets
// settings.seed where the option is given, or returns a usage error's exit
// code where its value is not a whole number from 0 up.
QCommandLineOption seedOption();
std::optional<int> applySeedOption(const QCommandLineParser &parser, const QCommandLineOption &seed,
                                   TrainingSettings &settings);

// One JSON object on one line, for --progress json.
QString jsonLine(const QJsonObject &object);

// Progress of work counted in frames (generate, export): the bar with its
// ETA, or one line {"event":"progress","frame","frames_total","eta_seconds"}.
class FrameProgress {
public:
    FrameProgress(TerminalProgress &bar, QString label);
    void update(int framesDone, int framesTotal);

private:
    TerminalProgress &m_bar;
    std::string m_label;
    std::chrono::steady_clock::time_point m_started = std::chrono::steady_clock::now();
};

// Calls `onInterrupt` (from a watcher thread) when SIGINT or SIGTERM arrives
// while this object lives.
class InterruptWatcher {
public:
    explicit InterruptWatcher(std::function<void()> onInterrupt);
    ~InterruptWatcher();

private:
    std::function<void()> m_onInterrupt;
    std::atomic<bool> m_done{false};
    std::thread m_thread;
};

} // namespace ib::cli
