// Carrying contact history across a rebuild of a candidate list.
#pragma once

#include <cstddef>

namespace triax {

// Copy the history of the entries present in both the old and the new list,
// both sorted by key: copy(i_old, p_new) for each key they share.
template <class KeyOld, class KeyNew, class Copy>
void merge_history(std::size_t n_old, std::size_t n_new, KeyOld key_old, KeyNew key_new, Copy copy) {
  std::size_t i = 0;
  for (std::size_t p = 0; p < n_new && i < n_old; ++p) {
    const auto k = key_new(p);
    while (i < n_old && key_old(i) < k) ++i;
    if (i < n_old && key_old(i) == k) copy(i, p);
  }
}

}  // namespace triax
