#include "export/Export.h"
#include "export/Gif.h"
#include "generation/SheetGeneration.h"
#include "io/AtomicFile.h"
#include "io/ImageIo.h"
#include "util/Text.h"

#include <QCoreApplication>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <optional>
#include <set>
#include <unistd.h>

namespace ib {

namespace {

struct ExportText {
    Q_DECLARE_TR_FUNCTIONS(Export)
};

QString errnoText(int err) { return QString::fromLocal8Bit(std::strerror(err)); }

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// ---------------------------------------------------------------------------
// Choosing the frames.

struct Selected {
    int position;          // index in the whole result (playback order)
    int number;            // the number in its file name (image sequences)
    std::string drawing;   // ExportNumbering::DrawingName: the name it is written under
};

bool namesDrawings(const ExportSettings &s)
{
    return s.format == ExportFormat::ImageSequence && s.numbering == ExportNumbering::DrawingName;
}

// The number a drawing's name starts with ("12b" → 12), 0 when none.
int leadingNumber(const std::string &drawing)
{
    int value = 0;
    for (size_t i = 0; i < drawing.size() && i < 9 && std::isdigit(static_cast<unsigned char>(drawing[i])); ++i)
        value = value * 10 + (drawing[i] - '0');
    return value;
}

Result<std::vector<Selected>> selectFrames(const std::vector<ExportFrame> &frames, const ExportSettings &s)
{
    const int n = int(frames.size());
    if (n == 0)
        return Status::usage(toStd(ExportText::tr("Nothing to export: the result has no frames.")));
    const int first = s.firstFrame;
    const int last = s.lastFrame < 0 ? n - 1 : s.lastFrame;
    if (first < 0 || first >= n || last >= n || last < first) {
        // Frames are counted from 1 in everything the user sees.
        return Status::usage(toStd(ExportText::tr("The frame range %1–%2 is not within the result's frames 1–%3.")
                                       .arg(first + 1)
                                       .arg(last + 1)
                                       .arg(n)));
    }
    std::vector<Selected> out;
    std::set<std::string> named;
    for (int i = first; i <= last; ++i) {
        const ExportFrame &frame = frames[size_t(i)];
        if (!s.includeOriginals && !frame.generated)
            continue;
        if (namesDrawings(s)) {
            // Each drawing once, where the sheet first shows it; a repeat
            // (a hold, a cycle) is the same file.
            if (frame.drawing.empty() || !named.insert(frame.drawing).second)
                continue;
            if (drawingFileName(s.prefix, frame.drawing, 1, s.extension).empty()) {
                return Status::usage(toStd(ExportText::tr("Frame %1 shows drawing “%2”, whose name cannot be a file name; "
                                                          "number the files instead.")
                                               .arg(i + 1)
                                               .arg(QString::fromStdString(frame.drawing))));
            }
            out.push_back({i, leadingNumber(frame.drawing), frame.drawing});
            continue;
        }
        const int number = s.numbering == ExportNumbering::FramePosition ? i + 1 : int(out.size()) + 1;
        out.push_back({i, number, {}});
    }
    if (out.empty() && namesDrawings(s)) {
        return Status::usage(toStd(ExportText::tr("Nothing to export: no cell of frames %1–%2 names a drawing.")
                                       .arg(first + 1)
                                       .arg(last + 1)));
    }
    if (out.empty()) {
        return Status::usage(toStd(ExportText::tr("Nothing to export: frames %1–%2 are all original drawings and "
                                                  "originals are left out.")
                                       .arg(first + 1)
                                       .arg(last + 1)));
    }
    return out;
}

int digitsFor(int largestNumber, int minimum)
{
    int d = 1;
    for (int v = std::max(1, largestNumber); v >= 10; v /= 10)
        ++d;
    return std::max(d, std::clamp(minimum, 1, 9));
}

// Digits of the numbers in an image sequence's names: enough for the
// largest, and at least what the settings ask.
int sequenceDigits(const std::vector<Selected> &selected, const ExportSettings &s)
{
    int largest = 1;
    for (const Selected &sel : selected)
        largest = std::max(largest, sel.number);
    return digitsFor(largest, s.digits);
}

std::string fileNameOf(const Selected &sel, const ExportSettings &s, int digits)
{
    return namesDrawings(s) ? drawingFileName(s.prefix, sel.drawing, digits, s.extension)
                            : sequenceFileName(s.prefix, sel.number, digits, s.extension);
}

bool isSequenceExtension(const std::string &ext)
{
    const std::string e = lower(ext);
    return e == ".png" || e == ".tif" || e == ".tiff";
}

Status validate(const ExportSettings &s)
{
    if (s.destination.empty())
        return Status::usage(toStd(ExportText::tr("No destination was given for the export.")));
    switch (s.format) {
    case ExportFormat::ImageSequence:
        if (!isSequenceExtension(s.extension)) {
            return Status::usage(toStd(ExportText::tr("An image sequence is written as PNG or TIFF, not as “%1”.")
                                           .arg(QString::fromStdString(s.extension))));
        }
        if (s.prefix.find('/') != std::string::npos || s.prefix.find('\\') != std::string::npos
            || s.prefix == "." || s.prefix == "..") {
            return Status::usage(toStd(ExportText::tr("The file name prefix “%1” may not contain a folder.")
                                           .arg(QString::fromStdString(s.prefix))));
        }
        break;
    case ExportFormat::Mp4Video:
    case ExportFormat::AnimatedPng:
    case ExportFormat::AnimatedGif:
        if (s.format == ExportFormat::Mp4Video && s.transparentPaper)
            return Status::usage(toStd(ExportText::tr("An MP4 video cannot have transparent paper; export PNG, TIFF or APNG.")));
        if (s.format == ExportFormat::AnimatedGif && s.transparentPaper)
            return Status::usage(toStd(ExportText::tr("A GIF has no partial transparency, so it cannot have transparent "
                                                      "paper; export PNG, TIFF or APNG.")));
        if (!(s.fps > 0 && s.fps <= 1000)) {
            return Status::usage(toStd(ExportText::tr("The frame rate must be between 0 and 1000 frames per second, "
                                                      "not %1.").arg(s.fps)));
        }
        if (!(s.previewScale > 0 && s.previewScale <= 1)) {
            return Status::usage(toStd(ExportText::tr("The preview scale must be more than 0 and at most 1, not %1.")
                                           .arg(s.previewScale)));
        }
        if (std::filesystem::is_directory(s.destination)) {
            return Status::usage(toStd(ExportText::tr("%1 is a folder; give the name of the file to write.")
                                           .arg(displayPath(s.destination))));
        }
        break;
    }
    return Status::success();
}

// ---------------------------------------------------------------------------
// Pixels.

Result<cv::Mat> frameImage(const ExportFrame &f, int position)
{
    if (!f.image.empty()) {
        if (f.image.type() == CV_32FC3)
            return f.image;
        cv::Mat m = f.image;
        if (m.depth() != CV_32F) {
            const double scale = m.depth() == CV_16U ? 1.0 / 65535.0 : m.depth() == CV_8U ? 1.0 / 255.0 : 1.0;
            m.convertTo(m, CV_32F, scale);
        }
        if (m.channels() == 1)
            cv::cvtColor(m, m, cv::COLOR_GRAY2RGB);
        if (m.channels() != 3) {
            return Status::failure(toStd(ExportText::tr("Frame %1 is not an RGB drawing (%2 channels).")
                                             .arg(position + 1)
                                             .arg(f.image.channels())));
        }
        return m;
    }
    if (f.path.empty())
        return Status::failure(toStd(ExportText::tr("Frame %1 has neither pixels nor a file.").arg(position + 1)));
    return loadDrawing(f.path);
}

// 8-bit BGR (BGRA from RGBA) for OpenCV's encoders, scaled for previews.
cv::Mat toBgr8(const cv::Mat &rgb, double scale)
{
    cv::Mat m = rgb;
    if (scale < 1.0) {
        const cv::Size size(std::max(1, int(std::lround(rgb.cols * scale))), std::max(1, int(std::lround(rgb.rows * scale))));
        cv::resize(rgb, m, size, 0, 0, cv::INTER_AREA);
    }
    cv::Mat bgr;
    cv::cvtColor(m, bgr, m.channels() == 4 ? cv::COLOR_RGBA2BGRA : cv::COLOR_RGB2BGR);
    cv::Mat out;
    bgr.convertTo(out, CV_8U, 255.0);
    return out;
}

bool cancelled(const CancelToken *cancel) { return cancel && cancel->cancelled(); }

Status cancelledStatus() { return Status::cancelled(toStd(ExportText::tr("Export cancelled; earlier files are unchanged."))); }

void report(const ExportCallbacks &cb, int done, int total)
{
    if (cb.onProgress)
        cb.onProgress({done, total});
}

std::filesystem::path videoTemporaryFor(const std::filesystem::path &dest)
{
    // FFmpeg picks the container from the extension, so it must stay last.
    std::filesystem::path tmp = dest;
    tmp.replace_filename(dest.stem().string() + ".part" + dest.extension().string());
    return tmp;
}

// ---------------------------------------------------------------------------
// PNG chunks.

const std::array<std::uint32_t, 256> &crcTable()
{
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k)
                c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    return table;
}

std::uint32_t crc32(const unsigned char *data, size_t size, std::uint32_t crc = 0)
{
    const auto &t = crcTable();
    crc = ~crc;
    for (size_t i = 0; i < size; ++i)
        crc = t[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
    return ~crc;
}

void putU32(std::vector<unsigned char> &out, std::uint32_t v)
{
    out.push_back((unsigned char)(v >> 24));
    out.push_back((unsigned char)(v >> 16));
    out.push_back((unsigned char)(v >> 8));
    out.push_back((unsigned char)v);
}

void putU16(std::vector<unsigned char> &out, std::uint16_t v)
{
    out.push_back((unsigned char)(v >> 8));
    out.push_back((unsigned char)v);
}

std::uint32_t getU32(const unsigned char *p)
{
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

void putChunk(std::vector<unsigned char> &out, const char type[4], const unsigned char *data, size_t size)
{
    putU32(out, std::uint32_t(size));
    const size_t typeAt = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + size);
    putU32(out, crc32(out.data() + typeAt, size + 4));
}

const unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

struct EncodedPng {
    std::vector<unsigned char> ihdr;  // 13 bytes
    std::vector<unsigned char> idat;  // the zlib stream, all IDAT chunks joined
};

// Splits a PNG from cv::imencode into its header and image data.
bool splitPng(const std::vector<unsigned char> &png, EncodedPng &out)
{
    if (png.size() < 8 || std::memcmp(png.data(), kPngSignature, 8) != 0)
        return false;
    size_t at = 8;
    while (at + 12 <= png.size()) {
        const std::uint32_t len = getU32(&png[at]);
        if (len > png.size() - at - 12)
            return false;
        const char *type = reinterpret_cast<const char *>(&png[at + 4]);
        const unsigned char *data = &png[at + 8];
        if (std::memcmp(type, "IHDR", 4) == 0)
            out.ihdr.assign(data, data + len);
        else if (std::memcmp(type, "IDAT", 4) == 0)
            out.idat.insert(out.idat.end(), data, data + len);
        else if (std::memcmp(type, "IEND", 4) == 0)
            break;
        at += 12 + len;
    }
    return out.ihdr.size() == 13 && !out.idat.empty();
}

// The frame delay as the APNG fraction num/den of a second (both 16 bit).
void frameDelay(double fps, std::uint16_t &num, std::uint16_t &den)
{
    const double rounded = std::round(fps);
    if (std::abs(fps - rounded) < 1e-9 && rounded >= 1 && rounded <= 65535) {
        num = 1;
        den = std::uint16_t(rounded);
        return;
    }
    // 23.976 → 100/2398: a hundredth of a frame is below what any player keeps.
    num = 100;
    den = std::uint16_t(std::clamp(std::lround(fps * 100.0), 1L, 65535L));
}

// Chunks of at most this size: some decoders dislike huge ones.
constexpr size_t kMaxChunkData = 1 << 20;

// ---------------------------------------------------------------------------
// The three exports.

struct Job {
    const std::vector<ExportFrame> &frames;
    const ExportSettings &settings;
    const ExportCallbacks &callbacks;
    const CancelToken *cancel;
    ExportFileSystem &fs;
    std::vector<Selected> selected;
};

Result<ExportSummary> exportSequence(Job &job)
{
    const ExportSettings &s = job.settings;
    const std::filesystem::path &folder = s.destination;
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec || !std::filesystem::is_directory(folder)) {
        const QString why = ec ? QString::fromLocal8Bit(ec.message().c_str())
                               : ExportText::tr("a file of that name is in the way");
        return Status::failure(toStd(ExportText::tr("Cannot create the folder %1: %2").arg(displayPath(folder), why)));
    }
    const int digits = sequenceDigits(job.selected, s);
    const int total = int(job.selected.size());
    std::vector<std::filesystem::path> finals, temps;
    auto cleanUp = [&] {
        for (const auto &t : temps)
            job.fs.remove(t);
    };

    report(job.callbacks, 0, total);
    for (const Selected &sel : job.selected) {
        if (cancelled(job.cancel)) {
            cleanUp();
            return cancelledStatus();
        }
        const std::filesystem::path final = folder / fileNameOf(sel, s, digits);
        auto image = frameImage(job.frames[size_t(sel.position)], sel.position);
        if (!image.ok()) {
            cleanUp();
            return image.status();
        }
        auto bytes = encodeDrawing(s.transparentPaper ? whitePaperToAlpha(*image) : *image, lower(s.extension));
        if (!bytes.ok()) {
            cleanUp();
            return bytes.status();
        }
        const std::filesystem::path temp = temporarySiblingFor(final);
        temps.push_back(temp); // removed on failure even if partly written
        const Status w = job.fs.writeFile(temp, *bytes);
        if (!w.ok()) {
            cleanUp();
            return Status::failure(toStd(ExportText::tr("The export stopped: %1 could not be written (%2). Earlier "
                                                        "files are unchanged.")
                                             .arg(displayPath(final), QString::fromStdString(w.message))));
        }
        finals.push_back(final);
        report(job.callbacks, int(finals.size()), total);
    }
    if (cancelled(job.cancel)) {
        cleanUp();
        return cancelledStatus();
    }
    // Commit. Renames within one folder need no space; if one still fails
    // (permissions changed underneath us) say exactly how far it got.
    for (size_t i = 0; i < finals.size(); ++i) {
        const Status r = job.fs.rename(temps[i], finals[i]);
        if (!r.ok()) {
            for (size_t j = i; j < temps.size(); ++j)
                job.fs.remove(temps[j]);
            return Status::failure(toStd(ExportText::tr("Cannot put %1 in place (%2); the %n file(s) before it "
                                                        "already hold the new export.", nullptr, int(i))
                                             .arg(displayPath(finals[i]), QString::fromStdString(r.message))));
        }
    }
    if (s.removeStaleFrames) {
        // Numbered frames of this prefix and extension that this export did
        // not write come from an earlier, longer one: a sequence importer
        // would pick them up as part of this one.
        std::set<std::string> written;
        for (const auto &f : finals)
            written.insert(f.filename().string());
        const std::string head = s.prefix.empty() ? std::string() : s.prefix + "_";
        for (const auto &entry : std::filesystem::directory_iterator(folder, ec)) {
            const std::string name = entry.path().filename().string();
            if (written.count(name) || name.size() <= head.size() + s.extension.size()
                || name.compare(0, head.size(), head) != 0
                || name.compare(name.size() - s.extension.size(), s.extension.size(), s.extension) != 0)
                continue;
            // The number, and at most one lowercase letter after it: the
            // names this export writes (0003, 0003b), not other files.
            std::string middle = name.substr(head.size(), name.size() - head.size() - s.extension.size());
            if (!middle.empty() && std::islower(static_cast<unsigned char>(middle.back())))
                middle.pop_back();
            if (middle.size() < size_t(std::clamp(s.digits, 1, 9))
                || !std::all_of(middle.begin(), middle.end(), [](unsigned char c) { return std::isdigit(c); }))
                continue;
            if (entry.is_regular_file(ec))
                job.fs.remove(entry.path());
        }
    }
    ExportSummary summary;
    summary.files = finals;
    summary.frameCount = total;
    return summary;
}

// A one-file export (APNG, GIF) put in place: written under a temporary
// name, then renamed over the destination.
Result<ExportSummary> writeWholeFile(Job &job, const std::vector<unsigned char> &bytes, int frameCount)
{
    const ExportSettings &s = job.settings;
    std::error_code ec;
    if (!s.destination.parent_path().empty())
        std::filesystem::create_directories(s.destination.parent_path(), ec);
    const std::filesystem::path temp = temporarySiblingFor(s.destination);
    const Status w = job.fs.writeFile(temp, bytes);
    if (!w.ok()) {
        job.fs.remove(temp);
        return Status::failure(toStd(ExportText::tr("Cannot export %1: it could not be written (%2). The earlier "
                                                    "file is unchanged.")
                                         .arg(displayPath(s.destination), QString::fromStdString(w.message))));
    }
    const Status r = job.fs.rename(temp, s.destination);
    if (!r.ok()) {
        job.fs.remove(temp);
        return Status::failure(toStd(ExportText::tr("Cannot put %1 in place: %2")
                                         .arg(displayPath(s.destination), QString::fromStdString(r.message))));
    }
    ExportSummary summary;
    summary.files = {s.destination};
    summary.frameCount = frameCount;
    return summary;
}

Status differentSize(int position, cv::Size size, cv::Size first)
{
    return Status::badInput(toStd(ExportText::tr("Frame %1 is %2×%3 pixels but the first frame is %4×%5; "
                                                 "an animation needs frames of one size.")
                                      .arg(position + 1)
                                      .arg(size.width)
                                      .arg(size.height)
                                      .arg(first.width)
                                      .arg(first.height)));
}

// The frames of an animation (APNG, GIF) in order, as 8-bit previews of
// one size, each handed to `take` with its index in the export and its
// position in the result; cancelling is checked and progress reported
// between frames.
Status eachAnimationFrame(Job &job, const std::function<Status(int k, int position, const cv::Mat &bgr)> &take)
{
    const ExportSettings &s = job.settings;
    const int total = int(job.selected.size());
    cv::Size firstSize;
    report(job.callbacks, 0, total);
    for (int k = 0; k < total; ++k) {
        if (cancelled(job.cancel))
            return cancelledStatus();
        const int position = job.selected[size_t(k)].position;
        auto image = frameImage(job.frames[size_t(position)], position);
        if (!image.ok())
            return image.status();
        // Transparent paper is made at full size, before the preview is
        // scaled, so a scaled preview's edges are those of the full one.
        const cv::Mat bgr = toBgr8(s.transparentPaper ? whitePaperToAlpha(*image) : *image, s.previewScale);
        if (k == 0)
            firstSize = bgr.size();
        else if (bgr.size() != firstSize)
            return differentSize(position, bgr.size(), firstSize);
        const Status taken = take(k, position, bgr);
        if (!taken.ok())
            return taken;
        report(job.callbacks, k + 1, total);
    }
    if (cancelled(job.cancel))
        return cancelledStatus();
    return Status::success();
}

Result<ExportSummary> exportApng(Job &job)
{
    const int total = int(job.selected.size());
    std::uint16_t delayNum = 1, delayDen = 24;
    frameDelay(job.settings.fps, delayNum, delayDen);

    std::vector<unsigned char> file(kPngSignature, kPngSignature + 8);
    std::vector<unsigned char> firstIhdr;
    std::uint32_t sequence = 0;
    const Status framesWritten = eachAnimationFrame(job, [&](int k, int position, const cv::Mat &bgr) -> Status {
        std::vector<unsigned char> png;
        EncodedPng parts;
        bool encoded = false;
        try {
            encoded = cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 6}) && splitPng(png, parts);
        } catch (const cv::Exception &) {
            encoded = false;
        }
        if (!encoded)
            return Status::failure(toStd(ExportText::tr("Cannot encode frame %1 as PNG.").arg(position + 1)));
        if (k == 0) {
            firstIhdr = parts.ihdr;
            putChunk(file, "IHDR", parts.ihdr.data(), parts.ihdr.size());
            std::vector<unsigned char> actl;
            putU32(actl, std::uint32_t(total));
            putU32(actl, 0); // loop forever, as a preview should
            putChunk(file, "acTL", actl.data(), actl.size());
        } else if (parts.ihdr != firstIhdr) {
            // Same size but another colour type or depth: cannot share one IHDR.
            return Status::failure(toStd(ExportText::tr("Cannot encode frame %1 like the first frame.").arg(position + 1)));
        }
        std::vector<unsigned char> fctl;
        putU32(fctl, sequence++);
        putU32(fctl, std::uint32_t(bgr.cols));
        putU32(fctl, std::uint32_t(bgr.rows));
        putU32(fctl, 0); // x offset
        putU32(fctl, 0); // y offset
        putU16(fctl, delayNum);
        putU16(fctl, delayDen);
        fctl.push_back(0); // dispose: none — every frame covers the canvas
        fctl.push_back(0); // blend: source — paper replaces, never darkens
        putChunk(file, "fcTL", fctl.data(), fctl.size());
        // The first frame is the default image (IDAT), so viewers without
        // APNG support still show a drawing; later frames go to fdAT.
        for (size_t at = 0; at < parts.idat.size(); at += kMaxChunkData) {
            const size_t len = std::min(kMaxChunkData, parts.idat.size() - at);
            if (k == 0) {
                putChunk(file, "IDAT", parts.idat.data() + at, len);
            } else {
                std::vector<unsigned char> fdat;
                fdat.reserve(len + 4);
                putU32(fdat, sequence++);
                fdat.insert(fdat.end(), parts.idat.begin() + std::ptrdiff_t(at), parts.idat.begin() + std::ptrdiff_t(at + len));
                putChunk(file, "fdAT", fdat.data(), fdat.size());
            }
        }
        return Status::success();
    });
    if (!framesWritten.ok())
        return framesWritten;
    putChunk(file, "IEND", nullptr, 0);
    return writeWholeFile(job, file, total);
}

