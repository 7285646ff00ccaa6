#pragma once
// What the BVH dock shows about a scene's acceleration structure, computed off the GUI thread
// from a snapshot of the scene: the SceneBvh (one BLAS per mesh, a TLAS over the instances),
// each tree's figures (BvhStatistics, as `lucent bench bvh` prints them), every node's depth
// (for drawing the boxes of a depth range) and, on request, the traversal heat of a camera
// (the CPU path tracer's heat AOV, so the dock and the path-trace dock count the same thing).
// Immutable once built: the worker and the GUI thread may read one at the same time.

#include "bvh/BvhStatistics.h"
#include "bvh/SceneBvh.h"
#include "pathtrace/PathTraceScene.h"
#include "scene/RenderScene.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

namespace lucent {

/// One line of the statistics table.
struct BvhTreeRow
{
    QString name;
    std::uint32_t mesh = ~0u;   ///< index into RenderScene::meshes; ~0u for the TLAS
    std::size_t instances = 0;  ///< instances drawing the mesh (the TLAS: instances it holds)
    BvhStatistics stats;        ///< stats.triangles: the TLAS's are its instance boxes
    double buildMilliseconds = 0.0;
};

class BvhInspection
{
public:
    /// Builds the trees and their figures (slow: seconds for millions of triangles).
    /// `meshNames`: by RenderScene mesh index, what the table calls each mesh.
    BvhInspection(RenderScene scene, std::vector<QString> meshNames);

    const RenderScene& scene() const { return m_scene; }
    const SceneBvh& bvh() const { return m_bvh; }
    /// The built BLASes, by mesh index.
    const std::vector<BvhTreeRow>& blasRows() const { return m_rows; }
    const BvhTreeRow& tlasRow() const { return m_tlas; }
    /// Depth of every node of mesh `mesh`'s BLAS (root 0; empty for a mesh without one), and
    /// of the TLAS's nodes. Nodes no walk reaches (the padding node) are kNotReached.
    static constexpr std::uint8_t kNotReached = 0xff;
    const std::vector<std::uint8_t>& blasDepths(std::uint32_t mesh) const;
    const std::vector<std::uint8_t>& tlasDepths() const { return m_tlasDepths; }
    /// Wall time of the whole build here, statistics included.
    double totalMilliseconds() const { return m_totalMilliseconds; }

    /// Nodes entered and triangles tested per pixel by the closest-hit query of each camera
    /// ray (two floats per pixel, rows top-down): the path tracer's heat AOV, one sample.
    /// Thread-safe (const); takes tens of milliseconds at 256 pixels wide.
    std::vector<float> traversalHeat(const RenderCamera& camera, int width, int height) const;

private:
    RenderScene m_scene;
    SceneBvh m_bvh;
    std::unique_ptr<PathTraceScene> m_traced; ///< the scene as the heat's tracer reads it
    std::vector<BvhTreeRow> m_rows;
    BvhTreeRow m_tlas;
    std::vector<std::vector<std::uint8_t>> m_blasDepths; ///< by mesh index
    std::vector<std::uint8_t> m_tlasDepths;
    double m_totalMilliseconds = 0.0;
};

} // namespace lucent
