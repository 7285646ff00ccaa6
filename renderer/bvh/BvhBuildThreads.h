#pragma once
// How many more threads a build may start for independent subtrees. A subtree either runs on a
// thread taken from here or on the caller's; which one never changes the result.

#include <atomic>
#include <future>
#include <utility>

namespace lucent {

class BvhBuildThreads
{
public:
    explicit BvhBuildThreads(int threads) : spare_(threads > 1 ? threads - 1 : 0) {}

    /// Runs a() and b(), a on a spare thread when one is free and the work is big enough.
    template <class A, class B>
    void runPair(bool worthAThread, A&& a, B&& b)
    {
        if (worthAThread && tryAcquire()) {
            auto other = std::async(std::launch::async, [&] {
                a();
                spare_.fetch_add(1, std::memory_order_release);
            });
            b();
            other.get();
        } else {
            a();
            b();
        }
    }

private:
    bool tryAcquire()
    {
        int n = spare_.load(std::memory_order_acquire);
        while (n > 0)
            if (spare_.compare_exchange_weak(n, n - 1, std::memory_order_acq_rel))
                return true;
        return false;
    }

    std::atomic<int> spare_;
};

} // namespace lucent
