// Loss weights and the objective against values worked out by hand.
#include "TestSupport.h"
#include "net/InbetweenNet.h"
#include "training/Loss.h"

#include <QtTest>

using namespace ib;
using torch::indexing::Slice;

namespace {
// A white 1×3×H×W target.
torch::Tensor white(int h, int w) { return torch::ones({1, 3, h, w}); }
float pixel(const torch::Tensor &t, int y, int x) { return t.index({0, 0, y, x}).item<float>(); }
} // namespace

class TestLoss : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { test::useTestThreads(); }

    // 7×7 white with one black pixel at (3,3): f = 1 there, 0 elsewhere.
    // box5(f) = 1 within Chebyshev distance 2 of (3,3), else 0 → clamp [1/20, 1].
    void scanWeightsSinglePixel()
    {
        torch::Tensor t = white(7, 7);
        t.index_put_({0, Slice(), 3, 3}, 0.f);
        const torch::Tensor w = scanWeights(t);
        QCOMPARE(pixel(w, 3, 3), 1.f);
        QCOMPARE(pixel(w, 1, 5), 1.f);   // distance 2
        QCOMPARE(pixel(w, 0, 3), 0.05f); // distance 3
        QCOMPARE(pixel(w, 6, 6), 0.05f);
    }

    // Grey ink: the pixel (2,2) has RGB (0.9, 0.7, 0.8) → f = 1 − 0.7 = 0.3;
    // (2,3) has (0.8,0.8,0.8) → f = 0.2. box5 at (2,2) sums both = 0.5; at
    // (2,5) only (2,3) is inside its window → 0.2; at (2,6) nothing → 0.05.
    void scanWeightsUseChannelMinimum()
    {
        torch::Tensor t = white(5, 8);
        t.index_put_({0, 0, 2, 2}, 0.9f);
        t.index_put_({0, 1, 2, 2}, 0.7f);
        t.index_put_({0, 2, 2, 2}, 0.8f);
        t.index_put_({0, Slice(), 2, 3}, 0.8f);
        const torch::Tensor w = scanWeights(t);
        QVERIFY(std::abs(pixel(w, 2, 2) - 0.5f) < 1e-6);
        QVERIFY(std::abs(pixel(w, 2, 5) - 0.2f) < 1e-6);
        QCOMPARE(pixel(w, 2, 6), 0.05f);
        QVERIFY(std::abs(pixel(w, 4, 0) - 0.3f) < 1e-6); // window rows 2..6, cols -2..2 holds (2,2) only
    }

    // 9×9 white (f0 = 100) with (4,4) at gray 0.999 (f0 = 99.9).
    // Laplacian: centre |400 − 4·99.9| = 0.4; its 4-neighbours
    // |3·100 + 99.9 − 400| = 0.1; zero elsewhere (edges replicated: 0).
    // box5 at (4,4): 0.4 + 4·0.1 = 0.8. At (4,6): window cols 4..8 holds the
    // centre and the neighbours (3,4),(5,4),(4,5) → 0.7. At (4,7): window cols
    // 5..9 holds only (4,5) → 0.1. At (0,0): 0 → 1/20.
    void celWeightsLaplacian()
    {
        torch::Tensor t = white(9, 9);
        t.index_put_({0, Slice(), 4, 4}, 0.999f);
        const torch::Tensor w = celWeights(t);
        QVERIFY(std::abs(pixel(w, 4, 4) - 0.8f) < 1e-3);
        QVERIFY(std::abs(pixel(w, 4, 6) - 0.7f) < 1e-3);
        QVERIFY(std::abs(pixel(w, 4, 7) - 0.1f) < 1e-3);
        QCOMPARE(pixel(w, 0, 0), 0.05f);
    }

    // Colour enters through the luma: only G changes by 0.01 at (4,4) →
    // f0 changes by 100·0.587·0.01 = 0.587; centre Laplacian 4·0.587 = 2.348
    // → box5 ≥ 1 → clamped to 1 at the centre; at (4,7): one neighbour 0.587.
    void celWeightsUseLuma()
    {
        torch::Tensor t = white(9, 9);
        t.index_put_({0, 1, 4, 4}, 0.99f);
        const torch::Tensor w = celWeights(t);
        QCOMPARE(pixel(w, 4, 4), 1.f);
        QVERIFY(std::abs(pixel(w, 4, 7) - 0.587f) < 1e-3);
    }

    // mean(w·(x−t)²) over 1×3×2×2: weights (1, 0.5; 0.25, 0), error 0.2
    // everywhere → (0.04·(1+0.5+0.25+0)·3) / 12 = 0.0175.
    void weightedMeanSquaredError()
    {
        const torch::Tensor target = torch::zeros({1, 3, 2, 2});
        const torch::Tensor output = torch::full({1, 3, 2, 2}, 0.2f);
        const torch::Tensor w = torch::tensor({1.f, 0.5f, 0.25f, 0.f}).view({1, 1, 2, 2});
        QVERIFY(std::abs(weightedMse(output, target, w).item<float>() - 0.0175f) < 1e-7);
    }

    // Blank paper target: every weight is 1/20. High output off by 0.1 →
    // 0.05·0.01 = 5e-4; low output off by 0.2 → 0.05·0.04 = 2e-3; the
    // objective is their average, 1.25e-3.
    void objectiveAveragesBothOutputs()
    {
        const torch::Tensor target = white(16, 16);
        const torch::Tensor high = target + 0.1;
        const torch::Tensor low = halfSize(target) + 0.2;
        const float loss = inbetweenLoss(high, low, target, DrawingMode::Scan).item<float>();
        QVERIFY(std::abs(loss - 1.25e-3f) < 1e-7);
    }

    // Weight 1 where the base's gray (0.299 R + 0.587 G + 0.114 B) is below
    // 0.99, 1/20 elsewhere. (1,1) grey 0.98 → ink; (2,2) RGB (1, 0.99, 0.99)
    // → gray 0.299 + 0.686·0.99 = 0.99214 → paper; (0,3) black → ink.
    void eraseWeightsMarkTheBaseInk()
    {
        torch::Tensor base = white(4, 4);
        base.index_put_({0, Slice(), 1, 1}, 0.98f);
        base.index_put_({0, 1, 2, 2}, 0.99f);
        base.index_put_({0, 2, 2, 2}, 0.99f);
        base.index_put_({0, Slice(), 0, 3}, 0.f);
        const torch::Tensor w = eraseWeights(base);
        QCOMPARE(w.size(1), int64_t(1));
        QCOMPARE(pixel(w, 1, 1), 1.f);
        QCOMPARE(pixel(w, 0, 3), 1.f);
        QCOMPARE(pixel(w, 2, 2), 0.05f);
        QCOMPARE(pixel(w, 3, 0), 0.05f);
    }

    // 8×8. Misplaced ink: the base has a black 2×2 block at rows 0-1, cols
    // 0-1, the target is blank, and the output keeps the block. High: 4
    // pixels × 3 channels off by 1 at weight 1 → 12/192 = 0.0625; low (4×4):
    // one black pixel off by 1 → 3/48 = 0.0625; the objective 0.0625. The
    // target's scan weights would put 1/20 there (0.003125).
    // A missing line: the target has the block at rows 4-5, cols 4-5, the
    // base and the output are blank. The base's paper weighs 1/20: high
    // 12·0.05/192 = 0.003125, low 3·0.05/48 = 0.003125.
    void eraseLossWeighsTheBaseNotTheTarget()
    {
        torch::Tensor base = white(8, 8);
        base.index_put_({0, Slice(), Slice(0, 2), Slice(0, 2)}, 0.f);
        const torch::Tensor blank = white(8, 8);
        const float kept = eraseLoss(base, halfSize(base), blank, base).item<float>();
        QVERIFY(std::abs(kept - 0.0625f) < 1e-7);
        const float asPaper = inbetweenLoss(base, halfSize(base), blank, DrawingMode::Scan).item<float>();
        QVERIFY(std::abs(asPaper - 0.003125f) < 1e-7);

        torch::Tensor target = white(8, 8);
        target.index_put_({0, Slice(), Slice(4, 6), Slice(4, 6)}, 0.f);
        const float missing = eraseLoss(blank, halfSize(blank), target, blank).item<float>();
        QVERIFY(std::abs(missing - 0.003125f) < 1e-7);

        // Training minimises that for an erase-only network, the paper's
        // objective for any other.
        NetworkConfig network;
        network.residualFromFirst = network.eraseOnly = true;
        const NetOutput keptOutput{base, halfSize(base)};
        QVERIFY(std::abs(trainingLoss(network, DrawingMode::Scan, keptOutput, blank, base).item<float>() - 0.0625f) < 1e-7);
        network.eraseOnly = false;
        QVERIFY(std::abs(trainingLoss(network, DrawingMode::Scan, keptOutput, blank, base).item<float>() - 0.003125f) < 1e-7);
    }

    // Bilinear ½ with align_corners=false is the 2×2 block mean.
    void halfSizeIsBlockMean()
    {
        const torch::Tensor t = torch::tensor({1.f, 2.f, 3.f, 4.f, 5.f, 6.f, 7.f, 8.f}).view({1, 1, 2, 4});
        const torch::Tensor h = halfSize(t);
        QCOMPARE(h.size(3), int64_t(2));
        QVERIFY(std::abs(h.index({0, 0, 0, 0}).item<float>() - 3.5f) < 1e-6); // (1+2+5+6)/4
        QVERIFY(std::abs(h.index({0, 0, 0, 1}).item<float>() - 5.5f) < 1e-6); // (3+4+7+8)/4
    }
};

QTEST_GUILESS_MAIN(TestLoss)
#include "tst_loss.moc"
