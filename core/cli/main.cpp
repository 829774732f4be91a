// `inbetween`: train a cut's network, generate its inbetweens, evaluate the
// method on a sequence. See `inbetween --help` and packaging/inbetween.1.

#include "cli/Commands.h"
#include "util/Status.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

#include <cstdio>

namespace {
struct MainText {
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

void printUsage()
{
    std::fprintf(stderr, "%s\n", MainText::tr(
        "Usage: inbetween COMMAND [OPTIONS]\n"
        "\n"
        "Commands:\n"
        "  train CUT --model FILE [--preset P] [--minutes M | --iterations N] [--resume] [--device D]\n"
        "  generate CUT --model FILE --out DIR [--factor 2|4] [--timesheet FILE.xdts]\n"
        "  export RESULT --out DEST [--format png|tif|apng|mp4] [--frames A-B] [--xdts FILE]\n"
        "  evaluate SEQ [--minutes M] [--preset P]\n"
        "  farm submit|status ...   (train a whole episode through Slurm)\n"
        "\n"
        "Run 'inbetween COMMAND --help' for the options of a command.").toLocal8Bit().constData());
}
} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("inbetween"));
    QCoreApplication::setApplicationVersion(QStringLiteral(IB_VERSION));

    // Our catalogue is compiled in (translations/); Qt's own, for the option
    // parser's "Usage:" and errors, comes from qt6-translations-l10n.
    QTranslator translator, qtTranslator;
    if (translator.load(QLocale(), QStringLiteral("inbetween"), QStringLiteral("_"), QStringLiteral(":/i18n")))
        QCoreApplication::installTranslator(&translator);
    if (qtTranslator.load(QLocale(), QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(&qtTranslator);

    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    if (args.isEmpty()) {
        printUsage();
        return ib::exitCodeFor(ib::StatusCode::UsageError);
    }
    const QString command = args.takeFirst();
    if (command == QLatin1String("--version") || command == QLatin1String("-v")) {
        std::printf("inbetween %s\n", IB_VERSION);
        return 0;
    }
    if (command == QLatin1String("--help") || command == QLatin1String("-h") || command == QLatin1String("help")) {
        printUsage();
        return 0;
    }
    ib::cli::installInterruptHandlers();
    if (command == QLatin1String("train"))
        return ib::cli::runTrain(args);
    if (command == QLatin1String("generate"))
        return ib::cli::runGenerate(args);
    if (command == QLatin1String("export"))
        return ib::cli::runExport(args);
    if (command == QLatin1String("evaluate"))
        return ib::cli::runEvaluate(args);
    if (command == QLatin1String("farm"))
        return ib::cli::runFarm(args);
    std::fprintf(stderr, "%s\n", MainText::tr("Unknown command '%1'.").arg(command).toLocal8Bit().constData());
    printUsage();
    return ib::exitCodeFor(ib::StatusCode::UsageError);
}
