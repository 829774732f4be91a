#pragma once
// Training triplets and the paper's augmentation (SPEC.md §4).

#include <opencv2/core.hpp>

#include <memory>
#include <random>
#include <vector>

namespace ib {

struct Triplet {
    int first, middle, last; // drawing indices: inputs first and last, target middle
};

// (f_i, f_{i+1}, f_{i+2}) for i = 0..n-3, then (f_i, f_i, f_i) for i = 0..n-1.
std::vector<Triplet> paperTriplets(int drawingCount);

// How the two inputs are moved apart around the fixed target.
struct Motion {
    enum Kind { Translation, Rotation } kind = Translation;
    cv::Point2d shift;   // Δ (translation)
    double angle = 0;    // θ in radians (rotation)
    cv::Point2d centre;  // c (rotation)
};

// g(i, x) for i = 0 (first input), 1 (target), 2 (second input), sampled
// only over the crop window whose top-left corner is `cropOrigin` in the
// drawing's coordinates. Bilinear; outside the drawing is white.
//   translation: g(i,x) = f(x + (i−1)Δ)
//   rotation:    g(i,x) = f(R_{(i−1)θ}(x − c) + c)
cv::Mat augmentedCrop(const cv::Mat &drawing, int i, const Motion &motion, cv::Point cropOrigin, cv::Size crop);

struct AugmentationSettings {
    int translationRange = 40;
    double rotationDegrees = 0;
    double rotationProbability = 0;
    cv::Size crop{256, 256};
};

struct TrainingSample {
    cv::Mat first, target, second; // CV_32FC3 RGB, crop size
};

// Draws random samples. Not thread-safe; owned by the data thread.
class TripletSampler {
public:
    TripletSampler(std::shared_ptr<const std::vector<cv::Mat>> drawings, std::vector<Triplet> triplets,
                   AugmentationSettings settings, uint64_t seed);

    TrainingSample next();

    // RNG state, so a resumed run continues the same random sequence.
    std::string rngState() const;
    bool setRngState(const std::string &state);

private:
    std::shared_ptr<const std::vector<cv::Mat>> m_drawings;
    std::vector<Triplet> m_triplets;
    AugmentationSettings m_settings;
    std::mt19937_64 m_rng;
};

} // namespace ib
