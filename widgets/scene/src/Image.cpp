#include "pvgrid/scene/Image.h"

#include <filesystem>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"

namespace pvgrid {

void writePng(const RgbImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw InvalidArgument("cannot write an empty or inconsistent image to " + path);
  }
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(data->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {  // VTK images start at the bottom row
    std::copy(image.at(0, image.height - 1 - y), image.at(0, image.height - 1 - y) + row,
              dst + static_cast<std::size_t>(y) * row);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
    throw FileError(path, "encode", "PNG encoder");

  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        out.write(reinterpret_cast<const char*>(bytes->GetPointer(0)), bytes->GetNumberOfValues());
      },
      true);
}

RgbImage readPng(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw FileError(path, "open", "no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    throw FileError(path, "read", "not a PNG file");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  const int* dims = data->GetDimensions();
  vtkDataArray* scalars = data->GetPointData()->GetScalars();
  if (!scalars || dims[0] <= 0 || dims[1] <= 0)
    throw FileError(path, "read", "empty PNG");
  const int components = scalars->GetNumberOfComponents();
  RgbImage image;
  image.width = dims[0];
  image.height = dims[1];
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const vtkIdType id = static_cast<vtkIdType>(image.height - 1 - y) * image.width + x;
      std::uint8_t* p = image.pixels.data() + (static_cast<std::size_t>(y) * image.width + x) * 3;
      for (int c = 0; c < 3; ++c) {
        const int source = components >= 3 ? c : 0;
        const double v = scalars->GetComponent(id, source);
        // 16-bit PNGs are scaled down to 8 bits.
        p[c] = static_cast<std::uint8_t>(scalars->GetDataType() == VTK_UNSIGNED_SHORT
                                             ? static_cast<int>(v) >> 8
                                             : static_cast<int>(v));
      }
    }
  }
  return image;
}

}  // namespace pvgrid
