#pragma once
// Runs core's generateSequence (×2 / ×4 inbetweens with a trained model) on
// a thread of its own and reports each frame as it is made, as signals
// carrying values (queued into the GUI thread).
//
// Thread-safety: create and call it on the GUI thread; signals come from
// the generation thread. cancel() sets an atomic flag through a direct call
// (a queued cancel would arrive after the work is done); the run ends after
// the frame in progress. Destroying the worker cancels and joins.

#include "generation/SheetGeneration.h"

#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QString>

#include <memory>
#include <thread>
#include <vector>

namespace ib {

struct Cut;
class CancelToken;

// Inbetweens the timing needs beyond the ×factor sequence (see CutSession).
struct GenerationExtra {
    SheetInbetween need;
    std::vector<QString> keys;  // cache key per quarter
    std::vector<QString> files; // where each is saved
};

struct GenerationJob {
    std::shared_ptr<const Cut> cut;
    QString checkpointPath;       // empty: from motion alone (MotionInterpolator), no model
    QString device = QStringLiteral("auto");
    int factor = 4;
    QString outputFolder;
    int tileSize = 1024;
    // Whether to write the whole ×factor sequence first. A sheet with ○
    // marks needs only the inbetweens its marks ask for (all in extras).
    bool wholeSequence = true;
    std::vector<GenerationExtra> extras;
};

struct GenerationOutcome {
    enum class Kind { Finished, Cancelled, Failed };
    Kind kind = Kind::Finished;
    QString message;
    int factor = 0;
    QString outputFolder;
    int framesDone = 0;       // frames of the ×factor sequence written
    int inbetweensDone = 0;   // inbetweens made for the timing beyond it (extras)
    QString method;   // how the frames were made, when not by the cut's model ("from motion alone…")
};

class GenerationWorker : public QObject {
    Q_OBJECT
public:
    explicit GenerationWorker(QObject *parent = nullptr);
    ~GenerationWorker() override;

    bool start(const GenerationJob &job);
    bool running() const { return m_active; }
    void cancel();
    void wait();

Q_SIGNALS:
    void progress(int framesDone, int framesTotal);
    // A frame of the result (index in playback order of the plan).
    void frameReady(int index, const QImage &image);
    // An extra inbetween, by cache key.
    void extraReady(const QString &key, const QImage &image);
    void finished(const ib::GenerationOutcome &outcome);

private:
    std::thread m_thread;
    std::shared_ptr<CancelToken> m_cancel;
    bool m_active = false;
};

} // namespace ib

Q_DECLARE_METATYPE(ib::GenerationOutcome)
