#include "ExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QVBoxLayout>

namespace ib {

namespace {
// Settings keep names, not enum values, so a later order still reads them.
const std::pair<ExportChoice::Kind, const char *> kKindNames[] = {
    {ExportChoice::Kind::PngSequence, "png"}, {ExportChoice::Kind::TiffSequence, "tif"}, {ExportChoice::Kind::Mp4, "mp4"},
    {ExportChoice::Kind::Apng, "apng"},       {ExportChoice::Kind::Gif, "gif"},          {ExportChoice::Kind::XdtsOnly, "xdts"}};
const std::pair<ExportNumbering, const char *> kNumberingNames[] = {
    {ExportNumbering::Consecutive, "consecutive"}, {ExportNumbering::FramePosition, "position"}, {ExportNumbering::DrawingName, "drawing"}};
} // namespace

void saveExportChoice(QSettings &settings, const ExportChoice &c)
{
    for (const auto &[kind, name] : kKindNames)
        if (kind == c.kind)
            settings.setValue(QStringLiteral("export/format"), QLatin1String(name));
    for (const auto &[numbering, name] : kNumberingNames)
        if (numbering == c.numbering)
            settings.setValue(QStringLiteral("export/numbering"), QLatin1String(name));
    settings.setValue(QStringLiteral("export/prefix"), c.prefix);
    settings.setValue(QStringLiteral("export/originals"), c.includeOriginals);
    settings.setValue(QStringLiteral("export/generated"), c.includeGenerated);
    settings.setValue(QStringLiteral("export/followTiming"), c.followTiming);
    settings.setValue(QStringLiteral("export/transparentPaper"), c.transparentPaper);
    settings.setValue(QStringLiteral("export/previewScale"), c.previewScale);
    settings.setValue(QStringLiteral("export/xdts"), c.writeXdts);
}

ExportChoice restoredExportChoice(const QSettings &settings)
{
    ExportChoice c;
    const QString format = settings.value(QStringLiteral("export/format")).toString();
    for (const auto &[kind, name] : kKindNames)
        if (format == QLatin1String(name))
            c.kind = kind;
    const QString numbering = settings.value(QStringLiteral("export/numbering")).toString();
    for (const auto &[value, name] : kNumberingNames)
        if (numbering == QLatin1String(name))
            c.numbering = value;
    const QString prefix = settings.value(QStringLiteral("export/prefix")).toString().trimmed();
    if (!prefix.isEmpty())
        c.prefix = prefix;
    c.includeOriginals = settings.value(QStringLiteral("export/originals"), c.includeOriginals).toBool();
    c.includeGenerated = settings.value(QStringLiteral("export/generated"), c.includeGenerated).toBool();
    c.followTiming = settings.value(QStringLiteral("export/followTiming"), c.followTiming).toBool();
    c.transparentPaper = settings.value(QStringLiteral("export/transparentPaper"), c.transparentPaper).toBool();
    const double scale = settings.value(QStringLiteral("export/previewScale"), c.previewScale).toDouble();
    if (scale >= 0.05 && scale <= 1.0)
        c.previewScale = scale;
    c.writeXdts = settings.value(QStringLiteral("export/xdts"), c.writeXdts).toBool();
    return c;
}

ExportDialog::ExportDialog(const ExportChoice &initial, int frameCount, bool hasGenerated, bool mp4Available,
                           const QString &mp4Why, int factor, const QString &columnName, QWidget *parent)
    : QDialog(parent), m_frameCount(frameCount), m_columnName(columnName), m_mp4Available(mp4Available), m_mp4Why(mp4Why)
{
    setWindowTitle(tr("Export"));
    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("format"));
    m_kind->addItem(tr("Image sequence (PNG)"), int(ExportChoice::Kind::PngSequence));
    m_kind->addItem(tr("Image sequence (TIFF, 16 bit)"), int(ExportChoice::Kind::TiffSequence));
    m_kind->addItem(tr("Preview video (MP4)"), int(ExportChoice::Kind::Mp4));
    m_kind->addItem(tr("Animated PNG (APNG)"), int(ExportChoice::Kind::Apng));
    m_kind->addItem(tr("Animated GIF (256 colours, for sharing)"), int(ExportChoice::Kind::Gif));
    m_kind->addItem(tr("Timesheet only (XDTS)"), int(ExportChoice::Kind::XdtsOnly));
    if (!mp4Available) {
        if (auto *model = qobject_cast<QStandardItemModel *>(m_kind->model())) {
            QStandardItem *item = model->item(2);
            item->setEnabled(false);
            item->setToolTip(mp4Why);
        }
    }
    form->addRow(tr("Format"), m_kind);

