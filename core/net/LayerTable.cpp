#include "net/LayerTable.h"

#include <algorithm>
#include <cmath>

namespace ib {

const std::array<LayerRow, 30> &paperLayerTable()
{
    static const std::array<LayerRow, 30> table = {{
        {0, 0, 6, 2, 1},      {1, 0, 8, 1, 2},      {2, 0, 8, 1, 2},      {3, 6, 8, 2, 2},
        {4, 40, 8, 1, 4},     {5, 80, 16, 1, 4},    {6, 80, 16, 2, 4},    {7, 160, 32, 1, 8},
        {8, 160, 32, 1, 8},   {9, 160, 32, 2, 8},   {10, 160, 32, 1, 16}, {11, 320, 64, 1, 16},
        {12, 640, 128, 1, 16}, {13, 640, 128, 1, 16}, {14, 640, 128, 1, 16}, {15, 640, 128, 1, 16},
        {16, 320, 64, 1, 16}, {17, 160, 32, 1, 16}, {18, 160, 32, 1, 8},  {19, 160, 32, 1, 8},
        {20, 80, 16, 1, 8},   {21, 80, 16, 1, 4},   {22, 80, 16, 1, 4},   {23, 40, 8, 1, 4},
        {24, 40, 8, 1, 2},    {25, 40, 8, 1, 2},    {26, 3, 24, 1, 2},    {27, 0, 24, 1, 1},
        {28, 0, 24, 1, 1},    {29, 0, 3, 0, 1},
    }};
    return table;
}

bool lowStreamUpsamplesAfter(int layer) { return layer == 17 || layer == 20 || layer == 23; }
bool highStreamUpsamplesAfter(int layer) { return layer == 17 || layer == 20 || layer == 23 || layer == 26; }

namespace {
int scaled(int channels, double factor) { return std::max(1, int(std::lround(channels * factor))); }
} // namespace

int NetworkShape::lowChannels(int row) const
{
    const int c = paperLayerTable()[row].lowChannels;
    // x^{0,3} (the half-size drawings) and x^{0,26} (the low-res output) are images.
    if (row == kFirstLowLayer || row == kLastLowLayer + 1 || c == 0)
        return c;
    return scaled(c, width * lowStreamWidth);
}

int NetworkShape::highChannels(int row) const
{
    const int c = paperLayerTable()[row].highChannels;
    if (row == 0 || row == kLastHighLayer + 1)
        return c;
    return scaled(c, width);
}

double multiplyAddsPerPixel(const NetworkShape &shape)
{
    const auto &t = paperLayerTable();
    double macs = 0;
    for (int l = 0; l <= kLastHighLayer; ++l) {
        // Output of layer l lives at the size of x^l divided by its stride.
        const double outDiv = double(t[l].sizeDivisor) * t[l].stride;
        const double outPixels = 1.0 / (outDiv * outDiv);
        int in = shape.highChannels(l);
        if (l >= kFirstCrossLayer && l <= kLastCrossLayer)
            in += shape.lowChannels(l);
        macs += outPixels * 9.0 * in * shape.highChannels(l + 1);
        if (l >= kFirstLowLayer && l <= kLastLowLayer)
            macs += outPixels * 9.0 * shape.lowChannels(l) * shape.lowChannels(l + 1);
    }
    return macs;
}

} // namespace ib
