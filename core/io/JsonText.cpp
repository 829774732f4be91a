#include "io/JsonText.h"

#include <QJsonArray>
#include <QJsonObject>

namespace ib {
namespace {

const QChar kByteOrderMark(0xFEFF);

QString withoutMarks(QString text)
{
    return text.remove(kByteOrderMark);
}

// Recursion is bounded: Qt's parser refuses documents nested deeper than
// its own limit (1024) before this runs.
QJsonValue withoutMarks(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::String:
        return value.toString().contains(kByteOrderMark) ? QJsonValue(withoutMarks(value.toString())) : value;
    case QJsonValue::Array: {
        QJsonArray array;
        for (const QJsonValue &item : value.toArray())
            array.append(withoutMarks(item));
        return array;
    }
    case QJsonValue::Object: {
        const QJsonObject source = value.toObject();
        QJsonObject object;
        // Iterate, not look up: keys Qt cannot find are still iterated.
        for (auto it = source.begin(); it != source.end(); ++it)
            object.insert(withoutMarks(it.key()), withoutMarks(it.value()));
        return object;
    }
    default:
        return value;
    }
}

} // namespace

QJsonDocument parseUserJson(const QByteArray &json, QJsonParseError *error)
{
    const QJsonDocument document = QJsonDocument::fromJson(json, error);
    if (error->error != QJsonParseError::NoError)
        return document;
    if (document.isObject())
        return QJsonDocument(withoutMarks(QJsonValue(document.object())).toObject());
    if (document.isArray())
        return QJsonDocument(withoutMarks(QJsonValue(document.array())).toArray());
    return document;
}

} // namespace ib
