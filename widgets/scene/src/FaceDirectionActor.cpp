#include "FaceDirectionActor.h"

#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>
#include <vtkViewport.h>

#include "pvgrid/scene/vtk/FaceCulling.h"

namespace pvgrid {

bool facesAwayFromCamera(int direction, const double bounds[6], const vtkCamera& camera) {
  const int axis = direction / 2;
  const bool positive = direction % 2 == 1;
  auto& cam = const_cast<vtkCamera&>(camera);  // VTK's getters are not const
  if (cam.GetParallelProjection()) {
    // Seen from the front when the view direction points against the outward normal.
    const double along = cam.GetDirectionOfProjection()[axis];
    return positive ? along >= 0.0 : along <= 0.0;
  }
  // A face on plane P with normal +axis is seen from the front when eye[axis] > P.
  const double eye = cam.GetPosition()[axis];
  return positive ? eye <= bounds[2 * axis] : eye >= bounds[2 * axis + 1];
}

vtkStandardNewMacro(FaceDirectionActor);

void FaceDirectionActor::setCoarseMapper(vtkMapper* coarse) {
  coarse_ = coarse;
  full_ = this->GetMapper();
}

void FaceDirectionActor::showCoarse(bool coarse) {
  if (!coarse_)
    return;
  this->SetMapper(coarse ? coarse_.Get() : full_.Get());
}

bool FaceDirectionActor::facesAway(vtkViewport* viewport) {
  auto* renderer = vtkRenderer::SafeDownCast(viewport);
  vtkMapper* mapper = this->GetMapper();
  if (!renderer || !mapper || !this->GetIsIdentity())
    return false;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* bounds = mapper->GetBounds();
  if (!camera || !bounds || bounds[0] > bounds[1])
    return false;
  // A pocket's faces are seen only through its open side: from beyond that side's planes, which
  // is the test of a face of that direction on the same bounds.
  return facesAwayFromCamera(direction_, bounds, *camera) ||
         (opening_ >= 0 && facesAwayFromCamera(opening_, bounds, *camera));
}

int FaceDirectionActor::RenderOpaqueGeometry(vtkViewport* viewport) {
  return facesAway(viewport) ? 0 : this->Superclass::RenderOpaqueGeometry(viewport);
}

int FaceDirectionActor::RenderTranslucentPolygonalGeometry(vtkViewport* viewport) {
  return facesAway(viewport) ? 0 : this->Superclass::RenderTranslucentPolygonalGeometry(viewport);
}

}  // namespace pvgrid
