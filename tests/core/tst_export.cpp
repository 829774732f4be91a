// Exports: file names and counts, APNG structure, MP4 read back, and that a
// failure or a cancel leaves an earlier export exactly as it was.

#include "export/Export.h"
#include "export/Gif.h"
#include "io/AtomicFile.h"
#include "io/ImageIo.h"
#include "synthetic/SyntheticAnimation.h"

#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstring>
#include <fstream>

using namespace ib;
namespace fs = std::filesystem;

namespace {

// A result of factor 4 from three drawings: 9 frames, originals at 0, 4, 8.
std::vector<ExportFrame> sampleResult(cv::Size size = {96, 64}, std::uint64_t seed = 3)
{
    SyntheticScene scene = randomScene(seed);
    std::vector<ExportFrame> out;
    for (int i = 0; i < 9; ++i)
        out.push_back(ExportFrame::fromImage(renderFrame(scene, i * 0.25, size), i % 4 != 0));
    return out;
}

std::vector<std::string> listFolder(const fs::path &dir)
{
    std::vector<std::string> names;
    for (const auto &e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<unsigned char> bytesOf(const fs::path &p)
{
    auto r = readFileBytes(p);
    return r.ok() ? *r : std::vector<unsigned char>();
}

std::uint32_t be32(const unsigned char *p)
{
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

std::uint32_t crc(const unsigned char *d, size_t n)
{
    std::uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; ++i) {
        c ^= d[i];
        for (int k = 0; k < 8; ++k)
            c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return ~c;
}

struct Chunk {
    std::string type;
    std::vector<unsigned char> data;
};

// Parses a PNG into chunks, verifying every CRC.
bool parsePng(const std::vector<unsigned char> &f, std::vector<Chunk> &chunks)
{
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (f.size() < 8 || std::memcmp(f.data(), sig, 8) != 0)
        return false;
    size_t at = 8;
    while (at + 12 <= f.size()) {
        const std::uint32_t len = be32(&f[at]);
        if (at + 12 + len > f.size())
            return false;
        if (crc(&f[at + 4], len + 4) != be32(&f[at + 8 + len]))
            return false;
        chunks.push_back({std::string(reinterpret_cast<const char *>(&f[at + 4]), 4),
                          std::vector<unsigned char>(f.begin() + std::ptrdiff_t(at + 8), f.begin() + std::ptrdiff_t(at + 8 + len))});
        at += 12 + len;
    }
    return at == f.size() && !chunks.empty() && chunks.back().type == "IEND";
}

void appendChunk(std::vector<unsigned char> &out, const std::string &type, const unsigned char *d, size_t n)
{
    for (int s = 24; s >= 0; s -= 8)
        out.push_back((unsigned char)(n >> s));
    const size_t at = out.size();
    out.insert(out.end(), type.begin(), type.end());
    out.insert(out.end(), d, d + n);
    const std::uint32_t c = crc(&out[at], n + 4);
    for (int s = 24; s >= 0; s -= 8)
        out.push_back((unsigned char)(c >> s));
}

double meanAbsDiff(const cv::Mat &a, const cv::Mat &b) { return cv::norm(a, b, cv::NORM_L1) / double(a.total() * a.channels()); }

cv::Mat toRgbFloat(const cv::Mat &bgr8)
{
    cv::Mat rgb, f;
    cv::cvtColor(bgr8, rgb, cv::COLOR_BGR2RGB);
    rgb.convertTo(f, CV_32F, 1.0 / 255.0);
    return f;
}

// A file system whose n-th write fails after writing half the bytes, as a
// disk filling up would.
class FailingFileSystem : public ExportFileSystem {
public:
    explicit FailingFileSystem(int failOnWrite) : m_failOn(failOnWrite) {}
    Status writeFile(const fs::path &path, const std::vector<unsigned char> &bytes) override
    {
        if (++m_writes == m_failOn) {
            std::vector<unsigned char> half(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() / 2));
            ExportFileSystem::writeFile(path, half);
            return Status::failure("No space left on device");
        }
        return ExportFileSystem::writeFile(path, bytes);
    }
    int writes() const { return m_writes; }

private:
    int m_failOn;
    int m_writes = 0;
};

} // namespace

class TestExport : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void fileNames()
    {
        QCOMPARE(QString::fromStdString(sequenceFileName("shot", 7, 4, ".png")), QStringLiteral("shot_0007.png"));
        QCOMPARE(QString::fromStdString(sequenceFileName("", 12, 4, ".tif")), QStringLiteral("0012.tif"));
        QCOMPARE(QString::fromStdString(sequenceFileName("a", 12345, 4, ".png")), QStringLiteral("a_12345.png"));
        // Drawings' names: the leading number padded, the rest kept.
        QCOMPARE(QString::fromStdString(drawingFileName("A", "3", 4, ".png")), QStringLiteral("A_0003.png"));
        QCOMPARE(QString::fromStdString(drawingFileName("A", "3b", 4, ".png")), QStringLiteral("A_0003b.png"));
        QCOMPARE(QString::fromStdString(drawingFileName("A", "012c", 4, ".tif")), QStringLiteral("A_0012c.tif"));
        QCOMPARE(QString::fromStdString(drawingFileName("", "12345a", 4, ".png")), QStringLiteral("12345a.png"));
        QCOMPARE(QString::fromStdString(drawingFileName("B", "pose_x", 4, ".png")), QStringLiteral("B_pose_x.png"));
        // Names no file may carry as they are.
        QVERIFY(drawingFileName("A", "", 4, ".png").empty());
        QVERIFY(drawingFileName("A", "3/4", 4, ".png").empty());
        QVERIFY(drawingFileName("A", "..", 4, ".png").empty());
        QVERIFY(drawingFileName("A", "3 b", 4, ".png").empty());
    }

    // Cels named after their drawings: each drawing once where the sheet
    // first shows it (holds and repeats are one file), empty cells left
    // out, and the files' names those of the cells.
    void filesNamedAfterTheirDrawings()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        auto frame = [](float v, bool generated, std::string drawing) {
            return ExportFrame::fromImage(cv::Mat(4, 6, CV_32FC3, cv::Scalar::all(v)), generated, std::move(drawing));
        };
        // Sheet 1 1b 2 2 (hold) × (empty) 1 (a cycle back) 12.
        const std::vector<ExportFrame> frames = {frame(0.1f, false, "1"), frame(0.3f, true, "1b"), frame(0.5f, false, "2"),
                                                 frame(0.5f, false, "2"), frame(1.0f, false, ""),    frame(0.1f, false, "1"),
                                                 frame(0.7f, false, "12")};
        ExportSettings s;
        s.destination = dir / "cels";
        s.prefix = "A";
        s.numbering = ExportNumbering::DrawingName;
        auto r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(r->frameCount, 4);
        const std::vector<std::string> expected = {"A_0001.png", "A_0001b.png", "A_0002.png", "A_0012.png"};
        QCOMPARE(listFolder(s.destination), expected);
        QCOMPARE(plannedExportFiles(frames, s), r->files);
        auto back = loadDrawing(s.destination / "A_0001b.png");
        QVERIFY(back.ok());
        QVERIFY(meanAbsDiff(*back, frames[1].image) < 0.003);
        back = loadDrawing(s.destination / "A_0012.png");
        QVERIFY(back.ok());
        QVERIFY(meanAbsDiff(*back, frames[6].image) < 0.003);

        // Inbetweens only; the names stay the cells'. The drawings of the
        // earlier export, with and without a letter, are stale now; a file
        // with a longer word after the number is not ours and stays.
        QVERIFY(writeFileAtomic(s.destination / "A_0002notes.png", std::string("keep me")).ok());
        s.includeOriginals = false;
        r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(listFolder(s.destination), (std::vector<std::string>{"A_0001b.png", "A_0002notes.png"}));

        // A numbered export into the folder removes the lettered cels too:
        // the folder then holds exactly the sequence.
        s.includeOriginals = true;
        s.numbering = ExportNumbering::Consecutive;
        QVERIFY(exportFrames(frames, s).ok());
        QCOMPARE(listFolder(s.destination).size(), size_t(8)); // A_0001 … A_0007 and the notes
        QVERIFY(!fs::exists(s.destination / "A_0001b.png"));

        // A name no file can carry, and a range where no cell names a
        // drawing: usage errors naming the frame, nothing written.
        std::vector<ExportFrame> unsafe = frames;
        unsafe[2].drawing = "2/3";
        s.destination = dir / "unsafe";
        s.numbering = ExportNumbering::DrawingName;
        r = exportFrames(unsafe, s);
        QCOMPARE(r.status().code, StatusCode::UsageError);
        QVERIFY2(QString::fromStdString(r.status().message).contains(QStringLiteral("Frame 3 shows drawing “2/3”")),
                 r.status().message.c_str());
        QVERIFY(!fs::exists(s.destination));
        s.firstFrame = s.lastFrame = 4;
        r = exportFrames(frames, s);
        QCOMPARE(r.status().code, StatusCode::UsageError);
        QVERIFY2(QString::fromStdString(r.status().message).contains(QStringLiteral("no cell of frames 5–5")), r.status().message.c_str());
        // Only sequences are named so: an APNG keeps every frame.
        s.firstFrame = 0;
        s.lastFrame = -1;
        s.format = ExportFormat::AnimatedPng;
        s.destination = dir / "all.png";
        r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(r->frameCount, 7);
    }

