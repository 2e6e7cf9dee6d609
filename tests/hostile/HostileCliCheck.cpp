// Runs vesalius-render on every case of the hostile-input catalogue and checks what a user of the
// CLI sees: a rejected case exits non-zero with every fragment of its message on stderr (and no
// crash signal); a warned case renders, exits 0 and prints the warning.
// Usage: ves_hostile_cli_check VESALIUS_RENDER WORK_DIR
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "HostileCatalogue.hpp"

namespace fs = std::filesystem;
using namespace ves::hostile;

namespace {

std::string shellQuoted(const fs::path& p)
{
    return "'" + p.string() + "'";
}

std::string commandFor(const std::string& render, const HostileCase& c, const fs::path& work)
{
    std::string cmd = shellQuoted(render) + " --size 32x32 --out " + shellQuoted(work / (c.name + ".png"));
    const auto add = [&](const char* flag, const fs::path& p) {
        if (!p.empty())
            cmd += std::string(" ") + flag + " " + shellQuoted(p);
    };
    add("--ct", c.spec.ct);
    add("--labels", c.spec.labels);
    add("--anatomy", c.spec.anatomy);
    add("--tf", c.spec.tf);
    add("--session", c.session);
    return cmd + " > /dev/null 2> " + shellQuoted(work / (c.name + ".stderr"));
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: ves_hostile_cli_check VESALIUS_RENDER WORK_DIR\n";
        return 2;
    }
    const fs::path work = argv[2];
    fs::remove_all(work);
    fs::create_directories(work / "out");
    const std::vector<HostileCase> cases = writeCatalogue(work / "cases");
    int failures = 0;
    for (const HostileCase& c : cases) {
        const int status = std::system(commandFor(argv[1], c, work / "out").c_str());
        std::ifstream in(work / "out" / (c.name + ".stderr"));
        std::stringstream err;
        err << in.rdbuf();
        std::string problem;
        if (status == -1 || !WIFEXITED(status))
            problem =
                "did not exit normally (signal " + std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : -1) + ")";
        else if (c.outcome == Outcome::Rejected && WEXITSTATUS(status) == 0)
            problem = "exited 0 for a rejected input";
        else if (c.outcome == Outcome::Warned && WEXITSTATUS(status) != 0)
            problem = "exited " + std::to_string(WEXITSTATUS(status)) + " for an input that only warrants a warning";
        for (const std::string& f : c.fragments)
            if (problem.empty() && err.str().find(f) == std::string::npos)
                problem = "stderr lacks \"" + f + "\"";
        std::cout << (problem.empty() ? "ok   " : "FAIL ") << c.name << " (" << toString(c.outcome) << ")";
        if (!problem.empty()) {
            std::cout << ": " << problem << "\n  stderr: " << err.str();
            ++failures;
        }
        std::cout << "\n";
    }
    std::cout << cases.size() << " hostile inputs, " << failures << " failed\n";
    if (failures == 0)
        fs::remove_all(work); // about 60 MB
    return failures == 0 ? 0 : 1;
}
