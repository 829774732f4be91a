// `inbetween evaluate`: the hold-out check on a real sequence. The cut is
// every second (or fourth) frame; the model is trained on the cut alone and
// it and the baselines predict the frames left out, which are scored
// against the real ones (core/evaluation/).

#include "cli/Commands.h"
#include "cli/CommandSupport.h"
#include "evaluation/Baselines.h"
#include "evaluation/Evaluation.h"
#include "generation/MotionInterpolator.h"
#include "generation/PixelGrid.h"
#include "generation/NetworkInterpolator.h"
#include "io/AtomicFile.h"
#include "net/Device.h"
#include "training/Checkpoint.h"
#include "training/Trainer.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSysInfo>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <optional>

namespace ib::cli {

namespace {
struct EvalText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

// What trainModelForEvaluation needs besides the drawings.
struct ModelTrainingOptions {
    TrainingSettings settings;
    torch::Device device = torch::kCPU;
    double maxSeconds = 300;
    ProgressStyle progress = ProgressStyle::Auto;
    // Also generate with the trained weights in the other precision
    // (fp32 ↔ bf16), scored as a method of its own.
    bool otherPrecision = false;
    std::filesystem::path startFrom; // TrainingRequest::startFrom
    bool shippedStart = true;        // TrainingRequest::shippedStart
};

// Another name for an interpolator, so that one network generating in two
// precisions shows as two methods.
class NamedInterpolator : public Interpolator {
public:
    NamedInterpolator(std::unique_ptr<Interpolator> inner, std::string name) : m_inner(std::move(inner)), m_name(std::move(name)) {}
    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override { return m_inner->interpolate(first, second); }
    std::vector<cv::Mat> inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                    const DrawingsAround &around = {}) override
    {
        return m_inner->inbetweens(first, second, factor, around);
    }
    std::string name() const override { return m_name; }

private:
    std::unique_ptr<Interpolator> m_inner;
    std::string m_name;
};

// The trained method and what it cost.
struct TrainedModel {
    std::unique_ptr<Interpolator> interpolator;
    std::unique_ptr<Interpolator> otherPrecision; // with ModelTrainingOptions::otherPrecision
    double trainingSeconds = 0; // wall time of the training run
    int64_t iterations = 0;
    bool refinementAccepted = true; // see CheckpointInfo
    double refinementScore = -1, baseScore = -1;
    int refinementTriplets = 0;
    TrainingSettings settings;  // as stored with the model
    int pixelBlock = 1;         // the cut's pixel grid its frames are kept on (onPixelGrid); 1: none
    QString description;        // one line for the report
};

// Trains a model on the cut's drawings only (never on the held-out frames)
// and returns the interpolator that predicts them. This is the one place
// that decides what "the model" is in an evaluation: improved methods
// (a pre-trained network, flow-aligned inputs, a clean-up stage) belong
// here, so the scoring, the table and the report stay the same for all.
Result<TrainedModel> trainModelForEvaluation(const std::vector<cv::Mat> &cutDrawings, const ModelTrainingOptions &options)
{
    // The checkpoint only carries the weights from the trainer to us; it
    // lives and dies with this temporary folder.
    QTemporaryDir folder;
    if (!folder.isValid())
        return Status::failure(EvalText::tr("Cannot create a temporary folder for the model: %1").arg(folder.errorString()).toStdString());

    TrainingRequest request;
    request.drawings = std::make_shared<const std::vector<cv::Mat>>(cutDrawings);
    request.settings = options.settings;
    // Checkpoints are only for resuming, which an evaluation never does:
    // write one at the end, not every few minutes.
    request.settings.checkpointIntervalSeconds = options.maxSeconds + 3600.0;
    request.checkpointPath = folder.filePath(QStringLiteral("model.ibm")).toStdString();
    request.maxSeconds = options.maxSeconds;
    request.device = options.device;
    request.startFrom = options.startFrom;
    request.shippedStart = options.shippedStart;

    TerminalProgress bar(options.progress);
    TrainingCallbacks callbacks;
    callbacks.onProgress = [&](const TrainingProgress &p) {
        QJsonObject o;
        o[QStringLiteral("event")] = QStringLiteral("progress");
        o[QStringLiteral("stage")] = QStringLiteral("train");
        o[QStringLiteral("iteration")] = double(p.iteration);
        o[QStringLiteral("loss")] = p.loss;
        o[QStringLiteral("smoothed_loss")] = p.smoothedLoss;
        o[QStringLiteral("iterations_per_second")] = p.iterationsPerSecond;
        o[QStringLiteral("eta_seconds")] = p.etaSeconds;
        o[QStringLiteral("elapsed_seconds")] = p.elapsedSeconds;
        const double fraction = request.maxSeconds > 0 ? p.elapsedSeconds / request.maxSeconds : -1;
        const QString details = EvalText::tr("iteration %1  loss %2  %3 it/s")
                                    .arg(p.iteration).arg(p.smoothedLoss, 0, 'f', 5).arg(p.iterationsPerSecond, 0, 'f', 2);
        bar.update(EvalText::tr("train").toStdString(), fraction, p.etaSeconds, details.toStdString(), jsonLine(o).toStdString());
    };
    callbacks.onNote = [&](const std::string &text) { bar.message(text); };

    TrainingControl control;
    Status status;
    const auto started = std::chrono::steady_clock::now();
    {
        InterruptWatcher watcher([&] { control.requestStop(); });
        status = runTraining(request, control, callbacks);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    bar.finish();
    if (!status.ok())
        return status; // Cancelled included: a half-trained model would not be the method we report

    auto checkpoint = Checkpoint::read(request.checkpointPath);
    if (!checkpoint.ok())
        return checkpoint.status();
    auto net = checkpoint->restoreModel(options.device);
    if (!net.ok())
        return net.status();

    TrainedModel model;
    const InferenceOptions inference = InferenceOptions::from(checkpoint->info().settings, checkpoint->info().refinementAccepted);
    model.interpolator = onPixelGrid(std::make_unique<NetworkInterpolator>(*net, options.device, options.settings.precision,
                                                                           TilingSettings{}, inference),
                                     cutDrawings, inference, &model.pixelBlock);
    if (options.otherPrecision) {
        const Precision other = options.settings.precision == Precision::Float32 ? Precision::BFloat16 : Precision::Float32;
        model.otherPrecision = std::make_unique<NamedInterpolator>(
            onPixelGrid(std::make_unique<NetworkInterpolator>(*net, options.device, other, TilingSettings{}, inference), cutDrawings,
                        inference),
            std::string("model-") + precisionName(other));
    }
    model.trainingSeconds = seconds;
    model.iterations = checkpoint->info().iteration;
    model.description = EvalText::tr("preset %1 (%2 mode, %3), %4 iterations in %5 s on %6")
                            .arg(QString::fromStdString(options.settings.preset),
                                 QString::fromLatin1(modeName(options.settings.mode)),
                                 QString::fromLatin1(precisionName(options.settings.precision)))
                            .arg(model.iterations).arg(seconds, 0, 'f', 0)
                            .arg(QString::fromStdString(options.device.str()));
    const CheckpointInfo &info = checkpoint->info();
    model.settings = info.settings;
    if (info.settings.alignInputs && info.settings.network.residual) {
        model.refinementAccepted = info.refinementAccepted;
        model.refinementScore = info.refinementScore;
        model.baseScore = info.baseScore;
        model.refinementTriplets = info.refinementTriplets;
        model.description += QStringLiteral(". ") + QString::fromStdString(describeCorrectionUse(info));
    }
    return model;
}

// The CPU's name, for the report: timings mean little without it.
QString cpuName()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0)
            return QString::fromStdString(line.substr(line.find(':') + 1)).trimmed();
    return QSysInfo::currentCpuArchitecture();
}

