#pragma once
/// \file FaceDirectionActor.h
/// The actor of one face direction of a voxel layer (private to pvgrid_scene; an OpenGL actor,
/// since vtkActor itself draws nothing): draws nothing
/// when the camera sees all its faces from behind (FaceCulling.h), and holds the coarse mesh
/// of the same direction for level of detail (LevelOfDetail.h).

#include <vtkOpenGLActor.h>
#include <vtkSmartPointer.h>

class vtkMapper;

namespace pvgrid {

class FaceDirectionActor : public vtkOpenGLActor {
 public:
  static FaceDirectionActor* New();
  vtkTypeMacro(FaceDirectionActor, vtkOpenGLActor)

      /// The face direction (0..5: -x, +x, -y, +y, -z, +z) of the meshes it draws.
      void setDirection(int direction) {
    direction_ = direction;
  }
  int direction() const { return direction_; }

  /// The mapper of the coarse mesh of the same direction (none: no level of detail).
  void setCoarseMapper(vtkMapper* coarse);
  bool hasCoarseMapper() const { return coarse_ != nullptr; }
  /// Draws the coarse (true) or the full (false) mesh; no-op without a coarse mapper.
  void showCoarse(bool coarse);

  /// True when the current mesh faces away from `viewport`'s camera (and the actor has no
  /// transform), so that nothing of it would be drawn.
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
  vtkSmartPointer<vtkMapper> full_;
  vtkSmartPointer<vtkMapper> coarse_;
};

}  // namespace pvgrid
