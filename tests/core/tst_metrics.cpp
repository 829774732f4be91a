// The evaluation metrics against values worked out by hand on tiny images.
#include "TestSupport.h"
#include "evaluation/Metrics.h"

#include <opencv2/core.hpp>

#include <QtTest>

#include <cmath>

using namespace ib;

namespace {
cv::Mat white(int h, int w) { return cv::Mat(h, w, CV_32FC3, cv::Scalar::all(1.0)); }
cv::Mat constant(int h, int w, double v) { return cv::Mat(h, w, CV_32FC3, cv::Scalar::all(v)); }
void set(cv::Mat &m, int row, int col, float r, float g, float b) { m.at<cv::Vec3f>(row, col) = cv::Vec3f(r, g, b); }
void ink(cv::Mat &m, int row, int col, float gray = 0.f) { set(m, row, col, gray, gray, gray); }
bool near(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }
#define QVERIFY_NEAR(actual, expected, tolerance) \
    QVERIFY2(near((actual), (expected), (tolerance)), qPrintable(QStringLiteral("%1 is %2, expected %3").arg(QStringLiteral(#actual)).arg((actual), 0, 'g', 10).arg((expected), 0, 'g', 10)))
} // namespace

class TestMetrics : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        test::useTestThreads();
        cv::setNumThreads(1);
    }

    // gray = 0.299 R + 0.587 G + 0.114 B, channel order R, G, B.
    void grayWeights()
    {
        cv::Mat m = white(1, 3);
        set(m, 0, 0, 1, 0, 0);
        set(m, 0, 1, 0, 1, 0);
        set(m, 0, 2, 0, 0, 1);
        const cv::Mat g = grayOf(m);
        QVERIFY_NEAR(g.at<float>(0, 0), 0.299, 1e-6);
        QVERIFY_NEAR(g.at<float>(0, 1), 0.587, 1e-6);
        QVERIFY_NEAR(g.at<float>(0, 2), 0.114, 1e-6);
    }

    // 4×4, target ink at (row 0, col 0), predicted ink at (0, 3).
    // H·W = 16, d = √(4² + 4²) = √32 = 5.656854.
    // Σ G·D_P = D_P(0,0) = 3 (distance to (0,3)); Σ P·D_G = D_G(0,3) = 3.
    // CD_t = CD_p = 3 / (16 · 5.656854) = 3 / 90.50967 = 0.033145630.
    // CD = 0.033145630 → ×10⁵ = 3314.563. N_P = N_G = 1: WCD = 2·CD·sigmoid(0) = CD.
    void chamferOnePixelEach()
    {
        cv::Mat target = white(4, 4), predicted = white(4, 4);
        ink(target, 0, 0);
        ink(predicted, 0, 3);
        const ChamferTerms t = chamferTerms(predicted, target);
        QCOMPARE(t.predictedLinePixels, 1LL);
        QCOMPARE(t.targetLinePixels, 1LL);
        QVERIFY_NEAR(t.towardPrediction, 0.033145630, 1e-8);
        QVERIFY_NEAR(t.towardTarget, 0.033145630, 1e-8);
        const FrameScores s = scoreFrame(predicted, target);
        QVERIFY_NEAR(s.chamfer, 3314.563, 1e-3);
        QVERIFY_NEAR(s.weightedChamfer, 3314.563, 1e-3);
        // Symmetric: swapping the images changes nothing.
        QVERIFY_NEAR(scoreFrame(target, predicted).chamfer, 3314.563, 1e-3);
    }

    // 5×5, target ink at (0,0) and (4,4), predicted ink at (2,2): distances
    // are diagonal, so this tells Euclidean (√8) from city block (4) and
    // chessboard (2). H·W = 25, d = √50.
    // Σ G·D_P = √8 + √8 = 2√8; Σ P·D_G = D_G(2,2) = √8.
    // CD = (2√8 + √8) / (2 · 25 · √50) = 3 · √(8/50) / 50 = 3 · 0.4 / 50 = 0.024 → 2400.
    // WCD = (CD_t + CD_p) · sigmoid(|1 − 2| / 1) = 0.048 · 0.7310586 = 0.03509081 → 3509.081.
    void chamferEuclideanAndWeighted()
    {
        cv::Mat target = white(5, 5), predicted = white(5, 5);
        ink(target, 0, 0);
        ink(target, 4, 4);
        ink(predicted, 2, 2);
        const FrameScores s = scoreFrame(predicted, target);
        QVERIFY_NEAR(s.chamfer, 2400.0, 1e-3);
        QVERIFY_NEAR(s.weightedChamfer, 3509.081, 1e-2);
        QVERIFY_NEAR(s.inkRatio, 0.5, 1e-12); // N_P / N_G = 1 / 2
    }

    // 4×4, target ink at (1,2), prediction blank: D_P = d everywhere.
    // CD_t = d / (16 d) = 1/16 = 0.0625; CD_p = 0 (no predicted ink).
    // CD = 0.03125 → 3125. WCD: min(N_P, N_G) = 0, sigmoid(∞) = 1 → 0.0625 → 6250.
    // Both blank: no ink to measure, 0.
    void chamferEmptyCases()
    {
        cv::Mat target = white(4, 4);
        ink(target, 1, 2);
        const cv::Mat blank = white(4, 4);
        FrameScores s = scoreFrame(blank, target);
        QVERIFY_NEAR(s.chamfer, 3125.0, 1e-6);
        QVERIFY_NEAR(s.weightedChamfer, 6250.0, 1e-6);
        // Empty target instead: CD_p = d / (16 d), the same figures.
        s = scoreFrame(target, blank);
        QVERIFY_NEAR(s.chamfer, 3125.0, 1e-6);
        QVERIFY_NEAR(s.weightedChamfer, 6250.0, 1e-6);
        s = scoreFrame(blank, blank);
        QCOMPARE(s.chamfer, 0.0);
        QCOMPARE(s.weightedChamfer, 0.0);
        QCOMPARE(s.chamferBinary, 0.0);
    }

    // The two thresholds, and gray by the luma weights (not the channel mean).
    // Target (4×4): black at (0,0). Prediction: (0,0) = RGB (0,1,1), gray
    // 0.701 (line at 0.99, paper at 0.5); (0,3) = RGB (1,0,1), gray 0.413 (line
    // at both; the channel mean 0.667 would make it paper at 0.5); (2,2) =
    // 0.995 gray: paper at both.
    // At 0.99: P = {(0,0), (0,3)}: Σ G·D_P = 0, Σ P·D_G = 0 + 3 = 3 →
    //   CD = 3 / (2 · 16 · √32) = 0.016572815 → 1657.2815.
    // At 0.5: P = {(0,3)}: both sums 3 → CD = 3314.563 (as chamferOnePixelEach).
    void chamferThresholds()
    {
        cv::Mat target = white(4, 4), predicted = white(4, 4);
        ink(target, 0, 0);
        set(predicted, 0, 0, 0, 1, 1);
        set(predicted, 0, 3, 1, 0, 1);
        ink(predicted, 2, 2, 0.995f);
        const FrameScores s = scoreFrame(predicted, target);
        QVERIFY_NEAR(s.chamfer, 1657.2815, 1e-3);
        QVERIFY_NEAR(s.chamferBinary, 3314.563, 1e-3);
        // WCD at 0.99: N_P = 2, N_G = 1 → (0 + 0.033145630) · sigmoid(1/1)
        //   = 0.033145630 · 0.7310586 = 0.024231 → 2423.14.
        QVERIFY_NEAR(s.weightedChamfer, 2423.14, 1e-2);
    }

    // Constant difference 0.1 on every channel: MSE = 0.01 → 10·log10(1/0.01) = 20 dB.
    // One channel of one pixel off by 0.4 in a 4×4 RGB image: MSE = 0.16 / 48
    // = 1/300 → 10·log10(300) = 24.7712 dB. Identical: the cap.
    void psnrKnownDifferences()
    {
        QVERIFY_NEAR(psnr(constant(4, 4, 0.6), constant(4, 4, 0.5)), 20.0, 1e-4);
        cv::Mat a = constant(4, 4, 0.5), b = constant(4, 4, 0.5);
        a.at<cv::Vec3f>(1, 1)[2] = 0.9f;
        QVERIFY_NEAR(psnr(a, b), 24.7712, 1e-3);
        QCOMPARE(psnr(b, b), kPsnrCapDb);
    }

    void ssimIdenticalIsOne()
    {
        cv::Mat noise(23, 17, CV_32FC3);
        cv::RNG rng(7);
        rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
        QVERIFY_NEAR(ssim(noise, noise), 1.0, 1e-9);
    }

    // Constants 1 and 0.5: μx = 1, μy = 0.5, no variance, so
    // SSIM = (2·1·0.5 + C1) / (1 + 0.25 + C1) · C2 / C2 = 1.0001 / 1.2501 = 0.800016
    // at every position (11×11: one window; 20×20: every valid position alike).
    void ssimConstants()
    {
        QVERIFY_NEAR(ssim(constant(11, 11, 1.0), constant(11, 11, 0.5)), 0.800016, 1e-5);
        QVERIFY_NEAR(ssim(constant(20, 20, 1.0), constant(20, 20, 0.5)), 0.800016, 1e-5);
    }

    // 11×11 (one window, centred at (5,5)): x = 1 at the centre, 0 elsewhere;
    // y = 1 − x. Gaussian 1-D weights exp(−i²/(2·1.5²)), i = −5..5:
    //   1, 2·(0.800737 + 0.411112 + 0.135335 + 0.028566 + 0.003866) → sum 3.759233;
    //   centre weight of the 2-D window w = 1 / 3.759233² = 0.0707622.
    // μx = w, μy = 1 − w, σx² = σy² = w − w² = 0.0657549, σxy = −(w − w²).
    // l = (2w(1−w) + C1) / (w² + (1−w)² + C1) = 0.131610 / 0.868590 = 0.151521
    // cs = (2σxy + C2) / (σx² + σy² + C2) = −0.130610 / 0.132410 = −0.986406
    // SSIM = l · cs = −0.149461.
    void ssimInvertedDot()
    {
        cv::Mat x = constant(11, 11, 0.0);
        ink(x, 5, 5, 1.f);
        cv::Mat y;
        cv::subtract(cv::Scalar::all(1.0), x, y);
        QVERIFY_NEAR(ssim(x, y), -0.149461, 2e-5);
    }

    // 4×4 target: line pixels (0,0)=0, (0,1)=0, (1,0)=0.2, (1,1)=0.4; the other
    // 12 are paper. Prediction: the same line pixels but (1,1) at 0.5, plus
    // 0.98 grey on three of the target's paper pixels.
    // Paper whiteness = (12 − 3) / 12 = 0.75.
    // Line gray: target (0 + 0 + 0.2 + 0.4) / 4 = 0.15;
    //   prediction (0 + 0 + 0.2 + 0.5 + 3·0.98) / 7 = 3.64 / 7 = 0.52.
    // Ink ratio N_P / N_G = 7 / 4 = 1.75.
    void paperAndLineDarkness()
    {
        cv::Mat target = white(4, 4);
        ink(target, 0, 0);
        ink(target, 0, 1);
        ink(target, 1, 0, 0.2f);
        ink(target, 1, 1, 0.4f);
        cv::Mat predicted = target.clone();
        ink(predicted, 1, 1, 0.5f);
        ink(predicted, 3, 3, 0.98f);
        ink(predicted, 2, 3, 0.98f);
        ink(predicted, 3, 0, 0.98f);
        QVERIFY_NEAR(paperWhiteness(predicted, target), 0.75, 1e-12);
        const LineDarkness d = lineDarkness(predicted, target);
        QVERIFY_NEAR(d.target, 0.15, 1e-5);
        QVERIFY_NEAR(d.predicted, 0.52, 1e-5);
        const FrameScores s = scoreFrame(predicted, target);
        QVERIFY_NEAR(s.paperWhiteness, 0.75, 1e-12);
        QVERIFY_NEAR(s.inkRatio, 1.75, 1e-12);
        // Blank images: nothing to spoil, no ink to measure.
        QCOMPARE(paperWhiteness(white(4, 4), white(4, 4)), 1.0);
        QCOMPARE(lineDarkness(white(4, 4), white(4, 4)).predicted, 1.0);
    }

    // meanScores averages field by field: two frames with CD 1 and 3, PSNR 20 and 30.
    void meanOfScores()
    {
        FrameScores a, b;
        a.chamfer = 1;
        b.chamfer = 3;
        a.psnr = 20;
        b.psnr = 30;
        a.paperWhiteness = 0.5;
        b.paperWhiteness = 1.0;
        const FrameScores m = meanScores({a, b});
        QCOMPARE(m.chamfer, 2.0);
        QCOMPARE(m.psnr, 25.0);
        QCOMPARE(m.paperWhiteness, 0.75);
    }
};

QTEST_GUILESS_MAIN(TestMetrics)
#include "tst_metrics.moc"
