// The training dock's loss plot: which decades its log axis spans and how
// far apart its labelled ticks stand (at most kLossAxisLabels, so that Qt
// Charts has room to draw them), worked out by hand from the losses'
// decades; and the plot a checkpoint's history restores.

#include "TrainingPanel.h"

#include <QtTest>

using namespace ib;

namespace {
QString spanText(const LossAxisSpan &s) { return QStringLiteral("10^%1..10^%2 every %3").arg(s.lowDecade).arg(s.highDecade).arg(s.step); }
QString spanText(int low, int high, int step) { return spanText(LossAxisSpan{low, high, step}); }
} // namespace

class TestTrainingPanel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // 0.004 lies in the decade from 10^-3, 0.3 below 10^0: four decades'
    // ticks, each labelled.
    void aFewDecadesGetATickEach() { QCOMPARE(spanText(lossAxisSpan(0.004, 0.3)), spanText(-3, 0, 1)); }

    // 3e-7 .. 0.2: decades -7 .. 0 would be eight labels; every second
    // decade, the bottom moved out to -8, gives five (-8, -6, -4, -2, 0).
    void manyDecadesGetATickEverySecond() { QCOMPARE(spanText(lossAxisSpan(3e-7, 0.2)), spanText(-8, 0, 2)); }

    // 2e-9 .. 0.05: decades -9 .. -1. Every second decade would span
    // -10 .. 0, six labels; every third spans -9 .. 0, four.
    void theEndsMovedOutCountToo() { QCOMPARE(spanText(lossAxisSpan(2e-9, 0.05)), spanText(-9, 0, 3)); }

    // One loss of 0.01 sits at the foot of its decade, not on the top edge.
    void aSingleLossGetsItsDecade() { QCOMPARE(spanText(lossAxisSpan(0.01, 0.01)), spanText(-2, -1, 1)); }

    void noPositiveLossKeepsTheStartingAxis() { QCOMPARE(spanText(lossAxisSpan(0.0, 0.1)), spanText(-3, 0, 1)); }

    // A history of 0.5, 0.1, 2e-6 and its moving average (0.5, 0.42,
    // 0.336): losses from decade -6 to below 10^0, every second decade.
    void aRestoredHistoryIsPlottedWhole()
    {
        TrainingPanel panel;
        QCOMPARE(panel.plottedPoints(), 0);
        panel.setLossHistory({0.5f, 0.1f, 2e-6f});
        QCOMPARE(panel.plottedPoints(), 3);
        QCOMPARE(spanText(panel.lossAxis()), spanText(-6, 0, 2));
        panel.clearPlot();
        QCOMPARE(panel.plottedPoints(), 0);
        QCOMPARE(spanText(panel.lossAxis()), spanText(-3, 0, 1));
    }
};

QTEST_MAIN(TestTrainingPanel)
#include "tst_trainingpanel.moc"
