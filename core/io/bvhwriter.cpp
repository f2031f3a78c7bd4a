// SPDX-License-Identifier: GPL-3.0-or-later
#include "bvhwriter.h"

#include <QCoreApplication>
#include <QSaveFile>

#include <charconv>
#include <cstddef>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace mocapcut {
namespace {

const char *channelName(Channel c)
{
    static const char *names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    return names[static_cast<int>(c)];
}

template <typename T>
void appendNumber(std::string &out, T value)
{
    char buffer[32];
    const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value); // shortest round-trip
    out.append(buffer, r.ptr);
}

void indent(std::string &out, size_t depth)
{
    out.append(depth, '\t');
}

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

/** Checks what BvhReader would reject or misread, before anything is written. */
bool validate(const Skeleton &skeleton, const Motion &motion, int first, int last, QString *error)
{
    if (skeleton.jointCount() == 0)
        return fail(error, QCoreApplication::translate("BvhWriter", "cannot write a BVH file without joints"));
    if (motion.channelCount() != skeleton.channelCount())
        return fail(error, QCoreApplication::translate("BvhWriter", "the motion has %1 channels but the skeleton %2")
                               .arg(motion.channelCount())
                               .arg(skeleton.channelCount()));
    const bool emptyRange = last == first - 1 && first >= 0 && first <= motion.frameCount();
    if (!emptyRange && (first < 0 || last < first || last >= motion.frameCount()))
        return fail(error, QCoreApplication::translate("BvhWriter", "frames %1 to %2 are outside the take's %3 frames")
                               .arg(first)
                               .arg(last)
                               .arg(motion.frameCount()));
    if (!(motion.frameTime() > 0) || !std::isfinite(motion.frameTime()))
        return fail(error, QCoreApplication::translate("BvhWriter", "the frame time %1 is not a positive number").arg(motion.frameTime()));
    for (int i = 0; i < skeleton.jointCount(); ++i) {
        const Joint &j = skeleton.joint(i);
        if (j.parent >= i || (j.parent < 0 && j.isEndSite))
            return fail(error, QCoreApplication::translate("BvhWriter", "joint '%1' comes before its parent").arg(j.name));
        if (j.parent >= 0 && skeleton.joint(j.parent).isEndSite)
            return fail(error, QCoreApplication::translate("BvhWriter", "End Site '%1' cannot have child joints").arg(skeleton.joint(j.parent).name));
        if (j.isEndSite && !j.channels.empty())
            return fail(error, QCoreApplication::translate("BvhWriter", "End Site '%1' cannot have channels").arg(j.name));
        const bool nameWritten = !j.isEndSite || j.endSiteNamed;
        if (nameWritten
            && (j.name.trimmed().isEmpty() || j.name.contains(QLatin1Char('\n')) || j.name.contains(QLatin1Char('\r'))
                || j.name.contains(QLatin1Char('{')) || j.name.contains(QLatin1Char('}'))))
            return fail(error, QCoreApplication::translate("BvhWriter", "the joint name '%1' cannot be written to BVH").arg(j.name));
        if (!j.offset.allFinite())
            return fail(error, QCoreApplication::translate("BvhWriter", "the offset of joint '%1' is not finite").arg(j.name));
    }
    return true;
}

