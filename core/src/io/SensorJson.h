#pragma once
/// \file SensorJson.h
/// Private helper: the "sensor" object of dataset.json, read and written.

#include <nlohmann/json.hpp>

#include "JsonSupport.h"
#include "pvgrid/sweep/SensorModel.h"

namespace pvgrid::io {

/// Reads the "sensor" object; missing keys keep the SensorModel{} defaults.
SensorModel sensorFromJson(const JsonReader& reader, const nlohmann::json& value);
/// Writes every field of the sensor, in a fixed key order.
nlohmann::ordered_json sensorToJson(const SensorModel& sensor);

}  // namespace pvgrid::io
