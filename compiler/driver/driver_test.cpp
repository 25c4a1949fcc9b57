#include "driver/driver.h"

#include <catch2/catch.hpp>

#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Result {
    int code;
    std::string out, err;
};

Result Run(std::initializer_list<const char*> args) {
    std::vector<const char*> argv = {"aethc"};
    argv.insert(argv.end(), args);
    std::ostringstream out, err;
    const int code =
        aether::driver::RunDriver(static_cast<int>(argv.size()), argv.data(), out, err);
    return {code, out.str(), err.str()};
}

} // namespace

TEST_CASE("the version flag prints the versions of aethc and LLVM", "[driver]") {
    const Result r = Run({"--version"});
    CHECK(r.code == 0);
    CHECK_THAT(r.out, Catch::Matchers::StartsWith("aethc " + std::string("0.")));
    CHECK_THAT(r.out, Catch::Matchers::Contains("LLVM 19."));
}

TEST_CASE("help lists every command of the CLI contract", "[driver]") {
    const Result r = Run({"help"});
    CHECK(r.code == 0);
    for (const char* command : {"check", "compile", "explain", "render", "help"}) {
        CHECK_THAT(r.out, Catch::Matchers::Contains(command));
    }
}

TEST_CASE("help COMMAND describes that command's options", "[driver]") {
    const Result r = Run({"help", "render"});
    CHECK(r.code == 0);
    CHECK_THAT(r.out, Catch::Matchers::Contains("--max-depth"));
    CHECK_THAT(r.out, Catch::Matchers::Contains("--scene"));
}

TEST_CASE("usage errors exit with code 2 and say what is wrong", "[driver]") {
    CHECK(Run({}).code == 2);
    CHECK(Run({"frobnicate"}).code == 2);
    CHECK(Run({"help", "frobnicate"}).code == 2);

    const Result badFlag = Run({"--bogus"});
    CHECK(badFlag.code == 2);
    CHECK_THAT(badFlag.err, Catch::Matchers::Contains("--bogus"));

    const Result badEmit = Run({"compile", "a.aeth", "-o", "out", "--emit", "wasm"});
    CHECK(badEmit.code == 2);
    CHECK_THAT(badEmit.err, Catch::Matchers::Contains("wasm"));

    CHECK(Run({"compile", "a.aeth", "-o", "out", "-O7"}).code == 2);
    CHECK(Run({"render", "path.aeth", "--scene", "s.xml", "-o", "x.exr", "--resolution", "12"}).code
          == 2);
    CHECK(Run({"render", "path.aeth", "-o", "x.exr"}).code == 2); // --scene is required
}

TEST_CASE("the resolution option accepts WIDTHxHEIGHT and nothing else", "[driver]") {
    const auto render = [](const char* resolution) {
        return Run(
            {"render", "p.aeth", "--scene", "s.xml", "-o", "x.exr", "--resolution", resolution});
    };
    // Accepted: what fails then is reading the (absent) integrator.
    const Result good = render("256x128");
    CHECK(good.code == 1);
    CHECK_THAT(good.err, !Catch::Matchers::Contains("WIDTHxHEIGHT"));
    for (const char* bad : {"256", "0x64", "64x", "x64", "64x064", "-64x64", "1234567x1"}) {
        INFO("--resolution " << bad);
        CHECK_THAT(render(bad).err, Catch::Matchers::Contains("WIDTHxHEIGHT"));
    }
}
