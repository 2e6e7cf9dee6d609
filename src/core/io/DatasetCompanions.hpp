#pragma once
// The files that come with a CT, as TotalSegmentator writes them, and the one-line form of a data
// set that the recent-files list stores. Used by File > Open, drag and drop and the recent menu.
#include <filesystem>
#include <string>

#include "core/io/Dataset.hpp"

namespace ves {

// A CT with the label map and names that sit next to it: a folder holding ct.nii.gz (or .nii,
// .mha, .nrrd), or a CT file, gets labels.nii.gz (or segmentations.nii.gz, or a segmentations/
// folder of masks) and anatomy.xml (else classes.tsv) from the same folder. A path that does not
// exist is kept as the CT, so that loading names it in its error.
DatasetSpec specWithCompanions(const std::filesystem::path& path);

// "ct\nlabels\nanatomy\nclasses" ("phantom" for the phantom), and back; fields may be empty.
std::string encodeDatasetSpec(const DatasetSpec& spec);
DatasetSpec decodeDatasetSpec(const std::string& text);

} // namespace ves
