// The NIfTI (1 and 2, one- and two-file) and Analyze test files nibabel ships (Debian's
// python3-nibabel; scripts/install-deps.sh installs it), each alone in a folder, through the core
// loader: each volume opens with the size the table says (4D series with a warning naming the
// count), a header shipped without its image opens once a .img of the right size is beside it,
// and everything else is refused with a message that says what it is. The table,
// tests/corpus/nibabel-nifti.tsv, is shared with the CLI (tests/cli/nifti-corpus.sh) and window
// (tests/gui/NiftiCorpusGuiTest.cpp) checks. Skipped, with a message, when the files are absent.
#include "../../corpus/NibabelCorpus.hpp"
#include "TestUtil.hpp"
#include "core/io/Dataset.hpp"

using namespace ves;
using namespace ves::test;
namespace fs = std::filesystem;

TEST(NiftiCorpus, EveryNibabelFileAloneOpensOrIsRefusedWithWhatItIs)
{
    if (!fs::is_directory(nibabelCorpusDir()))
        GTEST_SKIP() << nibabelCorpusMissing();
    const std::vector<NibabelCase> rows = readNibabelCorpusTable();
    ASSERT_GE(rows.size(), 12u) << "the table lost its entries";
    TempDir dir;
    int index = 0;
    for (const NibabelCase& row : rows) {
        SCOPED_TRACE(row.name + " (" + row.outcome + ")");
        ASSERT_TRUE(fs::is_regular_file(nibabelCorpusDir() / row.name)) << "listed but not shipped";
        DatasetSpec spec;
        spec.ct = layOutNibabelCase(row, dir / std::to_string(index++));
        Diagnostics diagnostics;
        try {
            const Dataset data = loadDataset(spec, diagnostics);
            std::string warnings;
            for (const std::string& w : diagnostics.warnings)
                warnings += w + "\n";
            EXPECT_TRUE(row.opens()) << "opened, but the table says it is refused: " << row.detail;
            const glm::ivec3 d = data.ct.grid.dims;
            EXPECT_EQ(std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z), row.detail);
            if (row.outcome == "warn")
                EXPECT_NE(warnings.find(row.warning), std::string::npos) << warnings;
            else
                EXPECT_EQ(warnings.find(row.name), std::string::npos) << "an unexpected warning: " << warnings;
        } catch (const LoadError& e) {
            const std::string message = e.what();
            EXPECT_FALSE(row.opens()) << "refused: " << message;
            EXPECT_NE(message.find(row.detail), std::string::npos) << message;
            EXPECT_NE(message.find(row.name), std::string::npos) << "the message does not name the file: " << message;
        }
    }
}
