#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkUnsignedCharArray.h>

#include "VoxelTestGrids.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Slice.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/offscreen/OffscreenRender.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/scene/vtk/Decorations.h"
#include "pvgrid/scene/vtk/IsoSurface.h"
#include "pvgrid/scene/vtk/MapActors.h"
#include "pvgrid/scene/vtk/SceneBuilder.h"
#include "pvgrid/scene/vtk/TrajectoryActor.h"
#include "pvgrid/scene/vtk/VoxelMesh.h"

using namespace pvgrid;
using namespace pvgrid::test;

namespace {

vtkIdType faceCount(const VoxelGrid& grid, const VoxelSelection& selection = {}) {
  return buildVoxelFaceMesh(grid, selection)->GetNumberOfPolys();
}

Eigen::Vector3d pointOf(vtkPolyData* poly, vtkIdType id) {
  double p[3];
  poly->GetPoint(id, p);
  return {p[0], p[1], p[2]};
}

/// `scene` rendered headless from above, without axes or scalar bar.
RgbImage renderFromAbove(SceneSpec scene, int width, int height) {
  scene.camera = CameraPreset::Top;
  scene.show_axes = false;
  scene.show_scalar_bar = false;
  RenderOptions options;
  options.width = width;
  options.height = height;
  return renderImage({scene}, options);
}

}  // namespace

