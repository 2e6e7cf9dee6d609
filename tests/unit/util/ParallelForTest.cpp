// parallelFor: every item runs exactly once, in contiguous slabs, and an exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/util/ParallelFor.hpp"

TEST(ParallelFor, EveryItemRunsOnceInContiguousSlabs)
{
    for (const int count : {1, 2, 3, 7, 8, 9, 1000}) {
        std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));
        std::atomic<int> slabs{0};
        ves::parallelFor(10, 10 + count, [&](int first, int last) {
            EXPECT_LT(first, last);
            ++slabs;
            for (int i = first; i < last; ++i)
                ++runs[static_cast<std::size_t>(i - 10)];
        });
        for (int i = 0; i < count; ++i)
            EXPECT_EQ(runs[static_cast<std::size_t>(i)].load(), 1) << "item " << i << " of " << count;
        EXPECT_LE(slabs.load(), std::min(count, 8));
    }
}

TEST(ParallelFor, AnEmptyRangeRunsNothing)
{
    bool ran = false;
    ves::parallelFor(5, 5, [&](int, int) { ran = true; });
    ves::parallelFor(5, 2, [&](int, int) { ran = true; });
    EXPECT_FALSE(ran);
}

TEST(ParallelFor, AnExceptionInASlabReachesTheCaller)
{
    EXPECT_THROW(ves::parallelFor(0, 100,
                                  [](int first, int last) {
                                      if (first <= 50 && 50 < last)
                                          throw std::runtime_error("slab with item 50");
                                  }),
                 std::runtime_error);
}
