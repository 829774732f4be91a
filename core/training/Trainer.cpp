#include "training/Trainer.h"
#include "training/ThreadTuner.h"
#include "net/CpuMemory.h"
#include "net/TensorImage.h"
#include "training/Augmentation.h"
#include "evaluation/Metrics.h"
#include "generation/MotionAlignment.h"
#include "generation/NetworkInterpolator.h"
#include "generation/PixelGrid.h"
#include "training/Loss.h"
#include "training/Precision.h"
#include "training/ShippedModel.h"
#include "util/Text.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

namespace ib {

namespace {
struct TrainerText {
    Q_DECLARE_TR_FUNCTIONS(Trainer)
};

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Batch {
    torch::Tensor first, target, second;
    std::string rngStateAfter; // sampler state once this batch was drawn
};

// Prepares batches ahead of the training step on its own thread, so data
// preparation overlaps the (multi-threaded) convolutions.
class BatchPrefetcher {
public:
    BatchPrefetcher(TripletSampler sampler, int batchSize, size_t depth)
        : m_sampler(std::move(sampler)), m_batchSize(batchSize), m_depth(depth), m_openCvThreads(cv::getNumThreads())
    {
        m_thread = std::thread([this] { produce(); });
    }
    ~BatchPrefetcher()
    {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_stop = true;
        }
        m_cv.notify_all();
        m_thread.join();
        // produce() set OpenCV's thread count, which is process-wide: give
        // the rest of the process (the studio's generation after training)
        // the count it had.
        cv::setNumThreads(m_openCvThreads);
    }
    Batch pop()
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_cv.wait(lock, [this] { return !m_queue.empty(); });
        Batch b = std::move(m_queue.front());
        m_queue.pop_front();
        m_cv.notify_all();
        return b;
    }

private:
    void produce()
    {
        // One thread for OpenCV while training runs: the training step owns
        // the cores. (Process-wide; the destructor restores it.)
        cv::setNumThreads(1);
        while (true) {
            {
                std::unique_lock<std::mutex> lock(m_mutex);
                m_cv.wait(lock, [this] { return m_stop || m_queue.size() < m_depth; });
                if (m_stop)
                    return;
            }
            std::vector<cv::Mat> first, target, second;
            for (int i = 0; i < m_batchSize; ++i) {
                TrainingSample s = m_sampler.next();
                first.push_back(std::move(s.first));
                target.push_back(std::move(s.target));
                second.push_back(std::move(s.second));
            }
            Batch b{toBatch(first), toBatch(target), toBatch(second), m_sampler.rngState()};
            {
                std::lock_guard<std::mutex> lock(m_mutex);
                m_queue.push_back(std::move(b));
            }
            m_cv.notify_all();
        }
    }

    TripletSampler m_sampler;
    int m_batchSize;
    size_t m_depth;
    std::mutex m_mutex;
    std::condition_variable m_cv;
    std::deque<Batch> m_queue;
    bool m_stop = false;
    int m_openCvThreads;
    std::thread m_thread;
};

int roundUp16(int v) { return (v + 15) / 16 * 16; }

// The images the sampler draws from and its triplets (of `triplets`, the
// cut's own). With aligned inputs each motion triplet's two outer drawings
// are replaced by their halfway warps toward each other (computed once
// here, appended after the drawings).
std::pair<std::shared_ptr<const std::vector<cv::Mat>>, std::vector<Triplet>>
trainingImages(const std::shared_ptr<const std::vector<cv::Mat>> &drawings, std::vector<Triplet> triplets,
               const TrainingSettings &settings)
{
    if (!settings.alignInputs)
        return {drawings, triplets};
    auto images = std::make_shared<std::vector<cv::Mat>>(*drawings);
    MotionAligner aligner(settings.mode, settings.motion);
    for (Triplet &t : triplets) {
        if (t.first == t.last)
            continue; // identity triplets are already aligned
        const AlignedPair pair = aligner.alignTowardMiddle((*drawings)[size_t(t.first)], (*drawings)[size_t(t.last)]);
        t.first = int(images->size());
        images->push_back(pair.first);
        t.last = int(images->size());
        images->push_back(pair.second);
    }
    return {images, triplets};
}

