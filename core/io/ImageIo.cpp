#include "io/ImageIo.h"
#include "io/AtomicFile.h"
#include "util/Text.h"

#include <QCoreApplication>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>

namespace ib {

namespace {
struct ImageText {
    Q_DECLARE_TR_FUNCTIONS(ImageIo)
};

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

uint32_t be32(const unsigned char *p) { return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3]; }
uint16_t be16(const unsigned char *p) { return uint16_t((p[0] << 8) | p[1]); }
uint32_t le32(const unsigned char *p) { return uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16) | (uint32_t(p[3]) << 24); }

std::string formatFromMagic(const std::vector<unsigned char> &b)
{
    if (b.size() >= 8 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G')
        return "PNG";
    if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF)
        return "JPEG";
    if (b.size() >= 4 && ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) || (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42)))
        return "TIFF";
    if (b.size() >= 2 && b[0] == 'B' && b[1] == 'M')
        return "BMP";
    return {};
}

std::string formatFromExtension(const std::string &ext)
{
    if (ext == ".png") return "PNG";
    if (ext == ".jpg" || ext == ".jpeg") return "JPEG";
    if (ext == ".tif" || ext == ".tiff") return "TIFF";
    if (ext == ".bmp") return "BMP";
    return {};
}

// Width and height from the header; {0,0} when the header does not say.
cv::Size sizeFromHeader(const std::vector<unsigned char> &b, const std::string &format)
{
    if (format == "PNG" && b.size() >= 24)
        return {int(std::min<uint32_t>(be32(&b[16]), 1u << 30)), int(std::min<uint32_t>(be32(&b[20]), 1u << 30))};
    if (format == "BMP" && b.size() >= 26) {
        const int32_t w = int32_t(le32(&b[18]));
        const int32_t h = int32_t(le32(&b[22]));
        return {std::abs(w), std::abs(h)};
    }
    if (format == "JPEG") {
        size_t i = 2;
        while (i + 9 < b.size()) {
            if (b[i] != 0xFF) { ++i; continue; }
            const unsigned char marker = b[i + 1];
            if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0xFF) { ++i; continue; }
            const uint16_t len = be16(&b[i + 2]);
            if ((marker >= 0xC0 && marker <= 0xCF) && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
                return {be16(&b[i + 7]), be16(&b[i + 5])};
            i += 2 + len;
        }
    }
    return {0, 0};
}

// Truncation checks the decoders themselves are lenient about.
bool looksTruncated(const std::vector<unsigned char> &b, const std::string &format)
{
    if (format == "PNG") {
        static const unsigned char iend[] = {'I', 'E', 'N', 'D'};
        // IEND sits in the last 12 bytes of a complete PNG.
        const auto from = b.size() > 64 ? b.end() - 64 : b.begin();
        return std::search(from, b.end(), std::begin(iend), std::end(iend)) == b.end();
    }
    if (format == "JPEG") {
        // The last marker must be EOI (FFD9); some writers pad with zeros after it.
        size_t end = b.size();
        while (end > 2 && b[end - 1] == 0)
            --end;
        return end < 4 || !(b[end - 2] == 0xFF && b[end - 1] == 0xD9);
    }
    return false;
}

uint16_t le16(const unsigned char *p) { return uint16_t(p[0] | (p[1] << 8)); }

// Walks the chain of image directories of a TIFF file.
int tiffPageCount(const std::vector<unsigned char> &b)
{
    if (b.size() < 8)
        return 0;
    const bool little = b[0] == 'I';
    auto u16 = [&](size_t at) { return little ? le16(&b[at]) : be16(&b[at]); };
    auto u32 = [&](size_t at) { return little ? le32(&b[at]) : be32(&b[at]); };
    size_t offset = u32(4);
    int pages = 0;
    while (offset != 0 && offset + 2 <= b.size() && pages < 10000) {
        const size_t entries = u16(offset);
        const size_t next = offset + 2 + entries * 12;
        if (next + 4 > b.size())
            break;
        ++pages;
        const size_t following = u32(next);
        if (following <= offset) // a loop or garbage: stop
            break;
        offset = following;
    }
    return pages;
}

QString formatMegabytes(double bytes) { return QString::number(bytes / (1024.0 * 1024.0 * 1024.0), 'f', 1); }
} // namespace

bool isDrawingExtension(const std::string &e)
{
    return !formatFromExtension(e).empty();
}

Result<ImageInfo> probeImage(const std::filesystem::path &path)
{
    auto bytes = readFileBytes(path);
    if (!bytes.ok())
        return bytes.status();
    const std::string format = formatFromMagic(*bytes);
    if (format.empty())
        return Status::badInput(toStd(ImageText::tr("%1 is not a PNG, TIFF, JPEG or BMP image").arg(displayPath(path))));
    cv::Size s = sizeFromHeader(*bytes, format);
    if (s.width == 0) {
        cv::Mat m = cv::imdecode(*bytes, cv::IMREAD_UNCHANGED);
        s = m.size();
    }
    return ImageInfo{s.width, s.height, format};
}