    // The frames a sheet column shows: per frame, holds repeated and empty
    // cells paper white; per drawing, each exposure once and empty cells
    // left out; inbetweens from the result folder's layout.
    void framesOfATimesheetColumn()
    {
        QTemporaryDir dir;
        Cut cut;
        cut.files = {"A0001.png", "A0002.png"};
        cut.drawings = {cv::Mat(4, 6, CV_32FC3, cv::Scalar::all(0.2)), cv::Mat(4, 6, CV_32FC3, cv::Scalar::all(0.6))};
        const DrawingIds ids(cut.files);
        const std::filesystem::path result = dir.path().toStdString();
        Column column;
        column.cells = {Cell::ofDrawing("1"), Cell{}, Cell::ofDrawing("2"), Cell::ofDrawing("2"), Cell::ofDrawing("1b")};
        column.cells[4].from = "1";
        column.cells[4].to = "2";
        column.cells[4].fraction = 0.5;
        // Not generated yet: the message names the frame and the cell.
        auto frames = framesOfSheetColumn(cut, ids, column, 5, result, 4, true);
        QVERIFY(!frames.ok());
        QVERIFY2(frames.status().message.find("Frame 5 (1b)") != std::string::npos, frames.status().message.c_str());
        // ×4 keeps 1→2 at ½ as the sequence's frame 3.
        QVERIFY(saveDrawing(result / "0003.png", cut.drawings[0]).ok());
        frames = framesOfSheetColumn(cut, ids, column, 5, result, 4, true);
        QVERIFY2(frames.ok(), frames.status().message.c_str());
        QCOMPARE(int(frames->size()), 5);
        QCOMPARE((*frames)[0].image.at<cv::Vec3f>(0, 0)[0], 0.2f);
        QCOMPARE((*frames)[1].image.at<cv::Vec3f>(0, 0)[0], 1.0f); // empty cell: paper
        QCOMPARE((*frames)[2].image.at<cv::Vec3f>(0, 0)[0], 0.6f);
        QCOMPARE((*frames)[3].image.at<cv::Vec3f>(0, 0)[0], 0.6f);
        QVERIFY(!(*frames)[3].generated);
        QCOMPARE((*frames)[4].path, result / "0003.png");
        QVERIFY((*frames)[4].generated);
        frames = framesOfSheetColumn(cut, ids, column, 5, result, 4, false);
        QVERIFY(frames.ok());
        QCOMPARE(int(frames->size()), 3); // 1, 2, 1b
        QCOMPARE((*frames)[1].image.at<cv::Vec3f>(0, 0)[0], 0.6f);
        QCOMPARE((*frames)[2].path, result / "0003.png");
        // At ×2 the same inbetween is the sequence's frame 2.
        frames = framesOfSheetColumn(cut, ids, column, 5, result, 2, true);
        QVERIFY(!frames.ok());
        column.cells[2] = Cell::ofDrawing("7");
        frames = framesOfSheetColumn(cut, ids, column, 5, result, 4, true);
        QVERIFY(!frames.ok());
        QVERIFY2(frames.status().message.find("Frame 3 shows drawing 7") != std::string::npos, frames.status().message.c_str());
    }

