#include "HostileCatalogue.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <stdexcept>

#include <zlib.h>

#include "HostileFiles.hpp"
#include "core/io/SessionFile.hpp"
#include "core/io/VolumeIO.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/TransferFunction.hpp"

namespace fs = std::filesystem;

namespace ves::hostile {

namespace {

Volume rampCt(glm::ivec3 dims)
{
    Volume v;
    v.grid.dims = dims;
    v.grid.voxelToWorld = glm::dmat4(1.5);
    v.grid.voxelToWorld[3] = glm::dvec4(-6.0, -4.5, -3.0, 1.0);
    v.values.resize(v.grid.voxelCount());
    for (std::size_t i = 0; i < v.values.size(); ++i)
        v.values[i] = static_cast<float>(i % 7) * 100.0f - 300.0f;
    return v;
}

const char* kBaseAnatomy = R"(<?xml version="1.0" encoding="UTF-8"?>
<group><name>Body</name>
  <label><id>1</id><caption>Liver</caption></label>
  <label><id>2</id><caption>Spleen</caption></label>
</group>
)";

// An anatomy description with `body` inside the root group.
std::string anatomyWith(const std::string& body)
{
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<group><name>Body</name>\n" + body + "</group>\n";
}

// Creates a file of `bytes` zero bytes without writing them (sparse where the file system can).
void writeSparse(const fs::path& path, std::uintmax_t bytes)
{
    std::ofstream(path, std::ios::binary) << "{";
    fs::resize_file(path, bytes);
}

class Builder {
public:
    explicit Builder(const fs::path& root) : m_root(root)
    {
        const fs::path base = root / "base";
        fs::create_directories(base);
        const Volume ct = rampCt({8, 6, 4});
        writeVolume(ct, base / "ct.nii");
        std::vector<std::int64_t> raw(ct.grid.voxelCount(), 0);
        for (std::size_t i = 0; i < raw.size(); ++i)
            raw[i] = (i % 8) < 3 ? 1 : (i % 8) > 5 ? 2 : 0;
        writeLabelMap(makeLabelMap(ct.grid, ScalarType::UInt8, raw, "base"), base / "labels.nii");
        writeBytes(base / "anatomy.xml", kBaseAnatomy);
        m_base = baseSpec(root);
    }

    std::vector<HostileCase> take() { return std::move(m_cases); }
    const DatasetSpec& base() const { return m_base; }

    // A case whose files `write` puts into its folder; `configure` points the spec at them.
    HostileCase& add(const std::string& name, const std::string& input, std::vector<std::string> fragments,
                     Outcome outcome = Outcome::Rejected)
    {
        if (!m_names.insert(name).second)
            throw std::logic_error("hostile case " + name + " given twice");
        HostileCase c;
        c.name = name;
        c.input = input;
        c.outcome = outcome;
        c.fragments = std::move(fragments);
        c.spec = m_base;
        fs::create_directories(m_root / name);
        m_cases.push_back(std::move(c));
        return m_cases.back();
    }
    fs::path file(const HostileCase& c, const std::string& fileName) const { return m_root / c.name / fileName; }

