#pragma once
/// \file FaceMeshArrays.h
/// The arrays of a face mesh under construction and their hand-over to VTK (private to
/// pvgrid_scene, used by VoxelMesh.cpp).

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include "BlockFaces.h"

namespace pvgrid {

/// The four corners of each face direction (-x, +x, -y, +y, -z, +z) as offsets from the cell's
/// lowest corner, counter-clockwise seen from outside.
constexpr int kCorners[6][4][3] = {
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},  // -x
    {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},  // +x
    {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},  // -y
    {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},  // +y
    {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},  // -z
    {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},  // +z
};

/// A growing array in malloc'd memory that a VTK array can take over without a copy (realloc
/// grows large arrays in place, where std::vector would copy them).
template <class T>
class GrowingArray {
 public:
  GrowingArray() = default;
  GrowingArray(const GrowingArray&) = delete;
  GrowingArray& operator=(const GrowingArray&) = delete;
  GrowingArray(GrowingArray&& other) noexcept
      : data_(std::exchange(other.data_, nullptr)),
        size_(std::exchange(other.size_, 0)),
        capacity_(std::exchange(other.capacity_, 0)) {}
  ~GrowingArray() { std::free(data_); }

  void reserve(std::size_t n) {
    if (n <= capacity_)
      return;
    auto* grown = static_cast<T*>(std::realloc(data_, n * sizeof(T)));
    if (!grown)
      throw std::bad_alloc();
    data_ = grown;
    capacity_ = n;
  }
  void push_back(T value) {
    if (size_ == capacity_)
      reserve(std::max<std::size_t>(64, 2 * capacity_));
    data_[size_++] = value;
  }
  std::size_t size() const { return size_; }

  /// Hands the values to `array` (which frees them), leaving this empty.
  template <class Array>
  void moveInto(Array* array) {
    // Give back the unused reserve (shrinking realloc keeps the values); never a null pointer.
    if (auto* fitted =
            static_cast<T*>(std::realloc(data_, std::max<std::size_t>(size_, 1) * sizeof(T)))) {
      data_ = fitted;
      capacity_ = std::max<std::size_t>(size_, 1);
    }
    array->SetArray(data_, static_cast<vtkIdType>(size_), 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    data_ = nullptr;
    size_ = capacity_ = 0;
  }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

/// The quads of a face mesh under construction: points, cells and their "p" and "normal_axis".
template <class Index>
class QuadWriter {
 public:
  QuadWriter(std::size_t expected_quads, double resolution) : resolution_(resolution) {
    coords_.reserve(12 * expected_quads);
    connectivity_.reserve(4 * expected_quads);
    p_.reserve(expected_quads);
    axis_.reserve(expected_quads);
  }

  /// Corner k (0..3, counter-clockwise from outside) of `rect`, as global vertex indices.
  static std::array<std::int64_t, 3> corner(const FaceRect& rect, int k) {
    const int d = rect.d;
    const int normal = d / 2;
    std::array<std::int64_t, 3> v{};
    v[static_cast<std::size_t>(normal)] = std::int64_t(rect.plane) + kCorners[d][k][normal];
    v[static_cast<std::size_t>(axisA(d))] =
        std::int64_t(rect.a) + std::int64_t(kCorners[d][k][axisA(d)]) * rect.w;
    v[static_cast<std::size_t>(axisC(d))] =
        std::int64_t(rect.c) + std::int64_t(kCorners[d][k][axisC(d)]) * rect.h;
    return v;
  }

  /// Appends a point at `block_origin` + `local` vertex steps (metres); returns its id.
  Index addPoint(const double* block_origin, const std::array<std::int64_t, 3>& local) {
    for (std::size_t i = 0; i < 3; ++i) {
      coords_.push_back(
          static_cast<float>(block_origin[i] + static_cast<double>(local[i]) * resolution_));
    }
    return points_++;
  }

  /// Appends the quad of `rect` with the point ids of its four corners.
  void addQuad(const FaceRect& rect, const Index (&ids)[4]) {
    for (const Index id : ids)
      connectivity_.push_back(id);
    p_.push_back(rect.value);
    axis_.push_back(rect.d);
  }

  std::size_t quads() const { return p_.size(); }
  std::size_t points() const { return static_cast<std::size_t>(points_); }

  /// The mesh of the quads written (the writer is left empty).
  vtkSmartPointer<vtkPolyData> finish() {
    const auto n = static_cast<vtkIdType>(p_.size());
    vtkNew<vtkFloatArray> coords;
    coords->SetNumberOfComponents(3);
    coords_.moveInto(coords.GetPointer());
    vtkNew<IndexArray> offsets;
    offsets->SetNumberOfValues(n + 1);
    Index* offset = offsets->GetPointer(0);
    for (vtkIdType q = 0; q <= n; ++q)
      offset[q] = static_cast<Index>(4 * q);
    vtkNew<IndexArray> connectivity;
    connectivity_.moveInto(connectivity.GetPointer());
    vtkNew<vtkFloatArray> p;
    p->SetName("p");
    p_.moveInto(p.GetPointer());
    vtkNew<vtkUnsignedCharArray> axis;
    axis->SetName("normal_axis");
    axis_.moveInto(axis.GetPointer());
    points_ = 0;
    vtkNew<vtkPoints> points;
    points->SetData(coords);
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    poly->GetCellData()->AddArray(axis);
    poly->GetCellData()->SetScalars(p);
    return poly;
  }

 private:
  using IndexArray =
      std::conditional_t<std::is_same_v<Index, vtkTypeInt32>, vtkTypeInt32Array, vtkTypeInt64Array>;
  double resolution_;
  GrowingArray<float> coords_;
  GrowingArray<Index> connectivity_;
  GrowingArray<float> p_;
  GrowingArray<unsigned char> axis_;
  Index points_ = 0;
};

}  // namespace pvgrid
