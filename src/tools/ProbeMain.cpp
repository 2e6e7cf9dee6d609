// vesalius-probe: loads a data set in a process of its own and reports whether it could, so that
// the application never runs a reader on an unknown file first: a file that slips past
// our validators and crashes a reader takes this process down, not the window and its scene.
//   vesalius-probe --ct PATH [--labels PATH] [--anatomy FILE] [--classes FILE] [--tf FILE]
// Exit 0: loaded (a summary on stdout); exit 1: a load error (on stderr, the line
// "vesalius-probe: load error:" and then the message, so that what the readers printed before it
// stays out of the message; core/io/DatasetProbe reads it); exit 2: bad arguments; killed by a
// signal: the reader crashed. The window, vesalius-render and vesalius-bench run it through
// core/io/DatasetProbe before they load a data set themselves.
// For tests only: VES_PROBE_CRASH_FOR_TESTS=1 makes it abort() before loading.
#include <clocale>
#include <cstdlib>
#include <iostream>
#include <string>

#include "core/io/Dataset.hpp"
#include "core/util/HugePageMalloc.hpp"

int main(int argc, char** argv)
{
    ves::reexecWithHugePageMalloc(argv);
    std::setlocale(LC_NUMERIC, "C");
    ves::DatasetSpec spec;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i + 1 >= argc) {
            std::cerr << "vesalius-probe: " << arg << " needs a value\n";
            return 2;
        }
        const std::string value = argv[++i];
        if (arg == "--ct")
            spec.ct = value;
        else if (arg == "--labels")
            spec.labels = value;
        else if (arg == "--anatomy")
            spec.anatomy = value;
        else if (arg == "--classes")
            spec.classes = value;
        else if (arg == "--tf")
            spec.tf = value;
        else {
            std::cerr << "vesalius-probe: unknown argument '" << arg << "'\n";
            return 2;
        }
    }
    if (spec.ct.empty()) {
        std::cerr << "vesalius-probe: --ct is required\n";
        return 2;
    }
    if (const char* crash = std::getenv("VES_PROBE_CRASH_FOR_TESTS"); crash && std::string(crash) == "1")
        std::abort();
    try {
        ves::Diagnostics diagnostics;
        const ves::Dataset data = ves::loadDataset(spec, diagnostics);
        std::cout << "loaded " << data.name << ": " << data.ct.grid.dims.x << " x " << data.ct.grid.dims.y << " x "
                  << data.ct.grid.dims.z << " voxels\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "vesalius-probe: load error:\n" << e.what() << "\n";
        return 1;
    }
}
