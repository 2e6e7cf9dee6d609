#include "tools/LoadBench.hpp"

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace ves {

namespace fs = std::filesystem;

namespace {

struct RunResult {
    double seconds = 0.0;
    double peakMb = 0.0; // the process's peak resident set
};

// Runs `args` to completion with stdout to `stdoutFile` (empty: /dev/null) and stderr to
// /dev/null; throws unless it exits 0.
RunResult runProgram(const std::vector<std::string>& args, const fs::path& stdoutFile = {})
{
    std::vector<char*> argv;
    for (const std::string& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string out = stdoutFile.empty() ? std::string("/dev/null") : stdoutFile.string();
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0)
        throw std::runtime_error("cannot start " + args[0]);
    int status = 0;
    rusage usage{};
    while (wait4(pid, &status, 0, &usage) < 0)
        if (errno != EINTR)
            throw std::runtime_error("lost " + args[0]);
    RunResult r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.peakMb = static_cast<double>(usage.ru_maxrss) / 1024.0;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(args[0] + " failed on the load benchmark's data");
    return r;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string fixed(double v, int digits)
{
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

// Voxels of the CT (nibabel reads its header), for bytes per voxel.
double voxelsOf(const fs::path& ct)
{
    const std::string python = "import nibabel,sys; s=nibabel.load(sys.argv[1]).shape; print(s[0]*s[1]*s[2])";
    const fs::path tmp = fs::temp_directory_path() / "vesalius-bench-voxels.txt";
    const std::string command = "/usr/bin/python3 -c '" + python + "' '" + ct.string() + "' > '" + tmp.string() + "'";
    if (std::system(command.c_str()) != 0)
        throw std::runtime_error("nibabel cannot read " + ct.string() + " (install python3-nibabel)");
    std::ifstream in(tmp);
    double voxels = 0.0;
    in >> voxels;
    fs::remove(tmp);
    return voxels;
}

// The value after "key: " on a line of `text`, or nullopt.
std::optional<std::string> lineValue(const std::string& text, const std::string& key)
{
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(key + ": ", 0) == 0)
            return line.substr(key.size() + 2);
    return std::nullopt;
}

// The full-size CT rendered by vesalius-render at the window's default size (its --frames orbit:
// full-quality frames, median) with the GPU memory it reports; the window's interaction frames
// are measured by vesalius-bench --interaction on the same data (scripts/benchmarks.sh).
void fullFrameBench(const LoadBenchOptions& o, const fs::path& ct, const fs::path& labels, std::ostream& md)
{
    const fs::path image = fs::temp_directory_path() / "vesalius-bench-full-frame.png";
    const fs::path output = fs::temp_directory_path() / "vesalius-bench-full-frame.txt";
    std::vector<double> ms;
    std::string memory;
    for (int round = 0; round < o.rounds; ++round) {
        runProgram({(o.binDir / "vesalius-render").string(), "--ct", ct.string(), "--labels", labels.string(), "--size",
                    "1280x800", "--frames", "3", "--out", image.string()},
                   output);
        std::ifstream in(output);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::optional<std::string> frame = lineValue(text, "ms_per_frame_median");
        const std::optional<std::string> gpu = lineValue(text, "gpu_memory_mb");
        if (!frame || !gpu)
            throw std::runtime_error("vesalius-render --frames printed no ms_per_frame_median or gpu_memory_mb");
        ms.push_back(std::stod(*frame));
        memory = *gpu;
        std::cout << "  full frame 1280 x 800: " << *frame << " ms; GPU " << *gpu << "\n";
    }
    fs::remove(image);
    fs::remove(output);
    md << "Rendered at the window's default size, 1280 x 800 (`vesalius-render --frames 3`, full-quality "
          "frames of an orbit, median of "
       << o.rounds << " runs): **" << fixed(median(ms), 0) << " ms per full frame**. GPU memory: " << memory << ".\n\n";
}

} // namespace

void loadBench(const LoadBenchOptions& o, std::ostream& md)
{
    const fs::path ct = o.dataDir / "ct.nii.gz", labels = o.dataDir / "labels.nii.gz";
    if (!fs::is_regular_file(ct) || !fs::is_regular_file(labels))
        throw std::runtime_error("no ct.nii.gz and labels.nii.gz in " + o.dataDir.string() +
                                 " (make them with bench/make-full-size-ct.py)");
    const std::string readBoth = "import sys, numpy, nibabel\n"
                                 "for f in sys.argv[1:]: numpy.asanyarray(nibabel.load(f).dataobj)\n";
    const fs::path image = fs::temp_directory_path() / "vesalius-bench-load.png";
    struct Case {
        std::string name, what;
        std::vector<std::string> args;
    };
    const std::vector<Case> cases = {
        {"nibabel",
         "nibabel 5 reads the CT and the label map into arrays (the reference)",
         {"/usr/bin/python3", "-c", readBoth, ct.string(), labels.string()}},
        {"vesalius open",
         "vesalius-probe: CT and label map into the scene model (what opening costs)",
         {(o.binDir / "vesalius-probe").string(), "--ct", ct.string(), "--labels", labels.string()}},
        {"vesalius open + frame",
         "vesalius-render: open, set up the renderer, one 256 x 256 frame",
         {(o.binDir / "vesalius-render").string(), "--ct", ct.string(), "--labels", labels.string(), "--size",
          "256x256", "--out", image.string()}},
    };
    std::vector<std::vector<double>> seconds(cases.size()), peaks(cases.size());
    for (int round = 0; round < o.rounds; ++round)
        for (std::size_t c = 0; c < cases.size(); ++c) {
            const RunResult r = runProgram(cases[c].args);
            seconds[c].push_back(r.seconds);
            peaks[c].push_back(r.peakMb);
            std::cout << "  " << cases[c].name << ": " << fixed(r.seconds, 2) << " s, " << fixed(r.peakMb, 0)
                      << " MB\n";
        }
    fs::remove(image);
    const double voxels = voxelsOf(ct);
    std::ofstream csv(o.outDir / "load_full_size.csv");
    csv.imbue(std::locale::classic());
    csv << "case,seconds_median,peak_mb_median,bytes_per_voxel,time_vs_nibabel,memory_vs_nibabel\n";
    md << "## 8. Opening a full-size CT\n\n"
       << "The test CT and its label map resampled to " << fixed(voxels / 1e6, 1)
       << " M voxels (bench/make-full-size-ct.py: 512 x 512 x 400, int16 CT, uint8 labels, gzip NIfTI), each program "
          "a process of its own, "
       << o.rounds
       << " interleaved rounds (median). Peak memory is the process's peak resident set; bytes per voxel "
          "divide it by the CT's voxels.\n\n"
       << "| case | what it does | s | peak MB | bytes/voxel | time / nibabel | memory / nibabel |\n"
       << "| --- | --- | --- | --- | --- | --- | --- |\n";
    const double refSeconds = median(seconds[0]), refPeak = median(peaks[0]);
    for (std::size_t c = 0; c < cases.size(); ++c) {
        const double s = median(seconds[c]), mb = median(peaks[c]);
        const double perVoxel = mb * 1024.0 * 1024.0 / voxels;
        csv << cases[c].name << "," << fixed(s, 3) << "," << fixed(mb, 1) << "," << fixed(perVoxel, 2) << ","
            << fixed(s / refSeconds, 2) << "," << fixed(mb / refPeak, 2) << "\n";
        md << "| " << cases[c].name << " | " << cases[c].what << " | " << fixed(s, 2) << " | " << fixed(mb, 0) << " | "
           << fixed(perVoxel, 1) << " | " << fixed(s / refSeconds, 2) << " | " << fixed(mb / refPeak, 2) << " |\n";
    }
    md << "\n";
    fullFrameBench(o, ct, labels, md);
}

} // namespace ves