QString describeNetwork(const NetworkConfig &n)
{
    QString text = TrainerText::tr("width %1").arg(n.shape.width, 0, 'g', 3);
    if (n.shape.lowStreamWidth != 1.0)
        text += TrainerText::tr(", low-resolution stream ×%1").arg(n.shape.lowStreamWidth, 0, 'g', 3);
    text += TrainerText::tr(", output %1").arg(QString::fromLatin1(activationName(n.output)));
    if (n.residual && n.residualFromFirst)
        text += n.eraseOnly ? TrainerText::tr(", erasing misplaced lines of the first drawing") : TrainerText::tr(", correcting the first drawing");
    else if (n.residual)
        text += TrainerText::tr(", correcting the mean");
    return text;
}

// Loads the weights of the model file `path` into `net`, whose network the
// new run's settings describe. The two networks must be the same: same
// shape (every weight's size) and the same reading of the output (residual
// or not, activation), or the weights would mean something else.
Status copyWeightsFrom(const std::filesystem::path &path, const NetworkConfig &config, InbetweenNet &net)
{
    auto source = Checkpoint::read(path);
    if (!source.ok())
        return source.status();
    const NetworkConfig &from = source->info().settings.network;
    if (from.shape.width != config.shape.width || from.shape.lowStreamWidth != config.shape.lowStreamWidth ||
        from.output != config.output || from.residual != config.residual || from.residualFromFirst != config.residualFromFirst)
        return Status::badInput(toStd(TrainerText::tr("%1 holds a different network (%2) from the one this training uses (%3); "
                                                      "start from a model trained with the same preset and drawing mode")
                                          .arg(displayPath(path), describeNetwork(from), describeNetwork(config))));
    auto restored = source->restoreModel(torch::kCPU);
    if (!restored.ok())
        return restored.status();
    torch::NoGradGuard noGrad;
    const auto weights = (*restored)->named_parameters();
    for (auto &p : net->named_parameters())
        p.value().copy_(weights[p.key()]);
    return Status::success();
}
} // namespace

TripletSplit splitForRefinementCheck(const std::vector<Triplet> &triplets)
{
    int motionCount = 0;
    for (const Triplet &t : triplets)
        motionCount += t.first != t.last;
    TripletSplit split;
    if (motionCount < kMinTripletsForHeldOutCheck) {
        split.training = triplets;
        return split;
    }
    std::vector<int> heldOutMiddles;
    int motionIndex = 0;
    for (const Triplet &t : triplets) {
        if (t.first == t.last)
            continue;
        if (motionIndex++ % 4 == 2) {
            split.heldOut.push_back(t);
            heldOutMiddles.push_back(t.middle);
        }
    }
    for (const Triplet &t : triplets) {
        const bool heldOutMiddle = std::find(heldOutMiddles.begin(), heldOutMiddles.end(), t.middle) != heldOutMiddles.end();
        // Identity triplets of a held-out middle go too: they would teach it.
        if (!heldOutMiddle)
            split.training.push_back(t);
    }
    return split;
}

std::vector<RefinementCase> refinementCases(const std::vector<cv::Mat> &drawings, const std::vector<Triplet> &heldOut,
                                            const TrainingSettings &settings)
{
    constexpr size_t kMaxChecked = 4;
    std::vector<RefinementCase> cases;
    if (heldOut.empty())
        return cases;
    MotionAligner aligner(settings.mode, settings.motion);
    const size_t n = std::min(kMaxChecked, heldOut.size());
    for (size_t i = 0; i < n; ++i) {
        const Triplet &t = heldOut[i * heldOut.size() / n];
        const cv::Mat &first = drawings[size_t(t.first)], &second = drawings[size_t(t.last)];
        DrawingsAround around;
        if (t.first >= 2 && size_t(t.last) + 2 < drawings.size())
            around = {drawings[size_t(t.first) - 2], drawings[size_t(t.last) + 2]};
        RefinementCase c;
        c.inputs = NetworkInterpolator::networkInputs(aligner, settings.network, first, second, around);
        c.withoutCorrection = NetworkInterpolator::halfwayWithoutCorrection(aligner, settings.network, first, second, around);
        c.target = drawings[size_t(t.middle)];
        cases.push_back(std::move(c));
    }
    return cases;
}

namespace {
// A correction is used where it scores better than the motion alone, and
// never as erasures from held drawings (RefinementCheck, Trainer.h).
bool correctionAccepted(double network, double base, const TrainingSettings &settings)
{
    return network < base && !settings.erasesFromHeldDrawings();
}
} // namespace

