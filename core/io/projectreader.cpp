// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectreader.h"

#include "flatjson.h"
#include "projectformat.h"

#include "model/regularfile.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QScopeGuard>
#include <cmath>

namespace mocapcut {

namespace {

/** 1-based line and column of a byte offset. */
void lineColumn(const QByteArray &data, int offset, int &line, int &column)
{
    line = 1;
    column = 1;
    const int end = std::min(offset, static_cast<int>(data.size()));
    for (int i = 0; i < end; ++i) {
        if (data[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
}

/**
 * Where in the file the parser is ("takes[3].cuts[7].frame"), made into text only when a
 * message needs it: a project of a thousand takes has tens of thousands of fields, and
 * formatting each one's path would cost more than reading it. Refers to its parent, so it
 * lives on the stack of the function that reads that part.
 */
class Where {
public:
    /** A fixed text ("root"). */
    Where(const QString &text) : mText(text) {}
    /** key[index] at the top ("takes[3]"). */
    Where(const char *key, int index) : mKey(key), mIndex(index) {}
    /** parent.key, or parent.key[index]. */
    Where(const Where &parent, const char *key, int index = -1) : mParent(&parent), mKey(key), mIndex(index) {}

    QString toString() const
    {
        QString s = mParent ? mParent->toString() + QLatin1Char('.') : mText;
        if (mKey)
            s += QLatin1String(mKey);
        if (mIndex >= 0)
            s += QStringLiteral("[%1]").arg(mIndex);
        return s;
    }

    /** The take this is in ("takes[3]..." gives 3), or -1 outside the takes. */
    int takeIndex() const
    {
        if (mParent)
            return mParent->takeIndex();
        return mKey && qstrcmp(mKey, "takes") == 0 ? mIndex : -1;
    }

    /**
     * The part below the take in words, for the user: "cut 2 frame", "clip 3 loop cycles",
     * "source frameCount" (an item of a list by its number from 1, a field by its key in the
     * file). Empty for the take itself.
     */
    QString inWords(bool innermost = true) const
    {
        if (!mParent)
            return QString();
        // "proposed cut 2", not "proposal proposed cut 2".
        const bool saysParent = mIndex >= 0 && mParent->mIndex < 0 && mParent->mKey && qstrcmp(mParent->mKey, "proposal") == 0;
        const Where *parent = saysParent ? mParent->mParent : mParent;
        const QString above = parent ? parent->inWords(false) : QString();
        // A field keeps its key (what the user finds in the file); the last one is marked as a
        // field in a translation ("第 1 个分割点 frame 字段").
        const QString key = QLatin1String(mKey);
        const QString self = mIndex >= 0 ? itemInWords(mParent->mKey, mKey, mIndex)
                             : innermost ? QCoreApplication::translate("ProjectReader", "%1", "a field of the project file by its key, as in "
                                                                                              "\"cut 2 frame\"")
                                               .arg(key)
                                         : key;
        return above.isEmpty() ? self : above + QLatin1Char(' ') + self;
    }

private:
    static QString itemInWords(const char *parentKey, const char *key, int index)
    {
        const auto is = [](const char *a, const char *b) { return a && qstrcmp(a, b) == 0; };
        const int n = index + 1;
        if (is(key, "cuts"))
            return is(parentKey, "proposal") ? QCoreApplication::translate("ProjectReader", "proposed cut %1").arg(n)
                                             : QCoreApplication::translate("ProjectReader", "cut %1").arg(n);
        if (is(key, "clips"))
            return QCoreApplication::translate("ProjectReader", "clip %1").arg(n);
        if (is(key, "rejected"))
            return QCoreApplication::translate("ProjectReader", "rejected cut %1").arg(n);
        if (is(key, "suggestions"))
            return QCoreApplication::translate("ProjectReader", "label suggestion %1").arg(n);
        if (is(key, "labels"))
            return QCoreApplication::translate("ProjectReader", "proposed label %1").arg(n);
        if (is(key, "dismissed"))
            return QCoreApplication::translate("ProjectReader", "dismissed suggestion %1").arg(n);
        return QStringLiteral("%1 %2").arg(QLatin1String(key)).arg(n);
    }

    const Where *mParent = nullptr;
    QString mText;
    const char *mKey = nullptr;
    int mIndex = -1;
};

/** The JSON types of QJsonDocument's tree. */
struct QtJson {
    using Object = QJsonObject;
    using Array = QJsonArray;
    using Value = QJsonValue;
};

/** The JSON types of a FlatJsonTree: one value type plays all three parts. */
struct FlatJson {
    using Object = FlatJsonValue;
    using Array = FlatJsonValue;
    using Value = FlatJsonValue;
};

/**
 * Walks a JSON tree (QJsonDocument's or a FlatJsonTree's: the same rules for both) and
 * remembers where it is for messages.
 */
template <class Json>
class Parser {
public:
    using Object = typename Json::Object;
    using Array = typename Json::Array;
    using Value = typename Json::Value;

    QString error;
    QStringList notes; ///< ProjectData::notes
    const TakeData *mTake = nullptr; ///< the take being read, for messages

    /**
     * Inside a take the message names the take (its source file, and its name when that is not
     * the file's) and the place in words before what is wrong, the place in the file after it:
     * "walk.bvh: cut 2 frame: expected a whole number, found 1.5 (takes[0].cuts[1].frame)".
     */
    bool fail(const Where &where, const QString &what)
    {
        const int take = where.takeIndex();
        if (take < 0)
            return fail(where.toString(), what);
        const QString label = mTake ? takeLabel(*mTake, take) : QCoreApplication::translate("ProjectReader", "take %1").arg(take + 1);
        const QString words = where.inWords();
        error = words.isEmpty()
            ? QCoreApplication::translate("ProjectReader", "%1: %2 (%3)").arg(label, what, where.toString())
            //: %1 the take (its file), %2 the place in the take ("cut 2 frame"), %3 what is wrong, %4 the place in the file
            : QCoreApplication::translate("ProjectReader", "%1: %2: %3 (%4)").arg(label, words, what, where.toString());
        return false;
    }
    bool fail(const QString &where, const QString &what)
    {
        error = QCoreApplication::translate("ProjectReader", "%1: %2").arg(where, what);
        return false;
    }

    /** The take a message is about: "walk.bvh", or "walk_2 (walk.bvh)" when its name is not the file's. */
    static QString takeLabel(const TakeData &take, int index)
    {
        const QString path = take.source.absolutePath.isEmpty() ? take.source.relativePath : take.source.absolutePath;
        const QFileInfo file(path);
        if (path.isEmpty())
            return take.name.isEmpty() ? QCoreApplication::translate("ProjectReader", "take %1").arg(index + 1) : take.name;
        if (take.name.isEmpty() || take.name == file.completeBaseName())
            return file.fileName();
        return QCoreApplication::translate("ProjectReader", "%1 (%2)", "a take's name and its source file").arg(take.name, file.fileName());
    }

    bool getObject(const Object &o, const char *key, const Where &where, Object &out, bool optional = false)
    {
        const Value v = o.value(QLatin1String(key));
        if (v.isUndefined() && optional)
            return true;
        if (!v.isObject())
            return fail(Where(where, key), typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "an object"), v));
        out = v.toObject();
        return true;
    }
    bool getArray(const Object &o, const char *key, const Where &where, Array &out, bool optional = false)
    {
        const Value v = o.value(QLatin1String(key));
        if (v.isUndefined() && optional)
            return true;
        if (!v.isArray())
            return fail(Where(where, key), typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "an array"), v));
        out = v.toArray();
        return true;
    }
    bool getString(const Object &o, const char *key, const Where &where, QString &out, bool optional = false)
    {
        const Value v = o.value(QLatin1String(key));
        if (v.isUndefined() && optional)
            return true;
        if (!v.isString())
            return fail(Where(where, key), typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "a string"), v));
        out = v.toString();
        return true;
    }
    bool getBool(const Object &o, const char *key, const Where &where, bool &out, bool optional = false)
    {
        const Value v = o.value(QLatin1String(key));
        if (v.isUndefined() && optional)
            return true;
        if (!v.isBool())
            return fail(Where(where, key), typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "true or false"), v));
        out = v.toBool();
        return true;
    }
    bool getNumber(const Object &o, const char *key, const Where &where, double &out, bool optional = false)
    {
        const Value v = o.value(QLatin1String(key));
        if (v.isUndefined() && optional)
            return true;
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return fail(Where(where, key), typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "a number"), v));
        out = v.toDouble();
        return true;
    }
    bool getInt(const Value &v, const Where &where, int &out)
    {
        const double d = v.toDouble();
        if (!v.isDouble() || d != std::floor(d) || d < -2147483647.0 || d > 2147483647.0)
            return fail(where, typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "a whole number"), v));
        out = static_cast<int>(d);
        return true;
    }
    bool getInt(const Object &o, const char *key, const Where &where, int &out)
    {
        return getInt(o.value(QLatin1String(key)), Where(where, key), out);
    }

    static QString typeName(const Value &v)
    {
        switch (v.type()) {
        case QJsonValue::Null: return QStringLiteral("null");
        case QJsonValue::Bool: return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
        case QJsonValue::Double: return QString::number(v.toDouble());
        case QJsonValue::String: return QLatin1Char('"') + v.toString().left(40) + QLatin1Char('"');
        case QJsonValue::Array: return QCoreApplication::translate("ProjectReader", "an array");
        case QJsonValue::Object: return QCoreApplication::translate("ProjectReader", "an object");
        case QJsonValue::Undefined: break;
        }
        return QCoreApplication::translate("ProjectReader", "nothing");
    }
    QString typeMessage(const char *expected, const Value &v)
    {
        return QCoreApplication::translate("ProjectReader", "expected %1, found %2")
            .arg(QCoreApplication::translate("ProjectReader", expected), typeName(v));
    }

    bool parseTake(const Object &o, const Where &where, const QString &projectDir, TakeData &take)
    {
        // Messages name the take from what is read of it so far.
        mTake = &take;
        const auto forget = qScopeGuard([this] { mTake = nullptr; });
        std::vector<Cut> cuts;
        std::vector<ClipAttributes> clips;
        std::vector<int> rejected;
        if (!parseSource(o, where, projectDir, take) || !parseBoneMap(o, where, take) || !parseDetection(o, where, take)
            || !parseCuts(o, where, take.source.frameCount, cuts)
            || !parseClips(o, where, take.source.frameCount > 0 ? static_cast<int>(cuts.size()) + 1 : 0, take.source.frameCount, clips)
            || !parseRejected(o, where, take.source.frameCount, rejected)
            || !parseSuggestions(o, "suggestions", where, take.source.frameCount, take.suggestions)
            || !parseDismissed(o, where, take.source.frameCount, take.dismissed)
            || !parseProposal(o, where, take.source.frameCount, take.proposal) || !parseEdited(o, where, take.editedMs))
            return false;
        std::vector<LoopRange> loops;
        for (const ClipAttributes &a : clips)
            loops.push_back(a.loop);
        take.cuts = CutList::fromCuts(take.source.frameCount, std::move(cuts), std::move(clips));
        take.cuts.setRejectedFrames(std::move(rejected));
        // A loop must lie inside its clip (export writes it from the clip); a file from an
        // older build may hold one that does not. The take still opens; the user is told.
        for (int i = 0; i < static_cast<int>(loops.size()) && i < take.cuts.clipCount(); ++i)
            if (const LoopRange &loop = loops[static_cast<size_t>(i)]; loop.isSet() && !take.cuts.clipAttributes(i).loop.isSet())
                notes << QCoreApplication::translate("ProjectReader", "%1: the loop %2\u2013%3 of clip %4 lies outside the clip "
                                                                      "(frames %5\u2013%6) and was dropped.")
                             .arg(take.name)
                             .arg(loop.first)
                             .arg(loop.last)
                             .arg(i + 1)
                             .arg(take.cuts.clipFirst(i))
                             .arg(take.cuts.clipLast(i));
        return true;
    }

    /**
     * A cut frame inside a take of `frames` frames (1 to frames - 1) and, when previous >= 0,
     * after the previous cut (sorted and unique): the cuts, the rejected frames, a proposal's cuts.
     */
    bool checkCutFrame(const Where &where, int frame, int frames, int previous = -1)
    {
        if (frame < 1 || frame > frames - 1)
            return fail(where, QCoreApplication::translate("ProjectReader", "frame %1 is outside the take (cuts go from frame 1 to %2)")
                                   .arg(frame).arg(frames - 1));
        if (previous >= 0 && frame <= previous)
            return fail(where, QCoreApplication::translate("ProjectReader", "frame %1 is not after the previous cut at frame %2 (cuts must be sorted and unique)")
                                   .arg(frame).arg(previous));
        return true;
    }

    /** "rejected": frames of candidates the user rejected, inside the recorded frame count. */
    bool parseRejected(const Object &o, const Where &where, int frames, std::vector<int> &rejected)
    {
        Array json;
        if (!getArray(o, "rejected", where, json))
            return false;
        rejected.reserve(static_cast<size_t>(json.size()));
        for (int i = 0; i < json.size(); ++i) {
            const Where rw(where, "rejected", i);
            int frame = 0;
            if (!getInt(json[i], rw, frame) || !checkCutFrame(rw, frame, frames))
                return false;
            rejected.push_back(frame);
        }
        return true;
    }

    /**
     * "suggestions" (or a proposal's "labels", key): label suggestions by frame range, inside the
     * take, sorted, not overlapping.
     */
    bool parseSuggestions(const Object &o, const char *key, const Where &where, int frames, SuggestedLabels &out)
    {
        Array json;
        if (!getArray(o, key, where, json))
            return false;
        out.reserve(static_cast<size_t>(json.size()));
        for (int i = 0; i < json.size(); ++i) {
            const Where sw(where, key, i);
            if (!json[i].isObject())
                return fail(sw, typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "an object"), json[i]));
            const Object s = json[i].toObject();
            SuggestedLabel g;
            if (!getInt(s, "first", sw, g.first) || !getInt(s, "last", sw, g.last) || !getString(s, "label", sw, g.label)
                || !getNumber(s, "confidence", sw, g.confidence))
                return false;
            if (g.first < 0 || g.last < g.first || g.last > frames - 1)
                return fail(sw, QCoreApplication::translate("ProjectReader", "frames %1\u2013%2 are not a range inside the take (frames 0 to %3)")
                                    .arg(g.first).arg(g.last).arg(frames - 1));
            if (!out.empty() && g.first <= out.back().last)
                return fail(sw, QCoreApplication::translate("ProjectReader", "frame %1 is not after the previous suggestion, which ends at frame %2")
                                    .arg(g.first).arg(out.back().last));
            if (g.label.trimmed().isEmpty())
                return fail(Where(sw, "label"), QCoreApplication::translate("ProjectReader", "a suggestion needs a label"));
            if (g.confidence < 0.0 || g.confidence > 1.0)
                return fail(Where(sw, "confidence"),
                            QCoreApplication::translate("ProjectReader", "%1 is not between 0 and 1").arg(g.confidence));
            out.push_back(g);
        }
        return true;
    }

    /**
     * "dismissed" (optional, absent = none): label suggestions the user dismissed, each the
     * frames of its clip and the label, inside the take; kept sorted and unique.
     */
    bool parseDismissed(const Object &o, const Where &where, int frames, DismissedSuggestions &out)
    {
        Array json;
        if (!getArray(o, "dismissed", where, json, true))
            return false;
        for (int i = 0; i < json.size(); ++i) {
            const Where dw(where, "dismissed", i);
            if (!json[i].isObject())
                return fail(dw, typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "an object"), json[i]));
            const Object s = json[i].toObject();
            DismissedSuggestion d;
            if (!getInt(s, "first", dw, d.first) || !getInt(s, "last", dw, d.last) || !getString(s, "label", dw, d.label))
                return false;
            if (d.first < 0 || d.last < d.first || d.last > frames - 1)
                return fail(dw, QCoreApplication::translate("ProjectReader", "frames %1\u2013%2 are not a range inside the take (frames 0 to %3)")
                                    .arg(d.first).arg(d.last).arg(frames - 1));
            if (d.label.trimmed().isEmpty())
                return fail(Where(dw, "label"), QCoreApplication::translate("ProjectReader", "a suggestion needs a label"));
            addDismissal(out, d);
        }
        return true;
    }

    /** "proposal": null, or what the last detection run proposed (method, frame time, sorted cuts inside the take, labels). */
    bool parseProposal(const Object &o, const Where &where, int frames, ProposalRecord &out)
    {
        const Value v = o.value(QStringLiteral("proposal"));
        if (v.isNull() || v.isUndefined())
            return true;
        Object p;
        if (!getObject(o, "proposal", where, p))
            return false;
        const Where pw(where, "proposal");
        Array cuts;
        if (!getString(p, "method", pw, out.method) || !getNumber(p, "frameTime", pw, out.frameTime) || !getArray(p, "cuts", pw, cuts)
            || !parseSuggestions(p, "labels", pw, frames, out.labels)
            || !getBool(p, "labelsFromOtherPerformers", pw, out.labelsFromOtherPerformers, true))
            return false;
        if (out.method.isEmpty())
            return fail(Where(pw, "method"), QCoreApplication::translate("ProjectReader", "a proposal needs the detector that made it"));
        if (!(out.frameTime > 0.0))
            return fail(Where(pw, "frameTime"), QCoreApplication::translate("ProjectReader", "%1 s is not a frame time").arg(out.frameTime));
        for (int i = 0; i < cuts.size(); ++i) {
            const Where cw(pw, "cuts", i);
            int frame = 0;
            if (!getInt(cuts[i], cw, frame) || !checkCutFrame(cw, frame, frames, out.cuts.empty() ? -1 : out.cuts.back()))
                return false;
            out.cuts.push_back(frame);
        }
        return true;
    }

    /** "edited" (optional): when the user last edited the take, ISO 8601 in UTC ("2026-12-24T01:02:03.456Z"). */
    bool parseEdited(const Object &o, const Where &where, qint64 &out)
    {
        QString text;
        if (!getString(o, "edited", where, text, true))
            return false;
        if (text.isEmpty())
            return true;
        const QDateTime t = QDateTime::fromString(text, Qt::ISODateWithMs);
        if (!t.isValid())
            return fail(Where(where, "edited"),
                        QCoreApplication::translate("ProjectReader", "\u201c%1\u201d is not a date and time (ISO 8601, such as 2026-12-24T01:02:03Z)")
                            .arg(text.left(40)));
        out = t.toMSecsSinceEpoch();
        return true;
    }

    /** "name" and "source": where the take's file is and what it was when saved. */
    bool parseSource(const Object &o, const Where &where, const QString &projectDir, TakeData &take)
    {
        Object src;
        if (!getString(o, "name", where, take.name, true) || !getObject(o, "source", where, src))
            return false;
        const Where srcWhere(where, "source");
        QString sha;
        if (!getString(src, "relative", srcWhere, take.source.relativePath, true)
            || !getString(src, "absolute", srcWhere, take.source.absolutePath, true)
            || !getString(src, "sha256", srcWhere, sha, true)
            || !getInt(src, "frameCount", srcWhere, take.source.frameCount))
            return false;
        take.source.sha256 = sha.toLatin1();
        if (src.contains(QLatin1String("animation"))) {
            if (!getInt(src, "animation", srcWhere, take.source.animation))
                return false;
            if (take.source.animation < 0)
                return fail(Where(srcWhere, "animation"),
                            QCoreApplication::translate("ProjectReader", "negative animation index %1").arg(take.source.animation));
        }
        if (take.source.frameCount < 0)
            return fail(Where(srcWhere, "frameCount"),
                        QCoreApplication::translate("ProjectReader", "negative frame count %1").arg(take.source.frameCount));
        if (take.source.relativePath.isEmpty() && take.source.absolutePath.isEmpty())
            return fail(srcWhere, QCoreApplication::translate("ProjectReader", "no source path"));
        if (take.source.absolutePath.isEmpty())
            take.source.absolutePath = QDir::cleanPath(QDir(projectDir).absoluteFilePath(take.source.relativePath));
        if (take.name.isEmpty())
            take.name = QFileInfo(take.source.absolutePath).completeBaseName();
        return true;
    }

    /** "boneMap": the user's override, or null for the automatic map. */
    bool parseBoneMap(const Object &o, const Where &where, TakeData &take)
    {
        const Value bm = o.value(QStringLiteral("boneMap"));
        if (bm.isObject()) {
            BoneMapNames names;
            const Object m = bm.toObject();
            for (size_t b = 0; b < names.size(); ++b) {
                const QString id = featureBoneId(static_cast<FeatureBone>(b));
                const Array pair = m.value(id).toArray();
                const QByteArray key = id.toLatin1();
                if (pair.size() != 2 || !pair[0].isString() || !pair[1].isString())
                    return fail(Where(Where(where, "boneMap"), key.constData()),
                                QCoreApplication::translate("ProjectReader", "expected [\"fromJoint\", \"toJoint\"]"));
                names[b] = {pair[0].toString(), pair[1].toString()};
            }
            take.boneMapOverride = names;
        } else if (!bm.isNull() && !bm.isUndefined()) {
            return fail(Where(where, "boneMap"), typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "an object or null"), bm));
        }
        return true;
    }

    /** "detection": method and parameters. */
    bool parseDetection(const Object &o, const Where &where, TakeData &take)
    {
        Object det;
        if (!getObject(o, "detection", where, det, true))
            return false;
        const Where detWhere(where, "detection");
        if (!getString(det, "method", detWhere, take.params.method, true)
            || !getNumber(det, "param", detWhere, take.params.param, true)
            || !getNumber(det, "cutoffHz", detWhere, take.params.cutoffHz, true)
            || !getNumber(det, "minGapSeconds", detWhere, take.params.minGapSeconds, true))
            return false;
        if (take.params.param < 0.0 || take.params.param > 1.0)
            return fail(Where(detWhere, "param"),
                        QCoreApplication::translate("ProjectReader", "%1 is not between 0 and 1").arg(take.params.param));
        if (take.params.cutoffHz <= 0.0)
            return fail(Where(detWhere, "cutoffHz"),
                        QCoreApplication::translate("ProjectReader", "%1 Hz is not above 0").arg(take.params.cutoffHz));
        return true;
    }

    /** "cuts": sorted, unique, inside the recorded frame count. */
    bool parseCuts(const Object &o, const Where &where, int frames, std::vector<Cut> &cuts)
    {
        Array cutsJson;
        if (!getArray(o, "cuts", where, cutsJson))
            return false;
        cuts.reserve(static_cast<size_t>(cutsJson.size()));
        for (int i = 0; i < cutsJson.size(); ++i) {
            const Where cw(where, "cuts", i);
            if (!cutsJson[i].isObject())
                return fail(cw, typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "an object"), cutsJson[i]));
            const Object c = cutsJson[i].toObject();
            Cut cut;
            QString state;
            if (!getInt(c, "frame", cw, cut.frame) || !getString(c, "state", cw, state))
                return false;
            if (state == QLatin1String("confirmed"))
                cut.state = CutState::Confirmed;
            else if (state == QLatin1String("candidate"))
                cut.state = CutState::Candidate;
            else
                return fail(Where(cw, "state"),
                            QCoreApplication::translate("ProjectReader", "expected \"confirmed\" or \"candidate\", found \"%1\"").arg(state));
            if (!checkCutFrame(Where(cw, "frame"), cut.frame, frames, cuts.empty() ? -1 : cuts.back().frame) || !parseEvidence(c, cw, cut))
                return false;
            cuts.push_back(cut);
        }
        return true;
    }

    /** A cut's "evidence" (why a detector proposed it); absent for cuts the user made. */
    bool parseEvidence(const Object &c, const Where &cw, Cut &cut)
    {
        Object ev;
        if (!getObject(c, "evidence", cw, ev, true))
            return false;
        if (!ev.isEmpty()) {
            const Where ew(cw, "evidence");
            QString kind;
            double sl = 0, sr = 0, ratio = 0, score = 0, param = 0;
            cut.evidence.frame = cut.frame;
            if (!getString(ev, "kind", ew, kind, true) || !getNumber(ev, "swingLeft", ew, sl, true)
                || !getNumber(ev, "swingRight", ew, sr, true) || !getNumber(ev, "ratio", ew, ratio, true)
                || !getNumber(ev, "score", ew, score, true) || !getNumber(ev, "param", ew, param, true) || !getString(ev, "detector", ew, cut.evidence.detector, true))
                return false;
            cut.evidence.kind = kind == QLatin1String("minimum") ? Candidate::Kind::Minimum
                : kind == QLatin1String("score")                 ? Candidate::Kind::Score
                                                                 : Candidate::Kind::Maximum;
            cut.evidence.swingLeft = static_cast<float>(sl);
            cut.evidence.swingRight = static_cast<float>(sr);
            cut.evidence.ratio = static_cast<float>(ratio);
            cut.evidence.score = static_cast<float>(score);
            cut.evidence.param = static_cast<float>(param);
        }
        return true;
    }

    /** A clip's "loop": null, or {"first", "last"} frames inside the take with first < last, and optionally "cycles". */
    bool parseLoop(const Object &clip, const Where &where, int frames, LoopRange &loop)
    {
        const Value v = clip.value(QStringLiteral("loop"));
        if (v.isUndefined() || v.isNull())
            return true;
        Object o;
        if (!getObject(clip, "loop", where, o))
            return false;
        const Where lw(where, "loop");
        if (!getInt(o, "first", lw, loop.first) || !getInt(o, "last", lw, loop.last))
            return false;
        // "cycles" is optional (files that predate it, or a range set by hand): 0 = not known.
        if (o.contains(QStringLiteral("cycles"))) {
            if (!getInt(o, "cycles", lw, loop.cycles))
                return false;
            if (loop.cycles < 0)
                return fail(Where(lw, "cycles"), QCoreApplication::translate("ProjectReader", "%1 is not a number of cycles").arg(loop.cycles));
        }
        if (loop.first < 0 || loop.last <= loop.first || loop.last > frames - 1)
            return fail(lw, QCoreApplication::translate("ProjectReader", "frames %1-%2 are not a loop inside the take (frames 0-%3)")
                                .arg(loop.first).arg(loop.last).arg(frames - 1));
        return true;
    }

    /** "clips": one entry per clip when present (label, excluded, loop). */
    bool parseClips(const Object &o, const Where &where, int clipCount, int frames, std::vector<ClipAttributes> &clips)
    {
        Array clipsJson;
        if (!getArray(o, "clips", where, clipsJson, true))
            return false;
        if (o.contains(QStringLiteral("clips"))) {
            if (clipsJson.size() != clipCount)
                return fail(Where(where, "clips"),
                            QCoreApplication::translate("ProjectReader", "%1 entries for %n clip(s)", nullptr, clipCount)
                                .arg(clipsJson.size()));
            for (int i = 0; i < clipsJson.size(); ++i) {
                const Where kw(where, "clips", i);
                if (!clipsJson[i].isObject())
                    return fail(kw, typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "an object"), clipsJson[i]));
                ClipAttributes a;
                if (!getString(clipsJson[i].toObject(), "label", kw, a.label, true)
                    || !getBool(clipsJson[i].toObject(), "excluded", kw, a.excluded, true)
                    || !parseLoop(clipsJson[i].toObject(), kw, frames, a.loop))
                    return false;
                clips.push_back(a);
            }
        }
        return true;
    }
};

} // namespace

