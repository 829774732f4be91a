#pragma once
// Exporting a generated result: an image sequence (PNG or TIFF), a preview
// video (MP4), an animated PNG or an animated GIF.
//
// Every export writes temporary files first next to the destination
// ("<name>.part"; for MP4 "<stem>.part.mp4", as FFmpeg picks the container
// from the extension) and renames them over the real names only when
// everything has been written (an MP4 is also read back and its frames
// counted first, since OpenCV's writer reports no I/O errors). A failure (a
// full disk, an unreadable drawing, a cancel) removes the temporary files
// and leaves the files of an earlier export as they were. The renames need
// no disk space, so a full disk cannot interrupt them; after them, stale
// numbered frames may be removed (ExportSettings::removeStaleFrames).
//
// Thread-safety: exportFrames() is reentrant and meant for a worker thread;
// callbacks run on that thread. Two exports to the same destination at the
// same time are not supported. The default file system is stateless and may
// be shared.
//
// (The XDTS timesheet of the result is written by core/timing.)

#include "generation/Generation.h"
#include "io/Cut.h"
#include "timing/DrawingIds.h"
#include "timing/Timesheet.h"
#include "util/CancelToken.h"
#include "util/Status.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ib {

// One frame of the result, in playback order.
struct ExportFrame {
    cv::Mat image;                // CV_32FC3 RGB [0,1]; when empty, `path` is loaded
    std::filesystem::path path;   // a drawing file (any format loadDrawing reads)
    bool generated = false;       // false: one of the cut's own drawings
    // The drawing the timesheet names here ("3", "3b"); empty for an empty
    // cell and where no sheet names it. ExportNumbering::DrawingName files
    // are named after it.
    std::string drawing;

    static ExportFrame fromImage(cv::Mat image, bool generated, std::string drawing = {})
    {
        return {std::move(image), {}, generated, std::move(drawing)};
    }
    static ExportFrame fromFile(std::filesystem::path path, bool generated, std::string drawing = {})
    {
        return {{}, std::move(path), generated, std::move(drawing)};
    }
};

// The frames of a folder written by generateSequence() (0001.png ... in the
// order of `plan`).
std::vector<ExportFrame> framesFromGeneratedFolder(const std::filesystem::path &folder,
                                                   const std::vector<PlannedFrame> &plan,
                                                   const std::string &extension = ".png");

// The frames one column of a timesheet shows, for export: the cut's own
// drawings, inbetweens from a result folder kept as resultFileFor()
// (generation/SheetGeneration.h) keeps them, paper white for an empty cell.
// perFrame: one frame per frame of the sheet (holds repeated); otherwise
// one per exposure, each drawing once where it starts, empty cells left
// out. Fails, naming the frame and the drawing, where a cell names a
// drawing the cut lacks or an inbetween whose file is not there yet.
Result<std::vector<ExportFrame>> framesOfSheetColumn(const Cut &cut, const DrawingIds &ids, const Column &column, int duration,
                                                     const std::filesystem::path &resultFolder, int factor, bool perFrame);

enum class ExportFormat {
    ImageSequence,  // <prefix>_0001.png ... in a folder
    Mp4Video,       // one .mp4 file (MPEG-4 part 2, fourcc mp4v, through OpenCV/FFmpeg)
    AnimatedPng,    // one .png file (APNG, loops forever; plain viewers show frame 1)
    AnimatedGif,    // one .gif file (loops forever; 256 colours a frame, for sharing a preview; export/Gif.h)
};

enum class ExportNumbering {
    Consecutive,    // 0001, 0002, ... in the order written (what sequence importers expect)
    FramePosition,  // the frame's position in the whole result, so gaps show what was left out
    // Each drawing once, named as the timesheet names it (<prefix>_0003.png,
    // <prefix>_0003b.png for cell "3b"): the folder of cels an XDTS of the
    // same column refers to, as paint and compositing departments load it
    // (with the column's name as prefix, A_0003.png). Frames no cell names
    // (empty cells) are left out.
    DrawingName,
};

struct ExportSettings {
    ExportFormat format = ExportFormat::ImageSequence;
    // ImageSequence: the folder (created if missing). Video / APNG: the file.
    std::filesystem::path destination;

