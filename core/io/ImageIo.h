#pragma once
// Decoding and encoding drawings. In core a drawing is a cv::Mat of type
// CV_32FC3, RGB order, values in [0,1], white paper = 1 (SPEC.md §1).

#include "util/Status.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace ib {

struct ImageInfo {
    int width = 0;
    int height = 0;
    std::string format;  // "PNG", "JPEG", "TIFF", "BMP"
};

// Largest drawing we accept (pixels). A 20000x15000 scan would need more
// than 10 GiB for training buffers; we refuse it with the figure instead of
// being killed by the kernel.
constexpr long long kMaxDrawingPixels = 120LL * 1000 * 1000;

// Reads the format and size from the file header without decoding pixels.
Result<ImageInfo> probeImage(const std::filesystem::path &path);

// Loads a drawing: 8 or 16 bit, gray/RGB/RGBA (alpha composited over white),
// palette PNG, CMYK JPEG, the first page of a multi-page TIFF.
// `note`, when given, receives a remark worth showing (e.g. pages ignored).
Result<cv::Mat> loadDrawing(const std::filesystem::path &path, std::string *note = nullptr);

// Same, from bytes already in memory (used by the fuzzer and the loader).
Result<cv::Mat> decodeDrawing(const std::vector<unsigned char> &bytes, const std::filesystem::path &nameForMessages,
                              std::string *note = nullptr);

// Encodes a drawing (CV_32FC3 RGB in [0,1], or CV_32FC4 RGBA for PNG and
// TIFF); the format follows the extension (.png 8 bit, .tif/.tiff 16 bit,
// .jpg, .bmp).
Result<std::vector<unsigned char>> encodeDrawing(const cv::Mat &rgb, const std::string &extension);

// Encodes and writes atomically.
Status saveDrawing(const std::filesystem::path &path, const cv::Mat &rgb);

// Extensions a cut folder may contain (lower case, with dot).
bool isDrawingExtension(const std::string &lowerExtension);

} // namespace ib