namespace {

/** The JSON of data, or false with error set (the line and column of a syntax error). */
bool parseJson(const QByteArray &data, QJsonDocument &doc, LoadError &error)
{
    if (data.trimmed().isEmpty()) {
        // Qt says "illegal value" at 1:1; an empty file is what a failed copy or a full disk leaves.
        error.line = 1;
        error.column = 1;
        error.message = data.isEmpty() ? QCoreApplication::translate("ProjectReader", "the file is empty")
                                       : QCoreApplication::translate("ProjectReader", "the file contains only whitespace");
        return false;
    }
    QJsonParseError pe;
    doc = QJsonDocument::fromJson(data, &pe);
    if (pe.error != QJsonParseError::NoError) {
        lineColumn(data, pe.offset, error.line, error.column);
        error.message = QCoreApplication::translate("ProjectReader", "not valid JSON: %1").arg(pe.errorString());
        return false;
    }
    return true;
}

/**
 * The project in doc (taken: its tree is freed as the takes are read); false with
 * error.message set.
 */
bool readDocument(QJsonDocument doc, const QString &projectDir, ProjectData &out, LoadError &error);

/**
 * The project in [data, data + size) read without QJsonDocument: the root's members one by
 * one and each take as a FlatJsonTree of its own (reused), converted and dropped before the
 * next. Only a file of the current format version with "format" and "formatVersion" before
 * "takes" (as ProjectWriter writes them) is read this way; false for anything else and for
 * anything wrong, and the caller reads the text with QJsonDocument instead (readDocument(),
 * which says what is wrong). The same Parser reads both trees, so both give the same takes.
 */
bool readFlat(const char *data, qsizetype size, const QString &projectDir, ProjectData &out);

} // namespace