    // Image sequence.
    std::string prefix = "frame";       // files are <prefix>_0001<extension>
    std::string extension = ".png";     // ".png" (8 bit) or ".tif"/".tiff" (16 bit)
    ExportNumbering numbering = ExportNumbering::Consecutive;
    int digits = 4;                     // at least; more when the numbers need them
    // After a successful export, remove <prefix>_NNNN<extension> files (and
    // <prefix>_NNNNb<extension>, a drawing's name with a letter) left from
    // an earlier, longer export into the same folder, so the folder holds
    // exactly this sequence. Other files are never touched.
    bool removeStaleFrames = true;

    // Which frames: a range of the result in playback order (0-based,
    // inclusive; lastFrame −1 = to the end), then originals dropped or not.
    int firstFrame = 0;
    int lastFrame = -1;
    bool includeOriginals = true;

    // Image sequence and APNG: white paper written as transparency
    // (whitePaperToAlpha), for line art laid over colour or a background.
    // An MP4 has no alpha and a GIF only on/off transparency: they refuse it.
    bool transparentPaper = false;

    // Video, APNG and GIF.
    double fps = 24.0;
    double previewScale = 1.0;          // (0, 1]: smaller previews of large scans
};

struct ExportProgress {
    int framesDone = 0;
    int framesTotal = 0;
};

struct ExportCallbacks {
    std::function<void(const ExportProgress &)> onProgress;
};

struct ExportSummary {
    std::vector<std::filesystem::path> files;  // the files written, in order
    int frameCount = 0;                        // frames exported
};

// The file operations an export performs. The default writes to disk;
// tests substitute one that fails to check that nothing is left broken.
class ExportFileSystem {
public:
    virtual ~ExportFileSystem() = default;
    // Writes a whole file at `path` (always a temporary name) and flushes it.
    virtual Status writeFile(const std::filesystem::path &path, const std::vector<unsigned char> &bytes);
    // Replaces `to` by `from` (same folder, atomic).
    virtual Status rename(const std::filesystem::path &from, const std::filesystem::path &to);
    // Best effort: removes a temporary or stale file.
    virtual void remove(const std::filesystem::path &path);
};

// The names an image-sequence export would write (for "replace these
// files?" prompts), or the single destination for video / APNG. Empty when
// the settings are invalid.
std::vector<std::filesystem::path> plannedExportFiles(const std::vector<ExportFrame> &frames,
                                                      const ExportSettings &settings);

// White paper made transparent, as colour-to-alpha against white (GIMP's
// Color to Alpha): alpha = max over the channels of 1 − c, and each channel
// (c − 1)/alpha + 1. Laid back over white it is the drawing again, so
// antialiased edges keep their darkness and a red or blue line its colour;
// a pale fill becomes partly transparent, which is why it is meant for line
// art. CV_32FC3 RGB in [0,1] in, CV_32FC4 RGBA out.
cv::Mat whitePaperToAlpha(const cv::Mat &rgb);

// <prefix>_<number, zero-padded to `digits`><extension>
std::string sequenceFileName(const std::string &prefix, int number, int digits, const std::string &extension);

// <prefix>_<drawing><extension>, the drawing's leading number zero-padded
// to `digits` ("3b" → A_0003b.png). Empty when the name is not one a file
// may carry as it is (only letters, digits, '-' and '_' are taken).
std::string drawingFileName(const std::string &prefix, const std::string &drawing, int digits, const std::string &extension);

// Whether this build's OpenCV can write MP4 (mp4v); `why` gets the reason
// when it cannot. Tries a tiny file in the temporary folder.
bool mp4ExportAvailable(std::string *why = nullptr);

// Runs one export. `fileSystem` null = the real disk. Returns what was
// written, or why nothing was (the message names the file and the problem).
Result<ExportSummary> exportFrames(const std::vector<ExportFrame> &frames, const ExportSettings &settings,
                                   const ExportCallbacks &callbacks = {}, const CancelToken *cancel = nullptr,
                                   ExportFileSystem *fileSystem = nullptr);

} // namespace ib
