// `inbetween export`: a folder written by `inbetween generate` becomes what
// the next department takes: a numbered PNG or 16-bit TIFF sequence, an
// animated PNG or MP4 preview, and the result's XDTS timesheet.

#include "cli/Commands.h"
#include "cli/CommandSupport.h"
#include "export/Export.h"
#include "generation/Generation.h"
#include "net/Device.h"
#include "timing/Timesheet.h"
#include "timing/Xdts.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QRegularExpression>

#include <cmath>

namespace ib::cli {

namespace {
struct ExportCommandText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

// The result's timing on ones: one column, the cut's drawings "1".."n" and
// the inbetweens named as the studio names them (generatedDrawingName); a
// frame between two identical drawings shows the held drawing, since
// nothing was generated there.
Timesheet sheetOf(const GeneratedSequence &sequence, double fps)
{
    Timesheet sheet;
    sheet.fps = int(std::lround(fps));
    sheet.duration = int(sequence.frames.size());
    Column &column = sheet.addColumn();
    for (size_t i = 0; i < sequence.frames.size(); ++i) {
        const PlannedFrame &planned = sequence.frames[i].planned;
        const std::string from = drawingIdForIndex(planned.source);
        if (!planned.generated() || sequence.frames[i].hold) {
            column.cells[i] = Cell::ofDrawing(from);
            continue;
        }
        Cell &cell = column.cells[i];
        cell = Cell::ofDrawing(generatedDrawingName(from, planned.fraction));
        cell.from = from;
        cell.to = drawingIdForIndex(planned.source + 1);
        cell.fraction = planned.fraction;
    }
    return sheet;
}

} // namespace

int runExport(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("RESULT"), ExportCommandText::tr("Folder written by 'inbetween generate' (with frames.json)."));
    const QCommandLineOption out(QStringLiteral("out"), ExportCommandText::tr("Folder for an image sequence; the file for apng or mp4."), QStringLiteral("DEST"));
    const QCommandLineOption format(QStringLiteral("format"), ExportCommandText::tr("png, tif (16 bit), apng or mp4; default png."), QStringLiteral("F"), QStringLiteral("png"));
    const QCommandLineOption prefix(QStringLiteral("prefix"), ExportCommandText::tr("Image sequence file names: PREFIX_0001.png ... (default frame)."), QStringLiteral("PREFIX"), QStringLiteral("frame"));
    const QCommandLineOption numbering(QStringLiteral("numbering"), ExportCommandText::tr("consecutive (0001, 0002, ...) or position (each frame's place in the result); default consecutive."), QStringLiteral("N"), QStringLiteral("consecutive"));
    const QCommandLineOption frames(QStringLiteral("frames"), ExportCommandText::tr("Only frames A to B of the result, counted from 1 (e.g. 5-20)."), QStringLiteral("A-B"));
    const QCommandLineOption inbetweensOnly(QStringLiteral("inbetweens-only"), ExportCommandText::tr("Leave the cut's own drawings out."));
    const QCommandLineOption fps(QStringLiteral("fps"), ExportCommandText::tr("Frame rate of the timesheet and previews (default 24)."), QStringLiteral("FPS"), QStringLiteral("24"));
    const QCommandLineOption scale(QStringLiteral("scale"), ExportCommandText::tr("apng and mp4: scale of the preview, above 0 up to 1 (default 1)."), QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption xdts(QStringLiteral("xdts"), ExportCommandText::tr("Where to write the result's XDTS timesheet (default: next to the export)."), QStringLiteral("FILE"));
    const QCommandLineOption noXdts(QStringLiteral("no-xdts"), ExportCommandText::tr("Do not write a timesheet."));
    const QCommandLineOption threads(QStringLiteral("threads"), ExportCommandText::tr("Threads for encoding images (default: physical cores)."), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption progress(QStringLiteral("progress"), ExportCommandText::tr("auto, bar, lines, json or none."), QStringLiteral("STYLE"), QStringLiteral("auto"));
    parser.addOptions({out, format, prefix, numbering, frames, inbetweensOnly, fps, scale, xdts, noXdts, threads, progress});
    if (auto code = parseOrExit(parser, arguments, ExportCommandText::tr("Export a generated result as images, a preview and a timesheet.")))
        return *code;
    if (parser.positionalArguments().size() != 1)
        return usageError(ExportCommandText::tr("export needs exactly one RESULT folder"));
    if (!parser.isSet(out))
        return usageError(ExportCommandText::tr("export needs --out DEST"));
    if (parser.isSet(xdts) && parser.isSet(noXdts))
        return usageError(ExportCommandText::tr("--xdts and --no-xdts exclude each other"));
    const auto style = parseProgressStyle(parser.value(progress));
    if (!style)
        return usageError(ExportCommandText::tr("Unknown progress style '%1'").arg(parser.value(progress)));

    ExportSettings settings;
    settings.destination = parser.value(out).toStdString();
    const QString kind = parser.value(format).toLower();
    if (kind == QLatin1String("png") || kind == QLatin1String("tif") || kind == QLatin1String("tiff")) {
        settings.format = ExportFormat::ImageSequence;
        settings.extension = "." + kind.toStdString();
    } else if (kind == QLatin1String("apng")) {
        settings.format = ExportFormat::AnimatedPng;
    } else if (kind == QLatin1String("mp4")) {
        settings.format = ExportFormat::Mp4Video;
    } else {
        return usageError(ExportCommandText::tr("--format must be png, tif, apng or mp4"));
    }
    settings.prefix = parser.value(prefix).toStdString();
    if (parser.value(numbering) == QLatin1String("position"))
        settings.numbering = ExportNumbering::FramePosition;
    else if (parser.value(numbering) != QLatin1String("consecutive"))
        return usageError(ExportCommandText::tr("--numbering must be consecutive or position"));
    if (parser.isSet(frames)) {
        static const QRegularExpression range(QStringLiteral("^\\s*(\\d{1,9})\\s*-\\s*(\\d{1,9})\\s*$"));
        const auto match = range.match(parser.value(frames));
        if (!match.hasMatch() || match.captured(1).toInt() < 1 || match.captured(2).toInt() < match.captured(1).toInt())
            return usageError(ExportCommandText::tr("--frames needs a range A-B of frames counted from 1, such as 5-20"));
        settings.firstFrame = match.captured(1).toInt() - 1;
        settings.lastFrame = match.captured(2).toInt() - 1;
    }
    settings.includeOriginals = !parser.isSet(inbetweensOnly);
    bool ok = false;
    settings.fps = parser.value(fps).toDouble(&ok);
    if (!ok || !std::isfinite(settings.fps) || settings.fps < 1 || settings.fps > 240)
        return usageError(ExportCommandText::tr("--fps needs a frame rate from 1 to 240"));
    settings.previewScale = parser.value(scale).toDouble(&ok);
    if (!ok || !(settings.previewScale > 0 && settings.previewScale <= 1))
        return usageError(ExportCommandText::tr("--scale needs a number above 0 and at most 1"));
    const int threadCount = parser.value(threads).toInt(&ok);
    if (!ok || threadCount < 0)
        return usageError(ExportCommandText::tr("--threads needs a whole number"));
    configureThreads(threadCount);

    auto sequence = readGeneratedSequence(parser.positionalArguments().front().toStdString());
    if (!sequence.ok())
        return report(sequence.status());
    std::vector<ExportFrame> exportFrameList;
    exportFrameList.reserve(sequence->frames.size());
    for (const GeneratedFrame &frame : sequence->frames)
        exportFrameList.push_back(ExportFrame::fromFile(frame.file, frame.planned.generated()));

    std::filesystem::path xdtsPath;
    if (parser.isSet(xdts))
        xdtsPath = parser.value(xdts).toStdString();
    else if (!parser.isSet(noXdts))
        xdtsPath = settings.format == ExportFormat::ImageSequence
            ? settings.destination / (settings.prefix.empty() ? std::string("frames.xdts") : settings.prefix + ".xdts")
            : std::filesystem::path(settings.destination).replace_extension(".xdts");
    const Timesheet sheet = sheetOf(*sequence, settings.fps);

    TerminalProgress bar(*style);
    ExportCallbacks callbacks;
    FrameProgress frameProgress(bar, ExportCommandText::tr("export"));
    callbacks.onProgress = [&](const ExportProgress &p) { frameProgress.update(p.framesDone, p.framesTotal); };
    CancelToken cancel;
    Result<ExportSummary> summary = Status::failure({});
    {
        InterruptWatcher watcher([&] { cancel.cancel(); });
        summary = exportFrames(exportFrameList, settings, callbacks, &cancel);
    }
    bar.finish();
    if (!summary.ok())
        return report(summary.status());
    // The timesheet goes with a complete export only; an interrupt after
    // the images leaves the images and no sheet that might be stale.
    if (!xdtsPath.empty()) {
        if (interrupted())
            return report(Status::cancelled(ExportCommandText::tr("Export cancelled before the timesheet was written; the images are complete").toStdString()));
        const Status written = writeXdts(xdtsPath, sheet);
        if (!written.ok())
            return report(written);
    }
    printError(ExportCommandText::tr("Exported %n frame(s) to %1", "", summary->frameCount).arg(parser.value(out)));
    if (!xdtsPath.empty())
        printError(ExportCommandText::tr("Timesheet: %1").arg(displayPath(xdtsPath)));
    return 0;
}

} // namespace ib::cli
