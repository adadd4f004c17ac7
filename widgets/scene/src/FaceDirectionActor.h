#pragma once
/// \file FaceDirectionActor.h
/// The actor of one face group of a voxel layer (private to pvgrid_scene; an OpenGL actor, since
/// vtkActor itself draws nothing): draws nothing while the camera cannot see its faces
/// (FaceCulling.h), and holds the coarse mesh of the same faces for level of detail
/// (LevelOfDetail.h).

#include <vtkOpenGLActor.h>
#include <vtkSmartPointer.h>

class vtkMapper;

namespace pvgrid {

class FaceDirectionActor : public vtkOpenGLActor {
 public:
  static FaceDirectionActor* New();
  vtkTypeMacro(FaceDirectionActor, vtkOpenGLActor)

  /// The face direction (0..5: -x, +x, -y, +y, -z, +z) of the meshes it draws.
  void setDirection(int direction) { direction_ = direction; }
  int direction() const { return direction_; }
  /// The side (0..5) through which alone its faces can be seen (VoxelFaceGroup::opening), or
  /// -1: with a side, the actor is also skipped while the camera is not beyond that side.
  void setOpening(int side) { opening_ = side; }
  int opening() const { return opening_; }

  /// The mapper of the coarse mesh of the same faces (none: no level of detail).
  void setCoarseMapper(vtkMapper* coarse);
  bool hasCoarseMapper() const { return coarse_ != nullptr; }
  /// Draws the coarse (true) or the full (false) mesh; no-op without a coarse mapper.
  void showCoarse(bool coarse);

  /// True when the camera of `viewport` can see none of the current mesh's faces (and the actor
  /// has no transform).
  bool facesAway(vtkViewport* viewport);

  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderTranslucentPolygonalGeometry(vtkViewport* viewport) override;

 protected:
  FaceDirectionActor() = default;
  ~FaceDirectionActor() override = default;

 private:
  FaceDirectionActor(const FaceDirectionActor&) = delete;
  void operator=(const FaceDirectionActor&) = delete;

  int direction_ = 0;
  int opening_ = -1;
  vtkSmartPointer<vtkMapper> full_;
  vtkSmartPointer<vtkMapper> coarse_;
};

}  // namespace pvgrid
