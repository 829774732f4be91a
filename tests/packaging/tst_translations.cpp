// The translations are complete and match the code.
//
// lupdate runs over the sources into a copy of each committed .ts (exactly
// as `ninja update_translations` would); the committed file must already
// hold every text the code asks for and nothing else. Each committed entry
// must be translated (no unfinished, empty, obsolete or vanished entry),
// with the same placeholders as its source. Every context must be one the
// program asks for at run time: lupdate files a message under the bare
// class name when it cannot follow a Q_DECLARE_TR_FUNCTIONS, and such a
// message is never found. Finally the CLI, run in Japanese, speaks it.
//
// Built with: IB_LUPDATE, IB_LUPDATE_LIST (the sources, one per line),
// IB_LUPDATE_ARGS (options and -I folders) and IB_TS_FILES, '|'-separated.

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

namespace {

struct Entry {
    QString context;
    QString source;
    QString comment;
    bool numerus = false;
    QString type;              // "", "unfinished", "obsolete", "vanished"
    QStringList translations;  // one, or the numerus forms
};

// The identity of a message, as QTranslator looks it up.
QString keyOf(const Entry &e)
{
    return e.context + QLatin1String(" | ") + e.source + (e.comment.isEmpty() ? QString() : QLatin1String(" | ") + e.comment);
}

QList<Entry> readTs(const QString &path, QString *error)
{
    QList<Entry> entries;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("cannot read %1").arg(path);
        return entries;
    }
    QXmlStreamReader xml(&file);
    QString context;
    Entry current;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("context")) {
            context.clear();
        } else if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            current = Entry();
            current.context = context;
            current.numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
        } else if (name == QLatin1String("source")) {
            current.source = xml.readElementText();
        } else if (name == QLatin1String("comment")) {
            current.comment = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            current.type = xml.attributes().value(QLatin1String("type")).toString();
            if (current.numerus) {
                while (xml.readNextStartElement())
                    current.translations << xml.readElementText();
            } else {
                current.translations << xml.readElementText();
            }
            entries << current;
        }
    }
    if (xml.hasError())
        *error = QStringLiteral("%1: %2 at line %3").arg(path, xml.errorString()).arg(xml.lineNumber());
    return entries;
}

// %1…%99 and %n, as a sorted list (a placeholder may appear more than once).
QStringList placeholders(const QString &text)
{
    static const QRegularExpression re(QStringLiteral("%(?:L?[0-9]{1,2}|n)"));
    QStringList found;
    for (auto it = re.globalMatch(text); it.hasNext();)
        found << it.next().captured();
    found.sort();
    return found;
}

