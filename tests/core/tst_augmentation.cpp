// Triplets and the augmentation mapping known pixels where SPEC.md §4 says.
#include "TestSupport.h"
#include "training/Augmentation.h"

#include <QtTest>

using namespace ib;

namespace {
cv::Mat whiteWithDot(cv::Size size, cv::Point dot)
{
    cv::Mat m(size, CV_32FC3, cv::Scalar::all(1.0));
    m.at<cv::Vec3f>(dot) = cv::Vec3f(0, 0, 0);
    return m;
}
cv::Point darkest(const cv::Mat &m)
{
    cv::Mat gray;
    cv::extractChannel(m, gray, 0);
    cv::Point p;
    cv::minMaxLoc(gray, nullptr, nullptr, &p, nullptr);
    return p;
}
} // namespace

class TestAugmentation : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void tripletsOfFourDrawings()
    {
        const auto t = paperTriplets(4);
        QCOMPARE(t.size(), size_t(6)); // n−2 = 2 motion triplets + n = 4 identity triplets
        QCOMPARE(t[0].first, 0); QCOMPARE(t[0].middle, 1); QCOMPARE(t[0].last, 2);
        QCOMPARE(t[1].first, 1); QCOMPARE(t[1].middle, 2); QCOMPARE(t[1].last, 3);
        for (int i = 0; i < 4; ++i) {
            QCOMPARE(t[size_t(2 + i)].first, i);
            QCOMPARE(t[size_t(2 + i)].middle, i);
            QCOMPARE(t[size_t(2 + i)].last, i);
        }
    }

    // g(i,x) = f(x + (i−1)Δ) with Δ = (3,−2): the dot at (20,15) appears at
    // x = (20,15) − (i−1)Δ: (23,13) in input 0, (20,15) in the target, (17,17)
    // in input 2. With the crop window at (5,4) everything moves by −(5,4).
    void translationMovesInputsApart()
    {
        const cv::Mat f = whiteWithDot({64, 48}, {20, 15});
        Motion m;
        m.kind = Motion::Translation;
        m.shift = {3, -2};
        QCOMPARE(darkest(augmentedCrop(f, 0, m, {0, 0}, {64, 48})), cv::Point(23, 13));
        QCOMPARE(darkest(augmentedCrop(f, 1, m, {0, 0}, {64, 48})), cv::Point(20, 15));
        QCOMPARE(darkest(augmentedCrop(f, 2, m, {0, 0}, {64, 48})), cv::Point(17, 17));
        QCOMPARE(darkest(augmentedCrop(f, 2, m, {5, 4}, {32, 32})), cv::Point(12, 13));
        // The target is never moved: it equals the plain crop.
        const cv::Mat target = augmentedCrop(f, 1, m, {5, 4}, {32, 32});
        QCOMPARE(cv::norm(target, f(cv::Rect(5, 4, 32, 32)), cv::NORM_INF), 0.0);
    }

    // Outside the drawing is white: shifting by 10 exposes a white border.
    void outsideIsWhite()
    {
        const cv::Mat black(16, 16, CV_32FC3, cv::Scalar::all(0.0));
        Motion m;
        m.shift = {10, 0};
        const cv::Mat g2 = augmentedCrop(black, 2, m, {0, 0}, {16, 16}); // samples x + 10
        QCOMPARE(g2.at<cv::Vec3f>(0, 15)[0], 1.f);
        QCOMPARE(g2.at<cv::Vec3f>(0, 0)[0], 0.f);
    }

    // g(i,x) = f(R_{(i−1)θ}(x − c) + c), θ = 90°, c = (10,10), dot at (12,10).
    // Input 0 shows the dot where R_{−90°}(x − c) = (2,0), i.e. x − c = R_{90°}(2,0)
    // = (0,2): x = (10,12). Input 2: x − c = R_{−90°}(2,0) = (0,−2): x = (10,8).
    void rotationAboutCentre()
    {
        const cv::Mat f = whiteWithDot({32, 32}, {12, 10});
        Motion m;
        m.kind = Motion::Rotation;
        m.angle = M_PI / 2;
        m.centre = {10, 10};
        QCOMPARE(darkest(augmentedCrop(f, 0, m, {0, 0}, {32, 32})), cv::Point(10, 12));
        QCOMPARE(darkest(augmentedCrop(f, 1, m, {0, 0}, {32, 32})), cv::Point(12, 10));
        QCOMPARE(darkest(augmentedCrop(f, 2, m, {0, 0}, {32, 32})), cv::Point(10, 8));
        QCOMPARE(darkest(augmentedCrop(f, 0, m, {4, 2}, {16, 16})), cv::Point(6, 10));
    }

    // Bilinear sampling: a half-pixel shift mixes two pixels equally.
    void bilinearHalfPixel()
    {
        const cv::Mat f = whiteWithDot({8, 8}, {4, 4});
        Motion m;
        m.shift = {0.5, 0};
        const cv::Mat g2 = augmentedCrop(f, 2, m, {0, 0}, {8, 8}); // samples x + 0.5
        QVERIFY(std::abs(g2.at<cv::Vec3f>(4, 3)[0] - 0.5f) < 0.02f);
        QVERIFY(std::abs(g2.at<cv::Vec3f>(4, 4)[0] - 0.5f) < 0.02f);
    }

    // Restoring the RNG state reproduces the same samples (resume).
    void samplerStateRoundTrip()
    {
        auto drawings = std::make_shared<const std::vector<cv::Mat>>(test::movingDisc({64, 64}, 4, 5));
        AugmentationSettings s;
        s.crop = {32, 32};
        s.translationRange = 8;
        TripletSampler a(drawings, paperTriplets(4), s, 7);
        a.next();
        const std::string state = a.rngState();
        const TrainingSample expected = a.next();
        TripletSampler b(drawings, paperTriplets(4), s, 99);
        QVERIFY(b.setRngState(state));
        const TrainingSample got = b.next();
        QCOMPARE(cv::norm(expected.first, got.first, cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(expected.target, got.target, cv::NORM_INF), 0.0);
        QVERIFY(!b.setRngState("not a state"));
    }

    // Shifts are integers in [−δ, δ]: over many samples both ends occur and
    // nothing beyond. Measured through the dot's displacement in input 0.
    void translationRangeIsRespected()
    {
        const cv::Mat f = whiteWithDot({96, 96}, {48, 48});
        auto drawings = std::make_shared<const std::vector<cv::Mat>>(std::vector<cv::Mat>{f, f, f});
        AugmentationSettings s;
        s.crop = {96, 96};
        s.translationRange = 3;
        TripletSampler sampler(drawings, paperTriplets(3), s, 5);
        int minDx = 99, maxDx = -99;
        for (int i = 0; i < 300; ++i) {
            const TrainingSample t = sampler.next();
            const int dx = darkest(t.first).x - 48; // = Δx
            minDx = std::min(minDx, dx);
            maxDx = std::max(maxDx, dx);
        }
        QCOMPARE(minDx, -3);
        QCOMPARE(maxDx, 3);
    }
};

QTEST_GUILESS_MAIN(TestAugmentation)
#include "tst_augmentation.moc"
