#pragma once
// Pieces shared by the subcommands: option parsing helpers, messages,
// interrupt handling.

#include "cli/TerminalProgress.h"
#include "io/Cut.h"
#include "training/TrainingSettings.h"
#include "util/CancelToken.h"
#include "util/Status.h"

#include <QCommandLineParser>
#include <QString>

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
