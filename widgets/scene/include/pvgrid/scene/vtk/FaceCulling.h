#pragma once
/// \file FaceCulling.h
/// Skipping a whole face direction of a voxel mesh that the camera sees from behind. Back faces
/// are culled by OpenGL anyway, but software OpenGL still transforms, assembles and culls every
/// one of them on the drawing thread; with the eye beyond the map's bounds on all three axes
/// three of the six directions face away, and not drawing them saves about a quarter of a frame.
/// The eye is the camera's position: a mono camera without model or user-view transforms.

class vtkCamera;

namespace pvgrid {

/// True when every face of direction `direction` (0..5: -x, +x, -y, +y, -z, +z, outward normals)
/// whose planes lie within `bounds` (xmin, xmax, ymin, ymax, zmin, zmax, world metres) is seen
/// from behind or edge-on by `camera`: with a parallel projection when the view direction does
/// not point against the normal, with a perspective one when the eye is not in front of any of
/// the planes (for +x: eye x <= xmin).
bool facesAwayFromCamera(int direction, const double bounds[6], const vtkCamera& camera);

}  // namespace pvgrid
