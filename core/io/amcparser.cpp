// SPDX-License-Identifier: GPL-3.0-or-later
#include "amcparser.h"

#include "asflinescanner.h"

#include <QCoreApplication>
#include <algorithm>
#include <string_view>
#include <unordered_map>

namespace mocapcut {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr int kProgressEveryLines = 4096;

/**
 * One parse of an AMC file: the state the lines share (which frame is being filled,
 * which bones it has seen, degrees or radians) and one method per kind of line.
 * Every method returns false after filling error.
 */
class AmcParse {
public:
    AmcParse(const QByteArray &data, const QString &displayName, const AsfSkeleton &asf, AsfAmcConverter &converter,
             AmcMotion &out, QStringList &warnings, LoadError &error, const ReadLimits &limits)
        : mScanner(data.constData(), data.constData() + data.size(), limits.maxLineBytes)
        , mDisplayName(displayName), mAsf(asf), mConverter(converter), mOut(out), mWarnings(warnings), mError(error)
        , mLimits(limits), mChannelCount(converter.skeleton().channelCount())
        , mValues(static_cast<size_t>(asf.valueCount), 0.0), mSeenInFrame(asf.bones.size(), -1)
        , mDegrees(asf.anglesInDegrees)
    {
        for (size_t i = 0; i < asf.bones.size(); ++i)
            mBoneIndex.emplace(asf.bones[i].name, static_cast<int>(i));
    }

    bool run(const ProgressCallback &progress)
    {
        while (mScanner.next()) {
            if (progress && mScanner.line() % kProgressEveryLines == 0 && !progress(mScanner.offset(), mScanner.size())) {
                mError = LoadError();
                mError.file = mDisplayName;
                mError.cancelled = true;
                mError.message = QCoreApplication::translate("AsfAmcReader", "loading was cancelled");
                return false;
            }
            const auto &t = mScanner.tokens();
            if (t.empty())
                continue;
            int number = 0;
            const bool ok = t[0].text.front() == ':'                  ? header(t)
                            : t.size() == 1 && asfParseInt(t[0].text, number) ? startFrame(number)
                                                                      : boneValues(t);
            if (!ok)
                return false;
        }
        if (mScanner.problem() != AsfLineScanner::Problem::None)
            return fail(mScanner.problem() == AsfLineScanner::Problem::NulByte ? mScanner.problemColumn() : 0,
                        asfProblemMessage(mScanner, false));
        if (!mInFrames)
            return fail(mScanner.endColumn(), QCoreApplication::translate("AsfAmcReader", "the file has no frames"));
        if (!completeFrame(true))
            return false;
        if (progress)
            progress(mScanner.size(), mScanner.size());
        return true;
    }

private:
    using Tokens = std::vector<AsfToken>;

    bool fail(int column, const QString &message)
    {
        mError.file = mDisplayName;
        mError.line = std::max(1, mScanner.line()); // an empty file fails on its (empty) line 1
        mError.column = column;
        mError.message = message;
        return false;
    }

    /** ":DEGREES", ":FULLY-SPECIFIED", ":SAMPLES-PER-SECOND 120": only before the first frame. */
    bool header(const Tokens &t)
    {
        const std::string_view first = t[0].text;
        if (mInFrames)
            return fail(t[0].column, QCoreApplication::translate("AsfAmcReader", "unexpected header '%1' between frames")
                                         .arg(asfTokenText(first)));
        const std::string_view key = first.substr(1);
        if (asfEqualsNoCase(key, "degrees"))
            mDegrees = true;
        else if (asfEqualsNoCase(key, "radians"))
            mDegrees = false;
        else if (asfEqualsNoCase(key, "samples-per-second") || asfEqualsNoCase(key, "frames-per-second")) {
            double fps = 0;
            if (t.size() != 2 || !asfParseDouble(t[1].text, fps) || fps <= 0 || fps > 100000)
                return fail(t.size() > 1 ? t[1].column : mScanner.endColumn(),
                            QCoreApplication::translate("AsfAmcReader", "'%1' needs a positive frame rate")
                                .arg(asfTokenText(first)));
            mOut.frameTime = 1.0 / fps;
        } else if (!asfEqualsNoCase(key, "fully-specified")) {
            mWarnings << QCoreApplication::translate("AsfAmcReader", "%1, line %2: unknown header '%3' ignored")
                             .arg(mDisplayName).arg(mScanner.line()).arg(asfTokenText(first));
        }
        return true;
    }

    /** A frame number: the previous frame is complete, a new one starts. */
    bool startFrame(int number)
    {
        if (mInFrames && !completeFrame(false))
            return false;
        if (mInFrames && number != mFrameNumber + 1 && !mJumpWarned) {
            mWarnings << QCoreApplication::translate("AsfAmcReader", "%1, line %2: frame numbers jump from %3 to %4; frames are used in file order")
                             .arg(mDisplayName).arg(mScanner.line()).arg(mFrameNumber).arg(number);
            mJumpWarned = true;
        }
        mInFrames = true;
        mFrameNumber = number;
        mFrameLine = mScanner.line();
        ++mFrameIndex;
        return true;
    }

