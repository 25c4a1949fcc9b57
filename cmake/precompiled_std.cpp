// The translation unit the precompiled standard library headers are built with; every library
// of Aether reuses them (cmake/AetherTargets.cmake).
