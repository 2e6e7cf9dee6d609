#!/usr/bin/python3
"""Side-by-side peer benchmark: vesalius-render against VTK's GPU ray cast mapper.

Both renderers draw the same CT at the same viewport, sample distance, transfer function,
Blinn-Phong shading and early ray termination, orbiting the camera 360 degrees about the world
z axis from the anterior view; the script reports our median ms/frame over VTK's and writes both
images side by side.

Cases:
  ct         the unsegmented CT with the default CT transfer function (the points of
             defaultCtTransferFunction in src/core/TransferFunction.cpp), given to both renderers
             as the same JSON file (opacity per millimetre of path).
  segmented  the CT with its label map: our per-segment TFs (anatomy colours, 0.5 per mm) with
             the unlabelled tissue hidden (--hide 0), against VTK's label-map mask mode
             (SetMaskTypeToLabelMap) with the same colour and opacity per label.

VTK here is Debian's python3-vtk9 (9.1), a benchmark tool only, never linked into the app. It
renders through GLX, so without a DISPLAY this script re-runs itself under `xvfb-run -a`
(vesalius-render uses EGL and does not need X). Run it with Debian's interpreter:

    scripts/bench/requirements.sh                 # apt-get: python3-vtk9, matplotlib, numpy, xvfb
    /usr/bin/python3 scripts/bench/vtk_peer.py     # 256x256, 20 frames, 3 repeats
    /usr/bin/python3 scripts/bench/vtk_peer.py --quick   # CI smoke: 128x128, 5 frames, no targets

Outputs (in --out-dir, default docs/benchmarks): peer.csv, peer.md, peer-<case>-ours.png,
peer-<case>-vtk.png and the side-by-side peer-<case>.png.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
DEBIAN_PYTHON = "/usr/bin/python3"

# Targets of the issue: our ms/frame over VTK's.
TARGETS = {"ct": 0.5, "segmented": 0.25}

# VTK's GPU ray caster stops a ray at alpha > 1 - 1/255 (g_opacityThreshold in
# vtkVolumeShaderComposer.h); it has no setting for it.
VTK_ERT = 1.0 - 1.0 / 255.0

# src/core/TransferFunction.cpp defaultCtTransferFunction: colour [hu, r, g, b], opacity [hu, a]
# with a the opacity per millimetre of path.
DEFAULT_CT_TF = {
    "color": [
        [-1024.0, 0.0, 0.0, 0.0],
        [-200.0, 0.80, 0.55, 0.45],
        [40.0, 0.85, 0.35, 0.30],
        [200.0, 0.95, 0.85, 0.70],
        [1000.0, 1.0, 0.98, 0.92],
    ],
    "opacity": [[-1024.0, 0.0], [-300.0, 0.0], [-100.0, 0.002], [100.0, 0.01], [200.0, 0.2], [600.0, 0.8]],
}

# src/core/Scene.cpp / Scene.hpp: segment opacity per mm when the anatomy gives none, the
# segment TF ramp (segmentTransferFunction: 0 at -950 HU, full at -750 HU), the background.
SEGMENT_OPACITY_PER_MM = 0.5
SEGMENT_RAMP_HU = (-950.0, -750.0)
BACKGROUND_RGB = (0.12, 0.13, 0.16)

# Scene.hpp lighting (Blinn-Phong, headlight) and Camera.cpp (fovY 30 degrees, 1.05 margin).
AMBIENT, DIFFUSE, SPECULAR, SHININESS = 0.3, 0.7, 0.25, 24.0
FOV_Y_DEGREES = 30.0
FIT_MARGIN = 1.05


def fail(message: str) -> None:
    """Print an error (what failed, what to do) and exit with status 2."""
    print(f"vtk_peer: error: {message}", file=sys.stderr)
    sys.exit(2)


def ensure_vtk_interpreter() -> None:
    """Re-run under Debian's /usr/bin/python3 when this interpreter has no vtk module.

    A pyenv or virtualenv python3 earlier in PATH does not see python3-vtk9."""
    try:
        import vtk  # noqa: F401
        import numpy  # noqa: F401
        import matplotlib  # noqa: F401
        return
    except ImportError as e:
        missing = e.name
    here = os.path.realpath(sys.executable)
    if os.path.exists(DEBIAN_PYTHON) and here != os.path.realpath(DEBIAN_PYTHON) and not os.environ.get("VES_BENCH_REEXEC"):
        os.environ["VES_BENCH_REEXEC"] = "1"
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON, os.path.abspath(__file__), *sys.argv[1:]])
    fail(f"the Python module '{missing}' is missing for {sys.executable}; run scripts/bench/requirements.sh "
         f"(apt-get installs python3-vtk9 python3-matplotlib python3-numpy) and use {DEBIAN_PYTHON}")


def ensure_display(no_xvfb: bool) -> None:
    """Re-run under `xvfb-run -a` when there is no X display (Debian's VTK 9.1 renders via GLX)."""
    if os.environ.get("DISPLAY") or no_xvfb or os.environ.get("VES_BENCH_XVFB"):
        return
    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        fail("no DISPLAY and no xvfb-run: Debian's VTK 9.1 needs an X display even off screen; "
             "run scripts/bench/requirements.sh (installs xvfb) or set DISPLAY")
    os.environ["VES_BENCH_XVFB"] = "1"
    os.execv(xvfb, [xvfb, "-a", "-s", "-screen 0 1280x1024x24", sys.executable,
                    os.path.abspath(__file__), *sys.argv[1:]])


# --------------------------------------------------------------------------------------------
# Inputs


@dataclass
class Segment:
    """One label of the label map: its value, class name, colour (0..1) and opacity per mm."""
    label: int
    name: str
    rgb: tuple[float, float, float]
    opacity_per_mm: float


def read_class_list(path: Path) -> dict[int, str]:
    """Reads a TotalSegmentator class list (id, name[, voxels], tab separated, header row)."""
    classes: dict[int, str] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        fields = line.strip().split("\t")
        if len(fields) < 2 or not fields[0].strip().lstrip("-").isdigit():
            continue  # header or comment
        classes[int(fields[0])] = fields[1].strip()
    if not classes:
        fail(f"{path}: no 'id<TAB>name' rows; give the class list of the label map (--classes)")
    return classes


def read_anatomy_colours(path: Path) -> dict[str, tuple[float, float, float]]:
    """Class name (lower case) -> colour 0..1 from anatomy/totalsegmentator_classes.tsv (column 6, #rrggbb)."""
    colours = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        f = line.split("\t")
        if len(f) >= 6 and re.fullmatch(r"#[0-9a-fA-F]{6}", f[5].strip()):
            v = int(f[5].strip()[1:], 16)
            colours[f[0].strip().lower()] = ((v >> 16 & 255) / 255.0, (v >> 8 & 255) / 255.0, (v & 255) / 255.0)
    return colours


def read_nifti(path: Path):
    """Reads a NIfTI file with VTK; returns (vtkImageData, vtkMatrix4x4 data mm -> world RAS mm).

    vtkNIFTIImageReader keeps the voxel grid (origin 0, spacing in mm) and gives the orientation
    separately: the sform when its code is set, else the qform, else identity (the renderer
    uses the same world, RAS)."""
    import vtk
    if not path.exists():
        fail(f"{path} does not exist; give the data with --data-dir or --ct/--labels")
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(str(path))
    reader.Update()
    image = vtk.vtkImageData()
    image.DeepCopy(reader.GetOutput())
    if image.GetNumberOfPoints() == 0:
        fail(f"{path}: VTK read no voxels (not a NIfTI file?)")
    header = reader.GetNIFTIHeader()
    matrix = vtk.vtkMatrix4x4()
    if header.GetSFormCode() > 0 and reader.GetSFormMatrix():
        matrix.DeepCopy(reader.GetSFormMatrix())
    elif header.GetQFormCode() > 0 and reader.GetQFormMatrix():
        matrix.DeepCopy(reader.GetQFormMatrix())
    slope, intercept = reader.GetRescaleSlope(), reader.GetRescaleIntercept()
    if slope not in (0.0, 1.0) or intercept != 0.0:
        shift = vtk.vtkImageShiftScale()
        shift.SetInputData(image)
        shift.SetShift(intercept / slope)
        shift.SetScale(slope)
        shift.SetOutputScalarTypeToFloat()
        shift.Update()
        image = shift.GetOutput()
    return image, matrix


def to_int16(image):
    """Casts CT voxels to 16-bit signed integers (clamped), as our renderer uploads 16-bit texels."""
    import vtk
    cast = vtk.vtkImageCast()
    cast.SetInputData(image)
    cast.SetOutputScalarTypeToShort()
    cast.ClampOverflowOn()
    cast.Update()
    out = vtk.vtkImageData()
    out.DeepCopy(cast.GetOutput())
    return out


def present_labels(labels_image) -> list[int]:
    """Label values > 0 that occur in the label map."""
    import numpy as np
    from vtkmodules.util import numpy_support
    values = numpy_support.vtk_to_numpy(labels_image.GetPointData().GetScalars())
    return [int(v) for v in np.unique(values) if v > 0]


def segments_for(labels_image, classes: dict[int, str], colours: dict[str, tuple]) -> list[Segment]:
    """Per-label colour and opacity as the app's defaults (Scene::forData): the anatomy table's colour
    for the class name, opacity 0.5 per mm. A class missing from the table gets grey (ours would get
    a generated colour: the images then differ in colour there, not in cost)."""
    segs = []
    for label in present_labels(labels_image):
        name = classes.get(label, f"label_{label}")
        rgb = colours.get(name.lower().removesuffix(".nii.gz").removesuffix(".nii"))
        if rgb is None:
            print(f"vtk_peer: note: class '{name}' (label {label}) is not in the anatomy table; VTK draws it grey")
            rgb = (0.7, 0.7, 0.7)
        segs.append(Segment(label, name, rgb, SEGMENT_OPACITY_PER_MM))
    return segs


# --------------------------------------------------------------------------------------------
# VTK side


@dataclass
class VtkResult:
    """Median ms/frame (per repeat), the final image (H x W x 3 uint8, top row first), GL renderer."""
    ms_medians: list[float] = field(default_factory=list)
    image: object = None
    gl_renderer: str = ""


def colour_tf(points):
    """vtkColorTransferFunction from [[hu, r, g, b], ...] (clamped outside, like ours)."""
    import vtk
    ctf = vtk.vtkColorTransferFunction()
    ctf.ClampingOn()
    for hu, r, g, b in points:
        ctf.AddRGBPoint(float(hu), float(r), float(g), float(b))
    return ctf


def opacity_tf(points):
    """vtkPiecewiseFunction from [[hu, a], ...], a the opacity per mm of path. With
    SetScalarOpacityUnitDistance(1.0 mm), VTK corrects a to 1 - (1 - a)^(step / 1 mm) per
    sample, the same correction as ours (src/core/TransferFunction.cpp correctedOpacity)."""
    import vtk
    pwf = vtk.vtkPiecewiseFunction()
    pwf.ClampingOn()
    for hu, a in points:
        pwf.AddPoint(float(hu), float(a))
    return pwf


def gl_renderer_string(ren_win) -> str:
    """The 'OpenGL renderer string' line of vtkRenderWindow.ReportCapabilities()."""
    for line in ren_win.ReportCapabilities().splitlines():
        if "renderer string" in line:
            return line.split(":", 1)[1].strip()
    return "unknown"


def render_vtk(ct_image, matrix, tf: dict | None, labels_image, segments: list[Segment] | None,
               width: int, height: int, frames: int, step_mm: float, repeats: int) -> VtkResult:
    """Renders with vtkGPUVolumeRayCastMapper, orbiting 360 degrees about world z from the anterior
    view. Per frame: Render() then WaitForCompletion() (glFinish), timed in ms; the first two
    frames of each repeat (shader compile, texture upload) are excluded; median per repeat."""
    import numpy as np
    import vtk
    from vtkmodules.util import numpy_support

    ren_win = vtk.vtkRenderWindow()
    ren_win.SetOffScreenRendering(1)
    ren_win.SetMultiSamples(0)
    ren_win.SetSize(width, height)
    ren = vtk.vtkRenderer()
    ren.SetBackground(*BACKGROUND_RGB)
    ren_win.AddRenderer(ren)

    mapper = vtk.vtkGPUVolumeRayCastMapper()
    mapper.SetInputData(ct_image)
    mapper.SetBlendModeToComposite()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.LockSampleDistanceToInputSpacingOff()
    mapper.SetSampleDistance(step_mm)
    mapper.SetImageSampleDistance(1.0)
    mapper.SetUseJittering(1)  # ours jitters ray starts by default

    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetAmbient(AMBIENT)
    prop.SetDiffuse(DIFFUSE)
    prop.SetSpecular(SPECULAR)
    prop.SetSpecularPower(SHININESS)
    prop.SetScalarOpacityUnitDistance(1.0)  # opacity per mm, as in the JSON TF
    if segments is None:
        prop.SetColor(colour_tf(tf["color"]))
        prop.SetScalarOpacity(opacity_tf(tf["opacity"]))
    else:
        # Label 0 (unlabelled tissue) uses the main TFs: fully transparent, as --hide 0 on ours.
        prop.SetColor(colour_tf([[-1024.0, *BACKGROUND_RGB], [3071.0, *BACKGROUND_RGB]]))
        prop.SetScalarOpacity(opacity_tf([[-1024.0, 0.0], [3071.0, 0.0]]))
        for s in segments:
            prop.SetLabelColor(s.label, colour_tf([[-1024.0, *s.rgb], [3071.0, *s.rgb]]))
            prop.SetLabelScalarOpacity(
                s.label, opacity_tf([[SEGMENT_RAMP_HU[0], 0.0], [SEGMENT_RAMP_HU[1], s.opacity_per_mm]]))
        mapper.SetMaskInput(labels_image)
        mapper.SetMaskTypeToLabelMap()
        mapper.SetMaskBlendFactor(1.0)

    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    volume.SetUserMatrix(matrix)
    ren.AddVolume(volume)

    # Bounding sphere as src/core/Dataset.cpp boundingSphere: voxel corners -0.5 .. dims - 0.5.
    dims, spacing, origin = ct_image.GetDimensions(), ct_image.GetSpacing(), ct_image.GetOrigin()
    centre_data = [origin[i] + spacing[i] * (dims[i] - 1) / 2.0 for i in range(3)]
    centre = matrix.MultiplyPoint([*centre_data, 1.0])[:3]
    radius = 0.5 * math.sqrt(sum((dims[i] * spacing[i]) ** 2 for i in range(3)))
    distance = radius / math.sin(math.radians(FOV_Y_DEGREES) * 0.5) * FIT_MARGIN

    cam = ren.GetActiveCamera()
    cam.SetViewAngle(FOV_Y_DEGREES)
    cam.SetFocalPoint(*centre)
    cam.SetViewUp(0.0, 0.0, 1.0)

    def place_camera(degrees: float) -> None:
        # Anterior view (camera at +y of the centre, up +z) rotated about the world z axis:
        # the same as Azimuth(degrees) with view-up +z, and as ves::Camera::orbit({0,0,1}, degrees).
        a = math.radians(degrees)
        cam.SetPosition(centre[0] - distance * math.sin(a), centre[1] + distance * math.cos(a), centre[2])
        cam.SetViewUp(0.0, 0.0, 1.0)
        ren.ResetCameraClippingRange()

    result = VtkResult()
    for _ in range(repeats):
        ms = []
        for f in range(frames + 2):
            place_camera(360.0 * f / max(frames, 1))
            ren_win.WaitForCompletion()
            t0 = time.perf_counter()
            ren_win.Render()
            ren_win.WaitForCompletion()
            t1 = time.perf_counter()
            if f >= 2:
                ms.append((t1 - t0) * 1000.0)
        result.ms_medians.append(sorted(ms)[len(ms) // 2])  # as vesalius-render: ms[size / 2]

    place_camera(0.0)
    ren_win.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(ren_win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    out = grab.GetOutput()
    w, h, _ = out.GetDimensions()
    pixels = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    result.image = np.ascontiguousarray(np.flipud(pixels)).astype(np.uint8)
    result.gl_renderer = gl_renderer_string(ren_win)
    ren_win.Finalize()
    return result


# --------------------------------------------------------------------------------------------
# Our side


@dataclass
class OursResult:
    """Median ms/frame per repeat and the renderer line of vesalius-render."""
    ms_medians: list[float] = field(default_factory=list)
    renderer: str = ""
    variant: str = ""
    command: list[str] = field(default_factory=list)


def run_ours(binary: Path, data_args: list[str], width: int, height: int, frames: int, spv: float,
             ert: float, out_png: Path, repeats: int) -> OursResult:
    """Runs vesalius-render --frames (median ms/frame, 2 warm-up frames excluded, glFinish around
    each frame) `repeats` times; the last run writes out_png (the frame at the start camera)."""
    cmd = [str(binary), *data_args, "--view", "anterior", "--size", f"{width}x{height}", "--frames", str(frames),
           "--samples-per-voxel", f"{spv:g}", "--shading", "blinn-phong", "--ert", f"{ert:.6g}", "--out", str(out_png)]
    result = OursResult(command=cmd)
    for _ in range(repeats):
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        except subprocess.TimeoutExpired:
            fail(f"vesalius-render ran over 600 s: {' '.join(cmd)}")
        if p.returncode != 0:
            fail(f"vesalius-render failed (exit {p.returncode}): {' '.join(cmd)}\n{p.stderr.strip()}")
        m = re.search(r"^ms_per_frame_median:\s*([0-9.eE+-]+)\s*$", p.stdout, re.M)
        if not m:
            fail(f"no 'ms_per_frame_median:' line in the output of {' '.join(cmd)}:\n{p.stdout}")
        result.ms_medians.append(float(m.group(1)))
        r = re.search(r"^renderer:\s*(.*?)(?:, path: (\S+), variant: (\S+))?\s*$", p.stdout, re.M)
        if r:
            result.renderer = r.group(1)
            result.variant = f"path {r.group(2)}, {r.group(3)}" if r.group(2) else ""
    return result


# --------------------------------------------------------------------------------------------
# Output


def read_png_rgb(path: Path):
    """Reads a PNG as H x W x 3 uint8."""
    import matplotlib.image as mpimg
    import numpy as np
    a = mpimg.imread(str(path))
    if a.dtype != np.uint8:
        a = np.clip(a * 255.0 + 0.5, 0, 255).astype(np.uint8)
    return a[:, :, :3]


def save_side_by_side(ours, theirs, title_ours: str, title_vtk: str, suptitle: str, path: Path) -> None:
    """Writes both images side by side (native pixel size, titles above) with matplotlib (Agg)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    h, w = ours.shape[:2]
    dpi = 100.0
    fig, axes = plt.subplots(1, 2, figsize=(max(2 * w / dpi + 0.3, 5.0), h / dpi + 0.75), dpi=dpi)
    for ax, img, title in ((axes[0], ours, title_ours), (axes[1], theirs, title_vtk)):
        ax.imshow(img, interpolation="nearest")
        ax.set_title(title, fontsize=8)
        ax.axis("off")
    fig.suptitle(suptitle, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def cpu_model() -> str:
    """The CPU model name from /proc/cpuinfo (or platform.processor())."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def parse_size(text: str) -> tuple[int, int]:
    """'WxH' -> (W, H) in pixels."""
    m = re.fullmatch(r"(\d+)x(\d+)", text)
    if not m or int(m.group(1)) < 16 or int(m.group(2)) < 16:
        raise argparse.ArgumentTypeError(f"size '{text}' must be WxH with W, H >= 16 (e.g. 256x256)")
    return int(m.group(1)), int(m.group(2))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Runs itself under /usr/bin/python3 and xvfb-run -a when needed.")
    data = REPO_ROOT.parent / "shared" / "data" / "totalseg-abdomen"
    ap.add_argument("--render", type=Path, default=REPO_ROOT / "build" / "bin" / "vesalius-render",
                    help="the vesalius-render binary (default build/bin/vesalius-render)")
    ap.add_argument("--data-dir", type=Path, default=data,
                    help="folder with ct.nii.gz, labels.nii.gz, classes.tsv (default ../shared/data/totalseg-abdomen)")
    ap.add_argument("--ct", type=Path, help="CT NIfTI (default DATA_DIR/ct.nii.gz)")
    ap.add_argument("--labels", type=Path, help="label map NIfTI (default DATA_DIR/labels.nii.gz)")
    ap.add_argument("--classes", type=Path, help="class list id<TAB>name (default DATA_DIR/classes.tsv)")
    ap.add_argument("--anatomy-table", type=Path, default=REPO_ROOT / "anatomy" / "totalsegmentator_classes.tsv",
                    help="TotalSegmentator class table with the colours")
    ap.add_argument("--tf", type=Path, help="transfer function JSON for the ct case (default: the app's default CT TF)")
    ap.add_argument("--size", type=parse_size, default=(256, 256), help="viewport WxH in pixels (default 256x256)")
    ap.add_argument("--frames", type=int, default=20, help="frames per orbit of 360 degrees (default 20)")
    ap.add_argument("--repeats", type=int, default=3,
                    help="orbits per renderer, alternating ours and VTK; the median of the medians is reported (default 3)")
    ap.add_argument("--samples-per-voxel", type=float, default=1.0,
                    help="step = smallest voxel spacing / X, in mm (default 1)")
    ap.add_argument("--ert", type=float, default=0.99, help="our early ray termination threshold (default 0.99)")
    ap.add_argument("--cases", default="ct,segmented", help="comma separated: ct, segmented (default both)")
    ap.add_argument("--no-matched-ert", action="store_true",
                    help=f"skip the extra rows where ours runs at VTK's fixed threshold {VTK_ERT:.5f}")
    ap.add_argument("--out-dir", type=Path, default=REPO_ROOT / "docs" / "benchmarks",
                    help="where the CSV, Markdown and images go (default docs/benchmarks)")
    ap.add_argument("--quick", action="store_true", help="CI smoke: 5 frames at 128x128, 1 repeat, no targets checked")
    ap.add_argument("--no-xvfb", action="store_true", help="do not re-run under xvfb-run when DISPLAY is unset")
    args = ap.parse_args()

    ensure_display(args.no_xvfb)
    import numpy as np

    if args.quick:
        args.size, args.frames, args.repeats, args.no_matched_ert = (128, 128), 5, 1, True
    if args.frames < 1 or args.repeats < 1:
        fail("--frames and --repeats must be at least 1")
    if not (0.0 < args.ert <= 1.0):
        fail("--ert must be in (0, 1]")
    cases = [c.strip() for c in args.cases.split(",") if c.strip()]
    for c in cases:
        if c not in TARGETS:
            fail(f"unknown case '{c}'; the cases are {', '.join(TARGETS)}")
    if not args.render.exists():
        fail(f"{args.render} does not exist; build it first: cmake -S . -B build -G Ninja "
             "-DCMAKE_BUILD_TYPE=RelWithDebInfo && ninja -C build vesalius-render (or give --render)")
    ct_path = args.ct or args.data_dir / "ct.nii.gz"
    labels_path = args.labels or args.data_dir / "labels.nii.gz"
    classes_path = args.classes or args.data_dir / "classes.tsv"
    for p in [ct_path] + ([labels_path, classes_path] if "segmented" in cases else []):
        if not p.exists():
            fail(f"{p} does not exist; point --data-dir (or --ct/--labels/--classes) at the data")
    width, height = args.size
    args.out_dir.mkdir(parents=True, exist_ok=True)

    import vtk
    ct_raw, matrix = read_nifti(ct_path)
    ct_image = to_int16(ct_raw)
    step_mm = min(ct_image.GetSpacing()) / args.samples_per_voxel

    tmp = tempfile.TemporaryDirectory(prefix="vtk-peer-")
    if args.tf:
        try:
            tf = json.loads(args.tf.read_text())
        except (OSError, json.JSONDecodeError) as e:
            fail(f"cannot read the transfer function {args.tf}: {e}")
        tf_path = args.tf
    else:
        tf = DEFAULT_CT_TF
        tf_path = Path(tmp.name) / "ct-tf.json"
        tf_path.write_text(json.dumps(tf, indent=2))

    rows, notes, renderer_ours, renderer_vtk = [], [], "", ""
    for case in cases:
        if case == "ct":
            data_args = ["--ct", str(ct_path), "--tf", str(tf_path)]
            labels_image, segments = None, None
        else:
            data_args = ["--ct", str(ct_path), "--labels", str(labels_path), "--classes", str(classes_path),
                         "--hide", "0"]
            labels_image, lab_matrix = read_nifti(labels_path)
            if labels_image.GetDimensions() != ct_image.GetDimensions():
                fail(f"{labels_path} has {labels_image.GetDimensions()} voxels, the CT {ct_image.GetDimensions()}; "
                     "VTK's label-map mask needs the same grid")
            segments = segments_for(labels_image, read_class_list(classes_path), read_anatomy_colours(args.anatomy_table))
        ours_png = args.out_dir / f"peer-{case}-ours.png"
        vtk_png = args.out_dir / f"peer-{case}-vtk.png"
        print(f"[{case}] {width}x{height}, {args.frames} frames, step {step_mm:g} mm, {args.repeats} repeat(s)", flush=True)
        ours, theirs = OursResult(), VtkResult()
        for r in range(args.repeats):  # alternate, so load on the shared machine hits both alike
            o = run_ours(args.render, data_args, width, height, args.frames, args.samples_per_voxel, args.ert, ours_png, 1)
            ours.ms_medians += o.ms_medians
            ours.renderer, ours.variant, ours.command = o.renderer, o.variant, o.command
            v = render_vtk(ct_image, matrix, tf, labels_image, segments, width, height, args.frames, step_mm, 1)
            theirs.ms_medians += v.ms_medians
            theirs.image, theirs.gl_renderer = v.image, v.gl_renderer
            print(f"  repeat {r + 1}: ours {o.ms_medians[0]:.2f} ms, VTK {v.ms_medians[0]:.2f} ms", flush=True)
        renderer_ours, renderer_vtk = ours.renderer or renderer_ours, theirs.gl_renderer or renderer_vtk
        ours_ms, vtk_ms = statistics.median(ours.ms_medians), statistics.median(theirs.ms_medians)
        ratio = ours_ms / vtk_ms
        target = TARGETS[case]
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        plt.imsave(vtk_png, theirs.image)
        ours_img = read_png_rgb(ours_png)
        diff = float(np.abs(ours_img.astype(np.int16) - theirs.image.astype(np.int16)).mean()) \
            if ours_img.shape == theirs.image.shape else float("nan")
        save_side_by_side(ours_img, theirs.image, f"Vesalius: {ours_ms:.1f} ms/frame",
                          f"VTK {vtk.vtkVersion.GetVTKVersion()} GPU ray cast: {vtk_ms:.1f} ms/frame",
                          f"{case}, {width}x{height}: ours / VTK = {ratio:.2f} (target <= {target})",
                          args.out_dir / f"peer-{case}.png")
        rows.append(dict(case=case, size=f"{width}x{height}", frames=args.frames, ours_ms=ours_ms, vtk_ms=vtk_ms,
                         ratio=ratio, target=target, diff=diff, ours_all=ours.ms_medians, vtk_all=theirs.ms_medians,
                         variant=ours.variant, cmd=ours.command))
        print(f"  {case}: ours {ours_ms:.2f} ms, VTK {vtk_ms:.2f} ms, ratio {ratio:.3f} (target <= {target}), "
              f"mean |RGB difference| {diff:.1f} / 255", flush=True)

        if not args.no_matched_ert:
            # Ours at VTK's fixed termination threshold; VTK is the same renderer as above, so its
            # time is reused (no new VTK measurement).
            matched_png = Path(tmp.name) / f"{case}-ert.png"
            o = OursResult()
            for _ in range(args.repeats):
                o.ms_medians += run_ours(args.render, data_args, width, height, args.frames,
                                         args.samples_per_voxel, VTK_ERT, matched_png, 1).ms_medians
            m_ms = statistics.median(o.ms_medians)
            rows.append(dict(case=f"{case}-ert{VTK_ERT:.4f}", size=f"{width}x{height}", frames=args.frames,
                             ours_ms=m_ms, vtk_ms=vtk_ms, ratio=m_ms / vtk_ms, target=target, diff=float("nan"),
                             ours_all=o.ms_medians, vtk_all=theirs.ms_medians, variant="", cmd=[]))
            print(f"  {case} with our ERT at {VTK_ERT:.4f}: ours {m_ms:.2f} ms, ratio {m_ms / vtk_ms:.3f}", flush=True)

    with open(args.out_dir / "peer.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["case", "size", "frames", "ours_ms", "vtk_ms", "ratio", "target"])
        for r in rows:
            w.writerow([r["case"], r["size"], r["frames"], f"{r['ours_ms']:.3f}", f"{r['vtk_ms']:.3f}",
                        f"{r['ratio']:.4f}", f"{r['target']:g}"])
    write_markdown(args, rows, renderer_ours, renderer_vtk, step_mm, tf, tf_path)
    print(f"wrote {args.out_dir / 'peer.csv'}, {args.out_dir / 'peer.md'} and the peer-*.png images")
    return 0


def display_command(cmd: list[str], tf_path: Path) -> list[str]:
    """The command with paths relative to the repository root where possible and the TF as TF.json."""
    out = []
    for a in cmd:
        if a == str(tf_path):
            out.append("TF.json")
            continue
        inside = os.path.isabs(a) and Path(a).resolve().is_relative_to(REPO_ROOT.parent)
        out.append(os.path.relpath(a, REPO_ROOT) if inside else a)
    return out


def write_markdown(args, rows, renderer_ours: str, renderer_vtk: str, step_mm: float, tf: dict,
                   tf_path: Path) -> None:
    """Writes peer.md: the machine, the table with targets, and what differs between the two."""
    import vtk
    fmt = lambda xs: ", ".join(f"{x:.1f}" for x in xs)  # noqa: E731
    lines = [
        "# Peer: vesalius-render against VTK's GPU ray cast mapper",
        "",
        f"Generated by `scripts/bench/vtk_peer.py{' --quick' if args.quick else ''}` on {time.strftime('%Y-%m-%d %H:%M')}.",
        "",
        f"- Machine: {os.cpu_count()} cores (`nproc` {len(os.sched_getaffinity(0))}), {cpu_model()}",
        f"- Ours: `vesalius-render`, renderer `{renderer_ours or 'unknown'}` (EGL)",
        f"- VTK {vtk.vtkVersion.GetVTKVersion()} (Debian python3-vtk9), vtkGPUVolumeRayCastMapper, GL renderer "
        f"`{renderer_vtk or 'unknown'}` (GLX{', under xvfb-run' if os.environ.get('VES_BENCH_XVFB') else ''})",
        f"- Same viewport, {args.frames} frames orbiting 360 degrees about world z from the anterior view "
        f"(fovY {FOV_Y_DEGREES:g} degrees, bounding sphere fit), step {step_mm:g} mm "
        f"({args.samples_per_voxel:g} sample(s) per voxel), trilinear, Blinn-Phong (ambient {AMBIENT}, diffuse {DIFFUSE}, "
        f"specular {SPECULAR}, shininess {SHININESS:g}, headlight), opacity per mm (VTK: unit distance 1 mm)",
        f"- Time per frame: render plus glFinish (VTK: `Render()` + `WaitForCompletion()`), 2 warm-up frames excluded, "
        f"median of the orbit; {args.repeats} orbit(s) per renderer, alternating, median of the medians.",
        "",
        "| case | size | frames | ours ms | VTK ms | ours / VTK | target | met |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        met = "(smoke run)" if args.quick else ("yes" if r["ratio"] <= r["target"] else "**no**")
        lines.append(f"| {r['case']} | {r['size']} | {r['frames']} | {r['ours_ms']:.1f} | {r['vtk_ms']:.1f} | "
                     f"{r['ratio']:.2f} | <= {r['target']:g} | {met} |")
    lines += ["", "Per-orbit medians (ms):", ""]
    for r in rows:
        lines.append(f"- {r['case']}: ours {fmt(r['ours_all'])}; VTK {fmt(r['vtk_all'])}"
                     + (f"; mean abs RGB difference of the two images {r['diff']:.1f} / 255" if not math.isnan(r['diff']) else ""))
    lines += ["", "Our commands (TF.json: the transfer function below, written to a temporary file):", ""]
    for r in rows:
        if r["cmd"]:
            lines.append(f"- {r['case']} ({r['variant']}): `{' '.join(display_command(r['cmd'], tf_path))}`")
    lines += ["", "Transfer function of the ct case, given to both (opacity per mm):", "", "```json",
              json.dumps(tf), "```"]
    lines += [
        "",
        "Images (left ours, right VTK, both at the start camera): "
        + ", ".join(f"`peer-{r['case']}.png`" for r in rows if r["cmd"]),
        "",
        "What is not the same (honestly):",
        "",
        f"- **ERT**: ours stops at accumulated alpha >= {args.ert:g}; VTK's GPU mapper has a fixed threshold "
        f"1 - 1/255 = {VTK_ERT:.4f} and no setting. The `-ert{VTK_ERT:.4f}` rows run ours at VTK's threshold "
        "(VTK's time reused from the row above).",
        "- **Empty-space skipping**: ours jumps over blocks that the TF (or hidden segments) leave transparent; "
        "VTK 9.1's GPU mapper samples every step inside the volume box. That is an algorithmic difference, "
        "and part of what the targets measure.",
        "- **Shading**: both Blinn-Phong with the same coefficients and a headlight; VTK's gradient and "
        "specular details (its light colours, gradient magnitude scaling, its own unlit threshold) differ, so "
        "shading intensities are close but not equal.",
        "- **Segmented**: ours looks up the label nearest-neighbour and uses the segment's TF (anatomy colour, "
        f"{SEGMENT_OPACITY_PER_MM} per mm from {SEGMENT_RAMP_HU[0]:g} to {SEGMENT_RAMP_HU[1]:g} HU); VTK's label-map "
        "mask mode uses the same per-label colour and opacity functions (`SetLabelColor`/`SetLabelScalarOpacity`). "
        "Unlabelled tissue is hidden in both (`--hide 0`; VTK: label 0 uses the main TFs, set to opacity 0).",
        "- **Volume texture**: both 16-bit (the CT is cast to int16 for VTK); jittered ray starts in both.",
        "- The machine is shared and software-rendered (Mesa llvmpipe): read the ratio, not the absolute times, "
        "and rerun before trusting one figure.",
        "",
    ]
    (args.out_dir / "peer.md").write_text("\n".join(lines))


if __name__ == "__main__":
    ensure_vtk_interpreter()
    sys.exit(main())
