#include <QtTest>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <set>
#include <tuple>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGlyph3DMapper.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/offscreen/OffscreenRender.h"
#include "pvgrid/offscreen/OffscreenRenderWindow.h"
#include "pvgrid/scene/AnalysisLayers.h"
#include "pvgrid/scene/ColorMap.h"
#include "pvgrid/scene/vtk/Camera.h"
#include "pvgrid/scene/vtk/CloudActor.h"
#include "pvgrid/scene/vtk/Decorations.h"
#include "pvgrid/scene/vtk/MapActors.h"
#include "pvgrid/scene/vtk/SceneBuilder.h"

using namespace pvgrid;

namespace {

/// A square grid of n x n Hit points in the plane z = height, spacing 0.1 m, plus `misses`
/// NoReturn beams; the origin of every beam is (0, 0, 1).
Cloud gridCloud(int n, double height, int misses = 0) {
  Cloud cloud;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      cloud.add(Eigen::Vector3f(0.1f * i, 0.1f * j, static_cast<float>(height + 0.01 * i)),
                Eigen::Vector3f(0, 0, 1), BeamKind::Hit);
    }
  }
  for (int k = 0; k < misses; ++k) {
    cloud.add(Eigen::Vector3f(30, 0, 0), Eigen::Vector3f(0, 0, 1), BeamKind::NoReturn);
  }
  return cloud;
}

vtkPolyData* polyDataOf(const CloudActor& built) {
  return vtkPolyData::SafeDownCast(built.actor->GetMapper()->GetInput());
}

std::tuple<int, int, int> colorAt(vtkPolyData* poly, vtkIdType id) {
  auto* colors = vtkUnsignedCharArray::SafeDownCast(poly->GetPointData()->GetScalars());
  unsigned char rgb[3];
  colors->GetTypedTuple(id, rgb);
  return {rgb[0], rgb[1], rgb[2]};
}

}  // namespace