Result<ExportSummary> exportGif(Job &job)
{
    const int total = int(job.selected.size());
    const std::vector<int> delays = gifFrameDelays(job.settings.fps, total);
    std::optional<GifWriter> writer;
    const Status framesWritten = eachAnimationFrame(job, [&](int k, int position, const cv::Mat &bgr) -> Status {
        if (k == 0) {
            if (bgr.cols > 65535 || bgr.rows > 65535) {
                return Status::badInput(toStd(ExportText::tr("A GIF is at most 65535 pixels across; frame %1 is %2×%3. "
                                                             "Make the preview smaller.")
                                                  .arg(position + 1).arg(bgr.cols).arg(bgr.rows)));
            }
            writer.emplace(bgr.size());
        }
        writer->addFrame(bgr, delays[size_t(k)]);
        return Status::success();
    });
    if (!framesWritten.ok())
        return framesWritten;
    return writeWholeFile(job, writer->finish(), total);
}

bool openVideoWriter(cv::VideoWriter &writer, const std::filesystem::path &path, double fps, cv::Size size)
{
    const int fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    try {
        if (writer.open(path.string(), cv::CAP_FFMPEG, fourcc, fps, size, true))
            return true;
        // Another backend (GStreamer) may have the encoder when FFmpeg is absent.
        return writer.open(path.string(), fourcc, fps, size, true);
    } catch (const cv::Exception &) {
        return false;
    }
}

