// Whole renders with the path tracer aethc generates from examples/integrators/path.aeth
// against the same estimator written by hand (hand_written_path.cpp), in one process, through
// the runtime's render loop. Repetitions alternate which of the two goes first, since this
// machine's clock drifts within seconds; the report is medians, the ratio generated / hand-
// written, the relMSE between the two images (both unbiased: small at equal spp) and, with
// --reference, each image's relMSE against a reference render. The generated integrator is
// called through its plugin table, as `aethc render` calls it.
//
//   bench_path_tracer [--scene FILE] [--resolution WxH] [--spp N] [--max-depth D]
//                     [--threads 1,2] [--repetitions R] [--sampler sobol|independent]
//                     [--integrators generated,hand-written] [--reference REF.exr]
//                     [--write DIR] [--rays] [--fast-traversal]
//
// Defaults: the Cornell box at 128 x 128, 64 spp, the scene's max_depth, threads 1 and 2, 5
// repetitions, the independent sampler (the one `aethc render` and Mitsuba's scenes use). --write
// DIR writes DIR/<integrator>-<threads>t.exr of the last repetition;
// --rays counts the rays per sample of the hand-written tracer (one extra render) and prints
// the samples/s that each measured rate of rays would allow; --fast-traversal builds the scene
// for Embree's fast traversal (rt::Traversal::Fast, as Mitsuba 3 does) instead of the robust
// one. Lines starting with "result"
// are for scripts (benchmarks/mitsuba_path_tracer.py reads them).
#include "film/image_io.h"
#include "hand_written_path.h"
#include "integrator/plugin.h"
#include "integrator/render_scene.h"
#include "render/render_loop.h"
#include "scene/node_reader.h"
#include "scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

extern "C" const aether::rt::IntegratorPlugin* aether_integrator_plugin();

namespace {

using namespace aether;

struct Options {
    std::string scene = AETHER_EXAMPLE_SCENES_DIR "/cornell-box/scene.xml";
    int width = 128, height = 128;
    int spp = 64;
    int maxDepth = -2; // -2: the scene's own
    std::vector<int> threads = {1, 2};
    int repetitions = 5;
    rt::SamplerType sampler = rt::SamplerType::Independent; // what `aethc render` uses
    std::vector<std::string> integrators = {"generated", "hand-written"};
    std::string reference, write;
    bool rays = false;
    rt::Traversal traversal = rt::Traversal::Robust;
};

[[noreturn]] void Usage(const std::string& message) {
    std::fprintf(stderr, "bench_path_tracer: %s\n", message.c_str());
    std::exit(2);
}

std::vector<std::string> Split(std::string_view s) {
    std::vector<std::string> parts;
    size_t start = 0;
    while (start <= s.size()) {
        const size_t comma = std::min(s.find(',', start), s.size());
        parts.emplace_back(s.substr(start, comma - start));
        start = comma + 1;
    }
    return parts;
}

Options Parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                Usage(arg + " needs a value");
            }
            return argv[++i];
        };
        if (arg == "--scene") {
            o.scene = value();
        } else if (arg == "--resolution") {
            const std::string v = value();
            if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width <= 0
                || o.height <= 0) {
                Usage("--resolution takes WxH");
            }
        } else if (arg == "--spp") {
            o.spp = std::atoi(value().c_str());
        } else if (arg == "--max-depth") {
            o.maxDepth = std::atoi(value().c_str());
        } else if (arg == "--threads") {
            o.threads.clear();
            for (const std::string& t : Split(value())) {
                o.threads.push_back(std::atoi(t.c_str()));
            }
        } else if (arg == "--repetitions") {
            o.repetitions = std::atoi(value().c_str());
        } else if (arg == "--sampler") {
            const std::string v = value();
            if (v != "sobol" && v != "independent") {
                Usage("--sampler takes sobol or independent");
            }
            o.sampler = v == "sobol" ? rt::SamplerType::Sobol : rt::SamplerType::Independent;
        } else if (arg == "--integrators") {
            o.integrators = Split(value());
            for (const std::string& name : o.integrators) {
                if (name != "generated" && name != "hand-written") {
                    Usage("unknown integrator '" + name + "'");
                }
            }
        } else if (arg == "--reference") {
            o.reference = value();
        } else if (arg == "--write") {
            o.write = value();
        } else if (arg == "--rays") {
            o.rays = true;
        } else if (arg == "--fast-traversal") {
            o.traversal = rt::Traversal::Fast;
        } else {
            Usage("unknown option '" + arg + "'");
        }
    }
    if (o.spp <= 0 || o.repetitions <= 0 || o.threads.empty()) {
        Usage("--spp, --repetitions and --threads must be positive");
    }
    return o;
}

