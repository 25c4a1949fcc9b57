# The integrator backend: integrators (syntax trees checked by sema) to plugin C++ source.
aether_add_library(aether_codegen_integrator
    SOURCES
        cpp_names.cpp
        path_form.cpp
        runtime_strategies.cpp
        integrator_emitter.cpp
    DEPENDS aether_frontend aether_sema aether_codegen_cpp)

aether_add_unit_tests(aether_codegen_integrator_tests
    SOURCES path_form_test.cpp
    DEPENDS aether_codegen_integrator)