class TestVoxelScene : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY2(std::getenv("DISPLAY") == nullptr || std::string(std::getenv("DISPLAY")).empty(),
             "run with DISPLAY unset (CTest sets DISPLAY=)");
  }

  void aSingleCellHasSixFacesAndEightCorners() {
    const auto grid = gridWith({{3, 4, 5}});
    VoxelMeshStats stats;
    vtkSmartPointer<vtkPolyData> mesh = buildVoxelFaceMesh(*grid, {}, &stats);
    QCOMPARE(mesh->GetNumberOfPolys(), vtkIdType(6));
    QCOMPARE(mesh->GetNumberOfPoints(), vtkIdType(8));
    QCOMPARE(stats.cells, std::size_t(1));
    QCOMPARE(stats.faces, std::size_t(6));
    double b[6];
    mesh->GetBounds(b);
    QVERIFY(std::abs(b[0] - 0.3) < 1e-6 && std::abs(b[1] - 0.4) < 1e-6);
    QVERIFY(std::abs(b[4] - 0.5) < 1e-6 && std::abs(b[5] - 0.6) < 1e-6);
  }

  void facesAreQuadsWithOutwardNormals() {
    const auto grid = gridWith({{0, 0, 0}});
    vtkSmartPointer<vtkPolyData> mesh = buildVoxelFaceMesh(*grid);
    auto* axis = vtkUnsignedCharArray::SafeDownCast(mesh->GetCellData()->GetArray("normal_axis"));
    QVERIFY(axis);
    const Eigen::Vector3d centre(0.05, 0.05, 0.05);
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c) {
      vtkNew<vtkIdList> ids;
      mesh->GetCellPoints(c, ids);
      QCOMPARE(ids->GetNumberOfIds(), vtkIdType(4));
      const Eigen::Vector3d a = pointOf(mesh, ids->GetId(0));
      const Eigen::Vector3d b = pointOf(mesh, ids->GetId(1));
      const Eigen::Vector3d d = pointOf(mesh, ids->GetId(2));
      const Eigen::Vector3d normal = (b - a).cross(d - a).normalized();
      Eigen::Vector3d expected = Eigen::Vector3d::Zero();
      const int k = axis->GetValue(c);
      expected[k / 2] = (k % 2) ? 1.0 : -1.0;
      QVERIFY(normal.isApprox(expected, 1e-6));
      // The face's centre lies half a cell from the cell's centre along its normal.
      const Eigen::Vector3d face_centre = 0.5 * (a + d);
      QVERIFY((face_centre - centre).isApprox(0.05 * expected, 1e-5));
    }
  }

  void twoAdjacentCellsHaveTenFaces() {
    QCOMPARE(faceCount(*gridWith({{1, 1, 1}, {2, 1, 1}})), vtkIdType(10));   // inside a block
    QCOMPARE(faceCount(*gridWith({{7, 1, 1}, {8, 1, 1}})), vtkIdType(10));   // across x blocks
    QCOMPARE(faceCount(*gridWith({{3, 7, 1}, {3, 8, 1}})), vtkIdType(10));   // across y blocks
    QCOMPARE(faceCount(*gridWith({{3, 3, 7}, {3, 3, 8}})), vtkIdType(10));   // across z blocks
    QCOMPARE(faceCount(*gridWith({{-1, 0, 0}, {0, 0, 0}})), vtkIdType(10));  // negative keys
    // Diagonal neighbours share no face.
    QCOMPARE(faceCount(*gridWith({{1, 1, 1}, {2, 2, 1}})), vtkIdType(12));
  }

  void aSolidThreeCubeHasFiftyFourFaces() {
    QCOMPARE(faceCount(*gridWith(cube({1, 1, 1}, 3))), vtkIdType(54));
    // The same cube across the corner of eight blocks.
    QCOMPARE(faceCount(*gridWith(cube({6, 6, 6}, 3))), vtkIdType(54));
    QCOMPARE(faceCount(*gridWith(cube({-2, -1, -2}, 3))), vtkIdType(54));
    // Vertices are shared inside a block: a 3x3x3 cube inside one block has the 4^3 - 2^3
    // lattice points of its surface.
    QCOMPARE(buildVoxelFaceMesh(*gridWith(cube({1, 1, 1}, 3)))->GetNumberOfPoints(), vtkIdType(56));
  }

  void faceScalarsAreTheCellProbabilities() {
    OccupancyOptions options;
    options.resolution = 0.1;
    VoxelGrid grid(options);
    grid.setLogOdds({0, 0, 0}, logOddsOf(0.6));
    grid.setLogOdds({5, 0, 0}, logOddsOf(0.95));
    vtkSmartPointer<vtkPolyData> mesh = buildVoxelFaceMesh(grid);
    vtkDataArray* p = mesh->GetCellData()->GetScalars();
    QVERIFY(p && std::string(p->GetName()) == "p");
    QCOMPARE(p->GetNumberOfTuples(), vtkIdType(12));
    for (vtkIdType c = 0; c < 12; ++c) {
      const double x = pointOf(mesh, mesh->GetCell(c)->GetPointId(0)).x();
      const double expected = grid.probability(VoxelKey{x < 0.25 ? 0 : 5, 0, 0});
      QVERIFY(std::abs(p->GetTuple1(c) - expected) < 1e-6);
    }
  }

  void voxelColoursAreTheLookupOfP() {
    VoxelLayer layer;
    layer.grid = [] {
      auto grid = gridWith({{0, 0, 0}}, 0.8);
      grid->setLogOdds({4, 0, 0}, logOddsOf(0.55));
      return grid;
    }();
    layer.color_map = ColorMapName::Magma;
    const LayerProps built = buildVoxelActors(layer);
    QVERIFY(built.coloring.has_value());
    QCOMPARE(built.coloring->title, std::string("p"));
    QCOMPARE(built.coloring->min, 0.5);
    QCOMPARE(built.coloring->max, 1.0);
    // One actor per face direction (the two cells are apart: all six directions have faces).
    QCOMPARE(built.props.size(), std::size_t(6));
    int faces = 0;
    int top_faces = 0;
    for (const auto& prop : built.props) {
      auto* actor = vtkActor::SafeDownCast(prop);
      QVERIFY(actor);
      auto* mesh = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
      auto* colors = vtkUnsignedCharArray::SafeDownCast(mesh->GetCellData()->GetArray("colors"));
      auto* vertex_colors =
          vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetArray("colors"));
      vtkDataArray* p = mesh->GetCellData()->GetArray("p");
      vtkDataArray* axis = mesh->GetCellData()->GetArray("normal_axis");
      QVERIFY(colors && vertex_colors && p && axis);
      QCOMPARE(colors->GetNumberOfTuples(), mesh->GetNumberOfCells());
      for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c) {
        ++faces;
        unsigned char rgb[3];
        colors->GetTypedTuple(c, rgb);
        // Every vertex of a quad carries the quad's colour (what the view draws).
        vtkCell* quad = mesh->GetCell(c);
        for (vtkIdType k = 0; k < quad->GetNumberOfPoints(); ++k) {
          unsigned char at_vertex[3];
          vertex_colors->GetTypedTuple(quad->GetPointId(k), at_vertex);
          QVERIFY(std::equal(rgb, rgb + 3, at_vertex));
        }
        QCOMPARE(axis->GetTuple1(c), axis->GetTuple1(0));  // one direction per actor
        if (axis->GetTuple1(c) != 5)
          continue;  // +z faces carry the map colour unshaded
        ++top_faces;
        const Rgb expected = sampleColorMap(ColorMapName::Magma, (p->GetTuple1(c) - 0.5) / 0.5);
        // A 256-entry table: within one entry (and rounding) of the continuous map.
        QVERIFY(std::abs(rgb[0] - expected.r * 255) <= 4);
        QVERIFY(std::abs(rgb[1] - expected.g * 255) <= 4);
        QVERIFY(std::abs(rgb[2] - expected.b * 255) <= 4);
      }
    }
    QCOMPARE(faces, 12);
    QCOMPARE(top_faces, 2);
  }

  void mergingJoinsEqualFacesIntoRectangles() {
    // A 4 x 4 x 1 slab of equal p inside one block: one quad per side (6) instead of 48 faces.
    std::vector<VoxelKey> slab;
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x)
        slab.push_back({x, y, 0});
    }
    const auto grid = gridWith(slab);
    VoxelSelection merged;
    merged.merge = true;
    VoxelMeshStats stats;
    vtkSmartPointer<vtkPolyData> mesh = buildVoxelFaceMesh(*grid, merged, &stats);
    QCOMPARE(stats.faces, std::size_t(48));
    QCOMPARE(stats.quads, std::size_t(6));
    QCOMPARE(mesh->GetNumberOfPolys(), vtkIdType(6));
    double b[6];
    mesh->GetBounds(b);
    QVERIFY(std::abs(b[1] - 0.4) < 1e-6 && std::abs(b[3] - 0.4) < 1e-6 &&
            std::abs(b[5] - 0.1) < 1e-6);
    // Different p values are never merged.
    grid->setLogOdds({0, 0, 0}, logOddsOf(0.6));
    buildVoxelFaceMesh(*grid, merged, &stats);
    QVERIFY(stats.quads > 6);
    // Merged and unmerged meshes cover the same area.
    const auto area = [](vtkPolyData* poly) {
      double total = 0.0;
      for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c) {
        vtkNew<vtkIdList> ids;
        poly->GetCellPoints(c, ids);
        const Eigen::Vector3d a = pointOf(poly, ids->GetId(0));
        total += (pointOf(poly, ids->GetId(1)) - a).cross(pointOf(poly, ids->GetId(3)) - a).norm();
      }
      return total;
    };
    const auto cubeGrid = gridWith(cube({5, 5, 5}, 3));
    QVERIFY(std::abs(area(buildVoxelFaceMesh(*cubeGrid, merged)) -
                     area(buildVoxelFaceMesh(*cubeGrid))) < 1e-6);
    QVERIFY(std::abs(area(buildVoxelFaceMesh(*cubeGrid)) - 54 * 0.01) < 1e-6);
  }

  void thresholdSelectsCellsByProbability() {
    OccupancyOptions options;
    options.resolution = 0.1;
    VoxelGrid grid(options);
    grid.setLogOdds({0, 0, 0}, logOddsOf(0.3));
    grid.setLogOdds({3, 0, 0}, logOddsOf(0.6));
    grid.setLogOdds({6, 0, 0}, logOddsOf(0.9));
    VoxelMeshStats stats;
    buildVoxelFaceMesh(grid, {}, &stats);
    QCOMPARE(stats.cells, std::size_t(2));  // occupied: p in (0.5, 1]
    VoxelSelection high;
    high.range = {0.7, 1.0, false};
    buildVoxelFaceMesh(grid, high, &stats);
    QCOMPARE(stats.cells, std::size_t(1));
    VoxelSelection free_cells;
    free_cells.range = parseCellThreshold("0:0.5");
    buildVoxelFaceMesh(grid, free_cells, &stats);
    QCOMPARE(stats.cells, std::size_t(1));
    VoxelSelection all;
    all.range = parseCellThreshold("0:1");
    QCOMPARE(faceCount(grid, all), vtkIdType(18));
    VoxelSelection bad;
    bad.range = {0.8, 0.6, false};
    QVERIFY_EXCEPTION_THROWN(buildVoxelFaceMesh(grid, bad), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(parseCellThreshold("0.7"), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(parseCellThreshold("0.7:1.5"), InvalidArgument);
  }

  void heightLimitHidesTheCellsAboveIt() {
    // A column of 3 cells, centres at z = 0.05, 0.15, 0.25: max_z = 0.2 keeps two of them,
    // and the second one's top face becomes exposed.
    const auto grid = gridWith({{0, 0, 0}, {0, 0, 1}, {0, 0, 2}});
    QCOMPARE(faceCount(*grid), vtkIdType(14));
    VoxelSelection clipped;
    clipped.max_z = 0.2;
    VoxelMeshStats stats;
    vtkSmartPointer<vtkPolyData> mesh = buildVoxelFaceMesh(*grid, clipped, &stats);
    QCOMPARE(stats.cells, std::size_t(2));
    QCOMPARE(mesh->GetNumberOfPolys(), vtkIdType(10));
    QVERIFY(std::abs(mesh->GetBounds()[5] - 0.2) < 1e-6);
  }

  void unknownHullCoversTheUnobservedCellsOfTheBounds() {
    // Two observed corners of a 3x3x3 box: 25 unknown cells whose hull still has 54 faces.
    const auto grid = gridWith({{0, 0, 0}, {2, 2, 2}});
    VoxelMeshStats stats;
    vtkSmartPointer<vtkPolyData> mesh = buildUnknownFaceMesh(*grid, {}, &stats);
    QCOMPARE(stats.cells, std::size_t(25));
    QCOMPARE(mesh->GetNumberOfPolys(), vtkIdType(54));
    QCOMPARE(mesh->GetCellData()->GetScalars()->GetTuple1(0), 0.5);
  }

  void ellipsoidAxesAreSqrtOfTheEigenvalues() {
    PoseWithCovariance pose;
    pose.mean = Pose::fromXyzRpy(1.0, 2.0, 0.5, 0.0, 0.0, M_PI / 2);  // yaw 90 degrees
    pose.covariance = Matrix6d::Identity() * 1e-4;
    pose.covariance(0, 0) = 0.04;    // local x: sigma 0.2 m
    pose.covariance(1, 1) = 0.01;    // local y: sigma 0.1 m
    pose.covariance(2, 2) = 0.0025;  // z: sigma 0.05 m
    const Ellipsoid e = covarianceEllipsoid(pose);
    QVERIFY(e.center.isApprox(Eigen::Vector3d(1.0, 2.0, 0.5)));
    QVERIFY(e.radii.isApprox(Eigen::Vector3d(0.05, 0.1, 0.2), 1e-9));
    // The longest axis (local x) points along world y after the 90 degree yaw.
    QVERIFY(std::abs(std::abs(e.axes.col(2).dot(Eigen::Vector3d::UnitY())) - 1.0) < 1e-9);
    QVERIFY(std::abs(std::abs(e.axes.col(1).dot(Eigen::Vector3d::UnitX())) - 1.0) < 1e-9);
    QVERIFY(std::abs(e.axes.determinant() - 1.0) < 1e-9);
    const Ellipsoid twice = covarianceEllipsoid(pose, 2.0);
    QVERIFY(twice.radii.isApprox(2.0 * e.radii));
    // The unit sphere's point (0, 0, 1) maps to the end of the longest semi-axis.
    const Eigen::Vector4d tip = ellipsoidTransform(e) * Eigen::Vector4d(0, 0, 1, 1);
    QVERIFY(std::abs((tip.head<3>() - e.center).norm() - 0.2) < 1e-9);
  }

  void trajectoryDrawsAMarkerPerEstimate() {
    auto stops = std::make_shared<std::vector<TrajectoryStop>>(2);
    (*stops)[0].prior = PoseWithCovariance::fromSigmas(Pose::identity(), Vector6d::Constant(0.1));
    (*stops)[1].prior =
        PoseWithCovariance::fromSigmas(Pose::fromXyzRpy(1, 0, 0, 0, 0, 0), Vector6d::Constant(0.2));
    (*stops)[1].measurement = (*stops)[1].prior;
    PoseWithCovariance truth;
    truth.mean = Pose::fromXyzRpy(1.1, 0, 0, 0, 0, 0);
    (*stops)[1].posterior = truth;  // zero covariance: no ellipsoid
    TrajectoryLayer layer;
    layer.stops = stops;
    const LayerProps built = buildTrajectoryActors(layer);
    // 1 line + 4 markers + 3 ellipsoids.
    QCOMPARE(built.props.size(), std::size_t(8));
    QCOMPARE(built.items, std::size_t(2));
    QVERIFY(!built.coloring);
  }

  void coincidentEstimatesShowThePosteriorsColour() {
    // Prior, measurement and posterior at one place: the posterior's green must show, not a
    // z-fought mix of orange, blue and green.
    auto stops = std::make_shared<std::vector<TrajectoryStop>>(1);
    PoseWithCovariance pose;
    pose.mean = Pose::identity();
    (*stops)[0].prior = pose;
    (*stops)[0].measurement = pose;
    (*stops)[0].posterior = pose;
    SceneSpec scene;
    TrajectoryLayer layer;
    layer.stops = stops;
    layer.marker_radius = 0.5;
    scene.trajectories.push_back(layer);
    const RgbImage image = renderFromAbove(scene, 120, 120);
    const Rgb green = layer.posterior_color;
    int posterior = 0;
    int other = 0;
    for (int y = 40; y < 80; ++y) {
      for (int x = 40; x < 80; ++x) {
        const std::uint8_t* c = image.at(x, y);
        if (int(c[0]) + int(c[1]) + int(c[2]) == 3 * 255)
          continue;  // background
        // Shaded green: green the largest channel, as in the posterior's colour.
        const bool is_green = c[1] > c[0] && c[1] > c[2];
        (is_green ? posterior : other) += 1;
      }
    }
    QVERIFY2(green.g > green.r && green.g > green.b, "the posterior colour is green");
    QVERIFY2(posterior > 1000 && other == 0,
             qPrintable(QString("%1 green, %2 other").arg(posterior).arg(other)));
  }

  void sliceQuadLiesOnThePlane() {
    const auto grid = gridWith(cube({0, 0, 0}, 4));
    for (const Eigen::Vector3d& normal :
         {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 2)}) {
      SlicePlane plane;
      plane.point = {0.2, 0.2, 0.25};
      plane.normal = normal;
      const SliceImage slice = sliceGrid(*grid, plane);
      QVERIFY(!slice.isEmpty());
      vtkSmartPointer<vtkPolyData> quad = buildSliceQuad(slice);
      QCOMPARE(quad->GetNumberOfPoints(), vtkIdType(4));
      const Eigen::Vector3d n = normal.normalized();
      for (vtkIdType i = 0; i < 4; ++i)
        QVERIFY(std::abs((pointOf(quad, i) - plane.point).dot(n)) < 1e-6);
      // Pixel (0, 0)'s centre is half a pixel inside the quad's first corner.
      const Eigen::Vector3d corner = pointOf(quad, 0);
      QVERIFY((corner + 0.5 * slice.pixel_size * (slice.basis.u + slice.basis.v))
                  .isApprox(slice.origin, 1e-6));
      // The quad spans width x height pixels.
      QVERIFY(std::abs((pointOf(quad, 1) - corner).norm() - slice.width * slice.pixel_size) < 1e-6);
    }
    SliceLayer layer;
    layer.slice =
        std::make_shared<SliceImage>(sliceGrid(*grid, SlicePlane{{0.2, 0.2, 0.25}, {0, 0, 1}}));
    const LayerProps built = buildSliceActors(layer);
    QCOMPARE(built.props.size(), std::size_t(1));
    QVERIFY(std::abs(built.bounds.min.z() - 0.25) < 1e-6 &&
            std::abs(built.bounds.max.z() - 0.25) < 1e-6);
  }

  void isoSurfaceWrapsAnOccupiedBlock() {
    Lattice lattice;
    lattice.spacing = 0.1;
    lattice.dims = {7, 7, 7};
    DenseVolume volume = DenseVolume::filled(lattice);
    for (int k = 2; k <= 4; ++k) {
      for (int j = 2; j <= 4; ++j) {
        for (int i = 2; i <= 4; ++i)
          volume.setObserved(i, j, k, 0.9f);
      }
    }
    vtkSmartPointer<vtkPolyData> surface = buildIsoSurface(volume, 0.7);
    QVERIFY(surface->GetNumberOfCells() > 0);
    double b[6];
    surface->GetBounds(b);
    // p = 0.7 lies half-way between the block's outer centres (0.2, 0.4 m) and the neighbours.
    QVERIFY(std::abs(b[0] - 0.15) < 1e-6 && std::abs(b[1] - 0.45) < 1e-6);
    QVERIFY(std::abs(b[4] - 0.15) < 1e-6 && std::abs(b[5] - 0.45) < 1e-6);
    QVERIFY(surface->GetPointData()->GetNormals() != nullptr);
    QCOMPARE(buildIsoSurface(volume, 0.95)->GetNumberOfCells(), vtkIdType(0));
    QVERIFY_EXCEPTION_THROWN(buildIsoSurface(volume, 1.0), InvalidArgument);
    vtkSmartPointer<vtkImageData> image = denseVolumeToImage(volume);
    QCOMPARE(image->GetNumberOfPoints(), vtkIdType(343));
  }

  void aThresholdThatSelectsNothingShowsNoScalarBar() {
    // An empty range (e.g. (0, 0] typed in the workbench) draws no cell: its colour scale, all
    // ticks at the same value, would only mislead.
    SceneSpec scene;
    VoxelLayer layer;
    layer.grid = gridWith(cube({0, 0, 0}, 2), 0.9);
    scene.voxels.push_back(layer);
    const SceneBuilder builder;
    vtkNew<vtkRenderer> shown;
    QVERIFY(builder.populate(*shown, scene, 400, 300).scalar_bar);
    scene.voxels.front().range = {0.0, 0.0, true};
    vtkNew<vtkRenderer> empty;
    const SceneSummary summary = builder.populate(*empty, scene, 400, 300);
    QCOMPARE(summary.voxel_cells, std::size_t(0));
    QVERIFY(!summary.scalar_bar);
  }

  void aNarrowViewKeepsTheScalarBarsLabelsAndTheDataApart() {
    // 200 px wide, as each half of a 400 px side-by-side picture: the labels right of the bar
    // ("0.50", "1.00") used to run off the edge, and the bar then moved onto the data.
    SceneSpec scene;
    VoxelLayer layer;
    layer.grid = gridWith(cube({0, 0, 0}, 6), 0.9);
    scene.voxels.push_back(layer);
    scene.camera = CameraPreset::Top;
    scene.show_axes = false;  // the scene of the picture and of the camera check below
    RenderOptions options;
    options.width = 200;
    options.height = 150;
    const RgbImage image = renderImage({scene}, options);
    const auto isBackground = [&](int x, int y) {
      const std::uint8_t* c = image.at(x, y);
      return int(c[0]) + int(c[1]) + int(c[2]) == 3 * 255;
    };
    for (int y = 0; y < image.height; ++y) {
      QVERIFY2(isBackground(image.width - 1, y), qPrintable(QString("label at row %1").arg(y)));
      QVERIFY(isBackground(image.width - 2, y));
    }
    // The camera keeps the bar's share free: every corner of the data projects left of it,
    // and the bar's left edge (where the labels' room was measured from) is right of the data.
    const SceneBuilder builder;
    vtkNew<vtkRenderer> renderer;
    const SceneSummary summary = builder.populate(*renderer, scene, 200, 150);
    QVERIFY(summary.scalar_bar_share > 0.16);
    vtkMatrix4x4* projection = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
        200.0 / 150.0, -1.0, 1.0);
    const Aabb& box = summary.bounds;
    double right = -1.0;  // the largest viewport x of a data corner, 0..1
    for (int corner = 0; corner < 8; ++corner) {
      const double in[4] = {corner & 1 ? box.max.x() : box.min.x(),
                            corner & 2 ? box.max.y() : box.min.y(),
                            corner & 4 ? box.max.z() : box.min.z(), 1.0};
      double out[4];
      projection->MultiplyPoint(in, out);
      right = std::max(right, 0.5 * (out[0] / out[3] + 1.0));
    }
    QVERIFY2(
        right <= 1.0 - summary.scalar_bar_share + 1e-6,
        qPrintable(
            QString("data to %1, bar from %2").arg(right).arg(1.0 - summary.scalar_bar_share)));
    // A wide view keeps the usual 16 %.
    vtkNew<vtkRenderer> wide;
    QCOMPARE(builder.populate(*wide, scene, 800, 600).scalar_bar_share, 0.16);
  }

  void scalarBarLabelsStayApartOverANarrowRange() {
    // Five labels over (0.97, 1] with two decimals read 1.00, 0.99, 0.98, 0.98, 0.97.
    ScalarColoring coloring;
    coloring.title = "p";
    const auto format = [&](double min, double max) {
      coloring.min = min;
      coloring.max = max;
      vtkSmartPointer<vtkProp> prop = buildScalarBar(coloring, Background::White, 12, 400);
      return std::string(vtkScalarBarActor::SafeDownCast(prop)->GetLabelFormat());
    };
    QCOMPARE(format(0.5, 1.0), std::string("%.2f"));
    QCOMPARE(format(-0.1, 2.25), std::string("%.2f"));
    QCOMPARE(format(0.97, 1.0), std::string("%.3f"));
    QCOMPARE(format(0.999, 1.0), std::string("%.4f"));
    QCOMPARE(format(0.5, 0.5), std::string("%.2f"));
  }

  void renderedVoxelsShowTheirColourFromAbove() {
    SceneSpec scene;
    VoxelLayer layer;
    layer.grid = gridWith(cube({0, 0, 0}, 6), 0.971);  // the clamp: the map's top colour
    layer.color_map = ColorMapName::Viridis;
    scene.voxels.push_back(layer);
    const RgbImage image = renderFromAbove(scene, 160, 120);
    const std::uint8_t* centre = image.at(80, 60);
    // Lit faces keep the hue of viridis' bright end (yellow-green): red and green high, blue low.
    QVERIFY2(centre[0] > 120 && centre[1] > 120 && centre[2] < 110,
             qPrintable(QString("%1 %2 %3").arg(centre[0]).arg(centre[1]).arg(centre[2])));
    const std::uint8_t* corner = image.at(2, 2);
    QCOMPARE(int(corner[0]) + int(corner[1]) + int(corner[2]), 3 * 255);
  }
};

QTEST_APPLESS_MAIN(TestVoxelScene)
#include "TestVoxelScene.moc"
