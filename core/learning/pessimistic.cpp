#include "core/learning/pessimistic.h"

#include <cmath>

namespace ts::learn {

double normalDeviate(double cf)
{
    // Solve P(Z > z) = cf by bisection on the complementary error function; called rarely.
    double lo = 0, hi = 10;
    for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double tail = 0.5 * std::erfc(mid / std::sqrt(2.0));
        (tail > cf ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double extraErrors(double n, double e, double cf)
{
    if (n <= 0)
        return 0;
    if (e < 1e-6)
        return n * (1 - std::pow(cf, 1.0 / n));
    if (e < 0.9999) {
        // Between zero and one error, interpolate so the estimate grows smoothly.
        const double atZero = n * (1 - std::pow(cf, 1.0 / n));
        return atZero + e * (extraErrors(n, 1.0, cf) - atZero);
    }
    if (e + 0.5 >= n)
        return 0.67 * (n - e);
    static thread_local double lastCf = -1, z = 0;
    if (cf != lastCf) {
        z = normalDeviate(cf);
        lastCf = cf;
    }
    const double f = e + 0.5;
    const double upper = (f + z * z / 2 + z * std::sqrt(z * z / 4 + f * (1 - f / n))) / (n + z * z);
    return n * upper - e;
}

} // namespace ts::learn
