#pragma once
// The `.ibproj` project file (JSON): which cut, its timing, how to train,
// which model, what was generated, and the view preferences, so that
// reopening restores the session (and a training run to resume).
//
// Paths are absolute in memory. On disk, a path under the project file's
// folder is stored relative to it (so a project moved with its cut keeps
// working); others are stored absolute. A relative path given in memory is
// taken as relative to the project file's folder.
//
// Saving is atomic and keeps ONE backup: before the new file replaces
// `name.ibproj`, the current file — if it still loads — is copied to
// `name.ibproj.bak`. So the backup is always the previous good version, and
// at every moment of a save one of the two files loads.
//
// Thread safety: Project is a plain value, safe to copy across threads. Do
// not save the same file from two threads at once.

#include "timing/Timesheet.h"
#include "util/Status.h"

#include <QByteArray>
#include <QJsonObject>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ib {

// training/TrainingSettings.h; not included so that this header stays free
// of the network's (LibTorch) headers.
struct TrainingSettings;

struct Project {
    static constexpr int kFormatVersion = 1;

    std::filesystem::path cutFolder;
    // Timing: an .xdts file when timesheetFile is set (the file stays the
    // reference; loadProject() does not read it, the caller does with
    // readXdts(), so a missing timesheet never makes the project
    // unloadable), else the embedded sheet, else none yet (the GUI builds
    // one on a rhythm).
    std::filesystem::path timesheetFile;
    std::optional<Timesheet> timesheet;
    // TrainingSettings::toJson(); empty when never set.
    QJsonObject training;
    std::filesystem::path checkpoint;      // model to resume or generate with
    std::filesystem::path generatedFolder; // empty until something was generated
    int generatedFactor = 4;               // 2 or 4
    // Onion skin and view preferences, owned by the GUI; stored as given.
    QJsonObject view;

    void setTrainingSettings(const TrainingSettings &settings); // stores settings.toJson()
    // Nothing when `training` is empty or invalid (then *error says why).
    std::optional<TrainingSettings> trainingSettings(std::string *error = nullptr) const;
};

// The timing a cut opens with, the window's rule: the project's timesheet
// file, else its embedded sheet, else the cut folder's own .xdts
// (findTimesheet(), timing/Xdts.h); none when there is none of these (the
// window then puts the cut on ones). A timesheet file that cannot be read
// is named in `notes` and passed over. `project` may be null (a cut opened
// without one).
struct OpeningTiming {
    std::optional<Timesheet> sheet;
    std::filesystem::path xdts;     // the file `sheet` was read from; empty for the embedded sheet
    std::vector<std::string> notes; // each timesheet file that could not be read, and why
};
OpeningTiming openingTiming(const Project *project, const std::filesystem::path &cutFolder);

// `name.ibproj` → `name.ibproj.bak`.
std::filesystem::path projectBackupPath(const std::filesystem::path &projectFile);

// Loads and validates a project. Bad or hostile files (damaged JSON, wrong
// types, unknown format, newer version, invalid training settings or
// timing) are rejected with a message naming the file and the problem.
Result<Project> loadProject(const std::filesystem::path &projectFile);

struct LoadedProject {
    Project project;
    bool fromBackup = false; // the main file was damaged or missing
    std::string notice;      // what to tell the user when fromBackup
};
// Loads the project, or — when the main file fails — its backup, saying so
// in `notice`. Fails (with both reasons) only when neither loads.
Result<LoadedProject> loadWithFallback(const std::filesystem::path &projectFile);

// Saves atomically, keeping the previous good version as the backup.
Status saveProject(const Project &project, const std::filesystem::path &projectFile);

// In-memory forms (tests, fuzzers). `projectFile` resolves and makes paths
// relative, and names the file in messages.
Result<QByteArray> projectToJson(const Project &project, const std::filesystem::path &projectFile);
Result<Project> parseProject(const QByteArray &bytes, const std::filesystem::path &projectFile);

} // namespace ib