    auto *destRow = new QHBoxLayout;
    m_destination = new QLineEdit(this);
    auto *browse = new QPushButton(tr("Browse…"), this);
    destRow->addWidget(m_destination, 1);
    destRow->addWidget(browse);
    form->addRow(tr("Destination"), destRow);
    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);

    m_prefix = new QLineEdit(this);
    m_prefix->setObjectName(QStringLiteral("prefix"));
    form->addRow(tr("File name prefix"), m_prefix);
    m_numbering = new QComboBox(this);
    m_numbering->setObjectName(QStringLiteral("numbering"));
    m_numbering->addItem(tr("Consecutive (0001, 0002, …)"), int(ExportNumbering::Consecutive));
    m_numbering->addItem(tr("Frame position (gaps where frames are left out)"), int(ExportNumbering::FramePosition));
    m_numbering->addItem(tr("Drawing names from the timesheet (0003, 0003b, …), each once"), int(ExportNumbering::DrawingName));
    form->addRow(tr("Numbering"), m_numbering);

    m_generated = new QCheckBox(factor > 0 ? tr("Include the generated inbetweens (the ×%1 result)").arg(factor)
                                           : tr("Include the generated inbetweens"), this);
    m_generated->setToolTip(tr("Inbetweens > Show the ×2 / ×4 Result picks which result is exported"));
    m_generated->setEnabled(hasGenerated);
    form->addRow(QString(), m_generated);
    m_originals = new QCheckBox(tr("Include the original drawings"), this);
    form->addRow(QString(), m_originals);
    m_timing = new QComboBox(this);
    m_timing->addItem(tr("Follow the timesheet (held frames repeated)"));
    m_timing->addItem(tr("One frame per drawing"));
    form->addRow(tr("Frames"), m_timing);
    m_transparent = new QCheckBox(tr("Transparent paper (white becomes alpha; for line art)"), this);
    m_transparent->setObjectName(QStringLiteral("transparentPaper"));
    m_transparent->setToolTip(tr("Lines keep their darkness and colour over any background; pale paint becomes partly "
                                 "transparent too, so leave it off for painted cels"));
    form->addRow(QString(), m_transparent);

    auto *range = new QHBoxLayout;
    m_first = new QSpinBox(this);
    m_last = new QSpinBox(this);
    m_first->setRange(1, std::max(1, frameCount));
    m_last->setRange(0, std::max(1, frameCount));
    m_last->setSpecialValueText(tr("end"));
    range->addWidget(m_first);
    range->addWidget(new QLabel(tr("to"), this));
    range->addWidget(m_last);
    range->addStretch(1);
    form->addRow(tr("Range"), range);

    m_fps = new QDoubleSpinBox(this);
    m_fps->setRange(1, 120);
    m_fps->setDecimals(2);
    m_fps->setSuffix(tr(" fps"));
    form->addRow(tr("Frame rate"), m_fps);
    m_scale = new QSpinBox(this);
    m_scale->setRange(5, 100);
    m_scale->setSuffix(tr(" %"));
    form->addRow(tr("Preview size"), m_scale);
    m_xdts = new QCheckBox(tr("Also write the timesheet (XDTS) for CLIP STUDIO PAINT and OpenToonz"), this);
    form->addRow(QString(), m_xdts);
    layout->addLayout(form);

    m_note = new QLabel(this);
    m_note->setWordWrap(true);
    m_note->setForegroundRole(QPalette::PlaceholderText);
    layout->addWidget(m_note);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);

    connect(m_kind, &QComboBox::currentIndexChanged, this, [this] {
        adjustDestination();
        updateControls();
    });
    connect(m_destination, &QLineEdit::textChanged, this, &ExportDialog::updateControls);
    connect(m_prefix, &QLineEdit::textChanged, this, &ExportDialog::updateControls);
    connect(m_numbering, &QComboBox::currentIndexChanged, this, [this] {
        adjustPrefix();
        updateControls();
    });
    ExportChoice c = initial;
    if (!hasGenerated)
        c.includeGenerated = false;
    setChoice(c);
}