bool ProjectReader::readFile(const QString &path, ProjectData &out, LoadError &error)
{
    error = LoadError();
    error.file = path;
    QFile f(path);
    if (!f.exists()) {
        error.message = QCoreApplication::translate("ProjectReader", "The project file does not exist.");
        return false;
    }
    if (const QString why = notRegularFileReason(path); !why.isEmpty()) {
        error.message = why;
        return false;
    }
    if (!f.open(QIODevice::ReadOnly)) {
        error.message = QCoreApplication::translate("ProjectReader", "Cannot open the project file: %1").arg(f.errorString());
        return false;
    }
    constexpr qint64 kMaxBytes = qint64(512) * 1024 * 1024;
    if (f.size() > kMaxBytes) {
        error.message = QCoreApplication::translate("ProjectReader", "The project file is too large (%1 MB).").arg(f.size() / (1024 * 1024));
        return false;
    }
    // Mapped, not read: a library's project file is megabytes, and readAll() would grow a
    // buffer for it step by step; the mapping shares the page cache's pages.
    // Unmapped once parsed: the tree holds copies of its strings, and the takes are read from
    // the tree with the file's pages no longer counted in the editor's memory.
    const qint64 size = f.size();
    if (uchar *mapped = size > 0 ? f.map(0, size) : nullptr) {
        error = LoadError();
        error.file = path;
        out = ProjectData();
        const QString projectDir = QFileInfo(path).absolutePath();
        if (readFlat(reinterpret_cast<const char *>(mapped), size, projectDir, out)) {
            f.unmap(mapped);
            return true;
        }
        out = ProjectData();
        QJsonDocument doc;
        const bool parsed = parseJson(QByteArray::fromRawData(reinterpret_cast<const char *>(mapped), size), doc, error);
        f.unmap(mapped);
        return parsed && readDocument(std::move(doc), projectDir, out, error);
    }
    const QByteArray data = f.readAll();
    return readData(data, path, QFileInfo(path).absolutePath(), out, error);
}


