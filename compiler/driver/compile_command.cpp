#include "codegen/cpp/cpp_emitter.h"
#include "codegen/integrator/integrator_emitter.h"
#include "driver/command.h"
#include "driver/module_search_path.h"
#include "driver/output_file.h"
#include "driver/terminal.h"
#include "frontend/diagnostic_printer.h"
#include "lower/integrator_lowering.h"
#include "lower/pipeline.h"
#include "lower/strategy_derivation.h"
#include "sema/check.h"
#include "sema/module_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

namespace aether::driver {

namespace {

namespace fs = std::filesystem;

// A C++ identifier from a file stem: letters, digits and '_', not starting with a digit.
std::string Identifier(const std::string& stem) {
    std::string s;
    for (const char c : stem) {
        s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    }
    return s.empty() || std::isdigit(static_cast<unsigned char>(s[0])) ? "m_" + s : s;
}

// Make syntax: "target target: prerequisite ...", spaces escaped.
std::string Depfile(const std::vector<std::string>& targets, const sema::Program& program) {
    const auto escape = [](const std::string& path) {
        std::string s;
        for (const char c : path) {
            s += c == ' ' ? std::string("\\ ") : std::string(1, c);
        }
        return s;
    };
    std::string d;
    for (const std::string& t : targets) {
        d += (d.empty() ? "" : " ") + escape(t);
    }
    d += ":";
    for (const auto& m : program.modules) {
        d += " \\\n  " + escape(m->file->Name());
    }
    return d + "\n";
}

} // namespace

ExitCode RunCompile(const CompileOptions& opts, std::ostream& out, std::ostream& err) {
    if (opts.printPasses) {
        for (const lower::Pass& pass : lower::Passes()) {
            out << pass.name << std::string(20 - std::min<size_t>(pass.name.size(), 19), ' ')
                << (pass.subject == lower::PassSubject::Integrator ? "integrator  "
                                                                   : "strategy    ")
                << pass.description << "\n";
        }
        return ExitCode::Success;
    }
    // Command-line mistakes, as CLI11 reports its own (exit code 2): the files and -o are
    // required unless --print-passes is given, which CLI11 cannot say.
    const auto usage = [&](const std::string& message) {
        err << "aethc: error: " << message << "\nRun 'aethc help compile' for usage.\n";
        return ExitCode::Usage;
    };
    if (opts.files.empty()) {
        return usage("files is required");
    }
    if (opts.outputDir.empty()) {
        return usage("-o is required");
    }
    if (!opts.dumpAfter.empty() && !lower::FindPass(opts.dumpAfter)) {
        std::string names;
        for (const lower::Pass& pass : lower::Passes()) {
            names += (names.empty() ? "" : ", ") + std::string(pass.name);
        }
        return usage("--dump-after: no pass '" + opts.dumpAfter + "' (the passes: " + names + ")");
    }
    frontend::SourceManager sources;
    frontend::DiagnosticEngine diags;
    auto finish = [&](ExitCode code) {
        frontend::PrintText(diags.Diagnostics(), sources, {UseColorOnStderr()}, err);
        return code;
    };
    if (opts.emit == "llvm") {
        return NotImplemented("compile --emit llvm", err);
    }
    const sema::LoadOptions load{ModuleSearchPath(opts.includeDirs), {}, true, {}};
    const sema::Program program = sema::LoadProgram(opts.files, load, sources, diags);
    const sema::Semantics semantics = sema::CheckProgram(program, diags);
    if (diags.ErrorCount() > 0) {
        return finish(ExitCode::UserError);
    }
    const lower::PipelineOptions pipeline{opts.dumpAfter, &out};
    const codegen::cpp::Precision precision =
        opts.precision == "f64" ? codegen::cpp::Precision::F64 : codegen::cpp::Precision::F32;
    const symbolic::GuardTolerance tolerance = precision == codegen::cpp::Precision::F64
                                                   ? symbolic::GuardTolerance::Double()
                                                   : symbolic::GuardTolerance::Float();
    symbolic::Context ctx;
    lower::SourceMap map;
    std::vector<codegen::cpp::ModuleKernels> modules;
    std::map<std::string, std::string> stems;                 // generated file stem -> its module
    std::vector<std::pair<std::string, std::string>> plugins; // file name, integrator source
    for (std::size_t i = 0; i < program.rootCount; ++i) {
        const sema::LoadedModule& module = *program.modules[i];
        const std::string stem = fs::path(module.file->Name()).stem().string();
        if (auto [it, fresh] = stems.emplace(stem, module.file->Name()); !fresh) {
            diags.ReportGlobal(frontend::DiagnosticKind::OutputNameClash,
                               "'" + module.file->Name() + "' and '" + it->second
                                   + "' would both generate " + stem + ".h and " + stem + ".cpp");
            continue;
        }
        codegen::cpp::ModuleKernels kernels;
        kernels.source = module.file->Name();
        kernels.fileStem = stem;
        kernels.cppNamespace =
            opts.cppNamespace.empty() ? "aeth::" + Identifier(stem) : opts.cppNamespace;
        for (const auto& item : module.ast.items) {
            const auto* strategy = item->As<frontend::StrategyItem>();
            if (!strategy) {
                continue;
            }
            if (auto k =
                    lower::DeriveKernel(*strategy, module, semantics, ctx, map, diags, tolerance)) {
                kernels.strategies.push_back(std::move(*k));
            }
        }
        modules.push_back(std::move(kernels));
        if (lower::DefinesIntegrator(module)) {
            if (auto integrator =
                    lower::RunIntegratorPasses(program, module, semantics, "", diags, pipeline)) {
                plugins.emplace_back(stem + ".integrator.cpp",
                                     codegen::EmitIntegratorPlugin(*integrator));
            }
        }
    }
    if (diags.ErrorCount() > 0) {
        return finish(ExitCode::UserError);
    }
    std::error_code ec;
    fs::create_directories(opts.outputDir, ec);
    if (ec) {
        diags.ReportGlobal(frontend::DiagnosticKind::CannotWriteFile,
                           "cannot create output directory '" + opts.outputDir
                               + "': " + ec.message());
        return finish(ExitCode::UserError);
    }
    std::vector<std::string> written;
    for (const codegen::cpp::ModuleKernels& m : modules) {
        const codegen::cpp::CppFiles files = codegen::cpp::EmitCpp(m, precision);
        for (const auto& [name, content] :
             {std::pair{m.fileStem + ".h", &files.header}, {m.fileStem + ".cpp", &files.source}}) {
            const std::string path = (fs::path(opts.outputDir) / name).string();
            if (const auto failure = WriteFileAtomically(path, *content)) {
                diags.ReportGlobal(frontend::DiagnosticKind::CannotWriteFile,
                                   "cannot write '" + path + "': " + *failure);
                return finish(ExitCode::UserError);
            }
            written.push_back(path);
        }
    }
    for (const auto& [name, content] : plugins) {
        const std::string path = (fs::path(opts.outputDir) / name).string();
        if (const auto failure = WriteFileAtomically(path, content)) {
            diags.ReportGlobal(frontend::DiagnosticKind::CannotWriteFile,
                               "cannot write '" + path + "': " + *failure);
            return finish(ExitCode::UserError);
        }
        written.push_back(path);
    }
    if (!opts.depfile.empty()) {
        if (const auto failure = WriteFileAtomically(opts.depfile, Depfile(written, program))) {
            diags.ReportGlobal(frontend::DiagnosticKind::CannotWriteFile,
                               "cannot write '" + opts.depfile + "': " + *failure);
            return finish(ExitCode::UserError);
        }
    }
    return finish(ExitCode::Success);
}

} // namespace aether::driver
