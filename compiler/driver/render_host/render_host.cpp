#include "driver/render_host/render_host.h"

#include "driver/exit_code.h"
#include "driver/render_host/host_error.h"
#include "driver/render_host/integrator_build.h"
#include "driver/render_host/integrator_library.h"
#include "driver/render_host/integrator_parameters.h"
#include "driver/render_host/interrupt.h"
#include "film/image_io.h"
#include "integrator/path.h"
#include "integrator/render_scene.h"
#include "render/render_loop.h"
#include "scene/scene_error.h"
#include "scene/scene_loader.h"

#include <unistd.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <system_error>

namespace aether::driver {

namespace {

namespace fs = std::filesystem;

// A render that runs for minutes must not fail at the end for want of a directory.
void CheckOutputDirectories(const std::vector<std::string>& outputs) {
    for (const std::string& output : outputs) {
        const fs::path parent = fs::path(output).parent_path();
        std::error_code ec;
        if (!parent.empty() && !fs::is_directory(parent, ec)) {
            throw HostError("cannot write '" + output + "': no directory '" + parent.string()
                            + "'");
        }
    }
}

void PrintWarnings(std::vector<std::string>& warnings, std::ostream& err) {
    for (const std::string& w : warnings) {
        err << w << "\n";
    }
    warnings.clear();
}

rt::SamplerType SamplerOf(const rt::SensorDesc& sensor) {
    // The scene loader accepts Mitsuba's independent sampler only.
    if (sensor.sampler.type != "independent") {
        throw HostError("unsupported sampler '" + sensor.sampler.type + "'");
    }
    return rt::SamplerType::Independent;
}

// The integrator's state for one render, destroyed by the plugin that made it.
using IntegratorState = std::unique_ptr<void, void (*)(void*)>;

IntegratorState CreateState(const rt::IntegratorPlugin& plugin, const rt::RenderScene& scene,
                            const std::vector<double>& values) {
    std::string error;
    void* state = plugin.create(&scene, values.data(), &error);
    if (!state) {
        throw HostError("the integrator '" + std::string(plugin.name) + "' cannot render "
                        + scene.description.file + ": " + error);
    }
    return {state, plugin.destroy};
}

void WriteImages(const std::vector<std::string>& outputs, const rt::Image& image) {
    for (const std::string& output : outputs) {
        rt::WriteImage(output, image);
    }
}

int Render(const RenderRequest& request, std::ostream& err) {
    CheckOutputDirectories(request.outputs);
    rt::SceneDescription description = rt::LoadSceneDescription(request.scene);
    PrintWarnings(description.warnings, err);
    if (description.sensors.empty()) {
        throw rt::SceneError({description.file, 0}, "the scene has no <sensor> to render from");
    }
    rt::SensorDesc& sensor = description.sensors.front();
    if (request.width > 0) {
        sensor.film.width = request.width;
        sensor.film.height = request.height;
    }
    rt::RenderOptions options;
    options.samplesPerPixel = request.spp.value_or(sensor.sampler.sampleCount);
    options.sampler = SamplerOf(sensor);
    options.seed = request.seed.value_or(static_cast<uint64_t>(sensor.sampler.seed));
    options.threads = request.threads;
    options.progress = rt::RenderOptions::ProgressDefault();
    // What the integrator's parameters are read from, once the integrator says which it has.
    const rt::IntegratorDesc integrator = description.integrator;
    const std::unique_ptr<rt::RenderScene> scene =
        rt::BuildRenderScene(std::move(description),
                             request.fastTraversal ? rt::Traversal::Fast : rt::Traversal::Robust);
    options.width = scene->width;
    options.height = scene->height;

    const std::optional<std::string> source = request.pluginSource();
    if (!source) {
        return ToInt(ExitCode::UserError);
    }
    IntegratorToolchain toolchain{request.compiler, request.runtimeIncludeDir, request.cacheDir};
    if (toolchain.compiler.empty()) {
        toolchain.compiler = IntegratorToolchain::CompilerFromEnvironment();
    }
    if (toolchain.cacheDir.empty()) {
        toolchain.cacheDir = DefaultIntegratorCacheDir();
    }
    const BuiltIntegrator built =
        BuildIntegrator(*source, toolchain, isatty(STDERR_FILENO) ? &err : nullptr);
    const IntegratorLibrary library(built.library);
    const rt::IntegratorPlugin& plugin = library.Plugin();
    std::vector<std::string> warnings;
    const std::vector<double> values =
        ReadIntegratorParameters(plugin, integrator, request.maxDepth, warnings);
    PrintWarnings(warnings, err);
    const IntegratorState state = CreateState(plugin, *scene, values);

    rt::RenderStats stats;
    rt::Image image, standardError;
    CheckOutputDirectories(request.stderrOutputs);
    if (!request.stderrOutputs.empty()) {
        options.standardError = &standardError;
    }
    // The first error of the integrator program stops the render; it is reported once.
    std::atomic<bool> failed{false};
    std::mutex failureMutex;
    std::string failure;
    std::unique_ptr<rt::RecordFilm> records;
    {
        const InterruptScope interrupt;
        options.cancel = &InterruptScope::Flag();
        options.failed = &failed;
        // film.record goes to a film of its own, added to the image at the end.
        if (plugin.records) {
            records = std::make_unique<rt::RecordFilm>(options.width, options.height);
        }
        const rt::RenderControl control{&InterruptScope::Flag(), records.get()};
        image = rt::Render(
            options,
            [&](int x, int y, rt::Vec2f pFilm, rt::Sampler& sampler) {
                try {
                    return plugin.radiance(state.get(), x, y, pFilm, &sampler, &control);
                } catch (const rt::RenderInterrupted&) {
                    return rt::Rgb(0); // the render loop sees the interrupt itself
                } catch (const rt::IntegratorError& e) {
                    const std::lock_guard lock(failureMutex);
                    if (!failed.exchange(true)) {
                        failure = e.what();
                    }
                    return rt::Rgb(0);
                }
            },
            err, &stats);
    }
    if (failed) {
        err << failure << "\naethc: the integrator failed: no image written\n";
        return ToInt(ExitCode::UserError);
    }
    // Recorded contributions over the samples per pixel (an interrupted render's by the samples
    // it asked for, so its partial image is darker where records are).
    if (records) {
        records->AddTo(image, options.standardError, options.samplesPerPixel);
    }
    if (!stats.cancelled) {
        WriteImages(request.outputs, image);
        WriteImages(request.stderrOutputs, standardError);
        return ToInt(ExitCode::Success);
    }
    if (!request.savePartial) {
        err << "aethc: interrupted: no image written (--save-partial writes what was rendered)\n";
        return ToInt(ExitCode::Interrupted);
    }
    WriteImages(request.outputs, image);
    WriteImages(request.stderrOutputs, standardError);
    err << "aethc: interrupted: wrote the partial image\n";
    return ToInt(ExitCode::Interrupted);
}

} // namespace

int RunRender(const RenderRequest& request, std::ostream& err) {
    try {
        return Render(request, err);
    } catch (const rt::SceneError& e) {
        err << e.what() << "\n";
    } catch (const HostError& e) {
        err << "aethc: error: " << e.what() << "\n";
    }
    return ToInt(ExitCode::UserError);
}

} // namespace aether::driver
