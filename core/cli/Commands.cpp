// `inbetween train` and `inbetween generate`.

#include "cli/Commands.h"
#include "cli/CommandSupport.h"
#include "generation/Generation.h"
#include "generation/MotionInterpolator.h"
#include "generation/PixelGrid.h"
#include "generation/NetworkInterpolator.h"
#include "generation/SheetGeneration.h"
#include "io/ImageIo.h"
#include "net/Device.h"
#include "timing/Xdts.h"
#include "training/Checkpoint.h"
#include "training/Trainer.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <tuple>

namespace ib::cli {

namespace {
struct TrainText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

// A result sheet's drawing name that can be a file name in the output
// folder: nothing that leaves it or hides the file.
bool isPlainFileStem(const std::string &name)
{
    return !name.empty() && name.front() != '.' && name.find_first_of("/\\:*?\"<>|") == std::string::npos
        && std::none_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
}

// Which files each needed inbetween goes to: the result sheet's name for it
// (one per column that names it differently), in <out>/<name><extension>.
using InbetweenKey = std::tuple<int, int, int>; // from, to, quarter
Result<std::map<InbetweenKey, std::vector<std::string>>> inbetweenFileNames(const Timesheet &result, const DrawingIds &ids,
                                                                            const QString &sheetFile)
{
    std::map<InbetweenKey, std::vector<std::string>> names;
    std::map<std::string, std::pair<InbetweenKey, std::string>> owner; // name → inbetween, column
    for (const Column &column : result.columns)
        for (const Cell &cell : column.cells) {
            if (!cell.isGenerated())
                continue;
            const int from = ids.indexFor(cell.from);
            const int to = ids.indexFor(cell.to);
            if (from < 0 || to < 0)
                continue;
            const InbetweenKey key{from, to, quarterOf(cell.fraction)};
            if (!isPlainFileStem(cell.drawing))
                return Status::badInput(toStd(TrainText::tr("%1: the inbetween %2 of column %3 cannot be a file name")
                                                  .arg(sheetFile, QString::fromStdString(cell.drawing), QString::fromStdString(column.name))));
            auto [it, added] = owner.emplace(cell.drawing, std::make_pair(key, column.name));
            if (added)
                names[key].push_back(cell.drawing);
            else if (it->second.first != key)
                return Status::badInput(toStd(TrainText::tr("%1: columns %2 and %3 both name a different inbetween %4; "
                                                            "generate them from sheets of one column each")
                                                  .arg(sheetFile, QString::fromStdString(it->second.second),
                                                       QString::fromStdString(column.name), QString::fromStdString(cell.drawing))));
        }
    return names;
}
} // namespace

int runTrain(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("CUT"), TrainText::tr("Folder of the cut's drawings."));
    const QCommandLineOption model(QStringLiteral("model"), TrainText::tr("Model file to write (and to resume)."), QStringLiteral("FILE"));
    const QCommandLineOption preset(QStringLiteral("preset"), TrainText::tr("Preset: %1 (default %2).").arg(QString::fromStdString(presetList()), QLatin1String(kDefaultPreset)), QStringLiteral("P"), QLatin1String(kDefaultPreset));
    const QCommandLineOption minutes(QStringLiteral("minutes"), TrainText::tr("Stop this run after M minutes."), QStringLiteral("M"));
    const QCommandLineOption iterations(QStringLiteral("iterations"), TrainText::tr("Train the model to N iterations in total."), QStringLiteral("N"));
    const QCommandLineOption resume(QStringLiteral("resume"), TrainText::tr("Continue the model file if it exists."));
    const QCommandLineOption startFrom(QStringLiteral("start-from"), TrainText::tr("Start a new model from the weights of FILE (another cut's model of the same preset) instead of random ones."), QStringLiteral("FILE"));
    const QCommandLineOption randomWeights(QStringLiteral("random-weights"), TrainText::tr("Start a new model from random weights also on a line-art cut too short to check a correction learned from it, where it would start from the line-art model shipped with the app."));
    const QCommandLineOption overwrite(QStringLiteral("overwrite"), TrainText::tr("Start over even if the model file exists."));
    const QCommandLineOption device(QStringLiteral("device"), TrainText::tr("auto, cpu or cuda (default auto)."), QStringLiteral("D"), QStringLiteral("auto"));
    const QCommandLineOption mode(QStringLiteral("mode"), TrainText::tr("auto, scan (line drawings) or cel (painted); default auto."), QStringLiteral("MODE"), QStringLiteral("auto"));
    const QCommandLineOption precision(QStringLiteral("precision"), TrainText::tr("fp32 or bf16 (default: the preset's)."), QStringLiteral("P"), QStringLiteral("auto"));
    const QCommandLineOption threads(QStringLiteral("threads"), TrainText::tr("Compute threads (default: physical cores)."), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption progress(QStringLiteral("progress"), TrainText::tr("auto, bar, lines, json or none."), QStringLiteral("STYLE"), QStringLiteral("auto"));
    const QCommandLineOption seed = seedOption();
    const QCommandLineOption checkpointMinutes(QStringLiteral("checkpoint-minutes"), TrainText::tr("Minutes between checkpoints."), QStringLiteral("M"));
    parser.addOptions({model, preset, minutes, iterations, resume, startFrom, randomWeights, overwrite, device, mode, precision, threads, progress, seed, checkpointMinutes});
    if (auto code = parseOrExit(parser, arguments, TrainText::tr("Train the network on one cut's own drawings.")))
        return *code;
    if (parser.positionalArguments().size() != 1)
        return usageError(TrainText::tr("train needs exactly one CUT folder"));
    if (!parser.isSet(model))
        return usageError(TrainText::tr("train needs --model FILE"));
    const auto style = parseProgressStyle(parser.value(progress));
    if (!style)
        return usageError(TrainText::tr("Unknown progress style '%1'").arg(parser.value(progress)));

    TrainingRequest request;
    bool ok = true;
    if (parser.isSet(minutes)) {
        request.maxSeconds = parser.value(minutes).toDouble(&ok) * 60.0;
        if (!ok || request.maxSeconds <= 0)
            return usageError(TrainText::tr("--minutes needs a positive number"));
    }
    if (parser.isSet(iterations)) {
        request.targetIterations = parser.value(iterations).toLongLong(&ok);
        if (!ok || request.targetIterations <= 0)
            return usageError(TrainText::tr("--iterations needs a positive whole number"));
    }
    const int threadCount = parser.value(threads).toInt(&ok);
    if (!ok || threadCount < 0)
        return usageError(TrainText::tr("--threads needs a whole number"));
    configureThreads(threadCount);
    auto dev = resolveDevice(parser.value(device).toStdString());
    if (!dev.ok())
        return report(dev.status());

    request.checkpointPath = parser.value(model).toStdString();
    request.device = *dev;
    std::error_code ec;
    const bool exists = std::filesystem::exists(request.checkpointPath, ec);
    if (exists && !parser.isSet(resume) && !parser.isSet(overwrite))
        return usageError(TrainText::tr("%1 exists; pass --resume to continue it or --overwrite to start over")
                              .arg(parser.value(model)));
    request.resume = parser.isSet(resume) && exists;
    if (request.resume && parser.isSet(startFrom))
        return usageError(TrainText::tr("--start-from begins a new model; %1 exists and --resume continues it: pass one of the two")
                              .arg(parser.value(model)));
    if (parser.isSet(startFrom) && parser.isSet(randomWeights))
        return usageError(TrainText::tr("--start-from and --random-weights are two starts: pass one of the two"));
    request.startFrom = parser.value(startFrom).toStdString();
    request.shippedStart = !parser.isSet(randomWeights);

    auto cut = loadCut(parser.positionalArguments().front().toStdString());
    if (!cut.ok())
        return report(cut.status());
    for (const auto &note : cut->notes)
        printError(QString::fromStdString(note));
    Status trainable = checkTrainable(*cut);
    if (!trainable.ok())
        return report(trainable);

    auto settings = settingsFromOptions(parser.value(preset), parser.value(mode), parser.value(precision), *cut);
    if (!settings.ok())
        return report(settings.status());
    if (auto code = applySeedOption(parser, seed, *settings))
        return *code;
    if (parser.isSet(checkpointMinutes)) {
        const double m = parser.value(checkpointMinutes).toDouble(&ok);
        if (!ok || !std::isfinite(m) || m * 60.0 < kMinCheckpointIntervalSeconds || m * 60.0 > 1e7)
            return usageError(TrainText::tr("--checkpoint-minutes needs a number of minutes from %1 (one second) up")
                                  .arg(kMinCheckpointIntervalSeconds / 60.0, 0, 'g', 3));
        settings->checkpointIntervalSeconds = m * 60.0;
    }
    request.settings = *settings;
    request.drawings = std::make_shared<const std::vector<cv::Mat>>(cut->drawings);
    if (!request.resume)
        printError(TrainText::tr("Training %1 (%2 drawings, %3×%4, %5 mode) with preset %6 on %7")
                       .arg(parser.positionalArguments().front()).arg(cut->count())
                       .arg(cut->size().width).arg(cut->size().height)
                       .arg(QString::fromLatin1(modeName(settings->mode)), parser.value(preset),
                            QString::fromStdString(request.device.str())));

    TerminalProgress bar(*style);
    TrainingCallbacks callbacks;
    callbacks.onProgress = [&](const TrainingProgress &p) {
        QJsonObject o;
        o[QStringLiteral("event")] = QStringLiteral("progress");
        o[QStringLiteral("iteration")] = double(p.iteration);
        o[QStringLiteral("target_iterations")] = double(p.targetIterations);
        o[QStringLiteral("loss")] = p.loss;
        o[QStringLiteral("smoothed_loss")] = p.smoothedLoss;
        o[QStringLiteral("iterations_per_second")] = p.iterationsPerSecond;
        o[QStringLiteral("eta_seconds")] = p.etaSeconds;
        o[QStringLiteral("elapsed_seconds")] = p.elapsedSeconds;
        double fraction = -1;
        if (p.targetIterations > 0)
            fraction = double(p.iteration) / double(p.targetIterations);
        else if (request.maxSeconds > 0)
            fraction = p.elapsedSeconds / request.maxSeconds;
        const QString details = TrainText::tr("iteration %1  loss %2  %3 it/s")
                                    .arg(p.iteration).arg(p.smoothedLoss, 0, 'f', 5).arg(p.iterationsPerSecond, 0, 'f', 2);
        bar.update(TrainText::tr("train").toStdString(), fraction, p.etaSeconds, details.toStdString(), jsonLine(o).toStdString());
    };
    callbacks.onCheckpoint = [&](int64_t iteration, const std::filesystem::path &path) {
        if (bar.style() == ProgressStyle::Json) {
            QJsonObject o;
            o[QStringLiteral("event")] = QStringLiteral("checkpoint");
            o[QStringLiteral("iteration")] = double(iteration);
            o[QStringLiteral("path")] = QString::fromStdString(path.string());
            printLine(jsonLine(o));
        }
    };
    callbacks.onNote = [&](const std::string &text) { bar.message(text); };

    TrainingControl control;
    Status status;
    {
        InterruptWatcher watcher([&] { control.requestStop(); });
        status = runTraining(request, control, callbacks);
    }
    bar.finish();
    if (status.code == StatusCode::Cancelled) {
        // An interrupted run has saved its checkpoint; say where to pick it up.
        printError(TrainText::tr("%1; the model is saved in %2 (continue with --resume)")
                       .arg(QString::fromStdString(status.message), parser.value(model)));
        return exitCodeFor(StatusCode::Cancelled);
    }
    if (status.ok()) {
        printError(TrainText::tr("Model saved to %1").arg(parser.value(model)));
        // Say what generation will make of it: with the aligned presets the
        // network may have been trained and still not be used.
        if (auto saved = Checkpoint::read(parser.value(model).toStdString()); saved.ok()) {
            const std::string use = describeCorrectionUse(saved->info());
            if (!use.empty())
                printError(QString::fromStdString(use));
        }
    }
    return report(status);
}

namespace {

void noteUnknownDrawings(const SheetNeeds &needs, const QString &sheetFile, const Cut &cut)
{
    if (needs.unknownDrawings.empty())
        return;
    QStringList unknown;
    for (const std::string &id : needs.unknownDrawings)
        unknown << QString::fromStdString(id);
    printError(TrainText::tr("Note: %1 names drawing(s) %2 that %3 does not have; no inbetweens are made next to them")
                   .arg(sheetFile, unknown.join(QStringLiteral(", ")), displayPath(cut.folder)));
}

// `generate --timesheet`: the inbetweens the sheet asks for, each saved under
// the name the result sheet gives it, then that sheet (written last, so its
// presence means the inbetweens it names are there).
int generateForSheet(const Cut &cut, Interpolator &interpolator, const Timesheet &sheet, const QString &sheetFile, int factor,
                     const QString &outFolder, const std::string &extension, ProgressStyle style)
{
    const DrawingIds ids(cut.files);
    auto result = resultTimesheet(sheet, factor);
    if (!result.ok())
        return report(Status::badInput(toStd(TrainText::tr("%1: %2").arg(sheetFile, QString::fromStdString(result.status().message)))));
    auto needs = sheetInbetweens(sheet, factor, ids, false);
    if (!needs.ok())
        return report(needs.status());
    noteUnknownDrawings(*needs, sheetFile, cut);
    auto names = inbetweenFileNames(*result, ids, sheetFile);
    if (!names.ok())
        return report(names.status());
    const std::filesystem::path out = outFolder.toStdString();
    const std::filesystem::path resultSheetPath = out / std::filesystem::path(sheetFile.toStdString()).filename();
    std::error_code ec;
    if (std::filesystem::equivalent(resultSheetPath, sheetFile.toStdString(), ec))
        return usageError(TrainText::tr("--out %1 would replace the timesheet %2 with the result's; choose another folder")
                              .arg(outFolder, sheetFile));
    std::filesystem::create_directories(out, ec);
    if (ec)
        return report(Status::failure(toStd(TrainText::tr("Cannot create %1: %2").arg(outFolder, QString::fromStdString(ec.message())))));

    int total = 0;
    for (const SheetInbetween &need : needs->inbetweens)
        total += int(need.quarters.size());
    TerminalProgress bar(style);
    FrameProgress progress(bar, TrainText::tr("generate"));
    progress.update(0, total);
    int done = 0;
    int files = 0;
    CancelToken cancel;
    Status status;
    {
        InterruptWatcher watcher([&] { cancel.cancel(); });
        status = makeSheetInbetweens(cut, interpolator, needs->inbetweens, &cancel, [&](size_t item, size_t k, const cv::Mat &image) {
            const SheetInbetween &need = needs->inbetweens[item];
            const auto found = names->find({need.from, need.to, need.quarters[k]});
            if (found != names->end())
                for (const std::string &name : found->second) {
                    Status saved = saveDrawing(out / (name + extension), image);
                    if (!saved.ok())
                        return saved;
                    ++files;
                }
            progress.update(++done, total);
            return Status::success();
        });
    }
    bar.finish();
    if (status.ok())
        status = writeXdts(resultSheetPath, *result);
    if (status.ok())
        printError(TrainText::tr("Wrote %n inbetween(s) and the timesheet %1 to %2", "", files)
                       .arg(QString::fromStdString(resultSheetPath.filename().string()), outFolder));
    return report(status);
}

} // namespace

int runGenerate(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("CUT"), TrainText::tr("Folder of the cut's drawings."));
    const QCommandLineOption model(QStringLiteral("model"), TrainText::tr("Trained model file."), QStringLiteral("FILE"));
    const QCommandLineOption out(QStringLiteral("out"), TrainText::tr("Folder for the result."), QStringLiteral("DIR"));
    const QCommandLineOption factor(QStringLiteral("factor"), TrainText::tr("2 (f+1/2) or 4 (f+1/4, f+1/2, f+3/4); default 4."), QStringLiteral("F"), QStringLiteral("4"));
    const QCommandLineOption format(QStringLiteral("format"), TrainText::tr("png or tif (16 bit); default png."), QStringLiteral("EXT"), QStringLiteral("png"));
    const QCommandLineOption device(QStringLiteral("device"), TrainText::tr("auto, cpu or cuda (default auto)."), QStringLiteral("D"), QStringLiteral("auto"));
    const QCommandLineOption precision(QStringLiteral("precision"), TrainText::tr("fp32 or bf16 (default fp32)."), QStringLiteral("P"), QStringLiteral("fp32"));
    const QCommandLineOption threads(QStringLiteral("threads"), TrainText::tr("Compute threads (default: physical cores)."), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption tile(QStringLiteral("tile"), TrainText::tr("Tile size in pixels for large drawings (default 1024)."), QStringLiteral("PX"), QStringLiteral("1024"));
    const QCommandLineOption progress(QStringLiteral("progress"), TrainText::tr("auto, bar, lines, json or none."), QStringLiteral("STYLE"), QStringLiteral("auto"));
    const QCommandLineOption motionOnly(QStringLiteral("motion-only"),
                                        TrainText::tr("No model: move the drawings along optical flow to each inbetween's place, "
                                                      "as the aligned presets do before their network (seconds, no training)."));
    const QCommandLineOption mode(QStringLiteral("mode"), TrainText::tr("With --motion-only: auto, scan (line drawings) or cel (painted); default auto."),
                                  QStringLiteral("MODE"), QStringLiteral("auto"));
    const QCommandLineOption timesheet(QStringLiteral("timesheet"),
                                       TrainText::tr("Follow this XDTS timesheet: inbetweens only between the drawings it changes between "
                                                     "(never across a hold), or exactly at its ○ marks. Writes each inbetween named as the "
                                                     "result's timesheet names it (1b.png ...) and that timesheet, instead of the ×factor sequence."),
                                       QStringLiteral("FILE"));
    const QCommandLineOption withTimesheet(QStringLiteral("with-timesheet"),
                                           TrainText::tr("Write the ×factor sequence and also the inbetweens this XDTS timesheet needs beyond it "
                                                         "(between drawings its columns jump between, at quarters the factor skips), in extra/, "
                                                         "as the window keeps a result: the folder then opens in the window with that timing."),
                                           QStringLiteral("FILE"));
    parser.addOptions({model, motionOnly, mode, out, factor, timesheet, withTimesheet, format, device, precision, threads, tile, progress});
    if (auto code = parseOrExit(parser, arguments, TrainText::tr("Generate the inbetweens of a cut with a trained model, or from motion alone.")))
        return *code;
    if (parser.positionalArguments().size() != 1)
        return usageError(TrainText::tr("generate needs exactly one CUT folder"));
    if (parser.isSet(model) == parser.isSet(motionOnly) || !parser.isSet(out))
        return usageError(TrainText::tr("generate needs --out DIR and either --model FILE or --motion-only"));
    bool ok = false;
    const int f = parser.value(factor).toInt(&ok);
    if (!ok || (f != 2 && f != 4))
        return usageError(TrainText::tr("--factor must be 2 or 4"));
    const QString ext = parser.value(format).toLower();
    if (ext != QLatin1String("png") && ext != QLatin1String("tif") && ext != QLatin1String("tiff"))
        return usageError(TrainText::tr("--format must be png or tif"));
    const auto style = parseProgressStyle(parser.value(progress));
    if (!style)
        return usageError(TrainText::tr("Unknown progress style '%1'").arg(parser.value(progress)));
    Precision prec = Precision::Float32;
    if (parser.value(precision) == QLatin1String("bf16"))
        prec = Precision::BFloat16;
    else if (parser.value(precision) != QLatin1String("fp32"))
        return usageError(TrainText::tr("--precision must be fp32 or bf16"));
    TilingSettings tiling;
    tiling.tileSize = parser.value(tile).toInt(&ok);
    if (!ok || tiling.tileSize < 64)
        return usageError(TrainText::tr("--tile needs a size of at least 64 pixels"));
    configureThreads(parser.value(threads).toInt());
    auto dev = resolveDevice(parser.value(device).toStdString());
    if (!dev.ok())
        return report(dev.status());

    if (parser.isSet(timesheet) && parser.isSet(withTimesheet))
        return usageError(TrainText::tr("--timesheet and --with-timesheet cannot be used together"));
    const QString sheetFile = parser.isSet(timesheet) ? parser.value(timesheet) : parser.value(withTimesheet);
    std::optional<Timesheet> sheet;
    if (!sheetFile.isEmpty()) {
        auto read = readXdts(sheetFile.toStdString());
        if (!read.ok())
            return report(read.status());
        sheet = std::move(*read);
    }

    std::optional<Checkpoint> checkpoint;
    if (parser.isSet(model)) {
        auto read = Checkpoint::read(parser.value(model).toStdString());
        if (!read.ok())
            return report(read.status());
        checkpoint = std::move(*read);
    }
    auto cut = loadCut(parser.positionalArguments().front().toStdString());
    if (!cut.ok())
        return report(cut.status());
    for (const auto &note : cut->notes)
        printError(QString::fromStdString(note));

    std::unique_ptr<Interpolator> interpolator;
    int pixelBlock = 1;
    if (checkpoint) {
        auto net = checkpoint->restoreModel(*dev);
        if (!net.ok())
            return report(net.status());
        const CheckpointInfo &info = checkpoint->info();
        if (info.imageWidth != cut->size().width || info.imageHeight != cut->size().height)
            printError(TrainText::tr("Note: the model was trained on %1×%2 drawings; this cut is %3×%4")
                           .arg(info.imageWidth).arg(info.imageHeight).arg(cut->size().width).arg(cut->size().height));
        const InferenceOptions inference = InferenceOptions::from(info.settings, info.refinementAccepted);
        interpolator = onPixelGrid(std::make_unique<NetworkInterpolator>(*net, *dev, prec, tiling, inference), cut->drawings, inference,
                                   &pixelBlock);
    } else {
        auto settings = settingsFromOptions(QStringLiteral("aligned"), parser.value(mode), QStringLiteral("fp32"), *cut);
        if (!settings.ok())
            return report(settings.status());
        auto motion = std::make_unique<MotionInterpolator>(MotionInterpolator::forCut(cut->drawings, settings->mode));
        printError(TrainText::tr("From motion alone (%1 mode, no model): %2")
                       .arg(QString::fromLatin1(modeName(motion->mode())), QString::fromStdString(describeMotion(motion->motion(), motion->mode()))));
        const DrawingMode motionMode = motion->mode();
        interpolator = onPixelGrid(std::move(motion), cut->drawings, motionMode, &pixelBlock);
    }
    if (pixelBlock > 1)
        printError(TrainText::tr("The drawings are pixel art enlarged %1×: each inbetween is averaged over its %1×%1 blocks").arg(pixelBlock));
    if (sheet && parser.isSet(timesheet))
        return generateForSheet(*cut, *interpolator, *sheet, sheetFile, f, parser.value(out), "." + ext.toStdString(), *style);

    GenerationRequest request;
    request.factor = f;
    request.outputFolder = parser.value(out).toStdString();
    request.extension = "." + ext.toStdString();

    // --with-timesheet: what the sheet needs beyond the sequence, made first,
    // so that frames.json (written last) still means everything is there.
    std::vector<SheetInbetween> extras;
    if (sheet) {
        auto needs = sheetInbetweens(*sheet, f, DrawingIds(cut->files), true);
        if (!needs.ok())
            return report(Status::badInput(toStd(TrainText::tr("%1: %2").arg(sheetFile, QString::fromStdString(needs.status().message)))));
        noteUnknownDrawings(*needs, sheetFile, *cut);
        extras = std::move(needs->inbetweens);
    }
    int extrasTotal = 0;
    for (const SheetInbetween &need : extras)
        extrasTotal += int(need.quarters.size());
    const int sequenceTotal = int(planFrames(cut->count(), f).size());

    TerminalProgress bar(*style);
    GenerationCallbacks callbacks;
    FrameProgress frameProgress(bar, TrainText::tr("generate"));
    callbacks.onProgress = [&](const GenerationProgress &p) {
        frameProgress.update(extrasTotal + p.framesDone, extrasTotal + p.framesTotal);
    };
    CancelToken cancel;
    Status status;
    int extrasDone = 0;
    {
        InterruptWatcher watcher([&] { cancel.cancel(); });
        if (!extras.empty()) {
            std::error_code ec;
            std::filesystem::remove(request.outputFolder / "frames.json", ec);
            frameProgress.update(0, extrasTotal + sequenceTotal);
            status = makeSheetInbetweens(*cut, *interpolator, extras, &cancel, [&](size_t item, size_t k, const cv::Mat &image) {
                const SheetInbetween &need = extras[item];
                const std::filesystem::path file = resultFileFor(request.outputFolder, f, need.from, need.to, need.quarters[k], request.extension);
                std::error_code dirError;
                std::filesystem::create_directories(file.parent_path(), dirError);
                Status saved = saveDrawing(file, image);
                if (saved.ok())
                    frameProgress.update(++extrasDone, extrasTotal + sequenceTotal);
                return saved;
            });
        }
        if (status.ok())
            status = generateSequence(*cut, *interpolator, request, &cancel, callbacks);
    }
    bar.finish();
    if (status.ok() && extras.empty())
        printError(TrainText::tr("Wrote %1 frames and frames.json to %2").arg(sequenceTotal).arg(parser.value(out)));
    else if (status.ok())
        printError(TrainText::tr("Wrote %1 frames, frames.json and %n inbetween(s) for the timesheet %2 to %3", "", extrasDone)
                       .arg(sequenceTotal).arg(QFileInfo(sheetFile).fileName(), parser.value(out)));
    return report(status);
}

} // namespace ib::cli
