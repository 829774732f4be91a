#pragma once
// Bridges Qt's translation system to the std::string messages used in core.

#include <QString>
#include <string>
#include <filesystem>

namespace ib {

inline std::string toStd(const QString &s) { return s.toStdString(); }

// A path as the user typed it (UTF-8), for messages.
inline QString displayPath(const std::filesystem::path &p)
{
    return QString::fromStdString(p.string());
}

} // namespace ib
