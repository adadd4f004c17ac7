// The dense volume as a VTK XML image (.vti) for ParaView.

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataWriter.h>

#include <ostream>
#include <string>

#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/scene/vtk/IsoSurface.h"

namespace pvgrid {

void writeVolumeVti(const DenseVolume& volume, const std::string& path) {
  if (volume.lattice.isEmpty())
    throw InvalidArgument("cannot write an empty volume to '" + path + "'");
  const vtkSmartPointer<vtkImageData> image = denseVolumeToImage(volume);
  // Written to memory first: the file itself is then written by writeFileAtomically, whose
  // errors name the reason (VTK's writer would print its own error log for a bad path).
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  if (writer->Write() != 1)
    throw FileError(path, "write", "the VTK XML writer failed");
  const std::string bytes = writer->GetOutputString();
  writeFileAtomically(
      path, [&](std::ostream& out) { out.write(bytes.data(), bytes.size()); }, true);
}

}  // namespace pvgrid