void ExportDialog::setChoice(const ExportChoice &c)
{
    m_kind->setCurrentIndex(std::max(0, m_kind->findData(int(c.kind))));
    m_destination->setText(c.destination);
    m_prefix->setText(c.prefix);
    {
        const QSignalBlocker keepPrefix(m_numbering); // the prefix is the choice's own
        m_numbering->setCurrentIndex(std::max(0, m_numbering->findData(int(c.numbering))));
    }
    m_originals->setChecked(c.includeOriginals);
    m_generated->setChecked(c.includeGenerated && m_generated->isEnabled());
    m_timing->setCurrentIndex(c.followTiming ? 0 : 1);
    m_transparent->setChecked(c.transparentPaper);
    m_first->setValue(c.firstFrame);
    m_last->setValue(c.lastFrame);
    m_fps->setValue(c.fps);
    m_scale->setValue(int(std::lround(c.previewScale * 100)));
    m_xdts->setChecked(c.writeXdts);
    updateControls();
}

ExportChoice ExportDialog::choice() const
{
    ExportChoice c;
    c.kind = ExportChoice::Kind(m_kind->currentData().toInt());
    c.destination = m_destination->text().trimmed();
    c.prefix = m_prefix->text().trimmed().isEmpty() ? QStringLiteral("frame") : m_prefix->text().trimmed();
    c.numbering = ExportNumbering(m_numbering->currentData().toInt());
    c.includeOriginals = m_originals->isChecked();
    c.includeGenerated = m_generated->isChecked();
    c.followTiming = m_timing->currentIndex() == 0;
    c.transparentPaper = m_transparent->isChecked() && m_transparent->isEnabled();
    c.firstFrame = m_first->value();
    c.lastFrame = m_last->value();
    c.fps = m_fps->value();
    c.previewScale = m_scale->value() / 100.0;
    c.writeXdts = m_xdts->isChecked() || c.kind == ExportChoice::Kind::XdtsOnly;
    return c;
}

QString ExportDialog::xdtsPathFor(const ExportChoice &c)
{
    if (c.kind == ExportChoice::Kind::XdtsOnly)
        return c.destination;
    if (c.kind == ExportChoice::Kind::PngSequence || c.kind == ExportChoice::Kind::TiffSequence)
        return QDir(c.destination).filePath(c.prefix + QStringLiteral(".xdts"));
    const QFileInfo info(c.destination);
    return info.dir().filePath(info.completeBaseName() + QStringLiteral(".xdts"));
}

QString ExportDialog::fileSuffixFor(ExportChoice::Kind kind)
{
    switch (kind) {
    case ExportChoice::Kind::PngSequence:
    case ExportChoice::Kind::TiffSequence: return {};
    case ExportChoice::Kind::Mp4: return QStringLiteral("mp4");
    case ExportChoice::Kind::Apng: return QStringLiteral("png");
    case ExportChoice::Kind::Gif: return QStringLiteral("gif");
    case ExportChoice::Kind::XdtsOnly: return QStringLiteral("xdts");
    }
    return {};
}

void ExportDialog::browse()
{
    const ExportChoice c = choice();
    QString picked;
    switch (c.kind) {
    case ExportChoice::Kind::PngSequence:
    case ExportChoice::Kind::TiffSequence:
        picked = QFileDialog::getExistingDirectory(this, tr("Folder for the image sequence"), c.destination);
        break;
    case ExportChoice::Kind::Mp4:
        picked = QFileDialog::getSaveFileName(this, tr("Preview video"), c.destination, tr("MP4 video (*.mp4)"));
        break;
    case ExportChoice::Kind::Apng:
        picked = QFileDialog::getSaveFileName(this, tr("Animated PNG"), c.destination, tr("Animated PNG (*.png *.apng)"));
        break;
    case ExportChoice::Kind::Gif:
        picked = QFileDialog::getSaveFileName(this, tr("Animated GIF"), c.destination, tr("Animated GIF (*.gif)"));
        break;
    case ExportChoice::Kind::XdtsOnly:
        picked = QFileDialog::getSaveFileName(this, tr("Timesheet"), c.destination, tr("XDTS timesheet (*.xdts)"));
        break;
    }
    if (!picked.isEmpty())
        m_destination->setText(picked);
}

