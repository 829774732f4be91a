// Loading cuts: natural order, pixel formats, and every bad input's message.
#include "TestSupport.h"
#include "io/Cut.h"
#include "io/ImageIo.h"
#include "net/TensorImage.h"

#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>

using namespace ib;
namespace fs = std::filesystem;

namespace {
void writeBytes(const fs::path &p, const std::vector<unsigned char> &b)
{
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char *>(b.data()), std::streamsize(b.size()));
}
std::vector<unsigned char> pngBytes(const cv::Mat &bgrOrGray)
{
    std::vector<unsigned char> b;
    cv::imencode(".png", bgrOrGray, b);
    return b;
}
bool contains(const std::string &haystack, const std::string &needle) { return haystack.find(needle) != std::string::npos; }
} // namespace

class TestCut : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void naturalOrder()
    {
        std::vector<std::string> names = {"10.png", "2.png", "A0001.tif", "1.png", "b3.png", "B10.png", "b2.png"};
        std::sort(names.begin(), names.end(), naturalLess);
        const std::vector<std::string> expected = {"1.png", "2.png", "10.png", "A0001.tif", "b2.png", "b3.png", "B10.png"};
        QCOMPARE(names, expected);
        QVERIFY(naturalLess("A0002", "A10"));
        QVERIFY(!naturalLess("A10", "A0002"));
    }

    void folderListingSortsAndFilters()
    {
        QTemporaryDir dir;
        const fs::path d = dir.path().toStdString();
        for (const char *n : {"10.png", "2.png", "1.png"})
            writeBytes(d / n, pngBytes(cv::Mat(4, 4, CV_8UC1, cv::Scalar(255))));
        writeBytes(d / "notes.txt", {'h', 'i'});
        auto files = listCutFolder(d);
        QVERIFY(files.ok());
        QCOMPARE(files->size(), size_t(3));
        QCOMPARE((*files)[2].filename().string(), std::string("10.png"));
    }

    // Gray is replicated; RGBA is composited over white; 16 bit is scaled.
    void pixelFormats()
    {
        QTemporaryDir dir;
        const fs::path d = dir.path().toStdString();
        cv::Mat gray(2, 2, CV_8UC1, cv::Scalar(51)); // 51/255 = 0.2
        writeBytes(d / "gray.png", pngBytes(gray));
        auto g = loadDrawing(d / "gray.png");
        QVERIFY(g.ok());
        QCOMPARE(g->type(), CV_32FC3);
        QVERIFY(std::abs(g->at<cv::Vec3f>(0, 0)[2] - 0.2f) < 1e-6);

        // BGRA: pure black at alpha 128/255 over white → 1 − 128/255.
        cv::Mat rgba(2, 2, CV_8UC4, cv::Scalar(0, 0, 0, 128));
        rgba.at<cv::Vec4b>(1, 1) = cv::Vec4b(0, 0, 255, 255); // opaque red (BGR order)
        writeBytes(d / "rgba.png", pngBytes(rgba));
        auto a = loadDrawing(d / "rgba.png");
        QVERIFY(a.ok());
        QVERIFY(std::abs(a->at<cv::Vec3f>(0, 0)[0] - (1.f - 128.f / 255.f)) < 1e-6);
        const cv::Vec3f red = a->at<cv::Vec3f>(1, 1);
        QCOMPARE(red, cv::Vec3f(1, 0, 0)); // RGB order in core

        cv::Mat deep(2, 2, CV_16UC3, cv::Scalar(0, 0, 32768));
        std::vector<unsigned char> tif;
        cv::imencode(".tif", deep, tif);
        writeBytes(d / "deep.tif", tif);
        auto t = loadDrawing(d / "deep.tif");
        QVERIFY(t.ok());
        QVERIFY(std::abs(t->at<cv::Vec3f>(0, 0)[0] - 32768.f / 65535.f) < 1e-6); // not truncated to 8 bit
    }

    // Variants scanners and paint programs write: a CMYK JPEG, a palette
    // PNG (fixtures in tests/data, see its README), a two-page TIFF.
    void cmykPaletteAndPages()
    {
        const fs::path data = fs::path(qEnvironmentVariable("IB_SOURCE_DIR").toStdString()) / "tests/data";
        auto cmyk = loadDrawing(data / "cmyk.jpg");
        QVERIFY2(cmyk.ok(), cmyk.ok() ? "" : cmyk.status().message.c_str());
        QCOMPARE(cmyk->type(), CV_32FC3);
        QCOMPARE(cmyk->size(), cv::Size(8, 8));
        for (int c = 0; c < 3; ++c) {
            QVERIFY(cmyk->at<cv::Vec3f>(3, 0)[c] > 0.95f); // white stays white (not inverted)
            QVERIFY(cmyk->at<cv::Vec3f>(3, 7)[c] < 0.05f); // black stays black
        }
        auto palette = loadDrawing(data / "palette.png");
        QVERIFY2(palette.ok(), palette.ok() ? "" : palette.status().message.c_str());
        QCOMPARE(palette->at<cv::Vec3f>(0, 0), cv::Vec3f(1, 1, 1));
        QCOMPARE(palette->at<cv::Vec3f>(7, 0), cv::Vec3f(1, 0, 0)); // red, in RGB order

        QTemporaryDir dir;
        const fs::path pages = fs::path(dir.path().toStdString()) / "pages.tif";
        const cv::Mat first(6, 5, CV_8UC3, cv::Scalar(255, 255, 255)), second(6, 5, CV_8UC3, cv::Scalar(0, 0, 0));
        QVERIFY(cv::imwritemulti(pages.string(), std::vector<cv::Mat>{first, second}));
        std::string note;
        auto tiff = loadDrawing(pages, &note);
        QVERIFY2(tiff.ok(), tiff.ok() ? "" : tiff.status().message.c_str());
        QCOMPARE(tiff->at<cv::Vec3f>(2, 2), cv::Vec3f(1, 1, 1)); // the first page
        QVERIFY2(contains(note, "has 2 pages; only the first is used") && contains(note, "pages.tif"), note.c_str());
    }

    void japaneseAndSpacesInPath()
    {
        QTemporaryDir dir;
        const fs::path d = fs::path(dir.path().toStdString()) / "カット 01 動画";
        test::writeCut(d, test::movingDisc({32, 32}, 3, 2));
        auto cut = loadCut(d);
        QVERIFY2(cut.ok(), cut.status().message.c_str());
        QCOMPARE(cut->count(), 3);
    }

    void badInputs_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("expected"); // a piece of the message
        QTest::newRow("empty folder") << "empty" << "holds no drawings";
        QTest::newRow("zero bytes") << "zero" << "empty (0 bytes)";
        QTest::newRow("truncated png") << "truncated" << "truncated";
        QTest::newRow("not an image") << "garbage" << "is not a PNG";
        QTest::newRow("wrong extension") << "wrongext" << "holds a JPEG image but its name says PNG";
        QTest::newRow("mixed sizes") << "sizes" << "2.png is 8×4";
        QTest::newRow("huge") << "huge" << "20000×15000";
        QTest::newRow("not a folder") << "nofolder" << "is not a folder";
    }
    void badInputs()
    {
        QFETCH(QString, kind);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        fs::path d = dir.path().toStdString();
        const auto white = pngBytes(cv::Mat(4, 4, CV_8UC1, cv::Scalar(255)));
        if (kind == QLatin1String("zero")) {
            writeBytes(d / "1.png", {});
        } else if (kind == QLatin1String("truncated")) {
            auto b = pngBytes(cv::Mat(64, 64, CV_8UC3, cv::Scalar(10, 200, 30)));
            b.resize(b.size() / 2);
            writeBytes(d / "1.png", b);
        } else if (kind == QLatin1String("garbage")) {
            writeBytes(d / "1.png", {'h', 'e', 'l', 'l', 'o'});
        } else if (kind == QLatin1String("wrongext")) {
            std::vector<unsigned char> jpg;
            cv::imencode(".jpg", cv::Mat(4, 4, CV_8UC3, cv::Scalar(255, 255, 255)), jpg);
            writeBytes(d / "1.png", jpg);
        } else if (kind == QLatin1String("sizes")) {
            writeBytes(d / "1.png", white);
            writeBytes(d / "2.png", pngBytes(cv::Mat(4, 8, CV_8UC1, cv::Scalar(255))));
        } else if (kind == QLatin1String("huge")) {
            // A valid PNG header claiming 20000×15000 (IHDR patched; refused before decoding).
            auto b = white;
            const uint32_t w = 20000, h = 15000;
            for (int i = 0; i < 4; ++i) {
                b[size_t(16 + i)] = uint8_t(w >> (24 - 8 * i));
                b[size_t(20 + i)] = uint8_t(h >> (24 - 8 * i));
            }
            writeBytes(d / "1.png", b);
        } else if (kind == QLatin1String("nofolder")) {
            d /= "missing";
        }
        auto cut = loadCut(d);
        QVERIFY(!cut.ok());
        QCOMPARE(cut.status().code, StatusCode::BadInput);
        QVERIFY2(contains(cut.status().message, expected.toStdString()), cut.status().message.c_str());
        if (kind != QLatin1String("empty") && kind != QLatin1String("nofolder") && kind != QLatin1String("sizes"))
            QVERIFY2(contains(cut.status().message, "1.png"), cut.status().message.c_str()); // names the file
        if (kind == QLatin1String("sizes"))
            QVERIFY2(contains(cut.status().message, "1.png is 4×4"), cut.status().message.c_str()); // names both
    }

    void trainingNeedsThreeDrawings()
    {
        QTemporaryDir dir;
        const fs::path d = dir.path().toStdString();
        test::writeCut(d, test::movingDisc({32, 32}, 2, 2));
        auto cut = loadCut(d);
        QVERIFY(cut.ok());
        const Status s = checkTrainable(*cut);
        QCOMPARE(s.code, StatusCode::BadInput);
        QVERIFY2(contains(s.message, "at least 3"), s.message.c_str());
    }

    void modeDetection()
    {
        Cut lines;
        lines.drawings = test::movingDisc({64, 64}, 3, 2, 3);
        QCOMPARE(detectMode(lines), DrawingMode::Scan);
        Cut cels;
        for (int i = 0; i < 3; ++i) {
            cv::Mat m(64, 64, CV_32FC3, cv::Scalar(1, 1, 1));
            cv::rectangle(m, cv::Rect(8, 8, 40, 40), cv::Scalar(0.9, 0.4, 0.3), cv::FILLED);
            cels.drawings.push_back(m);
        }
        QCOMPARE(detectMode(cels), DrawingMode::Cel);

        // Close thin lines (hatching, a dense drawing at a small size) are
        // line art: one-pixel black lines three pixels apart, which an
        // average over 4×4 blocks would turn into a mid-grey fill.
        Cut hatching;
        for (int i = 0; i < 3; ++i) {
            cv::Mat m(64, 64, CV_32FC3, cv::Scalar(1, 1, 1));
            for (int x = i; x < 64; x += 3)
                m.col(x).setTo(cv::Scalar::all(0));
            hatching.drawings.push_back(m);
        }
        QCOMPARE(detectMode(hatching), DrawingMode::Scan);
    }

    // Padding is white at right/bottom to multiples of 16; cropping restores.
    void padAndCrop()
    {
        cv::Mat m(17, 33, CV_32FC3, cv::Scalar::all(0.25));
        const cv::Mat p = padToMultiple(m);
        QCOMPARE(p.size(), cv::Size(48, 32));
        QCOMPARE(p.at<cv::Vec3f>(16, 32), cv::Vec3f(0.25f, 0.25f, 0.25f));
        QCOMPARE(p.at<cv::Vec3f>(17, 0), cv::Vec3f(1, 1, 1));
        QCOMPARE(p.at<cv::Vec3f>(0, 33), cv::Vec3f(1, 1, 1));
        QCOMPARE(cv::norm(cropTo(p, m.size()), m, cv::NORM_INF), 0.0);
        const cv::Mat exact(32, 16, CV_32FC3);
        QCOMPARE(padToMultiple(exact).size(), cv::Size(16, 32));
    }

    // Tensor layout: pixel (x=2, y=1) channel R lands at [0][0][1][2].
    void tensorLayout()
    {
        cv::Mat m(3, 4, CV_32FC3, cv::Scalar::all(0));
        m.at<cv::Vec3f>(1, 2) = cv::Vec3f(0.1f, 0.2f, 0.3f);
        const torch::Tensor t = toTensor(m);
        QCOMPARE(t.sizes().vec(), (std::vector<int64_t>{1, 3, 3, 4}));
        QCOMPARE(t.index({0, 0, 1, 2}).item<float>(), 0.1f);
        QCOMPARE(t.index({0, 2, 1, 2}).item<float>(), 0.3f);
        QCOMPARE(toMat(t).at<cv::Vec3f>(1, 2), cv::Vec3f(0.1f, 0.2f, 0.3f));
    }
};

QTEST_GUILESS_MAIN(TestCut)
#include "tst_cut.moc"
