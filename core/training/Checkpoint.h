#pragma once
// Checkpoints: model, optimizer, iteration, RNG state, settings and format
// version in one file, written to a temporary name and renamed. The previous
// checkpoint is kept as FILE.prev until the new one is complete.

#include "net/InbetweenNet.h"
#include "training/TrainingSettings.h"
#include "util/Status.h"

#include <torch/torch.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace ib {

constexpr int kCheckpointFormatVersion = 1;

struct CheckpointInfo {
    int formatVersion = kCheckpointFormatVersion;
    TrainingSettings settings;
    int64_t iteration = 0;
    double trainedSeconds = 0;
    std::string rngState;
    int imageWidth = 0;   // size of the drawings it was trained on
    int imageHeight = 0;
    std::vector<float> lossHistory; // one entry per logged interval
    // Residual networks on motion-aligned inputs only: whether the trained
    // correction makes inbetweens of the cut that it did not train on better
    // than the motion alone does, checked at each checkpoint
    // (checkRefinement, Trainer.h; files written before 2026-12-20 were
    // checked against the network's own input, moved straight). When it
    // does not, or the cut is too short to hold triplets out, generation
    // returns the motion alone. Always true for the paper's presets.
    bool refinementAccepted = true;
    int refinementTriplets = 0;  // held-out triplets the check ran on (0: none; older files: on training triplets)
    double refinementScore = -1; // the check's figures (chamfer ×1e5, or the MSE's geometric mean for cels), −1: not checked
    double baseScore = -1;
};

// What generation does with this model's network, as a sentence for the
// person who trained it: for a residual network on motion-aligned inputs,
// whether its correction is used and on what evidence (the refinement
// check's figures, or that the cut was too short to check); empty for the
// paper's presets, whose network output is the inbetween itself.
std::string describeCorrectionUse(const CheckpointInfo &info);

Status saveCheckpoint(const std::filesystem::path &path, InbetweenNet &net, torch::optim::Optimizer *optimizer,
                      const CheckpointInfo &info);

// A checkpoint read into memory; restore the model and optimizer from it.
class Checkpoint {
public:
    static Result<Checkpoint> read(const std::filesystem::path &path);

    const CheckpointInfo &info() const { return m_info; }
    // Builds the network described by the settings and loads its weights.
    Result<InbetweenNet> restoreModel(torch::Device device) const;
    Status restoreOptimizer(torch::optim::Optimizer &optimizer) const;

private:
    std::filesystem::path m_path;
    CheckpointInfo m_info;
    std::shared_ptr<torch::serialize::InputArchive> m_archive;
};

std::filesystem::path previousCheckpointPath(const std::filesystem::path &path);

} // namespace ib
