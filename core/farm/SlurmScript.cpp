#include "farm/SlurmScript.h"
#include "farm/FarmEpisode.h"
#include "util/Text.h"

#include <QCoreApplication>

#include <algorithm>

namespace ib {

namespace {
struct SlurmText {
    Q_DECLARE_TR_FUNCTIONS(Farm)
};
} // namespace

bool isValidSlurmName(const QString &name, bool allowList)
{
    if (name.isEmpty() || name.size() > 64)
        return false;
    for (const QChar c : name) {
        const bool ok = (c >= QLatin1Char('a') && c <= QLatin1Char('z')) || (c >= QLatin1Char('A') && c <= QLatin1Char('Z'))
                        || (c >= QLatin1Char('0') && c <= QLatin1Char('9')) || c == QLatin1Char('_') || c == QLatin1Char('-')
                        || c == QLatin1Char('.') || (allowList && c == QLatin1Char(','));
        if (!ok)
            return false;
    }
    return true;
}

int signalLeadFor(int timeLimitMinutes)
{
    if (timeLimitMinutes <= 0 || timeLimitMinutes >= 10)
        return 120;
    return std::max(20, timeLimitMinutes * 60 / 5);
}

Result<QString> slurmBatchScript(const SlurmScriptOptions &o)
{
    if (o.taskCount < 1)
        return Status::usage(toStd(SlurmText::tr("A job array needs at least one cut")));
    if (!isValidSlurmName(o.jobName, false))
        return Status::usage(toStd(SlurmText::tr("Job name '%1' may only hold letters, digits, '_', '-' and '.'").arg(o.jobName)));
    if (!o.partition.isEmpty() && !isValidSlurmName(o.partition, true))
        return Status::usage(toStd(SlurmText::tr("Partition '%1' may only hold letters, digits, '_', '-', '.' and ','").arg(o.partition)));
    if (o.cpusPerTask < 1 || o.gpusPerTask < 0 || o.timeLimitMinutes < 0 || o.maxRunning < 0 || o.signalLeadSeconds < 0)
        return Status::usage(toStd(SlurmText::tr("CPU, GPU and time values must not be negative")));

    QStringList lines;
    lines << QStringLiteral("#!/bin/bash")
          << QStringLiteral("# An episode's cuts as a Slurm job array, written by inbetween farm submit.")
          << QStringLiteral("# Each array task trains one cut (continuing its checkpoint after a requeue)")
          << QStringLiteral("# and generates its inbetweens.")
          << QStringLiteral("#")
          << QStringLiteral("# This script names no cut and no folder: it runs in the episode folder and")
          << QStringLiteral("# the task reads its cut from farm/episode.json, so no cut name is ever")
          << QStringLiteral("# seen by a shell. To submit it by hand, from the episode folder:")
          << QStringLiteral("#   sbatch farm/episode.sbatch /path/to/inbetween")
          << QStringLiteral("#SBATCH --job-name=%1").arg(o.jobName);
    QString array = QStringLiteral("1-%1").arg(o.taskCount);
    if (o.maxRunning > 0)
        array += QLatin1Char('%') + QString::number(o.maxRunning);
    lines << QStringLiteral("#SBATCH --array=%1").arg(array)
          << QStringLiteral("#SBATCH --requeue");
    if (o.signalLeadSeconds > 0)
        // B: to the batch shell only, which is `inbetween farm run-task` (exec
        // below); USR1 rather than TERM so the task can tell "time is up,
        // requeue me" from "stop" (scancel, preemption).
        lines << QStringLiteral("#SBATCH --signal=B:USR1@%1").arg(o.signalLeadSeconds);
    lines << QStringLiteral("#SBATCH --open-mode=append")
          << QStringLiteral("#SBATCH --output=%1").arg(farm::relativeSlurmOutputPattern())
          << QStringLiteral("#SBATCH --cpus-per-task=%1").arg(o.cpusPerTask);
    if (!o.partition.isEmpty())
        lines << QStringLiteral("#SBATCH --partition=%1").arg(o.partition);
    if (o.gpusPerTask > 0)
        lines << QStringLiteral("#SBATCH --gres=gpu:%1").arg(o.gpusPerTask);
    if (o.timeLimitMinutes > 0)
        lines << QStringLiteral("#SBATCH --time=%1").arg(o.timeLimitMinutes);
    lines << QString()
          << QStringLiteral("exec \"${1:-inbetween}\" farm run-task . \"${SLURM_ARRAY_TASK_ID:?submit this script with sbatch}\"")
          << QString();
    return lines.join(QLatin1Char('\n'));
}

QString shellQuotedForDisplay(const QStringList &arguments)
{
    QStringList out;
    for (const QString &a : arguments) {
        bool plain = !a.isEmpty();
        for (const QChar c : a) {
            if (!(c.isLetterOrNumber() || QStringLiteral("-_./=:,+%@").contains(c)) || c.unicode() > 127) {
                plain = false;
                break;
            }
        }
        if (plain)
            out << a;
        else
            out << QLatin1Char('\'') + QString(a).replace(QLatin1String("'"), QLatin1String("'\\''")) + QLatin1Char('\'');
    }
    return out.join(QLatin1Char(' '));
}

} // namespace ib
