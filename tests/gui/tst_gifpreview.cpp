// The animated GIF export read back by Qt's own GIF decoder, an
// implementation independent of core/export/Gif: every frame decodes,
// loops forever, at its delay, and with the colours it was given.
#include "TestSupport.h"
#include "export/Export.h"
#include "export/Gif.h"

#include <QImage>
#include <QImageReader>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgproc.hpp>

using namespace ib;
namespace fs = std::filesystem;

class TestGifPreview : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void qtDecodesTheExport()
    {
        if (!QImageReader::supportedImageFormats().contains("gif"))
            QSKIP("This Qt has no GIF decoder");
        // Line art (greys: exact), a flat cel (few colours: exact) and a
        // smooth painted frame (thousands of colours: close).
        cv::Mat line(40, 48, CV_32FC3, cv::Scalar::all(1.0));
        cv::line(line, {4, 4}, {44, 36}, cv::Scalar::all(0.1), 2, cv::LINE_AA);
        cv::Mat cel(40, 48, CV_32FC3, cv::Scalar::all(1.0));
        cv::circle(cel, {24, 20}, 12, cv::Scalar(0.9, 0.5, 0.2), cv::FILLED); // RGB
        cv::Mat painted(40, 48, CV_32FC3);
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 48; ++x)
                painted.at<cv::Vec3f>(y, x) = cv::Vec3f(x / 47.f, y / 39.f, 0.5f);
        const std::vector<ExportFrame> frames = {ExportFrame::fromImage(line, false), ExportFrame::fromImage(cel, true),
                                                 ExportFrame::fromImage(painted, false)};
        QTemporaryDir tmp;
        ExportSettings s;
        s.format = ExportFormat::AnimatedGif;
        s.destination = fs::path(tmp.path().toStdString()) / "preview.gif";
        s.fps = 24;
        const auto r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());

        QImageReader reader(QString::fromStdString(s.destination.string()));
        QVERIFY(reader.supportsAnimation());
        QCOMPARE(reader.imageCount(), 3);
        QCOMPARE(reader.loopCount(), -1); // forever
        const std::vector<int> delays = gifFrameDelays(24, 3);
        const std::vector<int> tolerance = {0, 0, 12};
        for (int k = 0; k < 3; ++k) {
            const QImage decoded = reader.read().convertToFormat(QImage::Format_RGB888);
            QVERIFY2(!decoded.isNull(), qPrintable(reader.errorString()));
            QCOMPARE(decoded.size(), QSize(48, 40));
            QCOMPARE(reader.nextImageDelay(), delays[size_t(k)] * 10); // how long this frame shows, in ms
            cv::Mat rgb8;
            frames[size_t(k)].image.convertTo(rgb8, CV_8U, 255.0);
            int worst = 0;
            for (int y = 0; y < 40; ++y)
                for (int x = 0; x < 48; ++x) {
                    const QRgb got = decoded.pixel(x, y);
                    const cv::Vec3b want = rgb8.at<cv::Vec3b>(y, x);
                    worst = std::max({worst, std::abs(qRed(got) - want[0]), std::abs(qGreen(got) - want[1]),
                                      std::abs(qBlue(got) - want[2])});
                }
            QVERIFY2(worst <= tolerance[size_t(k)], qPrintable(QStringLiteral("frame %1: %2").arg(k + 1).arg(worst)));
        }
    }
};

QTEST_MAIN(TestGifPreview)
#include "tst_gifpreview.moc"
