# The integrator backend: integrator IR (lower/integrator_ir.h) to plugin C++ source.
aether_add_library(aether_codegen_integrator
    SOURCES
        cpp_names.cpp
        integrator_emitter.cpp
        combine_emitter.cpp
        plugin_emitter.cpp
        vertex_strategy_emitter.cpp
    DEPENDS aether_language aether_lower aether_codegen_cpp)
