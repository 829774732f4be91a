// The evaluation baselines: repeat, cross-fade, optical flow.
#include "TestSupport.h"
#include "evaluation/Baselines.h"
#include "evaluation/Metrics.h"

#include <opencv2/core.hpp>

#include <QtTest>

#include <cmath>

using namespace ib;

namespace {
struct DarkRegion {
    double area = 0;  // pixels with gray < 0.5
    double cx = 0, cy = 0;
};

// Where the clearly dark pixels are: their count and centroid.
DarkRegion darkRegion(const cv::Mat &rgb)
{
    const cv::Mat gray = grayOf(rgb);
    DarkRegion r;
    for (int y = 0; y < gray.rows; ++y)
        for (int x = 0; x < gray.cols; ++x)
            if (gray.at<float>(y, x) < 0.5f) {
                r.area += 1;
                r.cx += x;
                r.cy += y;
            }
    if (r.area > 0) {
        r.cx /= r.area;
        r.cy /= r.area;
    }
    return r;
}

// A disc of radius 12 moved 16 px to the right: too far for the two discs'
// overlap to look like one disc, so only a method that moves ink passes.
constexpr double kRadius = 12, kShift = 16;
const cv::Size kSize(128, 96);
cv::Mat discAt(double cx) { return test::discDrawing(kSize, cx, 48, kRadius); }
} // namespace

