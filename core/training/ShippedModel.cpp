#include "training/ShippedModel.h"

#include <QCoreApplication>
#include <QDir>

#include <system_error>
#include <vector>

namespace ib {

std::filesystem::path shippedLineArtModel()
{
    std::vector<std::filesystem::path> folders;
    if (QCoreApplication::instance())
        folders.push_back(
            QDir::cleanPath(QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("../share/inbetween-studio/models")))
                .toStdString());
#ifdef IB_SOURCE_MODELS_DIR
    folders.push_back(IB_SOURCE_MODELS_DIR);
#endif
    for (const std::filesystem::path &folder : folders) {
        std::error_code ec;
        const std::filesystem::path file = folder / kShippedLineArtModelName;
        if (std::filesystem::is_regular_file(file, ec))
            return file;
    }
    return {};
}

} // namespace ib
