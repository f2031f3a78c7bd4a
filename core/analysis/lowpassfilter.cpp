#include "lowpassfilter.h"

#include <algorithm>
#include <cmath>

namespace mocapcut {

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
    const double sigma = frameTime > 0.0 ? sigmaSeconds(cutoffHz) / frameTime : 0.0;
    if (sigma < 0.5 || n < 4) {
        out.assign(in, in + n);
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

    out.reserve(static_cast<size_t>(n + pad));
    out.resize(static_cast<size_t>(n + pad));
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
    out.resize(static_cast<size_t>(n));
}

std::vector<float> LowPassFilter::apply(const std::vector<float> &in, double frameTime, double cutoffHz)
{
    std::vector<float> out;
    apply(in.data(), static_cast<int>(in.size()), frameTime, cutoffHz, out);
    return out;
}

} // namespace mocapcut