QString noMp4Text(const std::filesystem::path &dest)
{
    return ExportText::tr("Cannot write the MP4 video %1: this build of OpenCV has no MPEG-4 (mp4v) encoder. "
                          "Export an image sequence or an animated PNG instead.")
        .arg(displayPath(dest));
}

Result<ExportSummary> exportMp4(Job &job)
{
    const ExportSettings &s = job.settings;
    const int total = int(job.selected.size());
    const std::filesystem::path temp = videoTemporaryFor(s.destination);
    std::error_code ec;
    if (!s.destination.parent_path().empty())
        std::filesystem::create_directories(s.destination.parent_path(), ec);

    cv::VideoWriter writer;
    cv::Size frameSize, encodedSize;
    auto fail = [&](Status st) -> Result<ExportSummary> {
        writer.release();
        job.fs.remove(temp);
        return st;
    };
    report(job.callbacks, 0, total);
    for (int k = 0; k < total; ++k) {
        if (cancelled(job.cancel))
            return fail(cancelledStatus());
        const int position = job.selected[size_t(k)].position;
        auto image = frameImage(job.frames[size_t(position)], position);
        if (!image.ok())
            return fail(image.status());
        cv::Mat bgr = toBgr8(*image, s.previewScale);
        if (k == 0) {
            frameSize = bgr.size();
            // MPEG-4 wants even sizes; the extra column or row is paper.
            encodedSize = cv::Size(frameSize.width + frameSize.width % 2, frameSize.height + frameSize.height % 2);
            if (!openVideoWriter(writer, temp, s.fps, encodedSize)) {
                // Tell a folder we cannot write to from a missing encoder.
                const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
                if (fd < 0) {
                    return fail(Status::failure(toStd(ExportText::tr("Cannot write %1: %2")
                                                          .arg(displayPath(s.destination), errnoText(errno)))));
                }
                ::close(fd);
                return fail(Status::failure(toStd(noMp4Text(s.destination))));
            }
        } else if (bgr.size() != frameSize) {
            return fail(Status::badInput(toStd(ExportText::tr("Frame %1 is %2×%3 pixels but the first frame is %4×%5; "
                                                              "a video needs frames of one size.")
                                                   .arg(position + 1)
                                                   .arg(bgr.cols)
                                                   .arg(bgr.rows)
                                                   .arg(frameSize.width)
                                                   .arg(frameSize.height))));
        }
        if (encodedSize != frameSize) {
            cv::copyMakeBorder(bgr, bgr, 0, encodedSize.height - frameSize.height, 0,
                               encodedSize.width - frameSize.width, cv::BORDER_CONSTANT, cv::Scalar::all(255));
        }
        writer.write(bgr);
        report(job.callbacks, k + 1, total);
    }
    writer.release();
    if (cancelled(job.cancel))
        return fail(cancelledStatus());
    // The writer reports no I/O errors (a full disk gives a truncated file):
    // read the file back and count its frames before it replaces anything.
    int readable = -1;
    {
        cv::VideoCapture check;
        try {
            if (check.open(temp.string(), cv::CAP_FFMPEG) || check.open(temp.string()))
                readable = int(std::lround(check.get(cv::CAP_PROP_FRAME_COUNT)));
        } catch (const cv::Exception &) {
            readable = -1;
        }
    }
    if (readable != total) {
        return fail(Status::failure(toStd(ExportText::tr("The MP4 video %1 did not come out whole (%2 of %3 frames "
                                                         "readable); the disk may be full. The earlier file is "
                                                         "unchanged.")
                                              .arg(displayPath(s.destination))
                                              .arg(std::max(0, readable))
                                              .arg(total))));
    }
    const Status r = job.fs.rename(temp, s.destination);
    if (!r.ok()) {
        return fail(Status::failure(toStd(ExportText::tr("Cannot put %1 in place: %2")
                                              .arg(displayPath(s.destination), QString::fromStdString(r.message)))));
    }
    ExportSummary summary;
    summary.files = {s.destination};
    summary.frameCount = total;
    return summary;
}

} // namespace

