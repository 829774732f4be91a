#pragma once
// The training loop (Qt-free apart from message translation) and a
// background-thread owner for it.
//
// Thread-safety: TrainingControl's methods may be called from any thread.
// Callbacks run on the training thread; they receive values, never
// references into the trainer's state, and must not block for long.

#include "io/Cut.h"
#include "training/Augmentation.h"
#include "training/Checkpoint.h"
#include "training/TrainingSettings.h"
#include "util/Status.h"

#include <opencv2/core.hpp>
#include <torch/torch.h>

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

namespace ib {

struct TrainingProgress {
    int64_t iteration = 0;
    int64_t targetIterations = 0; // 0 = open-ended
    double loss = 0;              // this iteration's objective
    double smoothedLoss = 0;      // exponential moving average
    double iterationsPerSecond = 0;
    double etaSeconds = -1;       // -1 = unknown
    double elapsedSeconds = 0;    // this run's wall time, pauses excluded
    bool paused = false;
};

struct TrainingRequest {
    std::shared_ptr<const std::vector<cv::Mat>> drawings; // the cut, immutable
    TrainingSettings settings;
    std::filesystem::path checkpointPath;
    bool resume = false;
    // A new model (not a resumed one) starts from the weights of this model
    // file instead of a random initialisation: another cut's model with the
    // same network, e.g. the previous cut of the same character. Iterations,
    // optimizer state and the cut's motion start afresh. Empty: random.
    // On a cut too short for the refinement check's held-out triplets the
    // start model is checked on the cut's own triplets and not trained
    // (RefinementCheck).
    std::filesystem::path startFrom;
    // Without startFrom, a new line-art model of the aligned preset on a
    // cut too short for the check's held-out triplets starts from the
    // line-art model shipped with the app (ShippedModel.h) when it has this
    // run's network, and is kept as it is after the check. False: random
    // weights there too.
    bool shippedStart = true;
    int64_t targetIterations = 0; // total for the model; 0 = no limit
    double maxSeconds = 0;        // this run's wall time; 0 = no limit
    torch::Device device = torch::kCPU;
    double previewIntervalSeconds = 0; // 0 = no previews
    // On the CPU, let the run lower (and raise again, up to the count
    // configureThreads set) its intra-op threads when its steps run faster
    // so: a machine shared with other work (ThreadTuner.h).
    bool adaptiveThreads = true;
};

struct TrainingCallbacks {
    std::function<void(const TrainingProgress &)> onProgress;
    std::function<void(int64_t iteration, const std::filesystem::path &)> onCheckpoint;
    // The model's prediction for the first triplet's inputs (full drawing),
    // on a sprite's pixel grid where Generate puts it there (PixelGrid.h).
    std::function<void(int64_t iteration, const cv::Mat &)> onPreview;
    std::function<void(const std::string &)> onNote;
};

// Stop and pause requests. Safe to call from any thread, including signal
// handlers (requestStop only touches an atomic).
class TrainingControl {
public:
    void requestStop() { m_stop.store(true); m_cv.notify_all(); }
    void pause() { m_paused.store(true); }
    void resume() { m_paused.store(false); m_cv.notify_all(); }
    bool stopRequested() const { return m_stop.load(); }
    bool paused() const { return m_paused.load(); }
    // Blocks while paused; returns false if a stop was requested.
    bool waitWhilePaused();

private:
    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_paused{false};
    std::mutex m_mutex;
    std::condition_variable m_cv;
};

// Runs training to completion, the target, the time limit or a stop request,
// checkpointing on the way and at the end. Returns Ok when it stopped
// because of a limit or a request, an error status otherwise.
Status runTraining(const TrainingRequest &request, TrainingControl &control, const TrainingCallbacks &callbacks);

// The refinement check (CheckpointInfo::refinementAccepted): on triplets
// of the cut held out of training, whole drawings without augmentation,
// the 1/2 frame generation makes with the correction against the one it
// makes without it (the motion alone, along arcs where the model's motion
// has them), scored as inbetweens are judged: chamfer distance at the line
// threshold for line art (averaged), squared error for cels (its geometric
// mean, which ranks as the mean PSNR over inbetweens). Held out, because on the
// triplets it trains on a correction always looks better than it is: a
// squared error falls there while real inbetweens get worse (measured on
// colour cuts, docs/quality.md). A cut too short to spare triplets (fewer
// than kMinTripletsForHeldOutCheck motion triplets) cannot show that a
// correction learned from it generalises, and gets the motion alone; but
// a model started from another (TrainingRequest::startFrom) has learned
// none of it, so there the start model is checked on the cut's own motion
// triplets (refinementCases) and kept as it is, without training (docs/quality.md,
// "A start model on a short cut"). An erase-only correction is never used
// where calibration holds the drawings: erasing from a held drawing only
// breaks its lines where the next one differs.
struct RefinementCheck {
    bool accepted = false;          // checked on held-out triplets and network < base
    int triplets = 0;               // held-out triplets checked on
    double network = -1, base = -1; // mean scores, lower is better; −1: not checked
};

// One held-out triplet as the check sees it, moved once before training
// (NetworkInterpolator::networkInputs and halfwayWithoutCorrection).
struct RefinementCase {
    AlignedPair inputs;        // what the network is run on
    cv::Mat withoutCorrection; // the 1/2 frame without the correction
    cv::Mat target;            // the drawing really between
};

// Up to four of `heldOut` (the cut's own triplets, paperTriplets, in
// drawing indices), spread over them, moved as generation moves them: a
// triplet with two more drawings on each side moves along the arcs through
// them (the inbetween's neighbours at the triplet's spacing).
std::vector<RefinementCase> refinementCases(const std::vector<cv::Mat> &drawings, const std::vector<Triplet> &heldOut,
                                            const TrainingSettings &settings);
RefinementCheck checkRefinement(InbetweenNet &net, const std::vector<RefinementCase> &cases, const TrainingSettings &settings,
                                torch::Device device);

// The weights of a run that scored best on the refinement check so far,
// kept in memory by the training thread that owns the network (not
// thread-safe). At a constant learning rate the weights wander from step
// to step, and so do the inbetweens they make: on synfig_eye_blink_ink
// the check went 63.7, 65.4, 65.8, 63.4, 67.7, 68.2, 62.0, 65.1 over
// the last three and a half of five minutes and the real inbetweens with
// it, CD 14.8-16.6, the three best checks the three best inbetweens
// (docs/quality.md, "The best weights of the run"). The check's triplets
// are held out of training, so a run of an erase-only correction keeps
// the weights they rank best, not the last ones (runTraining).
class BestCheckedWeights {
public:
    // Keeps a copy of `net`'s parameters and buffers when `score` (a
    // RefinementCheck::network: lower is better, negative when nothing was
    // checked) is below every score offered before. Returns whether it did.
    bool offer(double score, int64_t iteration, InbetweenNet &net);
    bool empty() const { return m_weights.empty(); }
    double score() const { return m_score; }
    int64_t iteration() const { return m_iteration; }
    // Exchanges the kept weights with `net`'s (a network of the same
    // shape): twice, and both are as before.
    void swapWith(InbetweenNet &net);

private:
    double m_score = std::numeric_limits<double>::infinity();
    int64_t m_iteration = -1;
    std::vector<torch::Tensor> m_weights; // parameters, then buffers
};

// Training seconds between two checks that look for the best weights:
// kBestWeightsCheckSeconds, or twenty times what the last check took
// where that is longer (large drawings), so that looking costs at most
// 5 % of the training time. Looks are taken often because good weights
// are brief: on synfig_eye_blink_ink the run's best-checked weights gave
// CD 12.88 when looked for every 3 s, 13.25 and 13.32 every 10 s, and
// 13.66-15.30 in six runs every 30 s (docs/quality.md, "The best weights
// of the run").
constexpr double kBestWeightsCheckSeconds = 3.0;
double secondsBetweenBestWeightsChecks(double lastCheckSeconds);

// Which of a cut's triplets (paperTriplets) the refinement check holds out
// of training: every fourth motion triplet, starting with the third, when
// there are at least kMinTripletsForHeldOutCheck; with each, the identity
// triplet of its middle drawing, so that the drawing the check compares
// with is never a training target. The split depends only on the number
// of drawings, so a resumed run trains on the same triplets.
// Seven motion triplets (nine drawings) are the fewest that leave two
// held out: a single held-out triplet accepted a colour correction that
// then lost 0.07 dB on the real inbetweens (docs/quality.md), and a cut
// that can spare only one trains on all of its triplets instead.
constexpr int kMinTripletsForHeldOutCheck = 7;
struct TripletSplit {
    std::vector<Triplet> training;
    std::vector<Triplet> heldOut;
};
TripletSplit splitForRefinementCheck(const std::vector<Triplet> &triplets);

// Owns a training thread. Destroying it requests a stop and joins.
class Trainer {
public:
    using FinishedCallback = std::function<void(const Status &)>;
    Trainer() = default;
    ~Trainer();
    Trainer(const Trainer &) = delete;
    Trainer &operator=(const Trainer &) = delete;

    // Starts a run; fails if one is already running.
    bool start(TrainingRequest request, TrainingCallbacks callbacks, FinishedCallback onFinished);
    void pause();
    void resume();
    void requestStop();
    void wait();
    bool running() const { return m_running.load(); }

private:
    std::thread m_thread;
    std::shared_ptr<TrainingControl> m_control;
    std::atomic<bool> m_running{false};
};

} // namespace ib
