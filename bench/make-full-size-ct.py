#!/usr/bin/env python3
"""Writes a full-size clinical abdomen CT for the load benchmark: the test CT and its label map
resampled to 512x512x400 voxels (int16 CT, uint8 labels, gzip NIfTI), keeping the body's extent.

usage: make-full-size-ct.py SOURCE_FOLDER OUT_FOLDER [NX NY NZ]
SOURCE_FOLDER holds ct.nii.gz and labels.nii.gz (shared/data/totalseg-abdomen). Needs nibabel
and scipy (Debian: python3-nibabel python3-scipy)."""
import os
import sys

import nibabel as nib
import numpy as np
from scipy import ndimage


def resample(image, shape, order, dtype):
    data = np.asanyarray(image.dataobj)
    factors = [n / s for n, s in zip(shape, data.shape)]
    out = ndimage.zoom(data.astype(np.float32), factors, order=order, mode="nearest", grid_mode=True)
    affine = image.affine.copy()
    # grid_mode: the resampled voxels tile the same extent; spacing scales by the inverse factor and
    # the first voxel centre moves to half a new voxel inside the old first voxel's outer edge.
    for axis, f in enumerate(factors):
        column = affine[:3, axis].copy()
        affine[:3, 3] += column * (0.5 / f - 0.5)
        affine[:3, axis] = column / f
    result = nib.Nifti1Image(np.round(out).astype(dtype) if order == 0 else out.round().astype(dtype), affine)
    result.set_qform(affine, code=1)
    result.set_sform(affine, code=1)
    return result


def main():
    if len(sys.argv) not in (3, 6):
        sys.exit(__doc__)
    source, out = sys.argv[1], sys.argv[2]
    shape = tuple(int(v) for v in sys.argv[3:6]) if len(sys.argv) == 6 else (512, 512, 400)
    os.makedirs(out, exist_ok=True)
    ct = nib.load(os.path.join(source, "ct.nii.gz"))
    labels = nib.load(os.path.join(source, "labels.nii.gz"))
    nib.save(resample(ct, shape, 1, np.int16), os.path.join(out, "ct.nii.gz"))
    nib.save(resample(labels, shape, 0, np.uint8), os.path.join(out, "labels.nii.gz"))
    classes = os.path.join(source, "classes.tsv")
    if os.path.exists(classes):
        with open(classes, "rb") as src, open(os.path.join(out, "classes.tsv"), "wb") as dst:
            dst.write(src.read())
    print(os.path.join(out, "ct.nii.gz"), shape)


if __name__ == "__main__":
    main()