bool ProjectReader::readData(const QByteArray &data, const QString &displayName, const QString &projectDir,
                             ProjectData &out, LoadError &error)
{
    error = LoadError();
    error.file = displayName;
    out = ProjectData();
    if (readFlat(data.constData(), data.size(), projectDir, out))
        return true;
    return readDataWithQJsonDocument(data, displayName, projectDir, out, error);
}

bool ProjectReader::readDataWithQJsonDocument(const QByteArray &data, const QString &displayName, const QString &projectDir,
                                              ProjectData &out, LoadError &error)
{
    error = LoadError();
    error.file = displayName;
    out = ProjectData();
    QJsonDocument doc;
    return parseJson(data, doc, error) && readDocument(std::move(doc), projectDir, out, error);
}

namespace {

bool readDocument(QJsonDocument doc, const QString &projectDir, ProjectData &out, LoadError &error)
{
    if (!doc.isObject()) {
        error.message = QCoreApplication::translate("ProjectReader", "not a MocapCut project (the file is not a JSON object)");
        return false;
    }
    QJsonObject root = doc.object();
    // The tree of a large project is several times the file's size: it is freed take by take
    // below as the takes are parsed, which needs root (then the takes array) to be its only
    // owner, or each change would copy the whole tree.
    doc = QJsonDocument();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(ProjectFormat::formatName())) {
        error.message = QCoreApplication::translate("ProjectReader", "not a MocapCut project (\"format\" is not \"%1\")")
                            .arg(QLatin1String(ProjectFormat::formatName()));
        return false;
    }
    Parser<QtJson> p;
    int version = 0;
    if (!p.getInt(root, "formatVersion", QStringLiteral("root"), version)) {
        error.message = p.error;
        return false;
    }
    out.generator = root.value(QStringLiteral("generator")).toString();
    if (version > ProjectFormat::kCurrentVersion) {
        error.message = QCoreApplication::translate(
                            "ProjectReader",
                            "This project was saved by a newer MocapCut (%1, format version %2); this version reads up to format version %3. "
                            "Open it with a newer MocapCut; it has not been changed.")
                            .arg(out.generator.isEmpty() ? QStringLiteral("?") : out.generator)
                            .arg(version)
                            .arg(ProjectFormat::kCurrentVersion);
        return false;
    }
    if (version < ProjectFormat::kOldestVersion) {
        error.message = QCoreApplication::translate("ProjectReader", "unknown format version %1").arg(version);
        return false;
    }
    out.formatVersion = version;
    QString why;
    if (!ProjectFormat::migrate(root, version, &why)) {
        error.message = QCoreApplication::translate("ProjectReader", "cannot upgrade from format version %1: %2").arg(version).arg(why);
        return false;
    }

