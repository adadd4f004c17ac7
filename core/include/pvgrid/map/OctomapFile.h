#pragma once
/// \file OctomapFile.h
/// Interchange with OctoMap (liboctomap 1.9): .bt (maximum likelihood, occupied or free per
/// leaf) and .ot (full log-odds per leaf). A pvgrid cell key k is OctoMap key k + 32768 on
/// every axis at the finest depth (16), so cell sets compare exactly. When pvgrid is built
/// without OctoMap (PVGRID_WITH_OCTOMAP=OFF) every function throws Error saying so.

#include <cstddef>
#include <string>

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {

/// Limits of readOctomap.
struct OctomapReadOptions {
  /// Refuse files whose leaves expand to more finest-depth cells than this (a pruned free
  /// leaf of edge s cells expands to s^3 cells; the whole tree is 2^48 cells).
  std::size_t max_cells = 100'000'000;
};

/// True when this pvgrid was built with liboctomap (the functions below work).
bool octomapSupported();

/// Writes the grid's observed cells as an OctoMap binary tree (.bt), as OcTree::writeBinary:
/// each Occupied cell (VoxelGrid::state) becomes an occupied leaf, each Free cell a free leaf,
/// then the tree is pruned. Throws InvalidArgument when a cell lies outside OctoMap's key range
/// (pvgrid index outside [-32768, 32767]) and FileError when writing fails. Written atomically.
void writeOctomapBt(const VoxelGrid& grid, const std::string& path);

/// Writes the grid as a full OctoMap tree (.ot, OcTree::write): each observed cell a leaf with
/// its log-odds, inner nodes holding the maximum of their children, equal siblings pruned.
/// Errors as writeOctomapBt. Written atomically.
void writeOctomapOt(const VoxelGrid& grid, const std::string& path);

/// Reads an OctoMap .bt or .ot (told apart by the first line, not the file name) into a grid of
/// the file's resolution and default occupancy options. Every leaf is expanded to its cells at
/// the finest depth with the leaf's log-odds; a .bt only knows occupied and free, which become
/// OctoMap's clamping bounds (as OctoMap does when reading .bt). For an .ot whose log-odds lie
/// outside the default clamping bounds, the grid's clamp_min / clamp_max are widened to keep
/// them. Throws FileError (unreadable) or ParseError (not an OctoMap file, damaged or
/// truncated, resolution outside pvgrid's range, or expanding to more than
/// `options.max_cells` cells).
VoxelGrid readOctomap(const std::string& path, const OctomapReadOptions& options = {});

}  // namespace pvgrid
