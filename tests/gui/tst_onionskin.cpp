// The onion skin's compositing, checked pixel by pixel against values
// worked out by hand (see OnionSkin.h for the model):
//   a layer's ink coverage a = 1 − min(R,G,B)/255, its premultiplied ink
//   colour p − min(p); tinted ink = (1−s)·(p − min) + s·tint·a; faded by the
//   layer's opacity o; painted "over" the paper, farthest layer first,
//   previous before next at one distance; the current drawing last.

#include "OnionSkin.h"

#include <QtTest>

using namespace ib;

namespace {

QImage whiteImage(int w = 8, int h = 2)
{
    QImage img(w, h, QImage::Format_RGB32);
    img.fill(Qt::white);
    return img;
}

QImage withPixels(std::initializer_list<std::pair<QPoint, QRgb>> pixels)
{
    QImage img = whiteImage();
    for (const auto &[p, c] : pixels)
        img.setPixel(p, c);
    return img;
}

// The stored (premultiplied) value, not QImage::pixel()'s interpretation.
QRgb raw(const QImage &img, int x, int y) { return reinterpret_cast<const QRgb *>(img.constScanLine(y))[x]; }

QString rgba(QRgb c) { return QStringLiteral("(%1,%2,%3,%4)").arg(qRed(c)).arg(qGreen(c)).arg(qBlue(c)).arg(qAlpha(c)); }

#define COMPARE_PIXEL(img, x, y, r, g, b, a) QCOMPARE(rgba(raw(img, x, y)), rgba(qRgba(r, g, b, a)))

const QRgb black = qRgb(0, 0, 0);

OnionSkinOptions testOptions()
{
    OnionSkinOptions o;
    o.enabled = true;
    o.previousCount = 3;
    o.nextCount = 2;
    o.maxOpacity = 0.6;
    o.minOpacity = 0.2;
    o.tintStrength = 1.0;
    o.previousTint = QColor(255, 0, 0);
    o.nextTint = QColor(0, 0, 255);
    return o;
}

} // namespace

