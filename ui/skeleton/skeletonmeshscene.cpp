// SPDX-License-Identifier: GPL-3.0-or-later
#include "skeletonmeshscene.h"

#include "featurepalette.h"

#include "analysis/forwardkinematics.h"
#include "model/motion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {

// Proportions relative to the character size, chosen to read well at the
// default framing: bones about 3 cm thick on a 1.7 m person.
constexpr float kBoneRadius = 0.02f;
constexpr float kHeadRadius = 0.052f;
constexpr int kMaxSamples = 240;

float srgbToLinear(float c)
{
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

void linearColor(const QColor &c, float out[3])
{
    out[0] = srgbToLinear(static_cast<float>(c.redF()));
    out[1] = srgbToLinear(static_cast<float>(c.greenF()));
    out[2] = srgbToLinear(static_cast<float>(c.blueF()));
}

bool isHeadJoint(const Joint &j)
{
    return j.name.contains(QLatin1String("head"), Qt::CaseInsensitive)
        && !j.name.contains(QLatin1String("top"), Qt::CaseInsensitive);
}

} // namespace

SkeletonMeshScene::SkeletonMeshScene() = default;
SkeletonMeshScene::~SkeletonMeshScene() = default;

Eigen::Vector3f SkeletonMeshScene::toView(const Eigen::Vector3f &p, UpAxis up)
{
    // Z-up files: rotate -90 degrees about X so +Z becomes +Y (and +Y becomes -Z),
    // a proper rotation, so handedness and left/right stay as in the file.
    return up == UpAxis::Z ? Eigen::Vector3f(p.x(), p.z(), -p.y()) : p;
}

std::vector<int> SkeletonMeshScene::featureOfJoint(const Skeleton &skeleton, const BoneMap &map)
{
    std::vector<int> feature(skeleton.joints().size(), -1);
    // Central first so a limb never loses its colour to an overlapping chain.
    const size_t order[kFeatureBoneCount] = {8, 0, 1, 2, 3, 4, 5, 6, 7};
    for (size_t f : order) {
        const BoneRef &ref = map.bones[f];
        if (!ref.isValid() || ref.to >= skeleton.jointCount() || ref.from >= skeleton.jointCount())
            continue;
        // A feature bone may span several skeleton bones (Hips -> Spine -> Chest):
        // colour the whole chain, but only if `from` really is an ancestor.
        std::vector<int> chain;
        int j = ref.to;
        while (j >= 0 && j != ref.from) {
            chain.push_back(j);
            j = skeleton.joint(j).parent;
        }
        if (j != ref.from)
            continue;
        for (int c : chain)
            feature[static_cast<size_t>(c)] = static_cast<int>(f);
    }
    return feature;
}

void SkeletonMeshScene::clear()
{
    mFk.reset();
    mMotion = nullptr;
    mFrameCount = 0;
    mPositions.clear();
    mBones.clear();
    mJoints.clear();
}

void SkeletonMeshScene::setTake(const Skeleton &skeleton, const Motion *motion, UpAxis up, const BoneMap &map)
{
    clear();
    if (!motion || motion->frameCount() <= 0 || skeleton.jointCount() == 0
        || motion->channelCount() < skeleton.channelCount())
        return;
    mMotion = motion;
    mFrameCount = motion->frameCount();
    mUp = up;
    mFk = std::make_unique<ForwardKinematics>(skeleton);
    mPositions.assign(skeleton.joints().size(), Eigen::Vector3f::Zero());
    measure(skeleton, map);
    buildBones(skeleton, map);
}

void SkeletonMeshScene::computePose(int frame)
{
    frame = std::clamp(frame, 0, mFrameCount - 1);
    mFk->pose(mMotion->row(frame), mPositions.data());
    for (Eigen::Vector3f &p : mPositions)
        p = toView(p, mUp);
}

