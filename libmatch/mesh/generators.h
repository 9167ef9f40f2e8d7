// Meshes generated in code, for tests, benchmarks and examples (no data files needed).
#pragma once

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// Unit sphere from a subdivided icosahedron: 10·4^s + 2 vertices, 20·4^s faces.
TriangleMesh MakeIcosphere(int subdivisions, double radius = 1.0);

// Torus with major radius R and minor radius r, n×m quads split into triangles (genus 1).
TriangleMesh MakeTorus(int n, int m, double R = 1.0, double r = 0.35);

// Flat grid [0,width]×[0,height] in the z = 0 plane with (nx+1)×(ny+1) vertices, normals +z.
TriangleMesh MakeGrid(int nx, int ny, double width = 1.0, double height = 1.0);

}  // namespace libmatch