// ---------------------------------------------------------------------------

Status ExportFileSystem::writeFile(const std::filesystem::path &path, const std::vector<unsigned char> &bytes)
{
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        return Status::failure(toStd(ExportText::tr("Cannot write %1: %2").arg(displayPath(path), errnoText(errno))));
    size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            const int err = errno;
            ::close(fd);
            return Status::failure(toStd(ExportText::tr("Cannot write %1: %2").arg(displayPath(path), errnoText(err))));
        }
        written += size_t(n);
    }
    // Flushed before the rename, so a crash cannot leave a renamed but
    // empty file (delayed allocation on ext4).
    if (::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        return Status::failure(toStd(ExportText::tr("Cannot write %1: %2").arg(displayPath(path), errnoText(err))));
    }
    if (::close(fd) != 0)
        return Status::failure(toStd(ExportText::tr("Cannot write %1: %2").arg(displayPath(path), errnoText(errno))));
    return Status::success();
}

Status ExportFileSystem::rename(const std::filesystem::path &from, const std::filesystem::path &to)
{
    if (::rename(from.c_str(), to.c_str()) != 0)
        return Status::failure(toStd(ExportText::tr("Cannot replace %1: %2").arg(displayPath(to), errnoText(errno))));
    return Status::success();
}

void ExportFileSystem::remove(const std::filesystem::path &path)
{
    std::error_code ec;
    std::filesystem::remove(path, ec);
}

