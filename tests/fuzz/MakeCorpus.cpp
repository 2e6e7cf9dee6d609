// Writes the seed corpora of the fuzz targets (tests/fuzz/corpus/<target>/) with the project's own
// writers where it has one: anatomy documents cut from anatomy/phantom.xml, sessions and transfer
// functions from the writers and the unit tests, tiny NIfTI / VTI volumes from writeVolume and
// writeLabelMap, hand-made MetaImage / NRRD / VTI files, and encoded label-layout scenes.
// Usage: ves_fuzz_make_corpus OUTPUT_DIR (the corpus folder; files are overwritten).
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>
#include <zlib.h>

#include "core/Resources.hpp"
#include "core/io/SessionFile.hpp"
#include "core/io/VolumeIO.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/Camera.hpp"
#include "core/model/TransferFunction.hpp"

namespace {

namespace fs = std::filesystem;

fs::path g_out;

void writeBytes(const std::string& target, const std::string& name, const std::string& bytes)
{
    const fs::path dir = g_out / target;
    fs::create_directories(dir);
    std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out)
        throw std::runtime_error("cannot write " + (dir / name).string());
}

std::string readBytes(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---- anatomy: each body system of the phantom description as its own document, and edge cases.
void anatomyCorpus()
{
    const ves::Anatomy phantom = ves::parseAnatomyXml(ves::anatomyResource("phantom.xml"), "phantom.xml");
    int n = 0;
    for (const ves::AnatomyGroup& system : phantom.root.groups) {
        ves::Anatomy part;
        part.root = system;
        writeBytes("anatomy", "system-" + std::to_string(n++) + ".xml", ves::writeAnatomyXml(part));
    }
    writeBytes("anatomy", "minimal.xml", "<group><label><id>1</id><caption>Liver</caption></label></group>\n");
    writeBytes("anatomy", "features.xml", R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- every optional element once -->
<group>
  <name>Digestive system</name><name lang="la">Systema digestorium</name><info>Organs &amp; glands</info>
  <group><name>Nested</name>
    <label><id>5</id><caption>Liver</caption><caption lang="la">Hepar</caption><info><![CDATA[<b>big</b>]]></info>
      <color>#a0522d</color><opacity>0.8</opacity><synonym>Hepar</synonym><state>ghosted</state></label>
  </group>
  <label><id>7</id><caption> Spleen </caption><color>0.5 0.25 1</color><state>hidden</state></label>
  <label><id>9</id><caption>Kidney</caption><color>200 100 50</color><opacity>0</opacity><state>visible</state></label>
</group>
)");
}

// ---- sessions: written by the session writer for the fuzz target's scene, and the unit-test cases.
void sessionCorpus()
{
    ves::VolumeGrid grid;
    grid.dims = {7, 1, 1};
    const ves::LabelMap map = ves::makeLabelMap(grid, ves::ScalarType::UInt16, {0, 1, 2, 5, 9, 42, 1000}, "m");
    ves::Scene scene = ves::Scene::forData(&map, ves::Anatomy{});
    writeBytes("session", "defaults.json", ves::writeSessionJson(scene));
    scene.segments[1].visibility = ves::SegmentVisibility::Hidden;
    scene.segments[5].color = {0.1f, 0.2f, 0.3f};
    scene.selectedSegment = 6;
    scene.lens.enabled = true;
    scene.lens.centre = {0.3, 0.7};
    scene.settings.shading = ves::ShadingMode::Tone;
    scene.settings.composition = ves::CompositionMode::ImportanceAware;
    scene.settings.weights = {0.5, 0.1, 0.2, 0.3, 2.0, 0.4};
    scene.camera = ves::standardViewCamera(ves::StandardView::Superior, {1, 2, 3}, 50);
    writeBytes("session", "changed.json", ves::writeSessionJson(scene));
    const std::vector<std::string> cases = {
        R"({"version": 1, "colour_scheme": 3, "lens": {"enabled": true, "shape": "square"}})",
        R"({"segments": []})",
        R"({"version": 99})",
        R"({"version": 1, "settings": {"shading": "toon"}})",
        R"({"version": 1, "settings": {"ert_threshold": 2}})",
        R"({"version": 1, "settings": {"samples_per_voxel": "many"}})",
        R"({"version": 1, "camera": {"orientation_wxyz": [0, 0, 0, 0]}})",
        R"({"version": 1, "segments": [{"label": 5, "visibility": "hidden"}, {"label": 9, "importance": -1}]})",
        R"({"version": 1, "segments": {"label": 4}})",
        R"({"version": 1, "lens": {"centre": [1]}})",
        R"({"version": 1, "settings": {"composition": "magic"}})",
        R"({"version": 1, "settings": {"weights": {"segment": -2}}})",
        R"({"version": 1, "selected_label": 42, "segments": [{"label": 3, "color": [1, 0, 0]}]})",
    };
    for (std::size_t i = 0; i < cases.size(); ++i)
        writeBytes("session", "case-" + std::to_string(i) + ".json", cases[i]);
}

// ---- transfer functions.
void transferFunctionCorpus()
{
    writeBytes("transfer_function", "default-ct.json",
               ves::writeTransferFunctionJson(ves::defaultCtTransferFunction()));
    writeBytes("transfer_function", "segment.json",
               ves::writeTransferFunctionJson(ves::segmentTransferFunction({0.8f, 0.3f, 0.2f}, 0.5)));
    const std::vector<std::string> cases = {
        R"({"color": [[-1000, 0, 0, 0], [1000, 1, 0.5, 0]], "opacity": [[0, 0], [100, 0.5]]})",
        "{",
        "[]",
        R"({"color": [[0,0,0,0]]})",
        R"({"color": [[0,0,0]], "opacity": [[0,1]]})",
        R"({"color": [[0,2,0,0]], "opacity": [[0,1]]})",
        R"({"color": [[0,0,0,0]], "opacity": [[0,1.5]]})",
        R"({"color": [[5,0,0,0],[1,0,0,0]], "opacity": [[0,1]]})",
        R"({"color": [[0,0,0,0]], "opacity": [[0,1]], "extra": 1})",
        R"({"color": [[0,0,0,0],[0,1,1,1]], "opacity": [[-1e300,0],[1e300,1]]})",
    };
    for (std::size_t i = 0; i < cases.size(); ++i)
        writeBytes("transfer_function", "case-" + std::to_string(i) + ".json", cases[i]);
}

// ---- volumes: the first byte is the fuzz target's mode (extension index, label map, gzip, split).
enum Ext { Nii = 0, NiiGz = 1, Mha = 2, Mhd = 3, Nrrd = 4, Nhdr = 5, Vti = 6 };
constexpr unsigned kLabel = 0x08, kGzip = 0x10, kSplit = 0x20;
const std::string kSeparator = "\n@DATA@\n";

void volumeSeed(const std::string& name, unsigned mode, const std::string& bytes)
{
    writeBytes("volume", name, std::string(1, static_cast<char>(mode)) + bytes);
}

ves::VolumeGrid smallGrid()
{
    ves::VolumeGrid grid;
    grid.dims = {10, 3, 2}; // NRRD needs more than 9 samples along x
    grid.voxelToWorld = glm::dmat4(1.0);
    grid.voxelToWorld[0][0] = 2.0;
    grid.voxelToWorld[1][1] = 1.5;
    grid.voxelToWorld[2][2] = 3.0;
    grid.voxelToWorld[3] = glm::dvec4(-10.0, 5.0, 20.0, 1.0);
    return grid;
}

// A zlib stream (MetaImage CompressedData) and a gzip file (NRRD gzip encoding) of `bytes`.
std::string zlibCompressed(const std::string& bytes)
{
    uLongf size = compressBound(static_cast<uLong>(bytes.size()));
    std::string out(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(bytes.data()),
                  static_cast<uLong>(bytes.size()), 9) != Z_OK)
        throw std::runtime_error("compress2 failed");
    out.resize(size);
    return out;
}

