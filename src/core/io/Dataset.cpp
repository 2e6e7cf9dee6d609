#include "core/io/Dataset.hpp"

#include <algorithm>

#include "core/io/SlicerSegmentation.hpp"
#include "core/io/TotalSegmentator.hpp"
#include "core/phantom/Phantom.hpp"

namespace ves {

namespace fs = std::filesystem;

namespace {

std::string stemOf(const fs::path& p)
{
    std::string name = p.filename().string();
    for (const char* ext : {".nii.gz", ".nii", ".nrrd", ".mha", ".mhd", ".vti"}) {
        const std::string e = ext;
        if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
            return name.substr(0, name.size() - e.size());
    }
    return {};
}

} // namespace

LabelMap combineMaskFolder(const fs::path& folder, const VolumeGrid* targetGrid, std::vector<SegmentClass>& classesOut,
                           Diagnostics& diagnostics, const LoadLimits& limits)
{
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.is_regular_file() && !stemOf(entry.path()).empty())
            files.push_back(entry.path());
    if (ec)
        throw LoadError(folder.string() + ": cannot list the mask folder (" + ec.message() + ")");
    if (files.empty())
        throw LoadError(folder.string() + ": no mask files (.nii.gz, .nii, .nrrd, ...) in the folder");
    std::sort(files.begin(), files.end());
    std::vector<std::int64_t> combined;
    VolumeGrid grid;
    bool haveGrid = false;
    std::size_t overlaps = 0;
    // Masks left out for being on another grid (name and the numbers that differ), and the
    // placement warnings of cropped masks, summarised below so that 100 masks give one line.
    std::vector<std::pair<std::string, std::string>> offGrid;
    std::vector<std::string> placements;
    classesOut.clear();
    for (std::size_t f = 0; f < files.size(); ++f) {
        LabelMap mask = loadLabelMap(files[f], diagnostics, limits);
        if (!haveGrid) {
            grid = targetGrid ? *targetGrid : mask.grid;
            combined.assign(grid.voxelCount(), 0);
            haveGrid = true;
        }
        const GridPlacement placement = placeGrid(mask.grid, grid, targetGrid ? "CT" : "first mask");
        if (!placement.onLattice) {
            offGrid.emplace_back(files[f].filename().string(), placement.difference);
            continue;
        }
        Diagnostics placed;
        mask = alignLabelMapToGrid(mask, grid, files[f].filename().string(), placed);
        placements.insert(placements.end(), placed.warnings.begin(), placed.warnings.end());
        const auto id = static_cast<std::int64_t>(f + 1);
        classesOut.push_back({id, stemOf(files[f])});
        for (std::size_t i = 0; i < combined.size(); ++i) {
            if (mask.segmentIndex[i] == 0)
                continue;
            if (combined[i] != 0)
                ++overlaps;
            combined[i] = id;
        }
    }
    const std::string folderName = folder.string();
    if (!offGrid.empty() && offGrid.size() == files.size())
        throw LoadError(folderName + ": none of the " + std::to_string(files.size()) + " masks is on the CT's grid (" +
                        offGrid.front().first + ": " + offGrid.front().second +
                        "). Use the masks that were computed from this CT.");
    if (!offGrid.empty()) {
        std::string names;
        for (std::size_t i = 0; i < offGrid.size() && i < 3; ++i)
            names += (i ? ", " : "") + offGrid[i].first;
        if (offGrid.size() > 3)
            names += " and " + std::to_string(offGrid.size() - 3) + " more";
        diagnostics.warn(folderName + ": " + std::to_string(offGrid.size()) + " of " + std::to_string(files.size()) +
                         " masks were left out, not on the CT's grid: " + names + " (" + offGrid.front().first + ": " +
                         offGrid.front().second + ")");
    }
    if (!placements.empty())
        diagnostics.warn(placements.front() +
                         (placements.size() > 1
                              ? " (and " + std::to_string(placements.size() - 1) + " more masks were placed likewise)"
                              : std::string()));
    if (overlaps > 0)
        diagnostics.warn(folderName + ": " + std::to_string(overlaps) +
                         " voxels belong to more than one mask; the mask later in name order wins");
    return makeLabelMap(grid, ScalarType::UInt16, combined, folderName);
}

