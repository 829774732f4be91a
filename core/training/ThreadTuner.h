#pragma once
// Chooses the intra-op thread count of a training run from the run's own
// step times. configureThreads() gives LibTorch one thread per physical
// core, which is best on an idle machine; when another process keeps a
// core busy, a step that waits for its slowest thread can take several
// times longer than with one thread fewer (measured on the 2-core machine:
// the quick preset kept 36 % of its idle speed with two threads). The
// tuner measures windows of steps at the current count, now and then tries
// a neighbouring count for one window, and keeps whichever ran faster.
//
// Plain arithmetic on the durations it is given: no clocks, no threads, no
// LibTorch, so it is tested with made-up timings. Not thread-safe; the
// training thread owns it.

namespace ib {

struct ThreadTunerOptions {
    int maxThreads = 1;             // the configured count, and the upper bound
    int settleSteps = 2;            // steps ignored after a change (oneDNN rebuilds its kernels)
    int windowSteps = 6;            // steps per measurement window...
    double windowSeconds = 10;      // ...or fewer, once they add up to this (at least 3)
    double probeIntervalSeconds = 30; // run time between probes; doubles after each failed one
    double maxProbeIntervalSeconds = 240;
    double margin = 0.05;           // a probe must be this much faster to be kept
    double changeToReprobe = 0.2;   // a window this much slower or faster than the last one probes again soon
};

class ThreadTuner {
public:
    explicit ThreadTuner(const ThreadTunerOptions &options);

    // The count to run the next step with.
    int threads() const { return m_threads; }

    // One step's compute time (seconds) ending at run time `now` (seconds);
    // returns the count for the next step.
    int onStep(double stepSeconds, double now);

    // How many times the count changed (for notes and tests).
    int changes() const { return m_changes; }

private:
    void beginWindow(int threads);
    void clearWindow();
    double windowMedian();

    ThreadTunerOptions m_options;
    int m_threads;
    int m_settled = 0;               // steps seen since the last change
    double m_samples[64] = {};
    int m_sampleCount = 0;
    double m_sampleSum = 0;

    bool m_probing = false;
    int m_homeThreads;               // the count a probe returns to
    double m_homeMedian = -1;        // its last window's median step time
    double m_lastProbe = 0;
    double m_probeInterval;
    int m_nextDirection = -1;        // try one thread fewer first
    int m_changes = 0;
};

} // namespace ib
