#pragma once
// Stable LSD radix sort of indices by float keys, for the sweep builder's one sort per axis.

#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

/// The indices 0..keys.size()-1 ordered by key (ascending, -0 before +0); equal keys keep index
/// order, so the result is fully determined by the keys. Keys must not be NaN.
std::vector<std::uint32_t> radixSortByKey(std::span<const float> keys);

} // namespace lucent