std::string gzipCompressed(const fs::path& scratch, const std::string& bytes)
{
    const fs::path path = scratch / "data.gz";
    gzFile f = gzopen(path.string().c_str(), "wb9");
    if (!f || gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())) != static_cast<int>(bytes.size()))
        throw std::runtime_error("gzwrite failed");
    gzclose(f);
    return readBytes(path);
}

std::string rawBytes(const std::vector<std::int16_t>& values)
{
    return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(std::int16_t));
}

void volumeCorpus(const fs::path& scratch)
{
    const ves::VolumeGrid grid = smallGrid();
    ves::Volume volume;
    volume.grid = grid;
    std::vector<std::int16_t> raw;
    std::vector<std::int64_t> labelValues;
    for (int i = 0; i < 60; ++i) {
        volume.values.push_back(static_cast<float>(i * 40 - 1000));
        raw.push_back(static_cast<std::int16_t>(i * 40 - 1000));
        labelValues.push_back(i % 7 == 0 ? 0 : i % 3 + 1);
    }
    const ves::LabelMap labels = ves::makeLabelMap(grid, ves::ScalarType::UInt16, labelValues, "seed");
    // The project's writers: NIfTI, gzipped NIfTI and VTK image.
    ves::writeVolume(volume, scratch / "ct.nii");
    ves::writeVolume(volume, scratch / "ct.nii.gz");
    ves::writeVolume(volume, scratch / "ct.vti");
    ves::writeLabelMap(labels, scratch / "labels.nii");
    ves::writeLabelMap(labels, scratch / "labels.vti");
    volumeSeed("ct-nii", Nii, readBytes(scratch / "ct.nii"));
    volumeSeed("ct-nii-gz", NiiGz, readBytes(scratch / "ct.nii.gz"));
    volumeSeed("ct-nii-gzip-on-write", NiiGz | kGzip, readBytes(scratch / "ct.nii"));
    volumeSeed("ct-vti", Vti, readBytes(scratch / "ct.vti"));
    volumeSeed("labels-nii", Nii | kLabel, readBytes(scratch / "labels.nii"));
    volumeSeed("labels-vti", Vti | kLabel, readBytes(scratch / "labels.vti"));

    const std::string data = rawBytes(raw);
    // MetaImage with the data inline and detached.
    const std::string mhaHeader = "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                                  "TransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = -10 5 20\nElementSpacing = 2 1.5 3\n"
                                  "DimSize = 10 3 2\nElementType = MET_SHORT\n";
    volumeSeed("ct-mha", Mha, mhaHeader + "ElementDataFile = LOCAL\n" + data);
    volumeSeed("labels-mha", Mha | kLabel, mhaHeader + "ElementDataFile = LOCAL\n" + data);
    volumeSeed("ct-mhd", Mhd | kSplit, mhaHeader + "ElementDataFile = data.raw\n" + kSeparator + data);
    const std::string bytes60(60, '\x07');
    volumeSeed("ct-mha-compressed", Mha,
               "ObjectType = Image\nNDims = 3\nBinaryData = True\nCompressedData = True\nCompressedDataSize = " +
                   std::to_string(zlibCompressed(bytes60).size()) +
                   "\nDimSize = 10 3 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + zlibCompressed(bytes60));
    // NRRD attached and detached.
    const std::string nrrdHeader =
        "NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: 10 3 2\n"
        "space directions: (2,0,0) (0,1.5,0) (0,0,3)\nendian: little\n"
        "space origin: (-10,5,20)\n";
    volumeSeed("ct-nrrd", Nrrd, nrrdHeader + "encoding: raw\n\n" + data);
    volumeSeed("labels-nrrd", Nrrd | kLabel, nrrdHeader + "encoding: raw\n\n" + data);
    volumeSeed("ct-nhdr", Nhdr | kSplit, nrrdHeader + "encoding: raw\ndata file: data.raw\n\n" + kSeparator + data);
    volumeSeed("ct-nrrd-gzip-spacings", Nrrd | kSplit,
               "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 10 3 2\nspacings: 1 1 1\nencoding: gzip\n"
               "data file: data.raw\n\n" +
                   kSeparator + gzipCompressed(scratch, bytes60));
    // VTK image, uncompressed: appended raw and ASCII.
    const std::string vtiHead = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
                                "byte_order=\"LittleEndian\" header_type=\"UInt32\">\n"
                                "<ImageData WholeExtent=\"0 9 0 2 0 1\" Origin=\"-10 5 20\" Spacing=\"2 1.5 3\" "
                                "Direction=\"1 0 0 0 1 0 0 0 1\">\n<Piece Extent=\"0 9 0 2 0 1\">\n"
                                "<PointData Scalars=\"s\">\n";
    const std::string vtiTail = "</PointData>\n<CellData>\n</CellData>\n</Piece>\n</ImageData>\n";
    const std::uint32_t byteCount = static_cast<std::uint32_t>(data.size());
    volumeSeed("ct-vti-appended-raw", Vti,
               vtiHead + "<DataArray type=\"Int16\" Name=\"s\" format=\"appended\" offset=\"0\"/>\n" + vtiTail +
                   "<AppendedData encoding=\"raw\">\n_" + std::string(reinterpret_cast<const char*>(&byteCount), 4) +
                   data + "\n</AppendedData>\n</VTKFile>\n");
    std::ostringstream ascii;
    for (const std::int16_t v : raw)
        ascii << (v + 1000) / 40 % 4 << ' ';
    volumeSeed("labels-vti-ascii", Vti | kLabel,
               vtiHead + "<DataArray type=\"UInt8\" Name=\"s\" format=\"ascii\">\n" + ascii.str() + "\n</DataArray>\n" +
                   vtiTail + "</VTKFile>\n");
}

// ---- label layout: bytes in the order FuzzLabelLayout decodes them.
void labelLayoutCorpus()
{
    using Bytes = std::vector<unsigned char>;
    const auto seed = [](const std::string& name, const Bytes& b) {
        writeBytes("label_layout", name, std::string(b.begin(), b.end()));
    };
    // 96x72: body ellipse (unlabelled), three organs, a line; default settings; four requests.
    seed("organs-default", {96, 72, 5,  1,  9,  48, 36, 80, 60, // ellipse, segment 1000
                            1,  1,  35, 30, 24, 20,             // ellipse, segment 1
                            0,  2,  52, 28, 14, 18,             // rectangle, segment 2
                            1,  3,  50, 50, 30, 12,             // ellipse, segment 3
                            2,  4,  20, 60, 76, 10,             // line, segment 4
                            0,                                  // no dots
                            0,                                  // default settings
                            4,  1,  40, 12, 3,  1,  2,  60, 12, 2, 0, 3, 30, 10, 1, 1, 4, 50, 12, 5, 1, 2, 1});
    // Tiny image, custom settings, a selected tiny segment.
    seed("tiny-selected", {24, 16, 2, 0, 1, 4, 4, 10, 6, 1,  2, 18, 8,  3, 3, 3, 5, 5, 2, 7, 7, 2, 1, 10,
                           4,  8,  2, 4, 1, 2, 2, 2,  1, 50, 2, 1,  20, 8, 4, 0, 2, 8, 6, 2, 1, 0, 0});
    // Crowded: many segments in narrow space, reduction factor 4.
    seed("crowded",
         {40, 90, 8,  0,  1,  5, 0, 30,  10, 0,  2,  5,  11, 30, 10, 0,  3,  5,  22, 30, 10, 0,  4,  5, 33, 30, 10, 0,
          5,  5,  44, 30, 10, 0, 6, 5,   55, 30, 10, 0,  7,  5,  66, 30, 10, 0,  8,  5,  77, 30, 10, 0, 1,  4,  3,  4,
          2,  3,  0,  2,  0,  1, 1, 100, 9,  1,  80, 12, 1,  1,  2,  80, 12, 2,  1,  3,  80, 12, 3,  1, 4,  80, 12, 4,
          1,  5,  80, 12, 5,  1, 6, 80,  12, 6,  1,  7,  80, 12, 7,  1,  8,  80, 12, 8,  0,  10, 20, 5, 9,  1,  0,  2});
    seed("empty", {0, 0, 0, 0, 0, 1, 1, 10, 10, 1, 1});
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
        return 2;
    }
    try {
        g_out = argv[1];
        std::string pattern = (fs::temp_directory_path() / "ves-corpus-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw std::runtime_error("cannot create a temporary folder");
        anatomyCorpus();
        sessionCorpus();
        transferFunctionCorpus();
        volumeCorpus(pattern);
        labelLayoutCorpus();
        fs::remove_all(pattern);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ves_fuzz_make_corpus: %s\n", e.what());
        return 1;
    }
    return 0;
}
