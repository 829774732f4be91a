// The synthetic line-animation generator: determinism, exact in-betweens,
// clean paper, occlusion, the cel style and speed.

#include "io/Cut.h"
#include "synthetic/SyntheticAnimation.h"
#include "timing/Xdts.h"

#include <QFile>
#include <QJsonDocument>
#include <QProcessEnvironment>
#include <QtTest>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>

using namespace ib;

namespace {

// Ink-weighted centroid: weight = 1 − gray.
cv::Point2d inkCentroid(const cv::Mat &rgb)
{
    cv::Mat gray;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    cv::Mat ink = 1.0 - gray;
    const cv::Moments m = cv::moments(ink, false);
    return {m.m10 / m.m00, m.m01 / m.m00};
}

double inkAmount(const cv::Mat &rgb)
{
    cv::Mat gray;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    return cv::sum(1.0 - gray)[0];
}

// One gently curved stroke moving right by `perFrame` scene units a frame.
SyntheticScene translatingStroke(double perFrame, double lineWidth = 0.01)
{
    SyntheticShape s;
    s.kind = ShapeKind::OpenCurve;
    s.points = {PointTrack::constant(-0.1, 0.02), PointTrack::constant(0.0, -0.05), PointTrack::constant(0.1, 0.03)};
    s.lineWidth = lineWidth;
    s.taper = 0.5;
    SyntheticFigure f;
    f.position.x = Track::linear(-0.1, perFrame);
    f.shapes = {s};
    SyntheticScene scene;
    scene.figures = {f};
    return scene;
}

bool identical(const cv::Mat &a, const cv::Mat &b)
{
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

} // namespace

class TestSynthetic : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void tracks()
    {
        QCOMPARE(Track::constant(2.0).at(7.3), 2.0);
        QCOMPARE(Track::linear(1.0, 0.5).at(3.0), 2.5);
        const Track s = Track::sine(1.0, 2.0, 0.25); // quarter period at t = 1
        QVERIFY(std::abs(s.at(1.0) - 3.0) < 1e-12);
        Track bounce = Track::sine(0.0, -1.0, 0.25);
        bounce.rectified = true; // never above base (y down: never below floor)
        for (double t = 0; t < 8; t += 0.37)
            QVERIFY(bounce.at(t) <= 1e-12);
        QVERIFY(std::abs(bounce.at(3.0) + 1.0) < 1e-12);
    }

    void formatAndRange()
    {
        const SyntheticScene scene = randomScene(7);
        const cv::Mat m = renderFrame(scene, 2.5, cv::Size(320, 200));
        QCOMPARE(m.type(), CV_32FC3);
        QCOMPARE(m.cols, 320);
        QCOMPARE(m.rows, 200);
        double lo = 0, hi = 0;
        cv::minMaxLoc(m.reshape(1), &lo, &hi);
        QVERIFY(lo >= 0.0);
        QVERIFY(hi <= 1.0);
        QVERIFY(inkAmount(m) > 50.0); // something is drawn
    }

    void deterministicForASeed()
    {
        SceneOptions o;
        o.scanLook = true;
        const cv::Size size(256, 192);
        const std::vector<double> times = {0.0, 0.5, 1.0, 7.25};
        const auto a = renderSequence(randomScene(1234, o), times, size);
        const auto b = renderSequence(randomScene(1234, o), times, size);
        QCOMPARE(a.size(), times.size());
        for (size_t i = 0; i < a.size(); ++i)
            QVERIFY2(identical(a[i], b[i]), "the same seed must give the same pixels");
        const auto c = renderSequence(randomScene(1235, o), times, size);
        QVERIFY(!identical(a[0], c[0]));
        // Consecutive frames differ: something moves.
        QVERIFY(!identical(a[0], a[2]));
        // A triplet is the same three drawings.
        const auto tri = renderTriplet(randomScene(1234, o), 0.0, 1.0, size);
        QCOMPARE(tri.size(), size_t(3));
        for (size_t i = 0; i < 3; ++i)
            QVERIFY(identical(tri[i], a[i]));
    }

    void everySeedAndOptionRenders()
    {
        for (std::uint64_t seed = 0; seed < 40; ++seed) {
            SceneOptions o;
            o.style = seed % 2 ? SyntheticStyle::Cel : SyntheticStyle::Line;
            o.rigidMotion = seed % 3 != 0;
            o.nonRigidMotion = seed % 5 != 0;
            o.occlusion = seed % 4 != 0;
            o.figureCount = int(seed % 5) + 1;
            o.figureSize = 0.5 + 0.5 * double(seed % 3);
            o.scanLook = seed % 7 == 0;
            const SyntheticScene scene = randomScene(seed, o);
            const cv::Mat m = renderFrame(scene, double(seed) * 0.7, cv::Size(128, 96));
            QVERIFY(cv::checkRange(m, true, nullptr, 0.0, 1.0 + 1e-6));
        }
    }

