#include "evaluation/Metrics.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace ib {

namespace {

// Non-zero where the pixel is paper, zero where it is line: the input
// cv::distanceTransform wants (it measures the distance to the nearest zero).
cv::Mat paperMask(const cv::Mat &gray, double lineThreshold)
{
    cv::Mat paper;
    cv::compare(gray, lineThreshold, paper, cv::CMP_GE);
    return paper;
}

// Σ over the line pixels of the other image (the zeros of `paperOfOther`)
// of D_X, the exact Euclidean distance to the nearest line pixel of X
// (DIST_MASK_PRECISE is the exact algorithm, not the 3×3/5×5 chamfer
// approximation). Where X has no line pixel D_X is the diagonal everywhere;
// that case is summed in double, as a float image of it would round.
double sumOfDistances(const cv::Mat &paperOfX, long long linesOfX, const cv::Mat &paperOfOther, long long linesOfOther,
                      double diagonal)
{
    if (linesOfX == 0)
        return double(linesOfOther) * diagonal;
    cv::Mat distance;
    cv::distanceTransform(paperOfX, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    double sum = 0;
    for (int y = 0; y < distance.rows; ++y) {
        const float *d = distance.ptr<float>(y);
        const unsigned char *p = paperOfOther.ptr<unsigned char>(y);
        for (int x = 0; x < distance.cols; ++x)
            if (p[x] == 0)
                sum += double(d[x]);
    }
    return sum;
}

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

} // namespace

cv::Mat grayOf(const cv::Mat &rgb)
{
    CV_Assert(rgb.type() == CV_32FC3);
    cv::Mat gray;
    // Channel order is R, G, B in core.
    const cv::Matx13f weights(0.299f, 0.587f, 0.114f);
    cv::transform(rgb, gray, weights);
    return gray;
}

double ChamferTerms::weightedChamfer() const
{
    const long long fewer = std::min(predictedLinePixels, targetLinePixels);
    const long long difference = std::llabs(predictedLinePixels - targetLinePixels);
    if (difference == 0)
        return (towardPrediction + towardTarget) * 0.5; // sigmoid(0); covers "no ink in either"
    if (fewer == 0)
        return towardPrediction + towardTarget; // sigmoid(∞) = 1
    return (towardPrediction + towardTarget) * sigmoid(double(difference) / double(fewer));
}

ChamferTerms chamferTerms(const cv::Mat &predicted, const cv::Mat &target, double lineThreshold)
{
    CV_Assert(predicted.size() == target.size());
    const cv::Mat paperP = paperMask(grayOf(predicted), lineThreshold);
    const cv::Mat paperG = paperMask(grayOf(target), lineThreshold);
    const double H = target.rows, W = target.cols;
    const double diagonal = std::sqrt(H * H + W * W);
    const double normaliser = H * W * diagonal;

    ChamferTerms t;
    t.predictedLinePixels = (long long)(paperP.total()) - cv::countNonZero(paperP);
    t.targetLinePixels = (long long)(paperG.total()) - cv::countNonZero(paperG);
    t.towardPrediction = sumOfDistances(paperP, t.predictedLinePixels, paperG, t.targetLinePixels, diagonal) / normaliser;
    t.towardTarget = sumOfDistances(paperG, t.targetLinePixels, paperP, t.predictedLinePixels, diagonal) / normaliser;
    return t;
}

double psnr(const cv::Mat &predicted, const cv::Mat &target)
{
    CV_Assert(predicted.size() == target.size() && predicted.type() == target.type());
    cv::Mat diff;
    cv::subtract(predicted, target, diff, cv::noArray(), CV_64F);
    const double sse = diff.dot(diff);
    const double mse = sse / double(diff.total() * size_t(diff.channels()));
    if (mse <= 0)
        return kPsnrCapDb;
    return std::min(kPsnrCapDb, 10.0 * std::log10(1.0 / mse));
}

double ssim(const cv::Mat &predicted, const cv::Mat &target)
{
    CV_Assert(predicted.size() == target.size());
    constexpr double C1 = 0.01 * 0.01, C2 = 0.03 * 0.03;
    constexpr int window = 11;
    constexpr double sigma = 1.5;
    // Double precision: σ² = E[x²] − μ² cancels badly in float on flat paper.
    cv::Mat x, y;
    grayOf(predicted).convertTo(x, CV_64F);
    grayOf(target).convertTo(y, CV_64F);
    auto blur = [&](const cv::Mat &m) {
        cv::Mat out;
        cv::GaussianBlur(m, out, cv::Size(window, window), sigma, sigma, cv::BORDER_REPLICATE);
        return out;
    };
    const cv::Mat muX = blur(x), muY = blur(y);
    const cv::Mat xx = blur(x.mul(x)), yy = blur(y.mul(y)), xy = blur(x.mul(y));

    const int half = window / 2;
    cv::Rect region(0, 0, x.cols, x.rows);
    if (x.cols >= window && x.rows >= window)
        region = cv::Rect(half, half, x.cols - 2 * half, x.rows - 2 * half);
    double sum = 0;
    for (int r = region.y; r < region.y + region.height; ++r) {
        const double *mx = muX.ptr<double>(r), *my = muY.ptr<double>(r);
        const double *sxx = xx.ptr<double>(r), *syy = yy.ptr<double>(r), *sxy = xy.ptr<double>(r);
        for (int c = region.x; c < region.x + region.width; ++c) {
            const double varX = sxx[c] - mx[c] * mx[c];
            const double varY = syy[c] - my[c] * my[c];
            const double cov = sxy[c] - mx[c] * my[c];
            sum += ((2 * mx[c] * my[c] + C1) * (2 * cov + C2)) /
                   ((mx[c] * mx[c] + my[c] * my[c] + C1) * (varX + varY + C2));
        }
    }
    return sum / double(region.area());
}

double paperWhiteness(const cv::Mat &predicted, const cv::Mat &target)
{
    CV_Assert(predicted.size() == target.size());
    const cv::Mat paperP = paperMask(grayOf(predicted), kLineThreshold);
    const cv::Mat paperG = paperMask(grayOf(target), kLineThreshold);
    const int targetPaper = cv::countNonZero(paperG);
    if (targetPaper == 0)
        return 1.0;
    cv::Mat both;
    cv::bitwise_and(paperP, paperG, both);
    return double(cv::countNonZero(both)) / double(targetPaper);
}

LineDarkness lineDarkness(const cv::Mat &predicted, const cv::Mat &target)
{
    CV_Assert(predicted.size() == target.size());
    auto meanLineGray = [](const cv::Mat &rgb) {
        const cv::Mat gray = grayOf(rgb);
        cv::Mat line;
        cv::compare(gray, kLineThreshold, line, cv::CMP_LT);
        if (cv::countNonZero(line) == 0)
            return 1.0;
        return cv::mean(gray, line)[0];
    };
    return {meanLineGray(predicted), meanLineGray(target)};
}

FrameScores scoreFrame(const cv::Mat &predicted, const cv::Mat &target)
{
    FrameScores s;
    const ChamferTerms fine = chamferTerms(predicted, target, kLineThreshold);
    s.chamfer = fine.chamfer() * kChamferScale;
    s.weightedChamfer = fine.weightedChamfer() * kChamferScale;
    s.chamferBinary = chamferTerms(predicted, target, kBinaryLineThreshold).chamfer() * kChamferScale;
    s.psnr = psnr(predicted, target);
    s.ssim = ssim(predicted, target);
    s.paperWhiteness = paperWhiteness(predicted, target);
    const LineDarkness dark = lineDarkness(predicted, target);
    s.predictedLineGray = dark.predicted;
    s.targetLineGray = dark.target;
    if (fine.predictedLinePixels == 0 && fine.targetLinePixels == 0)
        s.inkRatio = 1.0;
    else
        s.inkRatio = double(fine.predictedLinePixels) / double(std::max(1LL, fine.targetLinePixels));
    return s;
}

FrameScores meanScores(const std::vector<FrameScores> &scores)
{
    if (scores.empty())
        return {};
    FrameScores m;
    m.chamfer = m.weightedChamfer = m.chamferBinary = m.psnr = m.ssim = 0;
    m.paperWhiteness = m.predictedLineGray = m.targetLineGray = m.inkRatio = 0;
    for (const FrameScores &s : scores) {
        m.chamfer += s.chamfer;
        m.weightedChamfer += s.weightedChamfer;
        m.chamferBinary += s.chamferBinary;
        m.psnr += s.psnr;
        m.ssim += s.ssim;
        m.paperWhiteness += s.paperWhiteness;
        m.predictedLineGray += s.predictedLineGray;
        m.targetLineGray += s.targetLineGray;
        m.inkRatio += s.inkRatio;
    }
    const double n = double(scores.size());
    m.chamfer /= n;
    m.weightedChamfer /= n;
    m.chamferBinary /= n;
    m.psnr /= n;
    m.ssim /= n;
    m.paperWhiteness /= n;
    m.predictedLineGray /= n;
    m.targetLineGray /= n;
    m.inkRatio /= n;
    return m;
}

} // namespace ib
