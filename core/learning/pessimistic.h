#pragma once
// C4.5's pessimistic error estimate: a leaf that covers n cases (weighted) and gets e of them wrong
// is charged the upper limit of the binomial confidence interval at confidence level cf.

namespace ts::learn {

/// Extra errors to add to e (so the estimate is e + extraErrors(n, e, cf)).
double extraErrors(double n, double e, double cf);
/// The one-sided standard normal deviate for confidence cf (0.25 -> about 0.67).
double normalDeviate(double cf);

} // namespace ts::learn
