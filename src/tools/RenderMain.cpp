// vesalius-render (T1): the renderer without a window, through EGL. Renders a data set and a
// session to PNG; with --frames N it orbits the camera and prints the median frame time; with
// --slice it renders a cross-section on the CPU instead (core/slice, no GL needed). A data set
// (not the phantom) is loaded by vesalius-probe in a process of its own first, so that a reader
// crash is a message and exit status 1, never a signal.
#include <algorithm>
#include <chrono>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <locale>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/SettingRanges.hpp"
#include "core/Version.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/Dataset.hpp"
#include "core/io/DatasetProbe.hpp"
#include "core/io/Samples.hpp"
#include "core/io/SessionFile.hpp"
#include "core/labels/LabelCoherence.hpp"
#include "core/lesson/LessonPlayback.hpp"
#include "core/model/AnatomyExport.hpp"
#include "core/model/RenderSettingsSchema.hpp"
#include "core/slice/SliceImage.hpp"
#include "core/util/HugePageMalloc.hpp"
#include "core/util/Strings.hpp"
#include "render/LabelOverlay.hpp"
#include "render/SelectionOutline.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/CutOptions.hpp"
#include "tools/EglContext.hpp"
#include "tools/LessonPinOptions.hpp"
#include "tools/OffscreenTarget.hpp"
#include "tools/RenderOutputs.hpp"
#include "tools/RenderUsage.hpp"

