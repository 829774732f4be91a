#include "generation/Interpolator.h"

namespace ib {

std::vector<cv::Mat> Interpolator::inbetweens(const cv::Mat &first, const cv::Mat &second, int factor, const DrawingsAround &)
{
    const cv::Mat half = interpolate(first, second);
    if (factor == 2)
        return {half};
    return {interpolate(first, half), half, interpolate(half, second)};
}

std::vector<double> inbetweenFractions(int factor)
{
    std::vector<double> fractions;
    for (int k = 1; k < factor; ++k)
        fractions.push_back(double(k) / factor);
    return fractions;
}

} // namespace ib
