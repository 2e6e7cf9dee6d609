#include "core/util/HugePageMalloc.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace ves {

namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb=1";

// "always" or "madvise" are selected: malloc's madvise(MADV_HUGEPAGE) then takes effect.
bool kernelOffersHugePages()
{
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string modes;
    std::getline(in, modes);
    return modes.find("[always]") != std::string::npos || modes.find("[madvise]") != std::string::npos;
}

} // namespace

void reexecWithHugePageMalloc(char** argv)
{
    if (std::getenv("VESALIUS_NO_HUGE_PAGES"))
        return;
    const char* current = std::getenv("GLIBC_TUNABLES");
    const std::string tunables = current ? current : "";
    if (tunables.find("glibc.malloc.hugetlb") != std::string::npos || !kernelOffersHugePages())
        return;
    const std::string value = tunables.empty() ? kTunable : tunables + ":" + kTunable;
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
        return;
    execv("/proc/self/exe", argv);
    // Still here: the re-execution failed; go on with ordinary pages, and do not try again in children.
    if (current)
        setenv("GLIBC_TUNABLES", current, 1);
    else
        unsetenv("GLIBC_TUNABLES");
    setenv("VESALIUS_NO_HUGE_PAGES", "1", 1);
}

} // namespace ves
