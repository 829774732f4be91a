#include "training/ThreadTuner.h"

#include <algorithm>
#include <cmath>

namespace ib {

ThreadTuner::ThreadTuner(const ThreadTunerOptions &options)
    : m_options(options), m_threads(std::max(1, options.maxThreads)), m_homeThreads(m_threads),
      m_probeInterval(options.probeIntervalSeconds)
{
    m_options.windowSteps = std::clamp(m_options.windowSteps, 3, int(sizeof(m_samples) / sizeof(m_samples[0])));
    m_lastProbe = -m_probeInterval; // the first full window probes at once
}

void ThreadTuner::beginWindow(int threads)
{
    if (threads != m_threads)
        ++m_changes;
    m_threads = threads;
    m_settled = 0;
    clearWindow();
}

void ThreadTuner::clearWindow()
{
    m_sampleCount = 0;
    m_sampleSum = 0;
}

// Sorts the samples in place: the window is cleared after its median.
double ThreadTuner::windowMedian()
{
    std::sort(m_samples, m_samples + m_sampleCount);
    const int n = m_sampleCount;
    return n % 2 ? m_samples[n / 2] : 0.5 * (m_samples[n / 2 - 1] + m_samples[n / 2]);
}

int ThreadTuner::onStep(double stepSeconds, double now)
{
    if (m_options.maxThreads <= 1)
        return m_threads;
    if (m_settled < m_options.settleSteps) {
        ++m_settled;
        return m_threads;
    }
    m_samples[m_sampleCount++] = stepSeconds;
    m_sampleSum += stepSeconds;
    const bool full = m_sampleCount >= 3 && (m_sampleCount >= m_options.windowSteps || m_sampleSum >= m_options.windowSeconds);
    if (!full)
        return m_threads;
    const double median = windowMedian();

    if (m_probing) {
        // The probe's window is done: keep it if clearly faster.
        m_probing = false;
        m_lastProbe = now;
        if (median < m_homeMedian * (1 - m_options.margin)) {
            m_homeThreads = m_threads;
            m_homeMedian = median;
            m_probeInterval = m_options.probeIntervalSeconds;
            // Same direction next time: the best may be further along.
            clearWindow();
            return m_threads;
        }
        m_nextDirection = -m_nextDirection;
        m_probeInterval = std::min(std::max(m_probeInterval * 2, m_options.probeIntervalSeconds), m_options.maxProbeIntervalSeconds);
        beginWindow(m_homeThreads);
        return m_threads;
    }

    // A window at the home count. A clear change of speed (another program
    // started or ended) makes the next probe due now.
    if (m_homeMedian > 0 && std::abs(median - m_homeMedian) > m_options.changeToReprobe * m_homeMedian)
        m_probeInterval = 0;
    m_homeMedian = median;
    clearWindow();
    if (now - m_lastProbe < m_probeInterval)
        return m_threads;
    int candidate = m_homeThreads + m_nextDirection;
    if (candidate < 1 || candidate > m_options.maxThreads) {
        m_nextDirection = -m_nextDirection;
        candidate = m_homeThreads + m_nextDirection;
    }
    if (candidate < 1 || candidate > m_options.maxThreads)
        return m_threads;
    m_probing = true;
    beginWindow(candidate);
    return m_threads;
}

} // namespace ib