namespace {

struct Options {
    ves::DatasetSpec data;
    std::string session;
    std::string lesson; // --lesson: a built-in id or a file
    int lessonStep = 1; // --step, from 1
    bool stepGiven = false;
    int width = 512, height = 512;
    std::optional<ves::StandardView> view;
    std::string out = "vesalius.png";
    bool outGiven = false;
    std::string anatomyOut;
    int frames = 0;
    std::vector<double> lens;
    std::vector<std::pair<glm::dvec2, std::string>> pins; // --pin: viewport point, note
    // Render settings given on the command line, in order: applied over the session's.
    std::vector<std::function<void(ves::RenderSettings&)>> settingEdits;
    std::vector<std::pair<std::string, std::string>> segmentEdits; // (action, query)
    std::string idMapOut;
    bool labelsOverlay = false;
    std::string layoutOut, select, language;
    double fontPx = 13.0;
    int labelCoherenceDegrees = 0;
    ves::RayMarchPath path = ves::RayMarchPath::Auto;
    bool sizeGiven = false;
    // --slice: the orientation and, when given, the position in mm along the world normal.
    std::optional<ves::SliceOrientation> slice;
    std::optional<double> slicePositionMm;
    ves::SliceStyle sliceStyle;
    bool sliceLabelsGiven = false, windowGiven = false;
    ves::CutOptions cuts; // --cut, --crop, --cut-face (tools/CutOptions.hpp)
};

[[noreturn]] void usageError(const std::string& message)
{
    std::cerr << "vesalius-render: " << message << "\n\n";
    ves::printRenderUsage(std::cerr);
    std::exit(2);
}

double parseNumber(const std::string& option, const std::string& text)
{
    const std::optional<double> v = ves::parseNumber(text);
    if (!v)
        usageError(option + " needs a number, got '" + text + "'");
    return *v;
}

// A number within its declared range (core/SettingRanges.hpp); `what` names it in the message.
double parseNumber(const std::string& what, const std::string& text, const ves::NumericRange& range)
{
    const double v = parseNumber(what, text);
    if (!range.contains(v))
        usageError(what + " must be in " + range.text() + ", got '" + text + "'");
    return v;
}

// `ranges.size()` comma-separated numbers, each within its range; `names` names them in messages.
std::vector<double> parseList(const std::string& option, const std::string& text,
                              const std::vector<std::pair<const char*, ves::NumericRange>>& items)
{
    std::vector<std::string> texts;
    std::string item;
    std::istringstream in(text);
    while (std::getline(in, item, ','))
        texts.push_back(item);
    if (texts.size() != items.size())
        usageError(option + " needs " + std::to_string(items.size()) + " comma-separated numbers, got '" + text + "'");
    std::vector<double> values;
    for (std::size_t i = 0; i < items.size(); ++i)
        values.push_back(parseNumber(option + " " + items[i].first, texts[i], items[i].second));
    return values;
}

// A render-setting option of the schema (core/model/RenderSettingsSchema.hpp): checks the value now
// (exit 2 with the message) and records it for applyOptions. False when `arg` is none of them.
template <typename Value> bool parseSettingOption(const std::string& arg, const Value& value, Options& o)
{
    if (arg.rfind("--", 0) != 0)
        return false;
    const std::string_view name = std::string_view(arg).substr(2);
    for (const ves::SettingField& field : ves::renderSettingFields())
        if (field.option == name) {
            const std::string text = value();
            ves::RenderSettings check;
            if (const auto error = ves::applySettingText(field, arg, text, check))
                usageError(*error);
            o.settingEdits.emplace_back(
                [&field, arg, text](ves::RenderSettings& s) { (void)ves::applySettingText(field, arg, text, s); });
            return true;
        }
    for (const ves::SettingGroup& group : ves::renderSettingGroups())
        if (group.option == name) {
            const std::string text = value();
            ves::RenderSettings check;
            if (const auto error = ves::applyGroupText(group, text, check))
                usageError(*error);
            o.settingEdits.emplace_back(
                [&group, text](ves::RenderSettings& s) { (void)ves::applyGroupText(group, text, s); });
            return true;
        }
    return false;
}

Options parse(int argc, char** argv)
{
    Options o;
    bool explicitPhantom = false;
    std::string sample; // --sample NAME
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                usageError(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") {
            ves::printRenderUsage(std::cout);
            std::exit(0);
        } else if (arg == "--version") {
            std::cout << ves::kVersionLine << '\n';
            std::exit(0);
        } else if (arg == "--list-lessons") {
            for (const ves::Lesson& lesson : ves::builtInLessons())
                std::cout << lesson.id << '\t' << lesson.title << '\n';
            std::exit(0);
        } else if (arg == "--lesson") {
            o.lesson = value();
        } else if (arg == "--step") {
            o.lessonStep = static_cast<int>(
                parseNumber(arg, value(), ves::NumericRange{1.0, static_cast<double>(ves::kMaxLessonSteps), ""}));
            o.stepGiven = true;
        } else if (arg == "--phantom") {
            explicitPhantom = true;
        } else if (arg == "--sample") {
            sample = value();
        } else if (arg == "--phantom-voxel-mm") {
            o.data.phantomVoxelMm = parseNumber(arg, value(), ves::ranges::kPhantomVoxelMm);
        } else if (arg == "--ct") {
            o.data.ct = value();
        } else if (arg == "--labels") {
            o.data.labels = value();
        } else if (arg == "--anatomy") {
            o.data.anatomy = value();
        } else if (arg == "--classes") {
            o.data.classes = value();
        } else if (arg == "--tf") {
            o.data.tf = value();
        } else if (arg == "--session") {
            o.session = value();
        } else if (arg == "--size") {
            const std::string s = value();
            int w = 0, h = 0;
            char x = 0;
            std::istringstream in(s);
            if (!(in >> w >> x >> h) || x != 'x' || !in.eof() || !ves::ranges::kImageSizePx.contains(w) ||
                !ves::ranges::kImageSizePx.contains(h))
                usageError("--size needs WxH, each in " + ves::ranges::kImageSizePx.text() + ", got '" + s + "'");
            o.width = w;
            o.height = h;
            o.sizeGiven = true;
        } else if (arg == "--view") {
            const std::string v = value();
            o.view = ves::standardViewFromString(v);
            if (!o.view)
                usageError("unknown view '" + v + "'");
        } else if (arg == "--lens") {
            o.lens = parseList(
                arg, value(),
                {{"X", ves::ranges::kLensCentre}, {"Y", ves::ranges::kLensCentre}, {"R", ves::ranges::kLensRadius}});
        } else if (arg == "--pin") {
            const std::string v = value();
            const std::size_t colon = v.find(':');
            const std::vector<double> xy =
                parseList(arg, v.substr(0, colon), {{"X", ves::ranges::kLensCentre}, {"Y", ves::ranges::kLensCentre}});
            const std::string note = colon == std::string::npos ? std::string() : v.substr(colon + 1);
            if (note.size() > ves::kMaxPinNoteBytes)
                usageError("--pin: a note has at most " + std::to_string(ves::kMaxPinNoteBytes) + " bytes");
            o.pins.emplace_back(glm::dvec2(xy[0], xy[1]), note);
        } else if (arg == "--hide" || arg == "--ghost" || arg == "--show") {
            o.segmentEdits.emplace_back(arg.substr(2), value());
        } else if (arg == "--importance") {
            o.segmentEdits.emplace_back("importance", value());
        } else if (arg == "--no-jitter") {
            o.settingEdits.emplace_back([](ves::RenderSettings& s) { s.jitter = false; });
        } else if (parseSettingOption(arg, value, o)) {
        } else if (arg == "--path") {
            const std::string v = value();
            if (v == "auto")
                o.path = ves::RayMarchPath::Auto;
            else if (v == "fragment")
                o.path = ves::RayMarchPath::Fragment;
            else if (v == "compute")
                o.path = ves::RayMarchPath::Compute;
            else
                usageError("unknown path '" + v + "' (auto, fragment or compute)");
        } else if (arg == "--idmap-out") {
            o.idMapOut = value();
        } else if (arg == "--labels-overlay") {
            o.labelsOverlay = true;
        } else if (arg == "--layout-out") {
            o.layoutOut = value();
        } else if (arg == "--select") {
            o.select = value();
        } else if (arg == "--language") {
            o.language = value();
        } else if (arg == "--font-px") {
            o.fontPx = parseNumber(arg, value(), ves::ranges::kFontPx);
        } else if (arg == "--label-coherence") {
            o.labelCoherenceDegrees = static_cast<int>(parseNumber(arg, value(), ves::ranges::kLabelCoherenceDegrees));
        } else if (arg == "--slice") {
            const std::string v = value();
            const std::size_t colon = v.find(':');
            o.slice = ves::sliceOrientationFromString(v.substr(0, colon));
            if (!o.slice)
                usageError("--slice needs axial, coronal or sagittal, optionally with :MM (e.g. axial:-120), got '" +
                           v + "'");
            if (colon != std::string::npos) {
                const std::optional<double> mm = ves::parseNumber(v.substr(colon + 1));
                if (!mm)
                    usageError("--slice " + v + ": the position after ':' must be a number of mm, got '" +
                               v.substr(colon + 1) + "'");
                o.slicePositionMm = *mm;
            }
        } else if (arg == "--window") {
            const std::string v = value();
            const std::optional<ves::CtWindow> window = ves::ctWindowFromString(v);
            if (!window)
                usageError("--window needs soft-tissue, lung, bone or W,L (width > 0 and level in HU, e.g. 400,40), "
                           "got '" +
                           v + "'");
            o.sliceStyle.window = *window;
            o.cuts.window = *window;
            o.windowGiven = true;
        } else if (arg == "--slice-labels") {
            const std::string v = value();
            const std::optional<ves::SliceLabelMode> mode = ves::sliceLabelModeFromString(v);
            if (!mode)
                usageError("--slice-labels needs fill, outline or none, got '" + v + "'");
            o.sliceStyle.labels = *mode;
            o.sliceLabelsGiven = true;
        } else if (arg == "--cut" || arg == "--crop" || arg == "--cut-face") {
            const std::string v = value();
            const std::optional<std::string> error = arg == "--cut"    ? ves::parseCutOption(v, o.cuts)
                                                     : arg == "--crop" ? ves::parseCropOption(v, o.cuts)
                                                                       : ves::parseCutFaceOption(v, o.cuts);
            if (error)
                usageError(*error);
        } else if (arg == "--out") {
            o.out = value();
            o.outGiven = true;
        } else if (arg == "--anatomy-out") {
            o.anatomyOut = value();
        } else if (arg == "--frames") {
            o.frames = static_cast<int>(parseNumber(arg, value(), ves::ranges::kFrameCount));
        } else {
            usageError("unknown argument '" + arg + "'");
        }
    }
    if (explicitPhantom && !o.data.ct.empty())
        usageError("give either --phantom or --ct, not both");
    if (o.stepGiven && o.lesson.empty())
        usageError("--step chooses a step of a lesson; add --lesson ID (see --list-lessons)");
    if (!o.lesson.empty() && !ves::endsWithNoCase(o.lesson, ".json") &&
        !ves::findLesson(ves::builtInLessons(), o.lesson)) {
        std::string ids;
        for (const ves::Lesson& lesson : ves::builtInLessons())
            ids += (ids.empty() ? "" : ", ") + lesson.id;
        usageError("unknown lesson '" + o.lesson + "': the built-in lessons are " + ids +
                   " (or give a lesson file ending in .json)");
    }
    if (!sample.empty()) {
        if (explicitPhantom || !o.data.ct.empty())
            usageError("give one of --sample, --phantom and --ct");
        if (!o.data.labels.empty() || !o.data.anatomy.empty() || !o.data.classes.empty() || !o.data.tf.empty())
            usageError("--sample brings its own labels and names; --labels, --anatomy, --classes and --tf need --ct");
        if (!ves::findSampleInfo(sample))
            usageError("unknown sample '" + sample + "': the samples are " + ves::sampleNames());
        const ves::SampleLookup found = ves::locateSample(sample, ves::sampleRootsBesideExecutable());
        if (!found.spec) { // not a usage error: the command is right, the data is not installed
            std::cerr << "vesalius-render: " << found.error << "\n";
            std::exit(1);
        }
        const double phantomVoxelMm = o.data.phantomVoxelMm;
        o.data = *found.spec;
        o.data.phantomVoxelMm = phantomVoxelMm;
    }
    o.data.phantom = o.data.ct.empty();
    if (o.data.phantom && (!o.data.labels.empty() || !o.data.anatomy.empty() || !o.data.classes.empty()))
        usageError("--labels, --anatomy and --classes need --ct");
    if (o.sliceLabelsGiven && !o.slice)
        usageError("--slice-labels applies to cross-sections; add --slice axial|coronal|sagittal");
    if (o.windowGiven && !o.slice && !o.cuts.any())
        usageError("--window applies to cross-sections and cut faces; add --slice, --cut or --crop");
    if (o.cuts.face && o.cuts.planes.empty() && !o.cuts.crop)
        usageError("--cut-face applies to cut faces; add --cut axial|coronal|sagittal or --crop");
    if (o.slice && o.cuts.any())
        usageError("--cut, --crop and --cut-face cut the 3D view; --slice renders a cross-section");
    if (!o.pins.empty() && !o.labelsOverlay && o.layoutOut.empty())
        usageError("--pin is drawn as a label; add --labels-overlay (or --layout-out)");
    if (o.slice && !o.pins.empty())
        usageError("--pin marks a surface of the 3D view; --slice renders a cross-section");
    if (o.slice && (o.frames > 0 || o.labelCoherenceDegrees > 0 || o.view || !o.lens.empty()))
        usageError("--slice renders a cross-section; --frames, --label-coherence, --view and --lens apply to the 3D "
                   "view only");
    return o;
}

