#pragma once
/// \file OffscreenRenderWindow.h
/// A VTK render window that draws into an OSMesa (software) buffer: no X server, no GPU, the
/// same pixels on every machine. Only headless programs and tests link this (pvgrid_offscreen);
/// pvgrid_scene and the GUI never do, because OSMesa's GL symbols would capture their GL calls.

#include <string>

#include <vtkSmartPointer.h>

class vtkRenderWindow;

namespace pvgrid {

/// A render window of `width` x `height` pixels rendering through a fresh OSMesa context.
/// Works with DISPLAY unset; with DISPLAY set it still uses OSMesa (deterministic pictures).
/// Installs the GLEW message filter on first use. Throws pvgrid::Error when OSMesa cannot create
/// an OpenGL 3.2 context.
vtkSmartPointer<vtkRenderWindow> createOffscreenRenderWindow(int width, int height);

/// Makes VTK's output window drop the one expected "GLEW could not be initialized" error (GLEW
/// finds no GLX display, after it has already loaded every GL function through OSMesa) and pass
/// every other message on. Idempotent.
void installGlewMessageFilter();

/// The OpenGL renderer string of the OSMesa context ("llvmpipe (LLVM 15.0.6, 256 bits)"), for
/// diagnostics; creates and destroys a small window.
std::string offscreenRendererName();

}  // namespace pvgrid
