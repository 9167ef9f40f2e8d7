// The initial maps P (source → target) and Q (target → source) a run starts from, built as the
// configuration says (initial_map.method): read from files, or computed.
#pragma once

#include "libmatch/driver/config.h"
#include "libmatch/init/landmarks.h"
#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct InitialMapPair {
  SurfaceMap P;             // #V rows on target faces
  SurfaceMap Q;             // #Ṽ rows on source faces
  std::string description;  // how they were made, for the log
};

// The landmark pairs the config names: a pairs file, or line k of two .vts files (a subset of
// lines when landmark_lines is given). Empty when none is configured.
LandmarkPairs ConfiguredLandmarks(const InitialMapConfig& config, const TriangleMesh& source,
                                  const TriangleMesh& target);

// source, target: the meshes in working units (unit area unless partial matching).
InitialMapPair BuildInitialMaps(const MatchConfig& config, const TriangleMesh& source,
                                const TriangleMesh& target);

// The same with these landmark pairs (source vertex, target vertex) instead of the files the
// config names (for callers that hold them in memory).
InitialMapPair BuildInitialMaps(const MatchConfig& config, const TriangleMesh& source,
                                const TriangleMesh& target, const LandmarkPairs& landmarks);

}  // namespace libmatch
