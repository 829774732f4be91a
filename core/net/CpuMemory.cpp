#include "net/CpuMemory.h"

#include <c10/core/CPUAllocator.h>
#include <c10/core/impl/alloc_cpu.h>
#include <c10/util/Exception.h>
#include <opencv2/core/mat.hpp>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <malloc.h>
#include <map>
#include <mutex>
#include <sys/mman.h>
#include <unistd.h>
#include <unordered_map>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define IB_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IB_UNDER_ASAN 1
#endif
#endif

namespace ib {

namespace {

constexpr size_t kLargeBuffer = size_t(1) << 20;   // cached from this size up
constexpr size_t kBufferAlignment = size_t(2) << 20; // a transparent huge page
constexpr size_t kMaxCacheBytes = size_t(4) << 30;
// glibc's mmap threshold, fixed at its highest (installCpuMemoryCache):
// blocks from this size up are mapped afresh and unmapped on free.
constexpr size_t kMmapThreshold = size_t(32) << 20;

size_t roundUp(size_t n, size_t to) { return (n + to - 1) / to * to; }

// The cache's state. Leaked on purpose: tensors may be freed during exit,
// after function-local statics would have been destroyed.
struct Cache {
    std::mutex mutex;
    std::unordered_map<void *, size_t> live;  // large buffers in use → size
    std::multimap<size_t, void *> free;        // cached buffers by size
    size_t cachedBytes = 0;
    size_t liveBytes = 0;
    size_t liveHighWater = 0; // the most liveBytes has been
    size_t hits = 0;
    size_t misses = 0;
    size_t limitOverride = 0;
};

Cache &cache()
{
    static Cache *c = new Cache;
    return *c;
}

std::atomic<bool> g_active{false};

void freeAll(std::multimap<size_t, void *> &buffers)
{
    for (auto &entry : buffers)
        std::free(entry.second);
    buffers.clear();
}

void freeBuffer(void *p)
{
    if (!p)
        return;
    Cache &c = cache();
    std::unique_lock lock(c.mutex);
    const auto it = c.live.find(p);
    if (it == c.live.end()) {
        lock.unlock();
        c10::free_cpu(p); // a small buffer, allocated by alloc_cpu
        return;
    }
    const size_t size = it->second;
    c.live.erase(it);
    c.liveBytes -= size;
    const size_t limit = c.limitOverride ? c.limitOverride : cacheLimitBytes();
    if (c.cachedBytes + size <= limit) {
        c.free.emplace(size, p);
        c.cachedBytes += size;
        return;
    }
    lock.unlock();
    std::free(p);
}

// A buffer of at least n bytes from the cache or the system; null when
// there is not enough memory.
void *allocateLargeOrNull(size_t n)
{
    const size_t size = roundUp(n, kBufferAlignment);
    Cache &c = cache();
    std::vector<void *> toFree;
    {
        std::lock_guard lock(c.mutex);
        // The smallest cached buffer that fits without wasting more than a
        // quarter: shapes repeat exactly, so most requests hit their size.
        const auto it = c.free.lower_bound(size);
        if (it != c.free.end() && it->first <= size + size / 4) {
            void *p = it->second;
            const size_t got = it->first;
            c.free.erase(it);
            c.cachedBytes -= got;
            c.live.emplace(p, got);
            c.liveBytes += got;
            c.liveHighWater = std::max(c.liveHighWater, c.liveBytes);
            ++c.hits;
            return p;
        }
        ++c.misses;
        // A size the cache cannot serve (an edge tile, a new crop). Keep
        // what is cached plus what is live within twice the most ever live
        // at once: enough for the few tile sizes of one frame to stay
        // cached, while a frame of many sizes (3508×2480) does not grow the
        // cache past what its work needs. Largest buffers go first.
        const size_t liveAfter = c.liveBytes + size;
        const size_t bound = 2 * std::max(c.liveHighWater, liveAfter);
        while (!c.free.empty() && c.cachedBytes + liveAfter > bound) {
            auto largest = std::prev(c.free.end());
            c.cachedBytes -= largest->first;
            toFree.push_back(largest->second);
            c.free.erase(largest);
        }
    }
    for (void *old : toFree)
        std::free(old);
    void *p = nullptr;
    if (posix_memalign(&p, kBufferAlignment, size) != 0) {
        // What the cache holds may be what is missing.
        releaseCachedCpuMemory();
        if (posix_memalign(&p, kBufferAlignment, size) != 0)
            p = nullptr;
    }
    if (!p)
        return nullptr;
#ifdef MADV_HUGEPAGE
    madvise(p, size, MADV_HUGEPAGE); // best effort: fewer, larger page faults
#endif
    std::lock_guard lock(c.mutex);
    c.live.emplace(p, size);
    c.liveBytes += size;
    c.liveHighWater = std::max(c.liveHighWater, c.liveBytes);
    return p;
}

class CachingCpuAllocator final : public c10::Allocator {
public:
    c10::DataPtr allocate(size_t n) const override
    {
        void *p = nullptr;
        if (n < kLargeBuffer) {
            p = c10::alloc_cpu(n);
        } else {
            p = allocateLargeOrNull(n);
            TORCH_CHECK(p, "not enough memory: tried to allocate ", n, " bytes");
        }
        return {p, p, &freeBuffer, c10::Device(c10::DeviceType::CPU)};
    }
    c10::DeleterFnPtr raw_deleter() const override { return &freeBuffer; }
};

// OpenCV's images from kMmapThreshold up, from the same cache: glibc maps
// each such block afresh and unmaps it on free, so every such image (a
// 2480×3508 scan is 104 MB as RGB floats) had all its pages faulted in and
// zeroed again. Below that, the heap reuses them already. Everything else
// as OpenCV's own StdMatAllocator.

class CachingMatAllocator final : public cv::MatAllocator {
public:
    cv::UMatData *allocate(int dims, const int *sizes, int type, void *data0, size_t *step, cv::AccessFlag,
                           cv::UMatUsageFlags) const override
    {
        size_t total = CV_ELEM_SIZE(type);
        for (int i = dims - 1; i >= 0; --i) {
            if (step) {
                if (data0 && step[i] != cv::Mat::AUTO_STEP) {
                    CV_Assert(total <= step[i]);
                    total = step[i];
                } else {
                    step[i] = total;
                }
            }
            total *= size_t(sizes[i]);
        }
        uchar *data = static_cast<uchar *>(data0);
        if (!data) {
            data = static_cast<uchar *>(total >= kMmapThreshold ? allocateLargeOrNull(total) : cv::fastMalloc(total));
            if (!data)
                throw std::bad_alloc();
        }
        auto *u = new cv::UMatData(this);
        u->data = u->origdata = data;
        u->size = total;
        if (data0)
            u->flags |= cv::UMatData::USER_ALLOCATED;
        return u;
    }

