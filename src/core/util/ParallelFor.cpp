#include "core/util/ParallelFor.hpp"

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace ves {

void parallelFor(int begin, int end, const std::function<void(int first, int last)>& slab)
{
    if (end <= begin)
        return;
    const int items = end - begin;
    const int threadCount = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, std::min(8, items));
    if (threadCount == 1) {
        slab(begin, end);
        return;
    }
    std::vector<std::thread> threads;
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threadCount));
    for (int t = 0; t < threadCount; ++t) {
        const int first = begin + static_cast<int>(static_cast<long long>(items) * t / threadCount);
        const int last = begin + static_cast<int>(static_cast<long long>(items) * (t + 1) / threadCount);
        threads.emplace_back([&, t, first, last] {
            try {
                slab(first, last);
            } catch (...) {
                errors[static_cast<std::size_t>(t)] = std::current_exception();
            }
        });
    }
    for (std::thread& t : threads)
        t.join();
    for (const std::exception_ptr& e : errors)
        if (e)
            std::rethrow_exception(e);
}

} // namespace ves
