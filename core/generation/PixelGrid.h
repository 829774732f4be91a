#pragma once
// Cels that are pixel art enlarged by whole blocks (every pixel repeated
// into a k×k square, as sprites are shown at a larger size) get inbetweens
// on that same grid: each k×k block of a generated frame is replaced by its
// mean. Wherever the real inbetween is drawn on the grid too (one colour per
// block), this can only lower its squared error, since the mean of a block
// is the closest single colour to the pixels in it; and the frame looks like
// the drawings, square pixels and all, instead of a moved sprite smeared
// across block edges. Line art keeps its own pixels: a block's mean turns
// a line's edge into a grey square (docs/quality.md, "Pixel art").

#include "generation/Interpolator.h"
#include "generation/NetworkInterpolator.h"
#include "io/Cut.h"

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace ib {

// The largest k from 2 to `largest` such that in every drawing each k×k
// block (aligned to the top-left corner; partial blocks at the right and
// bottom edges) is one colour; 1 when there is none. Drawings whose shorter
// side is under four blocks do not count as enlarged at that k.
int pixelBlockSize(const std::vector<cv::Mat> &drawings, int largest = 16);

// Every k×k block of a CV_32FC3 image (aligned as above) replaced by its mean.
cv::Mat averageOverBlocks(const cv::Mat &image, int block);

// Another interpolator's frames, each averaged over the cut's blocks.
// Thread-safety: that of the interpolator it wraps.
class PixelGridInterpolator : public Interpolator {
public:
    PixelGridInterpolator(std::unique_ptr<Interpolator> inner, int block);

    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override;
    std::vector<cv::Mat> inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                    const DrawingsAround &around = {}) override;
    std::string name() const override { return m_inner->name(); }

    int block() const { return m_block; }
    const Interpolator &inner() const { return *m_inner; }

private:
    std::unique_ptr<Interpolator> m_inner;
    int m_block;
};

// `inner` on the cut's pixel grid when the cut is cels of enlarged pixel art
// (pixelBlockSize above 1); otherwise `inner` itself. `block`, when given,
// receives the block size (1 when unchanged).
std::unique_ptr<Interpolator> onPixelGrid(std::unique_ptr<Interpolator> inner, const std::vector<cv::Mat> &drawings,
                                          DrawingMode mode, int *block = nullptr);
// A network's frames go on the grid only with aligned inputs (the aligned
// presets, whose output is the motion's, corrected); the paper's presets
// keep their output exactly as SPEC.md has it.
std::unique_ptr<Interpolator> onPixelGrid(std::unique_ptr<NetworkInterpolator> network, const std::vector<cv::Mat> &drawings,
                                          const InferenceOptions &options, int *block = nullptr);

} // namespace ib