    void sequenceWithAndWithoutOriginals()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        const auto frames = sampleResult();

        ExportSettings s;
        s.destination = dir / "all";
        s.prefix = "cut";
        auto r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(r->frameCount, 9);
        std::vector<std::string> expected;
        for (int i = 1; i <= 9; ++i)
            expected.push_back(sequenceFileName("cut", i, 4, ".png"));
        QCOMPARE(listFolder(s.destination), expected);
        QCOMPARE(plannedExportFiles(frames, s), r->files);
        // The files are the frames.
        auto back = loadDrawing(s.destination / "cut_0003.png");
        QVERIFY(back.ok());
        QVERIFY(meanAbsDiff(*back, frames[2].image) < 0.003);

        // Without originals: 6 inbetweens, numbered 1..6.
        s.destination = dir / "inbetweens";
        s.includeOriginals = false;
        r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(listFolder(s.destination),
                 (std::vector<std::string>{"cut_0001.png", "cut_0002.png", "cut_0003.png", "cut_0004.png", "cut_0005.png",
                                           "cut_0006.png"}));
        back = loadDrawing(s.destination / "cut_0004.png"); // the 4th inbetween is frame 6 (index 5)
        QVERIFY(back.ok());
        QVERIFY(meanAbsDiff(*back, frames[5].image) < 0.003);

