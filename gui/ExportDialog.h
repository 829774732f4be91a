#pragma once
// The Export dialog: what to write (image sequence PNG/TIFF, MP4 preview,
// APNG, GIF, and an XDTS timesheet of the result), where, and which frames. It
// returns an ExportChoice value; the main window turns it into core export
// calls on a worker. GUI thread only.

#include "export/Export.h"

#include <QDialog>
#include <QString>

class QCheckBox;
class QSettings;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace ib {

struct ExportChoice {
    enum class Kind { PngSequence, TiffSequence, Mp4, Apng, Gif, XdtsOnly };
    Kind kind = Kind::PngSequence;
    QString destination;     // folder (sequences) or file (MP4, APNG, GIF, XDTS)
    QString prefix = QStringLiteral("frame");
    ExportNumbering numbering = ExportNumbering::Consecutive; // image sequences' file names
    bool includeOriginals = true;
    bool includeGenerated = true;      // the result (with inbetweens) or the original timing
    bool followTiming = true;          // one file per frame (holds repeated) or per drawing
    bool transparentPaper = false;     // PNG, TIFF, APNG: white paper as alpha (line art over colour)
    int firstFrame = 1;                // 1-based, inclusive
    int lastFrame = 0;                 // 0 = to the end
    double fps = 24;
    double previewScale = 1.0;
    bool writeXdts = true;             // also write the result's timing next to it
};

// The choices worth keeping between sessions (format, names, which frames,
// paper, preview size, timesheet), under "export/" in the settings; the
// destination and the range belong to a cut and are not kept.
void saveExportChoice(QSettings &settings, const ExportChoice &choice);
ExportChoice restoredExportChoice(const QSettings &settings);

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    // frameCount: frames of the result; hasGenerated: a generated result exists.
    // factor: the generated result's (×2 or ×4), 0 when there is none.
    // columnName: the exported column's, the prefix offered for files
    // named after their drawings.
    ExportDialog(const ExportChoice &initial, int frameCount, bool hasGenerated, bool mp4Available,
                 const QString &mp4Why, int factor = 0, const QString &columnName = {}, QWidget *parent = nullptr);

    ExportChoice choice() const;
    void setChoice(const ExportChoice &choice);

    // The XDTS written next to a destination.
    static QString xdtsPathFor(const ExportChoice &choice);
    // The extension of a one-file kind's destination ("mp4", "png", "gif",
    // "xdts"); empty for the sequences, whose destination is a folder.
    static QString fileSuffixFor(ExportChoice::Kind kind);

private:
    void browse();
    void updateControls();
    void adjustDestination();
    void adjustPrefix();

    int m_frameCount;
    QString m_columnName;
    QComboBox *m_kind = nullptr;
    QLineEdit *m_destination = nullptr;
    QLineEdit *m_prefix = nullptr;
    QComboBox *m_numbering = nullptr;
    QCheckBox *m_originals = nullptr;
    QCheckBox *m_generated = nullptr;
    QComboBox *m_timing = nullptr;
    QCheckBox *m_transparent = nullptr;
    QSpinBox *m_first = nullptr;
    QSpinBox *m_last = nullptr;
    QDoubleSpinBox *m_fps = nullptr;
    QSpinBox *m_scale = nullptr;
    QCheckBox *m_xdts = nullptr;
    QLabel *m_note = nullptr;
    bool m_mp4Available;
    QString m_mp4Why;
};

} // namespace ib
