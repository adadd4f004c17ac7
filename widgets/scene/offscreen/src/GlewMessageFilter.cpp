// Drops the one expected VTK error of headless rendering: "GLEW could not be initialized".
// glewInit() first loads every OpenGL function (through OSMesa, see OffscreenRenderWindow.cpp),
// then looks for a GLX display, finds none and reports failure; VTK prints that as an error
// although rendering works (OffscreenRenderWindow finishes the initialisation). Every other
// message is printed as VTK would.

#include <cstdio>
#include <cstring>
#include <mutex>

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include "pvgrid/offscreen/OffscreenRenderWindow.h"

namespace pvgrid {
namespace {

constexpr const char* kGlewMessage = "GLEW could not be initialized";

/// A vtkOutputWindow that drops the GLEW message and otherwise behaves like VTK's own.
class GlewFilterOutputWindow : public vtkOutputWindow {
 public:
  static GlewFilterOutputWindow* New();
  vtkTypeMacro(GlewFilterOutputWindow, vtkOutputWindow)

  void DisplayErrorText(const char* text) override {
    if (text && std::strstr(text, kGlewMessage))
      return;
    this->Superclass::DisplayErrorText(text);
  }

 protected:
  GlewFilterOutputWindow() = default;
  ~GlewFilterOutputWindow() override = default;
};

vtkStandardNewMacro(GlewFilterOutputWindow);

/// VTK's macros also log through vtkLogger, which writes to stderr itself: stderr logging is
/// replaced by this callback, which prints what loguru would, minus the GLEW message.
void logToStderr(void* /*user_data*/, const vtkLogger::Message& message) {
  if (message.message && std::strstr(message.message, kGlewMessage))
    return;
  std::fprintf(stderr, "%s%s%s%s\n", message.preamble, message.indentation, message.prefix,
               message.message);
}

}  // namespace

void installGlewMessageFilter() {
  static std::once_flag once;
  std::call_once(once, [] {
    vtkNew<GlewFilterOutputWindow> filter;
    vtkOutputWindow::SetInstance(filter);
    if (vtkLogger::IsEnabled()) {
      const vtkLogger::Verbosity cutoff = vtkLogger::GetCurrentVerbosityCutoff();
      vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
      vtkLogger::AddCallback("pvgrid-stderr", logToStderr, nullptr, cutoff);
    }
  });
}

}  // namespace pvgrid
