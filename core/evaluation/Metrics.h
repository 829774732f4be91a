#pragma once
// Scores of one predicted frame against the true (held-out) frame, as used
// by `inbetween evaluate` (definitions: ../shared/REFERENCE.md, "Metrics
// used for line inbetweening", and issue 7).
//
// Images are drawings as everywhere in core: CV_32FC3, RGB, [0,1], white
// paper = 1. Prediction and target must have the same size.
//
// Thread-safety: every function here is pure (no shared state) and may be
// called from several threads at once. They use OpenCV functions, which may
// run on OpenCV's own thread pool (cv::setNumThreads is the caller's choice).

#include <opencv2/core.hpp>

#include <vector>

namespace ib {

// Line pixel where gray < threshold. 0.99 is the AnimeInbet threshold: any
// haze or grey paper counts as ink, which is the point of the measure.
constexpr double kLineThreshold = 0.99;
// The "binarised" chamfer: only clearly dark pixels are ink.
constexpr double kBinaryLineThreshold = 0.5;
// PSNR of identical images is infinite; a finite cap keeps means and JSON sane.
constexpr double kPsnrCapDb = 100.0;
// Chamfer figures are reported ×10⁵, as the papers do.
constexpr double kChamferScale = 1e5;

// Gray = 0.299 R + 0.587 G + 0.114 B (CV_32F, one channel).
cv::Mat grayOf(const cv::Mat &rgb);

// The two directed terms of the chamfer distance and the ink amounts.
//   D_X = Euclidean distance to the nearest line pixel of X (the image
//         diagonal d everywhere when X has none);
//   CD_t = Σ G·D_P / (H·W·d),  CD_p = Σ P·D_G / (H·W·d)
// with G, P the target's and the prediction's line masks.
struct ChamferTerms {
    double towardPrediction = 0; // CD_t: target ink, distance to the predicted ink
    double towardTarget = 0;     // CD_p: predicted ink, distance to the target ink
    long long predictedLinePixels = 0; // N_P
    long long targetLinePixels = 0;    // N_G

    // CD = (CD_t + CD_p) / 2 (unscaled).
    double chamfer() const { return (towardPrediction + towardTarget) / 2.0; }
    // WCD = (CD_t + CD_p) · sigmoid(|N_P − N_G| / min(N_P, N_G)) (TPS-Inbetween).
    // Equal ink amounts give CD; when exactly one image has no ink the ratio
    // is infinite and the factor is 1; when neither has ink it is 0.
    double weightedChamfer() const;
};

ChamferTerms chamferTerms(const cv::Mat &predicted, const cv::Mat &target, double lineThreshold = kLineThreshold);

// PSNR in dB over all pixels and channels of [0,1] RGB, capped at kPsnrCapDb.
double psnr(const cv::Mat &predicted, const cv::Mat &target);

// SSIM (Wang et al. 2004) on gray, 11×11 Gaussian window with σ = 1.5,
// C1 = 0.01², C2 = 0.03² for [0,1] data; the mean of the SSIM map over the
// positions where the whole window lies inside the image ("valid"), or
// over every pixel with replicated borders when the image is smaller than
// the window.
double ssim(const cv::Mat &predicted, const cv::Mat &target);

// Of the pixels where the target is paper (gray ≥ kLineThreshold), the
// fraction where the prediction is paper too. 1 when the target has no paper.
double paperWhiteness(const cv::Mat &predicted, const cv::Mat &target);

// Mean gray of the line pixels (gray < kLineThreshold) of each image: a
// faint or hazy prediction has a higher mean than the drawing it imitates.
// 1 (paper) for an image without line pixels.
struct LineDarkness {
    double predicted = 1;
    double target = 1;
};
LineDarkness lineDarkness(const cv::Mat &predicted, const cv::Mat &target);

// Every score of one frame, in the units the tables show.
struct FrameScores {
    double chamfer = 0;          // CD at gray < 0.99, ×10⁵
    double weightedChamfer = 0;  // WCD at gray < 0.99, ×10⁵
    double chamferBinary = 0;    // CD at gray < 0.5, ×10⁵
    double psnr = 0;             // dB
    double ssim = 0;
    double paperWhiteness = 1;   // fraction in [0,1]
    double predictedLineGray = 1; // mean gray of predicted line pixels
    double targetLineGray = 1;    // mean gray of the target's line pixels
    double inkRatio = 1;          // N_P / max(N_G, 1) at gray < 0.99 (thick or doubled lines > 1)
};

FrameScores scoreFrame(const cv::Mat &predicted, const cv::Mat &target);

// The field-by-field mean (an empty list gives default scores).
FrameScores meanScores(const std::vector<FrameScores> &scores);

} // namespace ib
