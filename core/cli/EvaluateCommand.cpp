// `inbetween evaluate`: the hold-out check on a real sequence.
#include "cli/Commands.h"
#include "cli/CommandSupport.h"

#include <QCoreApplication>

namespace ib::cli {
namespace {
struct EvalText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};
} // namespace

int runEvaluate(const QStringList &)
{
    return usageError(EvalText::tr("evaluate: not built yet"));
}
} // namespace ib::cli
