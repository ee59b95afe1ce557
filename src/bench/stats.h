#pragma once
// Statistics of success rates.

#include <utility>

namespace omniumi::bench {

// Wilson score interval of k successes in n trials (z = 1.96: 95 %); {0, 0} for n = 0.
std::pair<double, double> Wilson(int k, int n, double z = 1.959963984540054);

// 95 % interval of p1 - p0 from k1/n1 and k0/n0: Newcombe's hybrid score interval (his method 10,
// from the two Wilson intervals); {0, 0} when either n is 0.
std::pair<double, double> NewcombeDifference(int k1, int n1, int k0, int n0,
                                             double z = 1.959963984540054);

// One-sided Fisher exact test that the success probability behind k1/n1 (this run) is lower
// than behind k0/n0 (the baseline): P(X <= k1) for X hypergeometric with the pooled margins.
// Small p = significantly worse. 1 when either n is 0.
double FisherLowerP(int k1, int n1, int k0, int n0);

}  // namespace omniumi::bench
