#pragma once
// One array task of an episode: `inbetween farm run-task ROOT INDEX`.
//
// Reads the cut from ROOT/farm/episode.json, trains it (continuing the
// checkpoint in its folder, so a requeued or preempted task never starts
// over) and generates its inbetweens. `train` and `generate` run as child
// processes of the same binary, started with argument lists; the task
// writes only inside the cut's own folder (see FarmEpisode.h).
//
// Stop requests (SIGINT/SIGTERM: scancel, preemption, requeue) are passed
// on to the child, which checkpoints; the task then records "interrupted".
// The time-limit warning (SIGUSR1 from sbatch --signal) does the same and
// then asks Slurm to requeue the task (scontrol requeue), so a training run
// longer than the partition's time limit goes on in the next slot.
//
// Thread safety: runFarmTask blocks its thread; the callbacks are polled
// from it and must be cheap and thread-safe (atomics).

#include "farm/FarmEpisode.h"
#include "util/Status.h"

#include <QString>

#include <functional>

namespace ib {

struct FarmTaskEnvironment {
    QString program;                         // the `inbetween` binary for train/generate
    std::function<bool()> stopRequested;     // SIGINT / SIGTERM arrived
    std::function<bool()> timeLimitWarning;  // SIGUSR1 arrived
    std::function<void(const QString &)> message; // a line for the task's own log (stderr)
    int forcedThreads = 0;                   // run-task --threads: wins over everything
    int defaultThreads = 0;                  // when the episode says 0: what Slurm gave us
    QString jobId;                           // SLURM_JOB_ID; empty outside Slurm
    int restartCount = 0;                    // SLURM_RESTART_COUNT
    QString host;
    double progressLogSeconds = 5.0;         // at most one progress line per interval in train.jsonl
    QString scontrol = QStringLiteral("scontrol");
};

// Ok when the cut is generated (now or before), Cancelled when it stopped
// early (and will continue), an error otherwise. Every outcome is also in
// the cut's status.json.
Status runFarmTask(const QString &root, int task, const FarmTaskEnvironment &environment);

} // namespace ib