void SkeletonMeshScene::measure(const Skeleton &skeleton, const BoneMap &map)
{
    const int samples = std::min(mFrameCount, kMaxSamples);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f hi = -lo;
    std::vector<float> frameMinY;
    std::vector<float> frameSize;
    const size_t sampleCount = static_cast<size_t>(samples);
    frameMinY.reserve(sampleCount);
    frameSize.reserve(sampleCount);
    for (int s = 0; s < samples; ++s) {
        const int frame = samples > 1 ? static_cast<int>((static_cast<long long>(s) * (mFrameCount - 1)) / (samples - 1)) : 0;
        computePose(frame);
        Eigen::Vector3f flo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
        Eigen::Vector3f fhi = -flo;
        for (const Eigen::Vector3f &p : mPositions) {
            if (!p.allFinite())
                continue;
            flo = flo.cwiseMin(p);
            fhi = fhi.cwiseMax(p);
        }
        if (flo.x() > fhi.x())
            continue;
        lo = lo.cwiseMin(flo);
        hi = hi.cwiseMax(fhi);
        frameMinY.push_back(flo.y());
        frameSize.push_back((fhi - flo).maxCoeff());
    }
    if (frameSize.empty()) {
        lo = Eigen::Vector3f(-1, 0, -1);
        hi = Eigen::Vector3f(1, 2, 1);
        frameMinY.push_back(0.0f);
        frameSize.push_back(2.0f);
    }
    // Median pose extent: the character's own size, independent of how far it walks.
    std::nth_element(frameSize.begin(), frameSize.begin() + static_cast<long>(frameSize.size() / 2), frameSize.end());
    mSize = std::max(frameSize[frameSize.size() / 2], 1.0e-3f);
    mRadius = kBoneRadius * mSize;
    // Floor: a low percentile of the per-frame lowest joint, so a jump or one
    // noisy frame does not move it, minus the capsule radius at the toes.
    const size_t k = frameMinY.size() / 20;
    std::nth_element(frameMinY.begin(), frameMinY.begin() + static_cast<long>(k), frameMinY.end());
    mFloor = frameMinY[k] - mRadius * 0.6f;
    const float pad = kHeadRadius * mSize;
    mBoundsMin = lo - Eigen::Vector3f::Constant(pad);
    mBoundsMax = hi + Eigen::Vector3f::Constant(pad);
    mBoundsMin.y() = std::min(mBoundsMin.y(), mFloor);

    // Facing from the first frame: the character's left-right axis (hips, else
    // shoulders) crossed with up gives forward; BVH left is the subject's left.
    computePose(0);
    mFacing = Eigen::Vector3f(0, 0, 1);
    const std::pair<FeatureBone, FeatureBone> pairs[] = {
        {FeatureBone::LeftThigh, FeatureBone::RightThigh},
        {FeatureBone::LeftUpperArm, FeatureBone::RightUpperArm},
    };
    for (const auto &pr : pairs) {
        const BoneRef &l = map.bone(pr.first);
        const BoneRef &r = map.bone(pr.second);
        if (!l.isValid() || !r.isValid() || l.from >= skeleton.jointCount() || r.from >= skeleton.jointCount())
            continue;
        Eigen::Vector3f across = mPositions[static_cast<size_t>(l.from)] - mPositions[static_cast<size_t>(r.from)];
        across.y() = 0.0f;
        if (across.norm() < 1.0e-3f * mSize)
            continue;
        Eigen::Vector3f fwd = across.cross(Eigen::Vector3f(0, 1, 0));
        fwd.y() = 0.0f;
        if (fwd.norm() > 0.0f) {
            mFacing = fwd.normalized();
            break;
        }
    }
}

