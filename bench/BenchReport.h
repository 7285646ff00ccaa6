#pragma once
// The benchmark's output: one table, the ratios our goals are stated in, and the JSON records.

#include "BenchRecord.h"

#include <string>
#include <vector>

namespace lucent {

class BenchReport
{
public:
    static std::string table(const std::vector<BenchRecord>& rows);
    /// Per scene: lucent-high over embree-high for build time (goal <= 1) and rays per second
    /// (goal >= 1), and our traversal on Embree's HIGH tree (tree quality apart from traversal).
    static std::string ratios(const std::vector<BenchRecord>& rows);
    /// A JSON list of records: scene, builder, build_ms, sah, epo, nodes, bytes_per_triangle,
    /// primary_mrays, diffuse_mrays, and the other BenchRecord fields.
    static std::string json(const std::vector<BenchRecord>& rows);
};

} // namespace lucent