RefinementCheck checkRefinement(InbetweenNet &net, const std::vector<RefinementCase> &cases, const TrainingSettings &settings,
                                torch::Device device)
{
    RefinementCheck check;
    if (cases.empty())
        return check;
    InferenceOptions options;
    options.mode = settings.mode; // the cases are moved already
    NetworkInterpolator model(net, device, settings.precision, TilingSettings{}, options);
    // Line art: the chamfer distance, averaged. Cels: the squared error's
    // geometric mean, which ranks as the mean PSNR over the inbetweens does
    // (colour is judged by it): an arithmetic mean is the triplets with the
    // most motion, and a correction that adds faint noise where the
    // drawings barely move passed it and lost 15-20 dB on those frames
    // (synfig_eye_open, docs/quality.md "The check on cels, triplet by triplet").
    const bool lineArt = settings.mode == DrawingMode::Scan;
    // Cels are summed as −PSNR (evaluation's, capped where it stops
    // counting) and turned back into a squared error at the end.
    auto score = [&](const cv::Mat &predicted, const cv::Mat &target) {
        if (lineArt)
            return chamferTerms(predicted, target, kLineThreshold).chamfer() * kChamferScale;
        return -psnr(predicted, target);
    };
    check.network = check.base = 0;
    for (const RefinementCase &c : cases) {
        cv::Mat predicted = model.interpolate(c.inputs.first, c.inputs.second);
        cv::min(cv::max(predicted, 0.0), 1.0, predicted);
        check.network += score(predicted, c.target);
        check.base += score(c.withoutCorrection, c.target);
    }
    check.triplets = int(cases.size());
    check.network /= double(cases.size());
    check.base /= double(cases.size());
    if (!lineArt) {
        check.network = std::pow(10.0, check.network / 10.0);
        check.base = std::pow(10.0, check.base / 10.0);
    }
    check.accepted = correctionAccepted(check.network, check.base, settings);
    net->train();
    return check;
}

namespace {
// A network's parameters, then its buffers: what BestCheckedWeights keeps.
std::vector<torch::Tensor> weightTensors(InbetweenNet &net)
{
    std::vector<torch::Tensor> tensors = net->parameters();
    for (const torch::Tensor &b : net->buffers())
        tensors.push_back(b);
    return tensors;
}
} // namespace

bool BestCheckedWeights::offer(double score, int64_t iteration, InbetweenNet &net)
{
    if (score < 0 || score >= m_score)
        return false;
    torch::NoGradGuard noGrad;
    m_weights.clear();
    for (const torch::Tensor &t : weightTensors(net))
        m_weights.push_back(t.detach().clone());
    m_score = score;
    m_iteration = iteration;
    return true;
}

void BestCheckedWeights::swapWith(InbetweenNet &net)
{
    torch::NoGradGuard noGrad;
    const std::vector<torch::Tensor> tensors = weightTensors(net);
    for (size_t i = 0; i < tensors.size(); ++i) {
        torch::Tensor current = tensors[i].detach().clone();
        tensors[i].copy_(m_weights.at(i));
        m_weights[i] = current;
    }
}

double secondsBetweenBestWeightsChecks(double lastCheckSeconds)
{
    return std::max(kBestWeightsCheckSeconds, 20.0 * lastCheckSeconds);
}

bool TrainingControl::waitWhilePaused()
{
    std::unique_lock<std::mutex> lock(m_mutex);
    m_cv.wait(lock, [this] { return !m_paused.load() || m_stop.load(); });
    return !m_stop.load();
}

