#include "core/io/DatasetCompanions.hpp"

#include <sstream>

namespace ves {

namespace fs = std::filesystem;

DatasetSpec specWithCompanions(const fs::path& path)
{
    DatasetSpec spec;
    spec.ct = path;
    std::error_code ec;
    const bool isFolder = fs::is_directory(path, ec);
    const fs::path folder = isFolder ? path : path.parent_path();
    if (isFolder)
        for (const char* name : {"ct.nii.gz", "ct.nii", "ct.mha", "ct.nrrd"})
            if (fs::exists(path / name, ec)) {
                spec.ct = path / name;
                break;
            }
    for (const char* name : {"labels.nii.gz", "labels.nii", "segmentations.nii.gz", "segmentations"})
        if (fs::exists(folder / name, ec) && folder / name != spec.ct) {
            spec.labels = folder / name;
            break;
        }
    if (fs::exists(folder / "anatomy.xml", ec))
        spec.anatomy = folder / "anatomy.xml";
    else if (fs::exists(folder / "classes.tsv", ec))
        spec.classes = folder / "classes.tsv";
    return spec;
}

std::string encodeDatasetSpec(const DatasetSpec& spec)
{
    if (spec.phantom)
        return "phantom";
    return spec.ct.string() + "\n" + spec.labels.string() + "\n" + spec.anatomy.string() + "\n" + spec.classes.string();
}

DatasetSpec decodeDatasetSpec(const std::string& text)
{
    DatasetSpec spec;
    if (text == "phantom") {
        spec.phantom = true;
        return spec;
    }
    std::istringstream in(text);
    std::string line;
    fs::path* fields[] = {&spec.ct, &spec.labels, &spec.anatomy, &spec.classes};
    for (fs::path* field : fields)
        if (std::getline(in, line))
            *field = line;
    return spec;
}

} // namespace ves
