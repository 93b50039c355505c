// Cylinder of diameter 2 and length 8 along +z from z = 0, coarse linear tetrahedra: the
// Nastran reader tests mesh it in free, small and large field (read the lengths as cm).
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 8, 1};
Mesh.MeshSizeMin = 0.5;
Mesh.MeshSizeMax = 0.5;
Physical Volume("solid", 1) = {1};