Status runTraining(const TrainingRequest &request, TrainingControl &control, const TrainingCallbacks &callbacks)
{
    const CpuMemoryJobScope memoryScope;
    if (!request.drawings || request.drawings->size() < 3)
        return Status::badInput(toStd(TrainerText::tr("Training needs at least 3 drawings")));
    const cv::Size imageSize = request.drawings->front().size();
    auto note = [&](const QString &text) {
        if (callbacks.onNote)
            callbacks.onNote(text.toStdString());
    };

    try {
        TrainingSettings settings = request.settings;
        CheckpointInfo info;
        std::optional<Checkpoint> resumeFrom;
        std::error_code ec;
        if (request.resume && std::filesystem::exists(request.checkpointPath, ec)) {
            auto checkpoint = Checkpoint::read(request.checkpointPath);
            if (!checkpoint.ok()) {
                // Fall back to the last complete checkpoint rather than losing the run.
                const auto prev = previousCheckpointPath(request.checkpointPath);
                auto previous = Checkpoint::read(prev);
                if (!previous.ok())
                    return checkpoint.status();
                note(TrainerText::tr("%1; resuming from the previous checkpoint %2")
                         .arg(QString::fromStdString(checkpoint.status().message), displayPath(prev)));
                checkpoint = std::move(previous);
            }
            resumeFrom = std::move(*checkpoint);
            info = resumeFrom->info();
            if (info.imageWidth != imageSize.width || info.imageHeight != imageSize.height)
                return Status::badInput(toStd(TrainerText::tr("%1 was trained on %2×%3 drawings but this cut is %4×%5")
                                                  .arg(displayPath(request.checkpointPath))
                                                  .arg(info.imageWidth).arg(info.imageHeight)
                                                  .arg(imageSize.width).arg(imageSize.height)));
            settings = info.settings; // a resumed run keeps its own settings
        } else if (settings.alignInputs && settings.network.residual) {
            // Line art is moved forward (MotionAlignment.h): correct the first
            // moved drawing rather than the doubled mean of both.
            settings.network.residualFromFirst = settings.mode == DrawingMode::Scan;
            // ... and let that correction only erase (NetworkConfig::eraseOnly),
            // at half the preset's learning rate: its best-checked weights come
            // in the first minutes and at the full rate move past them fast
            // (docs/quality.md, "Half the learning rate").
            settings.network.eraseOnly = settings.mode == DrawingMode::Scan;
            if (settings.network.eraseOnly)
                settings.learningRate *= 0.5;
        }
        if (!resumeFrom && settings.alignInputs) {
            settings.motion = calibrateMotion(*request.drawings, settings.mode);
            note(TrainerText::tr("Motion for this cut: %1 (picked on its own drawings)")
                     .arg(QString::fromStdString(describeMotion(settings.motion, settings.mode))));
        }
        info.settings = settings;
        info.imageWidth = imageSize.width;
        info.imageHeight = imageSize.height;

        const std::vector<Triplet> cutTriplets = paperTriplets(int(request.drawings->size()));
        const bool checksRefinement = settings.alignInputs && settings.network.residual;
        const TripletSplit split = checksRefinement ? splitForRefinementCheck(cutTriplets) : TripletSplit{cutTriplets, {}};

        torch::manual_seed(settings.seed);
        InbetweenNet net(settings.network);
        std::filesystem::path startedFrom;
        if (resumeFrom) {
            auto restored = resumeFrom->restoreModel(request.device);
            if (!restored.ok())
                return restored.status();
            net = *restored;
        } else if (!request.startFrom.empty()) {
            Status started = copyWeightsFrom(request.startFrom, settings.network, net);
            if (!started.ok())
                return started;
            startedFrom = request.startFrom;
            note(TrainerText::tr("Starting from the weights of %1").arg(displayPath(request.startFrom)));
        } else if (request.shippedStart && checksRefinement && split.heldOut.empty() && settings.network.eraseOnly) {
            // A network of another shape (a narrower one, say) has no
            // shipped start and begins from random weights as it would.
            const std::filesystem::path shipped = shippedLineArtModel();
            if (!shipped.empty() && copyWeightsFrom(shipped, settings.network, net).ok()) {
                startedFrom = shipped;
                note(TrainerText::tr("Starting from the line-art model shipped with the app (%1), trained beforehand on "
                                     "synthetic drawings")
                         .arg(QString::fromStdString(shipped.string())));
            }
        }
        net->to(request.device);
        net->train();
        torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(settings.learningRate).eps(1e-8));
        if (resumeFrom) {
            Status s = resumeFrom->restoreOptimizer(optimizer);
            if (!s.ok())
                return s;
        }

        AugmentationSettings aug;
        aug.translationRange = settings.translationRange;
        aug.rotationDegrees = settings.rotationDegrees;
        aug.rotationProbability = settings.rotationProbability;
        aug.crop = cv::Size(std::min(roundUp16(settings.cropWidth), roundUp16(imageSize.width)),
                            std::min(roundUp16(settings.cropHeight), roundUp16(imageSize.height)));
        // A start model has learned none of a short cut: checked on the
        // cut's own motion triplets, it is kept as it is, since training on
        // them would leave none unseen to check on. A resumed model that was checked so
        // (triplets checked, none held out) stays untrained too.
        const bool keepsStartModel = checksRefinement && split.heldOut.empty()
                                     && (resumeFrom ? info.refinementTriplets > 0 : !startedFrom.empty());
        // Kept untrained, the cut's motion triplets are only checked
        // (refinementCases moves their pairs); the sampler, which is never
        // drawn from, gets the identity triplets, which need no moving, so
        // the pairs are not moved a second time for nothing.
        std::vector<Triplet> checkedTriplets = split.heldOut, trainedTriplets;
        for (const Triplet &t : split.training)
            (keepsStartModel && t.first != t.last ? checkedTriplets : trainedTriplets).push_back(t);
        const auto prepared = trainingImages(request.drawings, trainedTriplets, settings);
        const std::shared_ptr<const std::vector<cv::Mat>> images = prepared.first;
        const std::vector<Triplet> &triplets = prepared.second;
        const std::vector<RefinementCase> checkCases = refinementCases(*request.drawings, checkedTriplets, settings);
        if (keepsStartModel && !resumeFrom)
            note(TrainerText::tr("This cut has too few drawings to check a correction learned from them; the start model, "
                                 "which learned none of them, is checked on them and kept as it is, without training"));
        else if (checksRefinement && split.heldOut.empty() && !resumeFrom)
            note(TrainerText::tr("This cut has too few drawings to check the network's correction on drawings it did not learn; "
                                 "inbetweens come from the drawings moved along the motion"));
        TripletSampler sampler(images, triplets, aug, settings.seed);
        if (resumeFrom && !info.rngState.empty() && !sampler.setRngState(info.rngState))
            note(TrainerText::tr("The stored random state could not be restored; augmentation starts a new sequence"));
        BatchPrefetcher prefetcher(std::move(sampler), settings.batchSize, 3);

        // The tuner may change this thread's intra-op count; later threads
        // of the process start from the configured one again.
        const int configuredThreads = torch::get_num_threads();
        struct RestoreThreads {
            int threads;
            ~RestoreThreads() { torch::set_num_threads(threads); }
        } restoreThreads{configuredThreads};
        ThreadTunerOptions tunerOptions;
        tunerOptions.maxThreads = request.adaptiveThreads && request.device.is_cpu() ? configuredThreads : 1;
        ThreadTuner tuner(tunerOptions);

        const Clock::time_point start = Clock::now();
        double pausedSeconds = 0;
        auto elapsed = [&] { return secondsSince(start) - pausedSeconds; };
        double lastCheckpoint = 0, lastProgress = -1, lastPreview = 0;
        int64_t savedIteration = info.iteration;
        double smoothed = -1, rate = 0;
        int64_t rateIterations = 0;
        double rateStart = 0;
        double historySum = 0;
        int historyCount = 0;
        const double trainedBefore = info.trainedSeconds;

        auto makeProgress = [&](double loss) {
            TrainingProgress p;
            p.iteration = info.iteration;
            p.targetIterations = request.targetIterations;
            p.loss = loss;
            p.smoothedLoss = smoothed;
            p.iterationsPerSecond = rate;
            p.elapsedSeconds = elapsed();
            p.paused = control.paused();
            double eta = -1;
            if (rate > 0 && request.targetIterations > 0)
                eta = double(request.targetIterations - info.iteration) / rate;
            if (request.maxSeconds > 0) {
                const double left = std::max(0.0, request.maxSeconds - p.elapsedSeconds);
                eta = eta < 0 ? left : std::min(eta, left);
            }
            p.etaSeconds = eta;
            return p;
        };
        // Where the check has held-out triplets, an erase-only correction
        // keeps the weights they rank best (BestCheckedWeights): looked for
        // every kBestWeightsCheckSeconds or so and at every checkpoint, and
        // those are the weights a checkpoint holds, with the optimizer's
        // state of the last step. A resumed run goes on from them. A cel
        // correction keeps its last weights: there the check moved by 2 %
        // from one look to the next while the real inbetweens gained
        // steadily, and the best-checked weights of a five-minute run lost
        // 0.08 dB against the last (frozenbubble_penguin_shoot,
        // docs/quality.md "The best weights of the run").
        const bool keepsBestWeights = checksRefinement && settings.network.eraseOnly && !split.heldOut.empty()
                                      && !checkCases.empty();
        // The weights training starts from (a start model's, a resumed
        // run's best, or random ones) are the first candidate.
        BestCheckedWeights best;
        if (keepsBestWeights)
            best.offer(checkRefinement(net, checkCases, settings, request.device).network, info.iteration, net);
        double lastBestCheck = 0, bestCheckDelay = kBestWeightsCheckSeconds;
        double lastWeightsScore = -1; // the last weights' own check, for the closing note
        auto checkpoint = [&]() -> Status {
            if (request.checkpointPath.empty())
                return Status::success();
            info.trainedSeconds = trainedBefore + elapsed();
            bool savesEarlierWeights = false;
            if (checksRefinement) {
                RefinementCheck check = checkRefinement(net, checkCases, settings, request.device);
                lastWeightsScore = check.network;
                if (keepsBestWeights && !best.offer(check.network, info.iteration, net) && !best.empty()) {
                    check.network = best.score();
                    check.accepted = correctionAccepted(check.network, check.base, settings);
                    savesEarlierWeights = true;
                }
                info.refinementAccepted = check.accepted;
                info.refinementTriplets = check.triplets;
                info.refinementScore = check.network;
                info.baseScore = check.base;
            }
            if (savesEarlierWeights)
                best.swapWith(net);
            Status s = saveCheckpoint(request.checkpointPath, net, &optimizer, info);
            if (savesEarlierWeights)
                best.swapWith(net);
            if (s.ok()) {
                savedIteration = info.iteration;
                lastCheckpoint = elapsed();
                if (callbacks.onCheckpoint)
                    callbacks.onCheckpoint(info.iteration, request.checkpointPath);
            }
            return s;
        };
        // The preview shows what Generate would make of the pair: a sprite's
        // inbetween on its own pixel grid, as PixelGrid.h puts it there, and
        // of an erase-only correction only its erasures.
        const int previewBlock = settings.alignInputs && settings.mode == DrawingMode::Cel ? pixelBlockSize(*request.drawings) : 1;
        auto preview = [&]() {
            torch::NoGradGuard noGrad;
            net->eval();
            const Triplet t = triplets.front();
            const cv::Mat a = padToMultiple((*images)[size_t(t.first)]);
            const cv::Mat b = padToMultiple((*images)[size_t(t.last)]);
            PrecisionScope precisionScope(settings.precision, request.device);
            const NetOutput out = net->forward(toTensor(a).to(request.device), toTensor(b).to(request.device));
            net->train();
            cv::Mat predicted = cropTo(toMat(out.high.to(torch::kFloat32)), imageSize);
            if (settings.network.eraseOnly)
                predicted = keepErasures(cropTo(a, imageSize), cropTo(b, imageSize), predicted);
            callbacks.onPreview(info.iteration, previewBlock > 1 ? averageOverBlocks(predicted, previewBlock) : predicted);
        };

        while (!keepsStartModel && !control.stopRequested()) {
            if (request.targetIterations > 0 && info.iteration >= request.targetIterations)
                break;
            if (request.maxSeconds > 0 && elapsed() >= request.maxSeconds)
                break;
            if (control.paused()) {
                if (callbacks.onProgress)
                    callbacks.onProgress(makeProgress(smoothed));
                const Clock::time_point pauseStart = Clock::now();
                if (!control.waitWhilePaused()) {
                    pausedSeconds += secondsSince(pauseStart);
                    break;
                }
                pausedSeconds += secondsSince(pauseStart);
                rateIterations = 0;
                rateStart = elapsed();
            }

            Batch batch = prefetcher.pop();
            const Clock::time_point stepStart = Clock::now(); // compute only, not the wait for data
            const torch::Tensor first = batch.first.to(request.device);
            const torch::Tensor second = batch.second.to(request.device);
            const torch::Tensor target = batch.target.to(request.device);
            torch::Tensor loss;
            {
                PrecisionScope precisionScope(settings.precision, request.device);
                loss = trainingLoss(settings.network, settings.mode, net->forward(first, second), target, first);
            }
            optimizer.zero_grad();
            loss.backward();
            optimizer.step();
            ++info.iteration;
            info.rngState = batch.rngStateAfter;

            const double lossValue = loss.item<double>();
            const int threadsBefore = tuner.threads();
            if (tuner.onStep(secondsSince(stepStart), elapsed()) != threadsBefore)
                torch::set_num_threads(tuner.threads());
            if (!std::isfinite(lossValue))
                return Status::failure(toStd(TrainerText::tr("Training diverged at iteration %1 (the loss is not a number); "
                                                             "try a lower learning rate").arg(info.iteration)));
            smoothed = smoothed < 0 ? lossValue : 0.95 * smoothed + 0.05 * lossValue;
            historySum += lossValue;
            if (++historyCount == 10) {
                info.lossHistory.push_back(float(historySum / historyCount));
                historySum = 0;
                historyCount = 0;
            }
            ++rateIterations;
            const double now = elapsed();
            if (now - rateStart > 0.2)
                rate = rateIterations / (now - rateStart);
            if (now - rateStart > 20) { // a window, so the rate follows changes in load
                rateStart = now;
                rateIterations = 0;
            }
            if (callbacks.onProgress && (now - lastProgress >= 0.25)) {
                lastProgress = now;
                callbacks.onProgress(makeProgress(lossValue));
            }
            if (callbacks.onPreview && request.previewIntervalSeconds > 0 && now - lastPreview >= request.previewIntervalSeconds) {
                lastPreview = now;
                preview();
            }
            if (keepsBestWeights && now - lastBestCheck >= bestCheckDelay) {
                const Clock::time_point checkStart = Clock::now();
                best.offer(checkRefinement(net, checkCases, settings, request.device).network, info.iteration, net);
                bestCheckDelay = secondsBetweenBestWeightsChecks(secondsSince(checkStart));
                lastBestCheck = elapsed();
            }
            if (now - lastCheckpoint >= settings.checkpointIntervalSeconds) {
                Status s = checkpoint();
                if (!s.ok())
                    return s;
            }
        }
        if (info.iteration != savedIteration || !std::filesystem::exists(request.checkpointPath, ec)) {
            Status s = checkpoint();
            if (!s.ok())
                return s;
        }
        if (keepsBestWeights && info.refinementAccepted && best.iteration() != info.iteration && lastWeightsScore >= 0)
            note(TrainerText::tr("Keeping the weights of iteration %1, the best of the run on the drawings held out "
                                 "of training (%2 against %3 for the last ones)")
                     .arg(best.iteration())
                     .arg(best.score(), 0, 'g', 4)
                     .arg(lastWeightsScore, 0, 'g', 4));
        if (callbacks.onProgress)
            callbacks.onProgress(makeProgress(smoothed));
        return control.stopRequested() ? Status::cancelled(toStd(TrainerText::tr("Training stopped at iteration %1").arg(info.iteration)))
                                       : Status::success();
    } catch (const c10::Error &e) {
        return Status::failure(toStd(TrainerText::tr("Training failed: %1").arg(QString::fromStdString(e.what_without_backtrace()))));
    } catch (const std::bad_alloc &) {
        return Status::failure(toStd(TrainerText::tr("Training ran out of memory; use a smaller preset or crop")));
    } catch (const std::exception &e) {
        return Status::failure(toStd(TrainerText::tr("Training failed: %1").arg(QString::fromLocal8Bit(e.what()))));
    }
}

Trainer::~Trainer()
{
    requestStop();
    wait();
}

bool Trainer::start(TrainingRequest request, TrainingCallbacks callbacks, FinishedCallback onFinished)
{
    if (m_running.load())
        return false;
    wait();
    m_control = std::make_shared<TrainingControl>();
    m_running.store(true);
    auto control = m_control;
    m_thread = std::thread([this, control, request = std::move(request), callbacks = std::move(callbacks),
                            onFinished = std::move(onFinished)]() {
        const Status s = runTraining(request, *control, callbacks);
        m_running.store(false);
        if (onFinished)
            onFinished(s);
    });
    return true;
}

void Trainer::pause()
{
    if (m_control)
        m_control->pause();
}

void Trainer::resume()
{
    if (m_control)
        m_control->resume();
}

void Trainer::requestStop()
{
    if (m_control)
        m_control->requestStop();
}

void Trainer::wait()
{
    if (m_thread.joinable())
        m_thread.join();
}

} // namespace ib
