// The OSMesa render window: a vtkGenericOpenGLRenderWindow whose context is an OSMesa context
// drawing into a buffer in memory. See docs/rendering.md for why each piece is needed.

#include "pvgrid/offscreen/OffscreenRenderWindow.h"

#include <GL/osmesa.h>

#include <string>
#include <vector>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

#include "pvgrid/Error.h"

// GLEW (used by VTK 9.1) loads every OpenGL function through glXGetProcAddressARB. Defining it
// here, in the program, interposes the definition in libGLX: the lookups resolve to OSMesa's
// functions instead of GLX's, which would need an X display. The link options of
// pvgrid_offscreen export these two symbols from the executable.
extern "C" {
using PvgridGlProc = void (*)();
__attribute__((visibility("default"))) PvgridGlProc glXGetProcAddressARB(
    const unsigned char* name) {
  return reinterpret_cast<PvgridGlProc>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}
__attribute__((visibility("default"))) PvgridGlProc glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}
}

namespace pvgrid {
namespace {

/// A vtkGenericOpenGLRenderWindow that owns an OSMesa context and its colour buffer.
class OsMesaRenderWindow : public vtkGenericOpenGLRenderWindow {
 public:
  static OsMesaRenderWindow* New();
  vtkTypeMacro(OsMesaRenderWindow, vtkGenericOpenGLRenderWindow)

  /// Creates the context; false when OSMesa refuses every profile we ask for.
  bool createContext() {
    // VTK 9.1 needs OpenGL 3.2: ask for a 3.2 core profile first, then compatibility.
    for (const int profile : {OSMESA_CORE_PROFILE, OSMESA_COMPAT_PROFILE}) {
      const int attributes[] = {OSMESA_FORMAT,
                                OSMESA_RGBA,
                                OSMESA_DEPTH_BITS,
                                24,
                                OSMESA_STENCIL_BITS,
                                8,
                                OSMESA_PROFILE,
                                profile,
                                OSMESA_CONTEXT_MAJOR_VERSION,
                                3,
                                OSMESA_CONTEXT_MINOR_VERSION,
                                2,
                                0};
      context_ = OSMesaCreateContextAttribs(attributes, nullptr);
      if (context_)
        return true;
    }
    return false;
  }

  void MakeCurrent() override {
    if (!context_)
      return;
    const int* size = this->GetSize();
    const std::size_t needed = static_cast<std::size_t>(size[0]) * size[1] * 4;
    if (buffer_.size() != needed)
      buffer_.assign(needed, 0);
    if (OSMesaGetCurrentContext() == context_ && buffer_width_ == size[0] &&
        buffer_height_ == size[1]) {
      return;
    }
    if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, size[0], size[1])) {
      buffer_width_ = size[0];
      buffer_height_ = size[1];
    }
  }

  bool IsCurrent() override {
    return context_ && OSMesaGetCurrentContext() == context_ &&
           buffer_width_ == this->GetSize()[0] && buffer_height_ == this->GetSize()[1];
  }

  void ReleaseCurrent() override {
    // OSMesa has no "release": leaving the context current is harmless for a headless program.
  }

  int SupportsOpenGL() override { return context_ ? 1 : 0; }
  vtkTypeBool IsDirect() override { return 1; }

  /// VTK 9.1 stops initialising the context when glewInit() fails. Here it fails only in its
  /// last step (no GLX display) after loading every GL function through OSMesa, so finish what
  /// the base class skipped, once: the context is valid when it is OpenGL 3.2 or newer.
  void OpenGLInitContext() override {
    this->Superclass::OpenGLInitContext();
    if (this->Initialized)
      return;
    GLint major = 0;
    GLint minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major < 3 || (major == 3 && minor < 2))
      return;  // VTK has reported the failure
    this->GlewInitValid = true;
    this->Initialized = true;
    GLfloat widths[2] = {1.0f, 1.0f};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, widths);
    this->MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? widths[1] : 1.0f;
  }

  void Frame() override {
    this->Superclass::Frame();
    if (IsCurrent())
      glFinish();
  }

  void SetSize(int width, int height) override {
    this->Superclass::SetSize(width, height);
    if (context_ && (width != buffer_width_ || height != buffer_height_))
      MakeCurrent();
  }
  using vtkGenericOpenGLRenderWindow::SetSize;

 protected:
  OsMesaRenderWindow() {
    this->SetReadyForRendering(true);
    this->SetMapped(1);
    this->SetIsDirect(1);
    this->SetSupportsOpenGL(1);
  }
  ~OsMesaRenderWindow() override {
    if (context_) {
      MakeCurrent();
      this->Finalize();
      OSMesaDestroyContext(context_);
      context_ = nullptr;
    }
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
  int buffer_width_ = 0;
  int buffer_height_ = 0;
};

vtkStandardNewMacro(OsMesaRenderWindow);

}  // namespace

vtkSmartPointer<vtkRenderWindow> createOffscreenRenderWindow(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw InvalidArgument("image size must be positive, got " + std::to_string(width) + "x" +
                          std::to_string(height));
  }
  installGlewMessageFilter();
  vtkNew<OsMesaRenderWindow> window;
  if (!window->createContext()) {
    throw Error("OSMesa could not create an OpenGL 3.2 context for headless rendering");
  }
  window->SetSize(width, height);
  window->MakeCurrent();
  return vtkSmartPointer<vtkRenderWindow>(window.GetPointer());
}

std::string offscreenRendererName() {
  vtkSmartPointer<vtkRenderWindow> window = createOffscreenRenderWindow(8, 8);
  window->Render();
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name ? name : "";
}

}  // namespace pvgrid
