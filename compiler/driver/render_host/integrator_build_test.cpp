#include "driver/render_host/integrator_build.h"
#include "driver/render_host/integrator_library.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

using namespace aether::driver;
namespace fs = std::filesystem;

namespace {

std::string ReadFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string ConstantPlugin() {
    const std::string source = ReadFile(fs::path(AETHER_TEST_PLUGIN_DIR) / "constant.cpp");
    REQUIRE(!source.empty());
    return source;
}

// A toolchain with an empty cache of its own.
IntegratorToolchain FreshToolchain(const std::string& name) {
    const fs::path cache = fs::path(AETHER_TEST_CACHE_DIR) / name;
    fs::remove_all(cache);
    return {IntegratorToolchain::CompilerFromEnvironment(), AETHER_BUILD_RUNTIME_HEADERS, cache};
}

} // namespace

TEST_CASE("a plugin compiles, loads and calls a runtime function of the loading process",
          "[render_host]") {
    const BuiltIntegrator built =
        BuildIntegrator(ConstantPlugin(), FreshToolchain("loads"), nullptr);
    CHECK_FALSE(built.fromCache);
    const IntegratorLibrary library(built.library);
    const aether::rt::IntegratorPlugin& plugin = library.Plugin();
    CHECK(std::string(plugin.name) == "constant");
    REQUIRE(plugin.parameterCount == 3);
    CHECK(std::string(plugin.parameters[1].name) == "radiance");
    const double values[] = {5, 0.25, 0};
    std::string error;
    void* state = plugin.create(nullptr, values, &error);
    REQUIRE(state);
    aether::rt::Sampler sampler(aether::rt::IndependentSampler(1));
    const aether::rt::Rgb L = plugin.radiance(state, 3, 4, {3.5f, 4.5f}, &sampler, nullptr);
    CHECK(L.r == 0.25f);
    CHECK(L.g == 3);
    CHECK(L.b == 4);
    plugin.destroy(state);
}

TEST_CASE("the same source with the same toolchain is compiled once", "[render_host]") {
    const IntegratorToolchain toolchain = FreshToolchain("cached");
    const std::string source = ConstantPlugin();
    const BuiltIntegrator first = BuildIntegrator(source, toolchain, nullptr);
    const BuiltIntegrator second = BuildIntegrator(source, toolchain, nullptr);
    CHECK(second.fromCache);
    CHECK(second.library == first.library);
    // The source is kept beside its object.
    CHECK(ReadFile(fs::path(first.library).replace_extension(".cpp")) == source);
    const BuiltIntegrator other = BuildIntegrator(source + "// edited\n", toolchain, nullptr);
    CHECK_FALSE(other.fromCache);
    CHECK(other.library != first.library);
    // Nothing but the two objects and their sources: no temporary is left behind.
    CHECK(std::distance(fs::directory_iterator(toolchain.cacheDir), fs::directory_iterator()) == 4);
}

TEST_CASE("a source the compiler rejects is aethc's bug, and is kept for inspection",
          "[render_host]") {
    const IntegratorToolchain toolchain = FreshToolchain("rejected");
    try {
        BuildIntegrator("this is not C++\n", toolchain, nullptr);
        FAIL("no error");
    } catch (const HostError&) {
        FAIL("reported as the user's error");
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        CHECK(message.find("does not compile") != std::string::npos);
        const size_t at = message.find(toolchain.cacheDir.string());
        REQUIRE(at != std::string::npos);
        const std::string kept = message.substr(at, message.find(':', at) - at);
        CHECK(ReadFile(kept) == "this is not C++\n");
    }
    // A rejected source makes no cache entry.
    for (const auto& entry : fs::directory_iterator(toolchain.cacheDir)) {
        CHECK(entry.path().extension() != ".so");
    }
}

TEST_CASE("a compiler that cannot be run is the environment's error", "[render_host]") {
    IntegratorToolchain toolchain = FreshToolchain("no-compiler");
    toolchain.compiler = {"/nonexistent/c++"};
    CHECK_THROWS_AS(BuildIntegrator(ConstantPlugin(), toolchain, nullptr), HostError);
}

TEST_CASE("a plugin of another ABI version is refused", "[render_host]") {
    std::string source = ConstantPlugin();
    const std::string abi = "kIntegratorAbiVersion, \"constant\"";
    const size_t at = source.find(abi);
    REQUIRE(at != std::string::npos);
    source.replace(at, abi.size(), "kIntegratorAbiVersion + 1, \"constant\"");
    const BuiltIntegrator built = BuildIntegrator(source, FreshToolchain("abi"), nullptr);
    CHECK_THROWS_WITH(IntegratorLibrary(built.library), Catch::Contains("ABI version"));
}

namespace {

// Sets an environment variable until the end of the scope.
class ScopedEnvironment {
public:
    ScopedEnvironment(const char* name, const char* value) : name_(name) {
        const char* old = std::getenv(name);
        if (old) {
            saved_ = old;
        }
        setenv(name, value, 1);
    }
    ~ScopedEnvironment() {
        if (saved_) {
            setenv(name_, saved_->c_str(), 1);
        } else {
            unsetenv(name_);
        }
    }

private:
    const char* name_;
    std::optional<std::string> saved_;
};

} // namespace

TEST_CASE("the cache follows XDG_CACHE_HOME, else HOME", "[render_host]") {
    ScopedEnvironment home("HOME", "/home/someone");
    ScopedEnvironment xdg("XDG_CACHE_HOME", "/somewhere/cache");
    CHECK(DefaultIntegratorCacheDir() == fs::path("/somewhere/cache/aether/integrators"));
    // A relative XDG_CACHE_HOME is ignored, as the specification says.
    ScopedEnvironment relative("XDG_CACHE_HOME", "relative");
    CHECK(DefaultIntegratorCacheDir() == fs::path("/home/someone/.cache/aether/integrators"));
}