std::vector<ExportFrame> framesFromGeneratedFolder(const std::filesystem::path &folder,
                                                   const std::vector<PlannedFrame> &plan, const std::string &extension)
{
    std::vector<ExportFrame> out;
    out.reserve(plan.size());
    for (size_t i = 0; i < plan.size(); ++i)
        out.push_back(ExportFrame::fromFile(folder / frameFileName(int(i), extension), plan[i].generated()));
    return out;
}

Result<std::vector<ExportFrame>> framesOfSheetColumn(const Cut &cut, const DrawingIds &ids, const Column &column, int duration,
                                                     const std::filesystem::path &resultFolder, int factor, bool perFrame)
{
    const cv::Mat white(cut.size(), CV_32FC3, cv::Scalar::all(1.0));
    auto frameFor = [&](const Cell &cell, int frame) -> Result<ExportFrame> {
        if (cell.isEmpty())
            return ExportFrame::fromImage(white, false);
        const auto missing = [&] {
            return Status::badInput(toStd(ExportText::tr("Frame %1 shows drawing %2, which is not in the cut folder")
                                              .arg(frame + 1).arg(QString::fromStdString(cell.drawing))));
        };
        if (!cell.isGenerated()) {
            const int index = ids.indexFor(cell.drawing);
            if (index < 0 || index >= cut.count())
                return missing();
            return ExportFrame::fromImage(cut.drawings[size_t(index)], false, cell.drawing);
        }
        const int from = ids.indexFor(cell.from);
        const int to = ids.indexFor(cell.to);
        if (from < 0 || to < 0)
            return missing();
        std::filesystem::path file;
        if (!resultFolder.empty())
            file = resultFileFor(resultFolder, factor, from, to, quarterOf(cell.fraction));
        std::error_code ec;
        if (file.empty() || !std::filesystem::is_regular_file(file, ec))
            return Status::badInput(toStd(ExportText::tr("Frame %1 (%2) is not generated yet (%3 is missing): generate ×%4 first")
                                              .arg(frame + 1)
                                              .arg(QString::fromStdString(cell.drawing),
                                                   file.empty() ? ExportText::tr("no result folder") : displayPath(file))
                                              .arg(factor)));
        return ExportFrame::fromFile(file, true, cell.drawing);
    };
    std::vector<ExportFrame> frames;
    if (perFrame) {
        for (int f = 0; f < duration; ++f) {
            auto frame = frameFor(column.at(f), f);
            if (!frame.ok())
                return frame.status();
            frames.push_back(std::move(*frame));
        }
        return frames;
    }
    for (const Exposure &e : column.exposures()) {
        if (e.cell.isEmpty())
            continue;
        auto frame = frameFor(e.cell, e.first);
        if (!frame.ok())
            return frame.status();
        frames.push_back(std::move(*frame));
    }
    return frames;
}

