# The language's built-in names, one table (builtins.def) that every component reads.
aether_add_library(aether_language
    SOURCES builtins.cpp runtime_interface.cpp)