void ExportDialog::adjustDestination()
{
    const auto kind = ExportChoice::Kind(m_kind->currentData().toInt());
    // Suggest the right kind of destination when the format changes.
    QString dest = m_destination->text();
    const QFileInfo info(dest);
    const QString wanted = fileSuffixFor(kind);
    if (!dest.isEmpty()) {
        QString fixed;
        if (wanted.isEmpty() && !info.suffix().isEmpty())
            fixed = info.dir().filePath(info.completeBaseName());
        else if (!wanted.isEmpty() && info.suffix().compare(wanted, Qt::CaseInsensitive) != 0
                 && !(kind == ExportChoice::Kind::Apng && info.suffix().compare(QLatin1String("apng"), Qt::CaseInsensitive) == 0))
            fixed = (info.suffix().isEmpty() ? dest : info.dir().filePath(info.completeBaseName())) + QLatin1Char('.') + wanted;
        if (!fixed.isEmpty() && fixed != dest) {
            m_destination->setText(fixed);
        }
    }
}

void ExportDialog::adjustPrefix()
{
    // Cels named after their drawings carry their column's name (A_0003b),
    // as the timesheet names the column; numbered frames the usual "frame".
    // Only the default prefixes are swapped: one the user typed stays.
    const bool drawingNames = ExportNumbering(m_numbering->currentData().toInt()) == ExportNumbering::DrawingName;
    const QString prefix = m_prefix->text().trimmed();
    if (m_columnName.isEmpty())
        return;
    if (drawingNames && (prefix.isEmpty() || prefix == QLatin1String("frame")))
        m_prefix->setText(m_columnName);
    else if (!drawingNames && prefix == m_columnName)
        m_prefix->setText(QStringLiteral("frame"));
}

void ExportDialog::updateControls()
{
    const auto kind = ExportChoice::Kind(m_kind->currentData().toInt());
    const bool sequence = kind == ExportChoice::Kind::PngSequence || kind == ExportChoice::Kind::TiffSequence;
    const bool movie = kind == ExportChoice::Kind::Mp4 || kind == ExportChoice::Kind::Apng || kind == ExportChoice::Kind::Gif;
    const bool images = kind != ExportChoice::Kind::XdtsOnly;
    m_prefix->setEnabled(sequence);
    m_numbering->setEnabled(sequence);
    m_originals->setEnabled(images);
    const bool drawingNames = sequence && ExportNumbering(m_numbering->currentData().toInt()) == ExportNumbering::DrawingName;
    m_timing->setEnabled(images && !drawingNames); // each drawing is written once either way
    // MP4 has no alpha, GIF only on/off transparency.
    m_transparent->setEnabled(images && kind != ExportChoice::Kind::Mp4 && kind != ExportChoice::Kind::Gif);
    m_first->setEnabled(images);
    m_last->setEnabled(images);
    m_fps->setEnabled(movie);
    m_scale->setEnabled(movie);
    m_xdts->setEnabled(images);
    QString note;
    const QString prefix = m_prefix->text().trimmed().isEmpty() ? QStringLiteral("frame") : m_prefix->text().trimmed();
    if (drawingNames)
        note = tr("Each drawing is written once, named as the timesheet names it (%1_0003, %1_0003b …): the cels the XDTS "
                  "refers to. They are written under temporary names first, so a failed export leaves earlier files as "
                  "they were.").arg(prefix);
    else if (sequence)
        note = tr("Files are named %1_0001 … in playback order; they are written under temporary names first, so a failed "
                  "export leaves earlier files as they were.").arg(prefix);
    else if (kind == ExportChoice::Kind::Mp4 && !m_mp4Available)
        note = m_mp4Why;
    else if (kind == ExportChoice::Kind::XdtsOnly)
        note = tr("Generated drawings are named with letter suffixes (1a, 1b, 1c), which CLIP STUDIO PAINT and OpenToonz read.");
    m_note->setText(note);
}

} // namespace ib