    void halfwayFrameOfATranslationLiesHalfway()
    {
        const cv::Size size(384, 256); // unit = 256 px
        const double perFrame = 0.1;   // 25.6 px a frame
        const SyntheticScene scene = translatingStroke(perFrame);
        const auto tri = renderTriplet(scene, 0.0, 1.0, size);
        const cv::Point2d c0 = inkCentroid(tri[0]), c1 = inkCentroid(tri[1]), c2 = inkCentroid(tri[2]);
        const cv::Point2d mid = 0.5 * (c0 + c2);
        qInfo("centroids: (%.3f, %.3f) (%.3f, %.3f) (%.3f, %.3f); halfway x %.3f", c0.x, c0.y, c1.x, c1.y, c2.x, c2.y, mid.x);
        QVERIFY2(cv::norm(c1 - mid) < 0.05, "the t = 0.5 drawing is halfway between t = 0 and t = 1");
        // Coverage is sampled 4×4 per pixel, so the ink of a moving line
        // steps by up to 1/4 px at its ends: a few hundredths of a pixel of
        // centroid noise, nowhere near a visible error.
        QVERIFY(std::abs((c2.x - c0.x) - perFrame * 256.0) < 0.15);
        QVERIFY(std::abs(c2.y - c0.y) < 0.1);
        // A pure translation keeps the amount of ink.
        QVERIFY(std::abs(inkAmount(tri[1]) - inkAmount(tri[0])) < 0.01 * inkAmount(tri[0]));
        // Sub-pixel times move the ink by sub-pixel amounts, smoothly.
        const cv::Point2d q = inkCentroid(renderFrame(scene, 0.01, size));
        QVERIFY(std::abs((q.x - c0.x) - 0.256) < 0.1);
    }

    void paperStaysWhiteAwayFromStrokes()
    {
        const cv::Size size(384, 256);
        const SyntheticScene scene = translatingStroke(0.1, 0.01);
        for (double t : {0.0, 0.5, 1.0}) {
            const cv::Mat m = renderFrame(scene, t, size);
            // The stroke's control box at time t, widened by the line and
            // one pixel of anti-aliasing; the curve bulges 5 % beyond it.
            const double unit = 256.0, cx = size.width / 2.0 - 0.5, cy = size.height / 2.0 - 0.5;
            const double x0 = cx + unit * (-0.1 + 0.1 * t - 0.1), x1 = cx + unit * (-0.1 + 0.1 * t + 0.1);
            const double y0 = cy + unit * -0.06, y1 = cy + unit * 0.04;
            const double margin = unit * 0.01 + 2.0;
            int dirty = 0, inside = 0;
            for (int y = 0; y < m.rows; ++y) {
                for (int x = 0; x < m.cols; ++x) {
                    const cv::Vec3f v = m.at<cv::Vec3f>(y, x);
                    const bool near = x > x0 - margin && x < x1 + margin && y > y0 - margin && y < y1 + margin;
                    if (near) {
                        inside += v[0] < 0.5f;
                    } else if (v[0] != 1.f || v[1] != 1.f || v[2] != 1.f) {
                        ++dirty;
                    }
                }
            }
            QCOMPARE(dirty, 0);
            QVERIFY(inside > 100);
        }
        // And in a random clean scene, paper pixels are exactly 1 (no haze).
        const cv::Mat r = renderFrame(randomScene(99), 3.0, size);
        cv::Mat gray;
        cv::cvtColor(r, gray, cv::COLOR_RGB2GRAY);
        const int white = cv::countNonZero(gray == 1.0f);
        QVERIFY2(white > int(gray.total() / 2), "most of the sheet is untouched paper");
    }

    void lineWeightFollowsWidth()
    {
        const cv::Size size(256, 256);
        const double thin = inkAmount(renderFrame(translatingStroke(0, 0.004), 0, size));
        const double thick = inkAmount(renderFrame(translatingStroke(0, 0.012), 0, size));
        QVERIFY2(thick > 2.3 * thin && thick < 3.5 * thin, qPrintable(QStringLiteral("%1 vs %2").arg(thin).arg(thick)));
    }

    void opaqueShapesOccludeWhatIsBehind()
    {
        SyntheticShape line;
        line.kind = ShapeKind::OpenCurve;
        line.points = {PointTrack::constant(-0.4, 0), PointTrack::constant(0.4, 0)};
        line.lineWidth = 0.01;
        SyntheticShape disc;
        disc.kind = ShapeKind::Ellipse;
        disc.points = {PointTrack::constant(0, 0)};
        disc.radiusX = disc.radiusY = Track::constant(0.15);
        disc.lineWidth = 0.01;
        disc.fillColour = cv::Vec3f(1.f, 0.f, 0.f);
        SyntheticFigure back, front;
        back.shapes = {line};
        front.shapes = {disc};
        SyntheticScene scene;
        scene.figures = {back, front};
        const cv::Size size(200, 200);
        const cv::Mat m = renderFrame(scene, 0, size);
        // Centre (inside the disc) is paper: the line behind is hidden.
        QCOMPARE(m.at<cv::Vec3f>(100, 100)[0], 1.f);
        // The line shows outside the disc, and the disc's outline is inked.
        QVERIFY(m.at<cv::Vec3f>(100, 30)[0] < 0.1f);
        QVERIFY(m.at<cv::Vec3f>(100, 100 + 30)[0] < 0.1f || m.at<cv::Vec3f>(100, 100 - 30)[0] < 0.1f);

        // Cel style: the same scene has its fill colour inside.
        scene.style = SyntheticStyle::Cel;
        const cv::Mat c = renderFrame(scene, 0, size);
        const cv::Vec3f centre = c.at<cv::Vec3f>(100, 100);
        QCOMPARE(centre[0], 1.f);
        QCOMPARE(centre[1], 0.f);
        QCOMPARE(centre[2], 0.f);
        QVERIFY(c.at<cv::Vec3f>(100, 30)[0] < 0.1f);
        QCOMPARE(c.at<cv::Vec3f>(5, 5)[1], 1.f); // paper elsewhere
    }

