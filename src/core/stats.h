// Summary statistics as every figure of the project reports them (benchmarks,
// evaluation, reports): one rule, so medians and p99s agree across commands.
#pragma once
#include <vector>

namespace star {

// The median; of an even count, the mean of the two middle values. 0 when empty.
double median_of(std::vector<double> v);
// The nearest-rank percentile, q in [0, 1]: the sorted value at round(q * (n - 1)). 0 when empty.
double percentile_of(std::vector<double> v, double q);

}  // namespace star