    bool allocate(cv::UMatData *u, cv::AccessFlag, cv::UMatUsageFlags) const override { return u != nullptr; }

    void deallocate(cv::UMatData *u) const override
    {
        if (!u)
            return;
        CV_Assert(u->urefcount == 0 && u->refcount == 0);
        if (!(u->flags & cv::UMatData::USER_ALLOCATED)) {
            if (u->size >= kMmapThreshold)
                freeBuffer(u->origdata);
            else
                cv::fastFree(u->origdata);
            u->origdata = nullptr;
        }
        delete u;
    }
};

} // namespace

size_t cacheLimitBytes()
{
    // Read once: it is consulted on every free of a large buffer.
    static const size_t limit = [] {
        const long pages = sysconf(_SC_PHYS_PAGES);
        const long pageSize = sysconf(_SC_PAGESIZE);
        if (pages <= 0 || pageSize <= 0)
            return size_t(1) << 30;
        return std::min(kMaxCacheBytes, size_t(pages) * size_t(pageSize) / 4);
    }();
    return limit;
}

bool installCpuMemoryCache()
{
    static const bool installed = [] {
#ifdef IB_UNDER_ASAN
        return false;
#else
        const char *setting = std::getenv("IB_CPU_MEMORY_CACHE");
        if (setting && std::strcmp(setting, "0") == 0)
            return false;
        cache();
        // glibc raises its mmap threshold each time a mapped block is freed,
        // up to 32 MiB, so that blocks of that size come from the heap and
        // are reused. LibTorch's large frees no longer reach it, so without
        // this the threshold stays low and every OpenCV image above 128 KiB
        // (tiles, masks, frames) is mapped, faulted in and unmapped again
        // (measured: a ¼-width frame took 0.79 s instead of 0.35 s). Fixed
        // values keep what the dynamic rule reached before.
        // The heap's free top goes back to the system only beyond 1 GiB
        // (at most the cache's limit), and all free memory at the end of a
        // job (releaseCachedCpuMemory). A job's images and flows come and
        // go a pair at a time, and at 128 MiB a large pair's freed top was
        // trimmed after every pair and faulted in again on the next: the
        // motion along arcs at ×4 of a 1754×1240 pair of cels took 1.49 s
        // instead of 0.93 on one thread (docs/benchmarks.md).
        mallopt(M_MMAP_THRESHOLD, int(kMmapThreshold));
        mallopt(M_TRIM_THRESHOLD, int(std::min<size_t>(size_t(1) << 30, cacheLimitBytes())));
        // Priority above the default allocator's (0); the allocator lives
        // as long as the process.
        c10::SetCPUAllocator(new CachingCpuAllocator, 1);
        // Mats allocated before keep the allocator they were made with.
        cv::Mat::setDefaultAllocator(new CachingMatAllocator);
        g_active.store(true);
        return true;
#endif
    }();
    return installed;
}

bool cpuMemoryCacheActive() { return g_active.load(); }

void releaseCachedCpuMemory()
{
    std::multimap<size_t, void *> buffers;
    {
        Cache &c = cache();
        std::lock_guard lock(c.mutex);
        buffers.swap(c.free);
        c.cachedBytes = 0;
        c.liveHighWater = c.liveBytes; // the next job sets its own
    }
    freeAll(buffers);
    if (g_active.load())
        malloc_trim(0); // what glibc's heap keeps free, OpenCV's images included
}

CpuMemoryStats cpuMemoryStats()
{
    Cache &c = cache();
    std::lock_guard lock(c.mutex);
    return {c.cachedBytes, c.liveBytes, c.hits, c.misses};
}

void setCacheLimitBytesForTesting(size_t bytes)
{
    Cache &c = cache();
    std::lock_guard lock(c.mutex);
    c.limitOverride = bytes;
}

} // namespace ib
