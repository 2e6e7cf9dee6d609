#pragma once
// Crash isolation for loading (docs/RELIABILITY.md, "Crash isolation"): before a front end (the
// window, vesalius-render, vesalius-bench) runs the readers on a data set, vesalius-probe runs them
// in a process of its own. A reader that crashes on a file our checks let through (GDCM and VTK
// abort on some inputs) then ends the probe, and the front end gets a message instead of dying.
// No Qt, no GL: POSIX processes only.
#include <filesystem>
#include <string>

#include "core/io/Dataset.hpp"

namespace ves {

struct ProbeResult {
    enum class Status {
        Loaded,     // the probe loaded the data set: loading it here is safe
        Refused,    // the probe reported a load error; `message` is it, for the user as is
        Crashed,    // the probe ended by a signal; `message` says so and names the data set
        Unavailable, // no probe to run (not installed, cannot start); `message` says why
        NotNeeded    // no third-party reader is involved (needsCrashIsolation is false): load here
    };
    Status status = Status::Unavailable;
    std::string message;
};

// The vesalius-probe that goes with the programs in `executableDir`: beside them (the build tree),
// else in ../libexec/vesalius/ (the installed layout: bin/ and libexec/vesalius/ under one prefix).
// An empty path when neither is an executable file.
std::filesystem::path findProbe(const std::filesystem::path& executableDir);

// findProbe for the folder of the running executable.
std::filesystem::path probeBesideExecutable();

// True when loading `spec` runs a third-party reader that may abort the process on a file our
// checks let through: GDCM for DICOM, VTK's XML reader for VTI. NIfTI, NRRD and MetaImage files
// (and mask folders of them) are decoded by our own code (core/io/VoxelDecoding), which the fuzz
// tests run on hostile bytes, as are the anatomy, class and TF files: no probe is needed, and the
// data set is read once instead of twice.
bool needsCrashIsolation(const DatasetSpec& spec);

// Runs `probe` on `spec` (not for the phantom, which has no reader) and waits for it; returns
// NotNeeded without running it when needsCrashIsolation(spec) is false.
ProbeResult probeDataset(const std::filesystem::path& probe, const DatasetSpec& spec);

} // namespace ves
