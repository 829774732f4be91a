#pragma once
// Progress for the `inbetween` command: a bar with ETA on a terminal, plain
// lines when stderr is not a terminal, or one JSON object per line on stdout
// for scripts and render farms (--progress json).

#include <string>

namespace ib {

enum class ProgressStyle { Auto, Bar, Lines, Json, None };

class TerminalProgress {
public:
    explicit TerminalProgress(ProgressStyle style);
    ~TerminalProgress();

    // fraction in [0,1] or negative when unknown; etaSeconds < 0 unknown.
    // `json` is the object printed in JSON mode (without newline).
    void update(const std::string &label, double fraction, double etaSeconds, const std::string &details,
                const std::string &json);
    void finish();
    void message(const std::string &text); // a line that does not break the bar

    ProgressStyle style() const { return m_style; }

private:
    ProgressStyle m_style;
    bool m_barVisible = false;
    double m_lastLineTime = -1e9;
};

std::string formatDuration(double seconds);

} // namespace ib
