// Sums whose result does not depend on the number of threads: the array is cut
// into fixed blocks, the blocks are summed in parallel, the block sums in order.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace triax {

template <class F>
double deterministic_sum(std::size_t n, F&& term) {
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  if (blocks <= 1) {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += term(i);
    return s;
  }
  std::vector<double> partial(blocks, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    double s = 0;
    const std::size_t end = std::min(n, (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) s += term(i);
    partial[b] = s;
  }
  double s = 0;
  for (double p : partial) s += p;
  return s;
}

}  // namespace triax