cv::Mat whitePaperToAlpha(const cv::Mat &rgb)
{
    CV_Assert(rgb.type() == CV_32FC3);
    cv::Mat rgba(rgb.size(), CV_32FC4);
    for (int y = 0; y < rgb.rows; ++y) {
        const cv::Vec3f *in = rgb.ptr<cv::Vec3f>(y);
        cv::Vec4f *out = rgba.ptr<cv::Vec4f>(y);
        for (int x = 0; x < rgb.cols; ++x) {
            const cv::Vec3f c = in[x];
            const float alpha = std::clamp(1.0f - std::min({c[0], c[1], c[2]}), 0.0f, 1.0f);
            if (alpha <= 0.0f) {
                out[x] = cv::Vec4f(1.0f, 1.0f, 1.0f, 0.0f);
                continue;
            }
            for (int k = 0; k < 3; ++k)
                out[x][k] = std::clamp((c[k] - 1.0f) / alpha + 1.0f, 0.0f, 1.0f);
            out[x][3] = alpha;
        }
    }
    return rgba;
}

std::string drawingFileName(const std::string &prefix, const std::string &drawing, int digits, const std::string &extension)
{
    const auto safe = [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_'; };
    if (drawing.empty() || drawing.size() > 64 || !std::all_of(drawing.begin(), drawing.end(), safe))
        return {};
    size_t numberEnd = 0;
    while (numberEnd < drawing.size() && std::isdigit(static_cast<unsigned char>(drawing[numberEnd])))
        ++numberEnd;
    std::string name = drawing;
    if (numberEnd > 0 && numberEnd <= 9)
        name = sequenceFileName({}, leadingNumber(drawing), digits, {}) + drawing.substr(numberEnd);
    return (prefix.empty() ? std::string() : prefix + "_") + name + extension;
}

std::string sequenceFileName(const std::string &prefix, int number, int digits, const std::string &extension)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%0*d", std::clamp(digits, 1, 9), number);
    return (prefix.empty() ? std::string() : prefix + "_") + buffer + extension;
}

