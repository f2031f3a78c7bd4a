#include "featureextractor.h"

#include "forwardkinematics.h"

#include <QCoreApplication>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace mocapcut {

namespace {

// Below this many frames a second thread costs more than it saves.
constexpr int kParallelThreshold = 20000;
constexpr int kProgressStep = 4096;

/** Features for frames [first, last); returns false when cancelled. */
bool computeRange(const ForwardKinematics &fk, const Motion &motion, const BoneMap &map, int first,
                  int last, FeatureSignal &out, std::atomic<bool> &cancel,
                  const ProgressCallback &progress, qint64 progressTotal)
{
    std::vector<Eigen::Vector3f> positions(static_cast<size_t>(fk.skeleton().jointCount()),
                                           Eigen::Vector3f::Zero());
    const BoneRef central = map.bone(FeatureBone::Central);
    for (int f = first; f < last; ++f) {
        if (((f - first) % kProgressStep) == 0) {
            if (cancel.load(std::memory_order_relaxed))
                return false;
            if (progress && !progress(f - first, progressTotal)) {
                cancel = true;
                return false;
            }
        }
        fk.pose(motion.row(f), positions.data());
        // Double for the dot products: acos is steep near 0 and pi.
        const Eigen::Vector3d c = (positions[static_cast<size_t>(central.to)]
                                   - positions[static_cast<size_t>(central.from)]).cast<double>();
        const double cn = c.norm();
        float *angles = out.angles.data() + static_cast<size_t>(f) * kLimbBoneCount;
        double sum = 0.0;
        for (int k = 0; k < kLimbBoneCount; ++k) {
            const BoneRef b = map.bones[static_cast<size_t>(k)];
            const Eigen::Vector3d v = (positions[static_cast<size_t>(b.to)]
                                       - positions[static_cast<size_t>(b.from)]).cast<double>();
            const double denom = v.norm() * cn;
            double theta = 0.0;
            if (denom > 0.0)
                theta = std::acos(std::clamp(v.dot(c) / denom, -1.0, 1.0));
            angles[k] = static_cast<float>(theta);
            sum += theta * theta;
        }
        out.q[static_cast<size_t>(f)] = static_cast<float>(std::sqrt(sum));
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
    out.angles.assign(static_cast<size_t>(n) * kLimbBoneCount, 0.0f);
    out.q.assign(static_cast<size_t>(n), 0.0f);

    std::atomic<bool> cancel{false};
    bool ok = true;
    if (n >= kParallelThreshold) {
        // Two halves: the second on the pool, the first here (it reports progress).
        const int mid = n / 2;
        QFuture<bool> second = QtConcurrent::run([&] {
            return computeRange(fk, motion, map, mid, n, out, cancel, {}, 0);
        });
        const bool firstOk = computeRange(fk, motion, map, 0, mid, out, cancel, progress, mid);
        if (!firstOk)
            cancel = true;
        second.waitForFinished();
        ok = firstOk && second.result();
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
