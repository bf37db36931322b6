<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<package format="1" xmlns="https://wiki.freecad.org/Package_Metadata">
  <name>Clearance</name>
  <description>Certified minimum distance and clearance between trimmed NURBS faces and solids, computed with OpenCL (PoCL on the CPU, or a GPU). The workbench needs its compiled module (clearance/_core, C++ against OCCT 7.6 and Python 3.11), which the Addon Manager does not build: install the freecad-clearance .deb, or build from source with tools/main-job.sh (see README.md). Without it, documents with Clearance objects still open, keeping their results, and the commands say what is missing.</description>
  <version>0.1.0</version>
  <date>2026-12-16</date>
  <maintainer email="clearance@example.org">Clearance developers</maintainer>
  <license file="LICENSE">LGPL-2.1-or-later</license>
  <url type="repository" branch="main">https://example.org/clearance</url>
  <icon>Resources/icons/Clearance.svg</icon>
  <freecadmin>0.20.0</freecadmin>
  <pythonmin>3.11</pythonmin>
  <content>
    <workbench>
      <name>Clearance</name>
      <classname>ClearanceWorkbench</classname>
      <subdirectory>./</subdirectory>
      <icon>Resources/icons/Clearance.svg</icon>
      <freecadmin>0.20.0</freecadmin>
      <tag>clearance</tag>
      <tag>distance</tag>
      <tag>interference</tag>
      <tag>NURBS</tag>
      <tag>OpenCL</tag>
    </workbench>
  </content>
</package>
