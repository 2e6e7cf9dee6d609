<?xml version="1.0" encoding="UTF-8"?>
<!-- The volume formats Vesalius opens that shared-mime-info does not know (DICOM it does:
     application/dicom). Installed as share/mime/packages/org.vesalius.Vesalius.xml. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-nifti">
    <comment>NIfTI medical image</comment>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.nii"/>
    <glob pattern="*.nii.gz"/>
    <magic priority="50">
      <match type="string" offset="344" value="n+1\0"/>
      <match type="string" offset="4" value="n+2\0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-nrrd">
    <comment>NRRD volume</comment>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.nrrd"/>
    <glob pattern="*.nhdr"/>
    <magic priority="50">
      <match type="string" offset="0" value="NRRD000"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-metaimage">
    <comment>MetaImage volume</comment>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.mha"/>
    <glob pattern="*.mhd"/>
  </mime-type>
  <mime-type type="application/x-vtk-image-data">
    <comment>VTK image data</comment>
    <sub-class-of type="application/xml"/>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.vti"/>
  </mime-type>
</mime-info>
