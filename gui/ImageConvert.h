#pragma once
// Conversions between core's drawings (cv::Mat CV_32FC3, RGB, [0,1]) and
// the QImages the widgets paint. Thread-safe: pure functions on values.

#include <QImage>

#include <opencv2/core.hpp>

namespace ib {

// An opaque QImage::Format_RGB32 copy of a CV_32FC3 RGB [0,1] drawing (also
// accepts CV_8UC3 RGB). Values are clamped and rounded to 8 bits.
QImage toQImage(const cv::Mat &rgb);

// A CV_32FC3 RGB [0,1] copy of any QImage (alpha composited over white).
cv::Mat toDrawing(const QImage &image);

// Bytes a QImage holds (for cache accounting).
inline qint64 imageBytes(const QImage &image) { return qint64(image.sizeInBytes()); }

} // namespace ib