class TestBaselines : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        test::useTestThreads();
        cv::setNumThreads(1);
    }

    void repeatReturnsFirst()
    {
        const cv::Mat a = discAt(40), b = discAt(56);
        RepeatInterpolator repeat;
        const cv::Mat out = repeat.interpolate(a, b);
        QCOMPARE(out.size(), a.size());
        QCOMPARE(out.type(), CV_32FC3);
        QCOMPARE(cv::norm(out, a, cv::NORM_INF), 0.0);
        QVERIFY(cv::norm(out, b, cv::NORM_INF) > 0.5);
        QVERIFY(out.data != a.data); // a copy: the caller may change it
    }

    // Pixel (0,0): first (0.2, 0.4, 1.0), second (0.6, 0.0, 1.0) → (0.4, 0.2, 1.0).
    void crossFadeAveragesPixels()
    {
        cv::Mat a(2, 2, CV_32FC3, cv::Scalar::all(1.0)), b = a.clone();
        a.at<cv::Vec3f>(0, 0) = cv::Vec3f(0.2f, 0.4f, 1.0f);
        b.at<cv::Vec3f>(0, 0) = cv::Vec3f(0.6f, 0.0f, 1.0f);
        CrossFadeInterpolator fade;
        const cv::Vec3f p = fade.interpolate(a, b).at<cv::Vec3f>(0, 0);
        QVERIFY(std::abs(p[0] - 0.4f) < 1e-6f);
        QVERIFY(std::abs(p[1] - 0.2f) < 1e-6f);
        QVERIFY(std::abs(p[2] - 1.0f) < 1e-6f);
    }

    // DIS on the disc: the flow inside the disc points along the motion.
    void flowFollowsTheDisc()
    {
        OpticalFlowInterpolator flow;
        const cv::Mat f = flow.flow(discAt(40), discAt(40 + kShift));
        const cv::Vec2f centre = f.at<cv::Vec2f>(48, 40);
        qInfo("flow at the disc centre (%.2f, %.2f)", double(centre[0]), double(centre[1]));
        QVERIFY2(std::abs(centre[0] - kShift) < 3 && std::abs(centre[1]) < 2,
                 qPrintable(QStringLiteral("flow at the disc centre (%1, %2)").arg(centre[0]).arg(centre[1])));
    }

    // The disc halfway: centred at x = 48 (between 40 and 56), as large as
    // the drawn disc (π·12² ≈ 452 px, anti-aliased edge). A cross-fade has
    // its dark pixels (both discs black) only in the two discs' overlap:
    // lens area 2r²·acos(d/2r) − (d/2)·√(4r² − d²) = 288·0.8411 − 8·17.89 ≈ 99 px,
    // so the area check is what separates moving ink from blending.
    void flowMovesTheDiscHalfway()
    {
        const cv::Mat a = discAt(40), b = discAt(40 + kShift);
        const DarkRegion drawn = darkRegion(discAt(48));
        OpticalFlowInterpolator flow;
        const DarkRegion mid = darkRegion(flow.interpolate(a, b));
        qInfo("optical flow: dark area %.0f (drawn %.0f), centroid (%.2f, %.2f)", mid.area, drawn.area, mid.cx, mid.cy);
        QVERIFY2(std::abs(mid.cx - 48) < 1.5 && std::abs(mid.cy - 48) < 1.5,
                 qPrintable(QStringLiteral("centroid (%1, %2)").arg(mid.cx).arg(mid.cy)));
        QVERIFY2(std::abs(mid.area - drawn.area) < 0.2 * drawn.area,
                 qPrintable(QStringLiteral("dark area %1, drawn disc %2").arg(mid.area).arg(drawn.area)));

        // The criterion does tell the methods apart.
        CrossFadeInterpolator fade;
        const DarkRegion faded = darkRegion(fade.interpolate(a, b));
        qInfo("cross-fade: dark area %.0f", faded.area);
        QVERIFY2(faded.area < 0.5 * drawn.area, qPrintable(QStringLiteral("cross-fade dark area %1").arg(faded.area)));
    }

    // Warping by a uniform flow of (+4, 0) at fraction 0.5 shifts the image
    // 2 px to the right (samples x − 2), with white coming in at the left.
    void warpShiftsAndFillsWhite()
    {
        cv::Mat image(4, 8, CV_32FC3, cv::Scalar::all(1.0));
        image.at<cv::Vec3f>(1, 0) = cv::Vec3f(0, 0, 0);
        image.at<cv::Vec3f>(1, 3) = cv::Vec3f(0.3f, 0.3f, 0.3f);
        const cv::Mat flow(4, 8, CV_32FC2, cv::Scalar(4.0, 0.0));
        const cv::Mat out = warpAlongFlow(image, flow, 0.5);
        QCOMPARE(out.at<cv::Vec3f>(1, 2)[0], 0.0f);
        QVERIFY(std::abs(out.at<cv::Vec3f>(1, 5)[1] - 0.3f) < 1e-6f);
        QCOMPARE(out.at<cv::Vec3f>(1, 0)[0], 1.0f); // sampled at x = −2: outside, white
        QCOMPARE(out.at<cv::Vec3f>(1, 1)[2], 1.0f);
    }

    void sizesAndNames()
    {
        const cv::Mat a = test::discDrawing({37, 23}, 10, 10, 4), b = test::discDrawing({37, 23}, 14, 12, 4);
        RepeatInterpolator r;
        CrossFadeInterpolator c;
        OpticalFlowInterpolator o;
        for (Interpolator *i : std::vector<Interpolator *>{&r, &c, &o}) {
            const cv::Mat out = i->interpolate(a, b);
            QCOMPARE(out.size(), a.size());
            QCOMPARE(out.type(), CV_32FC3);
        }
        QCOMPARE(QString::fromStdString(r.name()), QStringLiteral("repeat"));
        QCOMPARE(QString::fromStdString(c.name()), QStringLiteral("cross-fade"));
        QCOMPARE(QString::fromStdString(o.name()), QStringLiteral("optical-flow"));

        // Too small for DIS (shorter side < 16): zero flow, i.e. the cross-fade.
        const cv::Mat s = test::discDrawing({14, 12}, 5, 6, 3), t = test::discDrawing({14, 12}, 8, 6, 3);
        QVERIFY(cv::norm(o.interpolate(s, t), c.interpolate(s, t), cv::NORM_INF) < 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestBaselines)
#include "tst_baselines.moc"
