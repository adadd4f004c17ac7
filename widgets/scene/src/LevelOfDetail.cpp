#include "pvgrid/scene/vtk/LevelOfDetail.h"

#include <vtkLODProp3D.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

namespace pvgrid {

int selectCoarseDetail(vtkRenderer& renderer, bool coarse) {
  int switched = 0;
  vtkPropCollection* props = renderer.GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp()) {
    auto* lod = vtkLODProp3D::SafeDownCast(prop);
    if (!lod)
      continue;
    // buildVoxelActors gives the full mesh level 0 and the coarse one level 1; vtkLODProp3D
    // numbers its LODs consecutively up to CurrentIndex.
    const double wanted = coarse ? 1.0 : 0.0;
    for (int id = lod->GetCurrentIndex() - lod->GetNumberOfLODs(); id < lod->GetCurrentIndex();
         ++id) {
      if (lod->GetLODLevel(id) == wanted) {
        lod->SetSelectedLODID(id);
        ++switched;
        break;
      }
    }
  }
  return switched;
}

}  // namespace pvgrid
