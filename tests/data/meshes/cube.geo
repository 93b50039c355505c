// Unit cube [0,1]^3 for the geometry tests (meshed by gmsh at test time).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.2;
Physical Volume("solid", 1) = {1};
