<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata of the workbench (validated by the packaging_metainfo test). -->
<component type="desktop-application">
  <id>io.github.pvgrid.Workbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>pvgrid Workbench</name>
  <summary>Build and inspect probabilistic 3D voxel maps from tilted 2D laser sweeps</summary>
  <description>
    <p>
      Given the sweeps of a tilted 2D laser scanner, pvgrid turns them into points, registers
      them one after another into a voxel grid whose cells hold a continuous occupancy
      probability, and estimates each stop's pose with a recursive Bayesian filter or single
      Bayes' rule filtering.
    </p>
    <p>The workbench lets you:</p>
    <ul>
      <li>step through every registration and see each stop's raw cloud beside the map as it stood after that step</li>
      <li>threshold the probability volume with a histogram and a two-handle range</li>
      <li>re-run the registration with other filters and occupancy options</li>
      <li>open native sweep datasets, 3DTK scan folders and PCD, PLY or XYZ clouds</li>
    </ul>
    <p>
      The package also holds the pvgrid command line, which builds, evaluates, exports and
      renders the same maps without a display.
    </p>
  </description>
  <launchable type="desktop-id">io.github.pvgrid.Workbench.desktop</launchable>
  <provides>
    <binary>pvgrid-workbench</binary>
    <binary>pvgrid</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>DataVisualization</category>
  </categories>
  <keywords>
    <keyword>voxel</keyword>
    <keyword>occupancy</keyword>
    <keyword>laser</keyword>
    <keyword>point cloud</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
