#include <QtTest>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "VoxelTestGrids.h"
#include "pvgrid/map/Coarsen.h"
#include "pvgrid/offscreen/OffscreenRenderWindow.h"
#include "pvgrid/scene/vtk/FaceCulling.h"
#include "pvgrid/scene/vtk/LevelOfDetail.h"
#include "pvgrid/scene/vtk/MapActors.h"
#include "pvgrid/scene/vtk/VoxelMesh.h"

using namespace pvgrid;
using namespace pvgrid::test;

namespace {

/// The depth buffer of `props` drawn into a 160 x 120 offscreen window through a camera at `eye`
/// looking at `focus` (parallel projection when asked), with a fixed clipping range.
std::vector<float> depthOf(const std::vector<vtkSmartPointer<vtkProp>>& props,
                           const Eigen::Vector3d& eye, const Eigen::Vector3d& focus,
                           bool parallel) {
  constexpr int kWidth = 160;
  constexpr int kHeight = 120;
  vtkSmartPointer<vtkRenderWindow> window = createOffscreenRenderWindow(kWidth, kHeight);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  for (const auto& prop : props)
    renderer->AddViewProp(prop);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetFocalPoint(focus.x(), focus.y(), focus.z());
  const bool vertical = std::abs((focus - eye).normalized().z()) > 0.99;
  camera->SetViewUp(0.0, vertical ? 1.0 : 0.0, vertical ? 0.0 : 1.0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.2);
  camera->SetClippingRange(0.01, 20.0);
  window->Render();
  std::vector<float> depth(static_cast<std::size_t>(kWidth * kHeight));
  window->GetZbufferData(0, 0, kWidth - 1, kHeight - 1, depth.data());
  for (const auto& prop : props)
    renderer->RemoveViewProp(prop);
  return depth;
}

}  // namespace

