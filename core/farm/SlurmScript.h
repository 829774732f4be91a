#pragma once
// The Slurm batch script of an episode: a job array with one task per cut.
//
// The script contains no path and no name of a cut, nor the episode folder:
// the job runs in the episode folder (sbatch --chdir), and each task starts
// `inbetween farm run-task . $SLURM_ARRAY_TASK_ID`, which reads the cut from
// farm/episode.json. The `inbetween` binary comes as the script's first
// argument, so no user-controlled text ever reaches a shell. The few values
// written into #SBATCH lines (partition, job name) are checked against
// Slurm's own character sets first.
//
// Thread safety: functions of values.

#include "util/Status.h"

#include <QString>
#include <QStringList>

namespace ib {

struct SlurmScriptOptions {
    int taskCount = 1;
    QString jobName = QStringLiteral("inbetween");
    QString partition;        // empty: the cluster's default
    int cpusPerTask = 4;
    int gpusPerTask = 0;
    int timeLimitMinutes = 0; // per run of a task; 0: the partition's default
    int maxRunning = 0;       // array throttle (%N); 0: no limit
    // Seconds before the time limit at which Slurm sends SIGUSR1, so the
    // task checkpoints and requeues itself rather than being killed.
    int signalLeadSeconds = 120;
};

// Partition and job names: letters, digits, '_', '-', '.' (and ',' between
// partitions). Anything else could end the #SBATCH line, so it is refused.
bool isValidSlurmName(const QString &name, bool allowList);

// The lead time that fits a time limit: 120 s, less for short limits so
// the warning never comes before the task had a chance to work.
int signalLeadFor(int timeLimitMinutes);

// Fails (usage) for values that Slurm would refuse or that are not safe.
Result<QString> slurmBatchScript(const SlurmScriptOptions &options);

// A command line for people to read (quoted as a POSIX shell would need);
// never run through a shell by us.
QString shellQuotedForDisplay(const QStringList &arguments);

} // namespace ib
