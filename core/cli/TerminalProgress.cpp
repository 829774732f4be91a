#include "cli/TerminalProgress.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace ib {

namespace {
double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

std::string formatDuration(double seconds)
{
    if (seconds < 0 || !std::isfinite(seconds))
        return "--:--";
    const long s = long(std::lround(seconds));
    char buffer[32];
    if (s >= 3600)
        std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else
        std::snprintf(buffer, sizeof buffer, "%02ld:%02ld", s / 60, s % 60);
    return buffer;
}

TerminalProgress::TerminalProgress(ProgressStyle style)
    : m_style(style)
{
    if (m_style == ProgressStyle::Auto)
        m_style = isatty(STDERR_FILENO) ? ProgressStyle::Bar : ProgressStyle::Lines;
}

TerminalProgress::~TerminalProgress() { finish(); }

void TerminalProgress::update(const std::string &label, double fraction, double eta, const std::string &details,
                              const std::string &json)
{
    switch (m_style) {
    case ProgressStyle::Json:
        std::fprintf(stdout, "%s\n", json.c_str());
        std::fflush(stdout);
        break;
    case ProgressStyle::Bar: {
        constexpr int width = 30;
        std::string bar;
        if (fraction >= 0) {
            const int filled = int(std::lround(std::min(1.0, fraction) * width));
            bar = "[" + std::string(size_t(filled), '#') + std::string(size_t(width - filled), '.') + "]";
        }
        std::fprintf(stderr, "\r\033[K%s %s %s ETA %s", label.c_str(), bar.c_str(), details.c_str(), formatDuration(eta).c_str());
        std::fflush(stderr);
        m_barVisible = true;
        break;
    }
    case ProgressStyle::Lines: {
        const double t = now();
        if (t - m_lastLineTime < 10.0 && fraction < 1.0)
            return;
        m_lastLineTime = t;
        std::fprintf(stderr, "%s %s ETA %s\n", label.c_str(), details.c_str(), formatDuration(eta).c_str());
        break;
    }
    case ProgressStyle::Auto:
    case ProgressStyle::None:
        break;
    }
}

void TerminalProgress::finish()
{
    if (m_barVisible) {
        std::fprintf(stderr, "\n");
        m_barVisible = false;
    }
}

void TerminalProgress::message(const std::string &text)
{
    finish();
    std::fprintf(stderr, "%s\n", text.c_str());
}

} // namespace ib
