#pragma once
/// \file FaceCulling.h
/// Skipping a whole face direction of a voxel mesh that the camera sees from behind. Back faces
/// are culled by OpenGL anyway, but software OpenGL still transforms, assembles and culls every
/// one of them on the drawing thread; a view with its camera outside the map sees at most three
/// of the six directions, so not drawing the other three saves about a quarter of the frame.

class vtkCamera;

namespace pvgrid {

/// True when every face of direction `direction` (0..5: -x, +x, -y, +y, -z, +z, outward normals)
/// whose planes lie within `bounds` (xmin, xmax, ymin, ymax, zmin, zmax, world metres) is seen
/// from behind or edge-on by `camera`: with a parallel projection when the view direction does
/// not point against the normal, with a perspective one when the eye is not in front of any of
/// the planes (for +x: eye x <= xmin).
bool facesAwayFromCamera(int direction, const double bounds[6], const vtkCamera& camera);

}  // namespace pvgrid