    // A CT on its own (no labels, no description), written by `write`.
    void ct(const std::string& name, const std::string& input, const std::string& fileName,
            const std::function<void(const fs::path&)>& write, std::vector<std::string> fragments,
            Outcome outcome = Outcome::Rejected)
    {
        fragments.insert(fragments.begin(), fileName);
        HostileCase& c = add(name, input, std::move(fragments), outcome);
        c.spec = DatasetSpec{};
        c.spec.ct = file(c, fileName);
        write(c.spec.ct);
    }
    void ctText(const std::string& name, const std::string& input, const std::string& fileName,
                const std::string& bytes, std::vector<std::string> fragments)
    {
        ct(
            name, input, fileName, [&](const fs::path& p) { writeBytes(p, bytes); }, std::move(fragments));
    }
    void nifti(const std::string& name, const std::string& input, const std::function<void(NiftiBytes&)>& corrupt,
               std::size_t dataBytes, std::vector<std::string> fragments)
    {
        ct(
            name, input, "ct.nii",
            [&](const fs::path& p) {
                NiftiBytes h({4, 4, 4});
                corrupt(h);
                h.write(p, dataBytes);
            },
            std::move(fragments));
    }
    // A DICOM folder whose slices `write` puts into it; the CT named is the folder, or the file
    // `open` in it (a slice, a DICOMDIR) when given.
    void dicom(const std::string& name, const std::string& input, const std::function<void(const fs::path&)>& write,
               std::vector<std::string> fragments, Outcome outcome = Outcome::Rejected, const std::string& open = {})
    {
        HostileCase& c = add(name, input, std::move(fragments), outcome);
        c.spec = DatasetSpec{};
        const fs::path folder = m_root / c.name / "series";
        fs::create_directories(folder);
        write(folder);
        c.spec.ct = open.empty() ? folder : folder / open;
    }
    // The base CT and labels with this description.
    void anatomy(const std::string& name, const std::string& input, const std::function<void(const fs::path&)>& write,
                 std::vector<std::string> fragments)
    {
        fragments.insert(fragments.begin(), "anatomy.xml");
        HostileCase& c = add(name, input, std::move(fragments));
        c.spec.anatomy = file(c, "anatomy.xml");
        write(c.spec.anatomy);
    }
    void anatomyText(const std::string& name, const std::string& input, const std::string& xml,
                     std::vector<std::string> fragments)
    {
        anatomy(
            name, input, [&](const fs::path& p) { writeBytes(p, xml); }, std::move(fragments));
    }
    // The base CT (unsegmented) with this transfer function.
    void tf(const std::string& name, const std::string& input, const std::function<void(const fs::path&)>& write,
            std::vector<std::string> fragments)
    {
        fragments.insert(fragments.begin(), "tf.json");
        HostileCase& c = add(name, input, std::move(fragments));
        c.spec = DatasetSpec{};
        c.spec.ct = m_base.ct;
        c.spec.tf = file(c, "tf.json");
        write(c.spec.tf);
    }
    // The base data set with this session applied.
    void session(const std::string& name, const std::string& input, const std::function<void(const fs::path&)>& write,
                 std::vector<std::string> fragments, Outcome outcome = Outcome::Rejected)
    {
        fragments.insert(fragments.begin(), "session.json");
        HostileCase& c = add(name, input, std::move(fragments), outcome);
        c.session = file(c, "session.json");
        write(c.session);
    }
    void sessionText(const std::string& name, const std::string& input, const std::string& json,
                     std::vector<std::string> fragments, Outcome outcome = Outcome::Rejected)
    {
        session(
            name, input, [&](const fs::path& p) { writeBytes(p, json); }, std::move(fragments), outcome);
    }

private:
    fs::path m_root;
    DatasetSpec m_base;
    std::vector<HostileCase> m_cases;
    std::set<std::string> m_names;
};

std::string zlibCompressed(const std::string& bytes)
{
    uLongf size = compressBound(static_cast<uLong>(bytes.size()));
    std::string out(size, '\0');
    if (compress(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(bytes.data()),
                 static_cast<uLong>(bytes.size())) != Z_OK)
        throw std::runtime_error("zlib could not compress the test data");
    out.resize(size);
    return out;
}

std::string metaImage(const std::string& fields)
{
    return "ObjectType = Image\n" + fields;
}

std::string nrrd(const std::string& fields)
{
    return "NRRD0004\n" + fields;
}

void addVolumeCases(Builder& b)
{
    b.ct("ct_missing_file", "a CT path that does not exist", "nothing.nii", [](const fs::path&) {}, {"not found"});
    b.ctText("ct_unknown_format", "a text file given as the CT", "notes.txt", "hello", {"unknown volume format"});
    b.nifti("nifti_dim_zero", "NIfTI with 0 voxels along x", [](NiftiBytes& h) { h.set<std::int16_t>(42, 0); }, 0,
            {"not all positive"});
    b.nifti("nifti_dim_negative", "NIfTI with -4 voxels along y", [](NiftiBytes& h) { h.set<std::int16_t>(44, -4); }, 0,
            {"not all positive"});
    b.nifti("nifti_dims_beyond_limit", "NIfTI of 32767^3 voxels (3.5e13)",
            [](NiftiBytes& h) {
                for (std::size_t axis = 0; axis < 3; ++axis)
                    h.set<std::int16_t>(42 + 2 * axis, 32767);
            },
            0, {"exceed the limit"});
    b.nifti("nifti_bitpix_disagrees", "NIfTI int16 datatype with bitpix 32",
            [](NiftiBytes& h) { h.set<std::int16_t>(72, 32); }, 128, {"bitpix 32 disagrees"});
    b.nifti("nifti_unknown_datatype", "NIfTI datatype 1536 (float128)",
            [](NiftiBytes& h) {
                h.set<std::int16_t>(70, 1536);
                h.set<std::int16_t>(72, 128);
            },
            1024, {"datatype 1536 is not supported"});
    b.nifti("nifti_vox_offset_past_end", "NIfTI vox_offset 100000 in a 480-byte file",
            [](NiftiBytes& h) { h.set<float>(108, 100000.0f); }, 128, {"truncated"});
    b.nifti("nifti_vox_offset_huge", "NIfTI vox_offset 1e30", [](NiftiBytes& h) { h.set<float>(108, 1e30f); }, 128,
            {"vox_offset"});
    b.nifti("nifti_vox_offset_nan", "NIfTI vox_offset NaN", [](NiftiBytes& h) { h.set<float>(108, std::nanf("")); },
            128, {"vox_offset"});
    b.nifti("nifti_dim0_9", "NIfTI with dim[0] = 9", [](NiftiBytes& h) { h.set<std::int16_t>(40, 9); }, 128,
            {"dim[0] = 9"});
    b.nifti("nifti_bad_magic", "NIfTI magic 'abc'",
            [](NiftiBytes& h) { std::memcpy(h.bytes.data() + 344, "abc\0", 4); }, 128, {"magic"});
    b.nifti("nifti_truncated_data", "NIfTI with 10 of 128 data bytes", [](NiftiBytes&) {}, 10, {"truncated"});
    b.ct("nifti_gzip_truncated", "gzip NIfTI cut in half", "ct.nii.gz",
         [](const fs::path& p) {
             writeVolume(rampCt({20, 20, 20}), p);
             fs::resize_file(p, fs::file_size(p) / 2);
         },
         {});
    b.ct("ct_all_nan", "float CT whose voxels are all NaN", "ct.nii",
         [](const fs::path& p) {
             Volume v = rampCt({6, 5, 4});
             for (float& f : v.values)
                 f = std::nanf("");
             writeVolume(v, p);
         },
         {"all 120 voxels are NaN"});
    b.ct(
        "ct_some_nan", "float CT with one NaN and one infinite voxel", "ct.nii",
        [](const fs::path& p) {
            Volume v = rampCt({6, 5, 4});
            v.values[3] = std::nanf("");
            v.values[7] = INFINITY;
            writeVolume(v, p);
        },
        {"2 voxels were NaN or infinite"}, Outcome::Warned);
    b.ct(
        "nifti_4d_series", "NIfTI holding 3 volumes (a 4D series): the first is shown", "ct.nii",
        [](const fs::path& p) {
            NiftiBytes h({4, 4, 4});
            h.set<std::int16_t>(40, 4); // dim[0]: four dimensions
            h.set<std::int16_t>(48, 3); // dim[4]: three volumes
            h.write(p, 4 * 4 * 4 * 2 * 3);
        },
        {"holds 3 volumes", "showing the first"}, Outcome::Warned);
    b.ct(
        "nifti_no_orientation", "NIfTI whose qform and sform codes are both 0", "ct.nii",
        [](const fs::path& p) { NiftiBytes({4, 4, 4}).write(p, 4 * 4 * 4 * 2); }, {"left and right are unknown"},
        Outcome::Warned);
    // MetaImage and NRRD carry sizes as text, so they can name sizes NIfTI-1 cannot.
    const std::string uchar = "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
    b.ctText("mha_axis_2pow31", "MetaImage with 2^31 voxels along x", "ct.mha",
             metaImage("NDims = 3\nDimSize = 2147483648 1 1\n" + uchar), {"DimSize"});
    b.ctText("mha_voxel_count_overflows_64bit", "MetaImage of 2^32 x 2^32 x 2^32 voxels (2^96)", "ct.mha",
             metaImage("NDims = 3\nDimSize = 4294967296 4294967296 4294967296\n" + uchar), {"DimSize"});
    b.ctText("mha_ndims_4", "MetaImage with NDims = 4", "ct.mha", metaImage("NDims = 4\nDimSize = 2 2 2 2\n" + uchar),
             {"NDims"});
    b.ctText("mha_unknown_element_type", "MetaImage ElementType MET_QUAD", "ct.mha",
             metaImage("NDims = 3\nDimSize = 2 2 2\nElementType = MET_QUAD\nElementDataFile = LOCAL\n"),
             {"ElementType"});
    b.ctText("mha_file_pattern", "MetaImage data in a printf file pattern", "ct.mha",
             metaImage("NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = s%03d.raw 1 10 0\n"),
             {"pattern"});
    // Compressed inline data: 10 x 3 x 2 bytes called for.
    const std::string zHeader = metaImage("NDims = 3\nDimSize = 10 3 2\nElementType = MET_UCHAR\n"
                                          "CompressedData = True\nElementDataFile = LOCAL\n");
    b.ctText("mha_zlib_preset_dictionary", "MetaImage zlib data asking for a preset dictionary (hung VTK)", "ct.mha",
             zHeader + std::string("\x78\x20\x00\x00\x00\x01\x03\x00", 8), {"preset zlib dictionary"});
    b.ctText("mha_zlib_corrupt", "MetaImage compressed data that is not zlib", "ct.mha", zHeader + "hello, world",
             {"compressed voxel data is corrupt"});
    b.ctText("mha_zlib_short", "MetaImage zlib data of 10 bytes where 60 are called for", "ct.mha",
             zHeader + zlibCompressed(std::string(10, '\x05')), {"holds 10 of the 60 bytes"});
    b.ctText("mha_zlib_truncated", "MetaImage zlib data cut short", "ct.mha",
             zHeader + zlibCompressed(std::string(60, '\x05')).substr(0, 6), {"truncated"});
    b.ctText("mha_local_miscased", "MetaImage 'ElementDataFile = lOCAL' (MetaIO reads it as a file name)", "ct.mha",
             metaImage("NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = lOCAL\n"),
             {"data file", "lOCAL", "is missing"});
    b.ctText("mha_nul_byte", "MetaImage key with a NUL byte (MetaIO saw another key than we did)", "ct.mha",
             metaImage(std::string("NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile\0 = x\n"
                                   "ElementDataFile = LOCAL\n",
                                   95) +
                       std::string(8, '\0')),
             {"NUL byte"});
    b.ctText("mha_long_line", "MetaImage Comment of 300 characters (VTK copies values into 255-byte buffers)", "ct.mha",
             metaImage("NDims = 3\nComment = " + std::string(300, 'c') +
                       "\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + std::string(8, '\0')),
             {"longer than 254 characters"});
    b.ctText("mha_long_key", "MetaImage key of 100 characters (a 355-byte one overflowed a buffer in VTK)", "ct.mha",
             metaImage("NDims = 3\n" + std::string(100, 'B') +
                       " = 1\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
                       "ElementDataFile = LOCAL\n" +
                       std::string(8, '\0')),
             {"longer than 64 characters"});
    b.ctText("mha_no_data_file", "MetaImage without ElementDataFile", "ct.mha",
             metaImage("NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"), {"ElementDataFile"});
    // Degenerate voxel axes are refused at any scale, and only degenerate ones.
    const std::string nrrdAxes = "type: uchar\ndimension: 3\nspace: right-anterior-superior\nsizes: 10 2 2\n";
    const std::string nrrdData = "\nencoding: raw\n\n" + std::string(40, '\1');
    b.ctText("nrrd_parallel_axes", "NRRD whose first two voxel axes are parallel", "ct.nrrd",
             nrrd(nrrdAxes + "space directions: (1,0,0) (2,0,0) (0,0,1)" + nrrdData), {"degenerate"});
    b.ctText("nrrd_zero_axis", "NRRD with a zero-length voxel axis", "ct.nrrd",
             nrrd(nrrdAxes + "space directions: (1,0,0) (0,0,0) (0,0,1)" + nrrdData), {"degenerate"});
    b.ctText("nrrd_tiny_coplanar_axes", "NRRD of 1e-4 mm voxels whose axes are coplanar to 1e-12", "ct.nrrd",
             nrrd(nrrdAxes + "space directions: (1e-4,0,0) (0,1e-4,0) (1e-4,1e-4,1e-16)" + nrrdData), {"degenerate"});
    b.ctText("nrrd_axis_2pow31", "NRRD with 2^31 voxels along x", "ct.nrrd",
             nrrd("type: uchar\ndimension: 3\nsizes: 2147483648 1 1\nencoding: raw\n\n"), {"sizes"});
    b.ctText("nrrd_voxel_count_overflows_64bit", "NRRD of 2^32 x 2^32 x 2^32 voxels (2^96)", "ct.nrrd",
             nrrd("type: uchar\ndimension: 3\nsizes: 4294967296 4294967296 4294967296\nencoding: raw\n\n"), {"sizes"});
    b.ctText("nrrd_sizes_before_dimension", "NRRD with sizes before dimension", "ct.nrrd",
             nrrd("type: uchar\nsizes: 20 2 2\ndimension: 3\nencoding: raw\n\n"), {"before 'dimension'"});
    b.ctText("nrrd_bzip2", "NRRD with bzip2 encoding", "ct.nrrd",
             nrrd("type: uchar\ndimension: 3\nsizes: 20 2 2\nencoding: bzip2\n\n"), {"encoding"});
    b.ctText("nrrd_nul_byte", "NRRD header with a NUL byte (made VTK hang)", "ct.nrrd",
             nrrd(std::string("type: uchar\ndimension: 3\nsiz\0es: 20 2 2\nencoding: raw\n\n", 55)), {"NUL"});
    b.ctText("nrrd_field_twice", "NRRD 'data file' given twice (made VTK expand a pattern)", "ct.nrrd",
             nrrd("type: uchar\ndimension: 3\nsizes: 20 2 2\nencoding: raw\ndata file: a.raw\ndatafile: b.raw\n\n"),
             {"given twice"});
    b.ctText("nrrd_indented_field", "NRRD '   sizes' indented (VTK missed it and crashed)", "ct.nrrd",
             nrrd("type: uchar\ndimension: 3\n   sizes: 20 2 2\nencoding: raw\n\n"), {"is not a NRRD field name"});
    b.ctText("nrrd_miscased_field", "NRRD field 'dimEnsion' (crashed VTK)", "ct.nrrd",
             nrrd("type: uchar\ndimEnsion: 3\nsizes: 20 2 2\nencoding: raw\n\n"), {"dimEnsion"});
    std::string deep = "<?xml version=\"1.0\"?><VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 1 0 1\">";
    for (int i = 0; i < 100000; ++i)
        deep += "<a>";
    b.ctText("vti_nested_1e5", "VTI with 10^5 nested elements", "ct.vti", deep, {"nested"});
    {
        // One zlib block of 60 bytes whose compressed size claims 1275068444 bytes.
        std::string blockHeader(16, '\0');
        const std::uint32_t words[4] = {1, 60, 60, 1275068444u};
        std::memcpy(blockHeader.data(), words, sizeof words);
        b.ctText("vti_compressed_block_huge",
                 "VTI zlib block claiming 1.2 GB in a file of 600 bytes (VTK allocated it)", "ct.vti",
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\" "
                 "header_type=\"UInt32\" compressor=\"vtkZLibDataCompressor\">\n<ImageData WholeExtent=\"0 9 0 2 0 1\" "
                 "Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 9 0 2 0 1\">\n<PointData Scalars=\"s\">\n"
                 "<DataArray type=\"UInt8\" Name=\"s\" format=\"appended\" offset=\"0\"/>\n</PointData>\n</Piece>\n"
                 "</ImageData>\n<AppendedData encoding=\"raw\">\n_" +
                     blockHeader + "\n</AppendedData>\n</VTKFile>\n",
                 {"claims 1275068444 bytes"});
    }
    b.ct("vti_truncated", "VTI with its appended data cut", "ct.vti",
         [](const fs::path& p) {
             writeVolume(rampCt({8, 8, 8}), p);
             fs::resize_file(p, fs::file_size(p) - 200);
         },
         {});
}

void addDicomCases(Builder& b)
{
    b.dicom(
        "dicom_mixed_series", "DICOM folder with slices of two series",
        [](const fs::path& d) {
            for (int s = 0; s < 3; ++s)
                writeDicomSlice(d / ("a" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.1");
            writeDicomSlice(d / "other.dcm", 0.0, 0, "9.9");
        },
        {"2 series"}, Outcome::Warned);
    b.dicom("dicom_duplicate_positions", "DICOM slices at the same position",
            [](const fs::path& d) {
                writeDicomSlice(d / "a.dcm", 0.0, 0, "1");
                writeDicomSlice(d / "b.dcm", 0.0, 1, "1");
            },
            {"duplicate slice"});
    b.dicom("dicom_missing_slices", "DICOM series with a gap",
            [](const fs::path& d) {
                for (double z : {0.0, 2.0, 4.0, 8.0, 10.0})
                    writeDicomSlice(d / ("s" + std::to_string(static_cast<int>(z)) + ".dcm"), z, 0, "1");
            },
            {"missing slices"});
    b.dicom("dicom_non_parallel", "DICOM slices tilted against each other",
            [](const fs::path& d) {
                const double tilted[6] = {1, 0, 0, 0, 0.8, 0.6};
                writeDicomSlice(d / "a.dcm", 0.0, 0, "1");
                writeDicomSlice(d / "b.dcm", 2.0, 1, "1", 12, tilted);
            },
            {"non-parallel"});
    b.dicom("dicom_different_sizes", "DICOM slices of 12 and 16 columns",
            [](const fs::path& d) {
                writeDicomSlice(d / "a.dcm", 0.0, 0, "1");
                writeDicomSlice(d / "b.dcm", 2.0, 1, "1", 16);
            },
            {"pixels"});
    b.dicom("dicom_no_images", "a folder of non-DICOM files given as the CT",
            [](const fs::path& d) { writeBytes(d / "readme.txt", "no images here"); }, {"series"});

    // Header fields GDCM's image reader asserts on (an abort, as Debian builds it): refused by
    // core/io/DicomFileCheck before GDCM sees them. Each a single slice, edited after writing.
    const auto editedSlice = [&b](const std::string& name, const std::string& input,
                                  const std::function<void(const fs::path&)>& edit,
                                  std::vector<std::string> fragments) {
        b.dicom(
            name, input,
            [&edit](const fs::path& d) {
                writeDicomSlice(d / "slice.dcm", 0.0, 0, "1");
                edit(d / "slice.dcm");
            },
            std::move(fragments));
    };
    editedSlice("dicom_bits_allocated_1", "a 1-bit slice (Bits Allocated 1, as in a DICOM SEG), under a CT SOP class",
                [](const fs::path& f) {
                    editDicomField(f, 0x0028, 0x0100, "US", usBytes(1));
                    editDicomField(f, 0x0028, 0x0101, "US", usBytes(1));
                    editDicomField(f, 0x0028, 0x0102, "US", usBytes(0));
                },
                {"slice.dcm", "an image (CT Image Storage)", "Bits Allocated (0028,0100) is 1"});
    editedSlice("dicom_rt_dose_without_frame_count",
                "an RT dose grid with Grid Frame Offset Vector but no Number of Frames",
                [](const fs::path& f) {
                    editDicomField(f, 0x0008, 0x0016, "UI", std::string("1.2.840.10008.5.1.4.1.1.481.2") + '\0');
                    editDicomField(f, 0x3004, 0x000c, "DS", "0\\2 ");
                    editDicomField(f, 0x0028, 0x0008, "");
                },
                {"slice.dcm", "an RT dose grid", "Number of Frames (0028,0008) is missing"});
    editedSlice("dicom_samples_per_pixel_2", "Samples per Pixel 2 (DICOM allows 1, 3 or 4)",
                [](const fs::path& f) { editDicomField(f, 0x0028, 0x0002, "US", usBytes(2)); },
                {"slice.dcm", "Samples per Pixel (0028,0002) is 2"});
    editedSlice("dicom_pixel_representation_5", "Pixel Representation 5 (DICOM allows 0 or 1)",
                [](const fs::path& f) { editDicomField(f, 0x0028, 0x0103, "US", usBytes(5)); },
                {"slice.dcm", "Pixel Representation (0028,0103) is 5"});
    editedSlice("dicom_rows_of_4_bytes", "Rows (a 2-byte US) holding 4 bytes",
                [](const fs::path& f) { editDicomField(f, 0x0028, 0x0010, "UL", std::string("\x08\0\0\0", 4)); },
                {"slice.dcm", "Rows (0028,0010) holds 4 bytes instead of one 2-byte number"});
    editedSlice("dicom_colour", "an RGB slice (3 samples per pixel)",
                [](const fs::path& f) {
                    editDicomField(f, 0x0028, 0x0002, "US", usBytes(3));
                    editDicomField(f, 0x0028, 0x0004, "CS", "RGB ");
                },
                {"slice.dcm", "a colour image", "RGB"});
    editedSlice("dicom_multi_frame", "a slice that claims 2 frames",
                [](const fs::path& f) { editDicomField(f, 0x0028, 0x0008, "IS", "2 "); },
                {"slice.dcm", "a multi-frame image", "2 frames"});
    editedSlice("dicom_structured_report", "a structured report (no pixels) given as the CT",
                [](const fs::path& f) {
                    editDicomField(f, 0x0008, 0x0016, "UI", std::string("1.2.840.10008.5.1.4.1.1.88.11") + '\0');
                    editDicomField(f, 0x7fe0, 0x0010, "");
                    editDicomField(f, 0x0028, 0x0010, "");
                },
                {"slice.dcm", "a structured report (Basic Text SR"});
}

// A disc's layout: DICOMDIR at the top, 3 slices of one series in PT000000/ST000000/SE000000 and
// one of another in SE000001, the file names without extension.
void writeDiscLayout(const fs::path& top)
{
    const fs::path study = top / "PT000000" / "ST000000";
    fs::create_directories(study / "SE000000");
    fs::create_directories(study / "SE000001");
    writeDicomDir(top / "DICOMDIR");
    for (int s = 0; s < 3; ++s)
        writeDicomSlice(study / "SE000000" / ("IM00000" + std::to_string(s)), 2.0 * s, s, "1.2");
    writeDicomSlice(study / "SE000001" / "IM000000", 0.0, 0, "3.4");
}

// DICOM series that are valid but unusual: each opens, with a warning saying what was assumed
// or left out, or is refused saying what it is and what to do.
void addDicomGeometryCases(Builder& b)
{
    const double t = 15.0 * 3.14159265358979323846 / 180.0;
    const double tilted[6] = {1, 0, 0, 0, std::cos(t), std::sin(t)};
    b.dicom(
        "dicom_gantry_tilt", "DICOM slices tilted 15 degrees about x whose positions step along z (a gantry tilt)",
        [&tilted](const fs::path& d) {
            for (int s = 0; s < 4; ++s)
                writeDicomSlice(d / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1", 12, tilted);
        },
        {"gantry tilt of 15.0 degrees", "sheared (as recorded)"}, Outcome::Warned);
    b.dicom("dicom_tilt_irregular", "gantry-tilted DICOM slices, one shifted 3 mm within its plane",
            [&tilted](const fs::path& d) {
                for (int s = 0; s < 4; ++s)
                    writeDicomSlice(d / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1", 12, tilted,
                                    {s == 2 ? -17.0 : -20.0, 30.0});
            },
            {"s2.dcm", "regular grid"});
    b.dicom("dicom_enhanced_ct", "an Enhanced CT file: 6 frames in one file, the geometry in functional groups",
            [](const fs::path& d) { writeEnhancedCt(d / "enhanced.dcm", 6); },
            {"enhanced.dcm", "an enhanced multi-frame CT image", "6 frames", "dcm2niix"});
    b.dicom("dicom_disc_layout", "a disc's layout: DICOMDIR, slices in PT000000/ST000000/SE00000x, two series",
            writeDiscLayout, {"2 series", "the largest (3 slices", "SE000001"}, Outcome::Warned);
    b.dicom("dicom_dicomdir_named", "the DICOMDIR file of a disc's layout named as the CT", writeDiscLayout,
            {"2 series", "the largest (3 slices", "SE000001"}, Outcome::Warned, "DICOMDIR");
    b.dicom(
        "dicom_without_positions", "DICOM slices without Image Position (Patient), in Instance Number order",
        [](const fs::path& d) {
            for (int s = 0; s < 3; ++s) {
                const fs::path f = d / ("s" + std::to_string(s) + ".dcm");
                writeDicomSlice(f, 2.0 * s, s, "1");
                editDicomField(f, 0x0020, 0x0032, "");
            }
        },
        {"no Image Position (Patient)", "Instance Number order", "assumed position"}, Outcome::Warned);
    b.dicom("dicom_one_without_position", "one DICOM slice of three without Image Position (Patient)",
            [](const fs::path& d) {
                for (int s = 0; s < 3; ++s)
                    writeDicomSlice(d / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1");
                editDicomField(d / "s1.dcm", 0x0020, 0x0032, "");
            },
            {"s1.dcm", "no Image Position (Patient)"});
    b.dicom(
        "dicom_named_file_broken_siblings",
        "one DICOM slice named; beside its series a damaged file and a larger other series",
        [](const fs::path& d) {
            for (int s = 0; s < 3; ++s)
                writeDicomSlice(d / ("a" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1");
            for (int s = 0; s < 4; ++s)
                writeDicomSlice(d / ("b" + std::to_string(s) + ".dcm"), 2.0 * s, s, "2");
            writeBytes(d / "broken.dcm", std::string(300, '\x7f'));
        },
        {"the one of a1.dcm (3 slices", "broken.dcm"}, Outcome::Warned, "a1.dcm");
    b.dicom("dicom_damaged_middle_slice", "a DICOM series whose middle slice is damaged beyond reading",
            [](const fs::path& d) {
                for (int s = 0; s < 5; ++s)
                    writeDicomSlice(d / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1");
                writeBytes(d / "s2.dcm", std::string(300, '\x7f'));
            },
            {"missing slices", "s2.dcm could not be read"});
}

void addLabelCases(Builder& b)
{
    {
        HostileCase& c = b.add("labels_other_grid", "label map of 2 mm voxels for a CT of 1.5 mm voxels",
                               {"labels.nii", "different grid", "spacing 2x2x2 vs 1.5x1.5x1.5 mm"});
        Volume other = rampCt({6, 4, 3});
        other.grid.voxelToWorld = glm::dmat4(2.0);
        other.grid.voxelToWorld[3] = glm::dvec4(-6.0, -4.5, -3.0, 1.0);
        writeLabelMap(makeLabelMap(other.grid, ScalarType::UInt8, std::vector<std::int64_t>(72, 1), "t"),
                      b.file(c, "labels.nii"));
        c.spec.labels = b.file(c, "labels.nii");
        c.spec.anatomy.clear();
    }
    // The base labels on a grid moved by `change`; `name` and the rest as for add().
    const auto movedLabels = [&](const std::string& name, const std::string& input, std::vector<std::string> fragments,
                                 Outcome outcome, const std::function<void(VolumeGrid&)>& change) {
        HostileCase& c = b.add(name, input, std::move(fragments), outcome);
        const Volume ct = rampCt({8, 6, 4});
        VolumeGrid grid = ct.grid;
        change(grid);
        std::vector<std::int64_t> raw(grid.voxelCount(), 0);
        for (std::size_t i = 0; i < raw.size(); ++i)
            raw[i] = (i % 3) == 0 ? 1 : 2;
        writeLabelMap(makeLabelMap(grid, ScalarType::UInt8, raw, "t"), b.file(c, "labels.nii"));
        c.spec.labels = b.file(c, "labels.nii");
    };
    movedLabels("labels_sheared_affine", "label map whose affine is sheared by 0.3 (corners 1.35 mm off)",
                {"labels.nii", "different grid", "corner (7, 5, 3) is 1.35 mm from the CT's voxel (7, 5, 3)"},
                Outcome::Rejected, [](VolumeGrid& g) { g.voxelToWorld[2][0] = 0.3 * 1.5; });
    movedLabels("labels_half_voxel_off", "label map moved by half a voxel along x",
                {"labels.nii", "its origin is (0.5, 0, 0) voxels off the CT's voxel centres"}, Outcome::Rejected,
                [](VolumeGrid& g) { g.voxelToWorld[3][0] += 0.75; });
    movedLabels("labels_cropped", "label map cropped to a 5 x 4 x 2 box of the CT's grid (3D Slicer's default)",
                {"labels.nii", "covers 5x4x2 of the CT's 8x6x4 voxels", "placed at voxel offset (2, 1, 1)"},
                Outcome::Warned, [](VolumeGrid& g) {
                    g.dims = {5, 4, 2};
                    g.voxelToWorld[3] = g.voxelToWorld * glm::dvec4(2.0, 1.0, 1.0, 1.0);
                });
    movedLabels("labels_reach_outside", "label map on the CT's lattice reaching 2 voxels beyond it along x",
                {"labels.nii", "reaches outside the CT", "cropped to the CT", "labelled voxels outside the CT"},
                Outcome::Warned, [](VolumeGrid& g) {
                    g.dims = {8, 6, 4};
                    g.voxelToWorld[3] = g.voxelToWorld * glm::dvec4(2.0, 0.0, 0.0, 1.0);
                });
    // A folder of masks, `offGrid` of which are on 2 mm voxels instead of the CT's 1.5 mm.
    const auto maskFolder = [&](const std::string& name, const std::string& input, std::vector<std::string> fragments,
                                Outcome outcome, int offGrid) {
        HostileCase& c = b.add(name, input, std::move(fragments), outcome);
        const fs::path folder = b.file(c, "masks");
        fs::create_directories(folder);
        const char* names[] = {"kidney_left", "liver", "spleen"};
        for (int m = 0; m < 3; ++m) {
            Volume v = rampCt({8, 6, 4});
            if (m >= 3 - offGrid)
                v.grid.voxelToWorld[0][0] = v.grid.voxelToWorld[1][1] = v.grid.voxelToWorld[2][2] = 2.0;
            std::vector<std::int64_t> raw(v.grid.voxelCount(), 0);
            for (std::size_t i = static_cast<std::size_t>(m); i < raw.size(); i += 3)
                raw[i] = 1;
            writeLabelMap(makeLabelMap(v.grid, ScalarType::UInt8, raw, "t"), folder / (std::string(names[m]) + ".nii"));
        }
        c.spec.labels = folder;
        c.spec.anatomy.clear();
    };
    maskFolder(
        "masks_one_off_grid", "mask folder with one of three masks on 2 mm voxels",
        {"masks", "1 of 3 masks were left out, not on the CT's grid: spleen.nii", "spacing 2x2x2 vs 1.5x1.5x1.5"},
        Outcome::Warned, 1);
    maskFolder("masks_all_off_grid", "mask folder whose three masks are all on 2 mm voxels",
               {"masks", "none of the 3 masks is on the CT's grid", "kidney_left.nii"}, Outcome::Rejected, 3);
    // 3D Slicer segmentations: a 12 x 6 x 4 CT (NRRD needs more than 9 voxels along x) and a
    // seg.nrrd cropped to x 2..11 as Slicer saves it.
    const auto slicerSeg = [&](const std::string& name, const std::string& input, std::vector<std::string> fragments,
                               Outcome outcome, const std::vector<std::string>& keyValues, int layers) {
        HostileCase& c = b.add(name, input, std::move(fragments), outcome);
        const Volume ct = rampCt({12, 6, 4});
        writeVolume(ct, b.file(c, "ct.nii"));
        glm::dmat4 segGrid = ct.grid.voxelToWorld;
        segGrid[3] = segGrid * glm::dvec4(2.0, 0.0, 0.0, 1.0);
        std::vector<std::uint16_t> values(10 * 6 * 4, 0);
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = static_cast<std::uint16_t>(i % 10 < 4 ? 1 : i % 10 > 6 ? 2 : 0);
        writeNrrdLabels(b.file(c, "Segmentation.seg.nrrd"), {10, 6, 4}, segGrid, values, keyValues, layers);
        c.spec.ct = b.file(c, "ct.nii");
        c.spec.labels = b.file(c, "Segmentation.seg.nrrd");
        c.spec.anatomy.clear();
    };
    const std::vector<std::string> segments = {
        "Segment0_ID:=Segment_1", "Segment0_Name:=liver",        "Segment0_Color:=0.866667 0.509804 0.396078",
        "Segment0_LabelValue:=1", "Segment0_Layer:=0",           "Segment1_ID:=Segment_2",
        "Segment1_Name:=spleen",  "Segment1_Color:=0.6 0.2 0.8", "Segment1_LabelValue:=2",
        "Segment1_Layer:=0"};
    slicerSeg("slicer_seg_cropped", "3D Slicer .seg.nrrd cropped to x 2..11 of a 12 x 6 x 4 CT",
              {"Segmentation.seg.nrrd", "placed at voxel offset (2, 0, 0)"}, Outcome::Warned, segments, 1);
    {
        std::vector<std::string> layered = segments;
        layered.back() = "Segment1_Layer:=1";
        slicerSeg("slicer_seg_two_layers", "3D Slicer .seg.nrrd with two layers (a 4D NRRD of overlapping segments)",
                  {"Segmentation.seg.nrrd", "2 layers", "export it as a label map"}, Outcome::Rejected, layered, 2);
    }
    {
        std::vector<std::string> badColour = segments;
        badColour[2] = "Segment0_Color:=221 130 101";
        slicerSeg("slicer_seg_bad_colour", "3D Slicer .seg.nrrd with a segment colour of 0..255 numbers",
                  {"Segmentation.seg.nrrd", "Segment0_Color", "three numbers 0..1"}, Outcome::Rejected, badColour, 1);
    }
    {
        HostileCase& c =
            b.add("labels_fractional", "label map with the value 0.5 (a probability map)", {"labels.nii", "integer"});
        Volume v = rampCt({8, 6, 4});
        for (float& f : v.values)
            f = 1.0f;
        v.values[2] = 0.5f;
        writeVolume(v, b.file(c, "labels.nii"));
        c.spec.labels = b.file(c, "labels.nii");
        c.spec.anatomy.clear();
    }
    {
        HostileCase& c =
            b.add("labels_too_many_values", "label map with 70000 distinct values (16-bit segment indices)",
                  {"labels.nii", "65535"});
        const glm::ivec3 dims{50, 40, 35};
        const Volume ct = rampCt(dims);
        writeVolume(ct, b.file(c, "ct.nii"));
        NiftiBytes h(dims, 8, 32);                          // int32
        for (std::size_t pixdim = 1; pixdim <= 3; ++pixdim) // the CT's 1.5 mm spacing
            h.set<float>(76 + 4 * pixdim, 1.5f);
        std::ofstream out(b.file(c, "labels.nii"), std::ios::binary);
        out.write(h.bytes.data(), static_cast<std::streamsize>(h.bytes.size()));
        for (std::int32_t i = 1; i <= dims.x * dims.y * dims.z; ++i)
            out.write(reinterpret_cast<const char*>(&i), 4);
        c.spec.ct = b.file(c, "ct.nii");
        c.spec.labels = b.file(c, "labels.nii");
        c.spec.anatomy.clear();
    }
}

void addAnatomyCases(Builder& b)
{
    b.anatomyText("anatomy_not_well_formed", "XML with an unclosed element",
                  "<group><name>Body</name><label><id>1</id></group>", {"malformed XML"});
    b.anatomyText("anatomy_wrong_root", "XML whose root is not <group>", "<organs/>", {"expected <group>"});
    b.anatomy("anatomy_nested_1e5", "10^5 nested groups",
              [](const fs::path& p) {
                  std::string xml;
                  for (int i = 0; i < 100000; ++i)
                      xml += "<group>";
                  for (int i = 0; i < 100000; ++i)
                      xml += "</group>";
                  writeBytes(p, xml);
              },
              {"nested more than 64 levels"});
    b.anatomy("anatomy_1e6_labels", "10^6 labels (a label map holds at most 65535 structures)",
              [](const fs::path& p) {
                  std::ofstream out(p, std::ios::binary);
                  out << "<group><name>Body</name>\n";
                  for (int i = 1; i <= 1000000; ++i)
                      out << "<label><id>" << i << "</id><caption>S" << i << "</caption></label>\n";
                  out << "</group>\n";
              },
              {"more than 65535 labels"});
    b.anatomyText("anatomy_duplicate_ids", "two labels with id 1",
                  anatomyWith("<label><id>1</id><caption>A</caption></label>\n"
                              "<label><id>1</id><caption>B</caption></label>\n"),
                  {":4:", "duplicate label id 1"});
    b.anatomyText("anatomy_negative_id", "label id -3", anatomyWith("<label><id>-3</id><caption>A</caption></label>\n"),
                  {"negative"});
    b.anatomyText("anatomy_id_out_of_range", "label id 10^30",
                  anatomyWith("<label><id>1000000000000000000000000000000</id><caption>A</caption></label>\n"),
                  {"out of range"});
    b.anatomyText("anatomy_id_not_integer", "label id 1.5",
                  anatomyWith("<label><id>1.5</id><caption>A</caption></label>\n"), {"not an integer"});
    b.anatomyText("anatomy_missing_caption", "label without a caption", anatomyWith("<label><id>1</id></label>\n"),
                  {"no <caption>"});
    b.anatomyText("anatomy_bad_colour", "label colour 'mauve'",
                  anatomyWith("<label><id>1</id><caption>A</caption><color>mauve</color></label>\n"), {"colour"});
    b.anatomyText("anatomy_bad_opacity", "label opacity 2",
                  anatomyWith("<label><id>1</id><caption>A</caption><opacity>2</opacity></label>\n"), {"opacity"});
    b.anatomy("anatomy_too_large", "a 65 MiB file given as the description",
              [](const fs::path& p) { writeSparse(p, kMaxAnatomyFileBytes + (1u << 20)); }, {"at most 64 MiB"});
}

void addTransferFunctionCases(Builder& b)
{
    const auto text = [](std::string json) { return [json](const fs::path& p) { writeBytes(p, json); }; };
    b.tf("tf_malformed", "TF JSON cut off", text("{\"color\": [[0,"), {"malformed JSON"});
    b.tf("tf_wrong_shape", "TF colour point of three numbers", text(R"({"color": [[0,0,0]], "opacity": [[0,1]]})"),
         {"array of 4"});
    b.tf("tf_out_of_range", "TF opacity 1.5", text(R"({"color": [[0,0,0,0]], "opacity": [[0,1.5]]})"), {"0..1"});
    b.tf("tf_number_overflow", "TF point at 1e999 HU", text(R"({"color": [[1e999,0,0,0]], "opacity": [[0,1]]})"),
         {"number overflow"});
    b.tf("tf_unsorted", "TF points out of order", text(R"({"color": [[5,0,0,0],[1,0,0,0]], "opacity": [[0,1]]})"),
         {"sorted"});
    b.tf("tf_too_large", "a 17 MiB file given as the TF",
         [](const fs::path& p) { writeSparse(p, kMaxTransferFunctionFileBytes + (1u << 20)); }, {"at most 16 MiB"});
}

void addSessionCases(Builder& b)
{
    b.sessionText("session_malformed", "JSON cut off", "{\"version\": 1, \"camera\": {", {"malformed JSON"});
    b.sessionText("session_not_object", "a JSON array", "[1, 2, 3]", {"must be an object"});
    b.sessionText("session_version_string", "version as a string", R"({"version": "1"})", {"\"version\""});
    b.sessionText("session_future_version", "version 99", R"({"version": 99})", {"update Vesalius"});
    b.sessionText("session_distance_string", "camera distance as a string",
                  R"({"version": 1, "camera": {"distance_mm": "far"}})", {"camera.distance_mm", "must be a number"});
    b.sessionText("session_distance_overflow", "camera distance 1e999 (infinite)",
                  R"({"version": 1, "camera": {"distance_mm": 1e999}})", {"number overflow", "1e999"});
    b.sessionText("session_zero_quaternion", "camera orientation (0, 0, 0, 0)",
                  R"({"version": 1, "camera": {"orientation_wxyz": [0, 0, 0, 0]}})", {"not a rotation"});
    b.sessionText("session_settings_array", "settings as an array", R"({"version": 1, "settings": [1]})",
                  {"settings", "must be an object"});
    b.sessionText("session_bad_shading", "shading 'toon'", R"({"version": 1, "settings": {"shading": "toon"}})",
                  {"expected none, blinn-phong or tone"});
    b.sessionText("session_lens_strings", "lens centre of strings", R"({"version": 1, "lens": {"centre": ["a", "b"]}})",
                  {"lens.centre"});
    b.sessionText("session_segments_object", "segments as an object", R"({"version": 1, "segments": {"a": 1}})",
                  {"segments", "must be an array"});
    b.sessionText("session_label_string", "segment label as a string",
                  R"({"version": 1, "segments": [{"label": "liver"}]})", {"segments[0].label"});
    b.sessionText("session_bad_visibility", "segment visibility 'faint'",
                  R"({"version": 1, "segments": [{"label": 1, "visibility": "faint"}]})",
                  {"expected visible, ghosted or hidden"});
    b.session("session_huge_segments", "70000 segment entries (a scene has at most 65536)",
              [](const fs::path& p) {
                  std::ofstream out(p, std::ios::binary);
                  out << "{\"version\": 1, \"segments\": [";
                  for (int i = 0; i < 70000; ++i)
                      out << (i ? "," : "") << "{\"label\": " << i << "}";
                  out << "]}";
              },
              {"holds 70000 entries"});
    b.session("session_huge_vector", "a background colour of 10^6 numbers",
              [](const fs::path& p) {
                  std::ofstream out(p, std::ios::binary);
                  out << "{\"version\": 1, \"settings\": {\"background\": [";
                  for (int i = 0; i < 1000000; ++i)
                      out << (i ? ",0" : "0");
                  out << "]}}";
              },
              {"settings.background", "array of three numbers"});
    b.session("session_nested_1e5", "segments nested 10^5 arrays deep",
              [](const fs::path& p) {
                  writeBytes(p, "{\"version\": 1, \"segments\": [" + std::string(100000, '[') +
                                    std::string(100000, ']') + "]}");
              },
              {"segments[0]", "must be an object"});
    b.session("session_too_large", "a 65 MiB file given as the session",
              [](const fs::path& p) { writeSparse(p, kMaxSessionFileBytes + (1u << 20)); }, {"at most 64 MiB"});
    b.session(
        "session_many_unknown_labels", "10^5 segments whose labels the data lacks",
        [](const fs::path& p) {
            std::ofstream out(p, std::ios::binary);
            out << "{\"version\": 1, \"segments\": [";
            for (int i = 0; i < 60000; ++i)
                out << (i ? "," : "") << "{\"label\": " << 1000000 + i << "}";
            out << "]}";
        },
        {"labels 1000000", "and 59995 more are not in the loaded data"}, Outcome::Warned);
    b.session(
        "session_many_unknown_keys", "10^5 unknown keys",
        [](const fs::path& p) {
            std::ofstream out(p, std::ios::binary);
            out << "{\"version\": 1";
            for (int i = 0; i < 100000; ++i)
                out << ", \"k" << i << "\": 0";
            out << "}";
        },
        {"unknown keys", "and 99995 more ignored"}, Outcome::Warned);
}

} // namespace

DatasetSpec baseSpec(const fs::path& dir)
{
    DatasetSpec spec;
    spec.ct = dir / "base" / "ct.nii";
    spec.labels = dir / "base" / "labels.nii";
    spec.anatomy = dir / "base" / "anatomy.xml";
    return spec;
}

std::vector<HostileCase> writeCatalogue(const fs::path& dir)
{
    Builder b(dir);
    addVolumeCases(b);
    addDicomCases(b);
    addDicomGeometryCases(b);
    addLabelCases(b);
    addAnatomyCases(b);
    addTransferFunctionCases(b);
    addSessionCases(b);
    return b.take();
}

const char* toString(Outcome outcome)
{
    return outcome == Outcome::Rejected ? "rejected" : "warned";
}

} // namespace ves::hostile
