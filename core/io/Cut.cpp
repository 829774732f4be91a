#include "io/Cut.h"
#include "io/ImageIo.h"
#include "util/Text.h"

#include <QCoreApplication>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>

namespace ib {

namespace {
struct CutText {
    Q_DECLARE_TR_FUNCTIONS(Cut)
};
} // namespace

const char *modeName(DrawingMode m) { return m == DrawingMode::Scan ? "scan" : "cel"; }

bool naturalLess(const std::string &a, const std::string &b)
{
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const unsigned char ca = a[i], cb = b[j];
        if (std::isdigit(ca) && std::isdigit(cb)) {
            size_t ie = i, je = j;
            while (ie < a.size() && std::isdigit((unsigned char)a[ie])) ++ie;
            while (je < b.size() && std::isdigit((unsigned char)b[je])) ++je;
            // Compare numerically without overflow: strip leading zeros, compare length, then digits.
            size_t is = i, js = j;
            while (is + 1 < ie && a[is] == '0') ++is;
            while (js + 1 < je && b[js] == '0') ++js;
            if (ie - is != je - js)
                return ie - is < je - js;
            const int cmp = a.compare(is, ie - is, b, js, je - js);
            if (cmp != 0)
                return cmp < 0;
            if (ie - i != je - j) // "01" before "1" only as a tie-break
                return ie - i > je - j;
            i = ie;
            j = je;
        } else {
            const int la = std::tolower(ca), lb = std::tolower(cb);
            if (la != lb)
                return la < lb;
            ++i;
            ++j;
        }
    }
    if ((a.size() - i) != (b.size() - j))
        return a.size() - i < b.size() - j;
    return a < b;
}

Result<std::vector<std::filesystem::path>> listCutFolder(const std::filesystem::path &folder)
{
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        return Status::badInput(toStd(CutText::tr("%1 is not a folder").arg(displayPath(folder))));
    std::vector<std::filesystem::path> files;
    for (const auto &entry : std::filesystem::directory_iterator(folder, ec)) {
        if (!entry.is_regular_file(ec))
            continue;
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        const std::string stem = entry.path().filename().string();
        if (!stem.empty() && stem[0] == '.')
            continue; // hidden files, editors' temporaries
        if (isDrawingExtension(ext))
            files.push_back(entry.path());
    }
    if (ec)
        return Status::badInput(toStd(CutText::tr("Cannot list %1: %2").arg(displayPath(folder), QString::fromStdString(ec.message()))));
    if (files.empty())
        return Status::badInput(toStd(CutText::tr("%1 holds no drawings (PNG, TIFF, JPEG or BMP)").arg(displayPath(folder))));
    std::sort(files.begin(), files.end(), [](const auto &x, const auto &y) { return naturalLess(x.filename().string(), y.filename().string()); });
    return files;
}

Result<Cut> loadCutFiles(const std::filesystem::path &folder, const std::vector<std::filesystem::path> &files)
{
    Cut cut;
    cut.folder = folder;
    for (const auto &file : files) {
        std::string note;
        auto drawing = loadDrawing(file, &note);
        if (!drawing.ok())
            return drawing.status();
        if (!note.empty())
            cut.notes.push_back(note);
        if (!cut.drawings.empty() && drawing->size() != cut.drawings.front().size()) {
            const cv::Size a = cut.drawings.front().size(), b = drawing->size();
            return Status::badInput(toStd(CutText::tr("Drawings differ in size: %1 is %2×%3 but %4 is %5×%6. "
                                                      "All drawings of a cut must have the same size.")
                                              .arg(displayPath(cut.files.front().filename())).arg(a.width).arg(a.height)
                                              .arg(displayPath(file.filename())).arg(b.width).arg(b.height)));
        }
        cut.files.push_back(file);
        cut.drawings.push_back(std::move(*drawing));
    }
    return cut;
}

Result<Cut> loadCut(const std::filesystem::path &folder)
{
    auto files = listCutFolder(folder);
    if (!files.ok())
        return files.status();
    return loadCutFiles(folder, *files);
}

DrawingMode detectMode(const Cut &cut)
{
    // Fraction of pixels that are neither paper nor ink: saturated colour or
    // mid-tone fills. Line art keeps this small (anti-aliased edges only).
    // Every fourth pixel is sampled, not averaged with its neighbours: an
    // average mixes close thin lines with the paper between them into the
    // mid-tones of a fill (on the shared sequences averaging put a line-art
    // cut at 10.5 %, over the threshold, and sampling at 6.3 %, while
    // the colour ones stay at 12.5 % and more).
    double filled = 0, total = 0;
    for (const cv::Mat &d : cut.drawings) {
        cv::Mat small;
        cv::resize(d, small, cv::Size(), 0.25, 0.25, cv::INTER_NEAREST);
        for (int y = 0; y < small.rows; ++y) {
            const cv::Vec3f *row = small.ptr<cv::Vec3f>(y);
            for (int x = 0; x < small.cols; ++x) {
                const cv::Vec3f p = row[x];
                const float mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
                const bool saturated = mx - mn > 0.15f;
                const bool midtone = mn > 0.25f && mx < 0.85f;
                filled += (saturated || midtone) ? 1 : 0;
                total += 1;
            }
        }
    }
    return (total > 0 && filled / total > 0.08) ? DrawingMode::Cel : DrawingMode::Scan;
}

Status checkTrainable(const Cut &cut)
{
    if (cut.count() < 3)
        return Status::badInput(toStd(CutText::tr("%1 has %n drawing(s); training needs at least 3, because the network "
                                                  "learns from triplets (two drawings and the one between them).", "", cut.count())
                                          .arg(displayPath(cut.folder))));
    return Status::success();
}

} // namespace ib
