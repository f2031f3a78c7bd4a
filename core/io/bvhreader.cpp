// SPDX-License-Identifier: GPL-3.0-or-later
#include "bvhmotionparser.h"
#include "bvhtokenizer.h"
#include "sha256.h"
#include "takereader.h"

#include "model/regularfile.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <atomic>
#include <cmath>
#include <climits>
#include <optional>
#include <system_error>
#include <thread>

namespace mocapcut {

using namespace bvh;

namespace {

QString trn(const char *text, qint64 n)
{
    return QCoreApplication::translate("BvhReader", text, nullptr, static_cast<int>(std::min<qint64>(n, INT_MAX)));
}

std::optional<Channel> channelFromName(std::string_view w)
{
    static constexpr std::string_view names[] = {"Xposition", "Yposition", "Zposition",
                                                 "Xrotation", "Yrotation", "Zrotation"};
    for (int i = 0; i < 6; ++i)
        if (equalsNoCase(w, names[i]))
            return static_cast<Channel>(i);
    return std::nullopt;
}

/** Guesses the up axis from the rest pose: the spine and legs run along it, so it
 * collects far more offset length than the forward axis (arms run sideways). */
UpAxis guessUpAxis(const std::vector<Joint> &joints)
{
    double sumY = 0;
    double sumZ = 0;
    for (const Joint &j : joints) {
        if (j.parent < 0)
            continue; // a root's offset is where it stands, not a bone
        sumY += std::abs(j.offset.y());
        sumZ += std::abs(j.offset.z());
    }
    return sumZ > sumY ? UpAxis::Z : UpAxis::Y;
}

/** Reads the HIERARCHY and the MOTION header; leaves the tokenizer at the first row. */
class HeaderParser {
public:
    HeaderParser(const char *begin, const char *end, const QString &file, const ReadLimits &limits,
                 LoadError &error)
        : mTok(begin, end), mFile(file), mLimits(limits), mError(error) {}

    bool parse();

    std::vector<Joint> joints;
    qint64 declaredFrames = 0;
    const char *framesPos = nullptr;
    double frameTime = 0;
    const char *motionBegin = nullptr;

private:
    struct Open {
        size_t joint;
        const char *openedAt;   ///< the ROOT/JOINT/End keyword, for "opened at line N"
        bool hasOffset = false;
        bool hasChannels = false;
    };

    bool fail(const char *at, const QString &message)
    {
        const TextPosition where = locate(mTok.begin(), mTok.end(), at);
        mError.file = mFile;
        mError.line = where.line;
        mError.column = where.column;
        mError.message = message;
        return false;
    }
    QString found(const char *at) const
    {
        return at >= mTok.end() ? QCoreApplication::translate("BvhReader", "end of file") : QStringLiteral("'%1'").arg(excerpt(at, mTok.end()));
    }
    int lineOf(const char *at) const { return locate(mTok.begin(), mTok.end(), at).line; }
    const QString &nameOf(const Open &o) const { return joints[o.joint].name; }

    bool readLabel(std::string_view label, const char *expected);
    bool beginJoint(const char *keyword, bool isRoot, bool isEndSite);
    bool readOffset(Open &open, const char *keyword);
    bool readChannels(Open &open, const char *keyword);
    bool closeJoint();
    bool readMotionHeader();

