#pragma once
// Decoded frames ready to paint: a memory-bounded LRU of QImages plus a
// worker thread that decodes (and composites under the onion skin) the
// frames around the playhead before they are needed, so stepping shows a
// cached frame without decoding.
//
// Thread-safety: the public methods are for the GUI thread. The loader runs
// on the worker thread (and on the GUI thread for get() on a miss): it must
// be a function of values (it captures copies, never widgets). The LRU is
// guarded by a mutex; frameReady is emitted from the worker thread and
// arrives queued in the GUI thread.

#include "OnionSkin.h"

#include <QHash>
#include <QImage>
#include <QObject>
#include <QString>

#include <condition_variable>
#include <functional>
#include <list>
#include <mutex>
#include <thread>
#include <vector>

namespace ib {

// The size of an image shown at `scale` (< 1), as FrameCache makes it.
QSize scaledSize(QSize full, double scale);
// Area-averaged downscale to `size` (Format_RGB32 or ARGB32).
QImage downscale(const QImage &image, QSize size);

// What the viewer shows for one frame: an image, or that image composited
// over its neighbours under the onion skin.
struct FrameRequest {
    QString key;                  // the current image
    std::vector<QString> previous; // nearest first
    std::vector<QString> next;     // nearest first
    OnionSkinOptions onion;
    QColor paper = Qt::white;
    bool composite = false;       // false: the image itself
    // Below 1: the image is made at this scale (area-averaged), the size the
    // viewer shows it at, so painting it is a copy and compositing is cheap.
    double scale = 1.0;

    // The cache key of the displayed image.
    QString displayKey() const;
};

class FrameCache : public QObject {
    Q_OBJECT
public:
    using Loader = std::function<QImage(const QString &key)>;

    explicit FrameCache(qint64 budgetBytes = 512ll << 20, QObject *parent = nullptr);
    ~FrameCache() override;

    // A new source of frames (a new cut): empties the cache.
    void setLoader(Loader loader);
    void setBudget(qint64 bytes);
    qint64 budget() const;
    qint64 usedBytes() const;
    int count() const;

    // The image if cached, else a null image (never decodes).
    QImage cached(const QString &key) const;
    // The displayed image of a request, decoding and compositing on the
    // calling thread on a miss.
    QImage get(const FrameRequest &request);
    // Puts an image in (a generated frame as it arrives) or drops one, and
    // every composite that used it.
    void insert(const QString &key, const QImage &image);
    void invalidate(const QString &key);
    void clear();

    // Replaces the worker's queue: decode these, first things first.
    void prefetch(std::vector<FrameRequest> requests);
    // Blocks until the queue is empty (tests and benchmarks).
    void waitForIdle();

Q_SIGNALS:
    void frameReady(const QString &displayKey);

private:
    struct Entry {
        QString key;
        QImage image;
        std::vector<QString> uses; // raw keys a composite was made from
    };
    QImage lookup(const QString &key); // locks; touches the LRU
    QImage raw(const QString &key, const Loader &loader, unsigned generation);
    QImage scaled(const QString &key, double scale, const Loader &loader, unsigned generation);
    QImage make(const FrameRequest &request, const Loader &loader, unsigned generation);
    void store(const QString &key, const QImage &image, std::vector<QString> uses, unsigned generation);
    void evictLocked();
    void run();

    mutable std::mutex m_mutex;
    std::condition_variable m_cv;
    std::list<Entry> m_lru; // most recent first
    QHash<QString, std::list<Entry>::iterator> m_index;
    qint64 m_budget;
    qint64 m_used = 0;
    Loader m_loader;
    unsigned m_generation = 0; // bumped by setLoader: late results are dropped
    std::vector<FrameRequest> m_queue;
    bool m_busy = false;
    bool m_stop = false;
    std::condition_variable m_idle;
    std::thread m_thread;
};

} // namespace ib
