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

} // namespace

bool AmcParser::parse(const QByteArray &data, const QString &displayName, const AsfSkeleton &asf,
                      AsfAmcConverter &converter, AmcMotion &out, QStringList &warnings,
                      LoadError &error, const ProgressCallback &progress, const ReadLimits &limits)
{
    error = LoadError();
    out = AmcMotion();
    AsfLineScanner scanner(data.constData(), data.constData() + data.size(), limits.maxLineBytes);
    auto fail = [&](int column, const QString &message) {
        error.file = displayName;
        error.line = std::max(1, scanner.line()); // an empty file fails on its (empty) line 1
        error.column = column;
        error.message = message;
        return false;
    };

    std::unordered_map<std::string_view, int> boneIndex;
    for (size_t i = 0; i < asf.bones.size(); ++i)
        boneIndex.emplace(asf.bones[i].name, static_cast<int>(i));

    const int channelCount = converter.skeleton().channelCount();
    std::vector<double> values(static_cast<size_t>(asf.valueCount), 0.0);
    std::vector<int> seenInFrame(asf.bones.size(), -1);
    bool degrees = asf.anglesInDegrees;
    bool inFrames = false;
    bool jumpWarned = false;
    int frameNumber = 0;     // as written in the file
    int frameIndex = -1;     // 0-based row being filled
    int frameLine = 0;

    // Checks that the frame being filled has every bone, then converts it.
    auto completeFrame = [&](bool atEnd) {
        for (size_t b = 0; b < asf.bones.size(); ++b) {
            const AsfBone &bone = asf.bones[b];
            if (bone.connected && !bone.dofs.empty() && seenInFrame[b] != frameIndex) {
                const QString name = QString::fromStdString(bone.name);
                return fail(atEnd ? scanner.endColumn() : 1,
                            atEnd ? QCoreApplication::translate("AsfAmcReader", "unexpected end of file: frame %1 (line %2) has no values for bone '%3'")
                                        .arg(frameNumber).arg(frameLine).arg(name)
                                  : QCoreApplication::translate("AsfAmcReader", "frame %1 (line %2) has no values for bone '%3'")
                                        .arg(frameNumber).arg(frameLine).arg(name));
            }
        }
        if (frameIndex >= limits.maxFrames
            || qint64(frameIndex + 1) * channelCount > limits.maxValues) {
            // Computed outside the translate() call: lupdate 6.4 cannot parse template
            // arguments inside its arguments.
            const int frameLimit = int(qMin(limits.maxFrames, qint64(2147483647)));
            return fail(1, QCoreApplication::translate("AsfAmcReader", "more than %n frames", nullptr, frameLimit));
        }
        const size_t at = out.rows.size();
        out.rows.resize(at + static_cast<size_t>(channelCount));
        converter.convert(values.data(), out.rows.data() + at);
        out.frameCount = frameIndex + 1;
        return true;
    };

    while (scanner.next()) {
        if (progress && scanner.line() % kProgressEveryLines == 0 && !progress(scanner.offset(), scanner.size())) {
            error = LoadError();
            error.file = displayName;
            error.cancelled = true;
            error.message = QCoreApplication::translate("AsfAmcReader", "loading was cancelled");
            return false;
        }
        const auto &t = scanner.tokens();
        if (t.empty())
            continue;
        const std::string_view first = t[0].text;
        if (first.front() == ':') {
            if (inFrames)
                return fail(t[0].column, QCoreApplication::translate("AsfAmcReader", "unexpected header '%1' between frames")
                                             .arg(asfTokenText(first)));
            const std::string_view key = first.substr(1);
            if (asfEqualsNoCase(key, "degrees"))
                degrees = true;
            else if (asfEqualsNoCase(key, "radians"))
                degrees = false;
            else if (asfEqualsNoCase(key, "samples-per-second") || asfEqualsNoCase(key, "frames-per-second")) {
                double fps = 0;
                if (t.size() != 2 || !asfParseDouble(t[1].text, fps) || fps <= 0 || fps > 100000)
                    return fail(t.size() > 1 ? t[1].column : scanner.endColumn(),
                                QCoreApplication::translate("AsfAmcReader", "'%1' needs a positive frame rate")
                                    .arg(asfTokenText(first)));
                out.frameTime = 1.0 / fps;
            } else if (!asfEqualsNoCase(key, "fully-specified")) {
                warnings << QCoreApplication::translate("AsfAmcReader", "%1, line %2: unknown header '%3' ignored")
                                .arg(displayName).arg(scanner.line()).arg(asfTokenText(first));
            }
            continue;
        }

        int number = 0;
        if (t.size() == 1 && asfParseInt(first, number)) {
            if (inFrames && !completeFrame(false))
                return false;
            if (inFrames && number != frameNumber + 1 && !jumpWarned) {
                warnings << QCoreApplication::translate("AsfAmcReader", "%1, line %2: frame numbers jump from %3 to %4; frames are used in file order")
                                .arg(displayName).arg(scanner.line()).arg(frameNumber).arg(number);
                jumpWarned = true;
            }
            inFrames = true;
            frameNumber = number;
            frameLine = scanner.line();
            ++frameIndex;
            continue;
        }
        if (!inFrames)
            return fail(t[0].column, QCoreApplication::translate("AsfAmcReader", "expected a frame number, found '%1'")
                                         .arg(asfTokenText(first)));

        const auto found = boneIndex.find(first);
        if (found == boneIndex.end()) {
            int dummy = 0;
            if (asfParseInt(first, dummy))
                return fail(t[1].column, QCoreApplication::translate("AsfAmcReader", "unexpected '%1' after frame number %2")
                                             .arg(asfTokenText(t[1].text), asfTokenText(first)));
            return fail(t[0].column, QCoreApplication::translate("AsfAmcReader", "unknown bone '%1'; the skeleton does not define it")
                                         .arg(asfTokenText(first)));
        }
        const int b = found->second;
        const AsfBone &bone = asf.bones[static_cast<size_t>(b)];
        if (seenInFrame[static_cast<size_t>(b)] == frameIndex)
            return fail(t[0].column, QCoreApplication::translate("AsfAmcReader", "bone '%1' appears twice in frame %2")
                                         .arg(asfTokenText(first)).arg(frameNumber));
        seenInFrame[static_cast<size_t>(b)] = frameIndex;
        const int dofCount = static_cast<int>(bone.dofs.size());
        const int valueCount = static_cast<int>(t.size()) - 1;
        if (valueCount != dofCount)
            return fail(valueCount > dofCount ? t[static_cast<size_t>(dofCount) + 1].column : scanner.endColumn(),
                        QCoreApplication::translate("AsfAmcReader", "bone '%1' has %n degree(s) of freedom but the line has %2 value(s)",
                                                    nullptr, dofCount)
                            .arg(asfTokenText(first)).arg(valueCount));
        double *v = values.data() + bone.firstValue;
        for (int k = 0; k < dofCount; ++k) {
            const AsfToken &tok = t[static_cast<size_t>(k) + 1];
            if (!asfParseDouble(tok.text, v[k]))
                return fail(tok.column, QCoreApplication::translate("AsfAmcReader", "expected a number, found '%1'")
                                            .arg(asfTokenText(tok.text)));
            if (asfIsRotation(bone.dofs[static_cast<size_t>(k)]) && degrees)
                v[k] *= kDegToRad;
        }
    }
    if (scanner.problem() != AsfLineScanner::Problem::None)
        return fail(scanner.problem() == AsfLineScanner::Problem::NulByte ? scanner.problemColumn() : 0,
                    asfProblemMessage(scanner, false));
    if (!inFrames) {
        return fail(scanner.endColumn(), QCoreApplication::translate("AsfAmcReader", "the file has no frames"));
    }
    if (!completeFrame(true))
        return false;
    if (progress)
        progress(scanner.size(), scanner.size());
    return true;
}

} // namespace mocapcut
