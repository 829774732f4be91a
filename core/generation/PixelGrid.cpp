#include "generation/PixelGrid.h"

#include <algorithm>

namespace ib {

namespace {

// Whether every k×k block of `image` holds one colour. Stops at the first
// pixel that differs from its block's top-left one, so a scan (never one
// colour per block) costs a few rows at most.
bool oneColourPerBlock(const cv::Mat &image, int k)
{
    for (int y = 0; y < image.rows; ++y) {
        const cv::Vec3f *row = image.ptr<cv::Vec3f>(y);
        const cv::Vec3f *blockRow = image.ptr<cv::Vec3f>(y - y % k);
        for (int x = 0; x < image.cols; ++x)
            if (row[x] != blockRow[x - x % k])
                return false;
    }
    return true;
}

} // namespace

int pixelBlockSize(const std::vector<cv::Mat> &drawings, int largest)
{
    if (drawings.empty())
        return 1;
    for (int k = largest; k >= 2; --k) {
        bool enlarged = true;
        for (const cv::Mat &d : drawings) {
            CV_Assert(d.type() == CV_32FC3);
            if (std::min(d.cols, d.rows) < 4 * k || !oneColourPerBlock(d, k)) {
                enlarged = false;
                break;
            }
        }
        if (enlarged)
            return k;
    }
    return 1;
}

cv::Mat averageOverBlocks(const cv::Mat &image, int block)
{
    CV_Assert(image.type() == CV_32FC3 && block >= 1);
    if (block == 1)
        return image.clone();
    cv::Mat out(image.size(), image.type());
    for (int y0 = 0; y0 < image.rows; y0 += block) {
        const int y1 = std::min(image.rows, y0 + block);
        for (int x0 = 0; x0 < image.cols; x0 += block) {
            const int x1 = std::min(image.cols, x0 + block);
            cv::Vec3d sum(0, 0, 0);
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    sum += cv::Vec3d(image.at<cv::Vec3f>(y, x));
            const cv::Vec3f mean(sum / double((y1 - y0) * (x1 - x0)));
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    out.at<cv::Vec3f>(y, x) = mean;
        }
    }
    return out;
}

PixelGridInterpolator::PixelGridInterpolator(std::unique_ptr<Interpolator> inner, int block)
    : m_inner(std::move(inner)), m_block(block)
{
}

cv::Mat PixelGridInterpolator::interpolate(const cv::Mat &first, const cv::Mat &second)
{
    return averageOverBlocks(m_inner->interpolate(first, second), m_block);
}

std::vector<cv::Mat> PixelGridInterpolator::inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                                       const DrawingsAround &around)
{
    std::vector<cv::Mat> frames = m_inner->inbetweens(first, second, factor, around);
    for (cv::Mat &frame : frames)
        frame = averageOverBlocks(frame, m_block);
    return frames;
}

std::unique_ptr<Interpolator> onPixelGrid(std::unique_ptr<Interpolator> inner, const std::vector<cv::Mat> &drawings,
                                          DrawingMode mode, int *block)
{
    const int k = mode == DrawingMode::Cel ? pixelBlockSize(drawings) : 1;
    if (block)
        *block = k;
    if (k == 1)
        return inner;
    return std::make_unique<PixelGridInterpolator>(std::move(inner), k);
}

std::unique_ptr<Interpolator> onPixelGrid(std::unique_ptr<NetworkInterpolator> network, const std::vector<cv::Mat> &drawings,
                                          const InferenceOptions &options, int *block)
{
    if (!options.alignInputs) {
        if (block)
            *block = 1;
        return network;
    }
    return onPixelGrid(std::unique_ptr<Interpolator>(std::move(network)), drawings, options.mode, block);
}

} // namespace ib