    void squashKeepsArea()
    {
        SyntheticShape disc;
        disc.kind = ShapeKind::Ellipse;
        disc.points = {PointTrack::constant(0, 0)};
        disc.radiusX = disc.radiusY = Track::constant(0.2);
        disc.inkFilled = true;
        disc.inked = false;
        SyntheticFigure f;
        f.shapes = {disc};
        f.squash = Track::linear(0, 0.3);
        SyntheticScene scene;
        scene.figures = {f};
        const cv::Size size(256, 256);
        const double a0 = inkAmount(renderFrame(scene, 0, size));
        const double a1 = inkAmount(renderFrame(scene, 1, size));
        QVERIFY(std::abs(a1 - a0) < 0.01 * a0);
        // Stretched along y: taller than wide.
        cv::Mat gray;
        cv::cvtColor(renderFrame(scene, 1, size), gray, cv::COLOR_RGB2GRAY);
        const cv::Rect box = cv::boundingRect(gray < 0.5f);
        QVERIFY(box.height > box.width * 1.5);
    }

    void scanLookIsLikeAScan()
    {
        SyntheticScene scene = translatingStroke(0.05);
        scene.scan.enabled = true;
        const cv::Mat m = renderFrame(scene, 0, cv::Size(256, 256));
        cv::Mat gray;
        cv::cvtColor(m, gray, cv::COLOR_RGB2GRAY);
        const double mean = cv::mean(gray)[0];
        QVERIFY(mean > 0.9 && mean < 0.999);
        QVERIFY(cv::countNonZero(gray == 1.0f) < int(gray.total()) / 2); // grain everywhere
        // Different sheets, different grain; the same sheet, the same grain.
        QVERIFY(!identical(m, renderFrame(scene, 1, cv::Size(256, 256))));
        QVERIFY(identical(m, renderFrame(scene, 0, cv::Size(256, 256))));
    }

    // The bundled sample cut (made by tools/make_sample_cut with this
    // generator) loads as a cut, and its timesheet shows it on twos.
    void bundledSampleCut()
    {
        const QString source = QProcessEnvironment::systemEnvironment().value(QStringLiteral("IB_SOURCE_DIR"));
        if (source.isEmpty())
            QSKIP("IB_SOURCE_DIR is not set (run through ctest)");
        const std::filesystem::path dir = std::filesystem::path(source.toStdString()) / "resources" / "sample_cut";
        auto cut = loadCut(dir);
        QVERIFY2(cut.ok(), cut.status().message.c_str());
        QCOMPARE(cut->drawings.size(), size_t(9));
        const cv::Size size = cut->drawings.front().size();
        QVERIFY(size.width >= 1024 && size.height >= 768);
        for (size_t i = 0; i < cut->drawings.size(); ++i) {
            cv::Mat gray;
            cv::cvtColor(cut->drawings[i], gray, cv::COLOR_RGB2GRAY);
            const double paper = double(cv::countNonZero(gray == 1.0f)) / double(gray.total());
            QVERIFY2(paper > 0.85, "white paper");
            QVERIFY(cv::countNonZero(gray < 0.3f) > 5000); // lines
            if (i > 0)
                QVERIFY2(cv::norm(cut->drawings[i], cut->drawings[i - 1], cv::NORM_L1) > 1000.0, "each drawing moves");
        }
        QFile f(QString::fromStdString((dir / "sample.xdts").string()));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readLine(), QByteArray("exchangeDigitalTimeSheet Save Data\n"));
        QJsonParseError error{};
        QJsonDocument::fromJson(f.readAll(), &error);
        QCOMPARE(error.error, QJsonParseError::NoError);
        auto sheet = readXdts(dir / "sample.xdts");
        QVERIFY2(sheet.ok(), sheet.status().message.c_str());
        QCOMPARE(sheet->duration, 18);
        QCOMPARE(sheet->columns.size(), size_t(1));
        for (int frame = 0; frame < 18; ++frame)
            QCOMPARE(QString::fromStdString(sheet->columns[0].at(frame).drawing), QString::number(frame / 2 + 1));
    }
};

QTEST_GUILESS_MAIN(TestSynthetic)
#include "tst_synthetic.moc"
