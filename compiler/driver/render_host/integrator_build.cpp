#include "driver/render_host/integrator_build.h"

#include "driver/render_host/sha256.h"
#include "driver/render_host/subprocess.h"

#include <aether/version.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <system_error>

namespace aether::driver {

namespace {

namespace fs = std::filesystem;

// Position-independent, optimised, assertions off: the plugin is loaded into aethc and runs
// the render's inner loop. Symbols it leaves undefined (the runtime's functions) are resolved
// against the renderer that loads it.
const std::vector<std::string> kFlags = {"-std=c++20", "-O2",   "-fno-math-errno",
                                         "-DNDEBUG",   "-fPIC", "-shared"};

// Each part prefixed with its length, so that no two different lists of parts hash alike.
void HashPart(Sha256& hash, std::string_view part) {
    hash.Update(std::to_string(part.size()));
    hash.Update(":");
    hash.Update(part);
}

std::string ReadFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every header under the include directory, in a fixed order: the plugin may include any of
// them, and a change to one (a struct's layout, an inline function) must not reuse an object
// compiled against the old one.
std::string HeadersDigest(const fs::path& includeDir) {
    std::error_code ec;
    if (!fs::is_regular_file(includeDir / "integrator" / "plugin.h", ec)) {
        throw std::runtime_error("the runtime headers are missing: no integrator/plugin.h in '"
                                 + includeDir.string() + "'");
    }
    std::vector<fs::path> headers;
    for (const auto& entry : fs::recursive_directory_iterator(includeDir)) {
        if (entry.is_regular_file() && entry.path().extension() == ".h") {
            headers.push_back(entry.path().lexically_relative(includeDir));
        }
    }
    std::sort(headers.begin(), headers.end());
    Sha256 hash;
    for (const fs::path& header : headers) {
        HashPart(hash, header.generic_string());
        HashPart(hash, ReadFile(includeDir / header));
    }
    return hash.HexDigest();
}

std::string CompilerName(const std::vector<std::string>& compiler) {
    std::string name;
    for (const std::string& word : compiler) {
        name += (name.empty() ? "" : " ") + word;
    }
    return name;
}

std::string CompilerVersion(const std::vector<std::string>& compiler) {
    std::vector<std::string> argv = compiler;
    argv.push_back("--version");
    const CommandResult result = RunCommand(argv);
    if (!result.started || result.exitStatus != 0) {
        throw HostError("cannot run the C++ compiler '" + CompilerName(compiler) + "'"
                        + (result.started ? "" : ": " + result.output)
                        + " (set CXX to the compiler to use)");
    }
    return result.output;
}

std::vector<std::string> CompileFlags(const IntegratorToolchain& toolchain) {
    std::vector<std::string> flags = kFlags;
    flags.push_back("-I" + toolchain.runtimeIncludeDir);
    return flags;
}

std::string CacheKey(const std::string& source, const IntegratorToolchain& toolchain) {
    Sha256 hash;
    HashPart(hash, "aether integrator object 1");
    HashPart(hash, AETHER_VERSION_STRING);
    for (const std::string& word : toolchain.compiler) {
        HashPart(hash, word);
    }
    HashPart(hash, CompilerVersion(toolchain.compiler));
    for (const std::string& flag : CompileFlags(toolchain)) {
        HashPart(hash, flag);
    }
    HashPart(hash, HeadersDigest(toolchain.runtimeIncludeDir));
    HashPart(hash, source);
    // 128 bits are plenty to tell objects apart and keep file names short.
    return hash.HexDigest().substr(0, 32);
}

// A name in the cache that no other process or call uses.
std::string TemporaryStem(const std::string& key) {
    static std::atomic<unsigned> counter{0};
    return key + ".tmp" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

std::string FirstLines(const std::string& text, int count) {
    std::istringstream in(text);
    std::string line, lines;
    for (int i = 0; i < count && std::getline(in, line); ++i) {
        lines += line + "\n";
    }
    return lines;
}

} // namespace

fs::path DefaultIntegratorCacheDir() {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    // The specification says to ignore a relative XDG_CACHE_HOME.
    if (xdg && fs::path(xdg).is_absolute()) {
        return fs::path(xdg) / "aether" / "integrators";
    }
    const char* home = std::getenv("HOME");
    if (!home || !*home) {
        throw HostError("neither XDG_CACHE_HOME nor HOME is set: no place to cache the "
                        "compiled integrator");
    }
    return fs::path(home) / ".cache" / "aether" / "integrators";
}

std::vector<std::string> IntegratorToolchain::CompilerFromEnvironment() {
    std::vector<std::string> words;
    std::istringstream in(std::getenv("CXX") ? std::getenv("CXX") : "");
    for (std::string word; in >> word;) {
        words.push_back(word);
    }
    return words.empty() ? std::vector<std::string>{"c++"} : words;
}

BuiltIntegrator BuildIntegrator(const std::string& source, const IntegratorToolchain& toolchain,
                                std::ostream* progress) {
    const std::string key = CacheKey(source, toolchain);
    const fs::path library = toolchain.cacheDir / (key + ".so");
    std::error_code ec;
    if (fs::is_regular_file(library, ec)) {
        return {library, true};
    }
    fs::create_directories(toolchain.cacheDir, ec);
    if (ec) {
        throw HostError("cannot create the integrator cache '" + toolchain.cacheDir.string()
                        + "': " + ec.message());
    }
    // The source stays beside the object as <key>.cpp, for whoever wants to read what was
    // compiled; only the object's presence makes a cache entry.
    const fs::path keptSource = toolchain.cacheDir / (key + ".cpp");
    const std::string stem = TemporaryStem(key);
    const fs::path temporarySource = toolchain.cacheDir / (stem + ".cpp");
    const fs::path temporaryLibrary = toolchain.cacheDir / (stem + ".so");
    {
        std::ofstream out(temporarySource, std::ios::binary);
        out << source;
        if (!out.flush()) {
            throw HostError("cannot write to the integrator cache '" + toolchain.cacheDir.string()
                            + "'");
        }
    }
    if (progress) {
        *progress << "compiling integrator ..." << std::endl;
    }
    std::vector<std::string> argv = toolchain.compiler;
    const std::vector<std::string> flags = CompileFlags(toolchain);
    argv.insert(argv.end(), flags.begin(), flags.end());
    argv.insert(argv.end(), {"-o", temporaryLibrary.string(), temporarySource.string()});
    const CommandResult result = RunCommand(argv);
    fs::rename(temporarySource, keptSource, ec);
    if (!result.started || result.exitStatus != 0) {
        fs::remove(temporaryLibrary, ec);
        if (!result.started) {
            throw HostError("cannot run the C++ compiler '" + CompilerName(toolchain.compiler)
                            + "': " + result.output);
        }
        throw std::runtime_error("the generated integrator does not compile ('"
                                 + CompilerName(toolchain.compiler) + "' exited with status "
                                 + std::to_string(result.exitStatus) + "); its source is kept at "
                                 + keptSource.string() + ":\n" + FirstLines(result.output, 20));
    }
    fs::rename(temporaryLibrary, library, ec);
    if (ec) {
        const std::string reason = ec.message();
        fs::remove(temporaryLibrary, ec);
        throw HostError("cannot move the compiled integrator into the cache '"
                        + toolchain.cacheDir.string() + "': " + reason);
    }
    return {library, false};
}

} // namespace aether::driver
