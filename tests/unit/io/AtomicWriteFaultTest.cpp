// Fault injection for atomic saving: a writer killed at any moment must leave the
// previous file whole. The child process writes a large file through writeFileAtomically and is
// killed with SIGKILL after a varying delay; the parent checks that the target then holds
// either the complete old or the complete new content, never a mix or a truncation.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "core/io/AtomicFile.hpp"

using namespace ves;

namespace {

std::string readAll(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST(AtomicWriteFault, AWriterKilledMidwayNeverDestroysThePreviousFile)
{
    const auto dir = std::filesystem::temp_directory_path() / ("ves_atomic_fault_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto path = dir / "session.json";
    const std::string oldContent = "{\"version\": 1, \"old\": true}\n";
    writeFileAtomically(path, oldContent);
    // 64 MB: long enough to write that most kills land while the new file is being written.
    const std::string newContent(64u << 20, 'x');
    int killedMidway = 0, completed = 0;
    for (int attempt = 0; attempt < 8; ++attempt) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            writeFileAtomically(path, newContent);
            ::_exit(0);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5 + 15 * attempt));
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        const std::string now = readAll(path);
        if (now == newContent) {
            ++completed;
            writeFileAtomically(path, oldContent); // start the next attempt from the old file
        } else {
            ASSERT_EQ(now, oldContent) << "attempt " << attempt << ": the file is neither the old nor the new one ("
                                       << now.size() << " bytes)";
            ++killedMidway;
        }
    }
    std::cout << "[atomic write] killed mid-way " << killedMidway << " times, finished before the kill " << completed
              << " times\n";
    EXPECT_GT(killedMidway, 0) << "no kill landed during the write: the test proved nothing";
    std::filesystem::remove_all(dir);
}
