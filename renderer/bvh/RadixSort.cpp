#include "RadixSort.h"

#include <array>
#include <bit>

namespace lucent {

namespace {
/// Maps floats to unsigned integers of the same order: negatives flip all bits, positives the sign.
std::uint32_t sortableBits(float f)
{
    std::uint32_t u = std::bit_cast<std::uint32_t>(f);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}
} // namespace

std::vector<std::uint32_t> radixSortByKey(std::span<const float> keys)
{
    const std::size_t n = keys.size();
    // Key in the high half, index in the low half: three 11-bit passes over the key bits.
    std::vector<std::uint64_t> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i)
        a[i] = (std::uint64_t(sortableBits(keys[i])) << 32) | std::uint64_t(i);

    constexpr int kBits = 11, kBuckets = 1 << kBits;
    for (int shift = 32; shift < 64; shift += kBits) {
        std::array<std::size_t, kBuckets> count{};
        for (std::uint64_t v : a)
            ++count[(v >> shift) & (kBuckets - 1)];
        std::size_t sum = 0;
        for (std::size_t& c : count) {
            std::size_t k = c;
            c = sum;
            sum += k;
        }
        for (std::uint64_t v : a)
            b[count[(v >> shift) & (kBuckets - 1)]++] = v;
        a.swap(b);
    }
    std::vector<std::uint32_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
        order[i] = std::uint32_t(a[i]);
    return order;
}

} // namespace lucent
