#include "ImageConvert.h"

#include <opencv2/imgproc.hpp>

namespace ib {

QImage toQImage(const cv::Mat &rgb)
{
    if (rgb.empty())
        return {};
    cv::Mat bytes;
    if (rgb.depth() == CV_8U)
        bytes = rgb;
    else
        rgb.convertTo(bytes, CV_8U, 255.0);
    QImage image(bytes.cols, bytes.rows, QImage::Format_RGB32);
    if (image.isNull())
        return {};
    // Format_RGB32 is 0xffRRGGBB per pixel: B, G, R, A bytes on little-endian
    // machines; write straight into the image's memory.
#if Q_BYTE_ORDER == Q_BIG_ENDIAN
    for (int y = 0; y < bytes.rows; ++y) {
        QRgb *d = reinterpret_cast<QRgb *>(image.scanLine(y));
        const uchar *s = bytes.ptr<uchar>(y);
        for (int x = 0; x < bytes.cols; ++x, s += bytes.channels())
            d[x] = bytes.channels() == 1 ? qRgb(s[0], s[0], s[0]) : qRgb(s[0], s[1], s[2]);
    }
#else
    cv::Mat target(bytes.rows, bytes.cols, CV_8UC4, image.bits(), size_t(image.bytesPerLine()));
    cv::cvtColor(bytes, target, bytes.channels() == 1 ? cv::COLOR_GRAY2BGRA : cv::COLOR_RGB2BGRA);
#endif
    return image;
}

cv::Mat toDrawing(const QImage &image)
{
    if (image.isNull())
        return {};
    // Premultiplied colour plus (1 − alpha)·white: alpha over white, as core does.
    const QImage src = image.convertToFormat(QImage::Format_ARGB32_Premultiplied);
    QImage rgb(image.size(), QImage::Format_RGB888);
    for (int y = 0; y < src.height(); ++y) {
        const QRgb *s = reinterpret_cast<const QRgb *>(src.constScanLine(y));
        uchar *d = rgb.scanLine(y);
        for (int x = 0; x < src.width(); ++x, d += 3) {
            const int white = 255 - qAlpha(s[x]);
            d[0] = uchar(qRed(s[x]) + white);
            d[1] = uchar(qGreen(s[x]) + white);
            d[2] = uchar(qBlue(s[x]) + white);
        }
    }
    cv::Mat view(rgb.height(), rgb.width(), CV_8UC3, rgb.bits(), size_t(rgb.bytesPerLine()));
    cv::Mat out;
    view.convertTo(out, CV_32F, 1.0 / 255.0);
    return out;
}

} // namespace ib