Result<cv::Mat> decodeDrawing(const std::vector<unsigned char> &bytes, const std::filesystem::path &path, std::string *note)
{
    const QString name = displayPath(path);
    if (bytes.empty())
        return Status::badInput(toStd(ImageText::tr("%1 is empty (0 bytes)").arg(name)));
    const std::string format = formatFromMagic(bytes);
    if (format.empty())
        return Status::badInput(toStd(ImageText::tr("%1 is not a PNG, TIFF, JPEG or BMP image").arg(name)));
    const std::string extFormat = formatFromExtension(lower(path.extension().string()));
    if (!extFormat.empty() && extFormat != format)
        return Status::badInput(toStd(ImageText::tr("%1 holds a %2 image but its name says %3; rename it to match its content")
                                          .arg(name, QString::fromStdString(format), QString::fromStdString(extFormat))));
    if (looksTruncated(bytes, format))
        return Status::badInput(toStd(ImageText::tr("%1 is truncated or damaged (the %2 data ends early)")
                                          .arg(name, QString::fromStdString(format))));
    const cv::Size headerSize = sizeFromHeader(bytes, format);
    const long long pixels = (long long)headerSize.width * headerSize.height;
    if (pixels > kMaxDrawingPixels) {
        // Training keeps several float copies of every drawing; say what it would take.
        const double needed = double(pixels) * 3 * 4 * 6;
        return Status::badInput(toStd(ImageText::tr("%1 is %2×%3 pixels; drawings this large would need about %4 GiB of memory. "
                                                    "Scan at a lower resolution (at most %5 megapixels).")
                                          .arg(name).arg(headerSize.width).arg(headerSize.height)
                                          .arg(formatMegabytes(needed)).arg(kMaxDrawingPixels / 1000000)));
    }

    cv::Mat raw;
    try {
        raw = cv::imdecode(bytes, cv::IMREAD_UNCHANGED); // the first page of a TIFF
        const int pages = format == "TIFF" ? tiffPageCount(bytes) : 1;
        if (pages > 1 && note)
            *note = toStd(ImageText::tr("%1 has %2 pages; only the first is used").arg(name).arg(pages));
    } catch (const cv::Exception &) {
        raw.release();
    }
    if (raw.empty())
        return Status::badInput(toStd(ImageText::tr("%1 cannot be decoded as %2 (damaged or unsupported variant)")
                                          .arg(name, QString::fromStdString(format))));
    if ((long long)raw.total() > kMaxDrawingPixels)
        return Status::badInput(toStd(ImageText::tr("%1 is too large (%2×%3 pixels)").arg(name).arg(raw.cols).arg(raw.rows)));

    double scale = 1.0;
    switch (raw.depth()) {
    case CV_8U: scale = 1.0 / 255.0; break;
    case CV_16U: scale = 1.0 / 65535.0; break;
    case CV_32F: scale = 1.0; break;
    default:
        return Status::badInput(toStd(ImageText::tr("%1 uses an unsupported sample format").arg(name)));
    }
    cv::Mat f;
    raw.convertTo(f, CV_32F, scale);

    cv::Mat rgb;
    switch (f.channels()) {
    case 1: cv::cvtColor(f, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(f, rgb, cv::COLOR_BGR2RGB); break;
    case 4: {
        std::vector<cv::Mat> ch;
        cv::split(f, ch); // B G R A
        cv::Mat alpha = ch[3];
        cv::Mat inv = 1.0 - alpha;
        std::vector<cv::Mat> out(3);
        for (int c = 0; c < 3; ++c)
            out[c] = ch[2 - c].mul(alpha) + inv; // over white
        cv::merge(out, rgb);
        break;
    }
    default:
        return Status::badInput(toStd(ImageText::tr("%1 has %2 channels; expected gray, RGB or RGBA").arg(name).arg(f.channels())));
    }
    cv::min(cv::max(rgb, 0.0), 1.0, rgb);
    return rgb;
}

Result<cv::Mat> loadDrawing(const std::filesystem::path &path, std::string *note)
{
    auto bytes = readFileBytes(path);
    if (!bytes.ok())
        return bytes.status();
    return decodeDrawing(*bytes, path, note);
}

Result<std::vector<unsigned char>> encodeDrawing(const cv::Mat &rgb, const std::string &extensionIn)
{
    const std::string ext = lower(extensionIn);
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, rgb.channels() == 4 ? cv::COLOR_RGBA2BGRA : cv::COLOR_RGB2BGR);
    cv::Mat out;
    std::vector<int> params;
    if (ext == ".tif" || ext == ".tiff") {
        bgr.convertTo(out, CV_16U, 65535.0);
    } else {
        bgr.convertTo(out, CV_8U, 255.0);
        if (ext == ".png")
            params = {cv::IMWRITE_PNG_COMPRESSION, 3};
    }
    std::vector<unsigned char> bytes;
    try {
        if (!cv::imencode(ext, out, bytes, params))
            return Status::failure(toStd(ImageText::tr("Cannot encode an image as %1").arg(QString::fromStdString(ext))));
    } catch (const cv::Exception &e) {
        return Status::failure(toStd(ImageText::tr("Cannot encode an image as %1: %2").arg(QString::fromStdString(ext), QString::fromStdString(e.msg))));
    }
    return bytes;
}

Status saveDrawing(const std::filesystem::path &path, const cv::Mat &rgb)
{
    auto bytes = encodeDrawing(rgb, path.extension().string());
    if (!bytes.ok())
        return bytes.status();
    return writeFileAtomic(path, *bytes);
}

} // namespace ib
