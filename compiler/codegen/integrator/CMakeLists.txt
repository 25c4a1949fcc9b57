# The integrator backend: integrators (syntax trees checked by sema) to plugin C++ source.
aether_add_library(aether_codegen_integrator
    SOURCES
        cpp_names.cpp
        path_form.cpp
        runtime_strategies.cpp
        integrator_emitter.cpp
    DEPENDS aether_frontend aether_sema aether_codegen_cpp)
