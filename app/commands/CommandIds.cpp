#include "CommandIds.h"

#include <atomic>

namespace lucent {
int nextInteractionId()
{
    static std::atomic<int> counter{0};
    return ++counter;
}
} // namespace lucent
