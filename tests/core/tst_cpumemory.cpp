// The cache of large CPU tensor buffers (net/CpuMemory.h): a freed buffer
// comes back for the next tensor of its size, small tensors and much
// smaller requests do not take cached buffers, the limit holds, a job's end
// frees the cache, and tensors allocated and freed on several threads keep
// their contents; OpenCV's large images share the cache.
#include "TestSupport.h"
#include "net/CpuMemory.h"

#include <QtTest>

#include <opencv2/core.hpp>

#include <thread>

using namespace ib;

namespace {
constexpr size_t kMiB = size_t(1) << 20;
// A float tensor of exactly `mib` MiB.
torch::Tensor tensorOfMiB(int64_t mib) { return torch::empty({mib, int64_t(kMiB / sizeof(float))}); }
} // namespace

class TestCpuMemory : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        test::useTestThreads(); // installs the cache
        if (!cpuMemoryCacheActive())
            QSKIP("the buffer cache is not installed in this build (AddressSanitizer) or was turned off (IB_CPU_MEMORY_CACHE=0)");
    }

    void init() { releaseCachedCpuMemory(); }

    void aFreedBufferServesTheNextTensorOfItsSize()
    {
        torch::Tensor a = tensorOfMiB(16);
        void *first = a.data_ptr();
        QCOMPARE(cpuMemoryStats().liveBytes, 16 * kMiB);
        a = torch::Tensor();
        QCOMPARE(cpuMemoryStats().cachedBytes, 16 * kMiB);
        QCOMPARE(cpuMemoryStats().liveBytes, size_t(0));
        const size_t hits = cpuMemoryStats().hits;
        torch::Tensor b = tensorOfMiB(16);
        QCOMPARE(b.data_ptr(), first);
        QCOMPARE(cpuMemoryStats().hits, hits + 1);
        QCOMPARE(cpuMemoryStats().cachedBytes, size_t(0));
        // Sizes are rounded up to whole 2 MiB pages: 15 MiB + 1 byte takes
        // a 16 MiB buffer, and a freed one of 16 MiB serves it.
        b = torch::Tensor();
        torch::Tensor c = torch::empty({int64_t(15 * kMiB + 1)}, torch::kUInt8);
        QCOMPARE(c.data_ptr(), first);
    }

    void smallTensorsAndMuchSmallerRequestsAreNotServedFromTheCache()
    {
        torch::Tensor small = torch::empty({1000});
        small = torch::Tensor();
        QCOMPARE(cpuMemoryStats().cachedBytes, size_t(0));

        torch::Tensor big = tensorOfMiB(64);
        void *bigBuffer = big.data_ptr();
        big = torch::Tensor();
        QCOMPARE(cpuMemoryStats().cachedBytes, 64 * kMiB);
        // 16 MiB would waste three quarters of the cached 64 MiB.
        torch::Tensor other = tensorOfMiB(16);
        QVERIFY(other.data_ptr() != bigBuffer);
        QCOMPARE(cpuMemoryStats().cachedBytes, 64 * kMiB);
        // 56 MiB is within a quarter of it: 56 · 1.25 = 70 ≥ 64.
        torch::Tensor close = tensorOfMiB(56);
        QCOMPARE(close.data_ptr(), bigBuffer);
    }

    void theLimitHolds()
    {
        setCacheLimitBytesForTesting(20 * kMiB);
        torch::Tensor a = tensorOfMiB(16);
        torch::Tensor b = tensorOfMiB(8);
        a = torch::Tensor();
        QCOMPARE(cpuMemoryStats().cachedBytes, 16 * kMiB);
        b = torch::Tensor(); // 16 + 8 > 20: freed, not cached
        QCOMPARE(cpuMemoryStats().cachedBytes, 16 * kMiB);
        setCacheLimitBytesForTesting(0);
    }

    void cachedAndLiveStayWithinTwiceTheMostEverLive()
    {
        auto allocate = [](int mib, int count) {
            std::vector<torch::Tensor> v;
            for (int i = 0; i < count; ++i)
                v.push_back(tensorOfMiB(mib));
            return v;
        };
        // Three 8 MiB buffers live at once: the most ever live is 24 MiB.
        allocate(8, 3);
        QCOMPARE(cpuMemoryStats().cachedBytes, 24 * kMiB);
        // 6 MiB does not take an 8 MiB buffer (8 > 6 · 1.25): three new
        // ones, 24 + 18 = 42 ≤ 48, nothing freed.
        allocate(6, 3);
        QCOMPARE(cpuMemoryStats().cachedBytes, 42 * kMiB);
        // 4 MiB takes neither. The first: 42 + 4 = 46 ≤ 48. The second
        // would make 50: one 8 MiB buffer is freed (34 + 8 = 42). The
        // third: 34 + 12 = 46.
        {
            const auto four = allocate(4, 3);
            QCOMPARE(cpuMemoryStats().cachedBytes, 34 * kMiB);
            QCOMPARE(cpuMemoryStats().liveBytes, 12 * kMiB);
        }
        QCOMPARE(cpuMemoryStats().cachedBytes, 46 * kMiB);
    }

    void aJobScopeFreesTheCacheWhenItEnds()
    {
        {
            const CpuMemoryJobScope scope;
            torch::Tensor a = tensorOfMiB(8);
            a = torch::Tensor();
            QCOMPARE(cpuMemoryStats().cachedBytes, 8 * kMiB);
        }
        QCOMPARE(cpuMemoryStats().cachedBytes, size_t(0));
    }

    void tensorsOfSeveralThreadsKeepTheirContents()
    {
        constexpr int kThreads = 4;
        constexpr int kRounds = 50;
        std::vector<int> wrong(kThreads, 0);
        std::vector<std::thread> threads;
        for (int t = 0; t < kThreads; ++t) {
            threads.emplace_back([t, &wrong] {
                for (int round = 0; round < kRounds; ++round) {
                    // 2–5 MiB: the sizes the threads ask for overlap.
                    torch::Tensor x = torch::full({int64_t((2 + (round + t) % 4) * kMiB / sizeof(float))}, float(t * 1000 + round));
                    std::this_thread::yield();
                    if (x.min().item<float>() != float(t * 1000 + round) || x.max().item<float>() != float(t * 1000 + round))
                        ++wrong[size_t(t)];
                }
            });
        }
        for (auto &th : threads)
            th.join();
        for (int t = 0; t < kThreads; ++t)
            QCOMPARE(wrong[size_t(t)], 0);
        QCOMPARE(cpuMemoryStats().liveBytes, size_t(0));
        QVERIFY(cpuMemoryStats().hits > 0);
    }

    // OpenCV's images of 32 MiB and more come from the cache as tensors do;
    // smaller ones and images on the caller's own memory do not touch it.
    void largeImagesAreServedFromTheCache()
    {
        // 2048 × 1366 RGB floats: 33.6 MB, rounded up to 34 MiB.
        const cv::Size large(2048, 1366);
        const size_t largeBytes = 34 * kMiB;
        cv::Mat a(large, CV_32FC3, cv::Scalar(0.25f, 0.5f, 0.75f));
        const uchar *first = a.data;
        QCOMPARE(cpuMemoryStats().liveBytes, largeBytes);
        cv::Mat shared = a; // a second header on the same buffer
        a.release();
        QCOMPARE(cpuMemoryStats().liveBytes, largeBytes);
        QCOMPARE(shared.at<cv::Vec3f>(1365, 2047), cv::Vec3f(0.25f, 0.5f, 0.75f));
        shared.release();
        QCOMPARE(cpuMemoryStats().liveBytes, size_t(0));
        QCOMPARE(cpuMemoryStats().cachedBytes, largeBytes);
        const size_t hits = cpuMemoryStats().hits;
        cv::Mat b(large, CV_32FC3);
        QCOMPARE(static_cast<const uchar *>(b.data), first);
        QCOMPARE(cpuMemoryStats().hits, hits + 1);
        b.setTo(cv::Scalar::all(1.0));
        cv::Mat copy = b.clone(); // another of the same size: a new buffer
        QVERIFY(copy.data != b.data);
        QCOMPARE(cpuMemoryStats().liveBytes, 2 * largeBytes);
        QCOMPARE(cv::norm(copy, b, cv::NORM_INF), 0.0);
        b.release();
        copy.release();
        QCOMPARE(cpuMemoryStats().cachedBytes, 2 * largeBytes);

        // Under 32 MiB (a 1754×1240 drawing, 26 MB): glibc's heap, not the cache.
        releaseCachedCpuMemory();
        {
            cv::Mat drawing(1240, 1754, CV_32FC3, cv::Scalar::all(1.0));
            QCOMPARE(cpuMemoryStats().liveBytes, size_t(0));
        }
        QCOMPARE(cpuMemoryStats().cachedBytes, size_t(0));
        // The caller's memory stays the caller's.
        std::vector<float> own(size_t(large.area()) * 3, 0.5f);
        {
            cv::Mat view(large, CV_32FC3, own.data());
            QCOMPARE(cpuMemoryStats().liveBytes, size_t(0));
        }
        QCOMPARE(cpuMemoryStats().cachedBytes, size_t(0));
        QCOMPARE(own.back(), 0.5f);
    }
};

QTEST_GUILESS_MAIN(TestCpuMemory)
#include "tst_cpumemory.moc"
