#include "pvgrid/io/PointCloudFile.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>

#include "PointCloudHeaders.h"
#include "XyzText.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"

namespace pvgrid {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Reads one field of one point as a double, whatever its stored type.
double fieldValue(const pcl::PCLPointCloud2& cloud, const pcl::PCLPointField& field,
                  std::size_t point) {
  const std::uint8_t* p = cloud.data.data() + point * cloud.point_step + field.offset;
  auto read = [p](auto value) {
    std::memcpy(&value, p, sizeof value);
    return static_cast<double>(value);
  };
  switch (field.datatype) {
    case pcl::PCLPointField::INT8:
      return read(std::int8_t{});
    case pcl::PCLPointField::UINT8:
      return read(std::uint8_t{});
    case pcl::PCLPointField::INT16:
      return read(std::int16_t{});
    case pcl::PCLPointField::UINT16:
      return read(std::uint16_t{});
    case pcl::PCLPointField::INT32:
      return read(std::int32_t{});
    case pcl::PCLPointField::UINT32:
      return read(std::uint32_t{});
    case pcl::PCLPointField::FLOAT64:
      return read(double{});
    default:
      return read(float{});
  }
}

std::size_t fieldSize(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8:
      return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16:
      return 2;
    case pcl::PCLPointField::FLOAT64:
      return 8;
    default:
      return 4;
  }
}

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const char* name) {
  for (const auto& field : cloud.fields) {
    if (field.name == name)
      return &field;
  }
  return nullptr;
}

/// Converts a PCL blob into a cloud, checking that it holds what its header promises.
Cloud fromBlob(const pcl::PCLPointCloud2& blob, const std::string& path, const char* format,
               const Eigen::Vector3f& origin) {
  const pcl::PCLPointField* x = findField(blob, "x");
  const pcl::PCLPointField* y = findField(blob, "y");
  const pcl::PCLPointField* z = findField(blob, "z");
  if (!x || !y || !z) {
    throw ParseError(path, 0, 0, std::string("a ") + format + " cloud with fields x, y and z",
                     "no such fields");
  }
  const pcl::PCLPointField* intensity = findField(blob, "intensity");
  const std::size_t count = static_cast<std::size_t>(blob.width) * blob.height;
  for (const pcl::PCLPointField* f : {x, y, z, intensity}) {
    if (f && f->offset + fieldSize(f->datatype) > blob.point_step) {
      throw ParseError(path, 0, 0, std::string("a consistent ") + format + " header",
                       "field '" + f->name + "' outside the point record");
    }
  }
  if (blob.data.size() < count * blob.point_step) {
    throw ParseError(path, 0, 0, std::to_string(count) + " points as the header says",
                     std::to_string(blob.point_step ? blob.data.size() / blob.point_step : 0));
  }
  Cloud cloud;
  cloud.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d p(fieldValue(blob, *x, i), fieldValue(blob, *y, i),
                            fieldValue(blob, *z, i));
    if (!p.allFinite())
      continue;  // organised clouds mark missing points with NaN
    if (p.cwiseAbs().maxCoeff() > double(std::numeric_limits<float>::max())) {
      throw ParseError(path, 0, 0, "coordinates within float range (+-3.4e38)",
                       "point " + std::to_string(i) + " at a coordinate of " +
                           std::to_string(p.cwiseAbs().maxCoeff()));
    }
    const float value = intensity ? static_cast<float>(fieldValue(blob, *intensity, i)) : 0.0f;
    cloud.add(p.cast<float>(), origin, BeamKind::Hit, value, intensity != nullptr);
  }
  if (cloud.empty())
    throw ParseError(path, 0, 0, "at least one finite point", "none");
  return cloud;
}

Cloud readWithPcl(const std::string& path, bool ply, const Eigen::Vector3f& origin) {
  const char* format = ply ? "PLY" : "PCD";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw FileError(path, "open", "no such file or not readable");
  }
  if (ply) {
    io::checkPlyHeader(path);
  } else {
    io::checkPcdHeader(path);
  }
  pcl::PCLPointCloud2 blob;
  int status = -1;
  // PCL warns about every PLY element it does not use ("property 'float32 focal' of element
  // 'camera' is not handled", even in files it wrote): only its errors are shown.
  const pcl::console::VERBOSITY_LEVEL verbosity = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  try {
    status = ply ? pcl::io::loadPLYFile(path, blob) : pcl::io::loadPCDFile(path, blob);
  } catch (const std::exception& e) {
    pcl::console::setVerbosityLevel(verbosity);
    throw ParseError(path, 0, 0, std::string("a valid ") + format + " file", e.what());
  }
  pcl::console::setVerbosityLevel(verbosity);
  if (status < 0) {
    throw ParseError(path, 0, 0, std::string("a valid ") + format + " file",
                     "content PCL cannot read (see its message above)");
  }
  return fromBlob(blob, path, format, origin);
}

template <typename PointT>
pcl::PointCloud<PointT> hitPoints(const Cloud& cloud, bool intensity) {
  pcl::PointCloud<PointT> out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kinds[i] != BeamKind::Hit)
      continue;
    PointT p;
    p.x = cloud.points[i].x();
    p.y = cloud.points[i].y();
    p.z = cloud.points[i].z();
    if constexpr (std::is_same_v<PointT, pcl::PointXYZI>)
      p.intensity = intensity ? cloud.intensities[i] : 0.0f;
    out.push_back(p);
  }
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  return out;
}

template <typename PointT>
void writeWithPcl(const std::string& path, const pcl::PointCloud<PointT>& points, bool ply) {
  writeFileAtomicallyByPath(path, [&](const std::string& temp) {
    int status = -1;
    try {
      status =
          ply ? pcl::io::savePLYFileBinary(temp, points) : pcl::io::savePCDFileBinary(temp, points);
    } catch (const std::exception& e) {
      throw FileError(path, "write", e.what());
    }
    if (status < 0)
      throw FileError(path, "write", "PCL could not write the file");
  });
}

}  // namespace

Cloud readPointCloud(const std::string& path, const Eigen::Vector3f& origin) {
  const std::string ext = lowerExtension(path);
  if (ext == ".pcd")
    return readWithPcl(path, false, origin);
  if (ext == ".ply")
    return readWithPcl(path, true, origin);
  if (ext == ".xyz" || ext == ".txt" || ext == ".csv" || ext == ".pts" || ext == ".asc") {
    return io::readXyzText(path, origin);
  }
  throw ParseError(path, 0, 0, "a point cloud file (.pcd, .ply, .xyz, .txt, .csv)",
                   "the extension '" + ext + "'");
}

void writePointCloud(const std::string& path, const Cloud& cloud) {
  if (cloud.hitCount() == 0) {
    throw InvalidArgument("cannot write '" + path + "': the cloud has no hit points");
  }
  const std::string ext = lowerExtension(path);
  const bool intensity = !cloud.intensities.empty() && cloud.intensities.size() == cloud.size();
  if (ext == ".pcd" || ext == ".ply") {
    const bool ply = ext == ".ply";
    if (intensity) {
      writeWithPcl(path, hitPoints<pcl::PointXYZI>(cloud, true), ply);
    } else {
      writeWithPcl(path, hitPoints<pcl::PointXYZ>(cloud, false), ply);
    }
  } else if (ext == ".xyz" || ext == ".txt" || ext == ".csv") {
    io::writeXyzText(path, cloud, ext == ".csv");
  } else {
    throw InvalidArgument("cannot write '" + path +
                          "': unknown point cloud extension (use .pcd, .ply, .xyz or .csv)");
  }
}

}  // namespace pvgrid