void SkeletonMeshScene::colourBones(const Skeleton &skeleton, const BoneMap &map, BoneRef highlight)
{
    const std::vector<int> feature = featureOfJoint(skeleton, map);
    float neutral[3];
    linearColor(neutralBoneColor(), neutral);
    float bright[3];
    linearColor(QColor(255, 236, 120), bright);
    // The chain of the highlighted bone: every joint from `to` up to (not including) `from`.
    std::vector<bool> onChain(skeleton.joints().size(), false);
    if (highlight.isValid() && highlight.to < skeleton.jointCount()) {
        for (int j = highlight.to; j >= 0 && j != highlight.from; j = skeleton.joint(j).parent)
            onChain[static_cast<size_t>(j)] = true;
    }
    for (Bone &b : mBones) {
        if (b.child >= skeleton.joints().size())
            continue;
        const int f = feature[b.child];
        if (onChain[b.child])
            std::copy(bright, bright + 3, b.color);
        else if (f >= 0)
            linearColor(featureBoneColor(static_cast<FeatureBone>(f)), b.color);
        else
            std::copy(neutral, neutral + 3, b.color);
    }
}

void SkeletonMeshScene::buildBones(const Skeleton &skeleton, const BoneMap &map)
{
    const std::vector<int> feature = featureOfJoint(skeleton, map);
    float neutral[3];
    linearColor(neutralBoneColor(), neutral);
    float jointColor[3];
    linearColor(neutralBoneColor().lighter(108), jointColor);
    const float minLength = 1.0e-4f * mSize;

    const std::vector<Joint> &joints = skeleton.joints();
    std::vector<bool> hasBone(joints.size(), false);
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint &joint = joints[j];
        if (joint.parent < 0 || joint.offset.norm() < minLength)
            continue;
        Bone b;
        b.parent = static_cast<size_t>(joint.parent);
        b.child = j;
        const Joint &parent = joints[b.parent];
        const int f = feature[j];
        const bool central = f == static_cast<int>(FeatureBone::Central);
        // Taper from parent to child so the direction of every bone reads at a glance.
        b.radiusA = mRadius * (central ? 1.35f : 1.0f);
        b.radiusB = mRadius * (central ? 1.1f : 0.72f);
        if (joint.isEndSite && isHeadJoint(parent)) {
            b.radiusA = b.radiusB = kHeadRadius * mSize * 0.75f;
        }
        if (f >= 0)
            linearColor(featureBoneColor(static_cast<FeatureBone>(f)), b.color);
        else
            std::copy(neutral, neutral + 3, b.color);
        mBones.push_back(b);
        hasBone[j] = true;
        hasBone[b.parent] = true;
    }
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint &joint = joints[j];
        if (joint.isEndSite)
            continue;
        // A joint sitting exactly on its parent (zero-length bone) would draw twice.
        if (joint.parent >= 0 && joint.offset.norm() < minLength && joint.channels.size() <= 3)
            continue;
        Sphere s;
        s.joint = j;
        s.radius = mRadius * (joint.parent < 0 ? 1.6f : 1.15f);
        std::copy(jointColor, jointColor + 3, s.color);
        mJoints.push_back(s);
    }
}

void SkeletonMeshScene::writePose(int frame, CapsuleInstance *out, const QColor *tint, float alpha)
{
    if (isEmpty())
        return;
    computePose(frame);
    mLastRoot = mPositions.front();
    float tintColor[3] = {0, 0, 0};
    if (tint)
        linearColor(*tint, tintColor);
    auto put = [&](CapsuleInstance &inst, const Eigen::Vector3f &a, float ra, const Eigen::Vector3f &b, float rb,
                   const float color[3]) {
        inst.a[0] = a.x(); inst.a[1] = a.y(); inst.a[2] = a.z(); inst.a[3] = ra;
        inst.b[0] = b.x(); inst.b[1] = b.y(); inst.b[2] = b.z(); inst.b[3] = rb;
        const float *c = tint ? tintColor : color;
        inst.color[0] = c[0]; inst.color[1] = c[1]; inst.color[2] = c[2]; inst.color[3] = alpha;
    };
    CapsuleInstance *p = out;
    for (const Bone &b : mBones)
        put(*p++, mPositions[b.parent], b.radiusA, mPositions[b.child], b.radiusB, b.color);
    for (const Sphere &s : mJoints) {
        const Eigen::Vector3f &c = mPositions[s.joint];
        put(*p++, c, s.radius, c, s.radius, s.color);
    }
}

} // namespace mocapcut