    QJsonArray takes;
    QJsonArray labels;
    if (!p.getArray(root, "takes", QStringLiteral("root"), takes) || !p.getArray(root, "labels", QStringLiteral("root"), labels, true)) {
        error.message = p.error;
        return false;
    }
    for (const QJsonValue &l : labels)
        if (l.isString() && !l.toString().isEmpty())
            out.extraLabels.append(l.toString());
    root.remove(QStringLiteral("takes")); // takes is now the only owner of its elements
    out.takes.reserve(static_cast<size_t>(takes.size()));
    for (int i = 0; i < takes.size(); ++i) {
        const Where where("takes", i);
        const QJsonValue value = takes.at(i);
        if (!value.isObject()) {
            p.fail(where, p.typeMessage(QT_TRANSLATE_NOOP("ProjectReader", "an object"), value));
            error.message = p.error;
            return false;
        }
        // Parsed in place: moving a TakeData into the vector cost as much as a third of parsing it.
        if (!p.parseTake(value.toObject(), where, projectDir, out.takes.emplace_back())) {
            error.message = p.error;
            return false;
        }
        // The take's subtree goes now, so its memory serves the takes parsed next.
        takes.replace(i, QJsonValue());
    }
    out.notes = p.notes;
    return true;
}

} // namespace

