// The dense volume as a VTK XML image (.vti) for ParaView.

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataWriter.h>

#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/scene/vtk/IsoSurface.h"

namespace pvgrid {

void writeVolumeVti(const DenseVolume& volume, const std::string& path) {
  if (volume.lattice.isEmpty())
    throw InvalidArgument("cannot write an empty volume to '" + path + "'");
  const vtkSmartPointer<vtkImageData> image = denseVolumeToImage(volume);
  writeFileAtomicallyByPath(path, [&](const std::string& temporary) {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(temporary.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetHeaderTypeToUInt64();
    if (writer->Write() != 1)
      throw FileError(path, "write", "the VTK XML writer failed");
  });
}

}  // namespace pvgrid