    BvhTokenizer mTok;
    QString mFile;
    const ReadLimits &mLimits;
    LoadError &mError;
    std::vector<Open> mStack;
};

bool HeaderParser::parse()
{
    const char *begin = mTok.begin();
    if (mTok.end() - begin >= 3 && static_cast<unsigned char>(begin[0]) == 0xEF
        && static_cast<unsigned char>(begin[1]) == 0xBB && static_cast<unsigned char>(begin[2]) == 0xBF)
        mTok.setPos(begin + 3); // UTF-8 byte-order mark
    else if (mTok.end() - begin >= 2
             && ((static_cast<unsigned char>(begin[0]) == 0xFF && static_cast<unsigned char>(begin[1]) == 0xFE)
                 || (static_cast<unsigned char>(begin[0]) == 0xFE && static_cast<unsigned char>(begin[1]) == 0xFF)))
        return fail(begin, QCoreApplication::translate("BvhReader", "the file is UTF-16 encoded; BVH files must be ASCII or UTF-8"));
    mTok.skipWhitespace();
    if (mTok.atEnd())
        return fail(mTok.pos(), mTok.end() == begin ? QCoreApplication::translate("BvhReader", "the file is empty") : QCoreApplication::translate("BvhReader", "the file contains only whitespace"));
    const char *at = mTok.pos();
    if (!equalsNoCase(mTok.readWord(), "HIERARCHY"))
        return fail(at, QCoreApplication::translate("BvhReader", "expected HIERARCHY at the start of a BVH file, found %1").arg(found(at)));

    for (;;) {
        mTok.skipWhitespace();
        at = mTok.pos();
        const std::string_view word = mTok.readWord();
        if (equalsNoCase(word, "ROOT")) {
            if (!beginJoint(at, true, false))
                return false;
        } else if (equalsNoCase(word, "MOTION")) {
            if (joints.empty())
                return fail(at, QCoreApplication::translate("BvhReader", "the HIERARCHY has no ROOT joint"));
            return readMotionHeader();
        } else if (word == "}") {
            return fail(at, QCoreApplication::translate("BvhReader", "unexpected '}' outside of any joint (unbalanced braces)"));
        } else {
            if (joints.empty())
                return fail(at, QCoreApplication::translate("BvhReader", "expected ROOT, found %1").arg(found(at)));
            return fail(at, QCoreApplication::translate("BvhReader", "expected ROOT or MOTION, found %1").arg(found(at)));
        }
        // The body of the root and everything below it, iteratively (depth is bounded by
        // ReadLimits::maxDepth, not by the C++ stack).
        while (!mStack.empty()) {
            mTok.skipWhitespace();
            at = mTok.pos();
            if (mTok.atEnd())
                return fail(at, QCoreApplication::translate("BvhReader", "the file ends inside joint '%1' opened at line %2 (missing '}')")
                                    .arg(nameOf(mStack.back()))
                                    .arg(lineOf(mStack.back().openedAt)));
            const std::string_view w = mTok.readWord();
            Open &open = mStack.back();
            const bool inEndSite = joints[open.joint].isEndSite;
            if (w == "}") {
                if (!closeJoint())
                    return false;
            } else if (equalsNoCase(w, "OFFSET")) {
                if (!readOffset(open, at))
                    return false;
            } else if (equalsNoCase(w, "CHANNELS")) {
                if (inEndSite)
                    return fail(at, QCoreApplication::translate("BvhReader", "an End Site cannot have CHANNELS"));
                if (!readChannels(open, at))
                    return false;
            } else if (equalsNoCase(w, "JOINT") || equalsNoCase(w, "End") || equalsNoCase(w, "EndSite")) {
                if (inEndSite)
                    return fail(at, QCoreApplication::translate("BvhReader", "an End Site cannot have child joints"));
                const bool endSite = !equalsNoCase(w, "JOINT");
                if (equalsNoCase(w, "End")) {
                    mTok.skipBlanks();
                    const char *sitePos = mTok.pos();
                    if (!equalsNoCase(mTok.readWord(), "Site"))
                        return fail(sitePos, QCoreApplication::translate("BvhReader", "expected 'Site' after 'End', found %1").arg(found(sitePos)));
                }
                if (!beginJoint(at, false, endSite))
                    return false;
            } else if (equalsNoCase(w, "MOTION") || equalsNoCase(w, "ROOT")) {
                return fail(at, QCoreApplication::translate("BvhReader", "expected '}' to close joint '%1' opened at line %2, found %3")
                                    .arg(nameOf(open))
                                    .arg(lineOf(open.openedAt))
                                    .arg(found(at)));
            } else if (w == "{") {
                return fail(at, QCoreApplication::translate("BvhReader", "unexpected '{' in joint '%1'").arg(nameOf(open)));
            } else {
                return fail(at, QCoreApplication::translate("BvhReader", "unexpected %1 in joint '%2'; expected OFFSET, CHANNELS, JOINT, End Site or '}'")
                                    .arg(found(at), nameOf(open)));
            }
        }
    }
}

bool HeaderParser::beginJoint(const char *keyword, bool isRoot, bool isEndSite)
{
    if (static_cast<int>(mStack.size()) >= mLimits.maxDepth)
        return fail(keyword, QCoreApplication::translate("BvhReader", "the joints are nested more than %1 levels deep").arg(mLimits.maxDepth));
    if (static_cast<int>(joints.size()) >= mLimits.maxJoints)
        return fail(keyword, QCoreApplication::translate("BvhReader", "more than %1 joints (End Sites included)").arg(mLimits.maxJoints));
    const char *namePos = mTok.pos();
    const std::string_view name = mTok.readName();
    Joint joint;
    joint.parent = isRoot ? -1 : static_cast<int>(mStack.back().joint);
    joint.isEndSite = isEndSite;
    if (isEndSite) {
        joint.endSiteNamed = !name.empty();
        joint.name = name.empty() ? joints[static_cast<size_t>(joint.parent)].name + QLatin1String("_End")
                                  : decodeName(name);
    } else {
        if (name.empty())
            return fail(namePos, isRoot ? QCoreApplication::translate("BvhReader", "expected a joint name after ROOT") : QCoreApplication::translate("BvhReader", "expected a joint name after JOINT"));
        joint.name = decodeName(name);
    }
    mTok.skipWhitespace();
    const char *bracePos = mTok.pos();
    if (mTok.readWord() != "{")
        return fail(bracePos, QCoreApplication::translate("BvhReader", "expected '{' after '%1', found %2").arg(joint.name, found(bracePos)));
    mStack.push_back({joints.size(), keyword});
    joints.push_back(std::move(joint));
    return true;
}

bool HeaderParser::readOffset(Open &open, const char *keyword)
{
    if (open.hasOffset)
        return fail(keyword, QCoreApplication::translate("BvhReader", "joint '%1' has a second OFFSET").arg(nameOf(open)));
    open.hasOffset = true;
    Eigen::Vector3d &offset = joints[open.joint].offset;
    for (int i = 0; i < 3; ++i) {
        mTok.skipWhitespace();
        const char *at = mTok.pos();
        if (mTok.atEnd())
            return fail(at, QCoreApplication::translate("BvhReader", "the file ends inside the OFFSET of joint '%1'").arg(nameOf(open)));
        const char *p = at;
        double v = 0;
        // A '}' may follow the last number directly.
        const char *stop = p;
        while (stop < mTok.end() && !isSpace(*stop) && *stop != '}' && *stop != '{')
            ++stop;
        const NumberStatus status = stop > p ? scanNumber(p, stop, v) : NumberStatus::NotANumber;
        if (status == NumberStatus::NonFinite)
            return fail(at, QCoreApplication::translate("BvhReader", "OFFSET of joint '%1' is not a finite number: %2").arg(nameOf(open), found(at)));
        if (status != NumberStatus::Ok)
            return fail(at, QCoreApplication::translate("BvhReader", "OFFSET of joint '%1' needs 3 numbers; found %2").arg(nameOf(open), found(at)));
        offset[i] = v;
        mTok.setPos(p);
    }
    return true;
}

bool HeaderParser::readChannels(Open &open, const char *keyword)
{
    Joint &joint = joints[open.joint];
    if (open.hasChannels)
        return fail(keyword, QCoreApplication::translate("BvhReader", "joint '%1' has a second CHANNELS line").arg(joint.name));
    open.hasChannels = true;
    mTok.skipBlanks();
    const char *countPos = mTok.pos();
    const std::string_view countWord = mTok.readWord();
    int count = -1;
    const auto r = std::from_chars(countWord.data(), countWord.data() + countWord.size(), count);
    if (countWord.empty() || mTok.pos() != countPos + countWord.size() || r.ec != std::errc()
        || r.ptr != countWord.data() + countWord.size())
        return fail(countPos, QCoreApplication::translate("BvhReader", "expected the number of channels after CHANNELS, found %1").arg(found(countPos)));
    if (count < 0 || count > 6)
        return fail(countPos, QCoreApplication::translate("BvhReader", "CHANNELS %1 is out of range; a joint has 0 to 6 channels").arg(count));
    for (int i = 0; i < count; ++i) {
        mTok.skipBlanks();
        const char *at = mTok.pos();
        if (mTok.atLineEnd())
            return fail(countPos, trn(QT_TRANSLATE_N_NOOP("BvhReader", "CHANNELS declares %1 channels but the line lists %n"), i).arg(count));
        const std::string_view name = mTok.readWord();
        const std::optional<Channel> channel = channelFromName(name);
        if (!channel)
            return fail(at, QCoreApplication::translate("BvhReader", "unknown channel %1 (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)")
                                .arg(found(at)));
        for (Channel c : joint.channels)
            if (c == *channel)
                return fail(at, QCoreApplication::translate("BvhReader", "channel %1 appears twice in joint '%2'").arg(found(at), joint.name));
        joint.channels.push_back(*channel);
    }
    mTok.skipBlanks();
    if (!mTok.atLineEnd() && channelFromName(mTok.peekWord()))
        return fail(countPos, QCoreApplication::translate("BvhReader", "CHANNELS declares %1 channels but the line lists more").arg(count));
    return true;
}

bool HeaderParser::closeJoint()
{
    const Open &open = mStack.back();
    if (!open.hasOffset)
        return fail(mTok.pos() - 1, QCoreApplication::translate("BvhReader", "joint '%1' has no OFFSET").arg(nameOf(open)));
    mStack.pop_back();
    return true;
}

/** Reads "Frames:"-style labels: any case, the colon attached or separate. */
bool HeaderParser::readLabel(std::string_view label, const char *expected)
{
    mTok.skipWhitespace();
    const char *at = mTok.pos();
    std::string_view w = mTok.readWord();
    const size_t colonAt = w.find(':');
    if (colonAt != std::string_view::npos) {
        // "Frames:", and also "Frames:3" with the value glued on.
        mTok.setPos(at + colonAt + 1);
        return equalsNoCase(w.substr(0, colonAt), label)
            || fail(at, QCoreApplication::translate("BvhReader", expected).arg(found(at)));
    }
    if (!equalsNoCase(w, label))
        return fail(at, QCoreApplication::translate("BvhReader", expected).arg(found(at)));
    mTok.skipBlanks();
    const char *colon = mTok.pos();
    if (mTok.atEnd() || *colon != ':')
        return fail(colon, QCoreApplication::translate("BvhReader", expected).arg(found(at)));
    mTok.setPos(colon + 1);
    return true;
}

bool HeaderParser::readMotionHeader()
{
    static const char expectedFrames[] = QT_TRANSLATE_NOOP("BvhReader", "expected 'Frames:' after MOTION, found %1");
    static const char expectedFrameTime[] = QT_TRANSLATE_NOOP("BvhReader", "expected 'Frame Time:' after the frame count, found %1");
    if (!readLabel("Frames", expectedFrames))
        return false;
    mTok.skipBlanks();
    framesPos = mTok.pos();
    {
        const char *p = framesPos;
        const char *stop = p;
        while (stop < mTok.end() && !isSpace(*stop))
            ++stop;
        if (p < stop && *p == '-')
            return fail(framesPos, QCoreApplication::translate("BvhReader", "the frame count cannot be negative: %1").arg(found(framesPos)));
        const auto r = std::from_chars(p, stop, declaredFrames);
        if (r.ec == std::errc::result_out_of_range
            || (r.ec == std::errc() && r.ptr == stop && declaredFrames > std::min<qint64>(mLimits.maxFrames, INT_MAX)))
            return fail(framesPos, QCoreApplication::translate("BvhReader", "Frames: %1 is more than the %2 frames a take may have")
                                       .arg(excerpt(framesPos, mTok.end()))
                                       .arg(std::min<qint64>(mLimits.maxFrames, INT_MAX)));
        if (r.ec != std::errc() || r.ptr != stop)
            return fail(framesPos, QCoreApplication::translate("BvhReader", "expected the number of frames after 'Frames:', found %1").arg(found(framesPos)));
        mTok.setPos(stop);
    }
    // "Frame Time:" is two words; some writers glue them.
    mTok.skipWhitespace();
    const char *at = mTok.pos();
    if (equalsNoCase(mTok.peekWord(), "FrameTime:") || equalsNoCase(mTok.peekWord(), "FrameTime")) {
        if (!readLabel("FrameTime", expectedFrameTime))
            return false;
    } else {
        const std::string_view frame = mTok.readWord();
        if (!equalsNoCase(frame, "Frame"))
            return fail(at, QCoreApplication::translate("BvhReader", expectedFrameTime).arg(found(at)));
        if (!readLabel("Time", expectedFrameTime))
            return false;
    }
    mTok.skipBlanks();
    const char *timePos = mTok.pos();
    if (mTok.atLineEnd())
        return fail(timePos, QCoreApplication::translate("BvhReader", "expected the frame time in seconds after 'Frame Time:', found %1").arg(found(timePos)));
    const char *p = timePos;
    const NumberStatus status = scanNumber(p, mTok.end(), frameTime);
    if (status == NumberStatus::NonFinite || status == NumberStatus::OutOfRange)
        return fail(timePos, QCoreApplication::translate("BvhReader", "the frame time must be a finite number, found %1").arg(found(timePos)));
    if (status != NumberStatus::Ok)
        return fail(timePos, QCoreApplication::translate("BvhReader", "expected the frame time in seconds after 'Frame Time:', found %1").arg(found(timePos)));
    if (!(frameTime > 0))
        return fail(timePos, QCoreApplication::translate("BvhReader", "the frame time must be positive, found %1").arg(found(timePos)));
    mTok.setPos(p);
    mTok.skipBlanks();
    if (!mTok.atLineEnd())
        return fail(mTok.pos(), QCoreApplication::translate("BvhReader", "unexpected %1 after the frame time").arg(found(mTok.pos())));
    motionBegin = mTok.pos();
    return true;
}

QString motionMessage(const MotionError &e, int channels, qint64 frameLimit, const char *end)
{
    switch (e.kind) {
    case MotionError::Kind::TooFewValues:
        if (e.pos >= end)
            return QCoreApplication::translate("BvhReader", "the file ends in the middle of frame %1 (%2 of %3 values); it is truncated")
                .arg(e.frame).arg(e.valuesFound).arg(channels);
        return QCoreApplication::translate("BvhReader", "frame %1 has %2 values, expected %3").arg(e.frame).arg(e.valuesFound).arg(channels);
    case MotionError::Kind::TooManyValues:
        return QCoreApplication::translate("BvhReader", "frame %1 has more than the %2 values the hierarchy defines").arg(e.frame).arg(channels);
    case MotionError::Kind::NotANumber: {
        const QString token = excerpt(e.pos, end);
        const char *tokenEnd = e.pos;
        while (tokenEnd < end && !isSpace(*tokenEnd))
            ++tokenEnd;
        if (tokenEnd >= end) // the last bytes are the start of a number: cut off mid-value
            return QCoreApplication::translate("BvhReader", "the file ends in the middle of a value of frame %1 ('%2'); it is truncated")
                .arg(e.frame).arg(token);
        if (token.contains(QLatin1Char(',')))
            return QCoreApplication::translate("BvhReader", "expected a number in frame %1, found '%2' (BVH numbers use a decimal point, not a comma)")
                .arg(e.frame).arg(token);
        return QCoreApplication::translate("BvhReader", "expected a number in frame %1, found '%2'").arg(e.frame).arg(token);
    }
    case MotionError::Kind::NonFinite:
        return QCoreApplication::translate("BvhReader", "frame %1 contains '%2', which is not a finite number").arg(e.frame).arg(excerpt(e.pos, end));
    case MotionError::Kind::OutOfRange:
        return QCoreApplication::translate("BvhReader", "the value '%2' in frame %1 is out of range").arg(e.frame).arg(excerpt(e.pos, end));
    case MotionError::Kind::TooManyFrames:
        return QCoreApplication::translate("BvhReader", "the take has more than %1 frames, more than MocapCut can load").arg(frameLimit);
    case MotionError::Kind::OutOfMemory:
        return QCoreApplication::translate("BvhReader", "not enough memory to load the motion data");
    case MotionError::Kind::Cancelled:
        return QCoreApplication::translate("BvhReader", "loading was cancelled");
    case MotionError::Kind::None:
        break;
    }
    return QCoreApplication::translate("BvhReader", "invalid motion data");
}

bool parseBvh(const char *data, qint64 size, const QString &displayName, Take &out, LoadError &error,
              const ProgressCallback &progress, const ReadLimits &limits, bool mappedFile = false)
{
    error = LoadError();
    error.file = displayName;
    const char *end = data + size;
    if (size > limits.maxFileBytes) {
        error.message = QCoreApplication::translate("BvhReader", "the file is larger than %1 bytes").arg(limits.maxFileBytes);
        return false;
    }
    if (progress && !progress(0, size)) {
        error.cancelled = true;
        error.message = QCoreApplication::translate("BvhReader", "loading was cancelled");
        return false;
    }
    if (!checkText(data, end, displayName, limits, error)) // bounded lines before any tokenizer loop
        return false;
    HeaderParser header(data, end, displayName, limits, error);
    if (!header.parse())
        return false;

    Skeleton skeleton(std::move(header.joints));
    const int channels = skeleton.channelCount();
    MotionParseOptions options;
    options.channels = channels;
    options.declaredFrames = header.declaredFrames;
    options.maxFrames = std::min<qint64>(limits.maxFrames, INT_MAX);
    options.maxValues = limits.maxValues;
    options.maxThreads = limits.maxThreads;
    options.progress = &progress;
    options.progressOffset = header.motionBegin - data;
    options.progressTotal = size;
    options.releaseInput = mappedFile;
    std::vector<float> values;
    qint64 frames = 0;
    MotionError motionError;
    if (!BvhMotionParser::parse(header.motionBegin, end, options, values, frames, motionError)) {
        const TextPosition where = locate(data, end, motionError.pos);
        error.line = where.line;
        error.column = where.column;
        error.message = motionMessage(motionError, channels,
                                      std::min(options.maxFrames, options.maxValues / std::max(channels, 1)), end);
        error.cancelled = motionError.kind == MotionError::Kind::Cancelled;
        if (error.cancelled)
            error.line = error.column = 0;
        return false;
    }
    if (frames == 0 && header.declaredFrames > 0) {
        const TextPosition where = locate(data, end, end);
        error.line = where.line;
        error.column = where.column;
        error.message = trn(QT_TRANSLATE_N_NOOP("BvhReader", "Frames: says %n frame(s) but no motion rows follow; the file is truncated"),
                            header.declaredFrames);
        return false;
    }
    QStringList warnings;
    if (frames != header.declaredFrames)
        warnings << trn(QT_TRANSLATE_N_NOOP("BvhReader", "Frames: says %1 but %n row(s) follow; using the rows"), frames).arg(header.declaredFrames);
    if (progress && !progress(size, size)) {
        error.cancelled = true;
        error.message = QCoreApplication::translate("BvhReader", "loading was cancelled");
        return false;
    }

    out = Take();
    out.upAxis = guessUpAxis(skeleton.joints());
    out.skeleton = std::move(skeleton);
    out.motion.assign(std::move(values), static_cast<int>(frames), channels, header.frameTime);
    out.formatName = QStringLiteral("BVH");
    out.warnings = warnings;
    return true;
}

/**
 * SHA-256 of the file on its own thread while the parser runs: the hash is
 * sequential, the parse uses every core, so on two cores they overlap instead of
 * adding up. It reads the file through its own descriptor into one buffer rather
 * than the parser's mapping: touching the mapped pages a third time (the parser's
 * row count and parse passes each fault them in and drop them) costs several times
 * more in page faults than copying from the page cache, and the resident set does
 * not grow (docs/PERFORMANCE.md, "Measurements behind the code").
 */
class FileHasher {
public:
    explicit FileHasher(const QString &path)
        : mPath(path)
    {
        try {
            mThread = std::thread([this] { run(); });
        } catch (const std::system_error &) {
            mThread = std::thread(); // no thread to spare: hash on finish()
        }
    }
    ~FileHasher() { cancel(); }
    FileHasher(const FileHasher &) = delete;
    FileHasher &operator=(const FileHasher &) = delete;