class TestSceneBuilders : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    // Headless means headless: these tests must not depend on an X server.
    QVERIFY2(std::getenv("DISPLAY") == nullptr || std::string(std::getenv("DISPLAY")).empty(),
             "run with DISPLAY unset (CTest sets DISPLAY=)");
  }

  void cloudActorHasOnePointPerHit() {
    CloudLayer layer;
    layer.cloud = std::make_shared<Cloud>(gridCloud(7, 0.0, 5));
    const CloudActor built = buildCloudActor(layer);
    QCOMPARE(built.point_count, std::size_t(49));
    QCOMPARE(polyDataOf(built)->GetNumberOfPoints(), vtkIdType(49));
    QCOMPARE(polyDataOf(built)->GetNumberOfVerts(), vtkIdType(49));
  }

  void heightColouringSpansTheMap() {
    CloudLayer layer;
    layer.cloud = std::make_shared<Cloud>(gridCloud(5, 1.0));
    const CloudActor built = buildCloudActor(layer);
    QCOMPARE(built.coloring.min, 1.0);
    QVERIFY(std::abs(built.coloring.max - 1.04) < 1e-6);
    // The lowest point gets viridis(0) = (0.267, 0.005, 0.329) -> (68, 1, 84).
    QCOMPARE(colorAt(polyDataOf(built), 0), std::make_tuple(68, 1, 84));
  }

  void fixedColourRangeGivesTheSameColourForTheSameHeight() {
    // Two clouds spanning other heights share a scale: z = 1.0 has one colour in both.
    CloudLayer low;
    low.cloud = std::make_shared<Cloud>(gridCloud(5, 1.0));
    CloudLayer high;
    high.cloud = std::make_shared<Cloud>(gridCloud(5, 0.5));
    low.color_range = high.color_range = std::make_pair(0.0, 2.0);
    const CloudActor a = buildCloudActor(low);
    const CloudActor b = buildCloudActor(high);
    QCOMPARE(a.coloring.min, 0.0);
    QCOMPARE(a.coloring.max, 2.0);
    QCOMPARE(b.coloring.max, 2.0);
    // Point 0 of `low` is at z = 1.0, the middle of the scale; viridis(0.5) = (33, 145, 140).
    const Rgb mid = sampleColorMap(ColorMapName::Viridis, 0.5);
    const auto expected =
        std::make_tuple(int(std::lround(mid.r * 255)), int(std::lround(mid.g * 255)),
                        int(std::lround(mid.b * 255)));
    QCOMPARE(colorAt(polyDataOf(a), 0), expected);
    // `high` reaches z = 1.0 at i = 50, beyond its 5 x 5 points: its highest point (z = 0.54)
    // is darker than the middle, unlike with its own range, where it takes the top colour.
    QVERIFY(std::get<1>(colorAt(polyDataOf(b), 24)) < std::get<1>(expected));
  }

  void arrowLengthsRunFromHalfToFullFromTheWeakestToTheStrongest() {
    auto samples = std::make_shared<ArrowSamples>();
    samples->positions = {{0, 0, 0}, {0.2, 0, 0}};
    samples->vectors = {{1, 0, 0}, {3, 0, 0}};
    samples->magnitudes = {1.0, 3.0};
    samples->spacing = 0.2;
    ArrowLayer layer;
    layer.arrows = samples;
    const LayerProps built = buildArrowActors(layer);
    auto* actor = vtkActor::SafeDownCast(built.props.at(0));
    QVERIFY(actor != nullptr);
    auto* mapper = vtkGlyph3DMapper::SafeDownCast(actor->GetMapper());
    QVERIFY(mapper != nullptr);
    // The mapper scales by (m - r0) / (r1 - r0) times the factor, clamped: r0 = 2 * 1 - 3
    // makes the weakest arrow 0.5 and the strongest 1 times 1.5 spacings.
    QVERIFY(mapper->GetClamping());
    QCOMPARE(mapper->GetRange()[0], -1.0);
    QCOMPARE(mapper->GetRange()[1], 3.0);
    QVERIFY(std::abs(mapper->GetScaleFactor() - 0.3) < 1e-12);
  }

  void automaticArrowSpacingGrowsWithTheMap() {
    GradientField room;
    room.lattice.dims = Eigen::Vector3i(162, 122, 54);  // 8 x 6 m at 5 cm
    GradientField corridor;
    corridor.lattice.dims = Eigen::Vector3i(820, 120, 260);  // 41 m long
    QCOMPARE(autoArrowStride(room), kMinAutoArrowStride);
    QCOMPARE(autoArrowStride(corridor), 8);
    QCOMPARE(arrowOptionsFor(corridor, {}).stride, 8);
    GradientArrowLayerOptions fixed;
    fixed.stride = 2;
    QCOMPARE(arrowOptionsFor(corridor, fixed).stride, 2);
  }

  void colourByStopGivesDistinctColours() {
    Cloud merged;
    for (int stop = 0; stop < 4; ++stop)
      merged.append(gridCloud(3, stop * 1.0), stop);
    CloudLayer layer;
    layer.cloud = std::make_shared<Cloud>(merged);
    layer.color_by = ColorBy::Stop;
    const CloudActor built = buildCloudActor(layer);
    QCOMPARE(built.coloring.categories, 4);
    std::set<std::tuple<int, int, int>> colours;
    for (int stop = 0; stop < 4; ++stop)
      colours.insert(colorAt(polyDataOf(built), stop * 9));
    QCOMPARE(colours.size(), std::size_t(4));
    // Within one stop every point has the same colour.
    QCOMPARE(colorAt(polyDataOf(built), 9), colorAt(polyDataOf(built), 17));
  }

  void intensityColouringNeedsIntensities() {
    CloudLayer layer;
    layer.cloud = std::make_shared<Cloud>(gridCloud(2, 0.0));
    layer.color_by = ColorBy::Intensity;
    QVERIFY_EXCEPTION_THROWN(buildCloudActor(layer), InvalidArgument);
  }

  void rangeColouringMeasuresFromTheRayOrigin() {
    Cloud cloud;
    cloud.add(Eigen::Vector3f(3, 0, 1), Eigen::Vector3f(0, 0, 1), BeamKind::Hit);
    cloud.add(Eigen::Vector3f(0, 5, 1), Eigen::Vector3f(0, 0, 1), BeamKind::Hit);
    CloudLayer layer;
    layer.cloud = std::make_shared<Cloud>(cloud);
    layer.color_by = ColorBy::Range;
    const CloudActor built = buildCloudActor(layer);
    QVERIFY(std::abs(built.coloring.min - 3.0) < 1e-6);
    QVERIFY(std::abs(built.coloring.max - 5.0) < 1e-6);
  }

  void viridisIsMonotonicInLuminance() {
    for (const ColorMapName map :
         {ColorMapName::Viridis, ColorMapName::Cividis, ColorMapName::Magma, ColorMapName::Plasma,
          ColorMapName::Inferno, ColorMapName::Gray}) {
      double previous = -1.0;
      for (int i = 0; i <= 255; ++i) {
        const double y = luma(sampleColorMap(map, i / 255.0));
        QVERIFY2(y > previous, colorMapName(map));
        previous = y;
      }
    }
    // Turbo is a rainbow: its luminance rises, then falls (not monotonic on purpose).
    QVERIFY(luma(sampleColorMap(ColorMapName::Turbo, 0.5)) >
            luma(sampleColorMap(ColorMapName::Turbo, 1.0)));
  }

  void colourMapEndsMatchPublishedTables() {
    const Rgb v0 = sampleColorMap(ColorMapName::Viridis, 0.0);
    const Rgb v1 = sampleColorMap(ColorMapName::Viridis, 1.0);
    QVERIFY(std::abs(v0.r - 0.267004) < 1e-9 && std::abs(v0.b - 0.329415) < 1e-9);
    QVERIFY(std::abs(v1.r - 0.993248) < 1e-9 && std::abs(v1.g - 0.906157) < 1e-9);
    QCOMPARE(parseColorMap("Cividis"), ColorMapName::Cividis);
    QVERIFY_EXCEPTION_THROWN(parseColorMap("jet"), InvalidArgument);
  }

  void cameraPresetsLookAlongTheirAxes() {
    Aabb box;
    box.extend(Eigen::Vector3d(-1, -2, 0));
    box.extend(Eigen::Vector3d(3, 2, 1));
    const struct {
      CameraPreset preset;
      Eigen::Vector3d direction;
    } cases[] = {{CameraPreset::Top, {0, 0, -1}},
                 {CameraPreset::Front, {0, 1, 0}},
                 {CameraPreset::Side, {-1, 0, 0}},
                 {CameraPreset::Iso, Eigen::Vector3d(-1, 1, -1).normalized()}};
    for (const auto& c : cases) {
      vtkNew<vtkCamera> camera;
      fitCamera(*camera, c.preset, box, 4.0 / 3.0);
      double dop[3];
      camera->GetDirectionOfProjection(dop);
      QVERIFY2(Eigen::Vector3d(dop[0], dop[1], dop[2]).isApprox(c.direction, 1e-9),
               cameraPresetName(c.preset));
      double focal[3];
      camera->GetFocalPoint(focal);
      QVERIFY(Eigen::Vector3d(focal[0], focal[1], focal[2]).isApprox(Eigen::Vector3d(1, 0, 0.5)));
      double up[3];
      camera->GetViewUp(up);
      if (c.preset == CameraPreset::Top) {
        QVERIFY(Eigen::Vector3d(up[0], up[1], up[2]).isApprox(Eigen::Vector3d::UnitY()));
      } else {
        QVERIFY(up[2] > 0.5);  // z up on screen
      }
    }
  }

  void niceAxisLengthsAreRound() {
    QCOMPARE(niceAxisLength(5.0), 1.0);
    QCOMPARE(niceAxisLength(12.0), 2.0);
    QCOMPARE(niceAxisLength(0.4), 0.1);
    QCOMPARE(niceAxisLength(30.0), 5.0);
  }

  void offscreenRenderShowsPlaneInItsColourOnWhite() {
    // A dense plane of a single stop, coloured by stop with turbo (one stop: turbo's first
    // colour, a dark purple), seen from the top: its colour at the centre, white in the corners.
    Cloud plane;
    for (int i = -50; i <= 50; ++i) {
      for (int j = -50; j <= 50; ++j) {
        plane.add(Eigen::Vector3f(0.02f * i, 0.02f * j, 0.0f), Eigen::Vector3f(0, 0, 1),
                  BeamKind::Hit);
      }
    }
    SceneSpec scene;
    CloudLayer layer;
    layer.cloud = std::make_shared<Cloud>(plane);
    layer.color_by = ColorBy::Stop;  // a single stop: the map's first colour
    layer.color_map = ColorMapName::Turbo;
    layer.point_size = 4.0;
    scene.clouds.push_back(layer);
    scene.camera = CameraPreset::Top;
    scene.show_axes = false;
    scene.show_scalar_bar = false;
    RenderOptions options;
    options.width = 200;
    options.height = 160;
    const RgbImage image = renderImage({scene}, options);
    QCOMPARE(image.width, 200);
    QCOMPARE(image.height, 160);
    const Rgb expected = sampleColorMap(ColorMapName::Turbo, 0.0);
    const std::uint8_t* centre = image.at(100, 80);
    QCOMPARE(int(centre[0]), int(std::lround(expected.r * 255)));
    QCOMPARE(int(centre[1]), int(std::lround(expected.g * 255)));
    QCOMPARE(int(centre[2]), int(std::lround(expected.b * 255)));
    // The corners stay white background.
    for (const auto& [x, y] : {std::pair{2, 2}, std::pair{197, 2}, std::pair{2, 157}}) {
      const std::uint8_t* p = image.at(x, y);
      QCOMPARE(int(p[0]) + int(p[1]) + int(p[2]), 3 * 255);
    }
  }

  void sideBySideViewportsEachShowTheirScene() {
    SceneSpec left;
    CloudLayer layer;
    layer.cloud = std::make_shared<Cloud>(gridCloud(30, 0.0));
    layer.point_size = 5.0;
    left.clouds.push_back(layer);
    left.camera = CameraPreset::Top;
    left.show_axes = false;
    left.show_scalar_bar = false;
    SceneSpec right;  // empty: background only
    right.show_axes = false;
    RenderOptions options;
    options.width = 240;
    options.height = 120;
    options.background = Background::Dark;
    const RgbImage image = renderImage({left, right}, options);
    const Rgb bg = backgroundColor(Background::Dark);
    const auto isBackground = [&](int x, int y) {
      const std::uint8_t* p = image.at(x, y);
      return std::abs(p[0] - bg.r * 255) <= 1 && std::abs(p[1] - bg.g * 255) <= 1 &&
             std::abs(p[2] - bg.b * 255) <= 1;
    };
    QVERIFY(!isBackground(60, 60));  // left centre: cloud
    QVERIFY(isBackground(180, 60));  // right centre: nothing
  }

  void pngFilesRoundTrip() {
    RgbImage image;
    image.width = 3;
    image.height = 2;
    image.pixels = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 40, 50, 60, 70, 80, 90};
    const std::string path = test::temporaryDirectory("scene-png") + "/x.png";
    writePng(image, path);
    const RgbImage back = readPng(path);
    QCOMPARE(back.width, 3);
    QCOMPARE(back.height, 2);
    QVERIFY(back.pixels == image.pixels);
  }

  void glewMessageFilterDropsOnlyTheGlewError() {
    installGlewMessageFilter();
    int errors = 0;
    vtkNew<vtkCallbackCommand> counter;
    counter->SetClientData(&errors);
    counter->SetCallback(
        [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
    vtkOutputWindow* window = vtkOutputWindow::GetInstance();
    const unsigned long tag = window->AddObserver(vtkCommand::ErrorEvent, counter);
    window->DisplayErrorText("OsMesaRenderWindow: GLEW could not be initialized: Unknown error\n");
    QCOMPARE(errors, 0);
    window->DisplayErrorText("(expected test message) some other VTK error\n");
    QCOMPARE(errors, 1);
    window->RemoveObserver(tag);
  }

  void offscreenContextIsSoftwareMesa() {
    const std::string name = offscreenRendererName();
    QVERIFY2(name.find("llvmpipe") != std::string::npos ||
                 name.find("softpipe") != std::string::npos ||
                 name.find("Mesa") != std::string::npos,
             name.c_str());
  }
};

QTEST_APPLESS_MAIN(TestSceneBuilders)
#include "TestSceneBuilders.moc"
