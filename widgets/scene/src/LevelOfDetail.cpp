#include "pvgrid/scene/vtk/LevelOfDetail.h"

#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include "FaceDirectionActor.h"

namespace pvgrid {

int selectCoarseDetail(vtkRenderer& renderer, bool coarse) {
  int switched = 0;
  vtkPropCollection* props = renderer.GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp()) {
    auto* faces = FaceDirectionActor::SafeDownCast(prop);
    if (!faces || !faces->hasCoarseMapper())
      continue;
    faces->showCoarse(coarse);
    ++switched;
  }
  return switched;
}

}  // namespace pvgrid
