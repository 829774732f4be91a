#pragma once
// Everything that defines a training run, as a plain value. Presets are the
// paper's settings (SPEC.md §6) plus `quick` for a small CPU.

#include "generation/MotionAlignment.h"
#include "io/Cut.h"
#include "net/InbetweenNet.h"

#include <QJsonObject>

#include <optional>
#include <string>
#include <vector>

namespace ib {

// The preset a new cut trains with unless someone picks another: the one
// that measured best on ../shared/data within five minutes of CPU training
// (docs/quality.md). The paper's own presets stay available by name.
inline constexpr const char kDefaultPreset[] = "aligned";

enum class Precision { Float32, BFloat16 };
const char *precisionName(Precision p);

// Shortest checkpoint interval a run accepts (and a checkpoint file may
// state): saving more often than every second costs more than it saves.
constexpr double kMinCheckpointIntervalSeconds = 1.0;

struct TrainingSettings {
    std::string preset = kDefaultPreset;
    NetworkConfig network;
    DrawingMode mode = DrawingMode::Scan;
    int cropWidth = 256;
    int cropHeight = 256;
    int batchSize = 4;
    double learningRate = 2e-4;
    int translationRange = 40;     // δ in pixels
    double rotationDegrees = 0.0;  // θ_r; 0 = no rotation augmentation
    double rotationProbability = 0.0; // chance a sample is rotated rather than translated
    Precision precision = Precision::Float32;
    uint64_t seed = 1;
    double checkpointIntervalSeconds = 180.0; // at least kMinCheckpointIntervalSeconds
    // Improvements over the paper (off in the paper's presets, see docs/quality.md):
    bool alignInputs = false;  // feed drawings warped halfway along optical flow
    bool cleanOutput = false;  // return near-white paper to white (scan mode)
    // How aligned inputs are made; picked per cut by calibrateMotion() when
    // a new run starts, then kept with the model.
    MotionSettings motion;

    QJsonObject toJson() const;
    static std::optional<TrainingSettings> fromJson(const QJsonObject &json, std::string *error);

    // An erase-only correction of drawings that calibration holds instead of
    // moving. Its correction is never used (RefinementCheck, Trainer.h):
    // erasing from a held drawing only breaks its lines where the next
    // drawing differs, which may score better and is no inbetween.
    bool erasesFromHeldDrawings() const { return network.eraseOnly && motion.flow == MotionFlow::Hold; }
};


// The presets as a list for help texts: "quick, aligned, scan, cell or scan-rotate".
std::string presetList();

// Names of the presets, in the order shown to users.
std::vector<std::string> presetNames();

// The preset's settings, or nothing for an unknown name. `mode` is the
// drawing mode of the cut (scan and cell presets fix their own).
std::optional<TrainingSettings> presetSettings(const std::string &name);

// One-line description of a preset for --help and the GUI.
std::string presetDescription(const std::string &name);

} // namespace ib
