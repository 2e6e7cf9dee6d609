#include "core/io/DatasetProbe.hpp"
#include "core/io/VolumeIO.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

extern char** environ;

namespace ves {

namespace fs = std::filesystem;

namespace {

// vesalius-probe prints this line before the load error, so that what the readers wrote to
// stderr before it (GDCM's warnings) stays out of the message (src/tools/ProbeMain.cpp).
constexpr std::string_view kMessageMarker = "vesalius-probe: load error:\n";
// The most of the probe's stderr kept: a message is a line; the rest is the libraries' chatter.
constexpr std::size_t kMaxStderrBytes = 1 << 16;

std::string trimmed(std::string s)
{
    const auto space = [](char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; };
    while (!s.empty() && space(s.back()))
        s.pop_back();
    std::size_t start = 0;
    while (start < s.size() && space(s[start]))
        ++start;
    return s.substr(start);
}

// Closes a file descriptor when it goes out of scope.
struct Fd {
    int fd = -1;
    ~Fd() { reset(); }
    void reset()
    {
        if (fd >= 0)
            ::close(fd);
        fd = -1;
    }
};

// The file actions and attributes of posix_spawn, destroyed with it. The probe starts with no
// signal blocked, whatever the calling thread blocks (Qt's worker threads block some).
struct SpawnSetup {
    posix_spawn_file_actions_t actions;
    posix_spawnattr_t attributes;
    bool haveActions = false, haveAttributes = false;
    SpawnSetup()
    {
        haveActions = posix_spawn_file_actions_init(&actions) == 0;
        haveAttributes = posix_spawnattr_init(&attributes) == 0;
        sigset_t none;
        sigemptyset(&none);
        ok = haveActions && haveAttributes && posix_spawnattr_setsigmask(&attributes, &none) == 0 &&
             posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK) == 0;
    }
    ~SpawnSetup()
    {
        if (haveActions)
            posix_spawn_file_actions_destroy(&actions);
        if (haveAttributes)
            posix_spawnattr_destroy(&attributes);
    }
    bool ok = false;
};

ProbeResult unavailable(const std::string& why)
{
    return {ProbeResult::Status::Unavailable, why};
}

} // namespace

fs::path findProbe(const fs::path& executableDir)
{
    const auto runnable = [](const fs::path& probe) {
        std::error_code ec;
        return fs::is_regular_file(probe, ec) && ::access(probe.c_str(), X_OK) == 0;
    };
    for (const fs::path& probe :
         {executableDir / "vesalius-probe", executableDir / ".." / "libexec" / "vesalius" / "vesalius-probe"}) {
        if (runnable(probe))
            return probe.lexically_normal();
    }
    return {};
}

fs::path probeBesideExecutable()
{
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec)
        return {};
    return findProbe(self.parent_path());
}

bool needsCrashIsolation(const DatasetSpec& spec)
{
    const auto thirdParty = [](const fs::path& path) {
        if (path.empty())
            return false;
        try {
            const VolumeFormat format = detectVolumeFormat(path);
            return format == VolumeFormat::DicomSeries || format == VolumeFormat::VtkImage;
        } catch (const LoadError&) {
            return false; // a missing file or unknown format: the load says so, no reader runs
        }
    };
    std::error_code ec;
    // A folder of labels is a TotalSegmentator mask folder (NIfTI); a folder CT is DICOM.
    const bool labelFolder = !spec.labels.empty() && fs::is_directory(spec.labels, ec);
    return thirdParty(spec.ct) || (!labelFolder && thirdParty(spec.labels));
}

ProbeResult probeDataset(const fs::path& probe, const DatasetSpec& spec)
{
    if (!needsCrashIsolation(spec))
        return {ProbeResult::Status::NotNeeded, {}};
    if (probe.empty())
        return unavailable("no vesalius-probe to run");
    std::vector<std::string> args{probe.string(), "--ct", spec.ct.string()};
    const auto add = [&args](const char* option, const fs::path& path) {
        if (!path.empty()) {
            args.emplace_back(option);
            args.push_back(path.string());
        }
    };
    add("--labels", spec.labels);
    add("--anatomy", spec.anatomy);
    add("--classes", spec.classes);
    add("--tf", spec.tf);
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);

    // stderr comes back through a pipe; stdout (the probe's summary) goes to /dev/null. Both ends
    // close on exec, so that no other child of this process inherits them.
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        return unavailable(std::string("cannot create a pipe for vesalius-probe: ") + std::strerror(errno));
    Fd readEnd{fds[0]}, writeEnd{fds[1]};
    SpawnSetup setup;
    if (!setup.ok || posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0) != 0 ||
        posix_spawn_file_actions_addopen(&setup.actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0) != 0 ||
        posix_spawn_file_actions_adddup2(&setup.actions, writeEnd.fd, STDERR_FILENO) != 0)
        return unavailable("cannot set up vesalius-probe's standard streams");
    pid_t pid = 0;
    if (const int error = posix_spawn(&pid, probe.c_str(), &setup.actions, &setup.attributes, argv.data(), environ);
        error != 0)
        return unavailable("cannot start " + probe.string() + ": " + std::strerror(error));
    writeEnd.reset(); // the probe holds the only write end now: EOF when it exits

    std::string err;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(readEnd.fd, buffer, sizeof buffer);
        if (n > 0) {
            if (err.size() < kMaxStderrBytes)
                err.append(buffer, static_cast<std::size_t>(n));
            continue;
        }
        if (n < 0 && errno == EINTR)
            continue;
        break;
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return unavailable(std::string("lost track of vesalius-probe: ") + std::strerror(errno));

    const std::string what = spec.ct.string();
    if (WIFSIGNALED(status))
        return {ProbeResult::Status::Crashed,
                "Could not read " + what + ": the reader crashed on it (signal " + std::to_string(WTERMSIG(status)) +
                    "; the file is damaged or of a kind Vesalius does not support). Check the file, or convert it "
                    "to NIfTI."};
    if (!WIFEXITED(status))
        return {ProbeResult::Status::Crashed, "Could not read " + what + ": the reader stopped abnormally."};
    if (WEXITSTATUS(status) == 0)
        return {ProbeResult::Status::Loaded, {}};
    if (const auto marker = err.rfind(kMessageMarker); marker != std::string::npos)
        err = err.substr(marker + kMessageMarker.size());
    err = trimmed(err);
    if (err.empty())
        err = "Could not read " + what + ": vesalius-probe exited with status " + std::to_string(WEXITSTATUS(status)) +
              " without a message.";
    return {ProbeResult::Status::Refused, err};
}

} // namespace ves
