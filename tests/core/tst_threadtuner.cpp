// ThreadTuner with made-up step times: a machine where every step takes a
// known time per thread count, and the choices worked out by hand from the
// tuner's rules (2 settling steps after a change, windows of 6 steps or 10
// seconds with at least 3, a probe kept only when 5 % faster, probes every
// 30 s doubling after each failure up to 240 s).
#include "training/ThreadTuner.h"

#include <QtTest>

#include <functional>

using namespace ib;

namespace {
// Runs `steps` steps; `stepTime(threads, now)` says how long one takes.
struct Simulation {
    ThreadTuner tuner;
    double now = 0;
    int steps = 0;
    int stepsAtOne = 0;

    explicit Simulation(int maxThreads) : tuner(options(maxThreads)) {}
    static ThreadTunerOptions options(int maxThreads)
    {
        ThreadTunerOptions o;
        o.maxThreads = maxThreads;
        return o;
    }
    void run(int count, const std::function<double(int threads)> &stepTime)
    {
        for (int i = 0; i < count; ++i) {
            const int threads = tuner.threads();
            const double t = stepTime(threads);
            now += t;
            ++steps;
            stepsAtOne += threads == 1;
            tuner.onStep(t, now);
        }
    }
};

double idleMachine(int threads) { return threads == 2 ? 0.10 : 0.18; }
double busyMachine(int threads) { return threads == 2 ? 0.40 : 0.25; }
} // namespace

class TestThreadTuner : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void oneThreadNeverChanges()
    {
        Simulation sim(1);
        sim.run(500, busyMachine);
        QCOMPARE(sim.tuner.threads(), 1);
        QCOMPARE(sim.tuner.changes(), 0);
    }

    void busyMachineMovesToFewerThreads()
    {
        Simulation sim(2);
        // Steps 1–2 settle, 3–8 measure two threads (median 0.40): the
        // probe of one thread starts with step 9.
        sim.run(8, busyMachine);
        QCOMPARE(sim.tuner.threads(), 1);
        // Steps 9–10 settle, 11–16 measure one thread (0.25 < 0.95 × 0.40):
        // kept.
        sim.run(8, busyMachine);
        QCOMPARE(sim.tuner.threads(), 1);
        QCOMPARE(sim.tuner.changes(), 1);
        // Later probes of two threads fail and return to one.
        sim.run(2000, busyMachine);
        QCOMPARE(sim.tuner.threads(), 1);
        QVERIFY(sim.stepsAtOne > 0.97 * sim.steps);
    }

    void idleMachineKeepsAllThreadsAndProbesRarely()
    {
        Simulation sim(2);
        sim.run(8, idleMachine);
        QCOMPARE(sim.tuner.threads(), 1); // the first probe
        sim.run(8, idleMachine);
        QCOMPARE(sim.tuner.threads(), 2); // 0.18 is slower than 0.10: back
        QCOMPARE(sim.tuner.changes(), 2);
        // 600 s of training: probes after about 60, 120, 240 and 240 s more
        // (at ~61, ~181, ~421 s), 8 steps each.
        while (sim.now < 600)
            sim.run(1, idleMachine);
        QCOMPARE(sim.tuner.threads(), 2);
        QCOMPARE(sim.stepsAtOne, 8 * 4);
    }

    void loadGoingAwayBringsThreadsBack()
    {
        Simulation sim(2);
        sim.run(16, busyMachine);
        QCOMPARE(sim.tuner.threads(), 1);
        // The other program ends: one thread now takes 0.18 instead of 0.25,
        // a 28 % change, so the next window (2 settle steps are long past;
        // 6 samples) probes two threads at once, and keeps them.
        sim.run(6, idleMachine);
        QCOMPARE(sim.tuner.threads(), 2);
        sim.run(8, idleMachine);
        QCOMPARE(sim.tuner.threads(), 2);
    }

    void slowStepsUseShorterWindows()
    {
        // 8 s and 5 s steps: windows end after 3 steps (≥ 10 s).
        Simulation sim(2);
        sim.run(5, [](int threads) { return threads == 2 ? 8.0 : 5.0; });
        QCOMPARE(sim.tuner.threads(), 1);
        sim.run(5, [](int threads) { return threads == 2 ? 8.0 : 5.0; });
        QCOMPARE(sim.tuner.threads(), 1);
        QCOMPARE(sim.tuner.changes(), 1);
    }

    void probesBothDirectionsFromTheMiddle()
    {
        // Four threads allowed, three best: from 4 the tuner tries 3 (kept),
        // then 2 (slower, back to 3), then 4 (slower, back to 3).
        Simulation sim(4);
        auto time = [](int threads) { return threads == 3 ? 0.10 : threads == 4 ? 0.13 : threads == 2 ? 0.15 : 0.3; };
        sim.run(16, time);
        QCOMPARE(sim.tuner.threads(), 3);
        while (sim.now < 200)
            sim.run(1, time);
        QCOMPARE(sim.tuner.threads(), 3);
    }
};

QTEST_GUILESS_MAIN(TestThreadTuner)
#include "tst_threadtuner.moc"