/** HIERARCHY text and, in the order it lists the joints, the Motion columns of each channel. */
std::string hierarchy(const Skeleton &skeleton, std::vector<int> &columns)
{
    const std::vector<Joint> &joints = skeleton.joints();
    std::vector<std::vector<size_t>> children(joints.size());
    std::vector<size_t> roots;
    for (size_t i = 0; i < joints.size(); ++i) {
        const int p = joints[i].parent;
        (p < 0 ? roots : children[static_cast<size_t>(p)]).push_back(i);
    }
    std::string out = "HIERARCHY\n";
    auto open = [&](size_t index, size_t depth) {
        const Joint &j = joints[index];
        indent(out, depth);
        if (j.isEndSite) {
            out += "End Site";
            if (j.endSiteNamed) {
                out += ' ';
                out += j.name.toStdString();
            }
        } else {
            out += j.parent < 0 ? "ROOT " : "JOINT ";
            out += j.name.toStdString();
        }
        out += '\n';
        indent(out, depth);
        out += "{\n";
        indent(out, depth + 1);
        out += "OFFSET";
        for (int a = 0; a < 3; ++a) {
            out += ' ';
            appendNumber(out, j.offset[a]);
        }
        out += '\n';
        if (!j.isEndSite) {
            indent(out, depth + 1);
            out += "CHANNELS ";
            appendNumber(out, static_cast<int>(j.channels.size()));
            for (size_t c = 0; c < j.channels.size(); ++c) {
                out += ' ';
                out += channelName(j.channels[c]);
                columns.push_back(j.firstChannel + static_cast<int>(c));
            }
            out += '\n';
        }
    };
    // Iterative depth-first walk: skeletons from code may be deeper than the C++ stack likes.
    std::vector<std::pair<size_t, size_t>> stack; // (joint, its next child)
    for (size_t root : roots) {
        open(root, 0);
        stack.push_back({root, 0});
        while (!stack.empty()) {
            const size_t joint = stack.back().first;
            const size_t next = stack.back().second;
            const std::vector<size_t> &kids = children[joint];
            if (next < kids.size()) {
                stack.back().second = next + 1;
                open(kids[next], stack.size());
                stack.push_back({kids[next], 0});
            } else {
                stack.pop_back();
                indent(out, stack.size());
                out += "}\n";
            }
        }
    }
    return out;
}

bool writeAll(QIODevice &device, const char *begin, const char *end, QString *error)
{
    if (device.write(begin, end - begin) != end - begin)
        return fail(error, QCoreApplication::translate("BvhWriter", "cannot write: %1").arg(device.errorString()));
    return true;
}

} // namespace

bool BvhWriter::write(QIODevice &device, const Skeleton &skeleton, const Motion &motion, int firstFrame,
                      int lastFrame, QString *error)
{
    if (!validate(skeleton, motion, firstFrame, lastFrame, error))
        return false;
    std::vector<int> columns;
    columns.reserve(static_cast<size_t>(skeleton.channelCount()));
    std::string out = hierarchy(skeleton, columns);
    bool identity = true;
    for (size_t i = 0; i < columns.size(); ++i)
        identity = identity && columns[i] == static_cast<int>(i);

    const int frames = lastFrame - firstFrame + 1;
    out += "MOTION\nFrames: ";
    appendNumber(out, frames);
    out += "\nFrame Time: ";
    appendNumber(out, motion.frameTime());
    out += '\n';

    if (!writeAll(device, out.data(), out.data() + out.size(), error))
        return false;

    // Rows go through one reused buffer, flushed about every 1 MB; no allocation per row.
    constexpr std::ptrdiff_t flushAt = std::ptrdiff_t(1) << 20;
    constexpr size_t maxChars = 16; // the longest shortest float ("-1.1754944e-38") + a separator
    const size_t channels = static_cast<size_t>(motion.channelCount());
    std::vector<char> buffer(flushAt + channels * maxChars + 2);
    char *const start = buffer.data();
    char *p = start;
    for (int f = firstFrame; f <= lastFrame; ++f) {
        const float *row = motion.row(f);
        for (size_t c = 0; c < channels; ++c) {
            if (c > 0)
                *p++ = ' ';
            p = std::to_chars(p, p + maxChars, identity ? row[c] : row[columns[c]]).ptr;
        }
        *p++ = '\n';
        if (p - start >= flushAt) {
            if (!writeAll(device, start, p, error))
                return false;
            p = start;
        }
    }
    return writeAll(device, start, p, error);
}

bool BvhWriter::writeFile(const QString &path, const Skeleton &skeleton, const Motion &motion, int firstFrame,
                          int lastFrame, QString *error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(error, QCoreApplication::translate("BvhWriter", "cannot write %1: %2").arg(path, file.errorString()));
    QString writeError;
    if (!write(file, skeleton, motion, firstFrame, lastFrame, &writeError)) {
        file.cancelWriting();
        return fail(error, QCoreApplication::translate("BvhWriter", "cannot write %1: %2").arg(path, writeError));
    }
    if (!file.commit())
        return fail(error, QCoreApplication::translate("BvhWriter", "cannot save %1: %2").arg(path, file.errorString()));
    return true;
}

} // namespace mocapcut
