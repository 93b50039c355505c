// Cylinder of radius 1, axis +z from z = 0 to z = 4, for the geometry tests.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 4, 1};
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.2;
Physical Volume("solid", 1) = {1};