/// The opaque voxel layer's face groups: rectangles through the solid, pocket groups, the
/// actors that skip what the camera cannot see, and their level of detail.
class TestFaceGroups : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY2(std::getenv("DISPLAY") == nullptr || std::string(std::getenv("DISPLAY")).empty(),
             "run with DISPLAY unset (CTest sets DISPLAY=)");
  }

  void opaqueMergingSpansFacesHiddenInsideTheSolid() {
    // A 6 x 6 slab with one cell on top: the slab's top has a hole under the cell. An opaque
    // view may draw one rectangle through it (the part under the cell is inside the solid).
    std::vector<VoxelKey> keys = cube({0, 0, 0}, 6);
    keys.erase(std::remove_if(keys.begin(), keys.end(), [](const VoxelKey& k) { return k.z > 0; }),
               keys.end());
    keys.push_back({2, 2, 1});
    const auto grid = gridWith(keys);
    VoxelMeshStats plain;
    buildVoxelFaceMesh(*grid, mergedSelection(false, false), &plain);
    VoxelMeshStats through;
    const VoxelFaceMeshes meshes =
        buildVoxelFaceMeshes(*grid, mergedSelection(true, false), &through);
    QCOMPARE(through.faces, plain.faces);
    // Bottom 1, slab sides 4, the cell's top and sides 5, the slab's top 1.
    QCOMPARE(through.quads, std::size_t(11));
    QVERIFY2(plain.quads > 11, qPrintable(QString::number(plain.quads)));
    QCOMPARE(meshes.size(), std::size_t(6));  // one group per direction
    // Four vertices of its own per quad, each direction in its own mesh.
    for (int d = 0; d < 6; ++d) {
      const VoxelFaceGroup& group = meshes[static_cast<std::size_t>(d)];
      QCOMPARE(group.direction, d);
      QCOMPARE(group.opening, -1);
      QCOMPARE(group.mesh->GetNumberOfPoints(), 4 * group.mesh->GetNumberOfCells());
      vtkDataArray* axis = group.mesh->GetCellData()->GetArray("normal_axis");
      for (vtkIdType c = 0; c < group.mesh->GetNumberOfCells(); ++c)
        QCOMPARE(static_cast<int>(axis->GetTuple1(c)), d);
    }
    QCOMPARE(meshes[5].mesh->GetNumberOfCells(), vtkIdType(2));  // +z: slab top and cell top
    double b[6];
    meshes[5].mesh->GetBounds(b);
    QVERIFY(std::abs(b[1] - 0.6) < 1e-6 && std::abs(b[3] - 0.6) < 1e-6);
  }

  void facesIntoAPocketOpenBelowAreGroupedByTheirOpening() {
    // A 5 x 5 slab whose middle cell is lifted by one: the empty cell under it is closed on
    // every side but the bottom, so the five faces around it are seen only from below. Placed
    // inside a block, and with the pocket on block borders in x, y and z (both signs).
    for (const VoxelKey& lifted : {VoxelKey{2, 2, 1}, VoxelKey{8, 3, 1}, VoxelKey{7, -8, 1},
                                   VoxelKey{-1, 8, 0}, VoxelKey{-8, -1, -8}}) {
      std::vector<VoxelKey> keys;
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          const bool middle = dx == 0 && dy == 0;
          keys.push_back({lifted.x + dx, lifted.y + dy, lifted.z - (middle ? 0 : 1)});
        }
      }
      const auto grid = gridWith(keys);
      VoxelMeshStats plain;
      buildVoxelFaceMeshes(*grid, mergedSelection(true, false), &plain);
      VoxelMeshStats grouped;
      const VoxelFaceMeshes groups =
          buildVoxelFaceMeshes(*grid, mergedSelection(true, true), &grouped);
      QCOMPARE(grouped.faces, plain.faces);
      int pocket_faces = 0;
      for (const VoxelFaceGroup& group : groups) {
        if (group.opening < 0)
          continue;
        QCOMPARE(group.opening, 4);  // -z
        QCOMPARE(group.mesh->GetNumberOfCells(), vtkIdType(1));
        pocket_faces += 1;
        double b[6];
        group.mesh->GetBounds(b);
        QVERIFY(b[5] <= lifted.z * 0.1 + 1e-6);  // all of them in the slab's layer
        // Skipped from above, drawn from below (the actor's test: direction or opening).
        vtkNew<vtkCamera> camera;
        const Eigen::Vector3d centre = grid->centerOf(lifted);
        camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
        camera->SetPosition(centre.x() + 3.0, centre.y() + 3.0, centre.z() + 2.0);
        QVERIFY(facesAwayFromCamera(group.direction, b, *camera) ||
                facesAwayFromCamera(4, b, *camera));
        camera->SetPosition(centre.x(), centre.y(), centre.z() - 2.0);
        QVERIFY(!facesAwayFromCamera(4, b, *camera));
      }
      // +x, -x, +y, -y of the four neighbours and -z of the lifted cell.
      QVERIFY2(pocket_faces == 5, qPrintable(QString("%1 pocket faces around (%2, %3, %4)")
                                                 .arg(pocket_faces)
                                                 .arg(lifted.x)
                                                 .arg(lifted.y)
                                                 .arg(lifted.z)));
    }
  }

  void skippedGroupsNeverHideASurfaceThatTheWholeMeshShows() {
    // Steps, lifted cells (pockets open below), a pit (open above), a wall with a niche and an
    // overhang, across block borders on both sides of 0. The opaque layer (rectangles through
    // the solid, one actor per direction and opening, each skipped when its faces cannot be
    // seen) must leave the same depth buffer as the plain merged mesh drawn whole, from every
    // side: above, below, level with the surface, inside the bounds, parallel along an axis.
    std::vector<VoxelKey> keys;
    std::uint32_t state = 99u;
    for (int y = -9; y <= 10; ++y) {
      for (int x = -10; x <= 9; ++x) {
        state = state * 1664525u + 1013904223u;
        const int z = (x + y + 40) / 7 - 5 + ((state >> 29) == 0 ? 1 : 0);
        if (x == 4 && y == -2)
          continue;  // a hole through the surface
        keys.push_back({x, y, z});
        if (x == 1 && y == 1)
          keys.push_back({x, y, z - 1});  // a thicker spot
      }
    }
    for (int y = -4; y <= 4; ++y) {
      for (int z = 0; z <= 4; ++z) {
        if (!(y == 0 && z == 2))
          keys.push_back({-6, y, z});  // a wall with a niche at y = 0, z = 2
      }
    }
    keys.push_back({-5, 2, 4});  // an overhang on the wall
    keys.push_back({-5, 3, 4});
    const auto grid = gridWith(keys);
    VoxelLayer layer;
    layer.grid = grid;
    const LayerProps culled = buildVoxelActors(layer);
    QVERIFY(culled.props.size() > 6);  // pocket groups exist

    auto whole = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(buildVoxelFaceMesh(*grid, mergedSelection(false, false)));
    mapper->ScalarVisibilityOff();
    whole->SetMapper(mapper);
    whole->GetProperty()->BackfaceCullingOn();

    const Eigen::Vector3d centre(-0.05, 0.05, 0.0);
    const struct {
      Eigen::Vector3d eye;
      bool parallel;
    } views[] = {
        {{2.0, -2.0, 2.0}, false},   // iso, above
        {{0.0, 0.0, 3.0}, true},     // top
        {{0.5, 0.3, -2.5}, false},   // below: into the pockets
        {{-1.5, 2.0, -0.4}, false},  // below the far corner
        {{2.5, 0.4, 0.0}, false},    // level with the surface
        {{-0.2, 0.1, 0.12}, false},  // inside the bounds, over the surface
        {{3.0, 0.0, 0.0}, true},     // parallel along -x
        {{-3.0, 0.01, 0.1}, true},   // parallel along +x: into the niche
    };
    for (const auto& view : views) {
      const std::vector<float> a = depthOf(culled.props, view.eye, centre, view.parallel);
      const std::vector<float> b = depthOf({whole}, view.eye, centre, view.parallel);
      // A skipped visible face shows what lies behind it: a depth difference of at least a
      // cell (> 1e-3 here). Rectangles that meet at an edge where the whole mesh has another
      // edge may rasterise a few edge pixels differently, a grazing side face a hair nearer.
      int drawn = 0;
      int differ = 0;
      int grazing = 0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        drawn += b[i] < 1.0f;
        differ += std::abs(a[i] - b[i]) > 1e-3f;
        grazing += std::abs(a[i] - b[i]) > 1e-6f;
      }
      const QString where = QString("from (%1, %2, %3): %4 / %5 of %6 pixels differ")
                                .arg(view.eye.x())
                                .arg(view.eye.y())
                                .arg(view.eye.z())
                                .arg(differ)
                                .arg(grazing)
                                .arg(drawn);
      QVERIFY2(drawn > 500, qPrintable(where));
      QVERIFY2(differ == 0 && grazing <= drawn / 1000, qPrintable(where));
    }
  }

  void aDirectionSeenFromBehindIsSkipped() {
    const double bounds[6] = {0.0, 1.0, 0.0, 2.0, 0.0, 3.0};
    vtkNew<vtkCamera> camera;
    camera->SetFocalPoint(0.5, 1.0, 1.5);
    camera->SetPosition(5.0, 1.0, 10.0);  // beyond +x and +z: -x and -z face away
    QVERIFY(facesAwayFromCamera(0, bounds, *camera));
    QVERIFY(!facesAwayFromCamera(1, bounds, *camera));
    QVERIFY(!facesAwayFromCamera(2, bounds, *camera));  // y inside the bounds: both can be seen
    QVERIFY(!facesAwayFromCamera(3, bounds, *camera));
    QVERIFY(facesAwayFromCamera(4, bounds, *camera));
    QVERIFY(!facesAwayFromCamera(5, bounds, *camera));
    camera->SetPosition(0.5, 1.0, 3.0);  // level with the top: -z faces behind or edge-on
    QVERIFY(facesAwayFromCamera(4, bounds, *camera));
    QVERIFY(!facesAwayFromCamera(5, bounds, *camera));
    camera->SetPosition(0.5, 1.0, 2.999);  // just below: a -z face on the top plane is seen
    QVERIFY(!facesAwayFromCamera(4, bounds, *camera));
    camera->SetPosition(0.5, 1.0, -1.0);  // below: +z faces away
    QVERIFY(facesAwayFromCamera(5, bounds, *camera));
    QVERIFY(!facesAwayFromCamera(4, bounds, *camera));
    camera->ParallelProjectionOn();  // looking up along +z from below
    QVERIFY(facesAwayFromCamera(5, bounds, *camera));
    QVERIFY(!facesAwayFromCamera(4, bounds, *camera));
    QVERIFY(facesAwayFromCamera(0, bounds, *camera));  // side faces edge-on: nothing to draw
    QVERIFY(facesAwayFromCamera(1, bounds, *camera));
    camera->Elevation(10.0);  // tilted: one side of the pair comes into view
    QVERIFY(facesAwayFromCamera(2, bounds, *camera) != facesAwayFromCamera(3, bounds, *camera));
  }

  void coarseDetailSwitchesEveryDirection() {
    VoxelLayer layer;
    layer.grid = gridWith(cube({0, 0, 0}, 8));
    layer.level_of_detail = true;
    layer.lod_min_quads = 0;
    const LayerProps built = buildVoxelActors(layer);
    vtkNew<vtkRenderer> renderer;
    std::vector<vtkDataObject*> full;
    for (const auto& prop : built.props) {
      renderer->AddViewProp(prop);
      full.push_back(vtkActor::SafeDownCast(prop)->GetMapper()->GetInput());
    }
    QCOMPARE(selectCoarseDetail(*renderer, true), 6);
    for (std::size_t i = 0; i < built.props.size(); ++i) {
      vtkDataObject* shown = vtkActor::SafeDownCast(built.props[i])->GetMapper()->GetInput();
      QVERIFY(shown != full[i]);
      // The coarse cube (4x cells): still one quad per side.
      QCOMPARE(vtkPolyData::SafeDownCast(shown)->GetNumberOfCells(), vtkIdType(1));
    }
    QCOMPARE(selectCoarseDetail(*renderer, false), 6);
    for (std::size_t i = 0; i < built.props.size(); ++i)
      QVERIFY(vtkActor::SafeDownCast(built.props[i])->GetMapper()->GetInput() == full[i]);
  }

  void coarseDetailOfPocketsComesFromTheirDirectionsActor() {
    // Pockets (lifted cells) at 5 cm: the full layer has pocket actors; while the camera moves
    // they show nothing and each direction's other actor shows the coarse faces (4x cells).
    std::vector<VoxelKey> keys;
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 16; ++x)
        keys.push_back({x, y, (x % 5 == 2 && y % 5 == 2) ? 1 : 0});
    }
    OccupancyOptions options;
    options.resolution = 0.05;
    auto grid = std::make_shared<VoxelGrid>(options);
    for (const VoxelKey& k : keys)
      grid->setLogOdds(k, logOddsOf(0.9));
    VoxelLayer layer;
    layer.grid = grid;
    layer.level_of_detail = true;
    layer.lod_min_quads = 0;
    const LayerProps built = buildVoxelActors(layer);
    vtkNew<vtkRenderer> renderer;
    for (const auto& prop : built.props)
      renderer->AddViewProp(prop);
    const auto cellsShown = [&] {
      std::vector<vtkIdType> cells;
      for (const auto& prop : built.props) {
        auto* mesh =
            vtkPolyData::SafeDownCast(vtkActor::SafeDownCast(prop)->GetMapper()->GetInput());
        cells.push_back(mesh->GetNumberOfCells());
      }
      return cells;
    };
    const std::vector<vtkIdType> full = cellsShown();
    QCOMPARE(selectCoarseDetail(*renderer, true), static_cast<int>(built.props.size()));
    const std::vector<vtkIdType> coarse = cellsShown();
    VoxelMeshStats expected;
    buildVoxelFaceMeshes(coarsenGrid(*grid, 2), mergedSelection(true, false), &expected);
    int empty = 0;
    vtkIdType total = 0;
    for (const vtkIdType n : coarse) {
      empty += n == 0;
      total += n;
    }
    QCOMPARE(static_cast<std::size_t>(total), expected.quads);
    QVERIFY2(empty >= 5, qPrintable(QString::number(empty)));  // the pocket actors
    selectCoarseDetail(*renderer, false);
    QVERIFY(cellsShown() == full);
  }
};

QTEST_APPLESS_MAIN(TestFaceGroups)
#include "TestFaceGroups.moc"
