// SPDX-License-Identifier: GPL-3.0-or-later
// FlatJsonTree (core/io/flatjson.h) reads JSON as QJsonDocument does or refuses it, and the
// project reader's fast path on it (ProjectReader::readData/readFile) gives exactly what the
// QJsonDocument path gives: the same takes, the same notes, the same message for a broken file.
#include "io/flatjson.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>

using namespace mocapcut;

namespace {

/** Whether flat holds what QJsonDocument read into expected; where says what differs. */
bool sameValue(const FlatJsonValue &flat, const QJsonValue &expected, QString &where, const QString &path = QStringLiteral("$"))
{
    if (flat.type() != expected.type()) {
        where = QStringLiteral("%1: type %2, expected %3").arg(path).arg(flat.type()).arg(expected.type());
        return false;
    }
    switch (expected.type()) {
    case QJsonValue::Bool:
        if (flat.toBool() == expected.toBool())
            return true;
        break;
    case QJsonValue::Double:
        // Bit for bit, so that -0 and 0 differ.
        if (const double a = flat.toDouble(), b = expected.toDouble(); std::memcmp(&a, &b, sizeof(double)) == 0)
            return true;
        where = QStringLiteral("%1: %2, expected %3").arg(path).arg(flat.toDouble(), 0, 'g', 17).arg(expected.toDouble(), 0, 'g', 17);
        return false;
    case QJsonValue::String:
        if (flat.toString() == expected.toString())
            return true;
        break;
    case QJsonValue::Array: {
        const QJsonArray a = expected.toArray();
        if (flat.size() != a.size())
            break;
        for (int i = 0; i < a.size(); ++i)
            if (!sameValue(flat[i], a[i], where, QStringLiteral("%1[%2]").arg(path).arg(i)))
                return false;
        return true;
    }
    case QJsonValue::Object: {
        const QJsonObject o = expected.toObject();
        if (flat.size() != o.size())
            break;
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!sameValue(flat.value(it.key()), it.value(), where, path + QLatin1Char('.') + it.key()))
                return false;
        return true;
    }
    case QJsonValue::Null:
    case QJsonValue::Undefined: return true;
    }
    where = path + QStringLiteral(": differs");
    return false;
}

/**
 * A project of the current format with every field the reader knows: a bone-map override,
 * evidence, labels (one in Chinese, one with escapes), a loop, rejected frames, suggestions,
 * dismissed suggestions, a proposal, the edit time, a second take without a name and with a relative path only.
 */
QByteArray richProject()
{
    QFile f(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/projects/rich_v6.mocapcut"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("rich_v6.mocapcut: %s", qPrintable(f.errorString()));
    return f.readAll();
}

/** The project as ProjectWriter would save it: what two reads are compared by. */
QByteArray written(const ProjectData &data)
{
    ProjectContent content;
    for (const TakeData &t : data.takes)
        content.takes.push_back(&t);
    content.extraLabels = data.extraLabels;
    return QJsonDocument(ProjectWriter::toJson(content, QStringLiteral("/project/p.mocapcut"))).toJson();
}

struct Read {
    bool ok = false;
    ProjectData data;
    LoadError error;
};

Read readFast(const QByteArray &bytes)
{
    Read r;
    r.ok = ProjectReader::readData(bytes, QStringLiteral("p.mocapcut"), QStringLiteral("/project"), r.data, r.error);
    return r;
}

Read readWithQJsonDocument(const QByteArray &bytes)
{
    Read r;
    r.ok = ProjectReader::readDataWithQJsonDocument(bytes, QStringLiteral("p.mocapcut"), QStringLiteral("/project"), r.data, r.error);
    return r;
}

/** Both reads agree: success, the message and its place, and the takes, labels, notes and version. */
void compareReads(const Read &fast, const Read &dom, const QByteArray &bytes)
{
    const QByteArray shown = bytes.left(300);
    QVERIFY2(fast.ok == dom.ok, qPrintable(QStringLiteral("fast %1, QJsonDocument %2 (%3) on %4")
                                               .arg(fast.ok).arg(dom.ok).arg(dom.error.message, QString::fromUtf8(shown))));
    QCOMPARE(fast.error.message, dom.error.message);
    QCOMPARE(fast.error.line, dom.error.line);
    QCOMPARE(fast.error.column, dom.error.column);
    if (!fast.ok)
        return;
    QCOMPARE(fast.data.formatVersion, dom.data.formatVersion);
    QCOMPARE(fast.data.generator, dom.data.generator);
    QCOMPARE(fast.data.extraLabels, dom.data.extraLabels);
    QCOMPARE(fast.data.notes, dom.data.notes);
    QCOMPARE(fast.data.takes.size(), dom.data.takes.size());
    for (size_t i = 0; i < fast.data.takes.size(); ++i) {
        const TakeData &a = fast.data.takes[i], &b = dom.data.takes[i];
        QCOMPARE(a.name, b.name);
        QVERIFY(a.source == b.source);
        QVERIFY(a.cuts == b.cuts);
        QVERIFY(a.params == b.params);
        QVERIFY(a.boneMapOverride == b.boneMapOverride);
        QVERIFY(a.suggestions == b.suggestions);
        QVERIFY(a.proposal == b.proposal);
        QCOMPARE(a.editedMs, b.editedMs);
    }
    QCOMPARE(written(fast.data), written(dom.data));
}

} // namespace

