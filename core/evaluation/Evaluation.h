#pragma once
// Hold-out evaluation on a real sequence (issues 2 and 7): keep some frames
// as the cut, predict the frames between them with each method, and score
// the predictions against the real frames.
//
//   factor 2: the cut is frames 0, 2, 4, … (the 1st, 3rd, 5th, … drawing);
//             each frame between two cut drawings is a target at 1/2.
//   factor 4: the cut is frames 0, 4, 8, …; the three frames between two
//             cut drawings are targets at 1/4, 1/2, 3/4, predicted as the
//             app generates them, through inbetweensForPair (the network
//             and the baselines in SPEC.md §5's order, 1/4 and 3/4 from the
//             generated 1/2; the motion alone each from the pair itself).
// Frames after the last cut drawing are not targets (nothing follows them);
// cyclic sequences are not wrapped around.
//
// Thread-safety: the functions are reentrant; evaluateMethods calls the
// interpolators from the calling thread only.

#include "evaluation/Metrics.h"
#include "generation/Interpolator.h"
#include "io/Cut.h"
#include "util/CancelToken.h"
#include "util/Status.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ib {

// A held-out frame and the two cut drawings around it (indices into the
// whole sequence).
struct HoldOutTarget {
    int frame = 0;
    int before = 0;
    int after = 0;
    double fraction = 0.5; // (frame − before) / (after − before)
};

struct HoldOutSplit {
    int factor = 2;
    std::vector<int> cutFrames;        // increasing
    std::vector<HoldOutTarget> targets; // in frame order
};

// The split of a sequence of `frameCount` frames; factor 2 or 4 (other
// values are a programming error and give an empty split).
HoldOutSplit holdOutSplit(int frameCount, int factor);

// What the sequence is, for choosing the headline metric (issue 7: line art
// is judged by chamfer distance, colour by PSNR).
struct SequenceInfo {
    std::string name;        // folder name
    std::string style;       // info.json "style", or "detected: scan|cel"
    bool lineArt = false;
    bool fromInfoFile = false; // false: judged by detectMode
};

// Reads FOLDER/info.json when present ("style" starting with "lineart"
// means line art); otherwise detectMode(cut) decides (scan = line art).
// A malformed info.json is reported in `warning` and ignored.
SequenceInfo readSequenceInfo(const std::filesystem::path &folder, const Cut &cut, std::string *warning = nullptr);

// One method's score on one held-out frame.
struct FrameEvaluation {
    HoldOutTarget target;
    FrameScores scores;
};

struct MethodEvaluation {
    std::string method;
    std::vector<FrameEvaluation> frames;
    FrameScores mean;            // over all targets
    FrameScores meanHalf;        // over the targets at 1/2
    FrameScores meanQuarters;    // over the targets at 1/4 and 3/4 (factor 4 only)
    double predictionSeconds = 0; // wall time spent in the interpolator
};

struct EvaluationProgress {
    int stepsDone = 0;  // (method, pair) predictions done
    int stepsTotal = 0;
    std::string method;
};

// Predicts every target of the split with each interpolator and scores it.
// `frames` is the whole sequence. Fails when the split has no target or a
// frame's size differs, and with Cancelled when `cancel` is set.
Result<std::vector<MethodEvaluation>> evaluateMethods(const std::vector<cv::Mat> &frames, const HoldOutSplit &split,
                                                      const std::vector<Interpolator *> &methods,
                                                      const CancelToken *cancel = nullptr,
                                                      const std::function<void(const EvaluationProgress &)> &onProgress = {});

} // namespace ib
