// The `inbetween` command end to end: exit codes, train → generate files.
#include "TestSupport.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

using namespace ib;

class TestCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void usageErrors()
    {
        QCOMPARE(test::runCli({}).exitCode, 2);
        QCOMPARE(test::runCli({QStringLiteral("frobnicate")}).exitCode, 2);
        const auto r = test::runCli({QStringLiteral("train"), QStringLiteral("somewhere")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("--model")), qPrintable(r.err));
        QCOMPARE(test::runCli({QStringLiteral("generate"), QStringLiteral("x"), QStringLiteral("--model"), QStringLiteral("m"),
                               QStringLiteral("--out"), QStringLiteral("o"), QStringLiteral("--factor"), QStringLiteral("3")}).exitCode, 2);
    }

    void badInputExitCode()
    {
        QTemporaryDir dir;
        const auto r = test::runCli({QStringLiteral("train"), dir.path(), QStringLiteral("--model"), dir.filePath(QStringLiteral("m.ibm"))});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("holds no drawings")), qPrintable(r.err));
        test::writeCut(dir.filePath(QStringLiteral("two")).toStdString(), test::movingDisc({32, 32}, 2, 2));
        const auto two = test::runCli({QStringLiteral("train"), dir.filePath(QStringLiteral("two")), QStringLiteral("--model"), dir.filePath(QStringLiteral("m.ibm"))});
        QCOMPARE(two.exitCode, 3);
        QVERIFY2(two.err.contains(QStringLiteral("at least 3")), qPrintable(two.err));
    }

    void trainThenGenerate()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("カット 1"));
        test::writeCut(cut.toStdString(), test::movingDisc({40, 36}, 4, 3, 4));
        const QString model = dir.filePath(QStringLiteral("model.ibm"));
        auto r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--iterations"),
                               QStringLiteral("6"), QStringLiteral("--progress"), QStringLiteral("json")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // One JSON object per line with the fields scripts rely on.
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QVERIFY(!lines.isEmpty());
        const QJsonObject last = QJsonDocument::fromJson(lines.last().toUtf8()).object();
        QVERIFY(last.contains(QStringLiteral("iteration")) || last.contains(QStringLiteral("path")));
        bool sawProgress = false;
        for (const QString &line : lines) {
            const QJsonObject o = QJsonDocument::fromJson(line.toUtf8()).object();
            if (o.value(QStringLiteral("event")).toString() == QLatin1String("progress")) {
                sawProgress = true;
                for (const char *key : {"iteration", "loss", "iterations_per_second", "eta_seconds"})
                    QVERIFY2(o.contains(QLatin1String(key)), key);
            }
        }
        QVERIFY(sawProgress);

        // An existing model is not overwritten by accident.
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--iterations"), QStringLiteral("8")});
        QCOMPARE(r.exitCode, 2);
        r = test::runCli({QStringLiteral("train"), cut, QStringLiteral("--model"), model, QStringLiteral("--iterations"), QStringLiteral("8"),
                          QStringLiteral("--resume"), QStringLiteral("--progress"), QStringLiteral("json")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral("\"iteration\":8")), qPrintable(r.out));

        const QString out = dir.filePath(QStringLiteral("out"));
        r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--model"), model, QStringLiteral("--out"), out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QDir result(out);
        QCOMPARE(result.entryList({QStringLiteral("*.png")}).size(), 13); // 4(n−1)+1
        QFile json(result.filePath(QStringLiteral("frames.json")));
        QVERIFY(json.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(json.readAll()).object().value(QStringLiteral("frames")).toArray().size(), 13);

        const QString out2 = dir.filePath(QStringLiteral("out2"));
        r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--model"), model, QStringLiteral("--out"), out2,
                          QStringLiteral("--factor"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(QDir(out2).entryList({QStringLiteral("*.png")}).size(), 7); // 2(n−1)+1
    }

    void damagedModelIsBadInput()
    {
        QTemporaryDir dir;
        const QString cut = dir.filePath(QStringLiteral("cut"));
        test::writeCut(cut.toStdString(), test::movingDisc({32, 32}, 3, 2));
        QFile f(dir.filePath(QStringLiteral("bad.ibm")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("PK\x03\x04 not really");
        f.close();
        const auto r = test::runCli({QStringLiteral("generate"), cut, QStringLiteral("--model"), f.fileName(), QStringLiteral("--out"),
                                     dir.filePath(QStringLiteral("o"))});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(QStringLiteral("bad.ibm")), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