std::vector<std::filesystem::path> plannedExportFiles(const std::vector<ExportFrame> &frames,
                                                      const ExportSettings &settings)
{
    if (!validate(settings).ok())
        return {};
    auto selected = selectFrames(frames, settings);
    if (!selected.ok())
        return {};
    if (settings.format != ExportFormat::ImageSequence)
        return {settings.destination};
    const int digits = sequenceDigits(*selected, settings);
    std::vector<std::filesystem::path> out;
    for (const Selected &s : *selected)
        out.push_back(settings.destination / fileNameOf(s, settings, digits));
    return out;
}

bool mp4ExportAvailable(std::string *why)
{
    // The answer cannot change while the process runs; ask FFmpeg once.
    static std::once_flag once;
    static bool available = false;
    static std::string reason;
    std::call_once(once, [] {
        std::error_code ec;
        const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
        const std::filesystem::path probe = dir / ("inbetween-mp4-probe-" + std::to_string(::getpid()) + ".mp4");
        {
            cv::VideoWriter writer;
            if (openVideoWriter(writer, probe, 24.0, cv::Size(32, 32))) {
                const cv::Mat white(32, 32, CV_8UC3, cv::Scalar::all(255));
                for (int i = 0; i < 2; ++i)
                    writer.write(white);
                writer.release();
                available = std::filesystem::file_size(probe, ec) > 0 && !ec;
            }
        }
        std::filesystem::remove(probe, ec);
        if (!available)
            reason = toStd(noMp4Text(probe.filename()));
    });
    if (!available && why)
        *why = reason;
    return available;
}