QStringList sourceFiles()
{
    QFile list(QStringLiteral(IB_LUPDATE_LIST));
    if (!list.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(list.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

} // namespace

class TestTranslations : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void lupdateFindsNothingNew_data();
    void lupdateFindsNothingNew();
    void everyEntryIsTranslated_data();
    void everyEntryIsTranslated();
    void contextsExistAtRunTime_data();
    void contextsExistAtRunTime();
    void cliSpeaksJapanese();
};

void TestTranslations::lupdateFindsNothingNew_data()
{
    QTest::addColumn<QString>("ts");
    for (const QString &ts : QStringLiteral(IB_TS_FILES).split(QLatin1Char('|')))
        QTest::newRow(qPrintable(QFileInfo(ts).fileName())) << ts;
}

void TestTranslations::lupdateFindsNothingNew()
{
    QFETCH(QString, ts);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // Same file name: lupdate takes the language from it for new files.
    const QString copy = dir.filePath(QFileInfo(ts).fileName());
    QVERIFY(QFile::copy(ts, copy));
    QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);

    QStringList args = QStringLiteral(IB_LUPDATE_ARGS).split(QLatin1Char('|'), Qt::SkipEmptyParts);
    args << QStringLiteral("@" IB_LUPDATE_LIST) << QStringLiteral("-ts") << copy;
    QProcess lupdate;
    lupdate.start(QStringLiteral(IB_LUPDATE), args);
    QVERIFY2(lupdate.waitForFinished(120000), "lupdate did not finish");
    QVERIFY2(lupdate.exitStatus() == QProcess::NormalExit && lupdate.exitCode() == 0,
             lupdate.readAllStandardError().constData());

    QString error;
    const QList<Entry> committed = readTs(ts, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const QList<Entry> fresh = readTs(copy, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QSet<QString> before, after;
    for (const Entry &e : committed)
        before.insert(keyOf(e));
    for (const Entry &e : fresh)
        if (e.type != QLatin1String("vanished") && e.type != QLatin1String("obsolete"))
            after.insert(keyOf(e));

    QStringList problems;
    for (const QString &k : after - before)
        problems << QStringLiteral("  in the code, not in the .ts: ") + k;
    for (const QString &k : before - after)
        problems << QStringLiteral("  in the .ts, no longer in the code: ") + k;
    problems.sort();
    QVERIFY2(problems.isEmpty(),
             qPrintable(QStringLiteral("%1 is out of date; run `ninja update_translations`, translate, commit:\n%2")
                            .arg(ts, problems.join(QLatin1Char('\n')))));
}

void TestTranslations::everyEntryIsTranslated_data() { lupdateFindsNothingNew_data(); }

void TestTranslations::everyEntryIsTranslated()
{
    QFETCH(QString, ts);
    QString error;
    const QList<Entry> entries = readTs(ts, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(!entries.isEmpty());
    QStringList problems;
    for (const Entry &e : entries) {
        const QString where = QStringLiteral("  [%1] \"%2\": ").arg(e.context, e.source);
        if (!e.type.isEmpty()) {
            problems << where + e.type;
            continue;
        }
        // Japanese has one plural form.
        if (e.numerus && e.translations.size() != 1)
            problems << where + QStringLiteral("%1 plural forms, Japanese has 1").arg(e.translations.size());
        for (const QString &t : e.translations) {
            if (t.trimmed().isEmpty()) {
                problems << where + QStringLiteral("empty translation");
                continue;
            }
            const QStringList want = placeholders(e.source), got = placeholders(t);
            if (want != got)
                problems << where + QStringLiteral("placeholders %1 in the source, %2 in \"%3\"")
                                        .arg(want.join(QLatin1Char(' ')), got.join(QLatin1Char(' ')), t);
        }
    }
    QVERIFY2(problems.isEmpty(), qPrintable(QStringLiteral("%1:\n%2").arg(ts, problems.join(QLatin1Char('\n')))));
}

void TestTranslations::contextsExistAtRunTime_data() { lupdateFindsNothingNew_data(); }

void TestTranslations::contextsExistAtRunTime()
{
    QFETCH(QString, ts);
    // The contexts the code can ask for: Q_DECLARE_TR_FUNCTIONS(X), the
    // literal of translate("X", ...), and classes with Q_OBJECT (which
    // lupdate names with their namespaces).
    // (No raw strings: moc's preprocessor cannot read them in a macro.)
    static const QRegularExpression declared(QStringLiteral("Q_DECLARE_TR_FUNCTIONS\\s*\\(\\s*([\\w:]+)\\s*\\)"));
    static const QRegularExpression literal(QStringLiteral("(?:translate|QT_TRANSLATE_N?_?NOOP3?)\\s*\\(\\s*\"([^\"]+)\""));
    static const QRegularExpression object(QStringLiteral("\\b(?:class|struct)\\s+(?:\\w+\\s+)?(\\w+)\\b[^;{]*\\{\\s*Q_(?:OBJECT|GADGET)\\b"));
    QSet<QString> exact, classes;
    const QStringList files = sourceFiles();
    QVERIFY(!files.isEmpty());
    for (const QString &path : files) {
        QFile f(path);
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path));
        const QString text = QString::fromUtf8(f.readAll());
        for (auto it = declared.globalMatch(text); it.hasNext();)
            exact.insert(it.next().captured(1));
        for (auto it = literal.globalMatch(text); it.hasNext();)
            exact.insert(it.next().captured(1));
        for (auto it = object.globalMatch(text); it.hasNext();)
            classes.insert(it.next().captured(1));
    }
    QString error;
    const QList<Entry> entries = readTs(ts, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QMap<QString, int> unknown;
    for (const Entry &e : entries) {
        const QString last = e.context.section(QStringLiteral("::"), -1);
        if (!exact.contains(e.context) && !classes.contains(last))
            ++unknown[e.context];
    }
    QStringList problems;
    for (auto it = unknown.cbegin(); it != unknown.cend(); ++it)
        problems << QStringLiteral("  %1 (%2 messages)").arg(it.key()).arg(it.value());
    QVERIFY2(problems.isEmpty(),
             qPrintable(QStringLiteral("%1 has contexts no code asks for, so their texts stay English. lupdate could not "
                                       "tell which Q_DECLARE_TR_FUNCTIONS they belong to (often a function returning "
                                       "std::...): name the struct like its context.\n%2")
                            .arg(ts, problems.join(QLatin1Char('\n')))));
}

void TestTranslations::cliSpeaksJapanese()
{
    // The catalogue is compiled into the binary: no file to install, no
    // path to find. Without arguments the CLI prints its usage and exits 2.
    QProcess cli;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("LC_ALL"), QStringLiteral("ja_JP.UTF-8"));
    env.insert(QStringLiteral("LANG"), QStringLiteral("ja_JP.UTF-8"));
    env.remove(QStringLiteral("LANGUAGE"));
    cli.setProcessEnvironment(env);
    cli.start(QStringLiteral(IB_CLI));
    QVERIFY2(cli.waitForFinished(60000), qPrintable(cli.errorString()));
    QCOMPARE(cli.exitCode(), 2);
    const QString usage = QString::fromUtf8(cli.readAllStandardError());
    QVERIFY2(usage.contains(QStringLiteral("使い方")), qPrintable(usage));
}

QTEST_GUILESS_MAIN(TestTranslations)
#include "tst_translations.moc"