void applyOptions(const Options& o, const ves::Dataset& data, ves::Scene& scene)
{
    for (const auto& edit : o.settingEdits)
        edit(scene.settings);
    if (!o.lens.empty()) {
        scene.lens.enabled = true;
        scene.lens.centre = {o.lens[0], o.lens[1]};
        scene.lens.radius = o.lens[2];
    }
    for (const auto& [action, query] : o.segmentEdits) {
        std::string name = query;
        double importance = 0.0;
        if (action == "importance") {
            const auto eq = query.rfind('=');
            if (eq == std::string::npos)
                usageError("--importance needs NAME=VALUE, got '" + query + "'");
            name = query.substr(0, eq);
            importance = parseNumber("--importance value", query.substr(eq + 1), ves::ranges::kSegmentImportance);
        }
        for (const std::size_t seg : ves::segmentsMatching(data.anatomy, scene, name)) {
            ves::SegmentState& state = scene.segments[seg];
            if (action == "hide")
                state.visibility = ves::SegmentVisibility::Hidden;
            else if (action == "ghost")
                state.visibility = ves::SegmentVisibility::Ghosted;
            else if (action == "show")
                state.visibility = ves::SegmentVisibility::Visible;
            else
                state.importance = importance;
        }
    }
}

void applySelection(const Options& o, const ves::Dataset& data, ves::Scene& scene)
{
    if (o.select.empty())
        return;
    const std::vector<std::size_t> matches = ves::segmentsMatching(data.anatomy, scene, o.select);
    if (matches.size() != 1)
        usageError("--select '" + o.select + "' names " + std::to_string(matches.size()) +
                   " structures; name one structure");
    scene.selectedSegment = static_cast<int>(matches.front());
}

