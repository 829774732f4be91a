#pragma once
// The paper's Table 1 (SPEC.md §2) as data. Row ℓ describes x^ℓ, the input
// of layer ℓ; layer ℓ maps x^ℓ to x^{ℓ+1}.

#include <array>
#include <vector>

namespace ib {

struct LayerRow {
    int index;
    int lowChannels;   // nc0: low-res stream channels of x^ℓ (0 = none)
    int highChannels;  // nc1: high-res stream channels of x^ℓ
    int stride;        // stride of layer ℓ (0 for the last row: no layer)
    int sizeDivisor;   // spatial size of x^ℓ = full size / sizeDivisor
};

// Rows 0..29 exactly as printed in the paper.
const std::array<LayerRow, 30> &paperLayerTable();

// Which layers are followed by a ×2 bilinear upsampling.
bool lowStreamUpsamplesAfter(int layer);   // 17, 20, 23
bool highStreamUpsamplesAfter(int layer);  // 17, 20, 23, 26

constexpr int kFirstLowLayer = 3;    // low-res stream: layers 3..25
constexpr int kLastLowLayer = 25;
constexpr int kFirstCrossLayer = 3;  // high-res layers 3..26 read x^{0,ℓ}
constexpr int kLastCrossLayer = 26;
constexpr int kLastHighLayer = 28;

// Channel counts after applying width multipliers to hidden layers.
// Input (6) and output (3) channel counts never change.
struct NetworkShape {
    double width = 1.0;         // multiplies every hidden channel count
    double lowStreamWidth = 1.0; // extra factor on low-res hidden channels (scan-rotate: 2)

    int lowChannels(int row) const;   // nc0 of x^row, scaled
    int highChannels(int row) const;  // nc1 of x^row, scaled
};

// Multiply-adds per full-resolution pixel of one forward pass, from the
// table (used by benchmarks and the README's cost figures).
double multiplyAddsPerPixel(const NetworkShape &shape);

} // namespace ib
