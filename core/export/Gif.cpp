#include "export/Gif.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace ib {

namespace {

constexpr int kBinBits = 5;
constexpr int kBins = 1 << (3 * kBinBits);

int binOf(const cv::Vec3b &bgr)
{
    return (bgr[2] >> 3) << 10 | (bgr[1] >> 3) << 5 | (bgr[0] >> 3);
}

// Colours of a set of histogram bins: the box median cut splits.
struct Box {
    std::vector<int> bins;
    long long pixels = 0;
};

struct Histogram {
    std::vector<long long> count = std::vector<long long>(kBins, 0);
    std::vector<std::array<long long, 3>> sum = std::vector<std::array<long long, 3>>(kBins, {0, 0, 0}); // R, G, B

    double mean(int bin, int channel) const { return double(sum[size_t(bin)][size_t(channel)]) / double(count[size_t(bin)]); }
};

// Channel c (0 R, 1 G, 2 B) of a bin, in bin units.
int binChannel(int bin, int c) { return (bin >> (kBinBits * (2 - c))) & ((1 << kBinBits) - 1); }

std::vector<cv::Vec3b> medianCut(const Histogram &h, int colours)
{
    std::vector<Box> boxes(1);
    for (int b = 0; b < kBins; ++b)
        if (h.count[size_t(b)] > 0) {
            boxes[0].bins.push_back(b);
            boxes[0].pixels += h.count[size_t(b)];
        }
    auto extent = [&](const Box &box, int &channel) {
        int best = -1;
        for (int c = 0; c < 3; ++c) {
            int lo = 1 << kBinBits, hi = -1;
            for (int b : box.bins) {
                lo = std::min(lo, binChannel(b, c));
                hi = std::max(hi, binChannel(b, c));
            }
            if (hi - lo > best) {
                best = hi - lo;
                channel = c;
            }
        }
        return best;
    };
    while (int(boxes.size()) < colours) {
        // Split where it pays most: many pixels over a long side.
        int pick = -1, channel = 0;
        double score = 0;
        for (size_t i = 0; i < boxes.size(); ++i) {
            int c = 0;
            const int side = extent(boxes[i], c);
            if (side > 0 && double(side) * double(boxes[i].pixels) > score) {
                score = double(side) * double(boxes[i].pixels);
                pick = int(i);
                channel = c;
            }
        }
        if (pick < 0)
            break; // every box is one bin
        Box &box = boxes[size_t(pick)];
        std::sort(box.bins.begin(), box.bins.end(),
                  [&](int a, int b) { return binChannel(a, channel) < binChannel(b, channel); });
        long long half = 0;
        size_t cut = 0;
        while (cut + 1 < box.bins.size() && (half + h.count[size_t(box.bins[cut])]) * 2 <= box.pixels)
            half += h.count[size_t(box.bins[cut++])];
        cut = std::max<size_t>(cut, 1);
        // Never split between two bins of the same value along the axis.
        while (cut < box.bins.size() && binChannel(box.bins[cut], channel) == binChannel(box.bins[cut - 1], channel))
            ++cut;
        if (cut == box.bins.size()) {
            cut = 1;
            while (cut < box.bins.size() && binChannel(box.bins[cut], channel) == binChannel(box.bins[0], channel))
                ++cut;
        }
        Box other;
        other.bins.assign(box.bins.begin() + std::ptrdiff_t(cut), box.bins.end());
        box.bins.resize(cut);
        box.pixels = 0;
        for (int b : box.bins)
            box.pixels += h.count[size_t(b)];
        for (int b : other.bins)
            other.pixels += h.count[size_t(b)];
        boxes.push_back(std::move(other));
    }
    std::vector<cv::Vec3b> palette;
    for (const Box &box : boxes) {
        std::array<long long, 3> s{0, 0, 0};
        for (int b : box.bins)
            for (int c = 0; c < 3; ++c)
                s[size_t(c)] += h.sum[size_t(b)][size_t(c)];
        palette.push_back(cv::Vec3b(cv::saturate_cast<uchar>(double(s[0]) / double(box.pixels)),
                                    cv::saturate_cast<uchar>(double(s[1]) / double(box.pixels)),
                                    cv::saturate_cast<uchar>(double(s[2]) / double(box.pixels))));
    }
    return palette;
}

void putU16(std::vector<unsigned char> &out, int v)
{
    out.push_back(static_cast<unsigned char>(v & 0xFF));
    out.push_back(static_cast<unsigned char>((v >> 8) & 0xFF));
}

} // namespace