    /** Waits for the hex hash (computes it here if no thread could be started); empty if unreadable. */
    QByteArray finish()
    {
        if (mThread.joinable())
            mThread.join();
        else if (!mRan)
            run();
        return mHex;
    }
    /** The parse failed: stop early, the hash is not needed. */
    void cancel()
    {
        mCancel.store(true);
        if (mThread.joinable())
            mThread.join();
    }

private:
    void run()
    {
        mRan = true;
        QFile file(mPath);
        if (!file.open(QIODevice::ReadOnly | QIODevice::Unbuffered))
            return;
        Sha256 hash;
        QByteArray chunk(1 << 20, Qt::Uninitialized);
        for (;;) {
            if (mCancel.load(std::memory_order_relaxed))
                return;
            const qint64 n = file.read(chunk.data(), chunk.size());
            if (n < 0)
                return;
            if (n == 0)
                break;
            hash.addData(chunk.constData(), n);
        }
        mHex = hash.resultHex();
    }

    QString mPath;
    std::atomic<bool> mCancel{false};
    bool mRan = false;
    QByteArray mHex;
    std::thread mThread;
};

} // namespace

bool BvhReader::readFile(const QString &path, Take &out, LoadError &error,
                         const ProgressCallback &progress, const ReadLimits &limits, QByteArray *sha256Hex)
{
    error = LoadError();
    if (sha256Hex)
        sha256Hex->clear();
    error.file = path;
    if (const QString why = notRegularFileReason(path); !why.isEmpty()) {
        error.message = why;
        return false;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        error.message = QCoreApplication::translate("BvhReader", "cannot open the file: %1").arg(file.errorString());
        return false;
    }
    const qint64 size = file.size();
    if (size > limits.maxFileBytes) {
        error.message = QCoreApplication::translate("BvhReader", "the file is larger than %1 bytes").arg(limits.maxFileBytes);
        return false;
    }
    bool ok = false;
    if (size > 0) {
        // Mapping avoids copying hundreds of MB; the parser reads the pages once, in order.
        if (const uchar *mapped = file.map(0, size)) {
            const char *text = reinterpret_cast<const char *>(mapped);
            std::optional<FileHasher> hasher;
            if (sha256Hex)
                hasher.emplace(path);
            ok = parseBvh(text, size, path, out, error, progress, limits, true);
            if (hasher) {
                if (ok)
                    *sha256Hex = hasher->finish();
                else
                    hasher->cancel();
            }
            hasher.reset();
            file.unmap(const_cast<uchar *>(mapped));
        } else {
            const QByteArray bytes = file.read(size); // not mappable (e.g. a pipe): one copy
            ok = parseBvh(bytes.constData(), bytes.size(), path, out, error, progress, limits);
            if (ok && sha256Hex) {
                Sha256 hash;
                hash.addData(bytes);
                *sha256Hex = hash.resultHex();
            }
        }
    } else {
        // Size 0 may still be a stream (a pipe, /proc): read it in bounded chunks.
        QByteArray bytes;
        for (;;) {
            const QByteArray chunk = file.read(qint64(1) << 20);
            if (chunk.isEmpty())
                break;
            if (bytes.size() + chunk.size() > limits.maxFileBytes) {
                error.message = QCoreApplication::translate("BvhReader", "the file is larger than %1 bytes").arg(limits.maxFileBytes);
                return false;
            }
            bytes += chunk;
        }
        ok = parseBvh(bytes.constData(), bytes.size(), path, out, error, progress, limits);
        if (ok && sha256Hex) {
            Sha256 hash;
            hash.addData(bytes);
            *sha256Hex = hash.resultHex();
        }
    }
    if (ok)
        out.sourcePath = QFileInfo(path).absoluteFilePath();
    return ok;
}

bool BvhReader::readData(const QByteArray &data, const QString &displayName, Take &out,
                         LoadError &error, const ProgressCallback &progress, const ReadLimits &limits)
{
    return parseBvh(data.constData(), data.size(), displayName, out, error, progress, limits);
}

} // namespace mocapcut
