// SPDX-License-Identifier: GPL-3.0-or-later
// JsonTextWriter (core/io/jsontextwriter.h) must write what QJsonDocument::toJson(Indented)
// writes for the same values: `project show` switched to it, and scripts parse and diff
// that output.
#include "io/jsontextwriter.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QTest>

using namespace mocapcut;

namespace {

/** Writes v through the writer, as the JSON tree orders it (QJsonObject iterates its keys sorted). */
void write(JsonTextWriter &w, const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Object: {
        w.beginObject();
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            w.key(it.key());
            write(w, it.value());
        }
        w.endObject();
        break;
    }
    case QJsonValue::Array:
        w.beginArray();
        for (const QJsonValue &e : v.toArray())
            write(w, e);
        w.endArray();
        break;
    case QJsonValue::String: w.value(v.toString()); break;
    case QJsonValue::Bool: w.value(v.toBool()); break;
    case QJsonValue::Double: {
        // Integers go through value(qint64), the rest through value(double), as show does.
        const double d = v.toDouble();
        if (d == std::floor(d) && std::abs(d) < 1e15)
            w.value(static_cast<qint64>(d));
        else
            w.value(d);
        break;
    }
    case QJsonValue::Null:
    case QJsonValue::Undefined: w.null(); break;
    }
}

QByteArray viaWriter(const QJsonObject &o)
{
    JsonTextWriter w;
    write(w, o);
    return w.text();
}

QJsonValue randomValue(QRandomGenerator &g, int depth)
{
    switch (g.bounded(depth > 3 ? 5 : 7)) {
    case 0: return QJsonValue(g.bounded(2) == 1);
    case 1: return QJsonValue(static_cast<int>(g.bounded(2000000)) - 1000000);
    case 2: return QJsonValue(g.generateDouble() * std::pow(10.0, g.bounded(-8, 9)));
    case 3: return QJsonValue();
    case 4: {
        QString s;
        const int n = g.bounded(12);
        for (int i = 0; i < n; ++i)
            s += QChar(char16_t(g.bounded(2) ? g.bounded(0x80) : g.bounded(0x10000)));
        return QJsonValue(s);
    }
    case 5: {
        QJsonArray a;
        const int n = g.bounded(4);
        for (int i = 0; i < n; ++i)
            a.append(randomValue(g, depth + 1));
        return a;
    }
    default: {
        QJsonObject o;
        const int n = g.bounded(5);
        for (int i = 0; i < n; ++i)
            o.insert(QStringLiteral("k%1").arg(g.bounded(100)), randomValue(g, depth + 1));
        return o;
    }
    }
}

} // namespace

class TestJsonTextWriter : public QObject {
    Q_OBJECT
private slots:
    void emptyAndNestedContainers()
    {
        QJsonObject o{{QStringLiteral("a"), QJsonArray()},
                      {QStringLiteral("b"), QJsonObject()},
                      {QStringLiteral("c"), QJsonArray{QJsonArray{}, QJsonArray{1, 2}, QJsonObject{{QStringLiteral("x"), 0.5}}}}};
        QCOMPARE(viaWriter(o), QJsonDocument(o).toJson(QJsonDocument::Indented));
        QCOMPARE(viaWriter(QJsonObject()), QJsonDocument(QJsonObject()).toJson(QJsonDocument::Indented));
    }

    void numbers()
    {
        QJsonObject o;
        const double values[] = {0.0, -0.0, 1.0, 0.0083333, 3.908318, 1e-7, 1.5e300, -2.25, 123456789012.0, 0.1 + 0.2,
                                 std::numeric_limits<double>::infinity(), std::nan("")};
        int k = 0;
        for (double v : values)
            o.insert(QStringLiteral("d%1").arg(k++, 2, 10, QLatin1Char('0')), v);
        o.insert(QStringLiteral("i1"), 2147483647);
        o.insert(QStringLiteral("i2"), -2147483647 - 1);
        o.insert(QStringLiteral("i3"), qint64(1) << 40);
        QCOMPARE(viaWriter(o), QJsonDocument(o).toJson(QJsonDocument::Indented));
    }

    /** member(key, value) writes what key(key) then value(value) write, for each kind of value. */
    void memberIsKeyThenValue()
    {
        JsonTextWriter w;
        w.beginObject();
        w.member(QLatin1String("b"), true);
        w.member(QLatin1String("d"), 0.25);
        w.member(QLatin1String("i"), 7);
        w.member(QLatin1String("l"), QLatin1String("latin"));
        w.member(QLatin1String("n"), qint64(1) << 40);
        w.member(QLatin1String("s"), QStringLiteral("text"));
        w.endObject();
        const QJsonObject o{{QStringLiteral("b"), true}, {QStringLiteral("d"), 0.25}, {QStringLiteral("i"), 7},
                            {QStringLiteral("l"), QStringLiteral("latin")}, {QStringLiteral("n"), qint64(1) << 40},
                            {QStringLiteral("s"), QStringLiteral("text")}};
        QCOMPARE(w.text(), QJsonDocument(o).toJson(QJsonDocument::Indented));
    }

    /** Every UTF-16 code unit alone (control characters, quotes, lone surrogates), and surrogate pairs. */
    void everyCodeUnitIsEscapedAsQtDoes()
    {
        QJsonArray alone;
        for (int u = 0; u < 0x10000; ++u)
            alone.append(QString(QChar(char16_t(u))) + QStringLiteral("x"));
        QString pairs;
        for (char32_t c : {char32_t(0x10000), char32_t(0x1F600), char32_t(0x10FFFF), char32_t(0x20BB7)})
            pairs += QString::fromUcs4(&c, 1);
        pairs += QChar(char16_t(0xd800)); // a high surrogate at the very end
        const QJsonObject o{{QStringLiteral("alone"), alone},
                            {QStringLiteral("pairs"), pairs},
                            {QStringLiteral("\u4e2d\u6587 \"key\"\\"), QStringLiteral("\u6b65\u884c\n\t\u0001")}};
        QCOMPARE(viaWriter(o), QJsonDocument(o).toJson(QJsonDocument::Indented));
    }

    void randomTrees()
    {
        QRandomGenerator g(20240611);
        for (int i = 0; i < 300; ++i) {
            QJsonObject o;
            for (int k = 0; k < 6; ++k)
                o.insert(QStringLiteral("key%1").arg(g.bounded(50)), randomValue(g, 0));
            QCOMPARE(viaWriter(o), QJsonDocument(o).toJson(QJsonDocument::Indented));
        }
    }
};

QTEST_GUILESS_MAIN(TestJsonTextWriter)
#include "tst_jsontextwriter.moc"