GifPalettedFrame paletteForGif(const cv::Mat &bgr8)
{
    CV_Assert(bgr8.type() == CV_8UC3);
    GifPalettedFrame frame;
    frame.indices.create(bgr8.size(), CV_8UC1);
    // Exact colours while there are few enough.
    std::unordered_map<std::uint32_t, unsigned char> exact;
    bool fits = true;
    for (int y = 0; y < bgr8.rows && fits; ++y) {
        const cv::Vec3b *row = bgr8.ptr<cv::Vec3b>(y);
        unsigned char *out = frame.indices.ptr<unsigned char>(y);
        for (int x = 0; x < bgr8.cols; ++x) {
            const std::uint32_t key = std::uint32_t(row[x][2]) << 16 | std::uint32_t(row[x][1]) << 8 | row[x][0];
            auto found = exact.find(key);
            if (found == exact.end()) {
                if (exact.size() == 256) {
                    fits = false;
                    break;
                }
                found = exact.emplace(key, static_cast<unsigned char>(exact.size())).first;
                frame.colours.push_back(cv::Vec3b(row[x][2], row[x][1], row[x][0]));
            }
            out[x] = found->second;
        }
    }
    if (fits)
        return frame;

    Histogram h;
    for (int y = 0; y < bgr8.rows; ++y) {
        const cv::Vec3b *row = bgr8.ptr<cv::Vec3b>(y);
        for (int x = 0; x < bgr8.cols; ++x) {
            const int b = binOf(row[x]);
            ++h.count[size_t(b)];
            h.sum[size_t(b)][0] += row[x][2];
            h.sum[size_t(b)][1] += row[x][1];
            h.sum[size_t(b)][2] += row[x][0];
        }
    }
    frame.colours = medianCut(h, 256);
    // Each occupied bin goes to the palette colour nearest its mean.
    std::vector<unsigned char> nearest(kBins, 0);
    for (int b = 0; b < kBins; ++b) {
        if (h.count[size_t(b)] == 0)
            continue;
        double best = 1e30;
        for (size_t i = 0; i < frame.colours.size(); ++i) {
            double d = 0;
            for (int c = 0; c < 3; ++c) {
                const double diff = h.mean(b, c) - frame.colours[i][c];
                d += diff * diff;
            }
            if (d < best) {
                best = d;
                nearest[size_t(b)] = static_cast<unsigned char>(i);
            }
        }
    }
    for (int y = 0; y < bgr8.rows; ++y) {
        const cv::Vec3b *row = bgr8.ptr<cv::Vec3b>(y);
        unsigned char *out = frame.indices.ptr<unsigned char>(y);
        for (int x = 0; x < bgr8.cols; ++x)
            out[x] = nearest[size_t(binOf(row[x]))];
    }
    return frame;
}

std::vector<unsigned char> gifLzw(const std::vector<unsigned char> &indices, int minCodeSize)
{
    CV_Assert(minCodeSize >= 2 && minCodeSize <= 8);
    const int clearCode = 1 << minCodeSize;
    const int endCode = clearCode + 1;
    constexpr int kMaxCodes = 4096;
    // children[code * 256 + next]: the code of that string plus one index,
    // 0 for none (no string's code is 0: the literals are their own codes
    // and nothing is ever added below endCode + 1).
    std::vector<std::uint16_t> children(size_t(kMaxCodes) * 256, 0);
    std::vector<unsigned char> out;
    std::uint32_t bits = 0;
    int bitCount = 0;
    int codeSize = minCodeSize + 1;
    int nextCode = endCode + 1;
    auto put = [&](int code) {
        bits |= std::uint32_t(code) << bitCount;
        bitCount += codeSize;
        while (bitCount >= 8) {
            out.push_back(static_cast<unsigned char>(bits & 0xFF));
            bits >>= 8;
            bitCount -= 8;
        }
    };
    put(clearCode);
    if (!indices.empty()) {
        int prefix = indices[0];
        for (size_t i = 1; i < indices.size(); ++i) {
            const int next = indices[i];
            const size_t slot = size_t(prefix) * 256 + size_t(next);
            if (children[slot] != 0) {
                prefix = children[slot];
                continue;
            }
            put(prefix);
            children[slot] = static_cast<std::uint16_t>(nextCode++);
            // The decoder adds each string one code later than here, so it
            // widens its codes when this side has gone one past the width.
            if (nextCode > (1 << codeSize) && codeSize < 12)
                ++codeSize;
            if (nextCode == kMaxCodes) {
                put(clearCode);
                std::fill(children.begin(), children.end(), 0);
                codeSize = minCodeSize + 1;
                nextCode = endCode + 1;
            }
            prefix = next;
        }
        put(prefix);
    }
    put(endCode);
    if (bitCount > 0)
        out.push_back(static_cast<unsigned char>(bits & 0xFF));
    return out;
}

