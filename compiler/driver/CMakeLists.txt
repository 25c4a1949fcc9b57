add_subdirectory(render_host)

aether_add_library(aether_driver
    SOURCES
        driver.cpp
        internal_error.cpp
        install_layout.cpp
        module_search_path.cpp
        terminal.cpp
        not_implemented.cpp
        check_command.cpp
        compile_command.cpp
        output_file.cpp
        explain_command.cpp
        explanation.cpp
        lsp_command.cpp
        lsp/document_analysis.cpp
        lsp/json_rpc.cpp
        lsp/positions.cpp
        lsp/server.cpp
        lsp/uri.cpp
        render_command.cpp
        render_module.cpp
    DEPENDS
        aether_frontend
        aether_sema
        aether_lower
        aether_codegen_cpp
        aether_codegen_integrator
        aether_codegen_llvm
        aether_version
        CLI11::CLI11
        nlohmann_json::nlohmann_json
        ${CMAKE_DL_LIBS})

# What aethc uses from the source and build trees, and where an installation puts the same
# (relative to its prefix; cmake/AetherInstall.cmake installs them there).
include(GNUInstallDirs)
target_compile_definitions(aether_driver PRIVATE
    AETHER_STDLIB_PARENT_DIR="${PROJECT_SOURCE_DIR}"
    AETHER_BUILD_RUNTIME_HEADERS="${PROJECT_SOURCE_DIR}/runtime"
    AETHER_BUILD_RENDER_MODULE="$<TARGET_FILE:aether_render>"
    AETHER_INSTALLED_RUNTIME_HEADERS="${CMAKE_INSTALL_INCLUDEDIR}/aether"
    AETHER_INSTALLED_RENDER_MODULE="${CMAKE_INSTALL_LIBDIR}/aether/aether_render.so")

add_executable(aethc main.cpp)
target_link_libraries(aethc PRIVATE aether_driver aether_warnings)
# aethc loads the renderer at run time (render_module.cpp): it must be built with aethc.
add_dependencies(aethc aether_render)

aether_add_unit_tests(aether_driver_tests
    SOURCES
        driver_test.cpp
        internal_error_test.cpp
    DEPENDS aether_driver)
