#include "training/Augmentation.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <sstream>

namespace ib {

std::vector<Triplet> paperTriplets(int n)
{
    std::vector<Triplet> t;
    for (int i = 0; i + 2 < n; ++i)
        t.push_back({i, i + 1, i + 2});
    for (int i = 0; i < n; ++i)
        t.push_back({i, i, i});
    return t;
}

cv::Mat augmentedCrop(const cv::Mat &drawing, int i, const Motion &motion, cv::Point cropOrigin, cv::Size crop)
{
    const double k = double(i - 1);
    // M maps a crop pixel p to the source position: src = A·p + b.
    cv::Matx23d m;
    if (motion.kind == Motion::Translation) {
        m = cv::Matx23d(1, 0, cropOrigin.x + k * motion.shift.x, 0, 1, cropOrigin.y + k * motion.shift.y);
    } else {
        const double phi = k * motion.angle;
        const double c = std::cos(phi), s = std::sin(phi);
        // src = R(p + o − c) + c
        const double ox = cropOrigin.x - motion.centre.x, oy = cropOrigin.y - motion.centre.y;
        m = cv::Matx23d(c, -s, c * ox - s * oy + motion.centre.x, s, c, s * ox + c * oy + motion.centre.y);
    }
    cv::Mat out;
    cv::warpAffine(drawing, out, cv::Mat(m), crop, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                   cv::Scalar(1.0, 1.0, 1.0));
    return out;
}

TripletSampler::TripletSampler(std::shared_ptr<const std::vector<cv::Mat>> drawings, std::vector<Triplet> triplets,
                               AugmentationSettings settings, uint64_t seed)
    : m_drawings(std::move(drawings)), m_triplets(std::move(triplets)), m_settings(settings), m_rng(seed)
{
}

TrainingSample TripletSampler::next()
{
    const Triplet t = m_triplets[std::uniform_int_distribution<size_t>(0, m_triplets.size() - 1)(m_rng)];
    const cv::Size size = (*m_drawings)[t.middle].size();

    Motion motion;
    const bool rotate = m_settings.rotationDegrees > 0 &&
                        std::uniform_real_distribution<double>(0, 1)(m_rng) < m_settings.rotationProbability;
    if (rotate) {
        motion.kind = Motion::Rotation;
        const double range = m_settings.rotationDegrees * M_PI / 180.0;
        motion.angle = std::uniform_real_distribution<double>(-range, range)(m_rng);
        motion.centre = {std::uniform_real_distribution<double>(0, size.width)(m_rng),
                         std::uniform_real_distribution<double>(0, size.height)(m_rng)};
    } else {
        std::uniform_int_distribution<int> shift(-m_settings.translationRange, m_settings.translationRange);
        motion.shift.x = shift(m_rng);
        motion.shift.y = shift(m_rng);
    }
    const cv::Size crop = m_settings.crop;
    const int maxX = std::max(0, size.width - crop.width), maxY = std::max(0, size.height - crop.height);
    const cv::Point origin(std::uniform_int_distribution<int>(0, maxX)(m_rng), std::uniform_int_distribution<int>(0, maxY)(m_rng));

    TrainingSample s;
    s.first = augmentedCrop((*m_drawings)[t.first], 0, motion, origin, crop);
    s.target = augmentedCrop((*m_drawings)[t.middle], 1, motion, origin, crop);
    s.second = augmentedCrop((*m_drawings)[t.last], 2, motion, origin, crop);
    return s;
}

std::string TripletSampler::rngState() const
{
    std::ostringstream out;
    out << m_rng;
    return out.str();
}

bool TripletSampler::setRngState(const std::string &state)
{
    std::istringstream in(state);
    std::mt19937_64 rng;
    in >> rng;
    if (in.fail())
        return false;
    m_rng = rng;
    return true;
}

} // namespace ib
