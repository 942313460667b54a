// The translation unit that builds the test programs' precompiled Catch2 header
// (cmake/CpsdriveTesting.cmake, cpsdrive_catch_pch); it has nothing of its own.
