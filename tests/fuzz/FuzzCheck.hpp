#pragma once
// Shared by the fuzz targets: a broken invariant prints what broke and aborts, so libFuzzer
// reports it as a crash and keeps the input.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace ves::fuzz {

[[noreturn]] inline void invariantBroken(const std::string& what)
{
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what.c_str());
    std::abort();
}

inline void require(bool condition, const std::string& what)
{
    if (!condition)
        invariantBroken(what);
}

} // namespace ves::fuzz
