// Lets one file compile as GLSL 4.50 and as C++ (with GLM). Shared code writes INOUT(T)/OUT(T)
// parameters, FN on functions, float literals with f, and explicit .x/.y/.z member access.
#ifndef LUCENT_PRELUDE_H
#define LUCENT_PRELUDE_H
#ifdef __cplusplus
#include <glm/glm.hpp>
#include <cstdint>
namespace lucent::shared {
using namespace glm;
using uint = std::uint32_t;
} // namespace lucent::shared
#define INOUT(T) T&
#define OUT(T) T&
#define FN inline
#define SHARED_BEGIN namespace lucent::shared {
#define SHARED_END }
#else
#define INOUT(T) inout T
#define OUT(T) out T
#define FN
#define SHARED_BEGIN
#define SHARED_END
#endif
#endif
