// One draw of the GPU frustum cull's table (renderer/passes/CullPass, shaders/frustum_cull.comp)
// and the indirect command the cull writes for it. std430 and C++ agree on both layouts (vec3 +
// uint packs into 16 bytes; the command is five 4-byte words, as glDrawElementsIndirect reads).
#ifndef LUCENT_CULL_RECORD_H
#define LUCENT_CULL_RECORD_H
#include "Prelude.h"

SHARED_BEGIN

/// An (instance, primitive) pair: the primitive's object-space box, the instance's row in the
/// matrix table, and the primitive's index range.
struct GpuCullRecord
{
    vec3 boundsMin;
    uint instance;
    vec3 boundsMax;
    uint alwaysVisible; ///< 1: the box is unknown (empty or not finite), never culled
    uint indexCount;
    uint firstIndex;
    int baseVertex;
    uint batch; ///< the CullPass batch the record belongs to (its draw count's index)
};

/// DrawElementsIndirectCommand; instanceCount 0 makes the draw a no-op.
struct GpuDrawCommand
{
    uint count;
    uint instanceCount;
    uint firstIndex;
    int baseVertex;
    uint baseInstance;
};

SHARED_END
#endif