class TestFlatJson : public QObject {
    Q_OBJECT
private slots:
    void readsAsQJsonDocument_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::newRow("scalars") << QByteArray("[true, false, null, 0, -0, 12, -7, 1.5, 1e3, 2.5E-3, 0.0083333, -1.25e+2]");
        QTest::newRow("int64 edges") << QByteArray("[9223372036854775807, -9223372036854775808, 9223372036854775808, 123456789012345678901234567890]");
        QTest::newRow("escapes") << QByteArray("[\"\\\"\\\\\\/\\b\\f\\n\\r\\t\", \"a\\u0041\\u00e9\\u4e2d\", \"\\ud83d\\ude00\", \"\\u0000x\"]");
        QTest::newRow("utf8") << QByteArray("[\"跳跃 \xc3\xa9 \xf0\x9f\x98\x80\"]");
        QTest::newRow("nested") << QByteArray("{\"a\": {\"b\": [1, [2, {\"c\": []}], {}]}, \"d\": \"e\", \"\": 1}");
        QTest::newRow("white space") << QByteArray(" \t\r\n{ \"a\" :\n[ 1 ,2 ] } ");
        QTest::newRow("empty containers") << QByteArray("[[], {}, [[]], {\"a\": {}}]");
    }
    void readsAsQJsonDocument()
    {
        QFETCH(QByteArray, json);
        QJsonParseError pe;
        const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
        QCOMPARE(pe.error, QJsonParseError::NoError);
        FlatJsonTree tree;
        const char *pos = json.constData();
        QVERIFY(tree.parse(pos, json.constData() + json.size()));
        QCOMPARE(FlatJsonTree::skipSpace(pos, json.constData() + json.size()), json.constData() + json.size());
        QString where;
        const QJsonValue expected = doc.isArray() ? QJsonValue(doc.array()) : QJsonValue(doc.object());
        QVERIFY2(sameValue(tree.root(), expected, where), qPrintable(where));
        // Members by either kind of key, and what is not there.
        if (tree.root().isObject()) {
            QVERIFY(tree.root().value(QLatin1String("nope")).isUndefined());
            QVERIFY(tree.root().value(QStringLiteral("nope")).isUndefined());
            QVERIFY(tree.root()[0].isUndefined());
        } else {
            QVERIFY(tree.root()[tree.root().size()].isUndefined());
            QVERIFY(tree.root().value(QLatin1String("a")).isUndefined());
        }
    }

    void refusesWhatItIsNotSureOf_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::newRow("duplicate key") << QByteArray("{\"a\": 1, \"a\": 2}");
        QTest::newRow("escaped key") << QByteArray("{\"\\u0061\": 1}");
        QTest::newRow("byte-order mark") << QByteArray("\xef\xbb\xbf{}");
        QTest::newRow("lone high surrogate") << QByteArray("[\"\\ud800\"]");
        QTest::newRow("lone low surrogate") << QByteArray("[\"\\udc00x\"]");
        QTest::newRow("bad escape") << QByteArray("[\"\\x\"]");
        QTest::newRow("control character") << QByteArray("[\"a\tb\"]");
        QTest::newRow("invalid utf-8") << QByteArray("[\"\xc3\x28\"]");
        QTest::newRow("overlong utf-8") << QByteArray("[\"\xc0\xaf\"]");
        QTest::newRow("utf-8 surrogate") << QByteArray("[\"\xed\xa0\x80\"]");
        QTest::newRow("trailing comma") << QByteArray("[1,]");
        QTest::newRow("missing colon") << QByteArray("{\"a\" 1}");
        QTest::newRow("leading zero") << QByteArray("[01]");
        QTest::newRow("bare point") << QByteArray("[1.]");
        QTest::newRow("bare minus") << QByteArray("[-]");
        QTest::newRow("infinite") << QByteArray("[1e999]");
        QTest::newRow("truncated") << QByteArray("{\"a\": [1, 2");
        QTest::newRow("unquoted") << QByteArray("[nul]");
        QTest::newRow("too deep") << QByteArray(100, '[') + QByteArray(100, ']');
        QTest::newRow("empty") << QByteArray("  ");
    }
    void refusesWhatItIsNotSureOf()
    {
        QFETCH(QByteArray, json);
        FlatJsonTree tree;
        const char *pos = json.constData();
        QVERIFY(!tree.parse(pos, json.constData() + json.size()));
    }

    /** Parsing values one after another reuses the tree: the second value is read on its own. */
    void parsesValuesInSequence()
    {
        const QByteArray json = "{\"a\": [1, 2, 3]} , [\"x\", {\"b\": true}]";
        const char *pos = json.constData(), *end = pos + json.size();
        FlatJsonTree tree;
        QVERIFY(tree.parse(pos, end));
        QCOMPARE(tree.root().value(QLatin1String("a")).size(), 3);
        pos = FlatJsonTree::skipSpace(pos, end);
        QCOMPARE(*pos, ',');
        ++pos;
        QVERIFY(tree.parse(pos, end));
        QVERIFY(tree.root().isArray());
        QCOMPARE(tree.root()[0].toString(), QStringLiteral("x"));
        QVERIFY(tree.root()[1].value(QLatin1String("b")).toBool());
        QCOMPARE(pos, end);
    }

    void projectReadsAsWithQJsonDocument()
    {
        const QByteArray bytes = richProject();
        const Read fast = readFast(bytes), dom = readWithQJsonDocument(bytes);
        QVERIFY2(dom.ok, qPrintable(dom.error.message));
        compareReads(fast, dom, bytes);
        // The rich parts really were read (not both empty).
        QCOMPARE(fast.data.takes.size(), size_t(3));
        QCOMPARE(fast.data.extraLabels, (QStringList{QStringLiteral("Wave"), QStringLiteral("\u8df3\u8dc3")}));
        const TakeData &t = fast.data.takes[0];
        QCOMPARE(t.name, QStringLiteral("take \u00e0 \U0001F600"));
        QCOMPARE(t.cuts.clip(0).label, QStringLiteral("Jump \"high\"\\low"));
        QCOMPARE(t.cuts.clip(1).label, QStringLiteral("\u8df3\u8dc3"));
        QCOMPARE(t.cuts.clipAttributes(0).loop.cycles, 2);
        QCOMPARE(t.cuts.cut(0).evidence.swingLeft, 12.5f);
        QCOMPARE(t.proposal.labels.size(), size_t(1));
        QCOMPARE(t.dismissed, (DismissedSuggestions{{120, 299, QStringLiteral("Wave")}, {300, 499, QStringLiteral("Kick")}}));
        QCOMPARE(t.source.animation, 1);
        QVERIFY(t.boneMapOverride.has_value());
        QCOMPARE(fast.data.takes[1].source.absolutePath, QStringLiteral("/project/sub/b c.bvh"));
        QCOMPARE(fast.data.takes[1].name, QStringLiteral("b c"));
        QCOMPARE(fast.data.notes.size(), 1); // the third take's loop lies outside its clip
    }

    /** What the writer saves reads back into the same bytes, through the fast path. */
    void writtenProjectRoundTrips()
    {
        const Read first = readFast(richProject());
        QVERIFY(first.ok);
        const QByteArray saved = written(first.data);
        const Read again = readFast(saved);
        QVERIFY2(again.ok, qPrintable(again.error.message));
        QCOMPARE(written(again.data), saved);
        // And from a file (mapped): the same.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(saved);
        f.close();
        ProjectData fromFile;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(path, fromFile, error), qPrintable(error.message));
        QCOMPARE(written(fromFile), saved);
    }

    /**
     * Broken variants of the rich project (a byte replaced, dropped or doubled, thousands of
     * times, and some changes a hand edit makes): the fast path accepts exactly what the
     * QJsonDocument path accepts, reads the same takes and refuses with the same message.
     */
    void mutatedProjectsReadAsWithQJsonDocument()
    {
        const QByteArray base = richProject();
        QRandomGenerator random(27);
        const QByteArray alphabet = QByteArrayLiteral("{}[]\",:.-+eE0123456789 \\/untrfalsnul\xc3\xa9");
        int accepted = 0;
        for (int round = 0; round < 3000; ++round) {
            QByteArray bytes = base;
            const int at = int(random.bounded(quint32(bytes.size())));
            switch (random.bounded(3)) {
            case 0: bytes[at] = alphabet[int(random.bounded(quint32(alphabet.size())))]; break;
            case 1: bytes.remove(at, 1); break;
            default: bytes.insert(at, bytes[at]); break;
            }
            compareReads(readFast(bytes), readWithQJsonDocument(bytes), bytes);
            if (QTest::currentTestFailed())
                return;
            accepted += readFast(bytes).ok ? 1 : 0;
        }
        // Both kinds were tried: mutations that still read (a digit changed, a space doubled) and broken ones.
        QVERIFY2(accepted > 100 && accepted < 2900, qPrintable(QString::number(accepted)));

        const QList<QPair<QByteArray, QByteArray>> edits = {
            {"\"formatVersion\": 6", "\"formatVersion\": 5"},
            {"\"formatVersion\": 6", "\"formatVersion\": 6.0"},
            {"\"formatVersion\": 6", "\"formatVersion\": 99"},
            {"\"format\": \"mocapcut-project\"", "\"format\": \"other\""},
            {"\"frame\": 120", "\"frame\": 120.5"},
            {"\"frame\": 300", "\"frame\": 100"},
            {"\"state\": \"confirmed\"", "\"state\": \"maybe\""},
            {"\"cutoffHz\": 0.5", "\"cutoffHz\": 0"},
            {"\"confidence\": 0.921", "\"confidence\": 1.5"},
            {"\"frameTime\": 0.0083333", "\"frameTime\": 0"},
            {"\"edited\": \"2026-12-24T07:38:45.429Z\"", "\"edited\": \"yesterday\""},
            {"\"labels\": [\"Wave\"", "\"labels\": [[1], \"Wave\""},
            {"\"rejected\": [200, 250]", "\"rejected\": [250, 200]"},
            {"\"excluded\": true", "\"excluded\": \"yes\""},
            {"\"animation\": 1", "\"animation\": -1"},
            {"\"central\": [\"hip\", \"head\"], ", ""},
            {"\"cycles\": 2", "\"cycles\": -2"},
            {"\"sha256\": \"\"}", "\"sha256\": 5}"},
            {"\"name\": \"dropped loop\"", "\"name\": \"a\", \"name\": \"b\""},
            {"{\n    \"format\"", "\xef\xbb\xbf{\n    \"format\""},
            {"\n}\n", "\n}\n{}"},
        };
        for (const auto &[from, to] : edits) {
            QByteArray bytes = base;
            QVERIFY2(bytes.contains(from), from.constData());
            bytes.replace(from, to);
            compareReads(readFast(bytes), readWithQJsonDocument(bytes), bytes);
            if (QTest::currentTestFailed())
                return;
        }
        // "takes" before "formatVersion" (not how the writer orders them) reads the same too.
        QByteArray reordered = base;
        reordered.replace("\"formatVersion\": 6,", "");
        reordered.replace("\"takes\": [", "\"formatVersion\": 6, \"takes\": [");
        QVERIFY(readFast(reordered).ok);
        reordered = QByteArrayLiteral("{\"takes\": [], \"formatVersion\": 6, \"format\": \"mocapcut-project\"}");
        compareReads(readFast(reordered), readWithQJsonDocument(reordered), reordered);
    }
};

QTEST_GUILESS_MAIN(TestFlatJson)
#include "tst_flatjson.moc"
