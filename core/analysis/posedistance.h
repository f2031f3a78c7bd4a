// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/motion.h"
#include "model/skeleton.h"
#include "model/take.h"

#include <vector>

namespace mocapcut {

/**
 * The sums over matched point pairs (p from one window, q from the other) that the
 * closed-form alignment of Kovar, Gleicher & Pighin (Motion Graphs, SIGGRAPH 2002,
 * eq. 1-2) needs. Ground-plane coordinates are (a, b), the vertical one v. Every sum is
 * additive over points and frames, so a window is the sum of its frames and a sliding
 * window is a difference of prefix sums.
 */
struct AlignmentSums {
    double points = 0;    ///< number of point pairs
    double dot = 0;       ///< sum a_p a_q + b_p b_q
    double cross = 0;     ///< sum b_p a_q - a_p b_q
    double vertical = 0;  ///< sum v_p v_q
    double pa = 0, pb = 0, qa = 0, qb = 0;  ///< ground-plane coordinate sums of each cloud
    double pNorm = 0, qNorm = 0;            ///< sum |p|^2, sum |q|^2 (all three coordinates)

    AlignmentSums &operator+=(const AlignmentSums &o);
    AlignmentSums operator-(const AlignmentSums &o) const;

    /**
     * min over a rotation about the vertical axis and a ground-plane translation T of
     * sum |p - T q|^2, divided by the number of pairs: the mean squared distance after
     * the optimal rigid 2-D alignment. Closed form: with the clouds centred in the
     * ground plane, the best rotation gives dot' cos + cross' sin = sqrt(dot'^2 + cross'^2).
     */
    double alignedMeanSquare() const;
};

/**
 * Root-relative joint positions of a range of frames, the point clouds the transition
 * metric compares. Every joint (End Sites included) is a point; each frame's root
 * ground-plane position is subtracted (so a jog compares like jogging on the spot, which
 * is what a loop with carried root motion plays), the height is kept (a jump's bounce
 * counts). Stored per frame as three contiguous rows (a, b, v) so a frame pair's sums are
 * three dot products that the compiler vectorises.
 */
class PoseClouds {
public:
    /** Forward kinematics of frames [first, last] of a take (clamped to the motion). */
    void build(const Skeleton &skeleton, const Motion &motion, UpAxis up, int first, int last);

    int firstFrame() const { return mFirst; }
    int frameCount() const { return mFrames; }
    int pointCount() const { return mPoints; }
    /** Index of a take frame in the clouds (no range check). */
    int indexOf(int frame) const { return frame - mFirst; }

    /** Frame i's coordinates: pointCount() ground-plane a, then b, then vertical values. */
    const float *coordinates(int i) const { return row(i, 0); }

    /** The sums of frame pair (i, j) (clouds indices): p from frame i, q from frame j. */
    AlignmentSums pairSums(int i, int j) const;
    /** Only the frame-pair terms (dot, cross, vertical) of pairSums(); the rest is per frame. */
    void crossTerms(int i, int j, double &dot, double &cross, double &vertical) const;
    /** The per-frame terms of frame i as cloud p (pa, pb, pNorm) or q (qa, qb, qNorm), points set. */
    void frameTerms(int i, bool asP, AlignmentSums &s) const;

    /**
     * The transition metric between frames i and j (clouds indices): root-mean-square
     * point distance after optimal 2-D alignment of the windows i + k*step and j + k*step,
     * k = -halfWindow ... halfWindow, shortened equally on both sides where a window
     * would leave the clouds. halfWindow 0 compares the two poses alone.
     */
    double distance(int i, int j, int halfWindow = 0, int step = 1) const;

private:
    const float *row(int frame, int axis) const
    {
        return mCoords.data() + (static_cast<size_t>(frame) * 3 + static_cast<size_t>(axis)) * static_cast<size_t>(mPoints);
    }

    int mFirst = 0;
    int mFrames = 0;
    int mPoints = 0;
    std::vector<float> mCoords;   ///< per frame: a[points], b[points], v[points]
    std::vector<double> mSumA, mSumB, mNorm;  ///< per frame
};

} // namespace mocapcut
