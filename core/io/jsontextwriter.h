// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QLatin1String>
#include <QString>
#include <QtGlobal>

#include <functional>
#include <vector>

namespace mocapcut {

/**
 * Writes JSON text as it goes, byte for byte what QJsonDocument::toJson(Indented) makes of
 * the same values (four-space indent, "key": value, numbers as QByteArray::number writes
 * them, the same string escapes), without building a QJsonObject tree first: listing a
 * project of a thousand takes through QJsonObject spends more time inserting keys than
 * anything else. QJsonObject sorts its keys; callers give each object's keys in that order
 * (ascending UTF-16), which a debug build checks.
 */
class JsonTextWriter {
public:
    /**
     * Without a sink the text collects in text(). With one, the writer hands it what it has
     * whenever that passes 64 KB, and the rest at flush(): a long listing goes out through a
     * small buffer that stays in memory instead of growing to the whole text.
     */
    using Sink = std::function<void(const QByteArray &)>;
    explicit JsonTextWriter(Sink sink = {});

    void beginObject();
    void endObject();
    void beginArray();
    void endArray();
    /** The key of the next value (inside an object). */
    void key(QStringView name);
    void key(QLatin1String name);

    void value(const QString &text);
    void value(QLatin1String text);
    void value(bool b);
    void value(int n) { value(qint64(n)); }
    void value(qint64 n);
    /** Non-finite numbers are written as null, as QJsonDocument does. */
    void value(double d);
    void null();
    /** key(name), then value(v): one member of an object, as most members are written. */
    template <typename T>
    void member(QLatin1String name, const T &v)
    {
        key(name);
        value(v);
    }

    /** The text so far (without a sink); complete once the outermost container has ended. */
    const QByteArray &text() const { return mOut; }
    /** Hands the text not yet handed on to the sink. */
    void flush();

    /** s as QJsonDocument escapes a string (without the quotes). */
    static void appendEscaped(QByteArray &out, QStringView s);

private:
    void beforeValue();
    void open(char bracket);
    void close(char bracket);
    void keyPrefix();
    void maybeFlush();

    struct Level {
        int items = 0;
        bool object = false;
#ifndef QT_NO_DEBUG
        QString lastKey; ///< checks the order
#endif
    };
    Sink mSink;
    QByteArray mOut;
    std::vector<Level> mStack;
    bool mHaveKey = false;
};

} // namespace mocapcut
