#include <QtTest>

#include <memory>
#include <vector>

#include <vtkActor.h>
#include <vtkProp.h>

#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/vtk/LayerCache.h"

using namespace pvgrid;

namespace {

/// A grid of `n` occupied cells in a row.
std::shared_ptr<const VoxelGrid> rowOfCells(int n) {
  auto grid = std::make_shared<VoxelGrid>();
  for (int i = 0; i < n; ++i)
    grid->setLogOdds({i, 0, 0}, 2.0f);
  return grid;
}

std::shared_ptr<const Cloud> cloudOf(int n) {
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < n; ++i)
    cloud->add(Eigen::Vector3f(0.1f * i, 0.0f, 0.2f * i), Eigen::Vector3f::Zero(), BeamKind::Hit);
  return cloud;
}

}  // namespace

/// LayerCache: built layers reused for the same data and options, rebuilt otherwise.
class TestLayerCache : public QObject {
  Q_OBJECT
 private slots:
  void sameVoxelLayerIsBuiltOnce() {
    LayerCache cache;
    VoxelLayer layer;
    layer.grid = rowOfCells(5);
    VoxelMeshStats first;
    VoxelMeshStats second;
    const LayerProps a = cache.voxels(layer, &first);
    const LayerProps b = cache.voxels(layer, &second);
    QCOMPARE(cache.misses(), std::size_t(1));
    QCOMPARE(cache.hits(), std::size_t(1));
    QCOMPARE(a.props.front().Get(), b.props.front().Get());
    QCOMPARE(first.cells, std::size_t(5));
    QCOMPARE(second.cells, first.cells);
    QCOMPARE(second.faces, first.faces);
  }

  void anyChangedOptionOrOtherDataRebuilds() {
    LayerCache cache;
    VoxelLayer layer;
    layer.grid = rowOfCells(5);
    cache.voxels(layer);
    VoxelLayer threshold = layer;
    threshold.range = {0.8, 1.0, false};
    cache.voxels(threshold);
    VoxelLayer lower = layer;
    lower.max_z = 0.0;
    cache.voxels(lower);
    VoxelLayer other = layer;
    other.grid = rowOfCells(5);  // equal cells, another grid object
    cache.voxels(other);
    QCOMPARE(cache.misses(), std::size_t(4));
    QCOMPARE(cache.hits(), std::size_t(0));
    QCOMPARE(cache.size(), std::size_t(4));
  }

  void cloudsAreCachedByCloudAndColouring() {
    LayerCache cache;
    CloudLayer layer;
    layer.cloud = cloudOf(10);
    const CloudActor a = cache.cloud(layer);
    const CloudActor b = cache.cloud(layer);
    QCOMPARE(a.actor.Get(), b.actor.Get());
    QCOMPARE(a.point_count, std::size_t(10));
    CloudLayer clipped = layer;
    clipped.max_z = 0.5;  // points above 0.5 m are not drawn
    QCOMPARE(cache.cloud(clipped).point_count, std::size_t(3));
    QCOMPARE(cache.misses(), std::size_t(2));
    QCOMPARE(cache.hits(), std::size_t(1));
    // Another colour scale is another layer (the workbench's shared height scale grows while a
    // registration runs; a cached cloud must not keep the old scale).
    CloudLayer scaled = layer;
    scaled.color_range = std::make_pair(-5.0, 5.0);
    const CloudActor c = cache.cloud(scaled);
    QVERIFY(c.actor.Get() != a.actor.Get());
    QCOMPARE(c.coloring.min, -5.0);
    QCOMPARE(cache.misses(), std::size_t(3));
  }

  void leastRecentlyUsedIsEvictedFirst() {
    LayerCache cache(2);
    VoxelLayer a;
    a.grid = rowOfCells(1);
    VoxelLayer b;
    b.grid = rowOfCells(2);
    VoxelLayer c;
    c.grid = rowOfCells(3);
    cache.voxels(a);
    cache.voxels(b);
    cache.voxels(a);  // a is now the most recent
    cache.voxels(c);  // evicts b
    QCOMPARE(cache.size(), std::size_t(2));
    const std::size_t misses = cache.misses();
    cache.voxels(a);
    QCOMPARE(cache.misses(), misses);
    cache.voxels(b);
    QCOMPARE(cache.misses(), misses + 1);
  }

  void voxelLayersBeyondTheByteBudgetAreEvicted() {
    VoxelMeshStats one_cell;
    one_cell.points = 24;  // 6 quads of 4 vertices
    one_cell.quads = 6;
    const std::size_t bytes = voxelLayerBytes(one_cell);
    QCOMPARE(bytes, std::size_t(24 * 31 + 6 * 52));
    // Room for the three single cells (one mesh each) but not for a fourth.
    LayerCache cache(16, 3 * bytes);
    std::vector<VoxelLayer> layers(4);
    for (int i = 0; i < 4; ++i) {
      auto grid = std::make_shared<VoxelGrid>();
      grid->setLogOdds({10 * i, 0, 0}, 2.0f);
      layers[static_cast<std::size_t>(i)].grid = grid;
    }
    VoxelMeshStats stats;
    cache.voxels(layers[0], &stats);
    QCOMPARE(voxelLayerBytes(stats), bytes);
    cache.voxels(layers[1]);
    cache.voxels(layers[2]);
    QCOMPARE(cache.size(), std::size_t(3));
    QCOMPARE(cache.voxelBytes(), 3 * bytes);
    cache.voxels(layers[3]);  // evicts layers[0], the least recently used
    QCOMPARE(cache.size(), std::size_t(3));
    const std::size_t misses = cache.misses();
    cache.voxels(layers[1]);
    QCOMPARE(cache.misses(), misses);
    cache.voxels(layers[0]);
    QCOMPARE(cache.misses(), misses + 1);
    // A layer larger than the whole budget is still kept (alone).
    LayerCache small(16, 1);
    small.voxels(layers[0]);
    small.voxels(layers[1]);
    QCOMPARE(small.size(), std::size_t(1));
  }
};

QTEST_APPLESS_MAIN(TestLayerCache)
#include "TestLayerCache.moc"
