#include "libmatch/driver/initial_maps.h"

#include "libmatch/mesh/map_io.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {

InitialMapPair BuildInitialMaps(const MatchConfig& config, const TriangleMesh& source,
                                const TriangleMesh& target) {
  const InitialMapConfig& c = config.initial_map;
  InitialMapPair maps;
  const int threads = config.threads;
  if (c.align != "none")
    throw InputError(config.config_path + ": initial_map.align '" + c.align +
                     "' is not available in this build");
  if (c.method == "nearest") {
    maps.P = ProjectOnce(source.V(), target.V(), target.F(), threads);
    maps.Q = ProjectOnce(target.V(), source.V(), source.F(), threads);
    maps.description = "nearest-point projection of the unit-area meshes";
  } else if (c.method == "map_file") {
    maps.P = ReadSurfaceMap(c.file, source.num_vertices(), target.num_vertices(), target.num_faces());
    maps.Q = c.reverse_file.empty()
                 ? ProjectOnce(target.V(), source.V(), source.F(), threads)
                 : ReadSurfaceMap(c.reverse_file, target.num_vertices(), source.num_vertices(),
                                  source.num_faces());
    maps.description = "P from " + c.file +
                       (c.reverse_file.empty() ? ", Q by nearest-point projection" : ", Q from " + c.reverse_file);
  } else if (c.method == "vertex_map") {
    const Eigen::VectorXi v2v = ReadVertexMap(c.file, source.num_vertices(), target.num_vertices(), c.one_based);
    maps.P = SurfaceMap::FromVertexMap(v2v, target.F());
    maps.Q = ProjectOnce(target.V(), source.V(), source.F(), threads);
    maps.description = "P from vertex map " + c.file + ", Q by nearest-point projection";
  } else {
    throw InputError(config.config_path + ": initial_map.method '" + c.method +
                     "' is not available in this build");
  }
  return maps;
}

}  // namespace libmatch