Result<ExportSummary> exportFrames(const std::vector<ExportFrame> &frames, const ExportSettings &settings,
                                   const ExportCallbacks &callbacks, const CancelToken *cancel,
                                   ExportFileSystem *fileSystem)
{
    const Status valid = validate(settings);
    if (!valid.ok())
        return valid;
    auto selected = selectFrames(frames, settings);
    if (!selected.ok())
        return selected.status();
    ExportFileSystem defaultFs;
    Job job{frames, settings, callbacks, cancel, fileSystem ? *fileSystem : defaultFs, std::move(*selected)};
    try {
        switch (settings.format) {
        case ExportFormat::ImageSequence: return exportSequence(job);
        case ExportFormat::AnimatedPng: return exportApng(job);
        case ExportFormat::AnimatedGif: return exportGif(job);
        case ExportFormat::Mp4Video: return exportMp4(job);
        }
    } catch (const std::bad_alloc &) {
        return Status::failure(toStd(ExportText::tr("Not enough memory to export %1.").arg(displayPath(settings.destination))));
    } catch (const std::exception &e) {
        return Status::failure(toStd(ExportText::tr("Cannot export %1: %2")
                                         .arg(displayPath(settings.destination), QString::fromLocal8Bit(e.what()))));
    }
    return Status::usage(toStd(ExportText::tr("Unknown export format.")));
}

} // namespace ib
