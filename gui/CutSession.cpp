#include "CutSession.h"
#include "ImageConvert.h"

#include "generation/Generation.h"
#include "generation/SheetGeneration.h"
#include "io/Cut.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <cmath>

namespace ib {

namespace {

bool parseGeneratedKey(const QString &key, int *from, int *to, int *quarter)
{
    // g:<from>><to>@<q>
    if (!key.startsWith(QLatin1String("g:")))
        return false;
    const int gt = key.indexOf(QLatin1Char('>'));
    const int at = key.indexOf(QLatin1Char('@'));
    if (gt < 0 || at < gt)
        return false;
    bool a = false, b = false, c = false;
    *from = key.mid(2, gt - 2).toInt(&a);
    *to = key.mid(gt + 1, at - gt - 1).toInt(&b);
    *quarter = key.mid(at + 1).toInt(&c);
    return a && b && c && *quarter >= 1 && *quarter <= 3;
}

QString generatedFile(const QString &folder, int factor, const QString &key)
{
    int from = 0, to = 0, q = 0;
    if (folder.isEmpty() || !parseGeneratedKey(key, &from, &to, &q))
        return {};
    return QString::fromStdString(resultFileFor(folder.toStdString(), factor, from, to, q).string());
}

} // namespace

CutSession::CutSession(std::shared_ptr<const Cut> cut, Timesheet sheet, QString xdtsPath)
    : m_cut(std::move(cut)), m_sheet(std::move(sheet)), m_xdtsPath(std::move(xdtsPath))
{
    if (m_cut)
        m_ids = DrawingIds(m_cut->files);
}

QString CutSession::folder() const { return m_cut ? QString::fromStdString(m_cut->folder.string()) : QString(); }

QString CutSession::displayName() const
{
    if (!m_cut)
        return {};
    return QFileInfo(folder()).fileName();
}

int CutSession::drawingCount() const { return m_cut ? m_cut->count() : 0; }

void CutSession::setSheet(Timesheet sheet, QString xdtsPath)
{
    m_sheet = std::move(sheet);
    m_xdtsPath = std::move(xdtsPath);
    rebuildResult();
}

void CutSession::setRhythm(int framesPerDrawing)
{
    m_rhythm = std::clamp(framesPerDrawing, 1, 8);
    m_sheet = Timesheet::onRhythm(m_ids, m_rhythm, m_sheet.fps > 0 ? m_sheet.fps : 24);
    m_xdtsPath.clear();
    rebuildResult();
}

void CutSession::setGeneration(int factor, const QString &folder)
{
    m_factor = (factor == 2 || factor == 4) ? factor : 0;
    m_generatedFolder = folder;
    m_available.clear();
    rebuildResult();
    if (m_factor == 0 || folder.isEmpty())
        return;
    const int n = planSize();
    for (int i = 0; i < n; ++i) {
        const QString key = keyForPlanIndex(i);
        if (isGeneratedKey(key) && QFileInfo::exists(fileForKey(key)))
            m_available.insert(key);
    }
    for (const SheetInbetween &e : extraInbetweens())
        for (int q : e.quarters) {
            const QString key = generatedKey(e.from, e.to, q);
            if (QFileInfo::exists(fileForKey(key)))
                m_available.insert(key);
        }
}

void CutSession::rebuildResult()
{
    m_result.reset();
    m_resultError.clear();
    if (m_factor == 0)
        return;
    auto result = resultTimesheet(m_sheet, m_factor);
    if (result.ok())
        m_result = std::move(*result);
    else
        m_resultError = QString::fromStdString(result.status().message);
}

const Timesheet &CutSession::displaySheet(bool showGenerated) const
{
    return showGenerated && m_result ? *m_result : m_sheet;
}

int CutSession::planSize() const
{
    if (m_factor == 0 || drawingCount() < 2)
        return 0;
    return int(planFrames(drawingCount(), m_factor).size());
}

std::vector<SheetInbetween> CutSession::extraInbetweens() const
{
    if (m_factor == 0)
        return {};
    auto needs = sheetInbetweens(m_sheet, m_factor, m_ids, generatesWholeSequence());
    return needs.ok() ? std::move(needs->inbetweens) : std::vector<SheetInbetween>{};
}

QString CutSession::drawingKey(int index) { return QStringLiteral("d:%1").arg(index); }

QString CutSession::generatedKey(int from, int to, int quarter)
{
    return QStringLiteral("g:%1>%2@%3").arg(from).arg(to).arg(quarter);
}

int CutSession::indexForId(const std::string &id) const { return m_ids.indexFor(id); }

std::string CutSession::idForIndex(int index) const { return m_ids.idFor(index); }

QString CutSession::keyForCell(const Cell &cell) const
{
    if (cell.isEmpty())
        return {};
    if (cell.isGenerated()) {
        const int from = indexForId(cell.from);
        const int to = indexForId(cell.to);
        if (from < 0 || to < 0)
            return QStringLiteral("missing:%1").arg(QString::fromStdString(cell.drawing));
        return generatedKey(from, to, quarterOf(cell.fraction));
    }
    const int index = indexForId(cell.drawing);
    if (index < 0)
        return QStringLiteral("missing:%1").arg(QString::fromStdString(cell.drawing));
    return drawingKey(index);
}

QString CutSession::keyForPlanIndex(int planIndex) const
{
    if (m_factor == 0 || drawingCount() < 2)
        return {};
    const int perPair = m_factor;
    const int source = planIndex / perPair;
    const int k = planIndex % perPair;
    if (source >= drawingCount() || (source == drawingCount() - 1 && k != 0))
        return {};
    if (k == 0)
        return drawingKey(source);
    return generatedKey(source, source + 1, k * 4 / m_factor);
}

QString CutSession::fileForKey(const QString &key) const
{
    if (key.startsWith(QLatin1String("d:"))) {
        const int i = key.mid(2).toInt();
        return m_cut && i >= 0 && i < m_cut->count() ? QString::fromStdString(m_cut->files[size_t(i)].string()) : QString();
    }
    return generatedFile(m_generatedFolder, m_factor, key);
}

bool CutSession::isAvailable(const QString &key) const
{
    if (key.startsWith(QLatin1String("d:")))
        return true;
    return m_available.count(key) > 0;
}

FrameCache::Loader CutSession::loader() const
{
    const std::shared_ptr<const Cut> cut = m_cut;
    const QString folder = m_generatedFolder;
    const int factor = m_factor;
    return [cut, folder, factor](const QString &key) -> QImage {
        if (key.startsWith(QLatin1String("d:"))) {
            const int i = key.mid(2).toInt();
            if (!cut || i < 0 || i >= cut->count())
                return {};
            return toQImage(cut->drawings[size_t(i)]);
        }
        const QString file = generatedFile(folder, factor, key);
        if (file.isEmpty() || !QFileInfo::exists(file))
            return {};
        QImage image(file);
        return image.isNull() ? image : image.convertToFormat(QImage::Format_RGB32);
    };
}

void chooseProjectLocation(CutSession &session, bool isSample)
{
    const QString folder = session.folder();
    const QString name = session.displayName().isEmpty() ? QStringLiteral("cut") : session.displayName();
    QString base;
    const QFileInfo info(folder);
    if (!isSample && info.isDir() && info.isWritable()) {
        base = folder;
    } else {
        const QByteArray hash = QCryptographicHash::hash(QFileInfo(folder).absoluteFilePath().toUtf8(), QCryptographicHash::Sha1).toHex().left(8);
        base = QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
                   .filePath(QStringLiteral("projects/%1-%2").arg(name, QString::fromLatin1(hash)));
    }
    session.projectFile = QDir(base).filePath(name + QStringLiteral(".ibproj"));
    session.dataFolder = QDir(base).filePath(name + QStringLiteral("_inbetween"));
    session.checkpointPath = QDir(session.dataFolder).filePath(QStringLiteral("model.pt"));
}

} // namespace ib
