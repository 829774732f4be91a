#pragma once
// An episode on the render farm: the folder ROOT that `inbetween farm
// submit` fills and every Slurm task works in.
//
//   ROOT/farm/episode.json     the manifest: settings and the list of cuts
//   ROOT/farm/episode.sbatch   the job-array script (names no file at all)
//   ROOT/farm/jobs.tsv         job ids of the submissions, one a line
//   ROOT/farm/slurm/           Slurm's own output of each task
//   ROOT/0001-<name>/          one folder per cut, written only by its task:
//       cut.json               which cut this is (written at submit)
//       model.ibm              the checkpoint (resumed after a requeue)
//       train.jsonl            training progress, one JSON object a line
//       generate.jsonl         generation progress of the last attempt
//       task.log               messages of train and generate
//       status.json            the task's state (see FarmStatus.h)
//       frames/                generated frames and frames.json, and in
//                              frames/extra/ what the cut's timesheet needs
//                              beyond the sequence
//       cut.ibproj             project file for the GUI, once generated
//
// Cut paths only ever travel as data: JSON here, argument lists to the
// processes a task starts. No shell ever sees them.
//
// Thread safety: plain values and functions of values.

#include "training/TrainingSettings.h"
#include "util/Status.h"

#include <QJsonObject>
#include <QString>

#include <vector>

namespace ib {

struct FarmSettings {
    QString preset = QLatin1String(kDefaultPreset);
    double minutes = 0;       // training budget per cut (total over requeues); 0 = none
    qint64 iterations = 0;    // training target per cut; 0 = none
    int factor = 4;           // 2 or 4
    int threads = 0;          // compute threads of a task; 0 = what Slurm gives it
    QString device = QStringLiteral("auto");
    double checkpointMinutes = 0; // 0 = the preset's interval
};

struct FarmCut {
    int task = 0;      // Slurm array index, 1-based
    QString name;      // the cut folder's own name, for people
    QString source;    // absolute path of the cut's drawings
    QString folder;    // the task's folder under ROOT, e.g. "0001-C012"
    // Absolute path of the XDTS timesheet the cut is generated with (the
    // cut folder's own, found at submit: findTimesheet()); empty for none.
    QString timesheet;
};

struct FarmEpisode {
    static constexpr int kFormatVersion = 1;
    FarmSettings settings;
    std::vector<FarmCut> cuts;

    const FarmCut *cutForTask(int task) const;
};

namespace farm {
QString manifestPath(const QString &root);
QString scriptPath(const QString &root);
QString jobsPath(const QString &root);
QString slurmOutputFolder(const QString &root);
inline QString relativeScriptPath() { return QStringLiteral("farm/episode.sbatch"); }
inline QString relativeSlurmOutputPattern() { return QStringLiteral("farm/slurm/%A_%a.out"); }

// File names inside a cut's folder.
inline QString modelFile() { return QStringLiteral("model.ibm"); }
inline QString cutInfoFile() { return QStringLiteral("cut.json"); }
inline QString trainLogFile() { return QStringLiteral("train.jsonl"); }
inline QString generateLogFile() { return QStringLiteral("generate.jsonl"); }
inline QString taskLogFile() { return QStringLiteral("task.log"); }
inline QString statusFile() { return QStringLiteral("status.json"); }
inline QString framesFolder() { return QStringLiteral("frames"); }
inline QString projectFile() { return QStringLiteral("cut.ibproj"); }
} // namespace farm

// A folder name safe on every filesystem and in every tool: letters and
// digits of any script (so カット stays カット), '-', '_' and '.', everything
// else one '_'; at most 40 characters; never empty, never hidden.
QString sanitizedCutName(const QString &name);
// "0001-name": the index keeps two cuts with the same name apart.
QString cutFolderName(int task, const QString &name, int cutCount);

QJsonObject episodeToJson(const FarmEpisode &episode);
// Rejects damaged or hostile manifests: wrong types, unknown versions,
// folders that are not a plain name (so a task can never write outside
// its own folder), duplicate task numbers.
Result<FarmEpisode> episodeFromJson(const QJsonObject &json, const QString &fileForMessages);

Result<FarmEpisode> readEpisode(const QString &root);
Status writeEpisode(const QString &root, const FarmEpisode &episode);

} // namespace ib