QJsonObject scoresJson(const FrameScores &s)
{
    QJsonObject o;
    o[QStringLiteral("cd")] = s.chamfer;
    o[QStringLiteral("wcd")] = s.weightedChamfer;
    o[QStringLiteral("cd_binary")] = s.chamferBinary;
    o[QStringLiteral("psnr")] = s.psnr;
    o[QStringLiteral("ssim")] = s.ssim;
    o[QStringLiteral("paper_whiteness")] = s.paperWhiteness;
    o[QStringLiteral("line_gray_predicted")] = s.predictedLineGray;
    o[QStringLiteral("line_gray_target")] = s.targetLineGray;
    o[QStringLiteral("ink_ratio")] = s.inkRatio;
    return o;
}

QString fractionText(double f)
{
    if (std::abs(f - 0.25) < 1e-9) return QStringLiteral("1/4");
    if (std::abs(f - 0.5) < 1e-9) return QStringLiteral("1/2");
    if (std::abs(f - 0.75) < 1e-9) return QStringLiteral("3/4");
    return QString::number(f);
}

QString cell(const QString &text, int width) { return text.leftJustified(width); }
QString num(double v, int width, int precision) { return QStringLiteral("%1").arg(v, width, 'f', precision); }

QString tableHeader(const QString &first)
{
    return cell(first, 14) + cell(EvalText::tr("method"), 14) + EvalText::tr("  CD×1e5  WCD×1e5  CD@.5×1e5    PSNR    SSIM  paper  line gray (target)  ink");
}

