aether_add_library(aether_sema
    SOURCES
        builtins.cpp
        check.cpp
        declarations.cpp
        module_loader.cpp
        resolver.cpp
    DEPENDS aether_frontend)