// L3: orbits in 1-degree steps and reports the mean displacement of label boxes between
// consecutive frames, per degree, with the previous layout passed in and without.
void measureLabelCoherence(const Options& o, const ves::Dataset& data, ves::Scene scene, ves::VolumeRenderer& renderer,
                           ves::OffscreenTarget& target)
{
    ves::LabelOverlay coherent(o.fontPx), independent(o.fontPx);
    ves::RenderOptions renderOptions;
    renderOptions.idMap = true;
    renderOptions.path = o.path;
    const ves::Camera start = scene.camera;
    double coherentSum = 0.0, independentSum = 0.0;
    std::vector<double> coherentAll, independentAll;
    std::size_t coherentCount = 0, independentCount = 0;
    int coherentSideChanges = 0, independentSideChanges = 0;
    ves::LabelLayout lastCoherent, lastIndependent;
    for (int degree = 0; degree <= o.labelCoherenceDegrees; ++degree) {
        scene.camera = start;
        scene.camera.orbit({0, 0, 1}, degree);
        renderer.render(scene, target.target(), renderOptions);
        const ves::IdMap map = renderer.readIdMap();
        const ves::LabelLayout a = coherent.update(map, scene, data.anatomy, o.language);
        independent.reset();
        const ves::LabelLayout b = independent.update(map, scene, data.anatomy, o.language);
        if (degree > 0) {
            const ves::LayoutDisplacement da = ves::compareLayouts(lastCoherent, a);
            const ves::LayoutDisplacement db = ves::compareLayouts(lastIndependent, b);
            coherentSum += da.meanBoxDisplacementPx * da.labelsInBoth;
            coherentCount += static_cast<std::size_t>(da.labelsInBoth);
            coherentSideChanges += da.sideChanges;
            coherentAll.insert(coherentAll.end(), da.displacementsPx.begin(), da.displacementsPx.end());
            independentAll.insert(independentAll.end(), db.displacementsPx.begin(), db.displacementsPx.end());
            independentSum += db.meanBoxDisplacementPx * db.labelsInBoth;
            independentCount += static_cast<std::size_t>(db.labelsInBoth);
            independentSideChanges += db.sideChanges;
        }
        lastCoherent = a;
        lastIndependent = b;
    }
    std::printf("labels: %zu, degrees: %d\n", lastCoherent.labels.size(), o.labelCoherenceDegrees);
    std::printf("mean_label_displacement_px_per_degree_coherent: %.3f\n",
                coherentCount ? coherentSum / static_cast<double>(coherentCount) : 0.0);
    std::printf("mean_label_displacement_px_per_degree_independent: %.3f\n",
                independentCount ? independentSum / static_cast<double>(independentCount) : 0.0);
    std::printf("side_changes_coherent: %d\nside_changes_independent: %d\n", coherentSideChanges,
                independentSideChanges);
    const auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    std::printf("median_label_displacement_px_per_degree_coherent: %.3f\n", median(coherentAll));
    std::printf("median_label_displacement_px_per_degree_independent: %.3f\n", median(independentAll));
}