// The scene's integrator max_depth (Mitsuba's default, -1, without one).
int SceneMaxDepth(const rt::SceneDescription& scene) {
    if (!scene.integrator.node) {
        return -1;
    }
    std::vector<std::string> warnings;
    rt::NodeReader reader(*scene.integrator.node, warnings);
    return rt::ReadMaxDepth(reader);
}

// The generated integrator, created through its plugin table as the render host does.
class GeneratedIntegrator {
public:
    GeneratedIntegrator(const rt::RenderScene& scene, int maxDepth)
        : plugin_(aether_integrator_plugin()) {
        if (plugin_->abiVersion != rt::kIntegratorAbiVersion) {
            throw std::runtime_error("plugin ABI version mismatch");
        }
        std::vector<double> values;
        for (int i = 0; i < plugin_->parameterCount; ++i) {
            const rt::IntegratorParameterInfo& p = plugin_->parameters[i];
            values.push_back(std::string_view(p.name) == "max_depth" ? maxDepth : p.defaultValue);
        }
        std::string error;
        state_ = plugin_->create(&scene, values.data(), &error);
        if (!state_) {
            throw std::runtime_error("the generated integrator cannot render the scene: " + error);
        }
    }
    ~GeneratedIntegrator() { plugin_->destroy(state_); }
    GeneratedIntegrator(const GeneratedIntegrator&) = delete;
    GeneratedIntegrator& operator=(const GeneratedIntegrator&) = delete;

    rt::Rgb operator()(int x, int y, rt::Vec2f pFilm, rt::Sampler& sampler) const {
        return plugin_->radiance(state_, x, y, pFilm, &sampler, nullptr);
    }

private:
    const rt::IntegratorPlugin* plugin_;
    void* state_ = nullptr;
};

struct Run {
    rt::Image image;
    double seconds = 0, cpuSeconds = 0;
    uint64_t samples = 0;
};

// The process's CPU time: on a machine other work shares, samples per CPU-second move less
// than samples per wall-clock second.
double CpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// mean((a - b)² / (b² + 0.01)) over pixel-channels, as tests/render/image_test.py.
double RelMse(const rt::Image& a, const rt::Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels < 3 || b.channels < 3) {
        throw std::runtime_error("relMSE of images of different sizes");
    }
    double sum = 0;
    const size_t pixels = static_cast<size_t>(a.width) * a.height;
    for (size_t i = 0; i < pixels; ++i) {
        for (size_t c = 0; c < 3; ++c) {
            const double x = a.pixels[i * a.channels + c], y = b.pixels[i * b.channels + c];
            sum += (x - y) * (x - y) / (y * y + 0.01);
        }
    }
    return sum / static_cast<double>(pixels * 3);
}

