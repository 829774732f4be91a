// `inbetween export`: a folder written by `inbetween generate`, or a cut's
// project file (from the window or the farm), becomes what the next
// department takes: a numbered PNG or 16-bit TIFF sequence, an animated PNG,
// GIF or MP4 preview, and the result's XDTS timesheet.

#include "cli/Commands.h"
#include "cli/CommandSupport.h"
#include "export/Export.h"
#include "generation/Generation.h"
#include "io/Cut.h"
#include "net/Device.h"
#include "project/Project.h"
#include "timing/Timesheet.h"
#include "timing/Xdts.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QRegularExpression>

#include <cmath>

namespace ib::cli {

namespace {
struct ExportCommandText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

// The result's timing on ones: one column, the cut's drawings under the
// ids their files give them (DrawingIds: A0001, A0003 → "1", "3"), and the
// inbetweens named as the studio names them (generatedDrawingName); a
// frame between two identical drawings shows the held drawing, since
// nothing was generated there.
Timesheet sheetOf(const GeneratedSequence &sequence, double fps)
{
    // frames.json names the drawing each frame follows; every drawing is
    // the source of its own frame.
    std::vector<std::filesystem::path> drawingFiles(size_t(std::max(0, sequence.drawingCount)));
    for (const GeneratedFrame &frame : sequence.frames)
        if (!frame.planned.generated() && frame.planned.source >= 0 && frame.planned.source < sequence.drawingCount)
            drawingFiles[size_t(frame.planned.source)] = frame.sourceFile;
    const bool named = std::none_of(drawingFiles.begin(), drawingFiles.end(), [](const auto &f) { return f.empty(); });
    const DrawingIds ids(named ? drawingFiles : std::vector<std::filesystem::path>{});
    auto idOf = [&](int index) { return named ? ids.idFor(index) : drawingIdForIndex(index); };

    Timesheet sheet;
    sheet.fps = int(std::lround(fps));
    sheet.duration = int(sequence.frames.size());
    Column &column = sheet.addColumn();
    for (size_t i = 0; i < sequence.frames.size(); ++i) {
        const PlannedFrame &planned = sequence.frames[i].planned;
        const std::string from = idOf(planned.source);
        if (!planned.generated() || sequence.frames[i].hold) {
            column.cells[i] = Cell::ofDrawing(from);
            continue;
        }
        Cell &cell = column.cells[i];
        cell = Cell::ofDrawing(generatedDrawingName(from, planned.fraction));
        cell.from = from;
        cell.to = idOf(planned.source + 1);
        cell.fraction = planned.fraction;
    }
    return sheet;
}

// What a project exports: its result's timing (the window's rule, see
// openingTiming()) and the frames one column of it shows.
struct ProjectExport {
    Timesheet sheet;
    std::vector<ExportFrame> frames;
};

Result<ProjectExport> exportOfProject(const std::filesystem::path &file, int columnNumber, bool perFrame)
{
    auto loaded = loadWithFallback(file);
    if (!loaded.ok())
        return loaded.status();
    if (loaded->fromBackup)
        printError(QString::fromStdString(loaded->notice));
    const Project &project = loaded->project;
    if (project.generatedFolder.empty())
        return Status::badInput(toStd(ExportCommandText::tr("%1: nothing has been generated for this cut yet").arg(displayPath(file))));
    auto cut = loadCut(project.cutFolder);
    if (!cut.ok())
        return cut.status();
    // A batch export must not fall back to other timing unseen, as the
    // window may (with a note): a sheet it cannot read stops it.
    OpeningTiming timing = openingTiming(&project, project.cutFolder);
    if (!timing.notes.empty())
        return Status::badInput(timing.notes.front());
    const Timesheet sheet = timing.sheet ? *timing.sheet : Timesheet::onRhythm(DrawingIds(cut->files), 1);
    auto result = resultTimesheet(sheet, project.generatedFactor);
    if (!result.ok())
        return Status::badInput(toStd(ExportCommandText::tr("%1: %2").arg(displayPath(file), QString::fromStdString(result.status().message))));
    if (columnNumber < 1 || columnNumber > int(result->columns.size()))
        return Status::usage(toStd(ExportCommandText::tr("--column %1: the timesheet of %2 has %n column(s)", "", int(result->columns.size()))
                                       .arg(columnNumber).arg(displayPath(file))));
    auto frames = framesOfSheetColumn(*cut, DrawingIds(cut->files), result->columns[size_t(columnNumber - 1)], result->duration,
                                      project.generatedFolder, project.generatedFactor, perFrame);
    if (!frames.ok())
        return Status::badInput(toStd(ExportCommandText::tr("%1: %2").arg(displayPath(file), QString::fromStdString(frames.status().message))));
    return ProjectExport{std::move(*result), std::move(*frames)};
}

} // namespace

int runExport(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("RESULT"), ExportCommandText::tr("Folder written by 'inbetween generate' (with frames.json), or a cut's project file (.ibproj) to export as its timesheet times it."));
    const QCommandLineOption out(QStringLiteral("out"), ExportCommandText::tr("Folder for an image sequence; the file for apng, gif or mp4."), QStringLiteral("DEST"));
    const QCommandLineOption format(QStringLiteral("format"), ExportCommandText::tr("png, tif (16 bit), apng, gif (256 colours a frame) or mp4; default png."), QStringLiteral("F"), QStringLiteral("png"));
    const QCommandLineOption prefix(QStringLiteral("prefix"), ExportCommandText::tr("Image sequence file names: PREFIX_0001.png ... (default frame; with --numbering drawing the column's name)."), QStringLiteral("PREFIX"), QStringLiteral("frame"));
    const QCommandLineOption numbering(QStringLiteral("numbering"), ExportCommandText::tr("consecutive (0001, 0002, ...), position (each frame's place in the result) or drawing (each drawing once, named as the timesheet names it: A_0003.png, A_0003b.png); default consecutive."), QStringLiteral("N"), QStringLiteral("consecutive"));
    const QCommandLineOption frames(QStringLiteral("frames"), ExportCommandText::tr("Only frames A to B of the result, counted from 1 (e.g. 5-20)."), QStringLiteral("A-B"));
    const QCommandLineOption inbetweensOnly(QStringLiteral("inbetweens-only"), ExportCommandText::tr("Leave the cut's own drawings out."));
    const QCommandLineOption fps(QStringLiteral("fps"), ExportCommandText::tr("Frame rate of the timesheet and previews (default 24)."), QStringLiteral("FPS"), QStringLiteral("24"));
    const QCommandLineOption scale(QStringLiteral("scale"), ExportCommandText::tr("apng, gif and mp4: scale of the preview, above 0 up to 1 (default 1)."), QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption xdts(QStringLiteral("xdts"), ExportCommandText::tr("Where to write the result's XDTS timesheet (default: next to the export)."), QStringLiteral("FILE"));
    const QCommandLineOption noXdts(QStringLiteral("no-xdts"), ExportCommandText::tr("Do not write a timesheet."));
    const QCommandLineOption threads(QStringLiteral("threads"), ExportCommandText::tr("Threads for encoding images (default: physical cores)."), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption progress(QStringLiteral("progress"), ExportCommandText::tr("auto, bar, lines, json or none."), QStringLiteral("STYLE"), QStringLiteral("auto"));
    const QCommandLineOption perDrawing(QStringLiteral("per-drawing"), ExportCommandText::tr("With a project: one file per drawing where it starts, instead of one per frame (holds repeated)."));
    const QCommandLineOption column(QStringLiteral("column"), ExportCommandText::tr("With a project: the timesheet column to export, counted from 1 (default 1)."), QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption transparentPaper(QStringLiteral("transparent-paper"), ExportCommandText::tr("png, tif and apng: white paper as transparency, for line art over colour (pale paint turns partly transparent too)."));
    parser.addOptions({out, format, prefix, numbering, frames, inbetweensOnly, transparentPaper, fps, scale, xdts, noXdts, perDrawing, column, threads, progress});
    if (auto code = parseOrExit(parser, arguments, ExportCommandText::tr("Export a generated result as images, a preview and a timesheet.")))
        return *code;
    if (parser.positionalArguments().size() != 1)
        return usageError(ExportCommandText::tr("export needs exactly one RESULT folder or project file"));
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
    } else if (kind == QLatin1String("gif")) {
        settings.format = ExportFormat::AnimatedGif;
    } else if (kind == QLatin1String("mp4")) {
        settings.format = ExportFormat::Mp4Video;
    } else {
        return usageError(ExportCommandText::tr("--format must be png, tif, apng, gif or mp4"));
    }
    settings.prefix = parser.value(prefix).toStdString();
    if (parser.value(numbering) == QLatin1String("position"))
        settings.numbering = ExportNumbering::FramePosition;
    else if (parser.value(numbering) == QLatin1String("drawing"))
        settings.numbering = ExportNumbering::DrawingName;
    else if (parser.value(numbering) != QLatin1String("consecutive"))
        return usageError(ExportCommandText::tr("--numbering must be consecutive, position or drawing"));
    if (parser.isSet(frames)) {
        static const QRegularExpression range(QStringLiteral("^\\s*(\\d{1,9})\\s*-\\s*(\\d{1,9})\\s*$"));
        const auto match = range.match(parser.value(frames));
        if (!match.hasMatch() || match.captured(1).toInt() < 1 || match.captured(2).toInt() < match.captured(1).toInt())
            return usageError(ExportCommandText::tr("--frames needs a range A-B of frames counted from 1, such as 5-20"));
        settings.firstFrame = match.captured(1).toInt() - 1;
        settings.lastFrame = match.captured(2).toInt() - 1;
    }
    settings.includeOriginals = !parser.isSet(inbetweensOnly);
    settings.transparentPaper = parser.isSet(transparentPaper);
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

    const QString resultArgument = parser.positionalArguments().front();
    const bool fromProject = QFileInfo(resultArgument).isFile();
    if (!fromProject && (parser.isSet(perDrawing) || parser.isSet(column)))
        return usageError(ExportCommandText::tr("--per-drawing and --column need a project file (.ibproj) as RESULT"));
    std::vector<ExportFrame> exportFrameList;
    Timesheet sheet;
    if (fromProject) {
        const int columnNumber = parser.value(column).toInt(&ok);
        if (!ok)
            return usageError(ExportCommandText::tr("--column needs a whole number"));
        auto project = exportOfProject(resultArgument.toStdString(), columnNumber, !parser.isSet(perDrawing));
        if (!project.ok())
            return report(project.status());
        exportFrameList = std::move(project->frames);
        sheet = std::move(project->sheet);
        // The sheet's own rate unless --fps says otherwise.
        if (parser.isSet(fps))
            sheet.fps = int(std::lround(settings.fps));
        else if (sheet.fps > 0)
            settings.fps = sheet.fps;
    } else {
        auto sequence = readGeneratedSequence(resultArgument.toStdString());
        if (!sequence.ok())
            return report(sequence.status());
        sheet = sheetOf(*sequence, settings.fps);
        exportFrameList.reserve(sequence->frames.size());
        for (size_t i = 0; i < sequence->frames.size(); ++i) {
            const GeneratedFrame &frame = sequence->frames[i];
            exportFrameList.push_back(ExportFrame::fromFile(frame.file, frame.planned.generated(), sheet.columns.front().cells[i].drawing));
        }
    }
    // Cels named after their drawings belong to a column: the files carry
    // its name (A_0003.png), as the XDTS names the column, unless --prefix
    // says otherwise.
    if (settings.numbering == ExportNumbering::DrawingName && !parser.isSet(prefix) && !sheet.columns.empty()) {
        const int columnIndex = fromProject ? std::clamp(parser.value(column).toInt() - 1, 0, int(sheet.columns.size()) - 1) : 0;
        settings.prefix = sheet.columns[size_t(columnIndex)].name;
    }

    std::filesystem::path xdtsPath;
    if (parser.isSet(xdts))
        xdtsPath = parser.value(xdts).toStdString();
    else if (!parser.isSet(noXdts))
        xdtsPath = settings.format == ExportFormat::ImageSequence
            ? settings.destination / (settings.prefix.empty() ? std::string("frames.xdts") : settings.prefix + ".xdts")
            : std::filesystem::path(settings.destination).replace_extension(".xdts");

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
