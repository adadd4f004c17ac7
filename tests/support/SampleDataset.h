#pragma once
/// \file SampleDataset.h
/// The bundled sample data for tests that need a registration session but not all of it.

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "TestData.h"
#include "pvgrid/io/DatasetReader.h"

namespace pvgrid::test {

/// sample_data/box-room with only its first `stops` stops (a short session keeps GUI tests
/// quick). Throws std::runtime_error when the sample has no more than `stops` stops.
inline std::shared_ptr<const Dataset> sampleDatasetPrefix(std::size_t stops) {
  Dataset dataset = loadDataset(sourcePath("sample_data/box-room"));
  if (dataset.stops.size() <= stops)
    throw std::runtime_error("sample_data/box-room has only " +
                             std::to_string(dataset.stops.size()) + " stops");
  dataset.stops.resize(stops);
  return std::make_shared<const Dataset>(std::move(dataset));
}

}  // namespace pvgrid::test