        // Numbered by position in the result: the gaps show the originals.
        s.destination = dir / "positions";
        s.numbering = ExportNumbering::FramePosition;
        r = exportFrames(frames, s);
        QVERIFY(r.ok());
        QCOMPARE(listFolder(s.destination),
                 (std::vector<std::string>{"cut_0002.png", "cut_0003.png", "cut_0004.png", "cut_0006.png", "cut_0007.png",
                                           "cut_0008.png"}));
    }

    void frameRange()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        const auto frames = sampleResult();
        ExportSettings s;
        s.destination = dir / "range";
        s.firstFrame = 3;
        s.lastFrame = 6; // frames 4..7 in the user's counting; frame 5 (index 4) is an original
        auto r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(listFolder(s.destination).size(), size_t(4));
        s.destination = dir / "range-no-originals";
        s.includeOriginals = false;
        r = exportFrames(frames, s);
        QVERIFY(r.ok());
        QCOMPARE(r->frameCount, 3);
        QCOMPARE(listFolder(s.destination), (std::vector<std::string>{"frame_0001.png", "frame_0002.png", "frame_0003.png"}));

        // Out of range, or nothing left to write: usage errors, nothing written.
        s.destination = dir / "bad";
        s.lastFrame = 9;
        r = exportFrames(frames, s);
        QCOMPARE(r.status().code, StatusCode::UsageError);
        QVERIFY(QString::fromStdString(r.status().message).contains(QStringLiteral("1–9")));
        s.firstFrame = s.lastFrame = 4;
        r = exportFrames(frames, s);
        QCOMPARE(r.status().code, StatusCode::UsageError);
        QVERIFY(!fs::exists(s.destination));
        QVERIFY(exportFrames({}, s).status().code == StatusCode::UsageError);
    }

    void tiffAndFilesAsInput()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        auto frames = sampleResult();
        // Frames given as files, as the GUI has them after generation.
        fs::create_directories(dir / "gen");
        std::vector<PlannedFrame> plan = planFrames(3, 4);
        QCOMPARE(plan.size(), size_t(9));
        for (size_t i = 0; i < frames.size(); ++i)
            QVERIFY(saveDrawing(dir / "gen" / frameFileName(int(i)), frames[i].image).ok());
        const auto fromFolder = framesFromGeneratedFolder(dir / "gen", plan);
        QCOMPARE(fromFolder.size(), size_t(9));
        QCOMPARE(fromFolder[4].generated, false);
        QCOMPARE(fromFolder[5].generated, true);

        ExportSettings s;
        s.destination = dir / "tiff";
        s.extension = ".tif";
        auto r = exportFrames(fromFolder, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(listFolder(s.destination).size(), size_t(9));
        const cv::Mat raw = cv::imread((s.destination / "frame_0009.tif").string(), cv::IMREAD_UNCHANGED);
        QCOMPARE(raw.depth(), CV_16U);

        s.extension = ".jpg";
        QCOMPARE(exportFrames(fromFolder, s).status().code, StatusCode::UsageError);

        // A missing input file is named.
        auto broken = fromFolder;
        broken[2].path = dir / "gen" / "missing.png";
        s.extension = ".png";
        s.destination = dir / "broken";
        r = exportFrames(broken, s);
        QVERIFY(!r.ok());
        QVERIFY(QString::fromStdString(r.status().message).contains(QStringLiteral("missing.png")));
        QVERIFY(!fs::exists(s.destination) || listFolder(s.destination).empty());
    }

    void staleFramesOfALongerExportAreRemoved()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        const auto frames = sampleResult();
        ExportSettings s;
        s.destination = dir;
        QVERIFY(exportFrames(frames, s).ok());
        QVERIFY(writeFileAtomic(dir / "notes.txt", std::string("keep me")).ok());
        QVERIFY(writeFileAtomic(dir / "frame_final.png", std::string("keep me")).ok());
        QVERIFY(writeFileAtomic(dir / "other_0001.png", std::string("keep me")).ok());
        s.lastFrame = 3;
        QVERIFY(exportFrames(frames, s).ok());
        QCOMPARE(listFolder(dir), (std::vector<std::string>{"frame_0001.png", "frame_0002.png", "frame_0003.png",
                                                            "frame_0004.png", "frame_final.png", "notes.txt",
                                                            "other_0001.png"}));
    }

    void apngStructure()
    {
        QTemporaryDir tmp;
        const fs::path file = fs::path(tmp.path().toStdString()) / "preview.png";
        const auto frames = sampleResult({90, 60});
        ExportSettings s;
        s.format = ExportFormat::AnimatedPng;
        s.destination = file;
        s.fps = 12;
        std::vector<int> progress;
        ExportCallbacks cb;
        cb.onProgress = [&](const ExportProgress &p) {
            QCOMPARE(p.framesTotal, 9);
            progress.push_back(p.framesDone);
        };
        auto r = exportFrames(frames, s, cb);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(progress.front(), 0);
        QCOMPARE(progress.back(), 9);
        QVERIFY(std::is_sorted(progress.begin(), progress.end()));

        const auto bytes = bytesOf(file);
        std::vector<Chunk> chunks;
        QVERIFY2(parsePng(bytes, chunks), "every chunk is well formed and its CRC right");
        QCOMPARE(QString::fromStdString(chunks[0].type), QStringLiteral("IHDR"));
        QCOMPARE(be32(&chunks[0].data[0]), 90u);
        QCOMPARE(be32(&chunks[0].data[4]), 60u);
        QCOMPARE(QString::fromStdString(chunks[1].type), QStringLiteral("acTL"));
        QCOMPARE(be32(&chunks[1].data[0]), 9u); // num_frames
        QCOMPARE(be32(&chunks[1].data[4]), 0u); // loops forever

        // fcTL and fdAT share one sequence 0, 1, 2, ...; the first fcTL
        // comes before the IDAT (frame 1 is the default image).
        std::uint32_t expectSeq = 0;
        int fctl = 0, idatBeforeSecondFctl = 0;
        std::vector<std::vector<unsigned char>> frameData(9);
        for (const Chunk &c : chunks) {
            if (c.type == "fcTL") {
                QCOMPARE(c.data.size(), size_t(26));
                QCOMPARE(be32(&c.data[0]), expectSeq++);
                QCOMPARE(be32(&c.data[4]), 90u);
                QCOMPARE(be32(&c.data[8]), 60u);
                QCOMPARE(be32(&c.data[12]), 0u);
                QCOMPARE(be32(&c.data[16]), 0u);
                QCOMPARE(int(c.data[20]) << 8 | c.data[21], 1);  // delay 1/12 s
                QCOMPARE(int(c.data[22]) << 8 | c.data[23], 12);
                ++fctl;
            } else if (c.type == "fdAT") {
                QVERIFY(fctl >= 2);
                QCOMPARE(be32(&c.data[0]), expectSeq++);
                frameData[size_t(fctl - 1)].insert(frameData[size_t(fctl - 1)].end(), c.data.begin() + 4, c.data.end());
            } else if (c.type == "IDAT") {
                QCOMPARE(fctl, 1);
                ++idatBeforeSecondFctl;
                frameData[0].insert(frameData[0].end(), c.data.begin(), c.data.end());
            }
        }
        QCOMPARE(fctl, 9);
        QVERIFY(idatBeforeSecondFctl >= 1);

        // A viewer without APNG support shows frame 1.
        const cv::Mat still = cv::imread(file.string(), cv::IMREAD_COLOR);
        QCOMPARE(still.cols, 90);
        QVERIFY(meanAbsDiff(toRgbFloat(still), frames[0].image) < 0.003);
        // Each frame's data is that frame: rebuild a plain PNG from it.
        for (int i : {1, 5, 8}) {
            std::vector<unsigned char> png(bytes.begin(), bytes.begin() + 8);
            appendChunk(png, "IHDR", chunks[0].data.data(), chunks[0].data.size());
            appendChunk(png, "IDAT", frameData[size_t(i)].data(), frameData[size_t(i)].size());
            appendChunk(png, "IEND", nullptr, 0);
            const cv::Mat m = cv::imdecode(png, cv::IMREAD_COLOR);
            QVERIFY(!m.empty());
            QVERIFY(meanAbsDiff(toRgbFloat(m), frames[size_t(i)].image) < 0.003);
        }

        // Frames of different sizes cannot make one animation.
        auto mixed = frames;
        mixed[3].image = renderFrame(randomScene(1), 0, {80, 60});
        r = exportFrames(mixed, s);
        QCOMPARE(r.status().code, StatusCode::BadInput);
        QVERIFY(QString::fromStdString(r.status().message).contains(QStringLiteral("Frame 4")));
        QCOMPARE(bytesOf(file), bytes); // the earlier preview survives
    }

    // Colour-to-alpha against white, values worked out by hand:
    // alpha = 1 − min(r, g, b), each channel (c − 1)/alpha + 1.
    void whitePaperBecomesAlpha()
    {
        const std::vector<cv::Vec3f> in = {{1, 1, 1}, {0, 0, 0}, {0.5f, 0.5f, 0.5f}, {1, 0, 0}, {0.75f, 0.75f, 1}, {0.6f, 0.8f, 1}};
        const std::vector<cv::Vec4f> expected = {{1, 1, 1, 0}, {0, 0, 0, 1}, {0, 0, 0, 0.5f}, {1, 0, 0, 1}, {0, 0, 1, 0.25f}, {0, 0.5f, 1, 0.4f}};
        cv::Mat rgb(1, int(in.size()), CV_32FC3);
        for (size_t i = 0; i < in.size(); ++i)
            rgb.at<cv::Vec3f>(0, int(i)) = in[i];
        const cv::Mat rgba = whitePaperToAlpha(rgb);
        QCOMPARE(rgba.type(), CV_32FC4);
        for (size_t i = 0; i < in.size(); ++i)
            for (int k = 0; k < 4; ++k)
                QVERIFY2(std::abs(rgba.at<cv::Vec4f>(0, int(i))[k] - expected[i][k]) < 1e-5,
                         qPrintable(QStringLiteral("pixel %1 channel %2: %3").arg(i).arg(k).arg(rgba.at<cv::Vec4f>(0, int(i))[k])));

        // A sequence with transparent paper: 8-bit RGBA files, paper at
        // alpha 0, and over white (as a cut is loaded) the frames again.
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        const auto frames = sampleResult();
        ExportSettings s;
        s.destination = dir / "png";
        s.transparentPaper = true;
        auto r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        const cv::Mat raw = cv::imread((s.destination / "frame_0003.png").string(), cv::IMREAD_UNCHANGED);
        QCOMPARE(raw.type(), CV_8UC4);
        const cv::Mat &source = frames[2].image;
        int paper = 0;
        for (int y = 0; y < source.rows; ++y)
            for (int x = 0; x < source.cols; ++x)
                if (source.at<cv::Vec3f>(y, x) == cv::Vec3f(1, 1, 1)) {
                    QCOMPARE(int(raw.at<cv::Vec4b>(y, x)[3]), 0);
                    ++paper;
                }
        QVERIFY(paper > int(source.total() / 4));
        auto back = loadDrawing(s.destination / "frame_0003.png");
        QVERIFY(back.ok());
        QVERIFY(meanAbsDiff(*back, source) < 0.004);
        // 16-bit TIFF keeps the alpha too.
        s.destination = dir / "tif";
        s.extension = ".tif";
        r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        const cv::Mat tif = cv::imread((s.destination / "frame_0003.tif").string(), cv::IMREAD_UNCHANGED);
        QCOMPARE(tif.type(), CV_16UC4);
        back = loadDrawing(s.destination / "frame_0003.tif");
        QVERIFY(back.ok());
        QVERIFY(meanAbsDiff(*back, source) < 0.001);

        // APNG: colour type 6 (RGBA), frames replace each other (blend
        // source), so transparent paper does not pile up.
        s.format = ExportFormat::AnimatedPng;
        s.destination = dir / "preview.png";
        r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        std::vector<Chunk> chunks;
        QVERIFY(parsePng(bytesOf(s.destination), chunks));
        QCOMPARE(int(chunks[0].data[9]), 6);
        for (const Chunk &c : chunks)
            if (c.type == "fcTL")
                QCOMPARE(int(c.data[25]), 0);

        // An MP4 has no alpha: refused, naming what can.
        s.format = ExportFormat::Mp4Video;
        s.destination = dir / "preview.mp4";
        r = exportFrames(frames, s);
        QCOMPARE(r.status().code, StatusCode::UsageError);
        QVERIFY(QString::fromStdString(r.status().message).contains(QStringLiteral("APNG")));
        QVERIFY(!fs::exists(s.destination));
    }

    // GIF's LZW against the worked example of Matthew Flickinger's "What's
    // in a GIF" (a 10×10 image of three colours, minimum code size 2), whose
    // 22 bytes were worked out by hand there.
    void gifLzwMatchesTheWorkedExample()
    {
        const char *rows[] = {"1111122222", "1111122222", "1111122222", "1110000222", "1110000222",
                              "2220000111", "2220000111", "2222211111", "2222211111", "2222211111"};
        std::vector<unsigned char> indices;
        for (const char *row : rows)
            for (const char *c = row; *c; ++c)
                indices.push_back(static_cast<unsigned char>(*c - '0'));
        const std::vector<unsigned char> expected = {0x8C, 0x2D, 0x99, 0x87, 0x2A, 0x1C, 0xDC, 0x33, 0xA0, 0x02, 0x75,
                                                     0xEC, 0x95, 0xFA, 0xA8, 0xDE, 0x60, 0x8C, 0x04, 0x91, 0x4C, 0x01};
        QCOMPARE(gifLzw(indices, 2), expected);
        // Nothing but the clear and end codes: 100 then 101 in 3 bits.
        QCOMPARE(gifLzw({}, 2), (std::vector<unsigned char>{0x2C}));
    }

    // Delays in hundredths: 24 fps adds up to a quarter second every six
    // frames (4.17, 8.33, 12.5, 16.67, 20.83, 25 rounded); above 50 fps
    // every frame gets the 2 browsers keep.
    void gifDelaysKeepTheRunningTime()
    {
        QCOMPARE(gifFrameDelays(24, 6), (std::vector<int>{4, 4, 5, 4, 4, 4}));
        QCOMPARE(gifFrameDelays(25, 3), (std::vector<int>{4, 4, 4}));
        QCOMPARE(gifFrameDelays(12, 3), (std::vector<int>{8, 9, 8}));
        QCOMPARE(gifFrameDelays(60, 3), (std::vector<int>{2, 2, 2}));
    }

    // Few colours are kept exactly; many become 256 near the originals.
    void gifPalettes()
    {
        cv::Mat flat(8, 8, CV_8UC3, cv::Scalar(255, 255, 255));
        flat(cv::Rect(0, 0, 4, 8)).setTo(cv::Scalar(40, 80, 200)); // BGR
        flat.at<cv::Vec3b>(7, 7) = cv::Vec3b(0, 0, 0);
        GifPalettedFrame p = paletteForGif(flat);
        QCOMPARE(p.colours.size(), size_t(3));
        QCOMPARE(p.colours[p.indices.at<unsigned char>(0, 0)], cv::Vec3b(200, 80, 40)); // RGB
        QCOMPARE(p.colours[p.indices.at<unsigned char>(0, 7)], cv::Vec3b(255, 255, 255));
        QCOMPARE(p.colours[p.indices.at<unsigned char>(7, 7)], cv::Vec3b(0, 0, 0));

        // 64×64 of every red and green step of 4: 4096 colours.
        cv::Mat ramp(64, 64, CV_8UC3);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                ramp.at<cv::Vec3b>(y, x) = cv::Vec3b(128, uchar(y * 4), uchar(x * 4));
        p = paletteForGif(ramp);
        QCOMPARE(p.colours.size(), size_t(256));
        int worst = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const cv::Vec3b c = p.colours[p.indices.at<unsigned char>(y, x)];
                worst = std::max({worst, std::abs(c[0] - x * 4), std::abs(c[1] - y * 4), std::abs(c[2] - 128)});
            }
        // 256 boxes over a 64×64 grid of colours are 4×4 steps of 4: the
        // mean is at most 8 away (and the 5-bit bins add at most 7).
        QVERIFY2(worst <= 12, qPrintable(QString::number(worst)));
    }

    // The file's blocks as GIF89a lays them out: header, screen, the loop,
    // then per frame its delay, descriptor and local colour table.
    void gifStructure()
    {
        QTemporaryDir tmp;
        const auto frames = sampleResult();
        ExportSettings s;
        s.format = ExportFormat::AnimatedGif;
        s.destination = fs::path(tmp.path().toStdString()) / "preview.gif";
        s.fps = 24;
        auto r = exportFrames(frames, s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QCOMPARE(r->frameCount, int(frames.size()));
        std::ifstream in(s.destination, std::ios::binary);
        const std::vector<unsigned char> f((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        QVERIFY(f.size() > 32);
        QCOMPARE(std::string(f.begin(), f.begin() + 6), std::string("GIF89a"));
        const int width = f[6] | f[7] << 8, height = f[8] | f[9] << 8;
        QCOMPARE(width, frames[0].image.cols);
        QCOMPARE(height, frames[0].image.rows);
        size_t at = 13;
        QCOMPARE(std::string(f.begin() + std::ptrdiff_t(at + 3), f.begin() + std::ptrdiff_t(at + 14)), std::string("NETSCAPE2.0"));
        QCOMPARE(int(f[at + 16] | f[at + 17] << 8), 0); // loops forever
        at += 19;
        std::vector<int> delays;
        while (at < f.size() && f[at] == 0x21 && f[at + 1] == 0xF9) {
            delays.push_back(f[at + 4] | f[at + 5] << 8);
            at += 8;
            QCOMPARE(int(f[at]), 0x2C);
            QCOMPARE(int(f[at + 5] | f[at + 6] << 8), width);
            QCOMPARE(int(f[at + 9]), 0x87); // a local table of 256 colours
            at += 10 + 256 * 3;
            QCOMPARE(int(f[at]), 8); // LZW minimum code size
            ++at;
            while (f[at] != 0)
                at += 1 + f[at];
            ++at;
        }
        QCOMPARE(delays, gifFrameDelays(24, int(frames.size())));
        QCOMPARE(at + 1, f.size());
        QCOMPARE(int(f[at]), 0x3B);

        // Only on/off transparency: transparent paper is refused.
        s.transparentPaper = true;
        s.destination = fs::path(tmp.path().toStdString()) / "paper.gif";
        r = exportFrames(frames, s);
        QCOMPARE(r.status().code, StatusCode::UsageError);
        QVERIFY(!fs::exists(s.destination));
    }

    void mp4ReadsBack()
    {
        std::string why;
        if (!mp4ExportAvailable(&why))
            QSKIP(why.c_str());
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        for (cv::Size size : {cv::Size(96, 64), cv::Size(95, 63)}) {
            const auto frames = sampleResult(size);
            ExportSettings s;
            s.format = ExportFormat::Mp4Video;
            s.destination = dir / "プレビュー.mp4"; // a Japanese name must work
            auto r = exportFrames(frames, s);
            QVERIFY2(r.ok(), r.status().message.c_str());
            QVERIFY(!fs::exists(dir / "プレビュー.part.mp4"));
            cv::VideoCapture cap(s.destination.string());
            QVERIFY(cap.isOpened());
            QCOMPARE(int(cap.get(cv::CAP_PROP_FRAME_COUNT)), 9);
            QCOMPARE(int(cap.get(cv::CAP_PROP_FPS) + 0.5), 24);
            int read = 0;
            cv::Mat f;
            while (cap.read(f)) {
                if (read == 0) {
                    QCOMPARE(f.cols, size.width + size.width % 2);
                    const cv::Mat crop = f(cv::Rect(0, 0, size.width, size.height));
                    QVERIFY(meanAbsDiff(toRgbFloat(crop), frames[0].image) < 0.05);
                }
                ++read;
            }
            QCOMPARE(read, 9);
        }
        // A folder is not a file name.
        ExportSettings s;
        s.format = ExportFormat::Mp4Video;
        s.destination = dir;
        QCOMPARE(exportFrames(sampleResult(), s).status().code, StatusCode::UsageError);
    }

    void failingWriterLeavesThePreviousExportIntact()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        ExportSettings s;
        s.destination = dir / "seq";
        QVERIFY(exportFrames(sampleResult({96, 64}, 3), s).ok());
        std::vector<std::vector<unsigned char>> before;
        const auto names = listFolder(s.destination);
        for (const auto &n : names)
            before.push_back(bytesOf(s.destination / n));

        // A new, different result; the disk fills up at the 3rd file.
        FailingFileSystem failing(3);
        auto r = exportFrames(sampleResult({96, 64}, 4), s, {}, nullptr, &failing);
        QVERIFY(!r.ok());
        QCOMPARE(r.status().code, StatusCode::Failure);
        const QString msg = QString::fromStdString(r.status().message);
        QVERIFY2(msg.contains(QStringLiteral("frame_0003.png")), qPrintable(msg));
        QVERIFY2(msg.contains(QStringLiteral("No space left on device")), qPrintable(msg));
        QCOMPARE(failing.writes(), 3); // stopped there
        QCOMPARE(listFolder(s.destination), names); // no .part left, nothing added
        for (size_t i = 0; i < names.size(); ++i)
            QVERIFY2(bytesOf(s.destination / names[i]) == before[i], names[i].c_str());

        // The same for an animated PNG (one write: it fails).
        ExportSettings a;
        a.format = ExportFormat::AnimatedPng;
        a.destination = dir / "anim.png";
        QVERIFY(exportFrames(sampleResult({96, 64}, 3), a).ok());
        const auto previous = bytesOf(a.destination);
        FailingFileSystem failFirst(1);
        r = exportFrames(sampleResult({96, 64}, 4), a, {}, nullptr, &failFirst);
        QVERIFY(!r.ok());
        QVERIFY(QString::fromStdString(r.status().message).contains(QStringLiteral("anim.png")));
        QCOMPARE(bytesOf(a.destination), previous);
        QVERIFY(!fs::exists(dir / "anim.png.part"));
    }

    void cancelLeavesNothingBehind()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        ExportSettings s;
        s.destination = dir / "seq";
        QVERIFY(exportFrames(sampleResult({96, 64}, 3), s).ok());
        const auto names = listFolder(s.destination);
        const auto first = bytesOf(s.destination / names[0]);

        CancelToken cancel;
        ExportCallbacks cb;
        cb.onProgress = [&](const ExportProgress &p) {
            if (p.framesDone == 4)
                cancel.cancel();
        };
        auto r = exportFrames(sampleResult({96, 64}, 4), s, cb, &cancel);
        QCOMPARE(r.status().code, StatusCode::Cancelled);
        QCOMPARE(listFolder(s.destination), names);
        QCOMPARE(bytesOf(s.destination / names[0]), first);

        for (ExportFormat f : {ExportFormat::AnimatedPng, ExportFormat::Mp4Video}) {
            ExportSettings v;
            v.format = f;
            v.destination = dir / (f == ExportFormat::AnimatedPng ? "a.png" : "a.mp4");
            CancelToken c2;
            ExportCallbacks cb2;
            cb2.onProgress = [&](const ExportProgress &p) {
                if (p.framesDone == 2)
                    c2.cancel();
            };
            r = exportFrames(sampleResult(), v, cb2, &c2);
            if (f == ExportFormat::Mp4Video && !mp4ExportAvailable())
                continue;
            QCOMPARE(r.status().code, StatusCode::Cancelled);
            QVERIFY(!fs::exists(v.destination));
        }
        QCOMPARE(listFolder(dir), (std::vector<std::string>{"seq"}));
    }

    void japaneseFolder()
    {
        QTemporaryDir tmp;
        ExportSettings s;
        s.destination = fs::path(tmp.path().toStdString()) / "書き出し" / "カット1";
        s.prefix = "中割り";
        auto r = exportFrames(sampleResult(), s);
        QVERIFY2(r.ok(), r.status().message.c_str());
        QVERIFY(fs::exists(s.destination / "中割り_0009.png"));
    }
};

QTEST_GUILESS_MAIN(TestExport)
#include "tst_export.moc"