QString tableRow(const QString &first, const QString &method, const FrameScores &s)
{
    return cell(first, 14) + cell(method, 14) + num(s.chamfer, 8, 2) + num(s.weightedChamfer, 9, 2) + num(s.chamferBinary, 11, 2) +
           num(s.psnr, 8, 2) + num(s.ssim, 8, 4) + num(s.paperWhiteness, 7, 3) + num(s.predictedLineGray, 11, 3) +
           QStringLiteral(" (%1)").arg(s.targetLineGray, 5, 'f', 3) + num(s.inkRatio, 6, 2);
}

// The best baseline by the headline metric: lowest CD for line art,
// highest PSNR for colour (issue 7). Empty when there is no baseline.
QString bestBaseline(const std::vector<MethodEvaluation> &results, bool lineArt, const std::vector<std::string> &modelNames)
{
    const MethodEvaluation *best = nullptr;
    for (const MethodEvaluation &m : results) {
        if (std::find(modelNames.begin(), modelNames.end(), m.method) != modelNames.end())
            continue;
        if (!best || (lineArt ? m.mean.chamfer < best->mean.chamfer : m.mean.psnr > best->mean.psnr))
            best = &m;
    }
    return best ? QString::fromStdString(best->method) : QString();
}

QString cutFramesText(const std::vector<int> &frames)
{
    QStringList list;
    for (int f : frames)
        list << QString::number(f + 1);
    return list.join(QStringLiteral(", "));
}
} // namespace