    /** "lfemur 10.2 -3.1 4.0": one bone's degrees of freedom in the frame being filled. */
    bool boneValues(const Tokens &t)
    {
        const std::string_view first = t[0].text;
        if (!mInFrames)
            return fail(t[0].column, QCoreApplication::translate("AsfAmcReader", "expected a frame number, found '%1'")
                                         .arg(asfTokenText(first)));
        const auto found = mBoneIndex.find(first);
        if (found == mBoneIndex.end()) {
            int dummy = 0;
            if (asfParseInt(first, dummy))
                return fail(t[1].column, QCoreApplication::translate("AsfAmcReader", "unexpected '%1' after frame number %2")
                                             .arg(asfTokenText(t[1].text), asfTokenText(first)));
            return fail(t[0].column, QCoreApplication::translate("AsfAmcReader", "unknown bone '%1'; the skeleton does not define it")
                                         .arg(asfTokenText(first)));
        }
        const size_t b = static_cast<size_t>(found->second);
        const AsfBone &bone = mAsf.bones[b];
        if (mSeenInFrame[b] == mFrameIndex)
            return fail(t[0].column, QCoreApplication::translate("AsfAmcReader", "bone '%1' appears twice in frame %2")
                                         .arg(asfTokenText(first)).arg(mFrameNumber));
        mSeenInFrame[b] = mFrameIndex;
        const int dofCount = static_cast<int>(bone.dofs.size());
        const int valueCount = static_cast<int>(t.size()) - 1;
        if (valueCount != dofCount)
            return fail(valueCount > dofCount ? t[bone.dofs.size() + 1].column : mScanner.endColumn(),
                        QCoreApplication::translate("AsfAmcReader", "bone '%1' has %n degree(s) of freedom but the line has %2 value(s)",
                                                    nullptr, dofCount)
                            .arg(asfTokenText(first)).arg(valueCount));
        double *v = mValues.data() + bone.firstValue;
        for (size_t k = 0; k < bone.dofs.size(); ++k) {
            const AsfToken &tok = t[k + 1];
            if (!asfParseDouble(tok.text, v[k]))
                return fail(tok.column, QCoreApplication::translate("AsfAmcReader", "expected a number, found '%1'")
                                            .arg(asfTokenText(tok.text)));
            if (asfIsRotation(bone.dofs[k]) && mDegrees)
                v[k] *= kDegToRad;
        }
        return true;
    }

    /** Checks that the frame being filled has every bone, then converts it. */
    bool completeFrame(bool atEnd)
    {
        for (size_t b = 0; b < mAsf.bones.size(); ++b) {
            const AsfBone &bone = mAsf.bones[b];
            if (bone.connected && !bone.dofs.empty() && mSeenInFrame[b] != mFrameIndex) {
                const QString name = QString::fromStdString(bone.name);
                return fail(atEnd ? mScanner.endColumn() : 1,
                            atEnd ? QCoreApplication::translate("AsfAmcReader", "unexpected end of file: frame %1 (line %2) has no values for bone '%3'")
                                        .arg(mFrameNumber).arg(mFrameLine).arg(name)
                                  : QCoreApplication::translate("AsfAmcReader", "frame %1 (line %2) has no values for bone '%3'")
                                        .arg(mFrameNumber).arg(mFrameLine).arg(name));
            }
        }
        if (mFrameIndex >= mLimits.maxFrames
            || qint64(mFrameIndex + 1) * mChannelCount > mLimits.maxValues) {
            // Computed outside the translate() call: lupdate 6.4 cannot parse template
            // arguments inside its arguments.
            const int frameLimit = int(qMin(mLimits.maxFrames, qint64(2147483647)));
            return fail(1, QCoreApplication::translate("AsfAmcReader", "more than %n frames", nullptr, frameLimit));
        }
        const size_t at = mOut.rows.size();
        mOut.rows.resize(at + static_cast<size_t>(mChannelCount));
        mConverter.convert(mValues.data(), mOut.rows.data() + at);
        mOut.frameCount = mFrameIndex + 1;
        return true;
    }

    AsfLineScanner mScanner;
    const QString &mDisplayName;
    const AsfSkeleton &mAsf;
    AsfAmcConverter &mConverter;
    AmcMotion &mOut;
    QStringList &mWarnings;
    LoadError &mError;
    const ReadLimits &mLimits;
    const int mChannelCount;
    std::unordered_map<std::string_view, int> mBoneIndex;
    std::vector<double> mValues;
    std::vector<int> mSeenInFrame;
    bool mDegrees;
    bool mInFrames = false;
    bool mJumpWarned = false;
    int mFrameNumber = 0;   // as written in the file
    int mFrameIndex = -1;   // 0-based row being filled
    int mFrameLine = 0;
};

} // namespace

bool AmcParser::parse(const QByteArray &data, const QString &displayName, const AsfSkeleton &asf,
                      AsfAmcConverter &converter, AmcMotion &out, QStringList &warnings,
                      LoadError &error, const ProgressCallback &progress, const ReadLimits &limits)
{
    error = LoadError();
    out = AmcMotion();
    return AmcParse(data, displayName, asf, converter, out, warnings, error, limits).run(progress);
}

} // namespace mocapcut
