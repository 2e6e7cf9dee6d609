// vesalius-render --help: the options, then the render settings' section from the schema. The
// layout is what help2man turns into the man page (cmake/ManPages.cmake).
#include "tools/RenderUsage.hpp"

#include "core/Version.hpp"
#include "core/model/RenderSettingsSchema.hpp"

namespace ves {

namespace {

const char* kUsage = R"(data (one of):
  --phantom                 the embedded torso phantom (default when no --ct is given)
  --phantom-voxel-mm X      phantom voxel size in mm (default 2)
  --sample NAME             a sample data set: abdomen-ct (TotalSegmentator's abdominal CT with its
                            labels; installed with the package) or phantom
  --ct PATH                 CT file (.nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr, .vti) or DICOM folder
  --labels PATH             label map file or folder of one-structure masks
  --anatomy PATH            anatomy description XML
  --classes PATH            TotalSegmentator class list (id and name per line)
  --tf FILE                 transfer function JSON for an unsegmented CT

options:
  --session FILE            apply a saved session (camera, states, settings)
  --lesson ID|FILE.json     show a step of a lesson (a built-in one by id, or a lesson file): its
                            camera, structure states, selection, lens and cuts; prints the step's
                            title and text; the options below apply on top of it
  --step K                  the step of --lesson to show, from 1 (default 1)
  --list-lessons            print the built-in lessons, one per line (id, a tab, the title)
  --size WxH                image size in pixels (default 512x512)
  --view NAME               anterior|posterior|left|right|superior|inferior (default anterior)
  --lens X,Y,R              focus lens: centre in 0..1 viewport coordinates (0,0 = bottom left),
                            radius relative to min(width, height); inside it the composition is
                            importance-aware (whatever --composition says), outside it plain
  --pin X,Y[:NOTE]          a numbered pin on the surface shown at X,Y (0..1 viewport coordinates,
                            0,0 = bottom left, like --lens) with its note, labelled "N: NOTE" like
                            the structures (needs --labels-overlay or --layout-out; repeatable,
                            after the pins of --session)
  --hide NAME|ID            hide a structure or group (repeatable)
  --ghost NAME|ID           ghost a structure or group (repeatable)
  --show NAME|ID            show a structure or group (repeatable)
  --importance NAME|ID=X    segment importance (repeatable)
  --no-jitter               the same as --jitter off
  --path PATH               ray-march path: auto (per device), fragment or compute
  --idmap-out FILE.json     write the ID map: per pixel the label of the largest contribution and its depth
  --labels-overlay          draw labels with leader lines (layout from the ID map)
  --layout-out FILE.json    write the label placement (segment, caption, anchor, box, leader line)
  --select NAME|ID          the selected structure: outlined in the selection colour, brightened,
                            the most important one for the lens, always labelled when visible
  --language LANG           caption language of the description (e.g. la, sv, de; default English)
  --anatomy-out FILE.xml    write the effective anatomy description of the data (captions and
                            synonyms per language, info, colours, states, groups; the format of
                            --anatomy); renders nothing unless --out or another output is given
  --font-px N               caption size in pixels (default 13)
  --label-coherence DEG     orbit DEG degrees in 1-degree steps with labels; prints the mean label
                            displacement per degree with and without the previous layout (L3)
  --out FILE.png            output image (default vesalius.png)
  --frames N                render N frames orbiting the camera; prints gpu_memory_mb (the GPU's
                            textures: bytes per voxel of the CT, its gradient, labels, smooth-boundary words and
                            empty-space blocks, per pixel of the targets, the TF table) and then
                            ms_per_frame_median

cross-sections (instead of the 3D view; radiological convention: patient's right on the left):
  --slice ORIENTATION[:MM]  axial, coronal or sagittal, at MM along the world axis (RAS z, y or x;
                            default the volume's centre); the image is --size or, without it,
                            the slice at the volume's in-plane voxel size; --select, --hide,
                            --ghost, --show, --idmap-out, --labels-overlay and --layout-out
                            apply to it (labels go around the body: leave room with --size)
  --window NAME|W,L         CT window: soft-tissue (W400/L40, default), lung (W1500/L-600),
                            bone (W1800/L400) or width,level in HU
  --slice-labels MODE       segments over the slice: fill (default), outline or none
cuts of the 3D view (the cut faces capped with the CT under --window):
  --cut ORIENTATION[:MM]    cut through the axial, coronal or sagittal plane at MM along world
                            z, y or x (RAS; default the volume's centre), removing the side that
                            faces the camera (repeatable, up to 3 planes)
  --cut-face ct|labels      what the cut faces show: the CT's grey (default) or the structures' colours
  --crop X0,X1,Y0,Y1,Z0,Z1  keep only this box (world RAS mm); its faces are capped like cuts
  --help                    this text
  --version                 print the version (Vesalius X.Y.Z) and exit

render settings (override the session's; saved in sessions under the same names):
)";

} // namespace

void printRenderUsage(std::ostream& out)
{
    // "Usage:" first, then a blank line before each section: the layout help2man turns into the
    // man page's SYNOPSIS, DESCRIPTION and sections (cmake/ManPages.cmake).
    out << "Usage: vesalius-render [data] [options]\n\nvesalius-render, " << kVersionLine
        << ": the renderer without a window\n\n"
        << kUsage << renderSettingsUsage();
}

} // namespace ves