int runEvaluate(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("SEQ"), EvalText::tr("Folder of a sequence's frames in playback order (optionally with info.json)."));
    const QCommandLineOption minutes(QStringLiteral("minutes"), EvalText::tr("Minutes of training for the model (default 5)."), QStringLiteral("M"), QStringLiteral("5"));
    const QCommandLineOption preset(QStringLiteral("preset"), EvalText::tr("Preset: %1 (default %2).").arg(QString::fromStdString(presetList()), QLatin1String(kDefaultPreset)), QStringLiteral("P"), QLatin1String(kDefaultPreset));
    const QCommandLineOption device(QStringLiteral("device"), EvalText::tr("auto, cpu or cuda (default auto)."), QStringLiteral("D"), QStringLiteral("auto"));
    const QCommandLineOption threads(QStringLiteral("threads"), EvalText::tr("Compute threads (default: physical cores)."), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption progress(QStringLiteral("progress"), EvalText::tr("auto, bar, lines, json or none."), QStringLiteral("STYLE"), QStringLiteral("auto"));
    const QCommandLineOption json(QStringLiteral("json"), EvalText::tr("Also write the report as JSON to FILE."), QStringLiteral("FILE"));
    const QCommandLineOption factor(QStringLiteral("factor"), EvalText::tr("2: hold out every second frame; 4: keep every fourth frame and hold out the 1/4, 1/2, 3/4 frames (default 2)."), QStringLiteral("F"), QStringLiteral("2"));
    const QCommandLineOption comparePrecision(QStringLiteral("compare-precision"), EvalText::tr("Also score the trained model generating in the other precision (fp32 and bf16)."));
    const QCommandLineOption baselinesOnly(QStringLiteral("baselines-only"), EvalText::tr("Score only the baselines (no training)."));
    const QCommandLineOption motionOnly(QStringLiteral("motion-only"), EvalText::tr("Score the default preset's inbetweens from motion alone, with the baselines (no training)."));
    const QCommandLineOption startFrom(QStringLiteral("start-from"), EvalText::tr("Start the model from the weights of FILE (a model of the same preset) instead of random ones."), QStringLiteral("FILE"));
    const QCommandLineOption randomWeights(QStringLiteral("random-weights"), EvalText::tr("Start from random weights also where a short line-art cut would start from the line-art model shipped with the app."));
    const QCommandLineOption seed = seedOption();
    parser.addOptions({minutes, preset, device, threads, progress, json, factor, comparePrecision, baselinesOnly, motionOnly, startFrom, randomWeights, seed});
    if (auto code = parseOrExit(parser, arguments, EvalText::tr("Hold-out evaluation: train on part of a real sequence, predict the frames left out, score the model and the baselines.")))
        return *code;
    if (parser.positionalArguments().size() != 1)
        return usageError(EvalText::tr("evaluate needs exactly one SEQ folder"));
    bool ok = false;
    const double trainMinutes = parser.value(minutes).toDouble(&ok);
    if (!ok || trainMinutes <= 0)
        return usageError(EvalText::tr("--minutes needs a positive number"));
    const int f = parser.value(factor).toInt(&ok);
    if (!ok || (f != 2 && f != 4))
        return usageError(EvalText::tr("--factor must be 2 or 4"));
    const int threadCount = parser.value(threads).toInt(&ok);
    if (!ok || threadCount < 0)
        return usageError(EvalText::tr("--threads needs a whole number"));
    const auto style = parseProgressStyle(parser.value(progress));
    if (!style)
        return usageError(EvalText::tr("Unknown progress style '%1'").arg(parser.value(progress)));
    if (parser.isSet(baselinesOnly) && parser.isSet(motionOnly))
        return usageError(EvalText::tr("--baselines-only and --motion-only both leave training out: pass one of the two"));
    const bool withModel = !parser.isSet(baselinesOnly) && !parser.isSet(motionOnly);
    if (parser.isSet(json)) {
        // Found out now rather than after minutes of training.
        const std::filesystem::path parent = std::filesystem::path(parser.value(json).toStdString()).parent_path();
        std::error_code ec;
        if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
            return usageError(EvalText::tr("--json: the folder %1 does not exist").arg(QString::fromStdString(parent.string())));
    }
    configureThreads(threadCount);
    auto dev = resolveDevice(parser.value(device).toStdString());
    if (!dev.ok())
        return report(dev.status());

    const QString folderArg = parser.positionalArguments().front();
    const std::filesystem::path folder = folderArg.toStdString();
    auto sequence = loadCut(folder);
    if (!sequence.ok())
        return report(sequence.status());
    for (const auto &note : sequence->notes)
        printError(QString::fromStdString(note));
    std::string infoWarning;
    const SequenceInfo info = readSequenceInfo(folder, *sequence, &infoWarning);
    if (!infoWarning.empty())
        printError(QString::fromStdString(infoWarning));

    const HoldOutSplit split = holdOutSplit(sequence->count(), f);
    if (split.targets.empty())
        return report(Status::badInput(EvalText::tr("%1 has %n frame(s); holding out frames at factor %2 needs at least %3", "", sequence->count())
                                           .arg(folderArg).arg(f).arg(f + 1).toStdString()));
    std::vector<cv::Mat> cutDrawings;
    for (int i : split.cutFrames)
        cutDrawings.push_back((*sequence).drawings[size_t(i)]);

    printLine(EvalText::tr("Sequence %1: %2 frames, %3×%4, %5 (%6)")
                  .arg(QString::fromStdString(info.name)).arg(sequence->count())
                  .arg(sequence->size().width).arg(sequence->size().height)
                  .arg(info.lineArt ? EvalText::tr("line art, judged by CD") : EvalText::tr("colour, judged by PSNR"),
                       QString::fromStdString(info.style)));
    printLine(EvalText::tr("Cut (factor %1): frames %2; %3 held-out frames")
                  .arg(f).arg(cutFramesText(split.cutFrames)).arg(split.targets.size()));

    // The model, trained on the cut alone.
    std::optional<TrainedModel> model;
    ModelTrainingOptions trainingOptions;
    if (withModel) {
        Cut cut;
        cut.folder = sequence->folder;
        cut.drawings = cutDrawings;
        for (int i : split.cutFrames)
            cut.files.push_back(sequence->files[size_t(i)]);
        Status trainable = checkTrainable(cut);
        if (!trainable.ok())
            return report(Status::badInput(EvalText::tr("The cut of %1 at factor %2 has %n drawing(s); training needs at least 3 "
                                                        "(use --factor 2, a longer sequence or --baselines-only)", "", cut.count())
                                               .arg(folderArg).arg(f).toStdString()));
        // Paper presets fix their own mode; otherwise the sequence's style decides.
        const QString presetName = parser.value(preset);
        const bool paperPreset = presetName == QLatin1String("scan") || presetName == QLatin1String("cell") ||
                                 presetName == QLatin1String("scan-rotate");
        const QString mode = paperPreset ? QStringLiteral("auto") : (info.lineArt ? QStringLiteral("scan") : QStringLiteral("cel"));
        auto settings = settingsFromOptions(presetName, mode, QStringLiteral("auto"), cut);
        if (!settings.ok())
            return report(settings.status());
        if (auto code = applySeedOption(parser, seed, *settings))
            return *code;
        trainingOptions.settings = *settings;
        trainingOptions.device = *dev;
        trainingOptions.maxSeconds = trainMinutes * 60.0;
        trainingOptions.progress = *style;
        trainingOptions.otherPrecision = parser.isSet(comparePrecision);
        trainingOptions.startFrom = parser.value(startFrom).toStdString();
        trainingOptions.shippedStart = !parser.isSet(randomWeights);
        printError(EvalText::tr("Training the model on the %1 cut drawings for %2 min (preset %3, %4 mode, %5)")
                       .arg(cut.count()).arg(trainMinutes).arg(presetName,
                            QString::fromLatin1(modeName(settings->mode)), QString::fromStdString(dev->str())));
        auto trained = trainModelForEvaluation(cutDrawings, trainingOptions);
        if (!trained.ok())
            return report(trained.status());
        model = std::move(*trained);
    }

    RepeatInterpolator repeat;
    CrossFadeInterpolator crossFade;
    OpticalFlowInterpolator flow;
    std::vector<Interpolator *> methods;
    std::vector<std::string> modelNames;
    if (model) {
        methods.push_back(model->interpolator.get());
        modelNames.push_back(model->interpolator->name());
        if (model->otherPrecision) {
            methods.push_back(model->otherPrecision.get());
            modelNames.push_back(model->otherPrecision->name());
        }
    }
    // The aligned presets' own input, scored beside the model: how much
    // the network's correction adds (or takes away) on the held-out frames.
    // With --motion-only it is scored without a model, its motion picked on
    // the cut as training would pick it.
    std::unique_ptr<MotionInterpolator> motion;
    if (model && model->settings.alignInputs && model->settings.network.residual)
        motion = std::make_unique<MotionInterpolator>(model->settings.mode, model->settings.motion);
    else if (parser.isSet(motionOnly))
        motion = std::make_unique<MotionInterpolator>(
            MotionInterpolator::forCut(cutDrawings, info.lineArt ? DrawingMode::Scan : DrawingMode::Cel));
    // On the cut's pixel grid where it is enlarged pixel art, as generate
    // makes it; `motionUsed` keeps what the motion is for the report.
    const MotionInterpolator *motionUsed = motion.get();
    int pixelBlock = model ? model->pixelBlock : 1;
    std::unique_ptr<Interpolator> motionAlone;
    if (motion) {
        const DrawingMode mode = motion->mode();
        motionAlone = onPixelGrid(std::move(motion), cutDrawings, mode, &pixelBlock);
    }
    if (motionAlone) {
        methods.push_back(motionAlone.get());
        modelNames.push_back(motionAlone->name());
    }
    methods.push_back(&repeat);
    methods.push_back(&crossFade);
    methods.push_back(&flow);
    const std::string modelName = model ? model->interpolator->name() : std::string();

    TerminalProgress bar(*style);
    const auto scoringStarted = std::chrono::steady_clock::now();
    auto onProgress = [&](const EvaluationProgress &p) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - scoringStarted).count();
        const double eta = p.stepsDone > 0 ? elapsed / p.stepsDone * (p.stepsTotal - p.stepsDone) : -1;
        QJsonObject o;
        o[QStringLiteral("event")] = QStringLiteral("progress");
        o[QStringLiteral("stage")] = QStringLiteral("score");
        o[QStringLiteral("method")] = QString::fromStdString(p.method);
        o[QStringLiteral("step")] = p.stepsDone;
        o[QStringLiteral("steps_total")] = p.stepsTotal;
        o[QStringLiteral("eta_seconds")] = eta;
        bar.update(EvalText::tr("score").toStdString(), double(p.stepsDone) / p.stepsTotal, eta,
                   EvalText::tr("%1 %2/%3").arg(QString::fromStdString(p.method)).arg(p.stepsDone).arg(p.stepsTotal).toStdString(),
                   jsonLine(o).toStdString());
    };
    CancelToken cancel;
    Result<std::vector<MethodEvaluation>> evaluated = Status::failure(std::string());
    {
        InterruptWatcher watcher([&] { cancel.cancel(); });
        evaluated = evaluateMethods(sequence->drawings, split, methods, &cancel, onProgress);
    }
    bar.finish();
    if (!evaluated.ok())
        return report(evaluated.status());
    const std::vector<MethodEvaluation> &results = *evaluated;

    // The table: per frame, then the means.
    printLine(QString());
    printLine(tableHeader(EvalText::tr("frame")));
    for (size_t k = 0; k < split.targets.size(); ++k) {
        const HoldOutTarget &t = split.targets[k];
        const QString label = EvalText::tr("%1 (%2)").arg(t.frame + 1).arg(fractionText(t.fraction));
        for (const MethodEvaluation &m : results)
            printLine(tableRow(label, QString::fromStdString(m.method), m.frames[k].scores));
    }
    printLine(QString());
    printLine(tableHeader(QString()));
    for (const MethodEvaluation &m : results)
        printLine(tableRow(EvalText::tr("mean"), QString::fromStdString(m.method), m.mean));
    if (f == 4) {
        for (const MethodEvaluation &m : results)
            printLine(tableRow(EvalText::tr("mean 1/2"), QString::fromStdString(m.method), m.meanHalf));
        for (const MethodEvaluation &m : results)
            printLine(tableRow(EvalText::tr("mean 1/4,3/4"), QString::fromStdString(m.method), m.meanQuarters));
    }
    printLine(QString());
    const QString best = bestBaseline(results, info.lineArt, modelNames);
    printLine(EvalText::tr("Best baseline by %1: %2").arg(info.lineArt ? EvalText::tr("CD") : EvalText::tr("PSNR"), best));
    if (model)
        printLine(EvalText::tr("Model: %1").arg(model->description));
    if (model && model->otherPrecision && results.size() >= 2) {
        // results follow `methods`: the model, then the other precision.
        const FrameScores &mine = results[0].mean, &other = results[1].mean;
        printLine(EvalText::tr("%1 against %2: CD %3 against %4 (%5 %), PSNR %6 against %7 dB")
                      .arg(QString::fromStdString(results[1].method), QString::fromStdString(results[0].method))
                      .arg(other.chamfer, 0, 'f', 3).arg(mine.chamfer, 0, 'f', 3)
                      .arg(mine.chamfer > 0 ? 100.0 * (other.chamfer - mine.chamfer) / mine.chamfer : 0.0, 0, 'f', 2)
                      .arg(other.psnr, 0, 'f', 3).arg(mine.psnr, 0, 'f', 3));
    }
    if (model && motionAlone) {
        // results follow `methods`: the model first, the motion alone after it.
        const auto motionResult = std::find_if(results.begin(), results.end(),
                                               [&](const MethodEvaluation &m) { return m.method == motionAlone->name(); });
        if (motionResult != results.end()) {
            const FrameScores &mine = results[0].mean, &base = motionResult->mean;
            printLine(info.lineArt ? EvalText::tr("The network's correction: CD %1 against %2 for motion alone").arg(mine.chamfer, 0, 'f', 3).arg(base.chamfer, 0, 'f', 3)
                                   : EvalText::tr("The network's correction: PSNR %1 against %2 dB for motion alone (%3 dB)")
                                         .arg(mine.psnr, 0, 'f', 3).arg(base.psnr, 0, 'f', 3).arg(mine.psnr - base.psnr, 0, 'f', 3));
        }
    }
    if (!model && motionAlone)
        printLine(EvalText::tr("Motion alone: %1 (not trained, --motion-only)")
                      .arg(QString::fromStdString(describeMotion(motionUsed->motion(), motionUsed->mode()))));
    else if (!model)
        printLine(EvalText::tr("Model: not trained (--baselines-only)"));
    if (pixelBlock > 1)
        printLine(EvalText::tr("Pixel art enlarged %1×: each inbetween is averaged over its %1×%1 blocks").arg(pixelBlock));

    if (parser.isSet(json)) {
        QJsonObject root;
        root[QStringLiteral("sequence")] = QString::fromStdString(info.name);
        root[QStringLiteral("folder")] = folderArg;
        root[QStringLiteral("style")] = QString::fromStdString(info.style);
        root[QStringLiteral("style_from_info_json")] = info.fromInfoFile;
        root[QStringLiteral("line_art")] = info.lineArt;
        root[QStringLiteral("headline_metric")] = info.lineArt ? QStringLiteral("cd") : QStringLiteral("psnr");
        root[QStringLiteral("frames")] = sequence->count();
        root[QStringLiteral("width")] = sequence->size().width;
        root[QStringLiteral("height")] = sequence->size().height;
        root[QStringLiteral("factor")] = f;
        QJsonArray cutArray;
        for (int i : split.cutFrames)
            cutArray.append(i + 1);
        root[QStringLiteral("cut_frames")] = cutArray; // 1-based, as the file names
        root[QStringLiteral("best_baseline")] = best;
        QJsonObject training;
        training[QStringLiteral("trained")] = bool(model);
        if (model) {
            training[QStringLiteral("settings")] = model->settings.toJson(); // as trained: calibration included
            training[QStringLiteral("minutes_budget")] = trainMinutes;
            training[QStringLiteral("seconds")] = model->trainingSeconds;
            training[QStringLiteral("iterations")] = double(model->iterations);
            if (model->settings.alignInputs && model->settings.network.residual) {
                training[QStringLiteral("refinementAccepted")] = model->refinementAccepted;
                training[QStringLiteral("refinementTriplets")] = model->refinementTriplets;
                training[QStringLiteral("refinementScore")] = model->refinementScore;
                training[QStringLiteral("baseScore")] = model->baseScore;
            }
            training[QStringLiteral("device")] = QString::fromStdString(dev->str());
            if (parser.isSet(startFrom))
                training[QStringLiteral("start_from")] = parser.value(startFrom);
            if (parser.isSet(randomWeights))
                training[QStringLiteral("random_weights")] = true;
        }
        root[QStringLiteral("pixel_block")] = pixelBlock; // 1: not averaged over blocks
        if (motionAlone) {
            QJsonObject motion;
            motion[QStringLiteral("flow")] = QLatin1String(motionFlowName(motionUsed->motion().flow));
            motion[QStringLiteral("blur")] = motionUsed->motion().blur;
            motion[QStringLiteral("warpShare")] = motionUsed->motion().warpShare;
            motion[QStringLiteral("arcs")] = motionUsed->motion().arcs;
            motion[QStringLiteral("description")] = QString::fromStdString(describeMotion(motionUsed->motion(), motionUsed->mode()));
            root[QStringLiteral("motion")] = motion;
        }
        root[QStringLiteral("training")] = training;
        QJsonArray methodArray;
        for (const MethodEvaluation &m : results) {
            QJsonObject mo;
            mo[QStringLiteral("name")] = QString::fromStdString(m.method);
            mo[QStringLiteral("is_model")] = std::find(modelNames.begin(), modelNames.end(), m.method) != modelNames.end();
            mo[QStringLiteral("prediction_seconds")] = m.predictionSeconds;
            mo[QStringLiteral("mean")] = scoresJson(m.mean);
            if (f == 4) {
                mo[QStringLiteral("mean_half")] = scoresJson(m.meanHalf);
                mo[QStringLiteral("mean_quarters")] = scoresJson(m.meanQuarters);
            }
            QJsonArray frameArray;
            for (const FrameEvaluation &fe : m.frames) {
                QJsonObject fo = scoresJson(fe.scores);
                fo[QStringLiteral("frame")] = fe.target.frame + 1;
                fo[QStringLiteral("before")] = fe.target.before + 1;
                fo[QStringLiteral("after")] = fe.target.after + 1;
                fo[QStringLiteral("fraction")] = fe.target.fraction;
                frameArray.append(fo);
            }
            mo[QStringLiteral("frames")] = frameArray;
            methodArray.append(mo);
        }
        root[QStringLiteral("methods")] = methodArray;
        QJsonObject machine;
        machine[QStringLiteral("cpu")] = cpuName();
        machine[QStringLiteral("threads")] = threadCount > 0 ? threadCount : physicalCoreCount();
        machine[QStringLiteral("os")] = QSysInfo::prettyProductName();
        root[QStringLiteral("machine")] = machine;
        root[QStringLiteral("date")] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
        root[QStringLiteral("version")] = QStringLiteral(IB_VERSION);
        Status written = writeFileAtomic(parser.value(json).toStdString(), QJsonDocument(root).toJson().toStdString());
        if (!written.ok())
            return report(written);
    }
    return 0;
}

} // namespace ib::cli
