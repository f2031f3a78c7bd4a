// SPDX-License-Identifier: GPL-3.0-or-later
#include "featureextractor.h"

#include "forwardkinematics.h"

#include <QCoreApplication>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace mocapcut {

namespace {

// Below this many frames a second thread costs more than it saves.
constexpr int kParallelThreshold = 20000;
constexpr int kProgressStep = 4096;
// Frames per parallel work item: small enough that a core slowed down by other
// processes does not hold the others up (a fixed half each did), large enough that
// the pool's per-item cost is noise against the item's FK (docs/PERFORMANCE.md,
// "Measurements behind the code").
constexpr int kChunkFrames = 2048;

/** Features for frames [first, last); returns false when cancelled. */
bool computeRange(const ForwardKinematics &fk, const Motion &motion, const BoneMap &map, int first,
                  int last, FeatureSignal &out, std::atomic<bool> &cancel,
                  const ProgressCallback &progress, qint64 progressTotal)
{
    // One scratch per thread, reused by every chunk it runs: no allocation per chunk.
    thread_local std::vector<Eigen::Vector3f> scratch;
    const size_t joints = fk.skeleton().joints().size();
    if (scratch.size() < joints)
        scratch.resize(joints, Eigen::Vector3f::Zero());
    Eigen::Vector3f *positions = scratch.data();
    const BoneRef central = map.bone(FeatureBone::Central);
    float *angles = out.angles.data() + static_cast<size_t>(first) * kLimbBoneCount; // frame f's row
    float *q = out.q.data() + first;                                                  // frame f's Q
    for (int f = first; f < last; ++f, angles += kLimbBoneCount, ++q) {
        if (((f - first) % kProgressStep) == 0) {
            if (cancel.load(std::memory_order_relaxed))
                return false;
            if (progress && !progress(f - first, progressTotal)) {
                cancel = true;
                return false;
            }
        }
        fk.pose(motion.row(f), positions);
        // Double for the dot products: acos is steep near 0 and pi.
        const Eigen::Vector3d c = (positions[central.to] - positions[central.from]).cast<double>();
        const double cn = c.norm();
        double sum = 0.0;
        for (size_t k = 0; k < kLimbBoneCount; ++k) {
            const BoneRef b = map.bones[k];
            const Eigen::Vector3d v = (positions[b.to] - positions[b.from]).cast<double>();
            const double denom = v.norm() * cn;
            double theta = 0.0;
            if (denom > 0.0)
                theta = std::acos(std::clamp(v.dot(c) / denom, -1.0, 1.0));
            angles[k] = static_cast<float>(theta);
            sum += theta * theta;
        }
        *q = static_cast<float>(std::sqrt(sum));
    }
    return true;
}

} // namespace

bool computeFeatures(const Take &take, const BoneMap &map, FeatureSignal &out, QString *error,
                     const ProgressCallback &progress)
{
    const Skeleton &skeleton = take.skeleton;
    const Motion &motion = take.motion;
    bool inRange = true;
    for (const BoneRef &b : map.bones)
        inRange = inRange && b.from < skeleton.jointCount() && b.to < skeleton.jointCount();
    if (!map.isComplete() || !inRange) {
        if (error)
            *error = QCoreApplication::translate("Features", "The bone map is incomplete; the features need all nine bones.");
        return false;
    }
    if (motion.channelCount() != skeleton.channelCount()) {
        if (error)
            *error = QCoreApplication::translate("Features", "The motion has %1 channels per frame but the skeleton needs %2.")
                         .arg(motion.channelCount())
                         .arg(skeleton.channelCount());
        return false;
    }
    std::vector<int> needed;
    for (const BoneRef &b : map.bones) {
        needed.push_back(b.from);
        needed.push_back(b.to);
    }
    const ForwardKinematics fk(skeleton, needed);
    const int n = motion.frameCount();
    out.frameCount = n;
    out.frameTime = motion.frameTime();
    out.boneMap = map;
    const size_t frames = static_cast<size_t>(n);
    out.angles.assign(frames * kLimbBoneCount, 0.0f);
    out.q.assign(frames, 0.0f);

    std::atomic<bool> cancel{false};
    bool ok = true;
    if (n >= kParallelThreshold) {
        // Frames are independent: every thread takes the next chunk until none is left.
        // The calling thread works too (it may itself be the pool's last free thread,
        // e.g. under BackgroundTask) and is the only one reporting progress; helpers
        // that start late find no work left. Balances itself when a core is busy with
        // other processes, which a fixed half per thread did not.
        const int chunkCount = (n + kChunkFrames - 1) / kChunkFrames;
        std::atomic<int> next{0};
        std::atomic<qint64> done{0};
        auto work = [&](bool reports) {
            for (;;) {
                if (cancel.load(std::memory_order_relaxed))
                    return;
                const int chunk = next.fetch_add(1, std::memory_order_relaxed);
                if (chunk >= chunkCount)
                    return;
                const int first = chunk * kChunkFrames;
                const int last = std::min(n, first + kChunkFrames);
                if (!computeRange(fk, motion, map, first, last, out, cancel, {}, 0))
                    return;
                const qint64 total = done.fetch_add(last - first, std::memory_order_relaxed) + (last - first);
                if (reports && progress && !progress(total, n))
                    cancel = true;
            }
        };
        const int helpers = std::clamp(QThread::idealThreadCount() - 1, 0, chunkCount - 1);
        std::vector<QFuture<void>> running;
        running.reserve(static_cast<size_t>(helpers));
        for (int i = 0; i < helpers; ++i)
            running.push_back(QtConcurrent::run([&work] { work(false); }));
        work(true);
        for (QFuture<void> &f : running)
            f.waitForFinished(); // runs a helper here if the pool never started it
        ok = !cancel.load();
    } else {
        ok = computeRange(fk, motion, map, 0, n, out, cancel, progress, n);
    }
    if (!ok) {
        if (error)
            error->clear();
        return false;
    }
    if (progress)
        progress(n, n);
    return true;
}

int leadingReferenceFrames(const FeatureSignal &features)
{
    const int n = features.frameCount;
    if (n < 3 || features.angles.size() < static_cast<size_t>(n) * kLimbBoneCount)
        return 0;
    auto step = [&](int i) {
        double s = 0.0;
        for (int k = 0; k < kLimbBoneCount; ++k) {
            const double d = double(features.angle(i + 1, k)) - double(features.angle(i, k));
            s += d * d;
        }
        return std::sqrt(s);
    };
    const double jump = step(0);
    if (jump < 0.35)
        return 0;
    const int window = std::max(2, static_cast<int>(std::lround(0.5 / std::max(features.frameTime, 1e-6))));
    double largestAfter = 0.0;
    for (int i = 1; i < std::min(n - 1, 1 + window); ++i)
        largestAfter = std::max(largestAfter, step(i));
    return jump >= 4.0 * largestAfter ? 1 : 0;
}

} // namespace mocapcut
