// The frame cache: the LRU stays within its memory bound, composites are
// dropped with the drawings they were made from, the worker decodes ahead;
// and stepping through 1754×1240 scans frame by frame, cached and not, with
// the times it took printed in the log. (Their goals are judged by
// tools/startup-benchmark.sh, not here: a time limit in a unit test fails
// on a slow or instrumented build and proves nothing about speed.)

#include "FrameCache.h"
#include "MainWindow.h"
#include "TestSupport.h"
#include "Viewer.h"

#include "io/ImageIo.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgproc.hpp>

#include <atomic>

using namespace ib;

namespace {

QImage solid(int w, int h, QRgb c)
{
    QImage img(w, h, QImage::Format_RGB32);
    img.fill(c);
    return img;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

// A scan-like drawing: white paper with a few dark strokes that move.
cv::Mat scanDrawing(cv::Size size, int i)
{
    cv::Mat m(size, CV_32FC3, cv::Scalar::all(1.0));
    for (int k = 0; k < 12; ++k) {
        const cv::Point a(200 + k * 110 + i * 9, 150 + (k * 37) % 700);
        const cv::Point b(a.x + 180, a.y + 260 + i * 4);
        cv::line(m, a, b, cv::Scalar::all(0.1), 3, cv::LINE_AA);
        cv::ellipse(m, cv::Point(800 + i * 12, 600), cv::Size(300, 200), 0, 0, 300, cv::Scalar::all(0.15), 2, cv::LINE_AA);
    }
    return m;
}

} // namespace

class TestFrameCache : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        test::useTestThreads();
    }

    void staysWithinItsBudget()
    {
        const qint64 frame = 100 * 100 * 4;
        FrameCache cache(3 * frame);
        std::atomic<int> loads{0};
        cache.setLoader([&loads](const QString &key) {
            ++loads;
            return solid(100, 100, qRgb(key.mid(2).toInt(), 0, 0));
        });
        for (int i = 0; i < 10; ++i) {
            FrameRequest r;
            r.key = QStringLiteral("d:%1").arg(i);
            QCOMPARE(qRed(cache.get(r).pixel(0, 0)), i);
            QVERIFY(cache.usedBytes() <= cache.budget());
        }
        QCOMPARE(cache.count(), 3);
        // The most recent are kept; the oldest went first.
        QVERIFY(!cache.cached(QStringLiteral("d:9")).isNull());
        QVERIFY(!cache.cached(QStringLiteral("d:7")).isNull());
        QVERIFY(cache.cached(QStringLiteral("d:6")).isNull());
        // Touching an entry makes it recent.
        FrameRequest seven;
        seven.key = QStringLiteral("d:7");
        cache.get(seven);
        FrameRequest ten;
        ten.key = QStringLiteral("d:10");
        cache.get(ten);
        QVERIFY(!cache.cached(QStringLiteral("d:7")).isNull());
        QVERIFY(cache.cached(QStringLiteral("d:8")).isNull());
        // A smaller budget evicts at once.
        cache.setBudget(frame);
        QCOMPARE(cache.count(), 1);
        QVERIFY(cache.usedBytes() <= frame);
    }

    void compositesFollowTheirDrawings()
    {
        FrameCache cache(64ll << 20);
        cache.setLoader([](const QString &key) { return solid(8, 8, key == QLatin1String("d:0") ? qRgb(255, 255, 255) : qRgb(0, 0, 0)); });
        FrameRequest r;
        r.key = QStringLiteral("d:0");
        r.previous = {QStringLiteral("d:1")};
        r.composite = true;
        r.onion.previousCount = 1;
        r.onion.maxOpacity = 0.6;
        const QImage a = cache.get(r);
        QCOMPARE(qGreen(a.pixel(0, 0)), 102); // red tint at 0.6 over white
        QVERIFY(!cache.cached(r.displayKey()).isNull());
        cache.invalidate(QStringLiteral("d:1"));
        QVERIFY(cache.cached(r.displayKey()).isNull());
        QVERIFY(!cache.cached(QStringLiteral("d:0")).isNull());
        // Replacing a drawing (a generated frame arriving) drops its composites.
        cache.get(r);
        cache.insert(QStringLiteral("d:1"), solid(8, 8, qRgb(255, 255, 255)));
        QVERIFY(cache.cached(r.displayKey()).isNull());
        QCOMPARE(qGreen(cache.get(r).pixel(0, 0)), 255);
    }

    void decodesAheadOnItsWorker()
    {
        FrameCache cache(64ll << 20);
        std::atomic<bool> onGuiThread{false};
        QThread *gui = QThread::currentThread();
        cache.setLoader([&](const QString &) {
            if (QThread::currentThread() == gui)
                onGuiThread = true;
            return solid(16, 16, qRgb(1, 2, 3));
        });
        QSignalSpy ready(&cache, &FrameCache::frameReady);
        std::vector<FrameRequest> requests;
        for (int i = 0; i < 5; ++i) {
            FrameRequest r;
            r.key = QStringLiteral("d:%1").arg(i);
            requests.push_back(r);
        }
        cache.prefetch(requests);
        cache.waitForIdle();
        QCOMPARE(cache.count(), 5);
        QVERIFY(!onGuiThread);
        QTRY_COMPARE(ready.count(), 5);
    }

    // Stepping through 1754×1240 frames, onion skin on and off: every key
    // press shows the next frame. The times are printed for the log.
    void largeFramesStepInOrder()
    {
        QElapsedTimer open;
        open.start();
        StudioOptions options;
        options.useSettings = false;
        options.interactive = false;
        options.cacheBytes = 512ll << 20;
        MainWindow w(options);
        w.resize(1400, 900);
        w.show();
        QApplication::setActiveWindow(&w);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QApplication::processEvents();
        const qint64 openMs = open.elapsed();
        qInfo("window open: %lld ms", openMs);

        QTemporaryDir dir;
        const cv::Size size(1754, 1240);
        std::vector<cv::Mat> drawings;
        for (int i = 0; i < 8; ++i)
            drawings.push_back(scanDrawing(size, i));
        test::writeCut(dir.filePath(QStringLiteral("scan")).toStdString(), drawings);
        QSignalSpy opened(&w, &MainWindow::cutOpened);
        w.openPath(dir.filePath(QStringLiteral("scan")));
        QVERIFY(opened.wait(120000));
        QCOMPARE(w.viewer()->imageSize(), QSize(1754, 1240));
        QVERIFY(QTest::qWaitForWindowActive(&w));

        for (bool onion : {false, true}) {
            OnionSkinOptions o = w.onionSkin();
            o.enabled = onion;
            w.setOnionSkin(o);
            w.setCurrentFrame(0);
            std::vector<double> cached, uncached;
            for (int round = 0; round < 2; ++round) {
                for (int i = 0; i < 7; ++i) {
                    // Give the decoder the time a 24 fps step would.
                    w.frameCache()->waitForIdle();
                    QElapsedTimer t;
                    t.start();
                    QTest::keyClick(&w, Qt::Key_Right);
                    w.viewer()->repaint(); // include the paint
                    (round == 0 ? uncached : cached).push_back(t.nsecsElapsed() / 1e6);
                    QCOMPARE(w.currentFrame(), i + 1);
                }
                w.setCurrentFrame(0);
            }
            qInfo("step with onion skin %s: median %.2f ms over %zu steps, second pass (first pass %.2f ms)", onion ? "on" : "off",
                  median(cached), cached.size(), median(uncached));
        }
        // For comparison: no cache at all (every step decodes and scales).
        w.setCacheBudget(0);
        std::vector<double> cold;
        for (int i = 0; i < 7; ++i) {
            w.frameCache()->waitForIdle();
            w.frameCache()->clear();
            QElapsedTimer t;
            t.start();
            QTest::keyClick(&w, Qt::Key_Right);
            w.viewer()->repaint();
            cold.push_back(t.nsecsElapsed() / 1e6);
        }
        qInfo("step without a cache (decode on the GUI thread): median %.2f ms", median(cold));
    }
};

QTEST_MAIN(TestFrameCache)
#include "tst_framecache.moc"
