#pragma once
// The subcommands of `inbetween`. Each takes the arguments after its name
// and returns the process exit code (see exitCodeFor in util/Status.h).

#include <QStringList>

namespace ib::cli {

int runTrain(const QStringList &arguments);
int runGenerate(const QStringList &arguments);
int runExport(const QStringList &arguments);
int runEvaluate(const QStringList &arguments);
int runFarm(const QStringList &arguments);

// Set by SIGINT/SIGTERM; long work polls it and stops cleanly.
bool interrupted();
void installInterruptHandlers();

} // namespace ib::cli
