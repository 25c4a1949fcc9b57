# The C++ backend: strategies (as symbolic forms) to one header and one source per module.
aether_add_library(aether_codegen_cpp
    SOURCES
        cpp_keywords.cpp
        scalarize.cpp
        expression_emitter.cpp
        spelling.cpp
        sample_emitter.cpp
        pdf_emitter.cpp
        invert_emitter.cpp
        cpp_emitter.cpp
    DEPENDS aether_lower aether_symbolic)

aether_add_unit_tests(aether_codegen_cpp_tests
    SOURCES expression_emitter_test.cpp
    DEPENDS aether_codegen_cpp)
