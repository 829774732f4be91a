#include "FrameCache.h"

#include "ImageConvert.h"

#include <QStringList>

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace ib {

namespace {
QString scaleSuffix(double scale) { return scale < 1.0 ? QStringLiteral("@%1").arg(scale, 0, 'f', 5) : QString(); }
} // namespace

QSize scaledSize(QSize full, double scale)
{
    if (scale >= 1.0)
        return full;
    return QSize(std::max(1, qRound(full.width() * scale)), std::max(1, qRound(full.height() * scale)));
}

QImage downscale(const QImage &imageIn, QSize size)
{
    if (imageIn.isNull() || size == imageIn.size())
        return imageIn;
    const QImage image = imageIn.format() == QImage::Format_RGB32 || imageIn.format() == QImage::Format_ARGB32
                                 || imageIn.format() == QImage::Format_ARGB32_Premultiplied
                             ? imageIn
                             : imageIn.convertToFormat(QImage::Format_RGB32);
    QImage out(size, image.format());
    const cv::Mat src(image.height(), image.width(), CV_8UC4, const_cast<uchar *>(image.constBits()), size_t(image.bytesPerLine()));
    cv::Mat dst(out.height(), out.width(), CV_8UC4, out.bits(), size_t(out.bytesPerLine()));
    cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
    return out;
}

QString FrameRequest::displayKey() const
{
    if (!composite)
        return key + scaleSuffix(scale);
    QStringList parts;
    parts << QStringLiteral("onion") << key;
    QStringList p, n;
    for (const QString &k : previous)
        p << k;
    for (const QString &k : next)
        n << k;
    parts << p.join(QLatin1Char(',')) << n.join(QLatin1Char(','));
    parts << QStringLiteral("%1:%2:%3:%4:%5:%6:%7:%8:%9")
                 .arg(onion.effectivePrevious())
                 .arg(onion.effectiveNext())
                 .arg(onion.previousTint.rgba(), 0, 16)
                 .arg(onion.nextTint.rgba(), 0, 16)
                 .arg(onion.tintStrength)
                 .arg(onion.maxOpacity)
                 .arg(onion.minOpacity)
                 .arg(paper.rgba(), 0, 16)
                 .arg(onion.enabled ? 1 : 0);
    return parts.join(QLatin1Char('|')) + scaleSuffix(scale);
}

FrameCache::FrameCache(qint64 budgetBytes, QObject *parent) : QObject(parent), m_budget(budgetBytes)
{
    m_thread = std::thread([this] { run(); });
}

FrameCache::~FrameCache()
{
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
        m_queue.clear();
    }
    m_cv.notify_all();
    m_thread.join();
}

void FrameCache::setLoader(Loader loader)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_loader = std::move(loader);
    ++m_generation;
    m_queue.clear();
    m_lru.clear();
    m_index.clear();
    m_used = 0;
}

void FrameCache::setBudget(qint64 bytes)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_budget = std::max<qint64>(0, bytes);
    evictLocked();
}

qint64 FrameCache::budget() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_budget;
}

qint64 FrameCache::usedBytes() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_used;
}

int FrameCache::count() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return int(m_lru.size());
}

QImage FrameCache::cached(const QString &key) const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    auto it = m_index.constFind(key);
    return it == m_index.constEnd() ? QImage() : (*it)->image;
}

QImage FrameCache::lookup(const QString &key)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    auto it = m_index.find(key);
    if (it == m_index.end())
        return {};
    m_lru.splice(m_lru.begin(), m_lru, *it); // most recently used
    return m_lru.front().image;
}

QImage FrameCache::get(const FrameRequest &request)
{
    Loader loader;
    unsigned generation;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        loader = m_loader;
        generation = m_generation;
    }
    return make(request, loader, generation);
}

void FrameCache::insert(const QString &key, const QImage &image)
{
    invalidate(key);
    unsigned generation;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        generation = m_generation;
    }
    store(key, image, {}, generation);
}