class TestOnionSkin : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void opacityIsGraded_data()
    {
        QTest::addColumn<int>("distance");
        QTest::addColumn<int>("count");
        QTest::addColumn<double>("expected");
        // max 0.6 → min 0.2, linear over the drawings of one side.
        QTest::newRow("only one") << 1 << 1 << 0.6;
        QTest::newRow("nearest of 3") << 1 << 3 << 0.6;
        QTest::newRow("middle of 3") << 2 << 3 << 0.4;
        QTest::newRow("farthest of 3") << 3 << 3 << 0.2;
        QTest::newRow("nearest of 5") << 1 << 5 << 0.6;
        QTest::newRow("second of 5") << 2 << 5 << 0.5;
        QTest::newRow("farthest of 5") << 5 << 5 << 0.2;
    }
    void opacityIsGraded()
    {
        QFETCH(int, distance);
        QFETCH(int, count);
        QFETCH(double, expected);
        QVERIFY(qAbs(onionOpacity(testOptions(), distance, count) - expected) < 1e-12);
    }

    void pixelsHaveTheExpectedTintAndOpacity()
    {
        // Current: black at (0,0), grey 128 at (1,0).
        const QImage current = withPixels({{{0, 0}, black}, {{1, 0}, qRgb(128, 128, 128)}});
        // Previous, nearest first: black at (2,0) and under the current line
        // at (0,0); then (3,0); then (4,0). Next: (5,0) and (2,0).
        const std::vector<QImage> previous = {withPixels({{{2, 0}, black}, {{0, 0}, black}}), withPixels({{{3, 0}, black}}),
                                              withPixels({{{4, 0}, black}})};
        const std::vector<QImage> next = {withPixels({{{5, 0}, black}, {{2, 0}, black}})};
        const QImage out = composeOnionSkin(current, previous, next, testOptions(), Qt::white);
        QCOMPARE(out.size(), current.size());

        // The current drawing is on top and unchanged.
        COMPARE_PIXEL(out, 0, 0, 0, 0, 0, 255);
        COMPARE_PIXEL(out, 1, 0, 128, 128, 128, 255);
        // Nearest previous, o = 0.6, red: 0.6·(255,0,0) + 0.4·255 = (255,102,102),
        // then the nearest next, o = 0.6 (only one next drawing), blue, over it:
        // 0.6·(0,0,255) + 0.4·(255,102,102) = (102, 40.8, 193.8).
        COMPARE_PIXEL(out, 2, 0, 102, 41, 194, 255);
        // Second previous, o = 0.4: 0.4·(255,0,0) + 0.6·255 = (255,153,153).
        COMPARE_PIXEL(out, 3, 0, 255, 153, 153, 255);
        // Farthest previous, o = 0.2: (255, 204, 204).
        COMPARE_PIXEL(out, 4, 0, 255, 204, 204, 255);
        // Next alone, o = 0.6, blue: (102, 102, 255).
        COMPARE_PIXEL(out, 5, 0, 102, 102, 255, 255);
        // Paper.
        COMPARE_PIXEL(out, 6, 0, 255, 255, 255, 255);
        COMPARE_PIXEL(out, 7, 1, 255, 255, 255, 255);
    }

    void sidesCanBeSwitchedOff()
    {
        const QImage current = whiteImage();
        const std::vector<QImage> previous = {withPixels({{{2, 0}, black}})};
        const std::vector<QImage> next = {withPixels({{{5, 0}, black}})};
        OnionSkinOptions o = testOptions();
        o.showPrevious = false;
        QImage out = composeOnionSkin(current, previous, next, o, Qt::white);
        COMPARE_PIXEL(out, 2, 0, 255, 255, 255, 255);
        COMPARE_PIXEL(out, 5, 0, 102, 102, 255, 255);
        o.showPrevious = true;
        o.showNext = false;
        out = composeOnionSkin(current, previous, next, o, Qt::white);
        COMPARE_PIXEL(out, 2, 0, 255, 102, 102, 255);
        COMPARE_PIXEL(out, 5, 0, 255, 255, 255, 255);
        o.enabled = false;
        out = composeOnionSkin(current, previous, next, o, Qt::white);
        COMPARE_PIXEL(out, 2, 0, 255, 255, 255, 255);
        COMPARE_PIXEL(out, 5, 0, 255, 255, 255, 255);
    }

    void countsLimitTheLayers()
    {
        const std::vector<QImage> previous = {withPixels({{{2, 0}, black}}), withPixels({{{3, 0}, black}})};
        OnionSkinOptions o = testOptions();
        o.previousCount = 1;
        const QImage out = composeOnionSkin(whiteImage(), previous, {}, o, Qt::white);
        COMPARE_PIXEL(out, 2, 0, 255, 102, 102, 255); // the only one shown: maxOpacity
        COMPARE_PIXEL(out, 3, 0, 255, 255, 255, 255); // beyond the count
    }

    void configurableTintAndStrength()
    {
        // Tint strength 0 keeps the drawing's colour: a half-covered green
        // pixel (128,255,128) has coverage 127/255 and premultiplied ink
        // (0,127,0); at o = 0.6: R = B = 255 − 0.6·127 = 178.8, G = 255.
        OnionSkinOptions o = testOptions();
        o.tintStrength = 0.0;
        const std::vector<QImage> previous = {withPixels({{{2, 0}, qRgb(128, 255, 128)}})};
        QImage out = composeOnionSkin(whiteImage(), previous, {}, o, Qt::white);
        COMPARE_PIXEL(out, 2, 0, 179, 255, 179, 255);
        // A custom tint (green) on a black line at o = 0.6: (102, 255, 102).
        o.tintStrength = 1.0;
        o.previousTint = QColor(0, 255, 0);
        const std::vector<QImage> line = {withPixels({{{2, 0}, black}})};
        out = composeOnionSkin(whiteImage(), line, {}, o, Qt::white);
        COMPARE_PIXEL(out, 2, 0, 102, 255, 102, 255);
    }

    void transparentPaperForTheCheckerboard()
    {
        // Premultiplied output over a transparent paper: a red ink layer at
        // o = 0.6 is (153,0,0) with alpha 153; the current grey 128 is black
        // ink at coverage 127/255; paper stays fully transparent.
        const QImage current = withPixels({{{1, 0}, qRgb(128, 128, 128)}});
        const std::vector<QImage> previous = {withPixels({{{2, 0}, black}})};
        const QImage out = composeOnionSkin(current, previous, {}, testOptions(), QColor(255, 255, 255, 0));
        QCOMPARE(out.format(), QImage::Format_ARGB32_Premultiplied);
        COMPARE_PIXEL(out, 1, 0, 0, 0, 0, 127);
        COMPARE_PIXEL(out, 2, 0, 153, 0, 0, 153);
        COMPARE_PIXEL(out, 6, 0, 0, 0, 0, 0);
    }

    void paperColourShowsThrough()
    {
        // Paper (240, 230, 200); the current drawing's grey 128 over it:
        // 0 + (240,230,200)·(128/255) = (120.5, 115.5, 100.4) → lround.
        const QImage current = withPixels({{{1, 0}, qRgb(128, 128, 128)}});
        const QImage out = composeOnionSkin(current, {}, {}, testOptions(), QColor(240, 230, 200));
        COMPARE_PIXEL(out, 6, 0, 240, 230, 200, 255);
        const QRgb p = raw(out, 1, 0);
        QVERIFY2(qAbs(qRed(p) - 120) <= 1 && qAbs(qGreen(p) - 115) <= 1 && qAbs(qBlue(p) - 100) <= 1, qPrintable(rgba(p)));
    }

    void noLayersLeavesTheDrawingUntouched()
    {
        QImage current(64, 32, QImage::Format_RGB32);
        for (int y = 0; y < current.height(); ++y)
            for (int x = 0; x < current.width(); ++x)
                current.setPixel(x, y, qRgb((x * 37) % 256, (y * 53) % 256, ((x + y) * 11) % 256));
        const QImage out = composeOnionSkin(current, {}, {}, testOptions(), Qt::white);
        for (int y = 0; y < current.height(); ++y)
            for (int x = 0; x < current.width(); ++x)
                QCOMPARE(rgba(raw(out, x, y)), rgba(current.pixel(x, y)));
    }
};

QTEST_GUILESS_MAIN(TestOnionSkin)
#include "tst_onionskin.moc"