// A slice as the label overlay reads an ID map: its segments (hidden ones as unlabelled body), the
// body at depth 0 and the air around it at -1.
ves::IdMap sliceIdMap(const ves::SliceImage& image, const ves::Scene& scene)
{
    const ves::IdImage id = ves::sliceIdImage(image, scene);
    ves::IdMap map;
    map.width = id.width;
    map.height = id.height;
    map.segment = id.segmentIds;
    map.depthMm.resize(id.foreground.size());
    for (std::size_t p = 0; p < id.foreground.size(); ++p)
        map.depthMm[p] = id.foreground[p] ? 0.0f : -1.0f;
    return map;
}

// The cross-section of --slice: rendered on the CPU, written as PNG (and the ID map as JSON).
int renderSliceImage(const Options& o, const ves::Dataset& data, const ves::Scene& scene)
{
    ves::SliceGeometry geometry = ves::SliceGeometry::atCentre(data.ct.grid, *o.slice);
    if (o.slicePositionMm) {
        const double mm = *o.slicePositionMm;
        // A small tolerance so that positions printed with a few digits still name the end slices.
        const double toleranceMm = 1e-3 + 1e-6 * std::abs(mm);
        if (mm < geometry.firstPositionMm() - toleranceMm || mm > geometry.lastPositionMm() + toleranceMm) {
            std::ostringstream message;
            message.imbue(std::locale::classic());
            message << "--slice " << ves::toString(*o.slice) << ":" << mm
                    << ": the position is outside the volume; its " << ves::toString(*o.slice) << " slices run from "
                    << geometry.firstPositionMm() << " to " << geometry.lastPositionMm() << " mm along world "
                    << "xyz"[ves::normalWorldAxis(*o.slice)]
                    << " (RAS); give a position in that range, or none for the centre";
            throw std::runtime_error(message.str());
        }
        geometry = geometry.atPositionMm(mm);
    }
    if (o.sizeGiven)
        geometry = geometry.fittedTo(o.width, o.height);
    const bool labels = o.labelsOverlay || !o.layoutOut.empty();
    if ((!o.idMapOut.empty() || labels) && !data.labels)
        throw std::runtime_error("--idmap-out, --labels-overlay and --layout-out need a label map (--labels)");
    ves::SliceImage image =
        ves::renderSlice(geometry, data.ct, data.labels ? &*data.labels : nullptr, scene, o.sliceStyle);
    if (!o.idMapOut.empty()) {
        std::ofstream out(o.idMapOut);
        if (!out)
            throw std::runtime_error(o.idMapOut + ": cannot write the ID map");
        out.imbue(std::locale::classic());
        // Rows top first, like the PNG; label values of the data set (0 = background or outside).
        out << "{\"width\": " << image.width << ", \"height\": " << image.height << ", \"orientation\": \""
            << ves::toString(*o.slice) << "\", \"position_mm\": " << geometry.positionMm()
            << ", \"pixel_mm\": " << geometry.pixelSizeMm() << ", \"label\": [";
        const std::vector<std::int64_t> values = image.labelValueMap();
        for (std::size_t p = 0; p < values.size(); ++p)
            out << (p ? "," : "") << values[p];
        out << "]}\n";
        if (!out)
            throw std::runtime_error(o.idMapOut + ": cannot write the ID map");
    }
    if (labels) {
        // The 3D view's labels (LabelOverlay: layout and FreeType captions) drawn over the slice on
        // the GPU: the slice's body as the foreground, its segments as the ID map.
        const ves::EglContext context;
        ves::OffscreenTarget target(image.width, image.height);
        target.upload(image.rgba);
        ves::LabelOverlay overlay(o.fontPx);
        const ves::LabelLayout& layout = overlay.update(sliceIdMap(image, scene), scene, data.anatomy, o.language);
        if (o.labelsOverlay) {
            overlay.draw(target.target());
            image.rgba = target.readPixels();
        }
        if (!o.layoutOut.empty())
            ves::writeLayout(o.layoutOut, layout, scene, image.width, image.height);
        std::cout << "labels: " << layout.labels.size() << " placed, " << layout.dropped.size() << " dropped\n";
    }
    ves::writePng(o.out, image.width, image.height, image.rgba);
    const ves::SliceEdgeLetters letters = geometry.edgeLetters();
    std::printf("wrote %s (%dx%d, %s slice %d of %d at %.2f mm, %.3f mm per pixel, edges left %c right %c top %c "
                "bottom %c)\n",
                o.out.c_str(), image.width, image.height, ves::toString(*o.slice).c_str(), geometry.sliceIndex() + 1,
                geometry.sliceCount(), geometry.positionMm(), geometry.pixelSizeMm(), letters.left, letters.right,
                letters.top, letters.bottom);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    ves::reexecWithHugePageMalloc(argv);
    std::setlocale(LC_NUMERIC, "C");
    const Options options = parse(argc, argv);
    try {
        // Through the crash-isolating probe first, as the window loads (core/io/DatasetProbe): a
        // reader crashing on the data set ends only the probe, and we exit 1 with the message.
        if (!options.data.phantom) {
            const ves::ProbeResult probe = ves::probeDataset(ves::probeBesideExecutable(), options.data);
            if (probe.status == ves::ProbeResult::Status::Refused || probe.status == ves::ProbeResult::Status::Crashed)
                throw std::runtime_error(probe.message);
            if (probe.status == ves::ProbeResult::Status::Unavailable)
                std::cerr << "warning: loading without crash isolation (" << probe.message
                          << "; vesalius-probe belongs next to vesalius-render or in ../libexec/vesalius/)\n";
        }
        ves::Diagnostics diagnostics;
        const ves::Dataset data = ves::loadDataset(options.data, diagnostics);
        ves::Scene scene = ves::makeInitialScene(data);
        if (!options.session.empty())
            ves::loadSessionFile(scene, options.session, diagnostics, &data.anatomy); // by name
        for (const std::string& w : diagnostics.warnings)
            std::cerr << "warning: " << w << "\n";
        if (!options.lesson.empty())
            ves::applyLessonOption(options.lesson, options.lessonStep,
                                   static_cast<double>(options.width) / options.height, data, scene);
        applyOptions(options, data, scene);
        applySelection(options, data, scene);
        if (!options.anatomyOut.empty()) {
            const ves::Anatomy effective = ves::effectiveAnatomy(data.anatomy, scene);
            try {
                ves::writeFileAtomically(options.anatomyOut, ves::writeAnatomyXml(effective));
            } catch (const std::exception& e) {
                throw std::runtime_error(std::string("--anatomy-out: ") + e.what() +
                                         "; give a file in a folder you can write to");
            }
            std::cout << "wrote " << options.anatomyOut << " (" << effective.labelCount() << " structures)\n";
            const bool renderWanted = options.outGiven || options.frames > 0 || !options.idMapOut.empty() ||
                                      !options.layoutOut.empty() || options.labelsOverlay ||
                                      options.labelCoherenceDegrees > 0 || options.slice;
            if (!renderWanted)
                return 0;
        }
        if (options.slice)
            return renderSliceImage(options, data, scene);
        ves::applyCutOptions(options.cuts, data.ct.grid, scene);
        glm::dvec3 centre;
        double radius = 1;
        ves::boundingSphere(data.ct.grid, centre, radius);
        if (options.view)
            scene.camera = ves::standardViewCamera(*options.view, centre, radius, scene.camera.fovYDegrees);

        const ves::EglContext context;
        ves::VolumeRenderer renderer;
        renderer.setData(data.ct, data.labels ? &*data.labels : nullptr);
        if (renderer.downsampleFactor() > 1)
            std::cerr << "warning: the volume was downsampled by " << renderer.downsampleFactor()
                      << " to fit the GPU limits\n";
        ves::OffscreenTarget target(options.width, options.height);
        if (options.frames > 0) {
            std::vector<double> ms;
            const ves::Camera start = scene.camera;
            for (int f = 0; f < options.frames + 2; ++f) {
                scene.camera = start;
                scene.camera.orbit({0, 0, 1}, 360.0 * f / std::max(options.frames, 1));
                glFinish();
                const auto t0 = std::chrono::steady_clock::now();
                ves::RenderOptions frameOptions;
                frameOptions.path = options.path;
                renderer.render(scene, target.target(), frameOptions);
                glFinish();
                const auto t1 = std::chrono::steady_clock::now();
                if (f >= 2) // the first two frames compile shaders and warm caches
                    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
            }
            scene.camera = start;
            ves::RenderOptions lastOptions;
            lastOptions.path = options.path;
            renderer.render(scene, target.target(), lastOptions);
            std::sort(ms.begin(), ms.end());
            ves::writePng(options.out, options.width, options.height, target.readPixels());
            std::cout << "renderer: " << context.rendererName() << ", path: " << ves::toString(renderer.lastPath())
                      << ", variant: " << renderer.lastVariant().name() << "\n";
            const ves::VolumeRenderer::GpuMemory memory = renderer.gpuMemory();
            const double voxels = static_cast<double>(std::max<std::uint64_t>(memory.voxels, 1));
            const double pixels = static_cast<double>(options.width) * options.height;
            std::printf(
                "gpu_memory_mb: %.1f (per voxel: ct %.2f, gradient %.2f, labels %.2f, smooth boundaries %.2f, "
                "blocks %.3f B; per pixel %.1f B; TF table %.3f MB)\n",
                static_cast<double>(memory.totalBytes()) / 1048576.0, static_cast<double>(memory.ctBytes) / voxels,
                static_cast<double>(memory.gradientBytes) / voxels, static_cast<double>(memory.labelBytes) / voxels,
                static_cast<double>(memory.smoothBoundaryBytes) / voxels,
                static_cast<double>(memory.blockBytes) / voxels, static_cast<double>(memory.pixelBytes) / pixels,
                static_cast<double>(memory.tfBytes) / 1048576.0);
            std::printf("ms_per_frame_median: %.3f\n", ms[ms.size() / 2]);
            return 0;
        }
        const bool labels = options.labelsOverlay || !options.layoutOut.empty() || options.labelCoherenceDegrees > 0;
        const bool outline = scene.selectedSegment > 0 && data.labels; // drawn from the ID map
        const bool idMap = !options.idMapOut.empty() || labels || outline;
        if ((!options.idMapOut.empty() || labels) && !data.labels)
            throw std::runtime_error(
                "--idmap-out, --labels-overlay, --layout-out and --label-coherence need a label map");
        if (options.labelCoherenceDegrees > 0) {
            measureLabelCoherence(options, data, scene, renderer, target);
            return 0;
        }
        ves::RenderOptions renderOptions;
        renderOptions.idMap = idMap;
        renderOptions.path = options.path;
        renderer.render(scene, target.target(), renderOptions);
        if (!options.pins.empty())
            ves::addPinOptions(options.pins, data, renderer.readIdMap(), scene);
        if (!options.idMapOut.empty())
            ves::writeIdMap(options.idMapOut, renderer.readIdMap(), scene);
        if (outline)
            ves::SelectionOutline().draw(renderer.readIdMap(), scene.selectedSegment, target.target());
        if (labels) {
            ves::LabelOverlay overlay(options.fontPx);
            const ves::LabelLayout& layout =
                overlay.update(renderer.readIdMap(), scene, data.anatomy, options.language, &data.ct.grid);
            if (options.labelsOverlay)
                overlay.draw(target.target());
            if (!options.layoutOut.empty())
                ves::writeLayout(options.layoutOut, layout, scene, options.width, options.height);
            std::cout << "labels: " << layout.labels.size() << " placed, " << layout.dropped.size() << " dropped\n";
        }
        ves::writePng(options.out, options.width, options.height, target.readPixels());
        std::cout << "variant: " << renderer.lastVariant().name() << "\n";
        std::cout << "wrote " << options.out << " (" << options.width << "x" << options.height << ", "
                  << context.rendererName() << ")\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "vesalius-render: " << e.what() << "\n";
        return 1;
    }
}
