#pragma once
// Shared by the fuzz targets: a broken invariant prints what broke and aborts, so libFuzzer
// reports it as a crash and keeps the input.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace ves::fuzz {

[[noreturn]] inline void invariantBroken(const std::string& what)
{
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what.c_str());
    std::abort();
}

// Readers reject bad input with a LoadError only: any other exception (a library's own error
// escaping, std::out_of_range, ...) means a path the reader did not validate.
[[noreturn]] inline void rejectedWithoutLoadError(const std::exception& e)
{
    invariantBroken(std::string("rejected with an exception other than LoadError: ") + e.what());
}

inline void require(bool condition, const std::string& what)
{
    if (!condition)
        invariantBroken(what);
}

} // namespace ves::fuzz