namespace {

bool readFlat(const char *data, qsizetype size, const QString &projectDir, ProjectData &out)
{
    const char *pos = FlatJsonTree::skipSpace(data, data + size);
    const char *const end = data + size;
    if (pos >= end || *pos != '{')
        return false;
    ++pos;
    FlatJsonTree tree;
    Parser<FlatJson> p;
    bool formatSeen = false, versionSeen = false, takesSeen = false;
    QStringList keys;
    while (true) {
        pos = FlatJsonTree::skipSpace(pos, end);
        QString key;
        if (pos >= end || *pos != '"' || !FlatJsonTree::parseString(pos, end, key) || keys.contains(key))
            return false;
        keys << key;
        pos = FlatJsonTree::skipSpace(pos, end);
        if (pos >= end || *pos != ':')
            return false;
        ++pos;
        if (key == QLatin1String("takes")) {
            if (!formatSeen || !versionSeen)
                return false;
            pos = FlatJsonTree::skipSpace(pos, end);
            if (pos >= end || *pos != '[')
                return false;
            ++pos;
            pos = FlatJsonTree::skipSpace(pos, end);
            if (pos < end && *pos == ']') {
                ++pos;
            } else {
                for (int i = 0;; ++i) {
                    if (!tree.parse(pos, end) || !tree.root().isObject())
                        return false;
                    // Parsed in place: moving a TakeData into the vector costs a third of parsing it.
                    if (!p.parseTake(tree.root(), Where("takes", i), projectDir, out.takes.emplace_back()))
                        return false;
                    pos = FlatJsonTree::skipSpace(pos, end);
                    if (pos < end && *pos == ',') {
                        ++pos;
                        continue;
                    }
                    if (pos >= end || *pos != ']')
                        return false;
                    ++pos;
                    break;
                }
            }
            takesSeen = true;
        } else {
            if (!tree.parse(pos, end))
                return false;
            const FlatJsonValue v = tree.root();
            if (key == QLatin1String("format")) {
                if (v.toString() != QLatin1String(ProjectFormat::formatName()))
                    return false;
                formatSeen = true;
            } else if (key == QLatin1String("formatVersion")) {
                if (!p.getInt(v, QStringLiteral("root"), out.formatVersion) || out.formatVersion != ProjectFormat::kCurrentVersion)
                    return false;
                versionSeen = true;
            } else if (key == QLatin1String("generator")) {
                out.generator = v.toString();
            } else if (key == QLatin1String("labels")) {
                if (!v.isArray())
                    return false;
                for (int i = 0; i < v.size(); ++i)
                    if (v[i].isString() && !v[i].toString().isEmpty())
                        out.extraLabels.append(v[i].toString());
            }
        }
        pos = FlatJsonTree::skipSpace(pos, end);
        if (pos < end && *pos == ',') {
            ++pos;
            continue;
        }
        if (pos >= end || *pos != '}')
            return false;
        ++pos;
        break;
    }
    if (FlatJsonTree::skipSpace(pos, end) != end || !formatSeen || !versionSeen || !takesSeen)
        return false;
    out.notes = p.notes;
    return true;
}

} // namespace

int ProjectReader::peekVersion(const QString &path)
{
    QFile f(path);
    if (!isRegularFile(path) || !f.open(QIODevice::ReadOnly))
        return 0;
    const QJsonDocument doc = QJsonDocument::fromJson(f.read(qint64(512) * 1024 * 1024));
    const QJsonObject root = doc.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(ProjectFormat::formatName()))
        return 0;
    return root.value(QStringLiteral("formatVersion")).toInt();
}

} // namespace mocapcut