Dataset loadDataset(const DatasetSpec& spec, Diagnostics& diagnostics, const LoadLimits& limits)
{
    Dataset data;
    if (spec.phantom) {
        PhantomData phantom = generatePhantom(spec.phantomVoxelMm);
        data.name = "Torso phantom";
        data.ct = std::move(phantom.ct);
        data.labels = std::move(phantom.labels);
        data.anatomy = std::move(phantom.anatomy);
        reconcileAnatomyWithLabels(data.anatomy, *data.labels);
        return data;
    }
    if (spec.ct.empty())
        throw LoadError("no CT given: name a CT file or DICOM folder (or use the phantom)");
    data.name = spec.ct.filename().string();
    data.ct = loadVolume(spec.ct, diagnostics, limits);
    // Names from the label map itself: TotalSegmentator's NIfTI extension or a mask folder's file
    // names (classes), or a 3D Slicer segmentation's segment table. A description or class list
    // given in the spec takes precedence.
    std::vector<SegmentClass> classes;
    std::optional<SlicerSegmentation> slicerSegments;
    if (!spec.labels.empty()) {
        std::error_code ec;
        if (fs::is_directory(spec.labels, ec)) {
            data.labels = combineMaskFolder(spec.labels, &data.ct.grid, classes, diagnostics, limits);
        } else {
            const VolumeFormat format = detectVolumeFormat(spec.labels);
            if (format == VolumeFormat::Nrrd)
                slicerSegments = readSlicerSegmentation(spec.labels); // before the voxels: refuses 4D clearly
            data.labels = alignLabelMapToGrid(loadLabelMap(spec.labels, diagnostics, limits), data.ct.grid,
                                              spec.labels.string(), diagnostics);
            if (format == VolumeFormat::Nifti)
                for (const NiftiExtension& ext : readNiftiExtensions(spec.labels))
                    if (ext.content.find("LabelTable") != std::string::npos && classes.empty())
                        classes = parseTotalSegmentatorExtension(ext.content, spec.labels.string());
        }
    }
    if (!spec.anatomy.empty())
        data.anatomy = readAnatomyFile(spec.anatomy);
    else if (!spec.classes.empty())
        data.anatomy = buildTotalSegmentatorAnatomy(readClassListFile(spec.classes));
    else if (!classes.empty())
        data.anatomy = buildTotalSegmentatorAnatomy(classes);
    else if (slicerSegments)
        data.anatomy = buildSlicerSegmentationAnatomy(*slicerSegments, data.name);
    else
        data.anatomy.root.name[""] = data.name;
    if (data.labels)
        reconcileAnatomyWithLabels(data.anatomy, *data.labels);
    if (!spec.tf.empty())
        data.tf = readTransferFunctionFile(spec.tf);
    return data;
}

} // namespace ves

namespace ves {

void boundingSphere(const VolumeGrid& grid, glm::dvec3& centreMm, double& radiusMm)
{
    const glm::dvec3 lo(-0.5), hi = glm::dvec3(grid.dims) - 0.5;
    centreMm = grid.worldOf((lo + hi) * 0.5);
    radiusMm = 0.5 * glm::length(grid.worldOf(hi) - grid.worldOf(lo));
    radiusMm = std::max(radiusMm, 1e-3);
}

Scene makeInitialScene(const Dataset& data)
{
    Scene scene = Scene::forData(data.labels ? &*data.labels : nullptr, data.anatomy);
    if (data.tf)
        scene.globalTf = *data.tf;
    glm::dvec3 centre;
    double radius = 1.0;
    boundingSphere(data.ct.grid, centre, radius);
    scene.camera = standardViewCamera(StandardView::Anterior, centre, radius);
    return scene;
}

} // namespace ves
