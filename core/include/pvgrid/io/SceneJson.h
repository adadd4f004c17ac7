#pragma once
/// \file SceneJson.h
/// The scene JSON of docs/formats.md (metres, right-handed, z up, angles in degrees).

#include <string>

#include "pvgrid/sim/Scene.h"

namespace pvgrid {

/// Reads a scene file; throws ParseError naming the file and the offending key.
Scene readSceneJson(const std::string& path);

/// Parses scene JSON text; `path` only names the source in error messages.
Scene parseSceneJson(const std::string& text, const std::string& path);

/// Writes a scene file atomically.
void writeSceneJson(const std::string& path, const Scene& scene);

/// The text writeSceneJson writes.
std::string sceneJsonText(const Scene& scene);

}  // namespace pvgrid