void FrameCache::invalidate(const QString &key)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    for (auto it = m_lru.begin(); it != m_lru.end();) {
        const bool uses = it->key == key || std::find(it->uses.begin(), it->uses.end(), key) != it->uses.end();
        if (uses) {
            m_used -= imageBytes(it->image);
            m_index.remove(it->key);
            it = m_lru.erase(it);
        } else {
            ++it;
        }
    }
}

void FrameCache::clear()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    ++m_generation;
    m_queue.clear();
    m_lru.clear();
    m_index.clear();
    m_used = 0;
}

QImage FrameCache::raw(const QString &key, const Loader &loader, unsigned generation)
{
    QImage image = lookup(key);
    if (!image.isNull() || !loader)
        return image;
    image = loader(key);
    if (!image.isNull())
        store(key, image, {}, generation);
    return image;
}

QImage FrameCache::scaled(const QString &key, double scale, const Loader &loader, unsigned generation)
{
    if (scale >= 1.0)
        return raw(key, loader, generation);
    const QString scaledKey = key + scaleSuffix(scale);
    QImage image = lookup(scaledKey);
    if (!image.isNull())
        return image;
    const QImage full = raw(key, loader, generation);
    if (full.isNull())
        return full;
    image = downscale(full, scaledSize(full.size(), scale));
    store(scaledKey, image, {key}, generation);
    return image;
}

QImage FrameCache::make(const FrameRequest &request, const Loader &loader, unsigned generation)
{
    const QString display = request.displayKey();
    QImage image = lookup(display);
    if (!image.isNull())
        return image;
    const QImage current = scaled(request.key, request.scale, loader, generation);
    if (!request.composite || current.isNull())
        return current;
    std::vector<QImage> previous, next;
    std::vector<QString> uses{request.key};
    for (const QString &k : request.previous) {
        previous.push_back(scaled(k, request.scale, loader, generation));
        uses.push_back(k);
    }
    for (const QString &k : request.next) {
        next.push_back(scaled(k, request.scale, loader, generation));
        uses.push_back(k);
    }
    image = composeOnionSkin(current, previous, next, request.onion, request.paper);
    store(display, image, std::move(uses), generation);
    return image;
}

void FrameCache::store(const QString &key, const QImage &image, std::vector<QString> uses, unsigned generation)
{
    if (image.isNull())
        return;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (generation != m_generation)
        return; // made for a cut that is no longer open
    auto it = m_index.find(key);
    if (it != m_index.end()) {
        m_used -= imageBytes((*it)->image);
        m_lru.erase(*it);
        m_index.erase(it);
    }
    m_lru.push_front({key, image, std::move(uses)});
    m_index.insert(key, m_lru.begin());
    m_used += imageBytes(image);
    evictLocked();
}

void FrameCache::evictLocked()
{
    // Keep the most recent entry even when it alone exceeds the budget.
    while (m_used > m_budget && m_lru.size() > 1) {
        m_used -= imageBytes(m_lru.back().image);
        m_index.remove(m_lru.back().key);
        m_lru.pop_back();
    }
}

void FrameCache::prefetch(std::vector<FrameRequest> requests)
{
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_queue = std::move(requests);
        // Work from the back: reverse so the first request is taken first.
        std::reverse(m_queue.begin(), m_queue.end());
    }
    m_cv.notify_all();
}

void FrameCache::waitForIdle()
{
    std::unique_lock<std::mutex> lock(m_mutex);
    m_idle.wait(lock, [this] { return m_queue.empty() && !m_busy; });
}

void FrameCache::run()
{
    while (true) {
        FrameRequest request;
        Loader loader;
        unsigned generation;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_busy = false;
            m_idle.notify_all();
            m_cv.wait(lock, [this] { return m_stop || !m_queue.empty(); });
            if (m_stop)
                return;
            request = std::move(m_queue.back());
            m_queue.pop_back();
            loader = m_loader;
            generation = m_generation;
            m_busy = true;
            // Already there: just mark it recently used.
            auto it = m_index.find(request.displayKey());
            if (it != m_index.end()) {
                m_lru.splice(m_lru.begin(), m_lru, *it);
                continue;
            }
        }
        const QImage image = make(request, loader, generation);
        if (!image.isNull())
            Q_EMIT frameReady(request.displayKey());
    }
}

} // namespace ib
