#!/bin/sh
# Writes a 4 x 3 x 2 VTI CT of 24 int16 voxels of 100 (ASCII, values on points) to $1: a small
# valid file that VTK's XML reader reads, for the CLI tests that need one.
{
    printf '<?xml version="1.0"?>\n<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian">\n'
    printf '<ImageData WholeExtent="0 3 0 2 0 1" Origin="0 0 0" Spacing="1 1 1">\n<Piece Extent="0 3 0 2 0 1">\n'
    printf '<PointData Scalars="ct">\n<DataArray type="Int16" Name="ct" format="ascii">\n'
    i=0
    while [ $i -lt 24 ]; do
        printf '100 '
        i=$((i + 1))
    done
    printf '\n</DataArray>\n</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n'
} >"$1"