int Main(const Options& o) {
    rt::SceneDescription description = rt::LoadSceneDescription(o.scene);
    const int maxDepth = o.maxDepth == -2 ? SceneMaxDepth(description) : o.maxDepth;
    if (description.sensors.empty()) {
        throw std::runtime_error(o.scene + ": no sensor");
    }
    description.sensors[0].film.width = o.width;
    description.sensors[0].film.height = o.height;
    const std::unique_ptr<rt::RenderScene> scene =
        rt::BuildRenderScene(std::move(description), o.traversal);
    const GeneratedIntegrator generated(*scene, maxDepth);

    const auto render = [&](const std::string& integrator, int threads, int spp) {
        rt::RenderOptions options;
        options.width = o.width;
        options.height = o.height;
        options.samplesPerPixel = spp;
        options.threads = threads;
        options.sampler = o.sampler;
        std::ostringstream log;
        rt::RenderStats stats;
        Run run;
        const double cpu = CpuSeconds();
        if (integrator == "generated") {
            run.image = rt::Render(
                options,
                [&](int x, int y, rt::Vec2f pFilm, rt::Sampler& sampler) {
                    return generated(x, y, pFilm, sampler);
                },
                log, &stats);
        } else {
            run.image = rt::Render(
                options,
                [&](int x, int y, rt::Vec2f pFilm, rt::Sampler& sampler) {
                    return bench::HandWrittenPathRadiance(*scene, maxDepth, pFilm, x, y, sampler);
                },
                log, &stats);
        }
        run.cpuSeconds = CpuSeconds() - cpu;
        run.seconds = stats.seconds;
        run.samples = stats.samples;
        return run;
    };

    std::printf("%s: %dx%d, %d spp, max depth %d, %s sampler, %d repetitions alternating\n",
                o.scene.c_str(), o.width, o.height, o.spp, maxDepth,
                o.sampler == rt::SamplerType::Sobol ? "sobol" : "independent", o.repetitions);
    if (o.rays) {
        const bench::RayCounts counts =
            bench::CountHandWrittenPathRays(*scene, maxDepth, o.width, o.height, o.spp);
        std::printf("rays per sample (hand-written): %.3f closest-hit + %.3f shadow = %.3f\n",
                    counts.PerSample(counts.closest), counts.PerSample(counts.shadow),
                    counts.PerSample(counts.closest + counts.shadow));
        std::printf("result rays_per_sample %.4f\n",
                    counts.PerSample(counts.closest + counts.shadow));
    }
    rt::Image referenceImage;
    if (!o.reference.empty()) {
        referenceImage = rt::ReadImage(o.reference);
    }
    const size_t n = o.integrators.size();
    for (int threads : o.threads) {
        // Per integrator and repetition: samples per wall-clock second and per CPU-second.
        std::vector<std::vector<double>> rates(n), cpuRates(n);
        std::vector<double> ratios, cpuRatios;
        std::vector<Run> last(n);
        // A warm-up render each, untimed: first-touch page faults, thread start-up.
        for (const std::string& integrator : o.integrators) {
            render(integrator, threads, 1);
        }
        for (int r = 0; r < o.repetitions; ++r) {
            for (size_t k = 0; k < n; ++k) {
                // Odd repetitions run the integrators in reverse order.
                const size_t i = r % 2 ? n - 1 - k : k;
                last[i] = render(o.integrators[i], threads, o.spp);
                const auto samples = static_cast<double>(last[i].samples);
                rates[i].push_back(samples / last[i].seconds);
                cpuRates[i].push_back(samples / last[i].cpuSeconds);
            }
            if (n == 2) {
                ratios.push_back(rates[0].back() / rates[1].back());
                cpuRatios.push_back(cpuRates[0].back() / cpuRates[1].back());
            }
        }
        for (size_t i = 0; i < n; ++i) {
            const double median = Median(rates[i]);
            std::printf("threads %d: %-12s %.4f M samples/s (median of %d; %.3f s per render), "
                        "%.4f M samples per CPU-s; runs (M/s):",
                        threads, o.integrators[i].c_str(), median * 1e-6, o.repetitions,
                        static_cast<double>(last[i].samples) / median, Median(cpuRates[i]) * 1e-6);
            for (double rate : rates[i]) {
                std::printf(" %.4f", rate * 1e-6);
            }
            std::printf("\nresult %s threads %d samples_per_s %.6e seconds %.6f "
                        "samples_per_cpu_s %.6e\n",
                        o.integrators[i].c_str(), threads, median,
                        static_cast<double>(last[i].samples) / median, Median(cpuRates[i]));
            if (!o.reference.empty()) {
                const double e = RelMse(last[i].image, referenceImage);
                std::printf("threads %d: %-12s relMSE against the reference %.5f at %d spp\n",
                            threads, o.integrators[i].c_str(), e, o.spp);
                std::printf("result %s threads %d relmse %.6e\n", o.integrators[i].c_str(), threads,
                            e);
            }
            if (!o.write.empty()) {
                std::filesystem::create_directories(o.write);
                rt::WriteImage(o.write + "/" + o.integrators[i] + "-" + std::to_string(threads)
                                   + "t.exr",
                               last[i].image);
            }
        }
        if (n == 2) {
            std::printf("threads %d: %s / %s = %.3f (median of per-repetition ratios; ratio "
                        "of medians %.3f; per CPU-s %.3f)\n",
                        threads, o.integrators[0].c_str(), o.integrators[1].c_str(), Median(ratios),
                        Median(rates[0]) / Median(rates[1]), Median(cpuRatios));
            std::printf("result ratio threads %d %.4f cpu %.4f\n", threads, Median(ratios),
                        Median(cpuRatios));
            std::printf("threads %d: relMSE(%s, %s) = %.5f at %d spp\n", threads,
                        o.integrators[0].c_str(), o.integrators[1].c_str(),
                        RelMse(last[0].image, last[1].image), o.spp);
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return Main(Parse(argc, argv));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_path_tracer: %s\n", e.what());
        return 1;
    }
}
