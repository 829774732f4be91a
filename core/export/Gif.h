#pragma once
// Animated GIF for previews that chat programs and review tools play
// everywhere: each frame with its own 256-colour table (exact where a
// frame has at most 256 colours, as line art's greys and flat cels do;
// median cut otherwise), no dithering (dither noise crawls from frame to
// frame), looping forever. GIF has only on/off transparency, so
// transparent paper is not offered for it (Export.h).
//
// Thread-safety: plain functions and a value-type writer; no shared state.

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace ib {

// A frame in palette form: `indices` (CV_8UC1) into `colours` (RGB).
struct GifPalettedFrame {
    std::vector<cv::Vec3b> colours;  // 1 to 256 entries
    cv::Mat indices;
};

// One frame's colour table. An 8-bit BGR image with at most 256 distinct
// colours keeps them exactly; with more, median cut over its colours
// (5 bits a channel) gives 256, each pixel taking the nearest.
GifPalettedFrame paletteForGif(const cv::Mat &bgr8);

// GIF's variable-length LZW (GIF89a, appendix F) of palette indices below
// 2^minCodeSize, starting with a clear code and ending with the end code,
// packed least significant bit first. Not yet cut into sub-blocks.
std::vector<unsigned char> gifLzw(const std::vector<unsigned char> &indices, int minCodeSize);

// Delays in hundredths of a second for `count` frames at `fps`, rounded so
// that they add up to the right running time (24 fps: 4, 4, 5, 4, 4, 4 …)
// and never below 2, which browsers would stretch to 10.
std::vector<int> gifFrameDelays(double fps, int count);

// Builds the file in memory, frame by frame.
class GifWriter {
public:
    explicit GifWriter(cv::Size size);
    // An 8-bit BGR frame of the writer's size.
    void addFrame(const cv::Mat &bgr8, int delayCentiseconds);
    std::vector<unsigned char> finish();

private:
    cv::Size m_size;
    std::vector<unsigned char> m_bytes;
};

} // namespace ib