std::vector<int> gifFrameDelays(double fps, int count)
{
    std::vector<int> delays;
    long previous = 0;
    for (int k = 1; k <= count; ++k) {
        const long at = std::lround(100.0 * k / fps);
        delays.push_back(int(std::clamp(at - previous, 2L, 65535L)));
        previous += delays.back();
    }
    return delays;
}

GifWriter::GifWriter(cv::Size size) : m_size(size)
{
    CV_Assert(size.width > 0 && size.height > 0 && size.width <= 65535 && size.height <= 65535);
    const char header[] = "GIF89a";
    m_bytes.assign(header, header + 6);
    putU16(m_bytes, size.width);
    putU16(m_bytes, size.height);
    m_bytes.push_back(0x00); // no global colour table: every frame has its own
    m_bytes.push_back(0x00); // background colour index
    m_bytes.push_back(0x00); // pixel aspect ratio: square
    // NETSCAPE2.0 application extension: loop forever, as a preview should.
    const unsigned char loop[] = {0x21, 0xFF, 0x0B, 'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0', 0x03, 0x01, 0x00, 0x00, 0x00};
    m_bytes.insert(m_bytes.end(), std::begin(loop), std::end(loop));
}

void GifWriter::addFrame(const cv::Mat &bgr8, int delayCentiseconds)
{
    CV_Assert(bgr8.type() == CV_8UC3 && bgr8.size() == m_size);
    const GifPalettedFrame frame = paletteForGif(bgr8);
    // Graphic control: keep the frame (it covers the canvas), no
    // transparency, the delay.
    m_bytes.insert(m_bytes.end(), {0x21, 0xF9, 0x04, 0x04});
    putU16(m_bytes, std::clamp(delayCentiseconds, 0, 65535));
    m_bytes.insert(m_bytes.end(), {0x00, 0x00});
    // Image descriptor with a local colour table of 256 entries.
    m_bytes.push_back(0x2C);
    putU16(m_bytes, 0);
    putU16(m_bytes, 0);
    putU16(m_bytes, m_size.width);
    putU16(m_bytes, m_size.height);
    m_bytes.push_back(0x80 | 0x07);
    for (size_t i = 0; i < 256; ++i) {
        const cv::Vec3b c = i < frame.colours.size() ? frame.colours[i] : cv::Vec3b(0, 0, 0);
        m_bytes.insert(m_bytes.end(), {c[0], c[1], c[2]});
    }
    std::vector<unsigned char> indices(frame.indices.total());
    for (int y = 0; y < frame.indices.rows; ++y)
        std::copy_n(frame.indices.ptr<unsigned char>(y), frame.indices.cols, indices.begin() + std::ptrdiff_t(y) * frame.indices.cols);
    const std::vector<unsigned char> data = gifLzw(indices, 8);
    m_bytes.push_back(8);
    for (size_t at = 0; at < data.size(); at += 255) {
        const size_t len = std::min<size_t>(255, data.size() - at);
        m_bytes.push_back(static_cast<unsigned char>(len));
        m_bytes.insert(m_bytes.end(), data.begin() + std::ptrdiff_t(at), data.begin() + std::ptrdiff_t(at + len));
    }
    m_bytes.push_back(0x00); // end of the image data
}

std::vector<unsigned char> GifWriter::finish()
{
    m_bytes.push_back(0x3B);
    return std::move(m_bytes);
}

} // namespace ib
