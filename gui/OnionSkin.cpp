#include "OnionSkin.h"

#include <algorithm>
#include <cmath>

namespace ib {

bool OnionSkinOptions::operator==(const OnionSkinOptions &o) const
{
    return enabled == o.enabled && showPrevious == o.showPrevious && showNext == o.showNext
           && previousCount == o.previousCount && nextCount == o.nextCount && previousTint == o.previousTint
           && nextTint == o.nextTint && tintStrength == o.tintStrength && maxOpacity == o.maxOpacity
           && minOpacity == o.minOpacity && showWhilePlaying == o.showWhilePlaying;
}

double onionOpacity(const OnionSkinOptions &options, int distance, int count)
{
    if (count <= 1)
        return std::clamp(options.maxOpacity, 0.0, 1.0);
    const double t = double(std::clamp(distance, 1, count) - 1) / double(count - 1);
    return std::clamp(options.maxOpacity + (options.minOpacity - options.maxOpacity) * t, 0.0, 1.0);
}

namespace {

struct Layer {
    QImage image; // Format_RGB32 or ARGB32
    float opacity;
    float tint[3];
    float strength;
};

QImage asRgb32(const QImage &image)
{
    if (image.format() == QImage::Format_RGB32 || image.format() == QImage::Format_ARGB32)
        return image;
    return image.convertToFormat(QImage::Format_RGB32);
}

inline int minOf(QRgb p) { return std::min({qRed(p), qGreen(p), qBlue(p)}); }

} // namespace

QImage composeOnionSkin(const QImage &currentIn, const std::vector<QImage> &previous, const std::vector<QImage> &next,
                        const OnionSkinOptions &options, const QColor &paper)
{
    if (currentIn.isNull())
        return {};
    const QImage current = asRgb32(currentIn);
    const int nPrev = std::min<int>(options.effectivePrevious(), int(previous.size()));
    const int nNext = std::min<int>(options.effectiveNext(), int(next.size()));

    std::vector<Layer> layers; // farthest first; previous before next at one distance
    const float strength = float(std::clamp(options.tintStrength, 0.0, 1.0));
    auto add = [&](const QImage &img, double opacity, const QColor &tint) {
        if (img.isNull() || opacity <= 0)
            return;
        layers.push_back({asRgb32(img), float(opacity), {float(tint.red()), float(tint.green()), float(tint.blue())}, strength});
    };
    for (int d = std::max(nPrev, nNext); d >= 1; --d) {
        if (d <= nPrev)
            add(previous[size_t(d - 1)], onionOpacity(options, d, nPrev), options.previousTint);
        if (d <= nNext)
            add(next[size_t(d - 1)], onionOpacity(options, d, nNext), options.nextTint);
    }

    // Paper, premultiplied.
    const float pa = float(paper.alpha()) / 255.f;
    const float paperRgb[3] = {float(paper.red()) * pa, float(paper.green()) * pa, float(paper.blue()) * pa};
    const float paperA = 255.f * pa;

    const int w = current.width(), h = current.height();
    QImage out(w, h, QImage::Format_ARGB32_Premultiplied);
    std::vector<const QRgb *> rows(layers.size());
    for (int y = 0; y < h; ++y) {
        const QRgb *cur = reinterpret_cast<const QRgb *>(current.constScanLine(y));
        QRgb *dst = reinterpret_cast<QRgb *>(out.scanLine(y));
        for (size_t i = 0; i < layers.size(); ++i)
            rows[i] = y < layers[i].image.height() ? reinterpret_cast<const QRgb *>(layers[i].image.constScanLine(y)) : nullptr;
        for (int x = 0; x < w; ++x) {
            const QRgb c = cur[x];
            const int mc = minOf(c);
            if (mc == 0 && pa == 1.f) { // opaque ink of the current drawing covers everything
                dst[x] = qRgb(qRed(c), qGreen(c), qBlue(c));
                continue;
            }
            float r = paperRgb[0], g = paperRgb[1], b = paperRgb[2], a = paperA;
            for (size_t i = 0; i < layers.size(); ++i) {
                if (!rows[i] || x >= layers[i].image.width())
                    continue;
                const QRgb p = rows[i][x];
                const int m = minOf(p);
                if (m == 255)
                    continue; // paper: nothing to draw
                const Layer &L = layers[i];
                const float coverage = float(255 - m) / 255.f;
                // Premultiplied ink (p − min) blended towards the tint, then faded.
                const float sr = L.opacity * ((1.f - L.strength) * float(qRed(p) - m) + L.strength * L.tint[0] * coverage);
                const float sg = L.opacity * ((1.f - L.strength) * float(qGreen(p) - m) + L.strength * L.tint[1] * coverage);
                const float sb = L.opacity * ((1.f - L.strength) * float(qBlue(p) - m) + L.strength * L.tint[2] * coverage);
                const float sa = L.opacity * coverage;
                r = sr + r * (1.f - sa);
                g = sg + g * (1.f - sa);
                b = sb + b * (1.f - sa);
                a = 255.f * sa + a * (1.f - sa);
            }
            if (mc != 255) {
                const float ca = float(255 - mc) / 255.f;
                r = float(qRed(c) - mc) + r * (1.f - ca);
                g = float(qGreen(c) - mc) + g * (1.f - ca);
                b = float(qBlue(c) - mc) + b * (1.f - ca);
                a = 255.f * ca + a * (1.f - ca);
            }
            auto q = [](float v) { return std::clamp(int(std::lround(v)), 0, 255); };
            const int qa = q(a);
            dst[x] = qRgba(std::min(q(r), qa), std::min(q(g), qa), std::min(q(b), qa), qa);
        }
    }
    return out;
}

} // namespace ib
