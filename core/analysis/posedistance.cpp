// SPDX-License-Identifier: GPL-3.0-or-later
#include "posedistance.h"

#include "forwardkinematics.h"

#include <algorithm>
#include <cmath>

namespace mocapcut {

AlignmentSums &AlignmentSums::operator+=(const AlignmentSums &o)
{
    points += o.points;
    dot += o.dot;
    cross += o.cross;
    vertical += o.vertical;
    pa += o.pa;
    pb += o.pb;
    qa += o.qa;
    qb += o.qb;
    pNorm += o.pNorm;
    qNorm += o.qNorm;
    return *this;
}

AlignmentSums AlignmentSums::operator-(const AlignmentSums &o) const
{
    AlignmentSums r = *this;
    r.points -= o.points;
    r.dot -= o.dot;
    r.cross -= o.cross;
    r.vertical -= o.vertical;
    r.pa -= o.pa;
    r.pb -= o.pb;
    r.qa -= o.qa;
    r.qb -= o.qb;
    r.pNorm -= o.pNorm;
    r.qNorm -= o.qNorm;
    return r;
}

double AlignmentSums::alignedMeanSquare() const
{
    if (points <= 0)
        return 0.0;
    const double n = points;
    // Centre both clouds in the ground plane (the optimal translation), then the best
    // rotation about the vertical turns q onto p by atan2(cross', dot').
    const double dotC = dot - (pa * qa + pb * qb) / n;
    const double crossC = cross - (pb * qa - pa * qb) / n;
    const double spread = pNorm + qNorm - (pa * pa + pb * pb + qa * qa + qb * qb) / n;
    const double total = spread - 2.0 * vertical - 2.0 * std::sqrt(dotC * dotC + crossC * crossC);
    return std::max(0.0, total / n);  // rounding can leave a tiny negative for identical clouds
}

void PoseClouds::build(const Skeleton &skeleton, const Motion &motion, UpAxis up, int first, int last)
{
    first = std::max(0, first);
    last = std::min(motion.frameCount() - 1, last);
    mFirst = first;
    mFrames = std::max(0, last - first + 1);
    mPoints = skeleton.jointCount();
    const size_t frames = static_cast<size_t>(mFrames), points = static_cast<size_t>(mPoints);
    mCoords.assign(frames * 3 * points, 0.0f);
    mSumA.assign(frames, 0.0);
    mSumB.assign(frames, 0.0);
    mNorm.assign(frames, 0.0);
    if (frames == 0 || points == 0)
        return;
    // The file's vertical axis (Y or Z) is v; the other two span the ground plane.
    const int vAxis = up == UpAxis::Z ? 2 : 1;
    const int aAxis = 0;
    const int bAxis = up == UpAxis::Z ? 1 : 2;
    const ForwardKinematics fk(skeleton);
    std::vector<Eigen::Vector3f> pose(points);
    // Heights are kept relative to the first frame's root: the metric has no vertical
    // translation, so a common offset changes nothing but the size of the sums.
    fk.pose(motion.row(first), pose.data());
    const float floor = pose[0][vAxis];
    for (size_t f = 0; f < frames; ++f) {
        fk.pose(motion.row(first + static_cast<int>(f)), pose.data());
        const Eigen::Vector3f root = pose[0];
        float *a = mCoords.data() + f * 3 * points;
        float *b = a + points;
        float *v = b + points;
        double sa = 0, sb = 0, norm = 0;
        for (size_t p = 0; p < points; ++p) {
            const Eigen::Vector3f &x = pose[p];
            a[p] = x[aAxis] - root[aAxis];
            b[p] = x[bAxis] - root[bAxis];
            v[p] = x[vAxis] - floor;
            sa += a[p];
            sb += b[p];
            norm += double(a[p]) * a[p] + double(b[p]) * b[p] + double(v[p]) * v[p];
        }
        mSumA[f] = sa;
        mSumB[f] = sb;
        mNorm[f] = norm;
    }
}

void PoseClouds::crossTerms(int i, int j, double &dot, double &cross, double &vertical) const
{
    const float *pa = row(i, 0), *pb = row(i, 1), *pv = row(i, 2);
    const float *qa = row(j, 0), *qb = row(j, 1), *qv = row(j, 2);
    // Summed in double: the distance is a difference of these sums and the norms, so
    // float sums would leave an error of a few percent of a frame-to-frame step.
    double d = 0, c = 0, v = 0;
    for (int p = 0; p < mPoints; ++p) {
        d += double(pa[p]) * qa[p] + double(pb[p]) * qb[p];
        c += double(pb[p]) * qa[p] - double(pa[p]) * qb[p];
        v += double(pv[p]) * qv[p];
    }
    dot = d;
    cross = c;
    vertical = v;
}

void PoseClouds::frameTerms(int i, bool asP, AlignmentSums &s) const
{
    const size_t u = static_cast<size_t>(i);
    s.points += mPoints;
    if (asP) {
        s.pa += mSumA[u];
        s.pb += mSumB[u];
        s.pNorm += mNorm[u];
    } else {
        s.qa += mSumA[u];
        s.qb += mSumB[u];
        s.qNorm += mNorm[u];
    }
}

AlignmentSums PoseClouds::pairSums(int i, int j) const
{
    AlignmentSums s;
    crossTerms(i, j, s.dot, s.cross, s.vertical);
    frameTerms(i, true, s);
    const size_t u = static_cast<size_t>(j);
    s.qa = mSumA[u];
    s.qb = mSumB[u];
    s.qNorm = mNorm[u];
    return s;
}

double PoseClouds::distance(int i, int j, int halfWindow, int step) const
{
    step = std::max(1, step);
    // Shorten the window equally on both sides so both stay inside the clouds.
    int kMin = -halfWindow, kMax = halfWindow;
    while (kMin < 0 && (i + kMin * step < 0 || j + kMin * step < 0))
        ++kMin;
    while (kMax > 0 && (i + kMax * step >= mFrames || j + kMax * step >= mFrames))
        --kMax;
    AlignmentSums total;
    for (int k = kMin; k <= kMax; ++k)
        total += pairSums(i + k * step, j + k * step);
    return std::sqrt(total.alignedMeanSquare());
}

} // namespace mocapcut
