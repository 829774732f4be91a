#pragma once
// The onion skin (light table): neighbouring drawings shown faintly,
// tinted, under the current one. A plain options struct and a compositing
// function of values, after Pencil2D's OnionSkinPainter; the viewer and the
// frame cache call it, and the test checks its pixels.
//
// The model: a drawing is ink on white paper. Each pixel's ink coverage is
// a = 1 − min(R, G, B) / 255 and its ink colour is the colour that, laid
// over white with coverage a, gives the pixel back ("colour to alpha").
// Layers are painted farthest first, previous before next at the same
// distance, with the ink of layer k recoloured towards its side's tint
// (by tintStrength) and its coverage scaled by the layer's opacity; the
// current drawing is painted last, untinted and at full opacity, so it is
// always on top and looks exactly as it does without the onion skin.
//
// Thread-safety: composeOnionSkin is a pure function, safe on any thread.

#include <QColor>
#include <QImage>
#include <QMetaType>

#include <vector>

namespace ib {

struct OnionSkinOptions {
    bool enabled = true;
    bool showPrevious = true;
    bool showNext = true;
    int previousCount = 2;  // drawings before the current one
    int nextCount = 2;      // drawings after it
    QColor previousTint = QColor(255, 0, 0);
    QColor nextTint = QColor(0, 0, 255);
    double tintStrength = 1.0; // 0 = original colours, 1 = all ink in the tint
    double maxOpacity = 0.5;   // the nearest drawing
    double minOpacity = 0.15;  // the farthest drawing
    bool showWhilePlaying = true;

    bool operator==(const OnionSkinOptions &o) const;
    bool operator!=(const OnionSkinOptions &o) const { return !(*this == o); }
    // Previous/next drawings the options ask for (0 when that side is off).
    int effectivePrevious() const { return enabled && showPrevious ? qMax(0, previousCount) : 0; }
    int effectiveNext() const { return enabled && showNext ? qMax(0, nextCount) : 0; }
};

// Opacity of the drawing at `distance` (1 = nearest) of `count` on one
// side: maxOpacity for the nearest, minOpacity for the farthest, linear in
// between; maxOpacity when count is 1.
double onionOpacity(const OnionSkinOptions &options, int distance, int count);

// Composites the current drawing over its neighbours on `paper`.
// previous/next are nearest first; null images are skipped, and images of
// another size are drawn at the top-left corner. A paper with alpha 0 gives
// a transparent background (premultiplied output) for the checkerboard.
// Returns Format_ARGB32_Premultiplied of the current drawing's size.
QImage composeOnionSkin(const QImage &current, const std::vector<QImage> &previous, const std::vector<QImage> &next,
                        const OnionSkinOptions &options, const QColor &paper = Qt::white);

} // namespace ib

Q_DECLARE_METATYPE(ib::OnionSkinOptions)
