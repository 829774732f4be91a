// How far a line-art cut's lines move between consecutive cut drawings,
// measured with the motion alone's fused line-art flow (fuseLineFlows):
// the flow's length at every ink pixel (gray < kLineThreshold) of the first drawing
// of each pair, per pair and over the cut (docs/quality.md, "Shifts set
// from the cut's motion, not kept").
//
//   cut_motion SEQ [FACTOR]   the cut as `evaluate --factor FACTOR` takes it (2 or 4)
//
// Built against a configured build tree (tools/build.sh), from its build
// folder, with the link line of any of its tools:
//   cd build && c++ -std=gnu++17 -O2 -D_GLIBCXX_USE_CXX11_ABI=1 -I../core -isystem /usr/include/opencv4 \
//     -isystem /usr/include/torch/csrc/api/include -isystem /usr/include/x86_64-linux-gnu/qt6 \
//     -isystem /usr/include/x86_64-linux-gnu/qt6/QtCore -fPIC ../tools/quality-lab/cut_motion.cpp -o /tmp/cut_motion \
//     $(sed -n '/^build tools\/make-synthetic-sequence:/,/LINK_LIBRARIES/s/^ *LINK_LIBRARIES = //p' build.ninja | sed 's/"//g')
#include "evaluation/Evaluation.h"
#include "evaluation/Metrics.h"
#include "generation/MotionAlignment.h"
#include "io/Cut.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

using namespace ib;

static double percentile(std::vector<float> values, double p)
{
    if (values.empty())
        return 0;
    const size_t k = size_t(p * double(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + long(k), values.end());
    return values[k];
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: cut_motion SEQ [FACTOR]\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    const int factor = argc > 2 ? std::atoi(argv[2]) : 2;
    auto files = listCutFolder(dir);
    if (!files.ok()) {
        std::fprintf(stderr, "%s\n", files.status().message.c_str());
        return 1;
    }
    const HoldOutSplit split = holdOutSplit(int(files->size()), factor);
    if (split.cutFrames.size() < 2) {
        std::fprintf(stderr, "%s: no cut of two or more drawings at factor %d (2 or 4)\n", dir.c_str(), factor);
        return 1;
    }
    std::vector<std::filesystem::path> cutFiles;
    for (int frame : split.cutFrames)
        cutFiles.push_back((*files)[size_t(frame)]);
    auto loaded = loadCutFiles(dir, cutFiles);
    if (!loaded.ok()) {
        std::fprintf(stderr, "%s\n", loaded.status().message.c_str());
        return 1;
    }
    const std::vector<cv::Mat> &cut = loaded->drawings;
    MotionSettings motion;
    motion.flow = MotionFlow::Fused;
    MotionAligner aligner(DrawingMode::Scan, motion);
    std::vector<float> all, pairMedians;
    for (size_t i = 0; i + 1 < cut.size(); ++i) {
        const cv::Mat flow = aligner.flow(cut[i], cut[i + 1]);
        cv::Mat gray;
        cv::cvtColor(cut[i], gray, cv::COLOR_RGB2GRAY);
        std::vector<float> lengths;
        for (int y = 0; y < gray.rows; ++y)
            for (int x = 0; x < gray.cols; ++x)
                if (gray.at<float>(y, x) < float(kLineThreshold)) {
                    const cv::Vec2f v = flow.at<cv::Vec2f>(y, x);
                    lengths.push_back(std::hypot(v[0], v[1]));
                }
        all.insert(all.end(), lengths.begin(), lengths.end());
        pairMedians.push_back(float(percentile(lengths, 0.5)));
        std::printf("pair %zu: median %.1f p75 %.1f p90 %.1f px (%zu ink px)\n", i + 1, percentile(lengths, 0.5),
                    percentile(lengths, 0.75), percentile(lengths, 0.9), lengths.size());
    }
    std::printf("cut %s: median %.1f p75 %.1f p90 %.1f px; median of the pairs' medians %.1f px\n",
                dir.filename().c_str(), percentile(all, 0.5), percentile(all, 0.75), percentile(all, 0.9),
                percentile(pairMedians, 0.5));
}
