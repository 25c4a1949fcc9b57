aether_add_library(aether_sema
    SOURCES declarations.cpp
    DEPENDS aether_frontend)
