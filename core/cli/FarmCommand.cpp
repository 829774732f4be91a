// `inbetween farm`: an episode's cuts through Slurm.
#include "cli/Commands.h"
#include "cli/CommandSupport.h"

#include <QCoreApplication>

namespace ib::cli {
namespace {
struct FarmText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};
} // namespace

int runFarm(const QStringList &)
{
    return usageError(FarmText::tr("farm: this build has no Slurm support yet"));
}
} // namespace ib::cli
