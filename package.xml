<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<package format="1" xmlns="https://wiki.freecad.org/Package_Metadata">
  <name>Clearance</name>
  <description>Certified minimum distance and clearance between trimmed NURBS faces and solids, computed with OpenCL (PoCL on the CPU, or a GPU).</description>
  <version>0.1.0</version>
  <date>2026-12-13</date>
  <maintainer email="clearance@example.org">Clearance developers</maintainer>
  <license file="LICENSE">LGPL-2.1-or-later</license>
  <url type="repository" branch="main">https://example.org/clearance</url>
  <icon>Resources/icons/Clearance.svg</icon>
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
