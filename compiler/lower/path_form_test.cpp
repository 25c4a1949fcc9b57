// Path forms: slicing known strategies clamps as Path::Slice does, slices of a path keep it as
// their root, and combine's candidates pair only where their slots can be lined up, listing
// exactly the slots where two of them can differ.
#include "lower/path_form.h"

#include <catch2/catch.hpp>

using namespace aether::lower;

namespace {

const SlotStrategy kLens = RuntimeStrategy::SensorPosition;
const SlotStrategy kCamera = RuntimeStrategy::SensorDirection;
const SlotStrategy kBounce = RuntimeStrategy::BsdfBounce;
const SlotStrategy kEmitter = RuntimeStrategy::EmitterDirect;

PathForm Known(std::vector<SlotStrategy> strategies) {
    PathForm f;
    f.suffix = std::move(strategies);
    return f;
}

// Slots [0, n + end) of cam, then the given strategies.
PathForm OfCam(int64_t end, std::vector<SlotStrategy> suffix = {}) {
    PathForm f;
    f.root = "cam";
    f.begin = {"", 0};
    f.length = {"n", end};
    f.suffix = std::move(suffix);
    return f;
}

} // namespace

TEST_CASE("a slice of known strategies is known, clamped as Slice clamps", "[codegen][path-form]") {
    const PathForm cam = Known({kLens, kCamera, kBounce});
    const std::optional<PathForm> prefix = SliceForm(cam, "cam", {"", 0}, {"", 2});
    REQUIRE(prefix);
    CHECK(prefix->root.empty());
    CHECK(prefix->suffix == std::vector<SlotStrategy>{kLens, kCamera});
    const std::optional<PathForm> past = SliceForm(cam, "cam", {"", 2}, {"", 9});
    REQUIRE(past);
    CHECK(past->suffix == std::vector<SlotStrategy>{kBounce});
    const std::optional<PathForm> reversed = SliceForm(cam, "cam", {"", 2}, {"", 1});
    REQUIRE(reversed);
    CHECK(reversed->suffix.empty());
}

TEST_CASE("a slice with an index not known is a slice of its path", "[codegen][path-form]") {
    const std::optional<PathForm> f = SliceForm(Known({kLens, kCamera}), "cam", {"", 0}, {"n", 1});
    REQUIRE(f);
    CHECK(f->root == "cam");
    CHECK(f->length == SlotIndex{"n", 1});
    CHECK(f->suffix.empty());
    // From n - 1 to n + 1: two slots, whatever n is.
    const std::optional<PathForm> window = SliceForm(PathForm{}, "cam", {"n", -1}, {"n", 1});
    REQUIRE(window);
    CHECK(window->length == SlotIndex{"", 2});
    // From i to n: a length the back end cannot name.
    CHECK_FALSE(SliceForm(PathForm{}, "cam", {"i", 0}, {"n", 0}));
}

TEST_CASE("the path tracer's candidates differ in slot n alone", "[codegen][path-form]") {
    // cam.slice(0, n + 1) and cam.slice(0, n) extended by an emitter sample.
    const std::optional<CandidatePairing> p = PairCandidates({OfCam(1), OfCam(0, {kEmitter})});
    REQUIRE(p);
    CHECK(p->base == "n");
    CHECK(p->counts == std::vector<int64_t>{1, 1});
    REQUIRE(p->differences[0][1]);
    REQUIRE(p->differences[0][1]->size() == 1);
    CHECK((*p->differences[0][1])[0].offset == 0);
    CHECK((*p->differences[0][1])[0].other == kEmitter);
    // The bounce candidate's slot n is cam's, read at run time.
    REQUIRE(p->differences[1][0]);
    REQUIRE(p->differences[1][0]->size() == 1);
    CHECK((*p->differences[1][0])[0].offset == 0);
    CHECK_FALSE((*p->differences[1][0])[0].other);
    CHECK(p->differences[0][0]->empty());
}

TEST_CASE("known candidates list the slots where their strategies differ", "[codegen][path-form]") {
    const PathForm cam = Known({kLens, kCamera, kBounce, kBounce});
    const PathForm light = Known({kLens, kCamera, kEmitter, kEmitter});
    const PathForm same = Known({kLens, kCamera, kBounce, kBounce});
    const PathForm longer = Known({kLens, kCamera, kBounce, kBounce, kEmitter});
    const std::optional<CandidatePairing> p = PairCandidates({cam, light, same, longer});
    REQUIRE(p);
    CHECK(p->base.empty());
    CHECK(p->counts == std::vector<int64_t>{4, 4, 4, 5});
    const std::vector<SlotDifference>& camLight = *p->differences[0][1];
    REQUIRE(camLight.size() == 2);
    CHECK(camLight[0].offset == 2);
    CHECK(camLight[0].other == kEmitter);
    CHECK(camLight[1].offset == 3);
    CHECK(camLight[1].other == kEmitter);
    CHECK(p->differences[0][2]->empty());
    // Another number of slots: the other candidate's density is 0.
    CHECK_FALSE(p->differences[0][3]);
    CHECK_FALSE(p->differences[3][0]);
}

TEST_CASE("a slice ending before another's lists the slots from its end on",
          "[codegen][path-form]") {
    // cam.slice(0, n - 1) + [bounce, emitter] against cam.slice(0, n + 1): slots n - 1 and n.
    const std::optional<CandidatePairing> p =
        PairCandidates({OfCam(-1, {kBounce, kEmitter}), OfCam(1)});
    REQUIRE(p);
    const std::vector<SlotDifference>& d = *p->differences[0][1];
    REQUIRE(d.size() == 2);
    CHECK(d[0].offset == -1);
    CHECK_FALSE(d[0].other);
    CHECK(d[1].offset == 0);
    CHECK_FALSE(d[1].other);
    const std::vector<SlotDifference>& back = *p->differences[1][0];
    REQUIRE(back.size() == 2);
    CHECK(back[0].other == kBounce);
    CHECK(back[1].other == kEmitter);
}

TEST_CASE("candidates that cannot be lined up do not pair", "[codegen][path-form]") {
    PathForm other = OfCam(0, {kEmitter});
    other.root = "light";
    CHECK_FALSE(PairCandidates({OfCam(1), other}));
    PathForm later = OfCam(0, {kEmitter});
    later.begin = {"", 1};
    CHECK_FALSE(PairCandidates({OfCam(1), later}));
    PathForm byM = OfCam(0, {kEmitter});
    byM.length.base = "m";
    CHECK_FALSE(PairCandidates({OfCam(1), byM}));
    CHECK_FALSE(PairCandidates({Known({kLens, kCamera}), OfCam(1)}));
    CHECK_FALSE(PairCandidates({}));
    CHECK_FALSE(PairCandidates({Known(std::vector<SlotStrategy>(kPathCapacity + 1, kBounce))}));
}
