#pragma once
// Parsing the JSON files a user hands the app (XDTS timesheets, projects)
// so that what is read can be written back and read again the same.

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonParseError>

namespace ib {

// QJsonDocument::fromJson, then every U+FEFF (byte order mark / zero-width
// no-break space) removed from keys and text. Qt 6.4 silently drops a BOM
// at the start of a raw UTF-8 string but keeps an escaped one, and cannot
// look up a key that starts with either; a BOM that survived one reading
// would therefore change or vanish on the next. The character is invisible
// and means nothing in a timesheet or project, so it is dropped everywhere,
// once, on reading. Where two keys of an object differ only by it, the
// later one wins, as for any duplicate key.
QJsonDocument parseUserJson(const QByteArray &json, QJsonParseError *error);

} // namespace ib
