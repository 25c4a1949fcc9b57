#include "path/path_storage.h"
#include "support/allocation_count.h"

#include <catch2/catch.hpp>

using namespace aether::rt;

TEST_CASE("path storage holds up to its capacity and refuses more", "[path]") {
    PathStorage<PathVertex, 4> path;
    static_assert(PathStorage<PathVertex, 4>::kCapacity == 4);
    const long long before = AllocationCount();
    for (int i = 0; i < 4; ++i) {
        PathVertex v;
        v.p = {static_cast<float>(i), 0, 0};
        CHECK(path.Append(v));
    }
    CHECK(path.Full());
    CHECK_FALSE(path.Append(PathVertex{}));
    CHECK(path.Size() == 4);
    CHECK(path.Back().p.x == 3);
    path.PopBack();
    CHECK(path.Back().p.x == 2);
    float sum = 0;
    for (const PathVertex& v : path) {
        sum += v.p.x;
    }
    CHECK(sum == 3);
    path.Clear();
    CHECK(path.Empty());
    CHECK(AllocationCount() == before);
}
