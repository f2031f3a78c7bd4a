// SPDX-License-Identifier: GPL-3.0-or-later
#include "lowpassfilter.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>

namespace mocapcut {

namespace {

// Up to this sigma (in frames) the exact sampled Gaussian is used: it is cheap
// there (at most 2 * 40 + 1 taps; docs/PERFORMANCE.md, "Measurements behind the
// code") and the recursive
// approximation is least accurate for small sigmas (up to 9 % off at the cutoff
// for sigma < 1 frame). The defaults (2 Hz) give sigma = 2 frames at 30 fps and
// 8 at 120 fps, so both rates get the same exact Gaussian.
constexpr double kMaxFirSigma = 10.0;
constexpr int kMaxFirRadius = 40;

/** Exact truncated (4 sigma) Gaussian with odd-reflected edges; needs radius <= n - 1. */
void firGaussian(const float *__restrict in, int n, double sigma, int radius, float *__restrict out)
{
    std::array<float, kMaxFirRadius + 1> w{};
    double sum = 0.0;
    for (int k = 0; k <= radius; ++k)
        sum += (k == 0 ? 1.0 : 2.0) * std::exp(-0.5 * k * k / (sigma * sigma));
    for (int k = 0; k <= radius; ++k)
        w[size_t(k)] = static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)) / sum);
    const float first = in[0];
    const float last = in[n - 1];
    auto at = [&](int i) {
        if (i < 0)
            return 2.0f * first - in[-i];
        if (i >= n)
            return 2.0f * last - in[2 * (n - 1) - i];
        return in[i];
    };
    auto slow = [&](int i) {
        double acc = double(w[0]) * in[i];
        for (int k = 1; k <= radius; ++k)
            acc += double(w[size_t(k)]) * (double(at(i - k)) + double(at(i + k)));
        out[i] = static_cast<float>(acc);
    };
    const int interiorBegin = radius;
    const int interiorEnd = std::max(radius, n - radius);
    for (int i = 0; i < std::min(interiorBegin, n); ++i)
        slow(i);
    for (int i = std::max(interiorEnd, interiorBegin); i < n; ++i)
        slow(i);
    // Interior in cache-sized blocks, tap by tap; Eigen's array expressions are
    // explicitly vectorised (the compiler's -O2 cost model leaves this loop scalar).
    constexpr int kBlock = 2048;
    for (int b = interiorBegin; b < interiorEnd; b += kBlock) {
        const int len = std::min(kBlock, interiorEnd - b);
        Eigen::Map<Eigen::ArrayXf> dst(out + b, len);
        dst = w[0] * Eigen::Map<const Eigen::ArrayXf>(in + b, len);
        for (int k = 1; k <= radius; ++k)
            dst += w[size_t(k)] * (Eigen::Map<const Eigen::ArrayXf>(in + b - k, len)
                                   + Eigen::Map<const Eigen::ArrayXf>(in + b + k, len));
    }
}

} // namespace

double LowPassFilter::sigmaSeconds(double cutoffHz)
{
    if (!(cutoffHz > 0.0))
        return 0.0;
    return std::sqrt(std::log(2.0)) / (2.0 * M_PI * cutoffHz);
}

void LowPassFilter::apply(const float *in, int n, double frameTime, double cutoffHz, std::vector<float> &out)
{
    if (n <= 0) {
        out.clear();
        return;
    }
    const size_t frames = static_cast<size_t>(n);
    const double sigma = frameTime > 0.0 ? sigmaSeconds(cutoffHz) / frameTime : 0.0;
    if (sigma < 0.5 || n < 4) {
        out.assign(in, in + n);
        return;
    }
    const int radius = static_cast<int>(std::ceil(4.0 * sigma));
    if (sigma <= kMaxFirSigma && radius <= n - 1) {
        out.resize(frames);
        firGaussian(in, n, sigma, std::min(radius, kMaxFirRadius), out.data());
        return;
    }
    // Young & van Vliet 1995, eqs. 11 and 8c.
    const double q = sigma >= 2.5 ? 0.98711 * sigma - 0.96330
                                  : 3.97156 - 4.14554 * std::sqrt(1.0 - 0.26891 * sigma);
    const double q2 = q * q;
    const double q3 = q2 * q;
    const double b0 = 1.57825 + 2.44413 * q + 1.4281 * q2 + 0.422205 * q3;
    const double b1 = (2.44413 * q + 2.85619 * q2 + 1.26661 * q3) / b0;
    const double b2 = -(1.4281 * q2 + 1.26661 * q3) / b0;
    const double b3 = (0.422205 * q3) / b0;
    const double gain = 1.0 - (b1 + b2 + b3);

    // Reflected margin: long enough for the recursion to forget its start.
    const int pad = std::min(n - 1, static_cast<int>(std::ceil(4.0 * sigma)) + 8);
    const double first = in[0];
    const double last = in[n - 1];
    auto head = [&](int i) { return 2.0 * first - in[i]; };              // virtual x[-i]
    auto tail = [&](int i) { return 2.0 * last - in[n - 1 - i]; };       // virtual x[n-1+i]

    const size_t padded = static_cast<size_t>(n + pad); // the signal and the tail margin
    out.reserve(padded);
    out.resize(padded);
    float *y = out.data();

    // Forward (causal) pass over the head margin, the signal and the tail margin.
    double w1 = head(pad), w2 = w1, w3 = w1; // steady state of a constant start
    for (int i = pad; i >= 1; --i) {
        const double w = gain * head(i) + b1 * w1 + b2 * w2 + b3 * w3;
        w3 = w2; w2 = w1; w1 = w;
    }
    for (int i = 0; i < n; ++i) {
        const double w = gain * in[i] + b1 * w1 + b2 * w2 + b3 * w3;
        w3 = w2; w2 = w1; w1 = w;
        y[i] = static_cast<float>(w);
    }
    for (int i = 1; i <= pad; ++i) {
        const double w = gain * tail(i) + b1 * w1 + b2 * w2 + b3 * w3;
        w3 = w2; w2 = w1; w1 = w;
        y[n - 1 + i] = static_cast<float>(w);
    }
    // Backward (anti-causal) pass: together with the forward pass the response is
    // symmetric, so the filter has zero phase.
    const int end = n + pad - 1;
    double v1 = y[end], v2 = v1, v3 = v1;
    for (int i = end; i >= 0; --i) {
        const double v = gain * y[i] + b1 * v1 + b2 * v2 + b3 * v3;
        v3 = v2; v2 = v1; v1 = v;
        y[i] = static_cast<float>(v);
    }
    out.resize(frames);
}

std::vector<float> LowPassFilter::apply(const std::vector<float> &in, double frameTime, double cutoffHz)
{
    std::vector<float> out;
    apply(in.data(), static_cast<int>(in.size()), frameTime, cutoffHz, out);
    return out;
}

} // namespace mocapcut
